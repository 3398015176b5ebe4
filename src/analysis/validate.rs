//! The asymptotic solution held against independent numerics.
//!
//! [`validate`] tabulates, for each truncation after `V_2K` and for Nesterenko's
//! approximation, the error against (a) the exact travelling wave ([`crate::numeric::wave`])
//! and (b) a ball's velocity in the simulated chain rescaled to unit delay
//! ([`crate::numeric::chain`]), and how well (a) and (b) agree with each other. [`sweep`] runs
//! over several `n` near 1 and fits the slope of `log(max error)` against `log e`, which must be
//! `2K + 2`: the first neglected term is `e^(2K+2) V_(2K+2)` in the exponent.

use serde::Serialize;

use super::AnalysisError;
use super::fit::power;
use super::reference::{MIN_DIGITS, Measured, Reference};
use super::truncation_label;
use crate::engine::coefficients::Coefficients;
use crate::error::Result;
use crate::numeric::chain::{ChainConfig, tolerance_for, unit_delay_profile};
use crate::numeric::eval::Formula;
use crate::numeric::nesterenko::Nesterenko;
use crate::numeric::sum::terms::e_of;
use crate::progress::{Progress, checkpoint};

/// Half-width of the core in slow time: errors are measured over `|tau| <= 3`.
pub const CORE_TAU: f64 = 3.0;
/// Times (unit delay) at which relative errors are reported.
pub const REPORT_TIMES: [f64; 4] = [0.0, 2.0, 3.0, 4.0];
/// Samples over the core `0 <= t <= 3/e` (both solutions are even).
const CORE_SAMPLES: usize = 601;

/// Errors of one approximation.
#[derive(Clone, Debug, Serialize)]
pub struct Row {
    /// `"V0"` (the Gaussian), `"V0..V2"`, ..., or `"Nesterenko"`.
    pub label: String,
    /// The truncation `K`, or `None` for Nesterenko's approximation.
    pub order: Option<usize>,
    /// `max |v_approx - v_exact|` over the core.
    pub max_error_wave: f64,
    /// `(v_approx - v_exact) / v_exact` at [`REPORT_TIMES`].
    pub relative_error_wave: Vec<f64>,
    /// The same against the simulated ball, when a simulation was run.
    pub max_error_simulation: Option<f64>,
    pub relative_error_simulation: Option<Vec<f64>>,
    /// Where a truncated exponent turns upward again (positive leading coefficient).
    pub turns_upward_at: Option<f64>,
    /// Whether `max_error_wave` is [`RESOLVED`] against the reference's accuracy, so that
    /// it holds three digits (if not, it is an upper bound).
    pub resolved: bool,
}

#[derive(Clone, Debug, Serialize)]
pub struct Validation {
    pub n: f64,
    pub e: f64,
    pub parameterization: &'static str,
    /// The core is `|t| <= core_t = 3/e`.
    pub core_t: f64,
    pub report_times: Vec<f64>,
    pub rows: Vec<Row>,
    /// `max |v_simulation - v_exact|` over the core.
    pub wave_vs_simulation: Option<f64>,
    /// The simulated ball and chain, if any.
    pub simulated_ball: Option<usize>,
    pub chain: Option<ChainConfig>,
    /// The advance-delay equation's residual of the reference, relative to the peak force.
    pub exact_wave_residual: f64,
    /// The digits of the multiprecision reference, chosen for the smallest error.
    pub reference_digits: usize,
    /// Its absolute accuracy relative to its peak.
    pub reference_accuracy: f64,
}

pub(super) fn core_times(e: f64) -> Vec<f64> {
    let end = CORE_TAU / e;
    (0..CORE_SAMPLES)
        .map(|i| end * i as f64 / (CORE_SAMPLES - 1) as f64)
        .collect()
}

/// The simulated ball's profile at unit delay, sampled at `times` (and their negatives,
/// averaged: the simulated wave is even only up to transients from the impact).
struct Simulated {
    at: Vec<f64>,
    at_report: Vec<f64>,
}

fn simulated(chain: &ChainConfig, ball: usize, times: &[f64]) -> Result<Simulated> {
    let mut s: Vec<f64> = times.iter().flat_map(|&t| [t, -t]).collect();
    s.extend(REPORT_TIMES.iter().flat_map(|&t| [t, -t]));
    let profile = unit_delay_profile(chain, ball, &s)?;
    let even = |i: usize| 0.5 * (profile.velocity[2 * i] + profile.velocity[2 * i + 1]);
    Ok(Simulated {
        at: (0..times.len()).map(even).collect(),
        at_report: (times.len()..times.len() + REPORT_TIMES.len())
            .map(even)
            .collect(),
    })
}

/// The balls of a chain of `balls` whose crest comes late enough after the impact for every
/// sample of the comparison at `n` (the core `|t| <= 3/e` and the report times): `(lowest,
/// highest, reach)`, with `reach` the number of delays needed before the crest.
pub fn ball_range(c: &Coefficients, n: f64, balls: usize) -> Result<(usize, usize, f64)> {
    let reach = (CORE_TAU / e_of(c.param, n)?).max(REPORT_TIMES[REPORT_TIMES.len() - 1]);
    // Ball b peaks about b - 1/2 delays after the impact; one more delay of margin.
    Ok((reach.ceil() as usize + 2, balls.saturating_sub(1), reach))
}

/// The paper's chain and ball 50 where the wave forms within a few tens of balls; near
/// `n = 1` a chain long enough for the launched wave to be steady at the compared ball.
///
/// The striker's pulse sheds a dispersive train that the solitary wave outruns only slowly
/// as `n` approaches 1: the delay between peaks settles after about 43 balls at `n = 3/2`
/// and 2 200 at `n = 1.01` (`simulate`'s fitted range), i.e. about `22/(n-1)` balls. Where
/// that is past ball 50 the chain is three times as long, and the ball sits one core width
/// before its far end.
pub fn default_chain(c: &Coefficients, n: f64) -> Result<(ChainConfig, usize)> {
    let steady = (22.0 / (n - 1.0)).ceil();
    if !(steady.is_finite() && steady > 50.0) {
        return Ok((ChainConfig::default(), 50));
    }
    let balls = (3 * steady as usize).div_ceil(100) * 100;
    let (_, _, reach) = ball_range(c, n, balls)?;
    Ok((
        ChainConfig {
            balls,
            tolerance: tolerance_for(balls),
            ..ChainConfig::default()
        },
        balls - reach.ceil() as usize - 2,
    ))
}

/// Tabulates every truncation in `orders` (each `<= c.order()`) and Nesterenko's
/// approximation at exponent `n`, against the exact wave and, if `chain` is given, against
/// ball `ball` of that simulated chain (inside [`ball_range`]).
///
/// The exact wave is the multiprecision [`Reference`], with as many digits as the smallest
/// error needs for three of its own ([`measure`]).
pub fn validate(
    c: &Coefficients,
    n: f64,
    orders: &[usize],
    chain: Option<(ChainConfig, usize)>,
    progress: &dyn Progress,
) -> Result<Validation> {
    if orders.is_empty() {
        return Err(AnalysisError::NoOrders.into());
    }
    let e = e_of(c.param, n)?;
    if let Some((config, ball)) = &chain {
        let (lowest, highest, reach) = ball_range(c, n, config.balls)?;
        if lowest > highest {
            return Err(AnalysisError::ChainTooShort {
                balls: config.balls,
                needed: lowest + 1,
                reach,
            }
            .into());
        }
        if !(lowest..=highest).contains(ball) {
            return Err(AnalysisError::BallOutOfRange {
                ball: *ball,
                lowest,
                highest,
                reach,
            }
            .into());
        }
    }
    progress.stage(
        &format!("validating {} truncations at n = {n}", orders.len()),
        3,
    );
    let times = core_times(e);
    let sim = match &chain {
        Some((config, ball)) => Some(simulated(
            &ChainConfig {
                exponent: n,
                ..*config
            },
            *ball,
            &times,
        )?),
        None => None,
    };
    progress.advance(1);
    checkpoint(progress)?;
    let (measured, rows) = measure(c, n, orders, &times, MAX_REFERENCE_DIGITS)?;
    let reference = measured.reference();
    progress.advance(2);
    let nest = Nesterenko::new(n)?;
    let exact = measured.exact();
    let against_simulation = |v: &dyn Fn(f64) -> f64, s: &Simulated| {
        let max = times
            .iter()
            .zip(&s.at)
            .map(|(&t, r)| (v(t) - r).abs())
            .fold(0.0, f64::max);
        let relative = REPORT_TIMES
            .iter()
            .zip(&s.at_report)
            .map(|(&t, r)| (v(t) - r) / r)
            .collect();
        (max, relative)
    };
    let mut table = Vec::with_capacity(orders.len() + 1);
    for (row, &k) in rows.into_iter().zip(orders) {
        let f = Formula::new(c, k, n)?;
        let (max_sim, relative_sim) = sim
            .as_ref()
            .map(|s| against_simulation(&|t| f.velocity(t), s))
            .unzip();
        table.push(Row {
            label: truncation_label(k),
            order: Some(k),
            max_error_simulation: max_sim,
            relative_error_simulation: relative_sim,
            turns_upward_at: f.turning_point(),
            ..row
        });
    }
    let (max_sim, relative_sim) = sim
        .as_ref()
        .map(|s| against_simulation(&|t| nest.velocity(t), s))
        .unzip();
    let nest_max = measured.max_error_of(&|t| nest.velocity(t));
    table.push(Row {
        label: "Nesterenko".into(),
        order: None,
        max_error_wave: nest_max,
        relative_error_wave: REPORT_TIMES
            .iter()
            .map(|&t| measured.relative_error_of(nest.velocity(t), t))
            .collect(),
        resolved: nest_max >= RESOLVED * reference.accuracy() * reference.peak(),
        max_error_simulation: max_sim,
        relative_error_simulation: relative_sim,
        turns_upward_at: None,
    });
    let wave_vs_simulation = sim.as_ref().map(|s| {
        s.at.iter()
            .zip(&exact)
            .map(|(a, b)| (a - b).abs())
            .fold(0.0, f64::max)
    });
    progress.advance(3);
    Ok(Validation {
        n,
        e,
        parameterization: c.param.name(),
        core_t: CORE_TAU / e,
        report_times: REPORT_TIMES.to_vec(),
        rows: table,
        wave_vs_simulation,
        simulated_ball: chain.map(|(_, b)| b),
        chain: chain.map(|(c, _)| ChainConfig { exponent: n, ..c }),
        exact_wave_residual: reference.equation_residual(),
        reference_digits: reference.digits(),
        reference_accuracy: reference.accuracy(),
    })
}

/// An error is resolved, to three digits, when it is this many times the reference's
/// accuracy.
pub const RESOLVED: f64 = 1e3;
/// The most digits `validate` asks of the reference; an error below that many is reported
/// as not resolved.
pub const MAX_REFERENCE_DIGITS: usize = 64;

/// The errors of the truncations `orders` at `n` over `times`, against a reference with
/// enough digits for every error to be [`RESOLVED`]: first [`MIN_DIGITS`], then as many as
/// the smallest error measured needs, with four digits of margin (each pass can only find an
/// error down to its own accuracy, so one that sits at it asks for 16 more digits), at most
/// `max_digits`. Only the wave fields of the rows are filled.
pub fn measure(
    c: &Coefficients,
    n: f64,
    orders: &[usize],
    times: &[f64],
    max_digits: usize,
) -> Result<(Measured, Vec<Row>)> {
    let top = orders.iter().copied().max().unwrap_or(0);
    let mut digits = MIN_DIGITS;
    loop {
        let measured = Measured::new(c, top, Reference::new(n, digits)?, times)?;
        let reference = measured.reference();
        let floor = reference.accuracy() * reference.peak();
        let rows: Vec<Row> = orders
            .iter()
            .map(|&k| {
                let max = measured.max_error(k);
                Row {
                    label: truncation_label(k),
                    order: Some(k),
                    max_error_wave: max,
                    relative_error_wave: REPORT_TIMES
                        .iter()
                        .map(|&t| measured.relative_error_at(k, t))
                        .collect(),
                    resolved: max >= RESOLVED * floor,
                    max_error_simulation: None,
                    relative_error_simulation: None,
                    turns_upward_at: None,
                }
            })
            .collect();
        let smallest = rows
            .iter()
            .map(|r| r.max_error_wave)
            .filter(|e| e.is_finite())
            .fold(f64::INFINITY, f64::min);
        let peak = reference.peak();
        if rows.iter().all(|r| r.resolved) || digits >= max_digits {
            return Ok((measured, rows));
        }
        let needed = (-(smallest / peak).log10()).ceil() as usize + 4;
        digits = needed.max(digits + 16).min(max_digits);
    }
}

/// The error of one truncation at several `e`, and the fitted power.
#[derive(Clone, Debug, Serialize)]
pub struct SweepRow {
    pub order: usize,
    pub expected_slope: usize,
    pub fitted_slope: f64,
    /// `(e, max error over the core)`.
    pub errors: Vec<(f64, f64)>,
    pub passed: bool,
}

#[derive(Clone, Debug, Serialize)]
pub struct Sweep {
    pub ns: Vec<f64>,
    pub rows: Vec<SweepRow>,
    /// A fitted slope may differ from `2K + 2` by at most this.
    pub tolerance: f64,
}

impl Sweep {
    pub fn passed(&self) -> bool {
        self.rows.iter().all(|r| r.passed)
    }
}

/// What `solitary validate` reports: the comparison and, if run, the sweep.
#[derive(Clone, Debug, Serialize)]
pub struct Report {
    pub validation: Validation,
    pub sweep: Option<Sweep>,
    /// Whether the sweep, if any, passed.
    pub passed: bool,
}

impl Report {
    pub fn new(validation: Validation, sweep: Option<Sweep>) -> Report {
        let passed = sweep.as_ref().is_none_or(Sweep::passed);
        Report {
            validation,
            sweep,
            passed,
        }
    }
}

/// Default exponents for the sweep: `e` from 0.1 to 0.2, small enough for the leading
/// neglected term to dominate and large enough for the error of `V_8` to stay far above the
/// exact wave's own accuracy.
pub const SWEEP_E: [f64; 5] = [0.1, 0.12, 0.14, 0.17, 0.2];
pub const SWEEP_TOLERANCE: f64 = 0.25;

/// Fits the convergence rate of each truncation in `orders` over the exponents `ns`.
pub fn sweep(
    c: &Coefficients,
    ns: &[f64],
    orders: &[usize],
    progress: &dyn Progress,
) -> Result<Sweep> {
    if ns.len() < 2 {
        return Err(AnalysisError::TooFewExponents { count: ns.len() }.into());
    }
    progress.stage(
        &format!("convergence sweep over {} exponents", ns.len()),
        ns.len() as u64,
    );
    // One exponent per thread: each reference is independent, and their costs differ
    // (the one nearest n = 1 is the widest).
    let per_n: Vec<Result<Vec<f64>>> = std::thread::scope(|scope| {
        let handles: Vec<_> = ns
            .iter()
            .map(|&n| {
                scope.spawn(move || -> Result<Vec<f64>> {
                    let times = core_times(e_of(c.param, n)?);
                    let (_, rows) = measure(c, n, orders, &times, MAX_REFERENCE_DIGITS)?;
                    Ok(rows.iter().map(|r| r.max_error_wave).collect())
                })
            })
            .collect();
        handles
            .into_iter()
            .enumerate()
            .map(|(i, h)| {
                let result = h.join().expect("a sweep thread panicked");
                progress.advance(i as u64 + 1);
                result
            })
            .collect()
    });
    checkpoint(progress)?;
    let mut errors: Vec<Vec<(f64, f64)>> = vec![Vec::new(); orders.len()];
    for (&n, maxima) in ns.iter().zip(per_n) {
        let e = e_of(c.param, n)?;
        for (row, max) in errors.iter_mut().zip(maxima?) {
            row.push((e, max));
        }
    }
    let rows = orders
        .iter()
        .zip(errors)
        .map(|(&k, errors)| {
            let fitted = power(&errors);
            let expected = 2 * k + 2;
            SweepRow {
                order: k,
                expected_slope: expected,
                fitted_slope: fitted,
                passed: (fitted - expected as f64).abs() <= SWEEP_TOLERANCE,
                errors,
            }
        })
        .collect();
    Ok(Sweep {
        ns: ns.to_vec(),
        rows,
        tolerance: SWEEP_TOLERANCE,
    })
}
