//! Figures of several pictures: panels side by side, each with a title above it.

use crate::font::{cap_height, draw_text, text_width};
use crate::image::{Image, Rgb, WHITE};
use crate::{MAX_IMAGE_SIDE, MAX_PIXELS, RenderError};

/// Font scale of panel titles.
const TITLE_SCALE: u32 = 2;
/// Space above and below a title, in pixels.
const TITLE_PAD: u32 = 6;
const TITLE_INK: Rgb = [20, 20, 20];

/// Places `panels` left to right on a white background, each under its title (centred over
/// the panel); panels of different heights are aligned at the top. No panels give a 1-pixel
/// wide strip of title height.
///
/// # Errors
/// [`RenderError::BadImageSize`] if the figure would exceed [`MAX_IMAGE_SIDE`] on a side or
/// [`MAX_PIXELS`] in all.
///
/// # Example
/// ```
/// use dg_render::{Image, WHITE, side_by_side};
/// let red = Image::new(30, 20, [255, 0, 0]);
/// let blue = Image::new(40, 10, [0, 0, 255]);
/// let figure = side_by_side(&[("a", red), ("b", blue)])?;
/// assert_eq!(figure.width(), 70);
/// let top = figure.height() - 20; // the title band is above the panels
/// assert_eq!(figure.pixel(0, top), [255, 0, 0]);
/// assert_eq!(figure.pixel(30, top), [0, 0, 255]);
/// assert_eq!(figure.pixel(30, top + 10), WHITE); // below the shorter panel
/// # Ok::<(), dg_render::RenderError>(())
/// ```
pub fn side_by_side<S: AsRef<str>>(panels: &[(S, Image)]) -> Result<Image, RenderError> {
    let title_height = cap_height(TITLE_SCALE) + 2 * TITLE_PAD;
    let width: u64 = panels.iter().map(|(_, i)| u64::from(i.width())).sum();
    let height = panels.iter().map(|(_, i)| i.height()).max().unwrap_or(1);
    let height = u64::from(height) + u64::from(title_height);
    let (Ok(w), Ok(h)) = (u32::try_from(width.max(1)), u32::try_from(height)) else {
        return Err(too_large(width, height));
    };
    if w > MAX_IMAGE_SIDE || h > MAX_IMAGE_SIDE || width * height > MAX_PIXELS {
        return Err(too_large(width, height));
    }
    let mut out = Image::new(w, h, WHITE);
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
    Ok(out)
}

fn too_large(width: u64, height: u64) -> RenderError {
    RenderError::BadImageSize {
        width: u32::try_from(width).unwrap_or(u32::MAX),
        height: u32::try_from(height).unwrap_or(u32::MAX),
        max: MAX_IMAGE_SIDE,
        max_pixels: MAX_PIXELS,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn figures_beyond_the_size_limits_are_errors() {
        let wide = Image::new(MAX_IMAGE_SIDE / 2 + 1, 1, WHITE);
        let panels = [("", wide.clone()), ("", wide)];
        assert!(matches!(
            side_by_side(&panels),
            Err(RenderError::BadImageSize { .. })
        ));
        let none: [(&str, Image); 0] = [];
        let strip = side_by_side(&none).unwrap();
        assert_eq!(strip.width(), 1);
    }
}
