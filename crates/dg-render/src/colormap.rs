//! Colour maps: a perceptual sequential map and a blue–white–red diverging map.
//!
//! Both are built here from a handful of control points in the OKLab colour space
//! (B. Ottosson, "A perceptual color space for image processing", 2020), whose lightness `L`
//! is close to perceived lightness:
//!
//! - **Sequential** (viridis-like, for unsigned quantities such as a distance): lightness rises
//!   linearly in `t`, `L(t) = 0.30 + 0.63·t`, while the hue `h` (OKLCh, degrees) turns from
//!   purple through blue, teal and green to yellow and the chroma `C` follows a few control
//!   points (table below), linearly interpolated.
//!
//!   | t | 0 | 0.25 | 0.5 | 0.75 | 1 |
//!   |---|---|---|---|---|---|
//!   | h | 305 | 262 | 205 | 148 | 103 |
//!   | C | 0.12 | 0.11 | 0.095 | 0.14 | 0.175 |
//!
//! - **Diverging** (for signed quantities, centred at 0): white (`L = 0.97`) at 0, lightness
//!   falling linearly in `|t|` to `L = 0.50` at both ends, blue (h = 262°) for negative and red
//!   (h = 28°) for positive values; chroma rises linearly from 0 to 0.15.
//!
//! Colours outside the sRGB gamut keep their lightness and hue and lose chroma (bisection), so
//! the lightness ramp stays exact. The maps are tabulated once with [`TABLE_SIZE`] entries.

use std::sync::OnceLock;

use super::image::Rgb;

/// Number of entries of each tabulated map.
pub const TABLE_SIZE: usize = 1024;

/// Which colour map to use.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ColourMap {
    /// Perceptual sequential map, for unsigned quantities.
    Sequential,
    /// Blue–white–red map centred at 0, for signed quantities.
    Diverging,
}

impl ColourMap {
    /// The colour at parameter `t`: `t ∈ [0, 1]` for [`ColourMap::Sequential`], `t ∈ [−1, 1]`
    /// for [`ColourMap::Diverging`] (0 is white). `t` is clamped to the range; NaN gives the
    /// middle of the range.
    pub fn colour(self, t: f64) -> Rgb {
        let lin = self.linear(t);
        [
            encode_srgb(lin[0]),
            encode_srgb(lin[1]),
            encode_srgb(lin[2]),
        ]
    }

    /// The colour at `t` (as in [`ColourMap::colour`]) in linear-light RGB, each channel in `[0, 1]`.
    pub fn linear(self, t: f64) -> [f64; 3] {
        let (table, u) = match self {
            ColourMap::Sequential => (sequential_table(), if t.is_nan() { 0.5 } else { t }),
            ColourMap::Diverging => (
                diverging_table(),
                if t.is_nan() { 0.5 } else { 0.5 * (t + 1.0) },
            ),
        };
        let x = u.clamp(0.0, 1.0) * (TABLE_SIZE - 1) as f64;
        let i = (x.floor() as usize).min(TABLE_SIZE - 2);
        let w = x - i as f64;
        let (a, b) = (table[i], table[i + 1]);
        [
            a[0] + w * (b[0] - a[0]),
            a[1] + w * (b[1] - a[1]),
            a[2] + w * (b[2] - a[2]),
        ]
    }

    /// The range of the parameter `t`: `(0, 1)` or `(−1, 1)`.
    pub fn parameter_range(self) -> (f64, f64) {
        match self {
            ColourMap::Sequential => (0.0, 1.0),
            ColourMap::Diverging => (-1.0, 1.0),
        }
    }
}

/// Sequential map in OKLCh: `(L, C, h)` at `t ∈ [0, 1]`.
fn sequential_lch(t: f64) -> [f64; 3] {
    const T: [f64; 5] = [0.0, 0.25, 0.5, 0.75, 1.0];
    const H: [f64; 5] = [305.0, 262.0, 205.0, 148.0, 103.0];
    const C: [f64; 5] = [0.12, 0.11, 0.095, 0.14, 0.175];
    let t = t.clamp(0.0, 1.0);
    let k = ((t * 4.0).floor() as usize).min(3);
    let w = (t - T[k]) / (T[k + 1] - T[k]);
    let h = H[k] + w * (H[k + 1] - H[k]);
    let c = C[k] + w * (C[k + 1] - C[k]);
    [0.30 + 0.63 * t, c, h]
}

/// Diverging map in OKLCh at `t ∈ [−1, 1]`.
fn diverging_lch(t: f64) -> [f64; 3] {
    let t = t.clamp(-1.0, 1.0);
    let a = t.abs();
    let h = if t < 0.0 { 262.0 } else { 28.0 };
    [0.97 - 0.47 * a, 0.15 * a, h]
}

fn sequential_table() -> &'static [[f64; 3]] {
    static TABLE: OnceLock<Vec<[f64; 3]>> = OnceLock::new();
    TABLE.get_or_init(|| {
        (0..TABLE_SIZE)
            .map(|i| lch_to_linear_in_gamut(sequential_lch(i as f64 / (TABLE_SIZE - 1) as f64)))
            .collect()
    })
}

fn diverging_table() -> &'static [[f64; 3]] {
    static TABLE: OnceLock<Vec<[f64; 3]>> = OnceLock::new();
    TABLE.get_or_init(|| {
        (0..TABLE_SIZE)
            .map(|i| {
                let u = i as f64 / (TABLE_SIZE - 1) as f64;
                lch_to_linear_in_gamut(diverging_lch(2.0 * u - 1.0))
            })
            .collect()
    })
}

/// OKLCh → linear sRGB, reducing the chroma by bisection until the colour is in gamut.
fn lch_to_linear_in_gamut([l, c, h]: [f64; 3]) -> [f64; 3] {
    let (sin_h, cos_h) = h.to_radians().sin_cos();
    let at = |chroma: f64| oklab_to_linear_srgb([l, chroma * cos_h, chroma * sin_h]);
    let inside = |rgb: [f64; 3]| rgb.iter().all(|&x| (-1e-9..=1.0 + 1e-9).contains(&x));
    let full = at(c);
    if inside(full) {
        return full.map(|x| x.clamp(0.0, 1.0));
    }
    let (mut lo, mut hi) = (0.0, c);
    for _ in 0..40 {
        let mid = 0.5 * (lo + hi);
        if inside(at(mid)) {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    at(lo).map(|x| x.clamp(0.0, 1.0))
}

/// OKLab → linear sRGB (Ottosson 2020).
pub fn oklab_to_linear_srgb([l, a, b]: [f64; 3]) -> [f64; 3] {
    let l_ = l + 0.396_337_777_4 * a + 0.215_803_757_3 * b;
    let m_ = l - 0.105_561_345_8 * a - 0.063_854_172_8 * b;
    let s_ = l - 0.089_484_177_5 * a - 1.291_485_548_0 * b;
    let (l3, m3, s3) = (l_ * l_ * l_, m_ * m_ * m_, s_ * s_ * s_);
    [
        4.076_741_662_1 * l3 - 3.307_711_591_3 * m3 + 0.230_969_929_2 * s3,
        -1.268_438_004_6 * l3 + 2.609_757_401_1 * m3 - 0.341_319_396_5 * s3,
        -0.004_196_086_3 * l3 - 0.703_418_614_7 * m3 + 1.707_614_701_0 * s3,
    ]
}

/// Linear sRGB → OKLab (Ottosson 2020); the inverse of [`oklab_to_linear_srgb`].
pub fn linear_srgb_to_oklab([r, g, b]: [f64; 3]) -> [f64; 3] {
    let l = 0.412_221_470_8 * r + 0.536_332_536_3 * g + 0.051_445_992_9 * b;
    let m = 0.211_903_498_2 * r + 0.680_699_545_1 * g + 0.107_396_956_6 * b;
    let s = 0.088_302_461_9 * r + 0.281_718_837_6 * g + 0.629_978_700_5 * b;
    let (l_, m_, s_) = (l.cbrt(), m.cbrt(), s.cbrt());
    [
        0.210_454_255_3 * l_ + 0.793_617_785_0 * m_ - 0.004_072_046_8 * s_,
        1.977_998_495_1 * l_ - 2.428_592_205_0 * m_ + 0.450_593_709_9 * s_,
        0.025_904_037_1 * l_ + 0.782_771_766_2 * m_ - 0.808_675_766_0 * s_,
    ]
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

    fn lightness(c: Rgb) -> f64 {
        linear_srgb_to_oklab(c.map(decode_srgb))[0]
    }

    #[test]
    fn oklab_round_trip_is_identity() {
        for rgb in [
            [0.2, 0.5, 0.9],
            [1.0, 1.0, 1.0],
            [0.0, 0.0, 0.0],
            [0.7, 0.1, 0.3],
        ] {
            let back = oklab_to_linear_srgb(linear_srgb_to_oklab(rgb));
            for c in 0..3 {
                // The published coefficients have 10 digits; the forward and inverse matrices
                // are mutual inverses to about 1e-7.
                assert!((back[c] - rgb[c]).abs() < 1e-6, "{rgb:?} -> {back:?}");
            }
        }
        // White has L = 1 and no chroma.
        let w = linear_srgb_to_oklab([1.0, 1.0, 1.0]);
        assert!((w[0] - 1.0).abs() < 1e-6 && w[1].abs() < 1e-6 && w[2].abs() < 1e-6);
    }

    #[test]
    fn white_maps_to_unit_cone_responses() {
        // Each row of the linear-sRGB → LMS matrix sums to 1 (white has l = m = s = 1).
        let [l, a, b] = linear_srgb_to_oklab([1.0, 1.0, 1.0]);
        let back = oklab_to_linear_srgb([l, a, b]);
        assert!(back.iter().all(|x| (x - 1.0).abs() < 1e-6), "{back:?}");
    }

    #[test]
    fn srgb_transfer_round_trips_every_byte() {
        for v in 0..=255u8 {
            assert_eq!(encode_srgb(decode_srgb(v)), v);
        }
    }

    #[test]
    fn sequential_lightness_increases_linearly() {
        // Gamut clipping keeps L, so the 8-bit colours follow L(t) = 0.30 + 0.63 t up to the
        // quantisation of 8 bits (one step of 1/255 in sRGB is < 0.01 in L).
        let mut prev = -1.0;
        for i in 0..=50 {
            let t = i as f64 / 50.0;
            let l = lightness(ColourMap::Sequential.colour(t));
            assert!((l - (0.30 + 0.63 * t)).abs() < 0.01, "t = {t}: L = {l}");
            assert!(l > prev, "lightness not increasing at t = {t}");
            prev = l;
        }
    }

    #[test]
    fn sequential_runs_from_dark_purple_to_light_yellow() {
        let [r0, g0, b0] = ColourMap::Sequential.colour(0.0);
        assert!(
            b0 > g0 && r0 > g0,
            "start should be purple: {:?}",
            (r0, g0, b0)
        );
        let [r1, g1, b1] = ColourMap::Sequential.colour(1.0);
        assert!(
            r1 > b1 && g1 > b1,
            "end should be yellow: {:?}",
            (r1, g1, b1)
        );
    }

    #[test]
    fn diverging_is_white_at_zero_and_symmetric_in_lightness() {
        let w = ColourMap::Diverging.colour(0.0);
        assert!(w.iter().all(|&c| c >= 245), "{w:?}");
        for i in 1..=20 {
            let t = i as f64 / 20.0;
            let (pos, neg) = (
                ColourMap::Diverging.colour(t),
                ColourMap::Diverging.colour(-t),
            );
            assert!((lightness(pos) - lightness(neg)).abs() < 0.01, "t = {t}");
            assert!(pos[0] > pos[2], "positive should be red: {pos:?}");
            assert!(neg[2] > neg[0], "negative should be blue: {neg:?}");
        }
    }

    #[test]
    fn parameters_are_clamped_and_nan_is_the_middle() {
        let m = ColourMap::Sequential;
        assert_eq!(m.colour(-3.0), m.colour(0.0));
        assert_eq!(m.colour(7.0), m.colour(1.0));
        assert_eq!(m.colour(f64::NAN), m.colour(0.5));
        assert_eq!(
            ColourMap::Diverging.colour(f64::NAN),
            ColourMap::Diverging.colour(0.0)
        );
    }
}
