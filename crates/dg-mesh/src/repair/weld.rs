//! Welding coincident vertices: exact (bit-equal coordinates) or within a relative tolerance.

use std::collections::HashMap;

use super::options::Weld;

/// For every input vertex, the input vertex it is welded to (its class representative, the
/// smallest index of the class; itself when not welded).
pub(crate) fn weld(points: &[[f64; 3]], weld: Weld) -> Vec<u32> {
    match weld {
        Weld::None => (0..points.len() as u32).collect(),
        Weld::Exact => exact(points),
        Weld::Relative(rel) => {
            let (lo, hi) = bounds(points);
            // The diagonal, computed on halved extents so it cannot overflow.
            let half = [0, 1, 2].map(|k| 0.5 * hi[k] - 0.5 * lo[k]);
            let diag = 2.0 * (half[0].hypot(half[1])).hypot(half[2]);
            let tol = rel * diag;
            if tol > 0.0 && tol.is_finite() {
                within(points, lo, tol)
            } else {
                exact(points)
            }
        }
    }
}

fn bounds(points: &[[f64; 3]]) -> ([f64; 3], [f64; 3]) {
    let mut lo = [f64::INFINITY; 3];
    let mut hi = [f64::NEG_INFINITY; 3];
    for p in points {
        for k in 0..3 {
            lo[k] = lo[k].min(p[k]);
            hi[k] = hi[k].max(p[k]);
        }
    }
    (lo, hi)
}

fn exact(points: &[[f64; 3]]) -> Vec<u32> {
    let mut seen: HashMap<[u64; 3], u32> = HashMap::with_capacity(points.len());
    points
        .iter()
        .enumerate()
        .map(|(i, p)| {
            *seen
                .entry(p.map(|c| (c + 0.0).to_bits()))
                .or_insert(i as u32)
        })
        .collect()
}

fn within(points: &[[f64; 3]], lo: [f64; 3], tol: f64) -> Vec<u32> {
    let cell = |p: &[f64; 3]| [0, 1, 2].map(|k| ((p[k] - lo[k]) / tol).floor() as i64);
    let mut grid: HashMap<[i64; 3], Vec<u32>> = HashMap::new();
    let mut rep = Vec::with_capacity(points.len());
    for (i, p) in points.iter().enumerate() {
        let c = cell(p);
        let mut found: Option<u32> = None;
        for dx in -1..=1i64 {
            for dy in -1..=1i64 {
                for dz in -1..=1i64 {
                    let key = [
                        c[0].saturating_add(dx),
                        c[1].saturating_add(dy),
                        c[2].saturating_add(dz),
                    ];
                    if let Some(list) = grid.get(&key) {
                        for &j in list {
                            let q = &points[j as usize];
                            // Distance on scaled differences (no overflow or underflow).
                            let d = [0, 1, 2].map(|k| (p[k] - q[k]) / tol);
                            if d[0] * d[0] + d[1] * d[1] + d[2] * d[2] <= 1.0
                                && found.is_none_or(|f| j < f)
                            {
                                found = Some(j);
                            }
                        }
                    }
                }
            }
        }
        match found {
            Some(j) => rep.push(j),
            None => {
                grid.entry(c).or_default().push(i as u32);
                rep.push(i as u32);
            }
        }
    }
    rep
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn exact_welding_merges_signed_zeros_only() {
        let p = [[0.0, 0.0, 0.0], [-0.0, 0.0, 0.0], [1e-300, 0.0, 0.0]];
        assert_eq!(weld(&p, Weld::Exact), vec![0, 0, 2]);
        assert_eq!(weld(&p, Weld::None), vec![0, 1, 2]);
    }

    #[test]
    fn relative_welding_is_scale_invariant_and_does_not_chain() {
        for s in [1e-100, 1.0, 1e100] {
            let p: Vec<[f64; 3]> = [
                [0.0, 0.0, 0.0],
                [0.6e-3, 0.0, 0.0],
                [1.2e-3, 0.0, 0.0],
                [1.0, 1.0, 1.0],
            ]
            .iter()
            .map(|q| q.map(|c| c * s))
            .collect();
            // Tolerance 1e-3 of the diagonal √3: 1.73e-3 — vertex 2 is within reach of 0.
            assert_eq!(weld(&p, Weld::Relative(1e-3)), vec![0, 0, 0, 3]);
            // 4e-4 · √3 = 6.9e-4: 1 joins 0, 2 is 1.2e-3 from 0 and starts its own class.
            assert_eq!(weld(&p, Weld::Relative(4e-4)), vec![0, 0, 2, 3]);
        }
    }
}
