//! Figures of several pictures: panels side by side, each with a title above it.

use crate::font::{cap_height, draw_text, text_width};
use crate::image::{Image, Rgb, WHITE};

/// Font scale of panel titles.
const TITLE_SCALE: u32 = 2;
/// Space above and below a title, in pixels.
const TITLE_PAD: u32 = 6;
const TITLE_INK: Rgb = [20, 20, 20];

/// Places `panels` left to right on a white background, each under its title (centred over
/// the panel); panels of different heights are aligned at the top. No panels give a 1-pixel
/// wide strip of title height.
///
/// # Example
/// ```
/// use dg_render::{Image, WHITE, side_by_side};
/// let red = Image::new(30, 20, [255, 0, 0]);
/// let blue = Image::new(40, 10, [0, 0, 255]);
/// let figure = side_by_side(&[("a", red), ("b", blue)]);
/// assert_eq!(figure.width(), 70);
/// let top = figure.height() - 20; // the title band is above the panels
/// assert_eq!(figure.pixel(0, top), [255, 0, 0]);
/// assert_eq!(figure.pixel(30, top), [0, 0, 255]);
/// assert_eq!(figure.pixel(30, top + 10), WHITE); // below the shorter panel
/// ```
pub fn side_by_side<S: AsRef<str>>(panels: &[(S, Image)]) -> Image {
    let title_height = cap_height(TITLE_SCALE) + 2 * TITLE_PAD;
    let width: u32 = panels.iter().map(|(_, i)| i.width()).sum();
    let height = panels.iter().map(|(_, i)| i.height()).max().unwrap_or(1) + title_height;
    let mut out = Image::new(width.max(1), height, WHITE);
    let mut x0 = 0;
    for (title, image) in panels {
        let title = title.as_ref();
        let free = i64::from(image.width()) - i64::from(text_width(title, TITLE_SCALE));
        let tx = (i64::from(x0) + free / 2).max(0);
        draw_text(
            &mut out,
            title,
            tx,
            i64::from(TITLE_PAD),
            TITLE_SCALE,
            TITLE_INK,
        );
        out.paste(image, x0, title_height);
        x0 += image.width();
    }
    out
}
