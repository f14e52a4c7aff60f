//! The window algebra: pure functions of windows in the frame of one half-edge.
//!
//! A window lives on half-edge `h` and waits to cross the face of `h`. In the frame of `h`
//! (start `(0,0)`, end `(L,0)`, opposite corner `c = (cx, cy)`, `cy >= 0`) it holds an
//! interval `[b0, b1]` of the edge, the unfolded image `s = (sx, sy)`, `sy <= 0`, of its
//! (pseudo-)source and the distance `σ` of that source: `D(x) = σ + |x - s|`.
//!
//! Differences of two such distances are formed without cancellation: `|x - a| - |x - b| =
//! (b - a)·((x - a) + (x - b)) / (|x - a| + |x - b|)`, and the quadratic whose roots are the
//! ties of two windows has its coefficients in factored form, then its roots are polished by
//! Newton steps on that accurate difference. Far from the source (`|s| ≫ L`) the squares
//! `|s|²` carry no information at the scale of the edge; these forms keep the relative
//! tolerances meaningful there.

use dg_core::{Real, lit};

use crate::geometry::NONE;

/// A window (see the [module docs](self)).
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct Window<T> {
    pub b0: T,
    pub b1: T,
    pub sx: T,
    pub sy: T,
    pub sigma: T,
    pub he: u32,
    pub id: u32,
}

impl<T: Real> Window<T> {
    /// A window with the given interval, source image and source distance on half-edge `he`.
    #[inline(always)]
    pub fn new(he: u32, b0: T, b1: T, sx: T, sy: T, sigma: T) -> Self {
        Self {
            b0,
            b1,
            sx,
            sy,
            sigma,
            he,
            id: NONE,
        }
    }

    /// `D(x) = σ + |x - s|`.
    #[inline(always)]
    pub fn dist_at(&self, x: T) -> T {
        let dx = x - self.sx;
        self.sigma + (dx * dx + self.sy * self.sy).sqrt()
    }

    /// Tolerance of "a ray of the window reaches this end of the edge (or the opposite
    /// corner)": `rel` times the edge length `l` plus the size of the source image. The
    /// rounding of an unfolded source grows with its distance (each unfolding rotates it),
    /// so far from the source (a 1 × 10000 strip) an edge-relative tolerance alone loses the
    /// rays that graze a vertex. Admitting a ray at an offset `δ` changes the distance it
    /// carries only by `O(δ² / l)`.
    #[inline(always)]
    pub fn reach_tol(&self, rel: T, l: T) -> T {
        rel * (l + self.sx.abs() + self.sy.abs())
    }

    /// Smallest distance on the interval ([`trim_by_endpoints`] returns it).
    #[cfg(test)]
    pub fn min_dist(&self) -> T {
        self.dist_at(self.sx.max(self.b0).min(self.b1))
    }

    /// Where the ray from the source to the point `(qx, qy)` (`qy >= 0`) crosses the edge
    /// (the line `y = 0`); `qx` if the point is on the edge.
    #[inline(always)]
    pub fn crossing(&self, qx: T, qy: T) -> T {
        let den = qy - self.sy;
        if den > T::zero() {
            self.sx + (qx - self.sx) * (-self.sy) / den
        } else {
            qx
        }
    }

    /// Distance carried to the point `(qx, qy)` of the face.
    #[inline(always)]
    pub fn dist_to(&self, qx: T, qy: T) -> T {
        self.sigma + dist2([qx, qy], [self.sx, self.sy])
    }
}

/// `x`, or `hi` if `x` is larger or NaN. (One `minsd`: `f64::min` also guards a NaN `hi`,
/// which costs four more instructions on every clamp of the hot path.)
#[inline(always)]
pub(crate) fn at_most<T: Real>(x: T, hi: T) -> T {
    if x < hi { x } else { hi }
}

/// `x`, or `lo` if `x` is smaller or NaN (see [`at_most`]).
#[inline(always)]
pub(crate) fn at_least<T: Real>(x: T, lo: T) -> T {
    if x > lo { x } else { lo }
}

/// Euclidean distance of two points of the plane.
#[inline(always)]
pub(crate) fn dist2<T: Real>(a: [T; 2], b: [T; 2]) -> T {
    let dx = a[0] - b[0];
    let dy = a[1] - b[1];
    (dx * dx + dy * dy).sqrt()
}

/// `D_b(x) - D_a(x)` without cancellation of the large terms.
#[inline]
pub(crate) fn diff_at<T: Real>(a: &Window<T>, b: &Window<T>, x: T) -> T {
    let ra = dist2([x, T::zero()], [a.sx, a.sy]);
    let rb = dist2([x, T::zero()], [b.sx, b.sy]);
    diff_with(a, b, x, ra, rb)
}

/// `D_b(x) - D_a(x) = k + num / sum` (see [`diff_with`]), kept as a fraction so that its
/// comparisons with a bound need no division.
#[derive(Clone, Copy)]
struct Difference<T> {
    k: T,
    num: T,
    sum: T,
}

impl<T: Real> Difference<T> {
    #[inline(always)]
    fn new(a: &Window<T>, b: &Window<T>, x: T, ra: T, rb: T) -> Self {
        Self {
            k: b.sigma - a.sigma,
            // rb² - ra² = (xb - xa)·(xb + xa) with xb - xa = a.s - b.s.
            num: (a.sx - b.sx) * ((x - b.sx) + (x - a.sx)) + (a.sy - b.sy) * (-b.sy - a.sy),
            sum: ra + rb,
        }
    }

    /// `diff_with`'s value.
    #[inline(always)]
    fn value(&self) -> T {
        if self.sum > T::zero() {
            self.k + self.num / self.sum
        } else {
            self.k
        }
    }

    /// Whether the value exceeds `t`.
    #[inline(always)]
    fn above(&self, t: T) -> bool {
        if self.sum > T::zero() {
            self.num > (t - self.k) * self.sum
        } else {
            self.k > t
        }
    }

    /// Whether the value is below `t`.
    #[inline(always)]
    fn below(&self, t: T) -> bool {
        if self.sum > T::zero() {
            self.num < (t - self.k) * self.sum
        } else {
            self.k < t
        }
    }
}

/// [`diff_at`] with the distances `ra = |x - a.s|`, `rb = |x - b.s|` already known.
#[inline(always)]
fn diff_with<T: Real>(a: &Window<T>, b: &Window<T>, x: T, ra: T, rb: T) -> T {
    Difference::new(a, b, x, ra, rb).value()
}

/// Trims `w` against the walks from the endpoints of its edge of length `l`, whose
/// distances are `dp` (start) and `dq` (end); the smallest distance on what is left
/// ([`Window::min_dist`]), or `None` if nothing is left (or less than the minimum width).
///
/// `P` beats `x` iff `dp + x < D(x)`, and `D(x) - x` is non-increasing, so `P`'s advantage
/// is smallest at `b1`; `Q` beats `x` iff `dq + (L - x) < D(x)` and `D(x) + x` is
/// non-decreasing. The boundary of the beaten end piece solves a linear equation.
/// (Comparisons with an infinite endpoint distance are false.)
#[inline]
pub(crate) fn trim_by_endpoints<T: Real>(
    w: &mut Window<T>,
    l: T,
    dp: T,
    dq: T,
    tol: T,
) -> Option<T> {
    let d1 = w.dist_at(w.b1);
    if dp + w.b1 < d1 - tol {
        return None;
    }
    let d0 = w.dist_at(w.b0);
    if dq + (l - w.b0) < d0 - tol {
        return None;
    }
    let two = two::<T>();
    let (b0, b1) = (w.b0, w.b1);
    if dp + w.b0 < d0 - tol {
        // dp + x = σ + |x - s|  <=>  x = (|s|² - c²) / (2 (c + sx)), c = dp - σ.
        let c = dp - w.sigma;
        let den = (c + w.sx) * two;
        if den.abs() > T::zero() {
            let r = dist2([w.sx, w.sy], [T::zero(), T::zero()]);
            let x = (r - c) * (r + c) / den;
            if x.is_finite() {
                w.b0 = at_most(at_least(x, w.b0), w.b1);
                // D(b0) = dp + b0 at the new end.
                if dq + (l - w.b0) < dp + w.b0 - tol {
                    return None;
                }
            }
        }
    }
    if dq + (l - w.b1) < d1 - tol {
        let c = dq - w.sigma;
        let sxm = l - w.sx;
        let den = (c + sxm) * two;
        if den.abs() > T::zero() {
            let r = dist2([sxm, w.sy], [T::zero(), T::zero()]);
            let y = (r - c) * (r + c) / den;
            if y.is_finite() {
                w.b1 = at_most(at_least(l - y, w.b0), w.b1);
                if dp + w.b1 < dq + (l - w.b1) - tol {
                    return None;
                }
            }
        }
    }
    if w.b1 - w.b0 <= min_width(tol) {
        return None;
    }
    // The end distances already known stand in for `min_dist` (the same values).
    Some(if w.sx <= w.b0 {
        if w.b0 == b0 { d0 } else { w.dist_at(w.b0) }
    } else if w.sx >= w.b1 {
        if w.b1 == b1 { d1 } else { w.dist_at(w.b1) }
    } else {
        w.sigma + w.sy.abs()
    })
}

/// Windows narrower than this (relative to the edge tolerance) are dropped.
#[inline(always)]
pub(crate) fn min_width<T: Real>(tol: T) -> T {
    tol * lit::<T>(1e-3)
}

#[inline(always)]
fn two<T: Real>() -> T {
    T::one() + T::one()
}

/// The ties `D_a(x) = D_b(x)` inside `(lo, hi)`, at most two, sorted; `n` of them valid
/// (the others are `hi`).
/// `ra0`, `rb0` are the distances from `(lo, 0)` to the two sources.
fn ties<T: Real>(a: &Window<T>, b: &Window<T>, lo: T, hi: T, ra0: T, rb0: T) -> ([T; 2], usize) {
    // Local origin at lo: A = a.s - lo, B = b.s - lo, X = (t, 0).
    let (ax, ay) = (a.sx - lo, a.sy);
    let (bx, by) = (b.sx - lo, b.sy);
    let k = b.sigma - a.sigma;
    let sum0 = ra0 + rb0;
    // Δ = ra0 - rb0 from (A - B)·(A + B) / (ra0 + rb0).
    let delta = if sum0 > T::zero() {
        ((ax - bx) * (ax + bx) + (ay - by) * (ay + by)) / sum0
    } else {
        T::zero()
    };
    let two = two::<T>();
    let four = two * two;
    // g(t) = ra² - rb² - k² = g0 + g1 t; equation g² = 4 k² rb².
    let g0 = (delta - k) * (delta + k) + two * delta * rb0;
    let g1 = two * (bx - ax);
    let mut roots = [T::zero(); 2];
    let mut n = 0;
    let len = hi - lo;
    let mut push = |t: T| {
        // (The comparisons are false for NaN and the infinities.)
        if t > T::zero() && t < len && n < 2 {
            roots[n] = t;
            n += 1;
        }
    };
    if k == T::zero() {
        // Equal σ (one source reached around both sides of a vertex): the tie is the zero of
        // g = ra² - rb², linear in t. (The quadratic is g², whose double root rounds to
        // none, one or two roots.)
        if g1 != T::zero() {
            push(-g0 / g1);
        }
    } else {
        let qa = four * ((bx - ax) - k) * ((bx - ax) + k);
        let qb = two * g0 * g1 + four * two * k * k * bx;
        let qc = ((delta - k) * (sum0 + k)) * ((delta + k) * (sum0 - k));
        // (All three zero, the sources and distances coincide: neither test passes.)
        let scale = qa.abs().max(qb.abs()).max(qc.abs());
        if qa.abs() > scale * dg_core::epsilon::<T>() * lit::<T>(16.0) {
            let disc = qb * qb - qa * qc * four;
            if disc >= T::zero() {
                let sq = disc.sqrt();
                let q = if qb >= T::zero() {
                    -(qb + sq) / two
                } else {
                    (sq - qb) / two
                };
                let r1 = q / qa;
                let r2 = if q != T::zero() { qc / q } else { r1 };
                push(r1);
                if r2 != r1 {
                    push(r2);
                }
            }
        } else if qb.abs() > T::zero() {
            push(-qc / qb);
        }
    }
    // Polish on the accurate difference (the squared equation also has the roots of
    // ra - rb = -k; a polished point that is not a tie is harmless: it only splits an
    // interval whose sides are classified separately).
    let mut out = [hi; 2];
    // Near the sources (|s| within 64 overlap lengths) the factored coefficients are
    // accurate as they are.
    let far = ra0.max(rb0) > (len + len) * lit::<T>(32.0);
    for (i, r) in roots[..n].iter().enumerate() {
        let mut x = lo + *r;
        for _ in 0..if far { 2 } else { 0 } {
            let ra = dist2([x, T::zero()], [a.sx, a.sy]);
            let rb = dist2([x, T::zero()], [b.sx, b.sy]);
            if !(ra > T::zero() && rb > T::zero()) {
                break;
            }
            // f = k + num / (ra + rb) (see `diff_with`), f' = (x - b.sx) / rb - (x - a.sx) / ra;
            // the step f / f' with one division.
            let d = Difference::new(a, b, x, ra, rb);
            let slope = (x - b.sx) * ra - (x - a.sx) * rb; // f' ra rb
            let den = d.sum * slope;
            if den == T::zero() {
                break;
            }
            let step = (d.k * d.sum + d.num) * ra * rb / den;
            let nx = x - step;
            if !nx.is_finite() {
                break;
            }
            x = at_most(at_least(nx, lo), hi);
            // Newton's error after a step δ is at most |f''| δ² / (2 |f'|), and |f''| <=
            // 1/ra + 1/rb (the curvatures of the two cones along the edge): a second step
            // below the rounding of x is skipped. (Multiplied out by ra rb.)
            if step * step * d.sum
                <= (slope + slope).abs() * dg_core::epsilon::<T>() * (x.abs() + len)
            {
                break;
            }
        }
        out[i] = x;
    }
    if n == 2 && out[0] > out[1] {
        out.swap(0, 1);
    }
    (out, n)
}

/// Overlaps narrower than this many edge tolerances that cover less than half of each
/// window are not checked (see [`trim_pair`]).
const SLIVER: f64 = 1e4;

/// Pairwise check of two windows on the same half-edge: removes from the ends of each the
/// parts of their overlap where the other is strictly shorter (`new` also loses exact
/// near-ties, so duplicates die). Interior pieces are kept (conservative). `old` is only
/// trimmed if `old_pending`. Returns `(new alive, old alive)`.
pub(crate) fn trim_pair<T: Real>(
    new: &mut Window<T>,
    old: &mut Window<T>,
    old_pending: bool,
    tol: T,
) -> (bool, bool) {
    let lo = at_least(new.b0, old.b0);
    let hi = at_most(new.b1, old.b1);
    if lo > hi {
        return (true, true);
    }
    // A sliver of an overlap (two windows that meet at a tie with nearly parallel rays) is
    // left to both: keeping a piece of a window is always exact (it carries a real path),
    // and what a check could cut is no wider than the overlap. (A window mostly covered by
    // the other is still checked: it may be a duplicate.)
    let width = hi - lo;
    if width < tol * lit::<T>(SLIVER) && width + width < at_most(new.b1 - new.b0, old.b1 - old.b0) {
        return (true, true);
    }
    let tie = tol * lit::<T>(1e-2);
    let new_shorter = |w: &mut Window<T>| !old_pending || cut_ends(w, lo, hi, &[lo, hi], &[true]);
    let old_shorter = |w: &mut Window<T>| cut_ends(w, lo, hi, &[lo, hi], &[true]);
    // `D_b(x) - D_a(x) >= σ_b - σ_a - |s_b - s_a|` everywhere (the triangle inequality): when
    // that bound is about zero, the cones touch along a ray and `b` is nowhere shorter: a
    // pseudo-source's window and the window whose ray through that vertex set its distance
    // (rare now that pseudo-sources emit only into their wedge, but exact whenever it
    // happens); the overlap is cut from `b` without locating the tangency.
    let gap = dist2([new.sx, new.sy], [old.sx, old.sy]);
    let touch = -(tie * lit::<T>(0.5));
    if (new.sigma - old.sigma) - gap >= touch {
        return (old_shorter(new), true);
    }
    if (old.sigma - new.sigma) - gap >= touch {
        return (true, new_shorter(old));
    }
    let z = T::zero();
    let (ra_lo, ra_hi) = (
        dist2([lo, z], [new.sx, new.sy]),
        dist2([hi, z], [new.sx, new.sy]),
    );
    let (rb_lo, rb_hi) = (
        dist2([lo, z], [old.sx, old.sy]),
        dist2([hi, z], [old.sx, old.sy]),
    );
    // diff = D_old - D_new at the ends, without cancellation.
    let diff_lo = Difference::new(new, old, lo, ra_lo, rb_lo);
    let diff_hi = Difference::new(new, old, hi, ra_hi, rb_hi);
    // diff' = cos_old - cos_new, where cos = (x - sx) / r is increasing in x for both, so
    // diff' lies in [s_min, s_max] from the end values. If diff is monotone, or its ends are
    // far enough from 0 for that Lipschitz bound, it keeps the sign of its ends. (The signs
    // of s_min, s_max are those of cross products; the divisions are left for the rest.)
    let cross = |x0: T, r0: T, x1: T, r1: T| (x0 - old.sx) * r1 - (x1 - new.sx) * r0;
    let positive = rb_lo > z && rb_hi > z && ra_lo > z && ra_hi > z;
    let monotone = positive && (cross(lo, rb_lo, hi, ra_hi) > z || cross(hi, rb_hi, lo, ra_lo) < z);
    if monotone {
        if diff_lo.above(tol) && diff_hi.above(tol) {
            return (true, new_shorter(old));
        }
        if diff_lo.below(-tol) && diff_hi.below(-tol) {
            return (old_shorter(new), true);
        }
    }
    let (d_lo, d_hi) = (diff_lo.value(), diff_hi.value());
    if !monotone {
        let cos = |x: T, sx: T, r: T| if r > z { (x - sx) / r } else { z };
        let s_min = cos(lo, old.sx, rb_lo) - cos(hi, new.sx, ra_hi);
        let s_max = cos(hi, old.sx, rb_hi) - cos(lo, new.sx, ra_lo);
        let reach = (hi - lo) * s_min.abs().max(s_max.abs()) + tol * two::<T>();
        if s_min > z || s_max < z || (d_lo + d_hi).abs() > reach {
            if d_lo > tol && d_hi > tol {
                return (true, new_shorter(old));
            }
            if d_lo < -tol && d_hi < -tol {
                return (old_shorter(new), true);
            }
        }
    }
    // Whether either can be shorter anywhere at all: the cone maximum on an interval is at
    // an end; the minimum is at the foot of the source, or at an end. (Only the split
    // below needs it: a definite sign above already implies it.)
    let lower = |w: &Window<T>, r_lo: T, r_hi: T| {
        if w.sx > lo && w.sx < hi {
            w.sigma - w.sy
        } else {
            w.sigma + at_most(r_lo, r_hi)
        }
    };
    let (n_max, o_max) = (
        new.sigma + at_least(ra_lo, ra_hi),
        old.sigma + at_least(rb_lo, rb_hi),
    );
    let old_can_beat = lower(old, rb_lo, rb_hi) < n_max + tie;
    let new_can_beat = old_pending && lower(new, ra_lo, ra_hi) < o_max - tol;
    if !old_can_beat && !new_can_beat {
        return (true, true);
    }
    let (r, nr) = ties(new, old, lo, hi, ra_lo, rb_lo);
    // (`ties` pads its roots with `hi`.)
    let pts = [lo, r[0], r[1], hi];
    let n = nr + 2;
    let p = &pts[..n];
    let m = n - 1;
    let half = lit::<T>(0.5);
    let mut at = [T::zero(); 4];
    at[0] = d_lo;
    at[m] = d_hi;
    // Sub-interval i = [p[i], p[i+1]]: who is shorter (inside, and not clearly longer at
    // its ends). The sign inside is that of an end of the overlap where the difference is
    // clear (no tie lies between), else that at the midpoint.
    let mut new_bad = [false; 3];
    let mut old_bad = [false; 3];
    for i in 0..m {
        let dm = if i == 0 && d_lo.abs() > tol {
            d_lo
        } else if i + 1 == m && d_hi.abs() > tol {
            d_hi
        } else {
            diff_at(new, old, (p[i] + p[i + 1]) * half)
        };
        let (d0, d1) = (at[i], at[i + 1]);
        new_bad[i] = old_can_beat && dm < tie && d0 <= tol && d1 <= tol;
        old_bad[i] = new_can_beat && dm > tol && d0 >= -tol && d1 >= -tol;
    }
    let new_alive = cut_ends(new, lo, hi, p, &new_bad[..m]);
    let old_alive = if old_pending {
        cut_ends(old, lo, hi, p, &old_bad[..m])
    } else {
        true
    };
    (new_alive, old_alive)
}

/// Removes the beaten sub-intervals `bad` of the overlap `[lo, hi]` (break points `p`) that
/// touch an end of `w`; false if all of `w` is beaten.
fn cut_ends<T: Real>(w: &mut Window<T>, lo: T, hi: T, p: &[T], bad: &[bool]) -> bool {
    let m = bad.len();
    let left_open = lo <= w.b0;
    let right_open = hi >= w.b1;
    if left_open && right_open && bad.iter().all(|x| *x) {
        return false;
    }
    if left_open {
        let mut i = 0;
        while i < m && bad[i] {
            i += 1;
        }
        if i > 0 {
            w.b0 = p[i];
        }
    }
    if right_open {
        let mut i = m;
        while i > 0 && bad[i - 1] {
            i -= 1;
        }
        if i < m {
            w.b1 = p[i];
        }
    }
    w.b1 >= w.b0
}

/// The face a window crosses, in the window's frame.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Face<T> {
    /// Length of the window's edge.
    pub l: T,
    /// Opposite corner.
    pub cx: T,
    /// Opposite corner (`>= 0`).
    pub cy: T,
}

/// Which of the two other edges of the face a child leaves through.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum Side {
    /// The edge from the opposite corner to the start (`prev` of the window's half-edge).
    Start,
    /// The edge from the end to the opposite corner (`next`).
    End,
}

/// The child of `w` for the rays entering at `u ∈ [lo, hi]` and leaving through the edge of
/// `side`, whose length is `lout` and whose unit direction away from the window's edge is
/// `dir` (`(cx, cy) / lout` on the `Start` side, `(L - cx, cy) / lout` on the `End` side,
/// stored per half-edge), in the frame of that edge's twin (the next face's half-edge):
/// `(b0, b1, sx, sy)`. `xc` is where the ray to the opposite corner enters;
/// the rays on the `Start` side are those with `u <= xc`.
///
/// The `End` side is the `Start` side of the mirrored frame `x -> L - x`: one routine for
/// both.
#[inline]
pub(crate) fn child<T: Real>(
    w: &Window<T>,
    face: Face<T>,
    side: Side,
    lout: T,
    dir: [T; 2],
    xc: T,
    lo: T,
    hi: T,
) -> Option<[T; 4]> {
    if lo > hi || lout <= T::zero() || (dir[0] == T::zero() && dir[1] == T::zero()) {
        return None;
    }
    let l = face.l;
    let (cx, sx, xc, lo, hi) = match side {
        Side::Start => (face.cx, w.sx, xc, lo, hi),
        Side::End => (l - face.cx, l - w.sx, l - xc, l - hi, l - lo),
    };
    let (cy, sy) = (face.cy, w.sy);
    // Exit parameter along start -> opposite corner of the ray entering at u.
    let exit = |u: T| -> T {
        if u >= xc {
            return T::one();
        }
        let den = (u - sx) * cy + sy * cx;
        if den.abs() > T::zero() {
            let t = sy * u / den;
            if t.is_finite() {
                return at_most(at_least(t, T::zero()), T::one());
            }
        }
        T::one()
    };
    let (t0, t1) = (exit(lo), exit(hi));
    let [dx, dy] = dir;
    let nsx = sx * dx + sy * dy;
    let nsy = at_most(dx * sy - dy * sx, T::zero());
    Some(match side {
        Side::Start => [t0 * lout, t1 * lout, nsx, nsy],
        Side::End => [
            (T::one() - t1) * lout,
            (T::one() - t0) * lout,
            lout - nsx,
            nsy,
        ],
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn w(b0: f64, b1: f64, sx: f64, sy: f64, sigma: f64) -> Window<f64> {
        Window::new(0, b0, b1, sx, sy, sigma)
    }

    #[test]
    fn difference_is_exact_far_from_the_sources() {
        // Two sources 1e4 away, nearly collinear with the edge: the naive difference of the
        // square roots loses about 1e-12 of 1e-8; the factored one keeps it.
        let a = w(0.0, 1.0, -1e4, -0.5, 0.0);
        let b = w(0.0, 1.0, -1e4 + 1.0, -0.5 - 1e-4, 1.0);
        for x in [0.0, 0.25, 1.0] {
            let ra = ((x + 1e4f64).powi(2) + 0.25).sqrt();
            let rb = ((x + 1e4 - 1.0f64).powi(2) + (0.5f64 + 1e-4).powi(2)).sqrt();
            // Reference in extended form: rb - ra = (rb² - ra²) / (rb + ra).
            let num = (x + 1e4 - 1.0).powi(2) - (x + 1e4).powi(2) + (0.5f64 + 1e-4).powi(2) - 0.25;
            let exact = 1.0 + num / (ra + rb);
            assert!((diff_at(&a, &b, x) - exact).abs() < 1e-15);
        }
    }

    #[test]
    fn ties_are_roots_of_the_difference() {
        // Sources on either side of the middle of the edge, equal σ: one tie at x = 0.5.
        let a = w(0.0, 1.0, 0.2, -1.0, 0.0);
        let b = w(0.0, 1.0, 0.8, -1.0, 0.0);
        let (r, n) = ties(
            &a,
            &b,
            0.0,
            1.0,
            a.dist_at(0.0) - a.sigma,
            b.dist_at(0.0) - b.sigma,
        );
        assert_eq!(n, 1);
        assert!((r[0] - 0.5).abs() < 1e-15);
        // Far away and nearly tied: the root is still a zero of the accurate difference.
        let a = w(0.0, 1.0, -3e4, -0.3, 0.0);
        let b = w(0.0, 1.0, -3e4 + 2.0, -0.31, 2.0 - 1e-9);
        let (r, n) = ties(
            &a,
            &b,
            0.0,
            1.0,
            a.dist_at(0.0) - a.sigma,
            b.dist_at(0.0) - b.sigma,
        );
        for x in &r[..n] {
            assert!(diff_at(&a, &b, *x).abs() < 1e-13, "{}", diff_at(&a, &b, *x));
        }
    }

    #[test]
    fn equal_distances_tie_once_on_the_bisector() {
        // Two images of one source (equal σ) on either side of the bisector's foot t*: one
        // tie, at t*, from near the edge to far away (where the squared equation's double
        // root would round to none or two).
        let mut state = 0x2545_f491_4f6c_dd1du64;
        let mut unit = || {
            state ^= state << 13;
            state ^= state >> 7;
            state ^= state << 17;
            (state >> 11) as f64 / (1u64 << 53) as f64
        };
        for _ in 0..500 {
            let depth = 10f64.powf(-1.0 + 4.0 * unit());
            let t_star = 0.1 + 0.8 * unit();
            let (ux, uy) = (1.0 + unit(), unit() - 0.5);
            let offset = depth * (0.01 + 0.1 * unit());
            // b = a reflected in the line through (t*, 0) perpendicular to (ux, uy).
            let a_pt = [t_star - depth * uy - offset * ux, -depth - offset * uy];
            let n = (ux * ux + uy * uy).sqrt();
            let (nx, ny) = (ux / n, uy / n);
            let along = (a_pt[0] - t_star) * nx + a_pt[1] * ny;
            let b_pt = [a_pt[0] - 2.0 * along * nx, a_pt[1] - 2.0 * along * ny];
            if b_pt[1] >= 0.0 {
                continue;
            }
            let a = w(0.0, 1.0, a_pt[0], a_pt[1], 0.7);
            let b = w(0.0, 1.0, b_pt[0], b_pt[1], 0.7);
            let (r, count) = ties(
                &a,
                &b,
                0.0,
                1.0,
                dist2([0.0, 0.0], a_pt),
                dist2([0.0, 0.0], b_pt),
            );
            assert_eq!(count, 1, "depth {depth}, t* {t_star}");
            assert!(
                (r[0] - t_star).abs() < 1e-9 * (1.0 + depth),
                "{} {t_star}",
                r[0]
            );
            assert!(diff_at(&a, &b, r[0]).abs() < 1e-14 * (1.0 + depth));
        }
    }

    #[test]
    fn pair_trimming_keeps_the_shorter_window_at_each_point() {
        let mut a = w(0.0, 1.0, 0.2, -1.0, 0.0);
        let mut b = w(0.0, 1.0, 0.8, -1.0, 0.0);
        let (na, nb) = trim_pair(&mut a, &mut b, true, 1e-10);
        assert!(na && nb);
        assert!((a.b1 - 0.5).abs() < 1e-15 && a.b0 == 0.0);
        assert!((b.b0 - 0.5).abs() < 1e-15 && b.b1 == 1.0);
        // A duplicate dies.
        let mut c = w(0.0, 1.0, 0.2, -1.0, 0.0);
        let mut d = c;
        let (nc, nd) = trim_pair(&mut c, &mut d, true, 1e-10);
        assert!(!nc && nd);
    }

    #[test]
    fn a_sliver_overlap_is_left_to_both_but_a_covered_duplicate_dies() {
        // Overlap of 1e-7 at a tie of two sources: both windows keep it.
        let tol = 1e-10;
        let mut a = w(0.0, 0.5 + 1e-7, 0.2, -1.0, 0.0);
        let mut b = w(0.5, 1.0, 0.8, -1.0, 0.0);
        let (a0, b0) = (a, b);
        assert_eq!(trim_pair(&mut b, &mut a, true, tol), (true, true));
        assert_eq!((a, b), (a0, b0));
        // Just as narrow, but all of the new window: a duplicate of the old one still dies.
        let mut c = w(0.5, 0.5 + 1e-7, 0.2, -1.0, 0.0);
        let mut d = a0;
        assert_eq!(trim_pair(&mut c, &mut d, true, tol), (false, true));
    }

    #[test]
    fn a_dominated_overlap_is_cut_from_the_longer_window() {
        // The same source position, the old one 1 longer: the old window loses the overlap.
        let mut a = w(0.0, 1.0, 0.5, -1.0, 0.0);
        let mut b = w(0.5, 1.5, 0.5, -1.0, 1.0);
        assert_eq!(trim_pair(&mut a, &mut b, true, 1e-10), (true, true));
        assert_eq!((a.b0, a.b1), (0.0, 1.0));
        assert_eq!((b.b0, b.b1), (1.0, 1.5));
        // Reversed roles: the new window is cut, and dies when it lies inside the overlap.
        let mut c = w(0.6, 0.9, 0.5, -1.0, 1.0);
        let mut d = w(0.0, 1.0, 0.5, -1.0, 0.0);
        assert_eq!(trim_pair(&mut c, &mut d, true, 1e-10), (false, true));
    }

    #[test]
    fn a_pseudo_source_window_loses_its_overlap_with_the_window_through_its_vertex() {
        // The source s = (0.2, -2) lights the vertex p = (0.5, -0.5), which therefore has
        // σ = |p - s|; beyond p the two cones touch along the ray s -> p (it meets the edge at
        // x = 0.6) and the window of p is nowhere shorter than that of s.
        let (s, p) = ([0.2, -2.0], [0.5, -0.5]);
        let sigma = dist2(s, p);
        let direct = w(0.5, 1.5, s[0], s[1], 0.0);
        let via_p = w(0.0, 0.9, p[0], p[1], sigma);
        for x in [0.5, 0.7, 0.8, 0.9] {
            assert!(via_p.dist_at(x) >= direct.dist_at(x) - 1e-15);
        }
        assert!((via_p.dist_at(0.6) - direct.dist_at(0.6)).abs() < 1e-15);
        let tol = 1e-10;
        // Either order of arrival: the window of p loses [0.5, 0.9], the direct one keeps all.
        let (mut a, mut b) = (via_p, direct);
        assert_eq!(trim_pair(&mut b, &mut a, true, tol), (true, true));
        assert_eq!((a.b0, a.b1), (0.0, 0.5));
        assert_eq!(b, direct);
        let (mut a, mut b) = (via_p, direct);
        assert_eq!(trim_pair(&mut a, &mut b, true, tol), (true, true));
        assert_eq!((a.b0, a.b1), (0.0, 0.5));
        assert_eq!(b, direct);
        // A vertex reached by a slightly shorter path is not dominated: its window is the
        // shorter one on an interval around x = 0.6, so it keeps the overlap up to the tie
        // beyond 0.6 (the direct window keeps all: the interval is inside it).
        let mut a = w(0.0, 0.9, p[0], p[1], sigma - 1e-3);
        let mut b = direct;
        assert_eq!(trim_pair(&mut b, &mut a, true, tol), (true, true));
        assert!(a.b1 > 0.6 && a.b1 < 0.9, "{}", a.b1);
        assert!((a.dist_at(a.b1) - b.dist_at(a.b1)).abs() < 1e-12);
        assert_eq!(b, direct);
    }

    #[test]
    fn endpoint_walks_cut_the_beaten_ends() {
        // A source straight below x = 0.9 at depth 1 with σ = 0: D(0) = √1.81; the start
        // vertex at distance 0.2 beats the window where 0.2 + x < D(x).
        let mut a = w(0.0, 1.0, 0.9, -1.0, 0.0);
        let min = trim_by_endpoints(&mut a, 1.0, 0.2, f64::INFINITY, 1e-10);
        assert_eq!(min, Some(a.min_dist()));
        assert!((0.2 + a.b0 - a.dist_at(a.b0)).abs() < 1e-14);
        assert_eq!(a.b1, 1.0);
        // Both ends close: nothing is left.
        let mut b = w(0.0, 1.0, 0.5, -1.0, 0.0);
        assert!(trim_by_endpoints(&mut b, 1.0, 0.0, 0.0, 1e-10).is_none());
    }

    #[test]
    fn children_on_both_sides_are_mirror_images() {
        // An isosceles face (base 2, apex (1, 1)) and a source straight below its middle:
        // the two children are mirror images with the same distances.
        let face = Face {
            l: 2.0,
            cx: 1.0,
            cy: 1.0,
        };
        let lout = 2f64.sqrt();
        let src = w(0.0, 2.0, 1.0, -1.0, 0.5);
        let xc = src.crossing(1.0, 1.0);
        assert!((xc - 1.0).abs() < 1e-15);
        let dir = [1.0 / lout, 1.0 / lout];
        let s = child(&src, face, Side::Start, lout, dir, xc, 0.0, xc).unwrap();
        let e = child(&src, face, Side::End, lout, dir, xc, xc, 2.0).unwrap();
        assert!((s[0] - (lout - e[1])).abs() < 1e-14);
        assert!((s[1] - (lout - e[0])).abs() < 1e-14);
        assert!((s[2] - (lout - e[2])).abs() < 1e-14 && (s[3] - e[3]).abs() < 1e-14);
        // The source is at distance √2 (1 + 1) / 2 ... from the start-side edge line y = x:
        // |(1, -1)·(1, -1)/√2| = √2.
        assert!((s[3] + 2f64.sqrt()).abs() < 1e-14);
        // The child carries the same distances: at the apex end of the start edge.
        let cw = Window::new(0, s[0], s[1], s[2], s[3], 0.5);
        assert!((cw.dist_at(lout) - src.dist_to(1.0, 1.0)).abs() < 1e-14);
        assert!((cw.dist_at(0.0) - src.dist_at(0.0)).abs() < 1e-14);
    }
}
