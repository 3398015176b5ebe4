//! The steady delay between successive balls, fitted to the peak times where the wave has
//! settled.
//!
//! Near the struck end the wave is still forming: measured on the paper's chain, the gap
//! between successive peaks approaches its limit geometrically, by a factor of about 0.56
//! per ball (4.9e-2 off at ball 2, 1e-8 at ball 26, 3e-13 at ball 44), and within three
//! balls of a free far end it feels the end (3.5e-9 off at ball 97 of 100). In between the
//! gaps scatter by the accuracy of the peak times (a few 1e-14). So the steady range is
//! found from the gaps themselves: the gaps of the middle half (of the longest stretch of
//! balls that peaked, where some in the middle never did, as behind the crest of a launched
//! wave) give a robust centre and scatter (median and median absolute deviation); the range
//! extends from the middle as far as every gap stays within five times that scatter (and a
//! few ulps of the times) of the centre; the delay is the least-squares slope of peak time
//! against ball number over it.
//! Where no such stretch exists the middle half is fitted; either way the delay is marked
//! unsteady unless its gaps agree to [`STEADY_SPREAD`].

use serde::Serialize;

/// The time for the wave to pass from one ball to the next.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct Delay {
    /// The least-squares slope of peak time against ball number over the steady range.
    pub mean: f64,
    /// Largest minus smallest of the individual delays in that range: near 0 when the wave
    /// is steady.
    pub spread: f64,
    /// Root-mean-square distance of the peak times from the fitted line.
    pub residual: f64,
    /// Ball numbers (`1..=N`) of the first and last peak used.
    pub first_ball: usize,
    pub last_ball: usize,
    /// Whether the gaps settled: a stretch of them was found, and they agree to
    /// [`STEADY_SPREAD`] of the delay. Otherwise (a wave still forming on a short chain, or no
    /// single wave at all, as between walls) the fit describes no travelling wave.
    pub steady: bool,
}

/// Gaps this many times the robust scatter away from the centre are the transient.
const SPREAD_FACTOR: f64 = 5.0;
/// The largest spread of the gaps, relative to the delay, of a steady wave. On the paper's
/// chain the spread is 5e-13 of the delay; on a chain of 10 balls, where the wave is still
/// forming, 1.5e-2.
pub const STEADY_SPREAD: f64 = 1e-6;
/// Fewest peaks to fit.
const MIN_PEAKS: usize = 4;

fn median(mut values: Vec<f64>) -> f64 {
    values.sort_by(f64::total_cmp);
    let m = values.len() / 2;
    if values.len() % 2 == 1 {
        values[m]
    } else {
        0.5 * (values[m - 1] + values[m])
    }
}

/// The middle half (first and last index) of the chain, or where some balls there never
/// peaked (those behind the crest of a launched wave), of its longest stretch of balls that
/// did; `None` when that has fewer than [`MIN_PEAKS`] balls.
fn middle_half(peak_times: &[Option<f64>]) -> Option<(usize, usize)> {
    let n = peak_times.len();
    let (lo, hi) = ((n / 4).max(1), (3 * n / 4).min(n.saturating_sub(2)));
    if hi >= lo + MIN_PEAKS - 1 && peak_times[lo..=hi].iter().all(Option::is_some) {
        return Some((lo, hi));
    }
    let (mut start, mut best) = (0, (0, 0));
    for (i, t) in peak_times.iter().enumerate() {
        if t.is_none() {
            start = i + 1;
        } else if i + 1 - start > best.1 - best.0 {
            best = (start, i + 1);
        }
    }
    let (from, len) = (best.0, best.1 - best.0);
    let (lo, hi) = (from + len / 4, from + (3 * len / 4).saturating_sub(1));
    (len >= MIN_PEAKS && hi >= lo + MIN_PEAKS - 1).then_some((lo, hi))
}

/// The steady delay from the peak times (0-based by ball); `None` when fewer than
/// [`MIN_PEAKS`] consecutive balls peaked.
pub(super) fn measure(peak_times: &[Option<f64>]) -> Option<Delay> {
    let n = peak_times.len();
    let (lo, hi) = middle_half(peak_times)?;
    let middle: Vec<f64> = peak_times[lo..=hi].iter().flatten().copied().collect();
    let gaps: Vec<f64> = middle.windows(2).map(|w| w[1] - w[0]).collect();
    let centre = median(gaps.clone());
    let scatter = 1.4826 * median(gaps.iter().map(|g| (g - centre).abs()).collect());
    let t_max = middle[middle.len() - 1].abs();
    let allowed = SPREAD_FACTOR * scatter + 8.0 * f64::EPSILON * t_max;
    let steady = |i: usize| match (peak_times[i], peak_times[i + 1]) {
        (Some(a), Some(b)) => ((b - a) - centre).abs() <= allowed,
        _ => false,
    };
    let mid = (lo + hi) / 2;
    let mut first = mid;
    while first > 0 && steady(first - 1) {
        first -= 1;
    }
    let mut last = mid;
    while last + 2 < n && steady(last) {
        last += 1;
    }
    let settled = steady(mid) && last >= first + MIN_PEAKS - 1;
    if !settled {
        first = lo;
        last = hi;
    }
    let times: Vec<f64> = peak_times[first..=last]
        .iter()
        .map(|t| t.expect("peaked"))
        .collect();
    let m = times.len() as f64;
    let xbar = (m - 1.0) / 2.0;
    let tbar = times.iter().sum::<f64>() / m;
    let (mut sxy, mut sxx) = (0.0, 0.0);
    for (i, &t) in times.iter().enumerate() {
        let dx = i as f64 - xbar;
        sxy += dx * (t - tbar);
        sxx += dx * dx;
    }
    let slope = sxy / sxx;
    let residual = (times
        .iter()
        .enumerate()
        .map(|(i, &t)| (t - tbar - slope * (i as f64 - xbar)).powi(2))
        .sum::<f64>()
        / m)
        .sqrt();
    let gaps: Vec<f64> = times.windows(2).map(|w| w[1] - w[0]).collect();
    let min = gaps.iter().copied().fold(f64::INFINITY, f64::min);
    let max = gaps.iter().copied().fold(f64::NEG_INFINITY, f64::max);
    Some(Delay {
        mean: slope,
        spread: max - min,
        residual,
        first_ball: first + 1,
        last_ball: last + 1,
        steady: settled && max - min <= STEADY_SPREAD * slope.abs(),
    })
}
