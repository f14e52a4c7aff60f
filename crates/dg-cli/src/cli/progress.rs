//! Progress indicators on stderr, shown only on a terminal, without `--quiet`, and only for
//! work that has already taken about a second.

use std::sync::Arc;
use std::sync::atomic::{AtomicBool, Ordering};
use std::time::{Duration, Instant};

use indicatif::{ProgressBar, ProgressDrawTarget, ProgressStyle};

use super::Globals;

/// Delay before an indicator appears.
const DELAY: Duration = Duration::from_secs(1);

/// Progress indicators.
pub struct Progress;

impl Progress {
    /// Runs `work` with a spinner labelled `message` that appears after about a second (only
    /// when progress is wanted) and is removed when the work is done.
    pub fn spin<R>(globals: Globals, message: &str, work: impl FnOnce() -> R) -> R {
        if !globals.show_progress {
            return work();
        }
        let bar = ProgressBar::with_draw_target(None, ProgressDrawTarget::hidden());
        if let Ok(style) = ProgressStyle::with_template("{spinner} {msg} ({elapsed})") {
            bar.set_style(style);
        }
        bar.set_message(message.to_string());
        let done = Arc::new(AtomicBool::new(false));
        let watcher = {
            let bar = bar.clone();
            let done = done.clone();
            std::thread::spawn(move || {
                let start = Instant::now();
                while start.elapsed() < DELAY {
                    if done.load(Ordering::Relaxed) {
                        return;
                    }
                    std::thread::sleep(Duration::from_millis(50));
                }
                if !done.load(Ordering::Relaxed) {
                    bar.set_draw_target(ProgressDrawTarget::stderr());
                    bar.enable_steady_tick(Duration::from_millis(120));
                }
            })
        };
        let result = work();
        done.store(true, Ordering::Relaxed);
        let _ = watcher.join();
        bar.finish_and_clear();
        result
    }
}
