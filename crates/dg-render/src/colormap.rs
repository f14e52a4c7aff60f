//! Colour maps: the published viridis (sequential) and ColorBrewer RdBu (diverging) maps,
//! evaluated by the `colorous` crate.
//!
//! - **Sequential**: viridis (van der Walt, Smith and Firing, matplotlib 2015), dark purple
//!   `#440154` at `t = 0` to yellow `#fde725` at `t = 1`, lightness rising monotonically.
//! - **Diverging**: RdBu (Brewer, ColorBrewer 2.0) reversed so that negative values are blue
//!   and positive values red: `#053061` at `t = −1`, near-white `#f7f7f7` at 0, `#67001f` at
//!   `t = 1`; both halves lose lightness alike away from 0.
//!
//! Both are B-splines through the published colour tables (as in d3-scale-chromatic).

use crate::image::Rgb;

/// Which colour map to use.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ColourMap {
    /// Viridis, for unsigned quantities.
    Sequential,
    /// RdBu reversed (blue–white–red), centred at 0, for signed quantities.
    Diverging,
}

impl ColourMap {
    /// The colour at parameter `t`: `t ∈ [0, 1]` for [`ColourMap::Sequential`], `t ∈ [−1, 1]`
    /// for [`ColourMap::Diverging`] (0 is near-white). `t` is clamped to the range; NaN gives
    /// the middle of the range.
    pub fn colour(self, t: f64) -> Rgb {
        match self {
            ColourMap::Sequential => {
                let u = if t.is_nan() { 0.5 } else { t.clamp(0.0, 1.0) };
                colorous::VIRIDIS.eval_continuous(u).into_array()
            }
            ColourMap::Diverging => {
                let t = if t.is_nan() { 0.0 } else { t.clamp(-1.0, 1.0) };
                // RdBu runs from red (0) to blue (1).
                colorous::RED_BLUE
                    .eval_continuous(0.5 * (1.0 - t))
                    .into_array()
            }
        }
    }

    /// The colour at `t` (as in [`ColourMap::colour`]) in linear-light RGB, each channel in
    /// `[0, 1]`: what shading multiplies.
    pub fn linear(self, t: f64) -> [f64; 3] {
        self.colour(t).map(decode_srgb)
    }

    /// The range of the parameter `t`: `(0, 1)` or `(−1, 1)`.
    pub fn parameter_range(self) -> (f64, f64) {
        match self {
            ColourMap::Sequential => (0.0, 1.0),
            ColourMap::Diverging => (-1.0, 1.0),
        }
    }
}

/// Linear-light channel → 8-bit sRGB (the sRGB transfer function).
pub fn encode_srgb(x: f64) -> u8 {
    let x = x.clamp(0.0, 1.0);
    let v = if x <= 0.003_130_8 {
        12.92 * x
    } else {
        1.055 * x.powf(1.0 / 2.4) - 0.055
    };
    (v * 255.0).round().clamp(0.0, 255.0) as u8
}

/// 8-bit sRGB → linear-light channel (inverse of [`encode_srgb`] up to rounding).
pub fn decode_srgb(v: u8) -> f64 {
    let x = f64::from(v) / 255.0;
    if x <= 0.040_45 {
        x / 12.92
    } else {
        ((x + 0.055) / 1.055).powf(2.4)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn srgb_transfer_round_trips_every_byte() {
        for v in 0..=255u8 {
            assert_eq!(encode_srgb(decode_srgb(v)), v);
        }
    }

    #[test]
    fn parameters_are_clamped_and_nan_is_the_middle() {
        for m in [ColourMap::Sequential, ColourMap::Diverging] {
            let (lo, hi) = m.parameter_range();
            assert_eq!(m.colour(lo - 3.0), m.colour(lo));
            assert_eq!(m.colour(hi + 7.0), m.colour(hi));
            assert_eq!(m.colour(f64::NAN), m.colour(0.5 * (lo + hi)));
            assert_eq!(m.colour(f64::INFINITY), m.colour(hi));
        }
    }
}
