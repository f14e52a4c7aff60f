//! An RGB image buffer and its PNG encoding.

use std::io::Write;
use std::path::Path;

use crate::RenderError;

/// An 8-bit sRGB colour.
pub type Rgb = [u8; 3];

/// White, the background of every picture.
pub const WHITE: Rgb = [255, 255, 255];

/// An 8-bit RGB image, rows from top to bottom, pixels from left to right.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Image {
    width: u32,
    height: u32,
    data: Vec<u8>,
}

impl Image {
    /// A `width × height` image filled with `colour`.
    ///
    /// # Panics
    /// Like [`Vec::with_capacity`], if `3 · width · height` bytes overflow `usize` or cannot be
    /// allocated. [`render`](crate::render) and [`side_by_side`](crate::side_by_side) check
    /// their sizes against [`MAX_PIXELS`](crate::MAX_PIXELS) first.
    pub fn new(width: u32, height: u32, colour: Rgb) -> Self {
        let n = width as usize * height as usize;
        let mut data = Vec::with_capacity(3 * n);
        for _ in 0..n {
            data.extend_from_slice(&colour);
        }
        Self {
            width,
            height,
            data,
        }
    }

    /// Width in pixels.
    pub fn width(&self) -> u32 {
        self.width
    }

    /// Height in pixels.
    pub fn height(&self) -> u32 {
        self.height
    }

    /// The raw RGB bytes, `3 · width · height` of them, row-major from the top-left pixel.
    pub fn as_bytes(&self) -> &[u8] {
        &self.data
    }

    fn offset(&self, x: u32, y: u32) -> usize {
        3 * (y as usize * self.width as usize + x as usize)
    }

    /// The colour of pixel `(x, y)` (`x` to the right, `y` down).
    ///
    /// # Panics
    /// If the pixel is outside the image.
    pub fn pixel(&self, x: u32, y: u32) -> Rgb {
        assert!(
            x < self.width && y < self.height,
            "pixel ({x}, {y}) outside the image"
        );
        let o = self.offset(x, y);
        [self.data[o], self.data[o + 1], self.data[o + 2]]
    }

    /// Sets pixel `(x, y)`; pixels outside the image are ignored.
    pub fn set_pixel(&mut self, x: i64, y: i64, colour: Rgb) {
        if x < 0 || y < 0 || x >= i64::from(self.width) || y >= i64::from(self.height) {
            return;
        }
        let o = self.offset(x as u32, y as u32);
        self.data[o..o + 3].copy_from_slice(&colour);
    }

    /// Mixes `colour` into pixel `(x, y)` with opacity `alpha ∈ [0, 1]`: `(1−α)·old + α·colour`
    /// per channel (in the stored sRGB values). Pixels outside the image are ignored.
    pub fn blend_pixel(&mut self, x: i64, y: i64, colour: Rgb, alpha: f64) {
        if x < 0 || y < 0 || x >= i64::from(self.width) || y >= i64::from(self.height) {
            return;
        }
        let a = alpha.clamp(0.0, 1.0);
        let o = self.offset(x as u32, y as u32);
        for c in 0..3 {
            let old = f64::from(self.data[o + c]);
            let new = (1.0 - a) * old + a * f64::from(colour[c]);
            self.data[o + c] = new.round().clamp(0.0, 255.0) as u8;
        }
    }

    /// Fills the axis-aligned rectangle `[x0, x0+w) × [y0, y0+h)` (clipped to the image).
    pub fn fill_rect(&mut self, x0: i64, y0: i64, w: i64, h: i64, colour: Rgb) {
        let xs = x0.max(0)..x0.saturating_add(w).min(i64::from(self.width));
        for y in y0.max(0)..y0.saturating_add(h).min(i64::from(self.height)) {
            for x in xs.clone() {
                self.set_pixel(x, y, colour);
            }
        }
    }

    /// Copies `other` into this image with its top-left corner at `(x0, y0)`, clipped to this
    /// image.
    pub fn paste(&mut self, other: &Image, x0: u32, y0: u32) {
        let w = other.width.min(self.width.saturating_sub(x0)) as usize;
        if w == 0 {
            return;
        }
        for y in 0..other.height.min(self.height.saturating_sub(y0)) {
            let src = other.offset(0, y);
            let dst = self.offset(x0, y0 + y);
            self.data[dst..dst + 3 * w].copy_from_slice(&other.data[src..src + 3 * w]);
        }
    }

    /// Encodes the image as an 8-bit RGB PNG into `writer`.
    ///
    /// # Errors
    /// [`RenderError::Png`] if the encoder or the writer fails.
    pub fn encode_png<W: Write>(&self, writer: W) -> Result<(), RenderError> {
        let mut encoder = png::Encoder::new(writer, self.width, self.height);
        encoder.set_color(png::ColorType::Rgb);
        encoder.set_depth(png::BitDepth::Eight);
        encoder.set_source_srgb(png::SrgbRenderingIntent::Perceptual);
        let mut w = encoder.write_header()?;
        w.write_image_data(&self.data)?;
        w.finish()?;
        Ok(())
    }

    /// Writes the image as a PNG file.
    ///
    /// # Errors
    /// [`RenderError::Io`] if the file cannot be created or written, [`RenderError::Png`] if
    /// encoding fails.
    pub fn write_png(&self, path: &Path) -> Result<(), RenderError> {
        let io_err = |source| RenderError::Io {
            path: path.to_path_buf(),
            source,
        };
        let file = std::fs::File::create(path).map_err(io_err)?;
        let mut buf = std::io::BufWriter::new(file);
        self.encode_png(&mut buf)?;
        buf.flush().map_err(io_err)?;
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn png_round_trip_decodes_to_the_same_pixels() {
        let mut img = Image::new(7, 5, WHITE);
        img.set_pixel(3, 2, [10, 20, 30]);
        img.set_pixel(0, 4, [200, 0, 100]);
        let mut bytes = Vec::new();
        img.encode_png(&mut bytes).unwrap();
        let decoder = png::Decoder::new(std::io::Cursor::new(bytes));
        let mut reader = decoder.read_info().unwrap();
        let mut buf = vec![0; reader.output_buffer_size().unwrap()];
        let info = reader.next_frame(&mut buf).unwrap();
        assert_eq!((info.width, info.height), (7, 5));
        assert_eq!(info.color_type, png::ColorType::Rgb);
        assert_eq!(&buf[..info.buffer_size()], img.as_bytes());
    }

    #[test]
    fn blending_interpolates_and_clips() {
        let mut img = Image::new(2, 2, [0, 0, 0]);
        img.blend_pixel(1, 1, [200, 100, 50], 0.5);
        assert_eq!(img.pixel(1, 1), [100, 50, 25]);
        img.blend_pixel(5, 5, [1, 1, 1], 1.0); // outside: ignored
        // Clipped without overflow.
        img.fill_rect(-5, 1, i64::MAX, i64::MAX, [7, 7, 7]);
        img.fill_rect(i64::MAX - 1, 0, i64::MAX, 1, [9, 9, 9]);
        assert_eq!(img.pixel(0, 1), [7, 7, 7]);
        assert_eq!(img.pixel(1, 1), [7, 7, 7]);
        img.set_pixel(-1, 0, [1, 1, 1]);
        assert_eq!(img.pixel(0, 0), [0, 0, 0]);
    }

    #[test]
    fn pasting_copies_the_overlap_and_clips_the_rest() {
        let mut img = Image::new(4, 3, WHITE);
        let mut patch = Image::new(3, 3, [9, 9, 9]);
        patch.set_pixel(0, 0, [1, 2, 3]);
        img.paste(&patch, 2, 1);
        assert_eq!(img.pixel(2, 1), [1, 2, 3]);
        assert_eq!(img.pixel(3, 2), [9, 9, 9]);
        assert_eq!(img.pixel(1, 1), WHITE);
        assert_eq!(img.pixel(3, 0), WHITE);
        img.paste(&patch, 10, 10); // entirely outside: nothing happens
        img.paste(&patch, 10, 0);
        img.paste(&patch, 0, 10);
        img.paste(&patch, 0, 0);
        assert_eq!(img.pixel(0, 0), [1, 2, 3]);
    }
}
