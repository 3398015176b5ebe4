//! The earliest of the predicted closings of all contacts, each prediction replaced in place.
//!
//! Behind a long wave the balls left with noise-level velocities collide millions of times
//! (see the module documentation of the chain), and every collision re-predicts three
//! contacts. A binary heap with lazy deletion kept every superseded prediction until it
//! reached the top: at 100 000 balls it held about 450 000 entries and its `pop` was 38% of
//! the run. A tournament tree over the contacts holds exactly one time per contact, so an
//! update walks one path of `log2(N)` nodes and the earliest is read at the root.

/// A tournament tree: node `k` holds the earliest `(time, index)` below it, its children
/// being nodes `2k` and `2k+1`, and leaf `size + i` holds time `i` itself (ties go to the
/// lower index). Each node carries its time, so that an update compares siblings, side by
/// side in memory, instead of looking the times up all over the chain.
#[derive(Clone, Debug)]
pub(super) struct Earliest {
    nodes: Vec<(f64, u32)>,
    size: usize,
}

impl Earliest {
    /// `len` times, all infinite.
    pub fn new(len: usize) -> Earliest {
        let size = len.max(1).next_power_of_two();
        let mut nodes = vec![(f64::INFINITY, 0); 2 * size];
        for (i, leaf) in nodes[size..].iter_mut().enumerate() {
            leaf.1 = i as u32;
        }
        for k in (1..size).rev() {
            nodes[k] = nodes[2 * k];
        }
        Earliest { nodes, size }
    }

    pub fn time(&self, i: usize) -> f64 {
        self.nodes[self.size + i].0
    }

    /// The earliest finite time and its index.
    pub fn first(&self) -> Option<(f64, usize)> {
        let (t, i) = self.nodes[1];
        t.is_finite().then_some((t, i as usize))
    }

    pub fn set(&mut self, i: usize, t: f64) {
        let mut k = self.size + i;
        if self.nodes[k].0 == t {
            return;
        }
        self.nodes[k].0 = t;
        while k > 1 {
            let (left, right) = (self.nodes[k & !1], self.nodes[k | 1]);
            k /= 2;
            let best = if right.0 < left.0 { right } else { left };
            // Where a node keeps its earliest, nothing above it changes.
            if best == self.nodes[k] {
                break;
            }
            self.nodes[k] = best;
        }
    }
}

#[cfg(test)]
mod tests {
    use super::Earliest;

    /// Against a linear scan, over updates of random indices (fixed seed) to random
    /// times, repeated times and infinity.
    #[test]
    fn agrees_with_a_scan() {
        for len in [1, 2, 3, 7, 8, 100] {
            let mut queue = Earliest::new(len);
            let mut times = vec![f64::INFINITY; len];
            let mut state: u64 = 0x9e37_79b9_7f4a_7c15;
            for _ in 0..2000 {
                state ^= state << 13;
                state ^= state >> 7;
                state ^= state << 17;
                let i = (state % len as u64) as usize;
                let t = match (state >> 20) % 4 {
                    0 => f64::INFINITY,
                    1 => 1.0,
                    _ => ((state >> 32) % 1000) as f64 * 0.25,
                };
                queue.set(i, t);
                times[i] = t;
                let expected = times
                    .iter()
                    .enumerate()
                    .filter(|(_, t)| t.is_finite())
                    .min_by(|a, b| a.1.total_cmp(b.1).then(a.0.cmp(&b.0)))
                    .map(|(i, &t)| (t, i));
                assert_eq!(queue.first(), expected);
                assert_eq!(queue.time(i), t);
            }
        }
    }
}
