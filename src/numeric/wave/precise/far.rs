//! The far field of the multiprecision wave: the leading-edge march of
//! [`crate::numeric::wave::edge`] in the working precision, started from the core.
//!
//! The march is the double-precision one with its parameters set for the digits: nodes on
//! multiples of `2^-40` (so that they, their differences and `t ± 1` are exact), Gauss–
//! Legendre rules long enough for `exp` of a polynomial that changes by the step, wider
//! interpolation stencils and a finer start (the error of a stencil of `2q` nodes spaced
//! `h` is about `(h/d)^(2q)`, `d` the distance to the nearest singularity of `ln v`, of
//! order 1), sums cut only where the terms fall below the working precision, and a
//! tolerance below the digits asked.

use super::PreciseWave;
use crate::bignum::float::Float;
use crate::error::Result;
use crate::numeric::wave::edge::local_stencil;
use crate::numeric::wave::edge::march::{self, Setup, Stop};
use crate::numeric::wave::edge::quadrature::Interpolant;
use crate::numeric::wave::{Depth, Edge, EdgeOptions, Wave, WaveError};

/// New nodes lie on multiples of this.
const QUANTUM: f64 = 1.0 / (1u64 << 40) as f64;
/// The march starts where the core's `v` is this fraction of its peak.
const START: f64 = 1e-2;
/// The overlap with the core is compared down to this fraction of the peak.
const OVERLAP_FLOOR: f64 = 1e-6;
/// The most nodes one march may have (each holds its stencil weights at every Gauss point:
/// 20 000 nodes took 1 GiB).
pub(super) const MAX_NODES: usize = 8_000;

/// The marched leading edge, `t` increasing from a stencil beyond `end` to a stencil above
/// the start.
#[derive(Clone, Debug)]
pub(super) struct FarField {
    t: Vec<f64>,
    ln_v: Vec<Float>,
    ln_r: Vec<Float>,
    half_stencil: usize,
    pub(super) end: f64,
    /// See [`super::Accuracy::edge_agreement`] and [`super::Accuracy::overlap`].
    pub(super) agreement: f64,
    pub(super) overlap: f64,
}

/// The march's parameters for `digits` digits of `ln v`.
struct Parameters {
    half_stencil: usize,
    gauss_points: usize,
    step: f64,
    max_step: f64,
    cut: f64,
    tolerance: f64,
}

impl Parameters {
    fn new(n: f64, digits: usize, spectral_spacing: f64, refine: bool) -> Parameters {
        let digits = digits as f64;
        // Steps in ln v of 2 (1 for the check), and at most 1/32 in t near the start.
        let step = if refine { 1.0 } else { 2.0 };
        let coarse = (2.0 / 3.0 * spectral_spacing).min(1.0 / 32.0);
        let mut max_step = 2f64.powi(coarse.log2().floor() as i32);
        if refine {
            max_step /= 2.0;
        }
        // The distance to the nearest singularity of ln v: about 1 up to n = 3/2, shrinking
        // like 1/n^2 as the wave narrows (at n = 3 the stencils of the n = 3/2 rule left the
        // values good to 2e-28 against a 40-digit wave's; with d = 0.26, to 6e-32).
        let distance = (1.5 / n).powi(2).min(1.0);
        let half_stencil = ((digits + 2.0) / (2.0 * (distance / max_step).log10())).ceil() as usize;
        Parameters {
            half_stencil: half_stencil.max(6),
            gauss_points: gauss_points_for(step, digits + 2.0),
            step,
            max_step,
            cut: (digits + 4.0) * std::f64::consts::LN_10,
            tolerance: 10f64.powf(-(digits + 1.0)),
        }
    }

    /// A delay and a stencil: the grid's extent beyond the reported end.
    fn span(&self) -> f64 {
        1.0 + 2.0 * (self.half_stencil as f64 + 1.0) * self.max_step
    }
}

/// The fewest Gauss–Legendre points whose error for `exp` of a function changing by `step`
/// over the interval is below `10^-digits`: `step^2m (m!)^4 / ((2m+1) ((2m)!)^3)`.
fn gauss_points_for(step: f64, digits: f64) -> usize {
    let ln_factorial = |k: usize| (1..=k).map(|i| (i as f64).ln()).sum::<f64>();
    (2..200)
        .find(|&m| {
            let ln_error = 2.0 * m as f64 * step.ln() + 4.0 * ln_factorial(m)
                - ((2 * m + 1) as f64).ln()
                - 3.0 * ln_factorial(2 * m);
            ln_error < -digits * std::f64::consts::LN_10
        })
        .unwrap_or(200)
}

/// Marches from the core out to `reach` (and `reach + 1` for `R`), twice, the first guess
/// from `double`'s leading edge.
pub(super) fn march(wave: &PreciseWave, double: &Wave, reach: f64) -> Result<FarField> {
    let digits = wave.digits + super::DISCRETISATION_GUARD - 2;
    let spacing = 0.5 / wave.cosine.m as f64;
    let peak = wave.peak_velocity.to_f64();
    let start = core_crossing(wave, START * peak)?;
    let start = (start / QUANTUM).floor() * QUANTUM;
    let stop = Stop::Time(-reach - 1.0);
    let values = Parameters::new(wave.n, digits, spacing, false);
    let check = Parameters::new(wave.n, digits, spacing, true);
    // The end of a grid spoils `ln v` within about two delays of it (further as n nears 1,
    // where the values beyond weigh more), so the check's grid goes a delay further than the
    // values', lest it be spoilt alike: with its own, shorter, span its `ln v` was off by
    // 2e-28 at t = -5 (n = 3/2, 32 digits), where the values' was good to 1e-33 and its `R` to
    // 1e-37.
    let span = values.span().max(check.span());
    let check_span = span + 1.0;
    // Beyond the grid of a guess the march falls back on extrapolation. Where the
    // double-precision edge cannot reach as far (its own node budget), it still goes deeper
    // than the check march could (steps of 1 in `ln v`), which is enough to say where that
    // ends.
    let edge_to = |depth| {
        double.leading_edge(&EdgeOptions {
            depth,
            ..EdgeOptions::default()
        })
    };
    let edge = edge_to(Depth::Time(-reach - 1.0 - check_span - 1.0))
        .or_else(|_| edge_to(Depth::LnVelocity(-1.1 * MAX_NODES as f64)))
        .ok();
    if let Some(edge) = &edge {
        within_budget(
            wave,
            edge,
            [(&values, span), (&check, check_span)],
            start,
            reach,
        )?;
    }
    let prior = edge.as_ref().map(|e| (&e.t[..], &e.ln_v[..]));
    let coarse = run(wave, values, start, stop, span, prior)?;
    let fine = run(wave, check, start, stop, check_span, prior)?;
    // Compared where the values are read: `v` on `[end + 1, start]` and `R` on `[end, start]`
    // (beyond `end + 1` `ln v` only enters `R`, with a weight that falls a delay), `end` the
    // nearer of the two ends, at the values' nodes and halfway between (where their
    // interpolation errs most); as relative errors of `v` and `R` themselves (`|d ln v|`).
    let common = coarse.end.max(fine.end);
    let bits = wave.bits;
    let mut agreement = 0.0_f64;
    let halfway = coarse.t.windows(2).map(|w| 0.5 * (w[0] + w[1]));
    for t in coarse.t.iter().copied().chain(halfway) {
        if t > start {
            continue;
        }
        let s = Float::from_f64(t, bits);
        if t >= common {
            let gap = &coarse.ln_compression(&s)? - &fine.ln_compression(&s)?;
            agreement = agreement.max(gap.abs().to_f64());
        }
        if t >= common + 1.0 {
            let gap = &coarse.ln_velocity(&s)? - &fine.ln_velocity(&s)?;
            agreement = agreement.max(gap.abs().to_f64());
        }
    }
    let mut overlap = 0.0_f64;
    for (&t, l) in coarse.t.iter().zip(&coarse.ln_v) {
        let core = wave
            .cosine
            .evaluate(&wave.velocity, &Float::from_f64(t, bits));
        if core.to_f64() >= OVERLAP_FLOOR * peak && t <= start {
            let relative = (&(l - &core.ln()).exp() - &Float::from_i64(1, bits)).abs();
            overlap = overlap.max(relative.to_f64());
        }
    }
    Ok(FarField {
        agreement,
        overlap,
        ..coarse
    })
}

fn run(
    wave: &PreciseWave,
    p: Parameters,
    start: f64,
    stop: Stop,
    span: f64,
    prior: Option<(&[f64], &[f64])>,
) -> Result<FarField> {
    let bits = wave.bits;
    let h0 = p.max_step;
    let count = ((1.0 + (2 * p.half_stencil + 3) as f64 * h0) / h0).ceil() as usize;
    let mut data_t = Vec::with_capacity(count + 1);
    let mut data_l = Vec::with_capacity(count + 1);
    for i in (0..=count).rev() {
        let t = start + i as f64 * h0;
        let v = wave
            .cosine
            .evaluate(&wave.velocity, &Float::from_f64(t, bits));
        if v.is_negative() || v.is_zero() {
            return Err(WaveError::BadValue {
                what: "the multiprecision core",
                t,
                value: v.to_f64(),
            }
            .into());
        }
        data_t.push(t);
        data_l.push(v.ln());
    }
    let setup = Setup {
        n: wave.n,
        n_real: wave.n_exact.clone(),
        data_t: &data_t,
        data_l: &data_l,
        step: p.step,
        max_step: h0,
        half_stencil: p.half_stencil,
        gauss_points: p.gauss_points,
        stop,
        margin: p.cut,
        full_margin: false,
        span,
        tolerance: p.tolerance,
        max_sweeps: 400,
        max_nodes: MAX_NODES,
        cut: p.cut,
        fuzzy: 7.0,
        lag: None,
        mixing_floor: 1e3 * p.tolerance,
        quantum: Some(QUANTUM),
        prior,
    };
    let solution = march::solve(&setup)?;
    // A stencil either side, so that values near the ends come from centred stencils: a
    // one-sided one put R(4) off by 4e-36 (n = 3/2, 32 digits), ten times the march's error,
    // and ln v halfway between the start and the next node by 5e-36.
    let above = solution.start.saturating_sub(p.half_stencil);
    let beyond = (solution.end + p.half_stencil).min(solution.t.len() - 1);
    let range = above..=beyond;
    let t: Vec<f64> = solution.t[range.clone()].iter().rev().copied().collect();
    Ok(FarField {
        end: solution.t[solution.end],
        t,
        ln_v: solution.l[range.clone()].iter().rev().cloned().collect(),
        ln_r: solution.rho[range].iter().rev().cloned().collect(),
        half_stencil: p.half_stencil,
        agreement: 0.0,
        overlap: 0.0,
    })
}

/// Fails, saying how far the far field can reach, if either march (its parameters and span)
/// would need more than [`MAX_NODES`] out to `reach` (at n = 3 the check's steps of 1 in
/// `ln v`, which falls like `3^|t|`, needed 4000 near t = -6.5): a refusal before minutes
/// of marching, and where the domain ends rather than where the budget ran out.
fn within_budget(
    wave: &PreciseWave,
    edge: &Edge,
    marches: [(&Parameters, f64); 2],
    start: f64,
    reach: f64,
) -> Result<()> {
    // The grid ends `span` beyond the reported end or where `ln v` is `cut` lower, whichever
    // is first; a tenth spare, as the steps follow the local slope, which the edge's nodes
    // only sample.
    let fits = |reach: f64| {
        let end = -reach - 1.0;
        marches.iter().all(|&(p, span)| {
            let deeper = edge
                .ln_velocity_at(end)
                .and_then(|l| edge.time_at_ln_velocity(l - p.cut));
            let last = deeper.map_or(end - span, |t| t.max(end - span));
            1.1 * nodes_needed(edge, p, start, last) <= MAX_NODES as f64
        })
    };
    if fits(reach) {
        return Ok(());
    }
    let mut max_reach = reach;
    while max_reach > 0.0 && !fits(max_reach) {
        max_reach -= 0.05;
    }
    Err(WaveError::FarFieldTooDeep {
        n: wave.n,
        digits: wave.digits,
        reach,
        max_reach: max_reach.max(0.0),
        limit: MAX_NODES,
    }
    .into())
}

/// About the nodes a march with `p` puts between `end` and `start`: steps of `max_step`, or
/// of `step` in `ln v` where that is shorter, and the core's data before the start.
fn nodes_needed(edge: &Edge, p: &Parameters, start: f64, end: f64) -> f64 {
    let data = 1.0 / p.max_step + (2 * p.half_stencil + 3) as f64;
    let march: f64 = edge
        .t
        .windows(2)
        .zip(edge.ln_v.windows(2))
        .filter(|(t, _)| t[0] >= end && t[1] <= start)
        .map(|(t, l)| ((t[1] - t[0]) / p.max_step).max((l[1] - l[0]) / p.step))
        .sum();
    data + march
}

/// Where the core's `v` rises through `level` on `t < 0`, by bisection.
fn core_crossing(wave: &PreciseWave, level: f64) -> Result<f64> {
    let v = |t: f64| {
        wave.cosine
            .evaluate(&wave.velocity, &Float::from_f64(t, wave.bits))
            .to_f64()
    };
    // Between the join (where `v` is JOIN of its peak, below `level`) and the crest: further
    // out the cosine series is the periodic image of the wave, which rises again.
    let (mut lo, mut hi) = (wave.join_velocity, 0.0);
    if v(lo) >= level {
        return Err(WaveError::BadValue {
            what: "the multiprecision core (not rising through the march's start level)",
            t: lo,
            value: v(lo),
        }
        .into());
    }
    for _ in 0..60 {
        let mid = 0.5 * (lo + hi);
        if v(mid) < level {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    Ok(hi)
}

impl FarField {
    /// `ln v(s)` for `s` in `[end, start]`.
    pub(super) fn ln_velocity(&self, s: &Float) -> Result<Float> {
        self.interpolate(&self.ln_v, s)
    }

    /// `ln R(s)` for `s` in `[end, start]`.
    pub(super) fn ln_compression(&self, s: &Float) -> Result<Float> {
        self.interpolate(&self.ln_r, s)
    }

    fn interpolate(&self, y: &[Float], s: &Float) -> Result<Float> {
        if s.to_f64() < self.end {
            return Err(WaveError::OutsideDomain {
                t: s.to_f64(),
                from: self.end,
                to: self.t[self.t.len() - 1],
            }
            .into());
        }
        let (lo, width) = local_stencil(&self.t, s.to_f64(), self.half_stencil)?;
        let p = Interpolant::new(&self.t[lo..lo + width], s);
        Ok(p.eval(&y[lo..lo + width], s))
    }
}
