//! The chain of elastic balls of Sec. III, and the chains users build from it.
//!
//! The paper's chain is a line of `N` touching, unstressed balls struck at one end, which
//! launches the solitary wave that the rest of the crate describes. Its equations are Eq. (3)
//! in scaled units, `u_i'' = [u_(i-1) - u_i]_+^n - [u_i - u_(i+1)]_+^n`, started from Eq. (4):
//! everything at rest except the first ball. [`simulate`] runs it from a [`ChainConfig`];
//! [`simulate_setup`] runs any [`Setup`]: a mass per ball, a contact law `k [x]_+^n` per pair
//! of neighbours, a free end or a wall with its own law at each end, strikers of any mass and
//! speed, velocities given ball by ball, a precompressed chain between walls, or the exact
//! travelling wave of [`crate::numeric::wave`] placed on the chain ([`Start::Wave`]).
//! [`file::parse`] reads a setup from TOML or JSON (`examples/chains/` has examples).
//!
//! # How it is integrated
//!
//! The state is compressions and velocities, never displacements: ahead of a wave every
//! compression and velocity grows from exactly zero by increments of one sign, so tiny values
//! keep their relative accuracy (Appendix A), and behind it no difference of two large
//! displacements is ever formed. Every opening and closing of a contact is an event located
//! on the dense output of the crate's DOP853 integrator ([`crate::ode`]), and the integration
//! restarts exactly there with that contact switched, so no step ever spans a change of the
//! force law. The time of each ball's velocity maximum is an event too.
//!
//! Only the balls that move non-trivially are integrated: runs of neighbours around each wave
//! (and around any other cluster of balls in contact). A ball whose contacts are both open
//! flies at constant speed, and balls at rest ahead of a wave stay exactly at rest until the
//! wave reaches them; both are advanced in closed form outside the integrator. A ball leaves
//! a run when its last contact opens, joins one when a contact to it closes (a located event
//! inside the run, or a predicted closing of two free balls), and a run grows ahead of its
//! wave two balls beyond the last disturbed one: there the forces underflow to zero, and a
//! step that reaches the resting balls anyway (their force changed) is taken back and redone
//! with more of them. So the work of a step follows the wave, and the cost of a chain is
//! linear in its length.
//!
//! # Noise behind the wave
//!
//! Behind the wave the exact compressions decay to nothing and the balls are left with
//! rebound velocities that fall off geometrically along the chain (by about 0.56 per ball for
//! the paper's chain, below `1e-15` after ball 55), so every contact there opens and the balls
//! drift apart. The computed values stop at the integration error instead, which is absolute
//! there: velocities scatter by about `2e-16` at tolerance `1e-14`, with either sign, and
//! compressions by a little more. Two rules keep that noise from being integrated as if it
//! were motion, and both are counted in [`RunStats`]:
//!
//! * **release**: a closed contact between two balls that have both passed their peak, whose
//!   force is so small that, kept up for the whole run, it could not change a velocity by the
//!   absolute tolerance, is opened; it closes again only if its compression climbs back to
//!   that level;
//! * **instantaneous collisions**: two balls that meet slower than the velocity resolution
//!   collide as hard spheres, exchanging momentum in an instant, momentum and energy
//!   conserved exactly. Measured on 5 000 balls before this rule, such closings came at
//!   approach speeds of `4e-16` between balls hundreds of places behind the wave whose
//!   velocities had random signs: integration noise, not physics. Resolved by integration
//!   each would last thousands of time units (the contact time of a Hertz collision grows
//!   like `w^(-1/5)` as the speed `w` falls), keeping its balls in the integrator at the
//!   wave's step size. The resolution is the absolute tolerance, but never below 16 units of
//!   rounding of the largest velocity (`16 f64::EPSILON v_max`, `3.6e-15` for the paper's
//!   striker): a velocity that was of order `v_max` keeps a rounding error of a few units
//!   whatever the tolerance. At 100 000 balls (tolerance `1e-15`) the balls behind the wave
//!   met at up to `1.13e-15`, and with the tolerance as the resolution 33 of those meetings
//!   were integrated, each for thousands of time units: 12.6 runs on average beside the wave's.
//!   The default tolerance is above this floor up to 2 800 balls, so shorter chains are
//!   unchanged.
//!
//!   For equal masses such a collision exchanges the two velocities: the trajectories pass
//!   through each other. Behind a long wave their number grows like the square of the length
//!   (the balls left with noise velocities are as many as the balls passed, and they keep
//!   meeting for as long as the wave runs): 22 838 at 10 000 balls, 11.6 million at 100 000.
//!   Each is one event outside the integrator, cheap with the closings of all contacts held
//!   in a tournament tree (a fraction of a microsecond).
//!
//! A run ends when every ball flies freely (with no collision fast enough to integrate still
//! to come), or when the energy that contacts could still exchange
//! ([`ChainRun::unspent_energy`]) is below the tolerance times the initial energy, or at the
//! [`Setup::end_time`].
//!
//! ```
//! use solitary::numeric::chain::{simulate, ChainConfig, Observe};
//!
//! let config = ChainConfig { balls: 30, ..ChainConfig::default() };
//! let run = simulate(&config, &Observe::default())?;
//! // The striker rebounds, the last ball leaves with most of the energy.
//! assert!(run.final_velocities[0] < 0.0 && run.final_velocities[29] > 0.9);
//! assert!(run.energy_error.abs() < 1e-12);
//! let delay = run.delay.expect("the wave has a middle part");
//! assert!(delay.spread < 1e-3 * delay.mean);
//! # Ok::<(), solitary::error::Error>(())
//! ```
//!
//! By the scaling symmetry of Sec. II, a run with delay `b` gives the wave of unit delay,
//! `v_unit(s) = b^((n+1)/(n-1)) v_k(t_peak_k + b s)`: [`unit_delay_profile`] samples it.

mod clock;
mod delay;
mod earliest;
mod error;
pub mod file;
mod model;
mod report;
mod run;
mod setup;
#[cfg(test)]
mod tests;
mod wave_start;

pub use clock::SeriesTimes;
pub use delay::{Delay, STEADY_SPREAD};
pub use error::ChainError;
pub use report::Report;
pub use setup::{ContactLaw, End, Setup, Start, Striker};
pub use wave_start::{Launched, UNCHANGED};

use serde::Serialize;

use crate::error::Result;
use crate::progress::{Progress, Quiet};
use run::{Plan, Record};

/// The default integration tolerance: the 100-ball chain then conserves energy to about
/// `5e-14`. The error grows with the length of the chain (about `2e-16` per ball), so longer
/// chains get a tighter one: see [`tolerance_for`].
pub const DEFAULT_TOLERANCE: f64 = 1e-14;
/// Below this a double-precision integration cannot meet its tolerance.
pub const MIN_TOLERANCE: f64 = 1e-15;
/// The longest chain simulated without `force`: 100 000 balls take 7 to 9 s and 25 MB
/// (measured on a 2-core machine, release build).
pub const MAX_BALLS: usize = 100_000;
/// The longest chain simulated even with `force`: the state takes about 300 bytes a ball, so
/// this bounds the memory near 3 GB before anything is allocated.
pub const HARD_MAX_BALLS: usize = 10_000_000;
/// The longest run to an end time without `force`, in units of the motion's own time
/// `x/v` (the compression that stores the largest initial kinetic energy in one contact,
/// over that velocity: 1.09 for the paper's chain). Between walls the balls never stop
/// colliding, and the integrator takes 110 to 180 steps a unit for 20 to 60 balls
/// (measured), so this is about a billion steps: some minutes for a short chain.
pub const MAX_DURATION: f64 = 1e7;
/// The longest run even with `force`.
pub const HARD_MAX_DURATION: f64 = 1e10;
/// The most samples (times times balls) recorded in a series.
pub const MAX_SAMPLES: usize = 50_000_000;

/// The default tolerance for a chain of `balls` balls: [`DEFAULT_TOLERANCE`] up to 1 000
/// balls, then shrinking in proportion to the length down to [`MIN_TOLERANCE`], so that the
/// energy error stays below `5e-13` up to 10 000 balls (measured: `5e-14` at 100 balls,
/// `2.5e-13` at 1 000, `4.9e-13` at 10 000; `4.9e-12` at 100 000, where the tolerance can go
/// no lower). At one tolerance the error is proportional to it and to the length.
pub fn tolerance_for(balls: usize) -> f64 {
    (DEFAULT_TOLERANCE * 1000.0 / balls.max(1) as f64).clamp(MIN_TOLERANCE, DEFAULT_TOLERANCE)
}

/// The paper's chain: uniform, free ends, struck at ball 1.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct ChainConfig {
    /// Number of balls `N`, at least 2.
    pub balls: usize,
    /// Exponent `n > 1` of the force law `F = [x]_+^n` (3/2 for Hertzian spheres).
    pub exponent: f64,
    /// Initial velocity of the first ball, positive.
    pub striker_velocity: f64,
    /// Tolerance of the integration, in `[MIN_TOLERANCE, 1)`: relative, and absolute in units
    /// of the smaller of the striker velocity and the compression that would store all its
    /// energy in one contact, `((n+1) v^2 / 2)^(1/(n+1))`.
    pub tolerance: f64,
}

impl Default for ChainConfig {
    /// The paper's run: 100 Hertzian balls struck at unit speed.
    fn default() -> ChainConfig {
        ChainConfig {
            balls: 100,
            exponent: 1.5,
            striker_velocity: 1.0,
            tolerance: DEFAULT_TOLERANCE,
        }
    }
}

impl ChainConfig {
    /// The same chain as a [`Setup`].
    pub fn setup(&self) -> Setup {
        let law = ContactLaw {
            stiffness: 1.0,
            exponent: self.exponent,
        };
        Setup::struck(self.balls, law, self.striker_velocity, self.tolerance)
    }

    /// Checks every parameter, with a message naming the first bad one.
    pub fn validate(&self) -> Result<()> {
        if self.striker_velocity.is_nan() || self.striker_velocity <= 0.0 {
            return Err(ChainError::StrikerVelocity {
                ball: 1,
                velocity: self.striker_velocity,
            }
            .into());
        }
        if self.balls < 2 {
            return Err(ChainError::TooFewBalls { balls: self.balls }.into());
        }
        if self.balls > MAX_BALLS {
            return Err(ChainError::TooManyBalls {
                balls: self.balls,
                limit: MAX_BALLS,
            }
            .into());
        }
        let setup = self.setup();
        setup.validate(false)?;
        check_scales(&setup)
    }
}

/// Refuses motions whose velocity, compression or force scale lies outside what double
/// precision can integrate with the leading edge of a wave below it.
/// The slowest motion simulated: at n = 3/2 strikers from about 1e-38 down never see the run
/// end (the step size collapses), so the limit keeps a margin; checked at n = 1.05 to 6.
const MIN_VELOCITY_SCALE: f64 = 1e-30;

fn check_scales(setup: &Setup) -> Result<()> {
    let (v, x) = run::scales(setup, largest_velocity(setup));
    let law = setup.contacts[0];
    let force = law.stiffness * x.powf(law.exponent);
    for (what, value, low) in [
        ("the velocity scale", v, MIN_VELOCITY_SCALE),
        ("the compression scale", x, 1e-150),
        ("the contact force scale", force, 1e-150),
    ] {
        if !(low..=1e150).contains(&value) {
            return Err(ChainError::Scale { what, value, low }.into());
        }
    }
    Ok(())
}

fn largest_velocity(setup: &Setup) -> f64 {
    match &setup.start {
        Start::Strikers(s) => s.iter().fold(0.0f64, |m, s| m.max(s.velocity.abs())),
        Start::Velocities(v) => v.iter().fold(0.0f64, |m, v| m.max(v.abs())),
        Start::Wave { peak, .. } => *peak,
    }
}

/// Refuses an end time whose run would take longer than [`MAX_DURATION`] units of the
/// motion's time (or [`HARD_MAX_DURATION`] with `force`) before any of it is integrated.
fn check_duration(setup: &Setup, force: bool) -> Result<()> {
    let Some(t) = setup.end_time else {
        return Ok(());
    };
    let unit = run::time_unit(setup, largest_velocity(setup));
    let units = t / unit;
    if units > HARD_MAX_DURATION {
        let limit = HARD_MAX_DURATION;
        return Err(ChainError::FarTooLongRun {
            t,
            units,
            unit,
            limit,
        }
        .into());
    }
    if units > MAX_DURATION && !force {
        let limit = MAX_DURATION;
        return Err(ChainError::LongRun {
            t,
            units,
            unit,
            limit,
        }
        .into());
    }
    Ok(())
}

/// Extra output to collect during a run.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Observe {
    /// Times at which to record all velocities ([`ChainRun::snapshots`]). The integration
    /// stops exactly at each, so values far below `1e-200` ahead of the wave are integrated
    /// ones, not interpolated.
    pub snapshot_times: Vec<f64>,
    /// Ball numbers (`1..=N`, as in the paper) to record at `series_times` (read off the
    /// dense output): velocities and the forces of their two contacts; with `positions`
    /// their displacements too. Energy and momentum are recorded at the same times.
    pub series_balls: Vec<usize>,
    pub series_times: SeriesTimes,
    pub positions: bool,
}

impl Observe {
    /// Past an end time the balls are still colliding (between walls, say), so nothing is
    /// observed there; past the end of a run that stops by itself they fly freely and are.
    fn validate(&self, balls: usize, end_time: Option<f64>) -> Result<()> {
        let listed: &[f64] = match &self.series_times {
            SeriesTimes::At(times) => times,
            SeriesTimes::Every(_) => &[],
        };
        for (what, times) in [("snapshot", &self.snapshot_times[..]), ("series", listed)] {
            if let Some(&t) = times.iter().find(|t| !(**t >= 0.0 && t.is_finite())) {
                return Err(ChainError::ObservationTime { what, t }.into());
            }
            if let Some(end) = end_time
                && let Some(&t) = times.iter().find(|&&t| t > end)
            {
                return Err(ChainError::AfterEnd { what, t, end }.into());
            }
        }
        if let Some(&ball) = self.series_balls.iter().find(|&&b| b == 0 || b > balls) {
            return Err(ChainError::NoSuchBall { ball, balls }.into());
        }
        let times = match self.series_times {
            SeriesTimes::At(ref times) => times.len(),
            SeriesTimes::Every(step) => {
                if !(step > 0.0 && step.is_finite()) {
                    return Err(ChainError::SeriesStep { step }.into());
                }
                // Without an end time the grid's length is known only at the end: the run
                // checks it as it grows.
                end_time.map_or(0, |end| grid_length(end, step))
            }
        };
        let count = times
            .saturating_mul(self.series_balls.len().max(1))
            .saturating_add(self.snapshot_times.len().saturating_mul(balls));
        if count > MAX_SAMPLES {
            return Err(ChainError::TooManySamples {
                count,
                limit: MAX_SAMPLES,
            }
            .into());
        }
        Ok(())
    }
}

/// The number of times `0, step, 2 step, ..` up to `end` (saturating).
fn grid_length(end: f64, step: f64) -> usize {
    // `as` saturates a quotient too large for a usize.
    ((end / step).floor() as usize).saturating_add(1)
}

/// The results of a run. Vectors over balls start with ball 1.
#[derive(Clone, Debug, Serialize)]
pub struct ChainRun {
    pub tolerance: f64,
    /// When the run ended: from then on every ball flies freely (to within the tolerance),
    /// or the end time given.
    pub final_time: f64,
    /// Velocity of every ball at `final_time`.
    pub final_velocities: Vec<f64>,
    /// `(E_final - E_0) / E_0`, kinetic and elastic energy at the end against the start.
    pub energy_error: f64,
    /// Largest `|E(t) - E_0| / E_0` over the ends of all steps.
    pub max_energy_drift: f64,
    /// At the end, the elastic energy of closed contacts of the runs plus `(v_i - v_(i+1))^2
    /// / 4` for every pair of their neighbours still closing in, relative to `E_0`: what
    /// later collisions could redistribute; at most the tolerance.
    pub unspent_energy: f64,
    /// `(P_final - P_0) / |P_0|` (or the change of momentum itself when `P_0` is 0): the
    /// dynamics conserve momentum exactly without walls, so this is rounding alone there.
    pub momentum_error: f64,
    /// Time of each ball's velocity maximum (the zero of its acceleration going from
    /// positive to negative; the highest if there are several). `None` for a ball at a free
    /// end, and for a ball that never peaks.
    pub peak_times: Vec<Option<f64>>,
    /// The velocity at each of those maxima.
    pub peak_velocities: Vec<Option<f64>>,
    /// The steady delay between peaks; `None` if the chain is too short.
    pub delay: Option<Delay>,
    /// For a chain started with the exact wave, how it came through: `None` where it cannot
    /// travel ten balls before it is compared (ten balls short of the end, or at the end
    /// time).
    pub launched: Option<Launched>,
    /// One per [`Observe::snapshot_times`], in that order.
    pub snapshots: Vec<Snapshot>,
    /// Present if [`Observe::series_balls`] was not empty.
    pub series: Option<Trace>,
    pub stats: RunStats,
}

/// All velocities at one time.
#[derive(Clone, Debug, Serialize)]
pub struct Snapshot {
    pub time: f64,
    pub velocities: Vec<f64>,
    /// Number (`1..=N`) of the fastest ball: the crest of the wave.
    pub crest: usize,
}

/// Chosen balls on a time grid, with the energy and momentum of the whole chain.
#[derive(Clone, Debug, Serialize)]
pub struct Trace {
    pub times: Vec<f64>,
    /// Ball numbers (`1..=N`).
    pub balls: Vec<usize>,
    /// `velocities[b][i]` is ball `balls[b]` at `times[i]`.
    pub velocities: Vec<Vec<f64>>,
    /// Displacements from the start, when asked for.
    pub positions: Option<Vec<Vec<f64>>>,
    /// Forces of the contact behind and ahead of each ball.
    pub forces_behind: Vec<Vec<f64>>,
    pub forces_ahead: Vec<Vec<f64>>,
    /// Total energy and momentum at each time.
    pub energy: Vec<f64>,
    pub momentum: Vec<f64>,
}

/// Work done by a run.
#[derive(Clone, Copy, Debug, Serialize)]
pub struct RunStats {
    /// Accepted integration steps.
    pub steps: usize,
    /// Rejected step attempts (with the steps taken back).
    pub rejected: usize,
    pub rhs_evaluations: usize,
    /// Events located: contact switches and velocity peaks.
    pub events: usize,
    /// Contacts that opened or closed as events of the motion.
    pub contact_openings: usize,
    pub contact_closings: usize,
    /// Contacts behind the wave opened because their force had become too small to matter:
    /// see the module documentation.
    pub unresolved_releases: usize,
    /// Collisions slower than the velocity resolution, resolved as instantaneous.
    pub instantaneous_collisions: usize,
    /// Steps taken back because the integrated balls did not reach far enough.
    pub retreats: usize,
    /// The most balls integrated at once.
    pub widest: usize,
}

/// A ball's velocity rescaled to the wave of unit delay; see [`unit_delay_profile`].
#[derive(Clone, Debug, Serialize)]
pub struct Profile {
    /// Ball number (`1..=N`).
    pub ball: usize,
    /// The measured delay `b` of the simulated wave.
    pub delay: f64,
    /// When the ball's velocity peaks.
    pub peak_time: f64,
    /// `(n+1)/(n-1)`: velocities scale with `b` to this power.
    pub velocity_exponent: f64,
    pub s: Vec<f64>,
    /// `v_unit(s) = b^((n+1)/(n-1)) v_ball(peak_time + b s)`.
    pub velocity: Vec<f64>,
}

/// Integrates the paper's chain from the impact until nothing can change any more.
pub fn simulate(config: &ChainConfig, observe: &Observe) -> Result<ChainRun> {
    config.validate()?;
    simulate_setup(&config.setup(), observe, false, &Quiet)
}

/// Integrates `setup` until nothing can change any more (or its end time), reporting the
/// wave's progress (balls passed) to `progress`. `force` lifts the limit of [`MAX_BALLS`],
/// which is checked before anything of the chain's size is allocated.
pub fn simulate_setup(
    setup: &Setup,
    observe: &Observe,
    force: bool,
    progress: &dyn Progress,
) -> Result<ChainRun> {
    setup.validate(force)?;
    check_scales(setup)?;
    check_duration(setup, force)?;
    observe.validate(setup.balls(), setup.end_time)?;
    let series_balls: Vec<usize> = observe.series_balls.iter().map(|b| b - 1).collect();
    let plan = Plan {
        landings: &observe.snapshot_times,
        series_balls: &series_balls,
        series_times: &observe.series_times,
        positions: observe.positions,
    };
    let record = run::run(setup, &plan, progress)?;
    let run = summarize(setup, observe, record)?;
    check_finite(&run)?;
    check_energy(&run)?;
    Ok(run)
}

/// Checks what [`unit_delay_profile`] checks before its two runs, for a caller that has
/// other work to do before it.
pub fn check_profile(config: &ChainConfig, ball: usize, s: &[f64]) -> Result<()> {
    config.validate()?;
    if ball < 2 || ball >= config.balls {
        return Err(ChainError::ProfileBall {
            ball,
            last: config.balls - 1,
        }
        .into());
    }
    if let Some(&s) = s.iter().find(|s| !s.is_finite()) {
        return Err(ChainError::ProfileSample { s }.into());
    }
    Ok(())
}

/// Samples the velocity of `ball` (`2..N`) rescaled to unit delay at the given `s`.
///
/// Two runs: the first measures the ball's peak time and the delay, the second stops
/// exactly at each `t = t_peak + b s`, so that far from the crest the samples keep the
/// relative accuracy of integrated values. Every `s` must give `t >= 0`.
pub fn unit_delay_profile(config: &ChainConfig, ball: usize, s: &[f64]) -> Result<Profile> {
    check_profile(config, ball, s)?;
    let first = simulate(config, &Observe::default())?;
    profile_checked(config, &first, ball, s)
}

/// [`unit_delay_profile`] after its first run, `first` (a run of `config`, observed in any
/// way: observing does not change the motion beyond the tolerance), so that a caller that
/// has one does not run it again. Checks as [`check_profile`] does.
pub fn profile_after(
    config: &ChainConfig,
    first: &ChainRun,
    ball: usize,
    s: &[f64],
) -> Result<Profile> {
    check_profile(config, ball, s)?;
    profile_checked(config, first, ball, s)
}

fn profile_checked(
    config: &ChainConfig,
    first: &ChainRun,
    ball: usize,
    s: &[f64],
) -> Result<Profile> {
    let delay = first.delay.ok_or(ChainError::TooShortForDelay {
        balls: config.balls,
    })?;
    let peak_time = first.peak_times[ball - 1].ok_or(ChainError::NoPeak { ball })?;
    let b = delay.mean;
    let times: Vec<f64> = s.iter().map(|s| peak_time + b * s).collect();
    if let Some(i) = times.iter().position(|&t| t < 0.0) {
        return Err(ChainError::ProfileBeforeImpact {
            s: s[i],
            min: -peak_time / b,
        }
        .into());
    }
    let plan = Plan {
        landings: &times,
        series_balls: &[],
        series_times: &SeriesTimes::default(),
        positions: false,
    };
    let record = run::run(&config.setup(), &plan, &Quiet)?;
    let n = config.exponent;
    let velocity_exponent = (n + 1.0) / (n - 1.0);
    let scale = b.powf(velocity_exponent);
    let velocity: Vec<f64> = record.landed.iter().map(|v| scale * v[ball - 1]).collect();
    if !scale.is_finite() || velocity.iter().any(|v| !v.is_finite()) {
        return Err(ChainError::ProfileOverflow {
            delay: b,
            exponent: velocity_exponent,
        }
        .into());
    }
    Ok(Profile {
        ball,
        delay: b,
        peak_time,
        velocity_exponent,
        s: s.to_vec(),
        velocity,
    })
}

fn crest(velocities: &[f64]) -> usize {
    let fastest = velocities
        .iter()
        .enumerate()
        .max_by(|a, b| a.1.total_cmp(b.1))
        .map_or(0, |(i, _)| i);
    fastest + 1
}

fn summarize(setup: &Setup, observe: &Observe, mut record: Record) -> Result<ChainRun> {
    let peak_times: Vec<Option<f64>> = record.peaks.iter().map(|p| p.map(|(t, _)| t)).collect();
    let peak_velocities: Vec<Option<f64>> =
        record.peaks.iter().map(|p| p.map(|(_, v)| v)).collect();
    let delay = delay::measure(&peak_times);
    let launched = match record.probe.take() {
        Some((launch, probe)) => {
            let at_probe = record.landed.pop().unwrap_or_default();
            Some(launch.compare(probe, &at_probe, delay, &peak_velocities)?)
        }
        None => None,
    };
    let snapshots = observe
        .snapshot_times
        .iter()
        .zip(record.landed)
        .map(|(&time, velocities)| Snapshot {
            time,
            crest: crest(&velocities),
            velocities,
        })
        .collect();
    let samples = record.samples;
    let times = observe.series_times.taken(samples.energy.len());
    let series = (!observe.series_balls.is_empty()).then(|| Trace {
        times,
        balls: observe.series_balls.clone(),
        velocities: samples.velocity,
        positions: observe.positions.then_some(samples.position),
        forces_behind: samples.force_behind,
        forces_ahead: samples.force_ahead,
        energy: samples.energy,
        momentum: samples.momentum,
    });
    let p0 = record.initial_momentum;
    let momentum_error = if p0 == 0.0 {
        record.final_momentum
    } else {
        (record.final_momentum - p0) / p0.abs()
    };
    let e0 = record.initial_energy;
    Ok(ChainRun {
        tolerance: setup.tolerance,
        final_time: record.final_time,
        energy_error: (record.final_energy - e0) / e0,
        max_energy_drift: record.max_energy_drift,
        unspent_energy: record.unspent_energy,
        momentum_error,
        delay,
        peak_velocities,
        peak_times,
        launched,
        final_velocities: record.final_velocities,
        snapshots,
        series,
        stats: RunStats {
            steps: record.stats.steps,
            rejected: record.stats.rejected,
            rhs_evaluations: record.stats.rhs_evaluations,
            events: record.stats.events,
            contact_openings: record.openings,
            contact_closings: record.closings,
            unresolved_releases: record.releases,
            instantaneous_collisions: record.instantaneous,
            retreats: record.retreats,
            widest: record.widest,
        },
    })
}

/// An energy error above this is a motion not to be trusted, whatever the tolerance: the
/// runs here keep theirs below `1e-9` (a chain between walls to 5 000 time units: `2e-10`),
/// and a contact lost by the event logic once gave `3e-2`.
pub const MAX_ENERGY_ERROR: f64 = 1e-3;

/// Refuses a run whose final state, counted afresh, has not kept the energy it started with
/// (the running count, [`ChainRun::max_energy_drift`], follows the runs and could miss a
/// contact lost between them).
fn check_energy(run: &ChainRun) -> Result<()> {
    if run.energy_error.abs() > MAX_ENERGY_ERROR {
        return Err(ChainError::EnergyNotKept {
            error: run.energy_error,
            limit: MAX_ENERGY_ERROR,
        }
        .into());
    }
    Ok(())
}

/// The integrator never accepts a non-finite state, so this is a guard, not a filter.
fn check_finite(run: &ChainRun) -> Result<()> {
    let scalars = [
        run.final_time,
        run.energy_error,
        run.max_energy_drift,
        run.unspent_energy,
        run.momentum_error,
    ];
    let finite = scalars.iter().all(|x| x.is_finite())
        && run.final_velocities.iter().all(|v| v.is_finite())
        && run
            .snapshots
            .iter()
            .all(|s| s.velocities.iter().all(|v| v.is_finite()))
        && run
            .series
            .as_ref()
            .is_none_or(|s| s.velocities.iter().flatten().all(|v| v.is_finite()));
    if finite {
        Ok(())
    } else {
        Err(ChainError::NonFinite.into())
    }
}
