//! Compressed rows: the one flat layout of per-element variable-length data in the workspace.
//!
//! Vertex fans, stencils, pseudo-inverse columns, window lists: each element owns a row of
//! values of its own length. [`Csr`] stores all rows in one value array with one offset array,
//! so there is no allocation per element and no chunk arithmetic in the accessors. Rows are
//! built by [`Csr::build`] (or [`Csr::from_fn`]), in parallel over fixed chunks of rows, each
//! row computed by the same sequential code and the chunks concatenated in order: the result
//! does not depend on [`Parallelism`] or on the number of threads.

use dg_core::Parallelism;
use rayon::prelude::*;

/// Rows computed per parallel task: a fixed number, so that how the work was split never shows
/// in the result.
const CHUNK: usize = 256;

/// Variable-length rows stored flat: row `i` is `values[offsets[i]..offsets[i + 1]]`.
///
/// ```
/// use dg_core::Parallelism;
/// use dg_mesh::Csr;
/// // Row i holds 0..i.
/// let rows = Csr::from_fn(5, Parallelism::Rayon, |i, out| out.extend(0..i as u32));
/// assert_eq!(rows.n_rows(), 5);
/// assert_eq!(rows.row(3), &[0, 1, 2]);
/// assert_eq!(rows.n_values(), 10);
/// let same = Csr::from_fn(5, Parallelism::Sequential, |i, out| out.extend(0..i as u32));
/// assert_eq!(rows, same);
/// ```
#[derive(Clone, Debug, PartialEq, Eq, Hash)]
pub struct Csr<X> {
    offsets: Vec<usize>,
    values: Vec<X>,
}

impl<X> Default for Csr<X> {
    fn default() -> Self {
        Self {
            offsets: vec![0],
            values: Vec::new(),
        }
    }
}

impl<X> Csr<X> {
    /// Rows from an offset array (`n_rows + 1` entries, starting at 0, non-decreasing, ending at
    /// `values.len()`) and the values.
    ///
    /// # Panics
    /// If the offsets are not a valid partition of `values` (a contract breach of the caller,
    /// who built both).
    pub fn from_parts(offsets: Vec<usize>, values: Vec<X>) -> Self {
        assert!(
            offsets.first() == Some(&0)
                && offsets.last() == Some(&values.len())
                && offsets.windows(2).all(|w| w[0] <= w[1]),
            "Csr::from_parts: offsets do not partition {} values",
            values.len()
        );
        Self { offsets, values }
    }

    /// Rows of known lengths: `lengths[i]` values for row `i`, written by `fill(i, row)` into a
    /// slice of exactly that length (rows in parallel when `parallelism` says so).
    pub fn from_lengths<F>(lengths: &[usize], parallelism: Parallelism, fill: F) -> Self
    where
        X: Default + Clone + Send,
        F: Fn(usize, &mut [X]) + Sync,
    {
        let mut offsets = Vec::with_capacity(lengths.len() + 1);
        offsets.push(0);
        let mut at = 0usize;
        for &len in lengths {
            at += len;
            offsets.push(at);
        }
        let mut values = vec![X::default(); at];
        // Split the value array into the rows' disjoint slices.
        let mut rows: Vec<(usize, &mut [X])> = Vec::with_capacity(lengths.len());
        let mut rest = &mut values[..];
        for (i, &len) in lengths.iter().enumerate() {
            let (row, r) = std::mem::take(&mut rest).split_at_mut(len);
            rows.push((i, row));
            rest = r;
        }
        match parallelism {
            Parallelism::Sequential => rows.into_iter().for_each(|(i, row)| fill(i, row)),
            Parallelism::Rayon => rows
                .into_par_iter()
                .with_min_len(CHUNK)
                .for_each(|(i, row)| fill(i, row)),
        }
        Self { offsets, values }
    }

    /// `n_rows` rows, row `i` pushed by `fill(i, out)` onto an empty vector.
    pub fn from_fn<F>(n_rows: usize, parallelism: Parallelism, fill: F) -> Self
    where
        X: Send,
        F: Fn(usize, &mut Vec<X>) + Sync,
    {
        Self::build(n_rows, parallelism, || (), |_, i, out| fill(i, out)).0
    }

    /// `n_rows` rows with one side result per row: `fill(state, i, out)` pushes row `i` onto
    /// `out` (empty on entry) and returns the row's side result (a report, a patch, …).
    /// `state` is per-task scratch made by `init` (reused across the rows of a task; it must
    /// not change the results).
    ///
    /// Returns the rows and the side results in row order. Bit-identical for every
    /// [`Parallelism`] and thread count.
    pub fn build<S, Y, I, F>(
        n_rows: usize,
        parallelism: Parallelism,
        init: I,
        fill: F,
    ) -> (Self, Vec<Y>)
    where
        X: Send,
        Y: Send,
        I: Fn() -> S + Sync,
        F: Fn(&mut S, usize, &mut Vec<X>) -> Y + Sync,
    {
        let chunk = |state: &mut S, first: usize| {
            let end = (first + CHUNK).min(n_rows);
            let mut lengths = Vec::with_capacity(end - first);
            let mut values = Vec::new();
            let mut side = Vec::with_capacity(end - first);
            let mut row = Vec::new();
            for i in first..end {
                row.clear();
                side.push(fill(state, i, &mut row));
                lengths.push(row.len());
                values.append(&mut row);
            }
            (lengths, values, side)
        };
        let starts: Vec<usize> = (0..n_rows).step_by(CHUNK).collect();
        let chunks: Vec<(Vec<usize>, Vec<X>, Vec<Y>)> = match parallelism {
            Parallelism::Sequential => {
                let mut state = init();
                starts.into_iter().map(|s| chunk(&mut state, s)).collect()
            }
            Parallelism::Rayon => starts
                .into_par_iter()
                .map_init(&init, |state, s| chunk(state, s))
                .collect(),
        };
        let n_values = chunks.iter().map(|c| c.1.len()).sum();
        let mut offsets = Vec::with_capacity(n_rows + 1);
        offsets.push(0);
        let mut values = Vec::with_capacity(n_values);
        let mut side = Vec::with_capacity(n_rows);
        for (lengths, mut v, mut y) in chunks {
            let mut at = values.len();
            for len in lengths {
                at += len;
                offsets.push(at);
            }
            values.append(&mut v);
            side.append(&mut y);
        }
        (Self { offsets, values }, side)
    }

    /// Number of rows.
    pub fn n_rows(&self) -> usize {
        self.offsets.len() - 1
    }

    /// Total number of values over all rows.
    pub fn n_values(&self) -> usize {
        self.values.len()
    }

    /// Row `i`.
    ///
    /// # Panics
    /// If `i >= n_rows()`.
    #[inline]
    pub fn row(&self, i: usize) -> &[X] {
        &self.values[self.offsets[i]..self.offsets[i + 1]]
    }

    /// Row `i`, mutable.
    ///
    /// # Panics
    /// If `i >= n_rows()`.
    #[inline]
    pub fn row_mut(&mut self, i: usize) -> &mut [X] {
        &mut self.values[self.offsets[i]..self.offsets[i + 1]]
    }

    /// Length of row `i`.
    ///
    /// # Panics
    /// If `i >= n_rows()`.
    #[inline]
    pub fn row_len(&self, i: usize) -> usize {
        self.offsets[i + 1] - self.offsets[i]
    }

    /// The rows in order.
    pub fn rows(&self) -> impl ExactSizeIterator<Item = &[X]> + '_ {
        self.offsets.windows(2).map(|w| &self.values[w[0]..w[1]])
    }

    /// The offset array (`n_rows + 1` entries).
    pub fn offsets(&self) -> &[usize] {
        &self.offsets
    }

    /// All values, row after row.
    pub fn values(&self) -> &[X] {
        &self.values
    }

    /// The offset and value arrays.
    pub fn into_parts(self) -> (Vec<usize>, Vec<X>) {
        (self.offsets, self.values)
    }

    /// The same rows with every value mapped.
    pub fn map<Z>(&self, f: impl FnMut(&X) -> Z) -> Csr<Z> {
        Csr {
            offsets: self.offsets.clone(),
            values: self.values.iter().map(f).collect(),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn build_is_independent_of_parallelism() {
        let fill = |state: &mut u64, i: usize, out: &mut Vec<u64>| {
            *state += 1; // scratch that must not leak into results
            out.extend((0..(i * 7) % 13).map(|k| (i * 31 + k) as u64));
            i * 2
        };
        let n = 3 * CHUNK + 17;
        let (a, ya) = Csr::build(n, Parallelism::Sequential, || 0u64, fill);
        let (b, yb) = Csr::build(n, Parallelism::Rayon, || 0u64, fill);
        assert_eq!(a, b);
        assert_eq!(ya, yb);
        assert_eq!(a.n_rows(), n);
        for i in 0..n {
            assert_eq!(a.row_len(i), (i * 7) % 13);
            assert_eq!(ya[i], 2 * i);
            assert!(
                a.row(i)
                    .iter()
                    .enumerate()
                    .all(|(k, &x)| x == (i * 31 + k) as u64)
            );
        }
        assert_eq!(a.rows().count(), n);
    }

    #[test]
    fn from_lengths_matches_from_fn() {
        let lengths: Vec<usize> = (0..1000).map(|i| i % 5).collect();
        let a = Csr::from_lengths(&lengths, Parallelism::Rayon, |i, row: &mut [usize]| {
            for (k, x) in row.iter_mut().enumerate() {
                *x = i + k;
            }
        });
        let b = Csr::from_fn(1000, Parallelism::Sequential, |i, out| {
            out.extend((0..i % 5).map(|k| i + k))
        });
        assert_eq!(a, b);
    }

    #[test]
    fn empty_rows_and_no_rows() {
        let none: Csr<u8> = Csr::from_fn(0, Parallelism::Rayon, |_, _| {});
        assert_eq!((none.n_rows(), none.n_values()), (0, 0));
        assert_eq!(none, Csr::default());
        let empty: Csr<u8> = Csr::from_fn(3, Parallelism::Rayon, |_, _| {});
        assert_eq!(empty.row(2), &[] as &[u8]);
    }

    #[test]
    #[should_panic(expected = "do not partition")]
    fn bad_parts_are_refused() {
        Csr::from_parts(vec![0, 3], vec![1u8, 2]);
    }
}
