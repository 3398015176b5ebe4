//! The earliest of the predicted closings of all contacts, each prediction replaced in place.
//!
//! Behind a long wave the balls left with noise-level velocities collide millions of times
//! (see the module documentation of the chain), and every collision re-predicts three
//! contacts. A binary heap with lazy deletion kept every superseded prediction until it
//! reached the top: at 100 000 balls it held about 450 000 entries and its `pop` was 38% of
//! the run. A tournament tree over the contacts holds exactly one time per contact, so an
//! update walks one path of `log2(N)` nodes and the earliest is read at the root.

/// A tournament tree: `winner[k]` is the index of the earliest time below node `k`, leaves
/// `size..2 size` standing for the times themselves (ties go to the lower index).
#[derive(Clone, Debug)]
pub(super) struct Earliest {
    times: Vec<f64>,
    winner: Vec<u32>,
    size: usize,
}

impl Earliest {
    /// `len` times, all infinite.
    pub fn new(len: usize) -> Earliest {
        let size = len.max(1).next_power_of_two();
        let mut winner = vec![0; size];
        for k in (1..size).rev() {
            winner[k] = Self::leftmost(k, size);
        }
        Earliest {
            times: vec![f64::INFINITY; size],
            winner,
            size,
        }
    }

    fn leftmost(mut k: usize, size: usize) -> u32 {
        while k < size {
            k *= 2;
        }
        (k - size) as u32
    }

    pub fn time(&self, i: usize) -> f64 {
        self.times[i]
    }

    /// The earliest finite time and its index.
    pub fn first(&self) -> Option<(f64, usize)> {
        let i = if self.size == 1 {
            0
        } else {
            self.winner[1] as usize
        };
        let t = self.times[i];
        t.is_finite().then_some((t, i))
    }

    pub fn set(&mut self, i: usize, t: f64) {
        if self.times[i] == t {
            return;
        }
        self.times[i] = t;
        let mut k = (self.size + i) / 2;
        while k >= 1 {
            let pick = |c: usize| {
                if c >= self.size {
                    (c - self.size) as u32
                } else {
                    self.winner[c]
                }
            };
            let (left, right) = (pick(2 * k), pick(2 * k + 1));
            let best = if self.times[right as usize] < self.times[left as usize] {
                right
            } else {
                left
            };
            // Above a node whose winner is neither changed nor the updated time, nothing
            // changes.
            if best == self.winner[k] && best as usize != i {
                break;
            }
            self.winner[k] = best;
            k /= 2;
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
