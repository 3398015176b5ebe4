//! The far leading edge of the exact wave, computed in log space.
//!
//! # Why
//!
//! The spectral [`Wave`] is accurate to about `1e-16` of its peak, so ahead of the crest,
//! where `v` falls like `exp(-A n^|t|)` (`1e-300` near `t = -11` at `n = 3/2`), its values
//! are round-off. [`Wave::leading_edge`] continues the wave outward from where the spectral
//! values still have full relative accuracy, computing `ln v` directly, so that `v` keeps
//! its relative accuracy however small it gets (far below the floating-point range too).
//!
//! ```
//! use solitary::numeric::wave::{self, EdgeOptions};
//!
//! let w = wave::solve(1.5)?;
//! let edge = w.leading_edge(&EdgeOptions::default())?;
//! // Down to 1e-300, matching the spectral wave where both are accurate.
//! assert!(*edge.ln_v.first().unwrap() <= -300.0 * std::f64::consts::LN_10);
//! assert!(edge.overlap_error < 1e-9);
//! // v(-10) is about 1e-192; the paper's Fig. 5 curve ln(-ln(v/100)) approaches slope -ln n.
//! let ln_v = edge.ln_velocity_at(-10.0)?;
//! assert!((ln_v + 441.80).abs() < 0.01);
//! let fig5 = edge.log_log(0.01)?;
//! assert_eq!(fig5.len(), edge.t.len());
//! # Ok::<(), solitary::error::Error>(())
//! ```
//!
//! # The equations used
//!
//! Integrating `v' = R(t)^n - R(t-1)^n` from `-inf` telescopes to a box average, so the wave
//! satisfies two integral relations with positive integrands only,
//!
//! ```text
//! R(t) = int_t^(t+1) v(s) ds,        v(t) = int_(t-1)^t R(s)^n ds,
//! ```
//!
//! and with `l = ln v` and `rho = ln R` both are log-sum-exp integrals,
//! `rho(t) = ln int_t^(t+1) exp(l)` and `l(t) = ln int_(t-1)^t exp(n rho)`. No difference of
//! nearly equal numbers is ever formed, and nothing is exponentiated except relative to the
//! largest term of its own sum, so relative accuracy survives at any depth.
//!
//! # The march
//!
//! Ahead of the crest `v` rises super-exponentially, so `R(t)` is dominated by `v` just below
//! `t + 1` and `v(t)` by `R` just below `t`: `v(t)` is fixed by `v` one delay closer to the
//! crest (roughly `l(t) ~ n l(t+1) - (n+1) ln l'(t+1) - ln n`), plus small contributions from
//! further out. The method:
//!
//! * **Start.** `t_0 < 0` is where the spectral `v` is [`EdgeOptions::start_fraction`] of
//!   its peak (1% by default). On `[t_0, t_0 + 1]` and 15 nodes beyond (spacing
//!   [`EdgeOptions::max_step`]), `l` is the logarithm of the spectral wave.
//! * **Grid.** Outward from `t_0`, each step is `min(max_step, step / l'(t))`, so that `l`
//!   changes by about [`EdgeOptions::step`] (2 by default) per step, with `l'(t)` estimated
//!   while marching as `n l'(t + 1)` (the far-field relation above, from values already
//!   computed) and at least the slope at the frontier (`l` is concave).
//! * **Quadrature.** On each grid interval, `l` (for `R`) and `rho` (for `v`) are the
//!   degree-11 polynomials through the 12 nearest nodes, and `exp` of them is integrated by
//!   8-point Gauss–Legendre (partial intervals at the ends of the windows likewise). With
//!   `l` changing by at most about 3 per interval the rule's relative error for
//!   `exp(polynomial)` is below `1e-15`, and `1e-18` at the nominal 2. Far out `l` is smooth
//!   on the scale of the steps (`l^(k) ~ l (ln n)^k` while the step is `2/l'`), so the
//!   interpolation is essentially exact; near the start the default `max_step` follows the
//!   spectral grid, which resolves `ln v` there. The sums run downward from the top end of
//!   each window and stop once a term is `e^-42` of the largest (the terms fall
//!   geometrically from there).
//! * **Iteration.** The values further out (below the node being computed) enter only with
//!   small weights, so the equations are solved by outward Gauss–Seidel sweeps. The first
//!   sweep builds the grid, with the frontier's local parabola as the guess beyond it. Each
//!   sweep computes every `rho` when first needed, and again as the frontier moves if
//!   values beyond the frontier carry more than `e^-7` of it (near the start, where
//!   windows a delay long still feel them), then every `l`. The sweeps are combined by
//!   Anderson mixing (depth 4, plain sweeps below a change of `1e-13`) until no
//!   `|change of ln v| / (1 + |ln v|)` exceeds [`EdgeOptions::tolerance`]: 5 or 6 sweeps
//!   for `n` from 1.5 to 20, 11 at `n = 1.1`, 37 at 1.03 and 78 at 1.02, as the coupling to
//!   the values beyond grows; at `n = 1.01` the sweeps stall ([`WaveError::NotConverged`]).
//! * **Stop.** The report ends at the first node at or beyond [`EdgeOptions::depth`]; the
//!   grid continues beyond it (until `ln v` is 60 lower, or more than a delay further), so
//!   that no reported value is affected by the end of the grid.
//!
//! # Accuracy
//!
//! The problem amplifies errors outward, `delta l(t) ~ n delta l(t+1)`, but `l` itself
//! grows by about `n` per delay, so the *relative* error of `ln v` is roughly preserved: an
//! error `eps` in the spectral `v` at the start becomes about `eps ln v / ln v(t_0)` in `v`
//! far out. From 1% of the peak (spectral relative error about `1e-14`) that is about
//! `1e-12` at `v = 1e-300`, which is what the tests measure: halving `step` or `max_step`
//! changes `ln v` by at most `2e-12` there (starting at `1e-3` of the peak, `5e-12`), and
//! the equations hold to `3e-13` when integrated independently. Where the spectral values
//! are still accurate (down to `1e-7` of the peak) the two agree to `1e-9` relative and
//! `2e-16` of the peak absolute, their own accuracy. The middle ball of a simulated
//! 200-ball chain agrees to `1e-13` near the crest; far ahead the chain agrees only to its
//! own integration error (ball 50 of 100 with tolerance `1e-14`: `1e-5`, `1e-2` and `1e-1`
//! at `v = 1e-100, 1e-200, 1e-300`; ten to a hundred times less with `1e-15`).
//!
//! # What it shows (Sec. IV)
//!
//! At `n = 3/2` the local slope of the paper's Fig. 5 curve `ln(-ln(v/100))` is `-0.4766`,
//! `-0.4430`, `-0.4250`, `-0.4195` at `t = -6, -8, -10, -11`, approaching `-ln(3/2) =
//! -0.4055` like `a b |t| / |ln v|` (`b = a (n+1)/(n-1)`, from the same form). Sec. IV's form `ln v = ln(aA) + a|t| - A e^(a|t|) - C0|t| - C1`
//! (`a = ln n`) fits with `A = 8.20122` (`36.511` at `n = 1.1`, `4.59839` at 2, `2.74123` at
//! 3), the fitted value settling like `e^(-2a|t|)` (the form omits terms of order
//! `e^(-a|t|)` in `ln v`, and `A` multiplies `e^(a|t|)`). Strictly, `A` is a function of period 1
//! (the recursion for the correction `y` also has the solutions `n^t P(t)`): its modulation
//! is below `1e-6` of `A` for `n <= 2` but `5e-4` at `n = 3`.
//!
//! # Cost
//!
//! About `|ln v| / step` nodes in the far field plus `1/max_step` per delay near the start;
//! `n = 3/2` down to `1e-300` takes about 13 ms in a release build (426 nodes, 6 sweeps).

pub(crate) mod march;
pub(crate) mod quadrature;
#[cfg(test)]
mod tests;

use serde::Serialize;

use super::Wave;
use super::WaveError;
use crate::error::Result;
use march::{Setup, Stop};
use quadrature::Interpolant;

/// Nodes each side of an interval in the local interpolants (degree `2q - 1`).
const HALF_STENCIL: usize = 6;
/// Gauss–Legendre points per interval.
const GAUSS_POINTS: usize = 8;
/// Beyond the reported end, the grid goes on until `ln v` is this much lower.
const MARGIN: f64 = 60.0;
/// The most grid nodes a request may need (about `ln v = -1e5` at the default step).
const MAX_NODES: usize = 50_000;

/// How far out to go.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub enum Depth {
    /// Until `ln v(t)` is at or below this (for example `-300 ln 10` for `v = 1e-300`; values
    /// far below the floating-point range are fine).
    LnVelocity(f64),
    /// Until `t` is at or below this time (before the start of the march).
    Time(f64),
}

/// Settings for [`Wave::leading_edge`].
#[derive(Clone, Debug, PartialEq)]
pub struct EdgeOptions {
    /// Default `LnVelocity(-300 ln 10)`, i.e. `v = 1e-300`.
    pub depth: Depth,
    /// The march starts where the spectral `v` is this fraction of its peak, in
    /// `[1e-10, 0.5]`. Default `1e-2`: the spectral values there have a relative error of
    /// about `1e-14`, and the spectral wave stays accurate for long enough beyond to check
    /// the march against it ([`Overlap`]). Much closer to the crest the sweeps need more
    /// iterations (values further out weigh more); much further out the start data are less
    /// accurate (`1e-4` of the peak costs a factor 3 at `1e-300`).
    pub start_fraction: f64,
    /// The change of `ln v` per step, in `(0, 4]`. Default 2 (8-point Gauss–Legendre is then
    /// exact to about `1e-17` for the interval integrals; halving it changes `ln v` by about
    /// `1e-12` at `v = 1e-300`).
    pub step: f64,
    /// The largest step in `t` (near the start, where `ln v` changes slowly), in
    /// `(0, 1/4]`. Default `None`: `min(1/16, 2/3 h)` with `h` the spectral grid's spacing,
    /// which resolves `ln v` near the crest as finely as the spectral wave does (`1/16` for
    /// `n = 1.5`, `1/33` for `n = 3`).
    pub max_step: Option<f64>,
    /// The overlap is compared where the spectral `v` is at least this fraction of its
    /// peak, in `(0, start_fraction)`. Default `1e-7`, where its own relative error is about
    /// `1e-9`.
    pub overlap_floor: f64,
    /// Sweeps stop when no `ln v` changes by more than this times `1 + |ln v|`. Default
    /// `1e-14`.
    pub tolerance: f64,
    /// Default 100: `n = 1.5` needs 6, `n = 1.1` 11, `n = 1.02` 78 (the values further out
    /// weigh more as `n -> 1`, and at `n = 1.01` the sweeps stall near `1e-3`).
    pub max_sweeps: usize,
}

impl Default for EdgeOptions {
    fn default() -> Self {
        EdgeOptions {
            depth: Depth::LnVelocity(-300.0 * std::f64::consts::LN_10),
            start_fraction: 1e-2,
            step: 2.0,
            max_step: None,
            overlap_floor: 1e-7,
            tolerance: 1e-14,
            max_sweeps: 100,
        }
    }
}

/// The march against the spectral wave on the part of the edge both describe.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct Overlap {
    /// The compared nodes lie in `[from, to]`, `to` the start of the march and `from` where
    /// the spectral `v` falls below [`EdgeOptions::overlap_floor`] of its peak.
    pub from: f64,
    pub to: f64,
    /// Number of nodes compared.
    pub points: usize,
    /// `max |v_edge / v_spectral - 1|` over those nodes.
    pub relative_error: f64,
    /// `max |v_edge - v_spectral| / v(0)` over every reported node, the spectral wave's own
    /// (absolute) accuracy included.
    pub absolute_error: f64,
    /// `max |R_edge / R_spectral - 1|` for the compression over the same nodes.
    pub compression_error: f64,
}

/// The leading edge `t <= start` of the wave, as `(t, ln v)` at the march's nodes.
#[derive(Clone, Debug, Serialize)]
pub struct Edge {
    pub n: f64,
    /// Increasing, from the far end (`end`) to `start`.
    pub t: Vec<f64>,
    /// `ln v(t)`; the value at `start` is the spectral wave's.
    pub ln_v: Vec<f64>,
    /// `ln R(t)`, `R(t) = u(t+1) - u(t)`.
    pub ln_compression: Vec<f64>,
    /// Where the march starts (the spectral `v` is `start_fraction` of its peak).
    pub start: f64,
    /// The last node reported, the first at or beyond the requested depth.
    pub end: f64,
    /// `v(0)` of the spectral wave.
    pub peak_velocity: f64,
    /// [`Overlap::relative_error`], the headline check.
    pub overlap_error: f64,
    pub overlap: Overlap,
    /// Gauss–Seidel sweeps after the first.
    pub sweeps: usize,
    /// The last sweep's largest `|change of ln v| / (1 + |ln v|)`.
    pub sweep_change: f64,
    /// Nodes of the whole grid, spectral ones and the margin beyond `end` included.
    pub grid_nodes: usize,
    /// The largest change of `ln v` between neighbouring reported nodes.
    pub largest_step: f64,
}

impl Wave {
    /// The leading edge from where the spectral wave is `options.start_fraction` of its
    /// peak out to `options.depth`; see the [module docs](crate::numeric::wave::edge) for the method.
    ///
    /// Fails with a bad-input [`WaveError`] for options out of range or a depth that is not
    /// beyond the start, and with [`WaveError::NotConverged`] if the sweeps do not converge.
    pub fn leading_edge(&self, options: &EdgeOptions) -> Result<Edge> {
        validate(options)?;
        let peak = self.peak_velocity;
        let start = self.crossing(options.start_fraction * peak)?;
        let h0 = options
            .max_step
            .unwrap_or_else(|| (2.0 / 3.0 * self.discretization.grid.spacing).min(1.0 / 16.0));
        let count = ((1.0 + (2 * HALF_STENCIL + 3) as f64 * h0) / h0).ceil() as usize;
        let mut data_t = Vec::with_capacity(count + 1);
        let mut data_l = Vec::with_capacity(count + 1);
        for i in (0..=count).rev() {
            let t = start + i as f64 * h0;
            let v = self.velocity_at(t);
            if !(v > 0.0 && v.is_finite()) {
                return Err(WaveError::BadValue {
                    what: "the spectral velocity",
                    t,
                    value: v,
                }
                .into());
            }
            data_t.push(t);
            data_l.push(v.ln());
        }
        let ln_start = data_l[count];
        let stop = match options.depth {
            Depth::LnVelocity(target) => {
                if !(target.is_finite() && target < ln_start) {
                    return Err(WaveError::OutOfRange {
                        name: "depth ln v",
                        value: target,
                        range: "a finite number below ln v at the start of the edge",
                    }
                    .into());
                }
                // Far out every step lowers ln v by about `step`.
                if (ln_start - target) / options.step > MAX_NODES as f64 {
                    return Err(WaveError::EdgeTooDeep {
                        ln_v: target,
                        limit: MAX_NODES,
                    }
                    .into());
                }
                Stop::LnVelocity(target)
            }
            Depth::Time(time) => {
                if !(time.is_finite() && time < start) {
                    return Err(WaveError::OutOfRange {
                        name: "depth t",
                        value: time,
                        range: "a finite time before the start of the edge",
                    }
                    .into());
                }
                Stop::Time(time)
            }
        };
        let setup = Setup {
            n: self.n,
            n_real: self.n,
            data_t: &data_t,
            data_l: &data_l,
            step: options.step,
            max_step: h0,
            half_stencil: HALF_STENCIL,
            gauss_points: GAUSS_POINTS,
            stop,
            margin: MARGIN,
            full_margin: false,
            span: 1.0 + 2.0 * (HALF_STENCIL as f64 + 1.0) * h0,
            tolerance: options.tolerance,
            max_sweeps: options.max_sweeps,
            max_nodes: MAX_NODES,
            cut: 42.0,
            fuzzy: 7.0,
            lag: Some(3),
            mixing_floor: 1e-13,
            quantum: None,
            prior: None,
        };
        let solution = march::solve(&setup)?;
        let range = solution.start..=solution.end;
        let t: Vec<f64> = solution.t[range.clone()].iter().rev().copied().collect();
        let ln_v: Vec<f64> = solution.l[range.clone()].iter().rev().copied().collect();
        let ln_compression: Vec<f64> = solution.rho[range].iter().rev().copied().collect();
        if let Some(bad) = ln_compression.iter().find(|x| !x.is_finite()) {
            return Err(WaveError::BadValue {
                what: "ln R",
                t: start,
                value: *bad,
            }
            .into());
        }
        let overlap = self.overlap(&t, &ln_v, &ln_compression, options.overlap_floor, start);
        let largest_step = ln_v
            .windows(2)
            .map(|w| (w[1] - w[0]).abs())
            .fold(0.0, f64::max);
        Ok(Edge {
            n: self.n,
            start,
            end: t[0],
            peak_velocity: peak,
            overlap_error: overlap.relative_error,
            overlap,
            sweeps: solution.sweeps,
            sweep_change: solution.change,
            grid_nodes: solution.t.len(),
            largest_step,
            t,
            ln_v,
            ln_compression,
        })
    }

    /// The time `t < 0` where the spectral `v` rises through `level`, by bisection.
    fn crossing(&self, level: f64) -> Result<f64> {
        let (mut lo, mut hi) = (-self.discretization.grid.length / 2.0, 0.0);
        if !(self.velocity_at(lo) < level && self.velocity_at(hi) > level) {
            return Err(WaveError::BadValue {
                what: "the spectral velocity (not rising through the start level)",
                t: lo,
                value: self.velocity_at(lo),
            }
            .into());
        }
        for _ in 0..200 {
            let mid = 0.5 * (lo + hi);
            if mid <= lo || mid >= hi {
                break;
            }
            if self.velocity_at(mid) < level {
                lo = mid;
            } else {
                hi = mid;
            }
        }
        Ok(hi)
    }

    fn overlap(&self, t: &[f64], ln_v: &[f64], ln_r: &[f64], floor: f64, start: f64) -> Overlap {
        let peak = self.peak_velocity;
        let mut overlap = Overlap {
            from: start,
            to: start,
            points: 0,
            relative_error: 0.0,
            absolute_error: 0.0,
            compression_error: 0.0,
        };
        for ((&t, &l), &r) in t.iter().zip(ln_v).zip(ln_r) {
            let v = self.velocity_at(t);
            overlap.absolute_error = overlap.absolute_error.max((l.exp() - v).abs() / peak);
            if v >= floor * peak {
                overlap.from = overlap.from.min(t);
                overlap.points += 1;
                let relative = (l - v.ln()).exp_m1().abs();
                overlap.relative_error = overlap.relative_error.max(relative);
                let compression = self.compression_at(t);
                let relative = (r - compression.ln()).exp_m1().abs();
                overlap.compression_error = overlap.compression_error.max(relative);
            }
        }
        overlap
    }
}

impl Edge {
    /// `ln v(t)` for `t` in `[end, start]`, from the degree-11 polynomial through the 12
    /// nearest nodes (its error is far below that of the values themselves).
    pub fn ln_velocity_at(&self, t: f64) -> Result<f64> {
        interpolate(&self.t, &self.ln_v, t)
    }

    /// `d ln v / dt` at `t` in `[end, start]`, the derivative of the same interpolant.
    pub fn ln_velocity_slope_at(&self, t: f64) -> Result<f64> {
        interpolate_slope(&self.t, &self.ln_v, t)
    }

    /// `ln(-ln(c2 v))` at the nodes, the paper's Fig. 5 (`c2 = 1/100` there): as
    /// `t -> -inf` it approaches `ln A - t ln n`. Fails unless `c2 > 0` and `c2 v < 1` at
    /// every node.
    pub fn log_log(&self, c2: f64) -> Result<Vec<f64>> {
        if !(c2 > 0.0 && c2.is_finite()) {
            return Err(WaveError::OutOfRange {
                name: "constant C2",
                value: c2,
                range: "a positive number",
            }
            .into());
        }
        self.ln_v
            .iter()
            .map(|l| {
                // ln(C2 v) as a sum, which stays finite far below the floating-point range.
                let inner = -(c2.ln() + l);
                if inner > 0.0 {
                    Ok(inner.ln())
                } else {
                    Err(WaveError::OutOfRange {
                        name: "constant C2",
                        value: c2,
                        range: "small enough that C2 v < 1 on the edge",
                    }
                    .into())
                }
            })
            .collect()
    }

    /// `v(t) = exp(ln v(t))`; zero where that is below the floating-point range.
    pub fn velocity_at(&self, t: f64) -> Result<f64> {
        self.ln_velocity_at(t).map(f64::exp)
    }

    /// `ln R(t)` for `t` in `[end, start]`, interpolated like [`Edge::ln_velocity_at`].
    pub fn ln_compression_at(&self, t: f64) -> Result<f64> {
        interpolate(&self.t, &self.ln_compression, t)
    }

    /// The time in `[end, start]` where `ln v` equals `ln_v`, by bisection on the
    /// interpolant (`ln v` increases with `t` here).
    pub fn time_at_ln_velocity(&self, ln_v: f64) -> Result<f64> {
        let (first, last) = (self.ln_v[0], self.ln_v[self.ln_v.len() - 1]);
        if !(ln_v >= first && ln_v <= last) {
            return Err(WaveError::OutOfRange {
                name: "ln v",
                value: ln_v,
                range: "within the edge's range",
            }
            .into());
        }
        let (mut lo, mut hi) = (self.t[0], self.t[self.t.len() - 1]);
        for _ in 0..200 {
            let mid = 0.5 * (lo + hi);
            if mid <= lo || mid >= hi {
                break;
            }
            if self.ln_velocity_at(mid)? < ln_v {
                lo = mid;
            } else {
                hi = mid;
            }
        }
        Ok(0.5 * (lo + hi))
    }
}

/// The local interpolant of `y` on the increasing nodes `x` at `at`.
fn interpolate(x: &[f64], y: &[f64], at: f64) -> Result<f64> {
    let (lo, width) = local_stencil(x, at, HALF_STENCIL)?;
    let p = Interpolant::new(&x[lo..lo + width], &1.0);
    Ok(p.eval(&y[lo..lo + width], &at))
}

/// The first node and the number of nodes of the interpolant at `at`: `2q` around it,
/// shifted inside at the ends.
pub(crate) fn local_stencil(x: &[f64], at: f64, half_stencil: usize) -> Result<(usize, usize)> {
    let len = x.len();
    if len == 0 || !(at >= x[0] && at <= x[len - 1]) {
        return Err(WaveError::OutsideDomain {
            t: at,
            from: x.first().copied().unwrap_or(f64::NAN),
            to: x.last().copied().unwrap_or(f64::NAN),
        }
        .into());
    }
    let width = (2 * half_stencil).min(len);
    let above = x.partition_point(|&s| s <= at).clamp(1, len);
    let lo = above.saturating_sub(half_stencil).min(len - width);
    Ok((lo, width))
}

/// The derivative of the same local interpolant as [`interpolate`].
fn interpolate_slope(x: &[f64], y: &[f64], at: f64) -> Result<f64> {
    let (lo, width) = local_stencil(x, at, HALF_STENCIL)?;
    let p = Interpolant::new(&x[lo..lo + width], &1.0);
    Ok(p.slope(&y[lo..lo + width], &at))
}

fn validate(options: &EdgeOptions) -> Result<()> {
    let o = options;
    let checks = [
        (
            o.start_fraction >= 1e-10 && o.start_fraction <= 0.5,
            "start fraction",
            o.start_fraction,
            "in [1e-10, 0.5]",
        ),
        (
            o.step > 0.0 && o.step <= 4.0,
            "step in ln v",
            o.step,
            "in (0, 4]",
        ),
        (
            o.max_step.is_none_or(|h| h > 0.0 && h <= 0.25),
            "largest step in t",
            o.max_step.unwrap_or(0.0),
            "in (0, 1/4]",
        ),
        (
            o.overlap_floor > 0.0 && o.overlap_floor < o.start_fraction,
            "overlap floor",
            o.overlap_floor,
            "in (0, start fraction)",
        ),
        (
            o.tolerance.is_finite() && o.tolerance > 0.0,
            "tolerance",
            o.tolerance,
            "a positive number",
        ),
        (o.max_sweeps > 0, "number of sweeps", 0.0, "at least 1"),
    ];
    match checks.into_iter().find(|c| !c.0) {
        Some((_, name, value, range)) => Err(WaveError::OutOfRange { name, value, range }.into()),
        None => Ok(()),
    }
}
