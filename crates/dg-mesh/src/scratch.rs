//! Per-thread scratch maps from vertex ids to small slots, cleared in O(1) per use.

/// `slots[v].1` is valid when `slots[v].0 == generation` (stamp and slot side by side, one cache
/// line per lookup); [`begin`](Self::begin) invalidates every entry by bumping the generation.
#[derive(Default)]
pub(crate) struct StampMap {
    slots: Vec<(u32, u32)>,
    generation: u32,
}

impl StampMap {
    /// Starts a new use over ids `0..n` (every entry unset).
    pub(crate) fn begin(&mut self, n: usize) {
        if self.slots.len() < n {
            self.slots = vec![(0, 0); n];
            self.generation = 0;
        }
        self.generation = self.generation.wrapping_add(1);
        if self.generation == 0 {
            self.slots.iter_mut().for_each(|s| s.0 = 0);
            self.generation = 1;
        }
    }

    #[inline]
    pub(crate) fn get(&self, v: u32) -> Option<u32> {
        let (stamp, slot) = self.slots[v as usize];
        (stamp == self.generation).then_some(slot)
    }

    #[inline]
    pub(crate) fn set(&mut self, v: u32, slot: u32) {
        self.slots[v as usize] = (self.generation, slot);
    }
}
