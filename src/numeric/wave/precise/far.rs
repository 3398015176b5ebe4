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
use crate::numeric::wave::WaveError;
use crate::numeric::wave::edge::local_stencil;
use crate::numeric::wave::edge::march::{self, Setup, Stop};
use crate::numeric::wave::edge::quadrature::Interpolant;

/// New nodes lie on multiples of this.
const QUANTUM: f64 = 1.0 / (1u64 << 40) as f64;
/// The march starts where the core's `v` is this fraction of its peak.
const START: f64 = 1e-2;
/// The overlap with the core is compared down to this fraction of the peak.
const OVERLAP_FLOOR: f64 = 1e-6;
/// The most nodes one march may have (each holds its stencil weights at every Gauss point:
/// 20 000 nodes took 1 GiB).
pub(super) const MAX_NODES: usize = 4_000;

/// The marched leading edge, `t` increasing from `end` to `start`.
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

/// Marches from the core out to `reach` (and `reach + 1` for `R`), twice.
pub(super) fn march(wave: &PreciseWave, reach: f64) -> Result<FarField> {
    let digits = wave.digits + super::DISCRETISATION_GUARD - 2;
    let spacing = 0.5 / wave.cosine.m as f64;
    let peak = wave.peak_velocity.to_f64();
    let start = core_crossing(wave, START * peak)?;
    let start = (start / QUANTUM).floor() * QUANTUM;
    let stop = Stop::Time(-reach - 1.0);
    let coarse = run(
        wave,
        Parameters::new(wave.n, digits, spacing, false),
        start,
        stop,
    )?;
    let fine = run(
        wave,
        Parameters::new(wave.n, digits, spacing, true),
        start,
        stop,
    )?;
    // The two marches stop at their first node past `stop`, so either may end further out:
    // they are compared where both are.
    let common = coarse.end.max(fine.end);
    let agreement = coarse
        .t
        .iter()
        .zip(&coarse.ln_v)
        .filter(|(t, _)| **t >= common)
        .map(|(&t, l)| {
            let other = fine.ln_velocity(&Float::from_f64(t, wave.bits))?;
            Ok(((l - &other).abs() / &l.abs()).to_f64())
        })
        .collect::<Result<Vec<f64>>>()?
        .into_iter()
        .fold(0.0, f64::max);
    let mut overlap = 0.0_f64;
    for (&t, l) in coarse.t.iter().zip(&coarse.ln_v) {
        let core = wave
            .cosine
            .evaluate(&wave.velocity, &Float::from_f64(t, wave.bits));
        if core.to_f64() >= OVERLAP_FLOOR * peak && t <= start {
            let relative = (&(l - &core.ln()).exp() - &Float::from_i64(1, wave.bits)).abs();
            overlap = overlap.max(relative.to_f64());
        }
    }
    Ok(FarField {
        agreement,
        overlap,
        ..coarse
    })
}

fn run(wave: &PreciseWave, p: Parameters, start: f64, stop: Stop) -> Result<FarField> {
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
        tolerance: p.tolerance,
        max_sweeps: 400,
        max_nodes: MAX_NODES,
        cut: p.cut,
        fuzzy: 7.0,
        lag: None,
        mixing_floor: 1e3 * p.tolerance,
        quantum: Some(QUANTUM),
    };
    let solution = march::solve(&setup)?;
    let range = solution.start..=solution.end;
    let t: Vec<f64> = solution.t[range.clone()].iter().rev().copied().collect();
    Ok(FarField {
        end: t[0],
        t,
        ln_v: solution.l[range.clone()].iter().rev().cloned().collect(),
        ln_r: solution.rho[range].iter().rev().cloned().collect(),
        half_stencil: p.half_stencil,
        agreement: 0.0,
        overlap: 0.0,
    })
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
        let (lo, width) = local_stencil(&self.t, s.to_f64(), self.half_stencil)?;
        let p = Interpolant::new(&self.t[lo..lo + width], s);
        Ok(p.eval(&y[lo..lo + width], s))
    }
}
