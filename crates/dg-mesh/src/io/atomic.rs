//! Safe output: write to a temporary file beside the target, then rename it over the target.

use std::fs;
use std::io::{BufWriter, Write};
use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicU64, Ordering};

use super::IoError;

/// Writes a file atomically: `write` fills a buffered temporary file in the target's
/// directory (`.<name>.<pid>.<n>.tmp`), which is flushed, synced and renamed over `path`
/// only when everything succeeded. A failed or interrupted write leaves an existing file at
/// `path` intact and removes the temporary file.
///
/// # Errors
/// [`IoError::Io`] naming `path` when the temporary file cannot be created, `write` fails, or
/// the rename fails.
///
/// # Example
/// ```
/// use std::io::Write;
/// let dir = tempfile::tempdir()?;
/// let path = dir.path().join("out.txt");
/// dg_mesh::io::write_atomically(&path, |w| writeln!(w, "hello"))?;
/// // A failing write keeps the old contents.
/// let failed = dg_mesh::io::write_atomically(&path, |w| {
///     writeln!(w, "partial")?;
///     Err(std::io::Error::other("disk full"))
/// });
/// assert!(failed.is_err());
/// assert_eq!(std::fs::read_to_string(&path)?, "hello\n");
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
pub fn write_atomically<F>(path: impl AsRef<Path>, write: F) -> Result<(), IoError>
where
    F: FnOnce(&mut BufWriter<fs::File>) -> std::io::Result<()>,
{
    let path = path.as_ref();
    let file = path.display().to_string();
    let io = |source| IoError::Io {
        file: file.clone(),
        source,
    };
    let temp = temp_path(path);
    let created = fs::OpenOptions::new()
        .write(true)
        .create_new(true)
        .open(&temp)
        .map_err(io)?;
    let mut out = BufWriter::new(created);
    let result = write(&mut out)
        .and_then(|()| out.flush())
        .and_then(|()| out.get_ref().sync_all())
        .and_then(|()| {
            // Keep the permissions of the file being replaced.
            if let Ok(meta) = fs::metadata(path) {
                fs::set_permissions(&temp, meta.permissions())?;
            }
            Ok(())
        });
    drop(out);
    let result = result.and_then(|()| fs::rename(&temp, path));
    if result.is_err() {
        let _ = fs::remove_file(&temp);
    }
    result.map_err(io)
}

fn temp_path(path: &Path) -> PathBuf {
    static COUNTER: AtomicU64 = AtomicU64::new(0);
    let n = COUNTER.fetch_add(1, Ordering::Relaxed);
    let name = path
        .file_name()
        .map(|n| n.to_string_lossy().into_owned())
        .unwrap_or_else(|| "output".to_owned());
    let temp = format!(".{name}.{}.{n}.tmp", std::process::id());
    match path.parent() {
        Some(dir) if !dir.as_os_str().is_empty() => dir.join(temp),
        _ => PathBuf::from(temp),
    }
}

/// Whether two paths name the same existing file (same device and inode on Unix; equal
/// canonical paths elsewhere), so that a command can refuse to write over its input. A path
/// that does not exist is not the same file as anything.
///
/// ```
/// let dir = tempfile::tempdir()?;
/// let a = dir.path().join("a.obj");
/// std::fs::write(&a, "v 0 0 0\n")?;
/// assert!(dg_mesh::io::is_same_file(&a, dir.path().join(".").join("a.obj")));
/// assert!(!dg_mesh::io::is_same_file(&a, dir.path().join("b.obj")));
/// # Ok::<(), std::io::Error>(())
/// ```
pub fn is_same_file(a: impl AsRef<Path>, b: impl AsRef<Path>) -> bool {
    let (Ok(ma), Ok(mb)) = (fs::metadata(a.as_ref()), fs::metadata(b.as_ref())) else {
        return false;
    };
    #[cfg(unix)]
    {
        use std::os::unix::fs::MetadataExt;
        ma.dev() == mb.dev() && ma.ino() == mb.ino()
    }
    #[cfg(not(unix))]
    {
        let _ = (ma, mb);
        match (fs::canonicalize(a.as_ref()), fs::canonicalize(b.as_ref())) {
            (Ok(x), Ok(y)) => x == y,
            _ => false,
        }
    }
}
