//! The colour bar: a vertical strip of the colour map with tick marks, numeric labels and the
//! quantity's name.

use crate::colormap::ColourMap;
use crate::font::{cap_height, draw_text, text_width};
use crate::image::{Image, Rgb};

/// Ticks at "nice" values `k·step` (step `1, 2` or `5 × 10^e`) inside `[lo, hi]`, aiming for
/// about `target` ticks. Returns `(ticks, step)`; `ticks` is empty only if the interval is not
/// finite or empty.
pub fn nice_ticks(lo: f64, hi: f64, target: usize) -> (Vec<f64>, f64) {
    if !(lo.is_finite() && hi.is_finite() && hi > lo) {
        return (Vec::new(), 0.0);
    }
    let raw = (hi - lo) / target.max(2) as f64;
    let mag = 10f64.powf(raw.log10().floor());
    let norm = raw / mag;
    let step = mag
        * if norm < 1.5 {
            1.0
        } else if norm < 3.5 {
            2.0
        } else if norm < 7.5 {
            5.0
        } else {
            10.0
        };
    let slack = 1e-9 * step;
    let first = ((lo - slack) / step).ceil() as i64;
    let last = ((hi + slack) / step).floor() as i64;
    let ticks = (first..=last)
        .map(|k| {
            let v = k as f64 * step;
            if v.abs() < slack { 0.0 } else { v }
        })
        .collect();
    (ticks, step)
}

/// Formats a tick value so that neighbouring ticks `step` apart are distinguishable: fixed
/// notation with just enough decimals for moderate magnitudes, otherwise `1.5e-3` style.
pub fn format_tick(value: f64, step: f64) -> String {
    if value == 0.0 {
        return "0".to_string();
    }
    let mag = value.abs().max(step.abs());
    let step_exp = step.abs().log10().floor() as i32;
    if (1e-3..1e5).contains(&mag) {
        let decimals = (-step_exp).max(0) as usize;
        format!("{value:.decimals$}")
    } else {
        let value_exp = value.abs().log10().floor() as i32;
        let digits = (value_exp - step_exp).clamp(0, 6) as usize;
        format!("{value:.digits$e}")
    }
}

/// Width of the panel reserved at the right of a `width`-pixel image for the colour bar.
pub fn panel_width(width: u32) -> u32 {
    (width / 7).max(90).min(width / 2)
}

/// Layout of the colour bar inside the image.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ColourBarLayout {
    /// Left edge of the colour strip.
    pub x0: i64,
    /// Top edge of the strip (the value `hi`).
    pub y0: i64,
    /// Width of the strip.
    pub width: i64,
    /// Height of the strip.
    pub height: i64,
    /// Font scale of the labels.
    pub font_scale: u32,
}

impl ColourBarLayout {
    /// The layout used for an image of the given size whose right `panel_width` pixels are
    /// reserved for the bar.
    pub fn for_image(width: u32, height: u32, panel_width: u32) -> Self {
        let font_scale = (height / 300).clamp(1, 4);
        let x0 = i64::from(width) - i64::from(panel_width) + i64::from(panel_width / 10);
        let y0 = i64::from(height) * 15 / 100;
        Self {
            x0,
            y0,
            width: i64::from((panel_width / 7).max(6)),
            height: (i64::from(height) * 70 / 100).max(2),
            font_scale,
        }
    }

    /// Row of the image at which value `v ∈ [lo, hi]` is drawn (`hi` at the top).
    pub fn row_of(&self, v: f64, lo: f64, hi: f64) -> f64 {
        let u = ((v - lo) / (hi - lo)).clamp(0.0, 1.0);
        self.y0 as f64 + (1.0 - u) * (self.height - 1) as f64
    }
}

/// Draws the colour bar for values `[lo, hi]` mapped by `map` (`to_parameter` turns a value
/// into the map's parameter), with ticks, labels and `title` above.
pub fn draw_colour_bar(
    image: &mut Image,
    layout: &ColourBarLayout,
    map: ColourMap,
    lo: f64,
    hi: f64,
    to_parameter: &dyn Fn(f64) -> f64,
    title: &str,
) {
    let ink: Rgb = [30, 30, 30];
    let l = layout;
    for row in 0..l.height {
        let u = 1.0 - row as f64 / (l.height - 1).max(1) as f64;
        let colour = map.colour(to_parameter(lo + u * (hi - lo)));
        image.fill_rect(l.x0, l.y0 + row, l.width, 1, colour);
    }
    // Frame.
    image.fill_rect(l.x0 - 1, l.y0 - 1, l.width + 2, 1, ink);
    image.fill_rect(l.x0 - 1, l.y0 + l.height, l.width + 2, 1, ink);
    image.fill_rect(l.x0 - 1, l.y0 - 1, 1, l.height + 2, ink);
    image.fill_rect(l.x0 + l.width, l.y0 - 1, 1, l.height + 2, ink);
    // Ticks and labels.
    let s = l.font_scale;
    let (ticks, step) = nice_ticks(lo, hi, 6);
    let tick_len = i64::from(3 * s);
    for t in ticks {
        let y = l.row_of(t, lo, hi).round() as i64;
        image.fill_rect(l.x0 + l.width, y, tick_len, i64::from(s), ink);
        let label = format_tick(t, step);
        let ty = y - i64::from(cap_height(s)) / 2;
        draw_text(
            image,
            &label,
            l.x0 + l.width + tick_len + i64::from(2 * s),
            ty,
            s,
            ink,
        );
    }
    // Title, centred over the strip and kept inside the image.
    if !title.is_empty() {
        let w = i64::from(text_width(title, s));
        let centre = l.x0 + l.width / 2;
        let max_x = i64::from(image.width()) - w - 2;
        let x = (centre - w / 2).min(max_x).max(0);
        let y = l.y0 - i64::from(cap_height(s)) - i64::from(5 * s);
        draw_text(image, title, x, y, s, ink);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ticks_are_nice_evenly_spaced_and_inside() {
        for (lo, hi) in [
            (0.0, 1.0),
            (-3.7, 12.2),
            (1e-6, 3e-6),
            (-1.0, 1.0),
            (1234.0, 98765.0),
        ] {
            let (ticks, step) = nice_ticks(lo, hi, 6);
            assert!(
                ticks.len() >= 3 && ticks.len() <= 12,
                "{lo}..{hi}: {ticks:?}"
            );
            let mantissa = step / 10f64.powf(step.log10().floor());
            assert!(
                [1.0, 2.0, 5.0].iter().any(|m| (mantissa - m).abs() < 1e-9),
                "step {step}"
            );
            for w in ticks.windows(2) {
                assert!(((w[1] - w[0]) - step).abs() <= 1e-9 * step);
            }
            for t in &ticks {
                assert!(*t >= lo - 1e-9 * step && *t <= hi + 1e-9 * step);
                assert!((t / step - (t / step).round()).abs() < 1e-6);
            }
        }
        assert!(nice_ticks(1.0, 1.0, 6).0.is_empty());
        assert!(nice_ticks(f64::NAN, 1.0, 6).0.is_empty());
    }

    #[test]
    fn tick_labels_parse_back_to_their_values() {
        for (lo, hi) in [
            (0.0, 1.0),
            (-3.7, 12.2),
            (1e-6, 3e-6),
            (-0.02, 0.03),
            (2e5, 9e5),
        ] {
            let (ticks, step) = nice_ticks(lo, hi, 6);
            let labels: Vec<String> = ticks.iter().map(|&t| format_tick(t, step)).collect();
            for (t, label) in ticks.iter().zip(&labels) {
                let back: f64 = label.parse().unwrap();
                assert!((back - t).abs() <= 1e-6 * step, "{t} -> {label}");
            }
            let unique: std::collections::HashSet<&String> = labels.iter().collect();
            assert_eq!(unique.len(), labels.len(), "{labels:?}");
        }
        assert_eq!(format_tick(0.0, 0.5), "0");
        assert_eq!(format_tick(-0.5, 0.5), "-0.5");
        assert_eq!(format_tick(20.0, 10.0), "20");
    }
}
