//! The exact travelling wave placed on the chain as its initial state, and the chain held
//! against it once the wave has travelled.

use serde::Serialize;

use super::delay::Delay;
use super::setup::Setup;
use crate::error::Result;
use crate::numeric::wave::{self, Wave};

/// Below this fraction of the peak the double-precision wave is round-off of either sign
/// (its tails fall like `exp(-A n^|t|)`); such values are placed as exact zeros, from which
/// the chain regrows the leading edge itself, every increment of one sign.
const ROUND_OFF: f64 = 1e-15;

/// The chain is compared with the exact wave when its crest should be this many balls short
/// of the far end: a free end is felt about three balls before it (3.5e-9 off the delay at
/// ball 97 of 100), and the leading edge reaches the end a few balls ahead of the crest.
const SHORT_OF_END: usize = 10;
/// The fewest balls the wave travels before it is compared.
const MIN_TRAVEL: usize = 10;
/// The largest shape change of a wave that travels unchanged: at n = 3/2 it is 2e-13 after
/// 270 balls and 1.2e-11 after 1 070; a wave wider than the chain, cut off at its ends
/// (n = 1.0001 on 40 balls, where 19 balls behind the crest it is still at 0.9 of its
/// peak), changes by its whole peak.
pub const UNCHANGED: f64 = 1e-6;

/// The exact wave a [`super::Start::Wave`] launches, solved once to place it and to compare
/// with it.
pub(super) struct Launch {
    wave: Wave,
    /// Ball number (`1..=N`) of the crest at `t = 0`.
    crest: usize,
    peak: f64,
}

/// How a launched exact wave came through the chain, against the wave it was launched as.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct Launched {
    /// The exact wave's delay between successive balls and its peak velocity.
    pub delay: f64,
    pub peak: f64,
    /// When the chain is compared with the exact wave, and where (a ball number, `1..=N`,
    /// between balls) the exact wave's crest is then.
    pub time: f64,
    pub crest_at: f64,
    /// The largest difference over all balls between their velocities at `time` (integrated
    /// to it) and the exact wave's there, relative to the peak: the change of shape and of
    /// phase together.
    pub shape_change: f64,
    /// Whether that is at most [`UNCHANGED`].
    pub unchanged: bool,
    /// The fitted delay against the exact one, `b_fit / b - 1`; none without a fitted delay.
    pub delay_change: Option<f64>,
    /// The largest `|v_peak / peak - 1|` over the balls of the fitted delay.
    pub peak_change: Option<f64>,
}

impl Launch {
    /// The exact wave of peak velocity `peak` on the contacts of `setup`, its crest at ball
    /// `crest` (`1..=N`) at `t = 0`, moving towards higher ball numbers.
    pub fn new(setup: &Setup, crest: usize, peak: f64) -> Result<Launch> {
        let wave = wave::solve(setup.contacts[0].exponent)?;
        Ok(Launch { wave, crest, peak })
    }

    /// Each ball's velocity at `t = 0`, and the compression of each contact between
    /// neighbours (ball `i` and `i+1` for entry `i-1`), for `balls` balls.
    ///
    /// Ball `i` moves as `u(t - (i - crest) b)` with `b` the delay of the wave of that peak,
    /// so its velocity at `t = 0` is `V(-(i - crest) b)` and contact `c` (between balls `c`
    /// and `c+1`) holds `R(-(c - crest + 1) b)`, with `R(s) = U(s + b) - U(s)`.
    pub fn place(&self, balls: usize) -> Result<(Vec<f64>, Vec<f64>)> {
        let scaled = self.wave.with_peak_velocity(self.peak)?;
        let b = scaled.delay();
        let clean = |value: f64, scale: f64| {
            if value.abs() < ROUND_OFF * scale {
                0.0
            } else {
                value
            }
        };
        let crest = self.crest as f64;
        let top_x = scaled.peak_compression();
        let v = (1..=balls)
            .map(|i| clean(scaled.velocity_at(-(i as f64 - crest) * b), self.peak))
            .collect();
        let x = (1..balls)
            .map(|c| {
                let s = -(c as f64 - crest + 1.0) * b;
                clean(scaled.compression_at(s), top_x)
            })
            .collect();
        Ok((v, x))
    }

    /// The time at which to compare the chain with the exact wave: when its crest is
    /// [`SHORT_OF_END`] balls short of the end, or at the run's end time if that is sooner;
    /// none when the wave would not have travelled [`MIN_TRAVEL`] balls by then.
    pub fn probe(&self, balls: usize, end_time: Option<f64>) -> Result<Option<f64>> {
        let b = self.delay()?;
        let far = balls
            .saturating_sub(SHORT_OF_END)
            .saturating_sub(self.crest);
        let time = end_time.map_or(far as f64 * b, |end| end.min(far as f64 * b));
        Ok((time >= MIN_TRAVEL as f64 * b).then_some(time))
    }

    /// The chain's velocities at the probe's time against the exact wave moved on, with the
    /// run's delay and peaks.
    pub fn compare(
        &self,
        time: f64,
        velocities: &[f64],
        delay: Option<Delay>,
        peaks: &[Option<f64>],
    ) -> Result<Launched> {
        let scaled = self.wave.with_peak_velocity(self.peak)?;
        let b = scaled.delay();
        let crest = self.crest as f64;
        let shape_change = velocities
            .iter()
            .enumerate()
            .map(|(i, v)| {
                let exact = scaled.velocity_at(time - (i as f64 + 1.0 - crest) * b);
                (v - exact).abs() / self.peak
            })
            .fold(0.0, f64::max);
        let peak_change = delay.map(|d| {
            peaks[d.first_ball - 1..d.last_ball]
                .iter()
                .map(|p| p.map_or(f64::INFINITY, |v| (v / self.peak - 1.0).abs()))
                .fold(0.0, f64::max)
        });
        Ok(Launched {
            delay: b,
            peak: self.peak,
            time,
            crest_at: crest + time / b,
            shape_change,
            unchanged: shape_change <= UNCHANGED,
            delay_change: delay.map(|d| d.mean / b - 1.0),
            peak_change,
        })
    }

    fn delay(&self) -> Result<f64> {
        Ok(self.wave.with_peak_velocity(self.peak)?.delay())
    }
}
