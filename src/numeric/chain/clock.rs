//! The times a run is asked to observe, and the order in which it meets them.

/// When a series is sampled.
#[derive(Clone, Debug, PartialEq)]
pub enum SeriesTimes {
    /// At these times, in any order.
    At(Vec<f64>),
    /// Every `step` from 0 to the end of the run: its end time, or the time it stops by
    /// itself, which is not known before it does.
    Every(f64),
}

impl SeriesTimes {
    /// The first `count` times of a grid, or the listed times.
    pub(super) fn taken(&self, count: usize) -> Vec<f64> {
        match self {
            SeriesTimes::At(times) => times.clone(),
            SeriesTimes::Every(step) => (0..count).map(|k| grid_time(*step, k)).collect(),
        }
    }
}

/// Time `k` of a grid of `step`.
fn grid_time(step: f64, k: usize) -> f64 {
    k as f64 * step
}

impl Default for SeriesTimes {
    fn default() -> SeriesTimes {
        SeriesTimes::At(Vec::new())
    }
}

/// Indices of `times` in increasing order of time.
pub(super) fn chronological(times: &[f64]) -> Vec<usize> {
    let mut order: Vec<usize> = (0..times.len()).collect();
    order.sort_by(|&a, &b| times[a].total_cmp(&times[b]));
    order
}

/// The sample times of a series in the order the run meets them, each with its place in the
/// recorded grid.
pub(super) struct Clock<'a> {
    times: &'a SeriesTimes,
    /// For listed times, their indices in time order.
    order: Vec<usize>,
    next: usize,
}

impl Clock<'_> {
    pub fn new(times: &SeriesTimes) -> Clock<'_> {
        let order = match times {
            SeriesTimes::At(t) => chronological(t),
            SeriesTimes::Every(_) => Vec::new(),
        };
        Clock {
            times,
            order,
            next: 0,
        }
    }

    /// The samples known before the run (a grid to the run's end is not).
    pub fn listed(&self) -> usize {
        match self.times {
            SeriesTimes::At(t) => t.len(),
            SeriesTimes::Every(_) => 0,
        }
    }

    /// The next sample, its place in the grid and its time, if it is due by `t`.
    pub fn due(&self, t: f64) -> Option<(usize, f64)> {
        self.next_sample().filter(|&(_, ts)| ts <= t)
    }

    /// The next sample once the run has ended at `end` and every ball flies freely: listed
    /// times are all served, a grid stops at the end.
    pub fn after_end(&self, end: f64) -> Option<(usize, f64)> {
        match self.times {
            SeriesTimes::At(_) => self.next_sample(),
            SeriesTimes::Every(_) => self.due(end),
        }
    }

    pub fn advance(&mut self) {
        self.next += 1;
    }

    fn next_sample(&self) -> Option<(usize, f64)> {
        match self.times {
            SeriesTimes::At(t) => self.order.get(self.next).map(|&i| (i, t[i])),
            SeriesTimes::Every(step) => Some((self.next, grid_time(*step, self.next))),
        }
    }
}
