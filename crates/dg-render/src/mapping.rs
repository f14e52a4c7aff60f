//! From values to the colour map's parameter: the range, and the automatic choice of map.

use crate::colormap::ColourMap;
use crate::options::{ColourMapChoice, RenderOptions};
use crate::{RenderError, SIGN_NOISE};

/// A colour map with the value range it shows.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Mapping {
    pub map: ColourMap,
    pub lo: f64,
    pub hi: f64,
}

impl Mapping {
    /// The map's parameter of value `v`.
    pub fn parameter(&self, v: f64) -> f64 {
        match self.map {
            ColourMap::Sequential => (v - self.lo) / (self.hi - self.lo),
            ColourMap::Diverging => v / self.hi,
        }
    }

    /// The range and map for `values` under `options`: the requested range or that of the
    /// finite values (widened when it is a single value), made symmetric for the diverging map.
    pub fn choose(values: &[f64], options: &RenderOptions) -> Result<Self, RenderError> {
        let (lo, hi) = match options.range {
            Some((lo, hi)) => {
                if !(lo.is_finite() && hi.is_finite() && lo < hi) {
                    return Err(RenderError::BadRange { lo, hi });
                }
                (lo, hi)
            }
            None => {
                let finite = values.iter().copied().filter(|v| v.is_finite());
                let (lo, hi) = finite.fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), v| {
                    (a.min(v), b.max(v))
                });
                if lo > hi {
                    (0.0, 1.0)
                } else if lo == hi {
                    let d = if lo == 0.0 { 1.0 } else { 0.5 * lo.abs() };
                    (lo - d, hi + d)
                } else {
                    (lo, hi)
                }
            }
        };
        // Both signs beyond round-off: a field that is 0 at one end of its range and computed
        // with a rounding error of 1e-17 there is still one-signed.
        let noise = SIGN_NOISE * lo.abs().max(hi.abs());
        let map = match options.colour_map {
            ColourMapChoice::Sequential => ColourMap::Sequential,
            ColourMapChoice::Diverging => ColourMap::Diverging,
            ColourMapChoice::Auto if lo < -noise && hi > noise => ColourMap::Diverging,
            ColourMapChoice::Auto => ColourMap::Sequential,
        };
        Ok(match map {
            ColourMap::Sequential => Self { map, lo, hi },
            ColourMap::Diverging => {
                let m = lo.abs().max(hi.abs());
                Self { map, lo: -m, hi: m }
            }
        })
    }
}
