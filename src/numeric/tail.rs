//! The leading edge of the wave (Sec. IV): `ln(-ln(C2 v(t))) ~ ln A - t ln n` as `t -> -inf`.
//!
//! Two sources. The simulated chain keeps its relative accuracy far ahead of the crest
//! (Appendix A), so a ball's velocity rescaled to unit delay reaches `1e-300` and shows the
//! asymptotic slope. The exact wave, computed spectrally, is accurate only down to about
//! `1e-15` of its peak, which limits it to the beginning of the edge, where the local slope is
//! still on its way to `-ln n`.

use serde::Serialize;

use crate::error::{Error, Result};
use crate::numeric::chain::{ChainConfig, unit_delay_profile};
use crate::numeric::wave::solve;

/// The paper's constant for Fig. 5.
pub const C2: f64 = 0.01;
/// The exact wave is trusted down to this fraction of its peak.
const WAVE_FLOOR: f64 = 1e-13;

/// `(t, ln(-ln(C2 v(t))))` samples and the slope fitted at the far end.
#[derive(Clone, Debug, Serialize)]
pub struct TailCurve {
    pub source: &'static str,
    pub t: Vec<f64>,
    pub log_log: Vec<f64>,
    /// Least-squares slope over `fit_range`.
    pub fitted_slope: f64,
    pub fit_range: (f64, f64),
    /// The smallest velocity used.
    pub smallest_velocity: f64,
}

#[derive(Clone, Debug, Serialize)]
pub struct Tail {
    pub n: f64,
    pub c2: f64,
    /// `-ln n`.
    pub predicted_slope: f64,
    pub wave: TailCurve,
    pub simulation: Option<TailCurve>,
}

/// Velocities below this are subnormal and have lost relative precision.
const SMALLEST_NORMAL: f64 = 1e-300;

fn log_log(v: f64) -> Option<f64> {
    // ln(C2 v) as a sum: the product underflows for v near the bottom of the double range.
    let inner = -(C2.ln() + v.ln());
    (v >= SMALLEST_NORMAL && inner > 0.0).then(|| inner.ln())
}

fn fit(t: &[f64], y: &[f64]) -> f64 {
    let k = t.len() as f64;
    let (mt, my) = (t.iter().sum::<f64>() / k, y.iter().sum::<f64>() / k);
    let num: f64 = t.iter().zip(y).map(|(a, b)| (a - mt) * (b - my)).sum();
    let den: f64 = t.iter().map(|a| (a - mt) * (a - mt)).sum();
    num / den
}

/// Builds a curve from samples `(t, v)` with `t` increasing, fitting the slope over the last
/// `fit_width` of `t` at the far (most negative) end.
fn curve(source: &'static str, samples: Vec<(f64, f64)>, fit_width: f64) -> Result<TailCurve> {
    let pts: Vec<(f64, f64, f64)> = samples.into_iter().filter_map(|(t, v)| log_log(v).map(|y| (t, y, v))).collect();
    let Some(&(t0, _, _)) = pts.first() else {
        return Err(Error::Numeric(format!("no usable tail samples from the {source}")));
    };
    let window: Vec<&(f64, f64, f64)> = pts.iter().filter(|p| p.0 <= t0 + fit_width).collect();
    if window.len() < 3 {
        return Err(Error::Numeric(format!("too few tail samples from the {source}")));
    }
    let ts: Vec<f64> = window.iter().map(|p| p.0).collect();
    let ys: Vec<f64> = window.iter().map(|p| p.1).collect();
    Ok(TailCurve {
        source,
        fitted_slope: fit(&ts, &ys),
        fit_range: (t0, t0 + fit_width),
        smallest_velocity: pts.iter().map(|p| p.2).fold(f64::INFINITY, f64::min),
        t: pts.iter().map(|p| p.0).collect(),
        log_log: pts.iter().map(|p| p.1).collect(),
    })
}

/// The tail at exponent `n` from the exact wave and, if `chain` is given, from ball `ball`
/// of the simulation (its profile from `s = -depth` to `-1` at unit delay).
pub fn tail(n: f64, chain: Option<(ChainConfig, usize, f64)>) -> Result<Tail> {
    let wave = solve(n)?;
    let peak = wave.peak_velocity();
    let profile = wave.profile();
    let wave_samples: Vec<(f64, f64)> = profile
        .t
        .iter()
        .zip(&profile.v)
        .filter(|(t, v)| **t <= -0.5 && **v >= WAVE_FLOOR * peak)
        .map(|(t, v)| (*t, *v))
        .collect();
    let wave_curve = curve("exact wave", wave_samples, 1.0)?;
    let simulation = match chain {
        Some((config, ball, depth)) => {
            let config = ChainConfig { exponent: n, ..config };
            let steps = (depth * 20.0) as usize;
            let s: Vec<f64> = (0..=steps).map(|i| -depth + (depth - 1.0) * i as f64 / steps as f64).collect();
            let p = unit_delay_profile(&config, ball, &s)?;
            Some(curve("simulation", s.into_iter().zip(p.velocity).collect(), 3.0)?)
        }
        None => None,
    };
    Ok(Tail { n, c2: C2, predicted_slope: -n.ln(), wave: wave_curve, simulation })
}
