//! The outward march and its Gauss–Seidel sweeps (see the parent module for the method).
//!
//! Nodes are stored in outward order: index 0 is the highest time, `t` decreases with the
//! index. Nodes `0..=start` carry the spectral wave; the rest are unknowns. Interval `m` is
//! `[t[m+1], t[m]]`; its interpolant uses the `2q` nodes around it (within the spectral
//! nodes for an interval among them).

use super::super::anderson::Anderson;
use super::quadrature::{Gauss, Interpolant, LogSum};
use crate::bignum::real::Real;
use crate::error::Result;
use crate::numeric::wave::WaveError;

/// Differences kept by the Anderson mixing of the sweeps.
const MIXING_DEPTH: usize = 4;

/// `rho[j]` has not been computed in any sweep.
const NEVER: u32 = u32::MAX;
/// `rho[j]` depends on spectral data only and is final.
const FINAL: u32 = u32::MAX - 1;

/// Where the reported part of the edge ends.
#[derive(Clone, Copy, Debug)]
pub(crate) enum Stop {
    /// At the first node with `ln v` at or below this.
    LnVelocity(f64),
    /// At the first node at or before this time.
    Time(f64),
}

pub(crate) struct Setup<'a, T> {
    /// The exponent, in `f64` for choosing steps and in the working precision.
    pub(crate) n: f64,
    pub(crate) n_real: T,
    /// Spectral nodes in outward order; the last is the start of the march.
    pub(crate) data_t: &'a [f64],
    pub(crate) data_l: &'a [T],
    /// Target change of `ln v` per step.
    pub(crate) step: f64,
    pub(crate) max_step: f64,
    /// Nodes per side of an interval in the local interpolants.
    pub(crate) half_stencil: usize,
    pub(crate) gauss_points: usize,
    pub(crate) stop: Stop,
    /// The grid continues until `ln v` is this far below its value at the reported end, or
    /// (unless `full_margin`) until it is a delay and a stencil further, whichever is first.
    pub(crate) margin: f64,
    pub(crate) full_margin: bool,
    /// The delay and a stencil (or more) that the grid goes on beyond the reported end.
    pub(crate) span: f64,
    pub(crate) tolerance: f64,
    pub(crate) max_sweeps: usize,
    pub(crate) max_nodes: usize,
    /// A term this many e-folds below the largest one ends a sum: the integrands fall
    /// monotonically and at least geometrically from there on (42 for `f64`: everything
    /// left out is below `1e-17` of the total).
    pub(crate) cut: f64,
    /// `rho[j]` is recomputed as the frontier moves while more than `e^-fuzzy` of it comes
    /// from beyond the frontier (only near the start, where `R(t)` still feels `v` well
    /// below `t + 1`); otherwise a value computed a delay ahead of the frontier would lag
    /// by a sweep. 7 for `f64`.
    pub(crate) fuzzy: f64,
    /// A fuzzy `rho[j]` is recomputed once the frontier has moved this many nodes (3 for
    /// `f64`; `None`: only once per sweep, when every recomputation costs more than the
    /// sweeps it saves).
    pub(crate) lag: Option<usize>,
    /// Below this change the sweeps are no longer mixed (the mixing would only stir up
    /// round-off; plain sweeps converge fast enough from there, except very near `n = 1`).
    /// `1e-13` for `f64`.
    pub(crate) mixing_floor: f64,
    /// New nodes are put on multiples of this (so that nodes, their differences and
    /// `t ± 1` are exact), or anywhere.
    pub(crate) quantum: Option<f64>,
    /// A first guess of `ln v`, at increasing times: beyond the frontier the first sweep
    /// takes it where it reaches instead of the frontier's parabola. The parabola is poor a
    /// delay beyond the frontier, where the `rho` that a new `l` needs at the bottom of its
    /// integral are first computed; with a tolerance far below `f64`'s and those `rho`
    /// computed once a sweep, the first sweep's errors then grew to `ln v` being wrong by
    /// several units (n = 3/2, 20 digits, out to t = -7.7), from where the sweeps diverged.
    pub(crate) prior: Option<(&'a [f64], &'a [f64])>,
}

/// The converged march, in outward order.
pub(crate) struct Solution<T> {
    pub(crate) t: Vec<f64>,
    pub(crate) l: Vec<T>,
    pub(crate) rho: Vec<T>,
    /// Index of the start node (the last spectral one).
    pub(crate) start: usize,
    /// Index of the last reported node; `rho` is final from `q` nodes above `start` to `q`
    /// beyond `end`.
    pub(crate) end: usize,
    /// Sweeps after the first (grid-building) one.
    pub(crate) sweeps: usize,
    /// The largest `|change of ln v| / (1 + |ln v|)` in the last sweep, over the reported
    /// nodes and the interpolation stencils beyond them.
    pub(crate) change: f64,
}

/// The interpolation weights of one interval's stencil at its Gauss points, row by row.
#[derive(Clone)]
struct Basis<T> {
    lo: usize,
    hi: usize,
    a: f64,
    b: f64,
    ln_half: T,
    weights: Vec<T>,
}

impl<T> Basis<T> {
    fn fits(basis: &Option<Basis<T>>, lo: usize, hi: usize, a: f64, b: f64) -> bool {
        matches!(basis, Some(x) if x.lo == lo && x.hi == hi && x.a == a && x.b == b)
    }
}

/// A cached interval integral.
#[derive(Clone)]
struct Cached<T> {
    value: Option<T>,
    dirty: bool,
}

impl<T> Cached<T> {
    fn dirty() -> Cached<T> {
        Cached {
            value: None,
            dirty: true,
        }
    }
}

struct March<T> {
    n: f64,
    /// `n` in the working precision.
    n_real: T,
    /// 0 in the working precision, to make constants from.
    zero: T,
    q: usize,
    gauss: Gauss<T>,
    step: f64,
    max_step: f64,
    max_nodes: usize,
    cut: f64,
    fuzzy: f64,
    lag: Option<usize>,
    quantum: Option<f64>,
    prior: Option<(Vec<f64>, Vec<f64>)>,
    t: Vec<f64>,
    l: Vec<T>,
    rho: Vec<T>,
    /// The sweep in which `rho[j]` was last computed, the frontier then, and whether values
    /// beyond that frontier carried more than `e^-fuzzy` of it.
    rho_sweep: Vec<u32>,
    rho_front: Vec<usize>,
    rho_fuzzy: Vec<bool>,
    /// Per interval: `ln int exp(l)`, `ln int exp(n rho)` and the interpolation weights.
    cache_l: Vec<Cached<T>>,
    cache_rho: Vec<Cached<T>>,
    basis: Vec<Option<Basis<T>>>,
    /// Per node: the weights for the partial interval at the top of `rho`'s integral and at
    /// the bottom of `l`'s.
    top_basis: Vec<Option<Basis<T>>>,
    bottom_basis: Vec<Option<Basis<T>>>,
    start: usize,
    sweep: u32,
    /// While true (the first sweep), nodes are added on demand beyond the frontier.
    growing: bool,
    /// The last node whose `l` has been computed in the current sweep.
    frontier: usize,
}

pub(crate) fn solve<T: Real>(setup: &Setup<T>) -> Result<Solution<T>> {
    let mut march = March::new(setup);
    let end = march.first_sweep(setup)?;
    let first = march.start + 1;
    let len = march.t.len();
    let checked = (end + 2 * march.q).min(len - 1) + 1 - first;
    let zero = march.zero.clone();
    // Mix in units of 1 + |ln v|, the scale of the tolerance.
    let scale: Vec<T> = march.l[first..]
        .iter()
        .map(|l| zero.lift(1.0) + l.abs())
        .collect();
    let scaled = |l: &[T]| -> Vec<T> { l.iter().zip(&scale).map(|(l, s)| l.clone() / s).collect() };
    let mut x = scaled(&march.l[first..]);
    let mut next = vec![zero.clone(); x.len()];
    let mut anderson = Anderson::with_unit(MIXING_DEPTH, x.len(), &zero);
    let mut sweeps = 0;
    let mut last_change = f64::INFINITY;
    let change = loop {
        if sweeps == setup.max_sweeps {
            return Err(WaveError::NotConverged {
                method: "leading-edge march",
                n: setup.n,
                reached: last_change,
                tolerance: setup.tolerance,
                iterations: setup.max_sweeps,
            }
            .into());
        }
        sweeps += 1;
        march.sweep()?;
        let image = scaled(&march.l[first..]);
        let change = image[..checked]
            .iter()
            .zip(&x[..checked])
            .map(|(a, b)| (a.clone() - b).abs().to_f64())
            .fold(0.0, f64::max);
        if change <= setup.tolerance {
            break change;
        }
        last_change = change;
        if change > setup.mixing_floor {
            anderson.step(&x, &image, &mut next);
        } else {
            // Near round-off the mixing only stirs up noise; the plain sweeps contract fast.
            next.clone_from_slice(&image);
        }
        if let Some(bad) = next.iter().find(|y| !y.is_finite()) {
            return Err(WaveError::BadValue {
                what: "a leading-edge sweep",
                t: 0.0,
                value: bad.to_f64(),
            }
            .into());
        }
        for (i, (y, s)) in next.iter().zip(&scale).enumerate() {
            march.set_l(first + i, y.clone() * s);
        }
        std::mem::swap(&mut x, &mut next);
    };
    // rho consistent with the final l, for the report and a stencil either side of it (so
    // that values near its ends can be interpolated from centred stencils).
    march.sweep += 1;
    march.frontier = len - 1;
    for j in march.start.saturating_sub(march.q)..=(end + march.q).min(len - 1) {
        let value = march.compute_rho(j)?.0;
        march.set_rho(j, value);
    }
    Ok(Solution {
        t: march.t,
        l: march.l,
        rho: march.rho,
        start: march.start,
        end,
        sweeps,
        change,
    })
}

impl<T: Real> March<T> {
    fn new(setup: &Setup<T>) -> March<T> {
        let len = setup.data_t.len();
        let zero = setup.data_l[0].lift(0.0);
        March {
            n: setup.n,
            n_real: setup.n_real.clone(),
            q: setup.half_stencil,
            gauss: Gauss::new(setup.gauss_points, &zero),
            step: setup.step,
            max_step: setup.max_step,
            max_nodes: setup.max_nodes,
            cut: setup.cut,
            fuzzy: setup.fuzzy,
            lag: setup.lag,
            quantum: setup.quantum,
            prior: setup.prior.map(|(t, l)| (t.to_vec(), l.to_vec())),
            t: setup.data_t.to_vec(),
            l: setup.data_l.to_vec(),
            rho: vec![zero.lift(f64::NAN); len],
            rho_sweep: vec![NEVER; len],
            rho_front: vec![0; len],
            rho_fuzzy: vec![false; len],
            cache_l: vec![Cached::dirty(); len],
            cache_rho: vec![Cached::dirty(); len],
            basis: vec![None; len],
            top_basis: vec![None; len],
            bottom_basis: vec![None; len],
            start: len - 1,
            sweep: 0,
            growing: true,
            frontier: len - 1,
            zero,
        }
    }

    /// March outward, adding nodes as they are needed, until the stop and the margin beyond
    /// it are reached; then fix the grid. Returns the index of the reported end.
    fn first_sweep(&mut self, setup: &Setup<T>) -> Result<usize> {
        let mut end: Option<usize> = None;
        let mut k = self.start;
        loop {
            k += 1;
            self.ensure_len(k + 1)?;
            let value = self.compute_l(k)?;
            self.set_l(k, value.clone());
            self.frontier = k;
            // Everything beyond the frontier is only a guess, refreshed from each new value.
            let (slope, curvature) = self.frontier_shape();
            for j in k + 1..self.t.len() {
                let guess = self.guess(self.t[j], slope, curvature);
                self.set_l(j, guess);
            }
            let value = value.to_f64();
            match end {
                None => {
                    let reached = match setup.stop {
                        Stop::LnVelocity(target) => value <= target,
                        Stop::Time(time) => self.t[k] <= time,
                    };
                    if reached {
                        end = Some(k);
                    }
                }
                Some(e) => {
                    let depth = self.l[e].to_f64() - value;
                    let span = self.t[e] - self.t[k];
                    let done = if setup.full_margin {
                        depth > setup.margin && span > setup.span
                    } else {
                        depth > setup.margin || span > setup.span
                    };
                    if done {
                        break;
                    }
                }
            }
        }
        let len = k + 1;
        self.t.truncate(len);
        self.l.truncate(len);
        self.rho.truncate(len);
        self.rho_sweep.truncate(len);
        self.rho_front.truncate(len);
        self.rho_fuzzy.truncate(len);
        self.cache_l = vec![Cached::dirty(); len];
        self.cache_rho = vec![Cached::dirty(); len];
        self.basis.truncate(len);
        self.top_basis.truncate(len);
        self.bottom_basis.truncate(len);
        // Stencils near the new end are clamped differently.
        for b in &mut self.basis[len.saturating_sub(2 * self.q + 2)..] {
            *b = None;
        }
        self.growing = false;
        Ok(end.unwrap_or(k))
    }

    /// One outward Gauss–Seidel sweep over the fixed grid.
    fn sweep(&mut self) -> Result<()> {
        self.sweep += 1;
        self.frontier = self.start;
        for k in self.start + 1..self.t.len() {
            let value = self.compute_l(k)?;
            self.set_l(k, value);
            self.frontier = k;
        }
        Ok(())
    }

    /// Marks dirty the cached integrals of the intervals whose stencils contain node `k`.
    fn touch(
        cache: &mut [Cached<T>],
        k: usize,
        q: usize,
        stencil: impl Fn(usize) -> (usize, usize),
    ) {
        let reach = 2 * q;
        for m in k.saturating_sub(reach)..(k + reach).min(cache.len()) {
            let (lo, hi) = stencil(m);
            if lo <= k && k <= hi {
                cache[m].dirty = true;
            }
        }
    }

    fn set_l(&mut self, k: usize, value: T) {
        if !same(&value, &self.l[k]) {
            self.l[k] = value;
            let (start, len, q) = (self.start, self.t.len(), self.q);
            Self::touch(&mut self.cache_l, k, q, |m| stencil_of(m, start, len, q));
        }
    }

    fn set_rho(&mut self, j: usize, value: T) {
        if !same(&value, &self.rho[j]) {
            self.rho[j] = value;
            let (start, len, q) = (self.start, self.t.len(), self.q);
            Self::touch(&mut self.cache_rho, j, q, |m| stencil_of(m, start, len, q));
        }
    }

    /// While growing, add nodes until there are `len`.
    fn ensure_len(&mut self, len: usize) -> Result<()> {
        while self.growing && self.t.len() < len {
            self.grow()?;
        }
        Ok(())
    }

    /// One more node beyond the last: the step makes `ln v` change by about `step`, with the
    /// slope there estimated as `n l'(t + 1)` (the far-field relation `l(t) ~ n l(t + 1)`) and
    /// at least the slope at the frontier (`l` is concave). Its value is a first guess from
    /// the frontier.
    fn grow(&mut self) -> Result<()> {
        if self.t.len() >= self.max_nodes {
            let ln_v = self.l.last().map_or(f64::NAN, Real::to_f64);
            return Err(WaveError::EdgeTooDeep {
                ln_v,
                limit: self.max_nodes,
            }
            .into());
        }
        let last = self.t[self.t.len() - 1];
        let f = self.frontier;
        let tf = self.t[f];
        let (front_slope, curvature) = self.frontier_shape();
        let probe = (last + 1.0).max(tf);
        let slope = (self.n * self.slope_at(probe)).max(front_slope);
        let h = if slope > 0.0 && slope.is_finite() {
            (self.step / slope).min(self.max_step)
        } else {
            self.max_step
        };
        let h = match self.quantum {
            Some(quantum) => (h / quantum).floor().max(1.0) * quantum,
            None => h,
        };
        let t = last - h;
        let guess = self.guess(t, front_slope, curvature);
        if !(t.is_finite() && guess.is_finite() && t < last) {
            return Err(WaveError::BadValue {
                what: "the leading-edge slope",
                t: last,
                value: slope,
            }
            .into());
        }
        self.t.push(t);
        self.l.push(guess);
        self.rho.push(self.zero.lift(f64::NAN));
        self.rho_sweep.push(NEVER);
        self.rho_front.push(0);
        self.rho_fuzzy.push(false);
        self.cache_l.push(Cached::dirty());
        self.cache_rho.push(Cached::dirty());
        self.basis.push(None);
        self.top_basis.push(None);
        self.bottom_basis.push(None);
        Ok(())
    }

    /// The first guess of `l` at `t` beyond the frontier: the prior where it reaches, else the
    /// frontier's parabola (`slope` and `curvature` from [`March::frontier_shape`]).
    fn guess(&self, t: f64, slope: f64, curvature: f64) -> T {
        if let Some(l) = self
            .prior
            .as_ref()
            .and_then(|(x, y)| super::interpolate(x, y, t).ok())
        {
            return self.zero.lift(l);
        }
        let f = self.frontier;
        let dt = t - self.t[f];
        self.l[f].clone() + self.zero.lift(dt * (slope + 0.5 * curvature * dt))
    }

    /// The nodes of the interpolant on interval `m`.
    fn stencil(&self, m: usize) -> (usize, usize) {
        stencil_of(m, self.start, self.t.len(), self.q)
    }

    /// The interval `m` with `t[m] >= x > t[m+1]`.
    fn interval_of(&self, x: f64) -> Result<usize> {
        let above = self.t.partition_point(|&t| t >= x);
        if above == 0 || above >= self.t.len() {
            return Err(WaveError::OutsideDomain {
                t: x,
                from: self.t[self.t.len() - 1],
                to: self.t[0],
            }
            .into());
        }
        Ok(above - 1)
    }

    /// `l'(x)` from the cubic through the four nearest nodes (only used to choose steps; a
    /// low degree keeps it from amplifying the errors of first-sweep values).
    fn slope_at(&self, x: f64) -> f64 {
        let len = self.t.len();
        let m = self.t.partition_point(|&t| t >= x).clamp(1, len - 1) - 1;
        let lo = m.saturating_sub(1).min(len.saturating_sub(4));
        let hi = (lo + 3).min(len - 1);
        let p = Interpolant::new(&self.t[lo..=hi], &1.0);
        let l: Vec<f64> = self.l[lo..=hi].iter().map(Real::to_f64).collect();
        p.slope(&l, &x)
    }

    /// `l'` (not negative) and `l''` (not positive: `l` is concave ahead of the crest) at the
    /// frontier, from the quadratic through the frontier and two nodes above it (a low
    /// degree again, for stability).
    fn frontier_shape(&self) -> (f64, f64) {
        let f = self.frontier;
        let (a, b, c) = (f, f.saturating_sub(2), f.saturating_sub(4));
        let (ta, tb, tc) = (self.t[a], self.t[b], self.t[c]);
        let (la, lb, lc) = (self.l[a].to_f64(), self.l[b].to_f64(), self.l[c].to_f64());
        let ab = (lb - la) / (tb - ta);
        let bc = (lc - lb) / (tc - tb);
        let curvature = 2.0 * (bc - ab) / (tc - ta);
        let slope = ab - 0.5 * curvature * (tb - ta);
        let curvature = if curvature.is_finite() {
            curvature.min(0.0)
        } else {
            0.0
        };
        let slope = if slope.is_finite() {
            slope.max(0.0)
        } else {
            0.0
        };
        (slope, curvature)
    }

    /// The weights that interpolate interval `m`'s stencil at the Gauss points of `[a, b]`.
    fn make_basis(&self, m: usize, a: f64, b: f64) -> Basis<T> {
        let (lo, hi) = self.stencil(m);
        let p = Interpolant::new(&self.t[lo..=hi], &self.zero);
        let width = hi + 1 - lo;
        let mut weights = vec![self.zero.clone(); self.gauss.nodes.len() * width];
        let (mid, half) = (self.zero.lift(0.5 * (a + b)), self.zero.lift(0.5 * (b - a)));
        for (x, row) in self.gauss.nodes.iter().zip(weights.chunks_exact_mut(width)) {
            p.basis_at(&(mid.clone() + half.clone() * x), row);
        }
        Basis {
            lo,
            hi,
            a,
            b,
            ln_half: half.ln(),
            weights,
        }
    }

    /// `ln int exp(scale y)` over the basis' range, `y` (`l` or `n rho`) interpolated.
    fn integrate(&self, basis: &Option<Basis<T>>, of_rho: bool) -> T {
        let Some(b) = basis else {
            return self.zero.lift(f64::NAN);
        };
        let scale = if of_rho {
            self.n_real.clone()
        } else {
            self.zero.lift(1.0)
        };
        let y = if of_rho { &self.rho } else { &self.l };
        let width = b.hi + 1 - b.lo;
        let y = &y[b.lo..=b.hi];
        let mut sum = LogSum::new();
        for (row, w) in b.weights.chunks_exact(width).zip(&self.gauss.ln_weights) {
            let value = row
                .iter()
                .zip(y)
                .fold(self.zero.clone(), |s, (c, y)| s + c.clone() * y);
            sum.add(w.clone() + scale.clone() * value);
        }
        sum.value(&self.zero) + &b.ln_half
    }

    /// `ln int exp(scale y)` over the whole interval `m`.
    fn whole_interval(&mut self, m: usize, of_rho: bool) -> T {
        let (lo, hi) = self.stencil(m);
        let (a, b) = (self.t[m + 1], self.t[m]);
        if !Basis::fits(&self.basis[m], lo, hi, a, b) {
            self.basis[m] = Some(self.make_basis(m, a, b));
        }
        self.integrate(&self.basis[m], of_rho)
    }

    /// `ln int exp(l)` over `[t[m+1], top]`, the top of node `j`'s `rho` integral.
    fn top_part(&mut self, j: usize, m: usize, top: f64) -> T {
        let (lo, hi) = self.stencil(m);
        let a = self.t[m + 1];
        if !Basis::fits(&self.top_basis[j], lo, hi, a, top) {
            self.top_basis[j] = Some(self.make_basis(m, a, top));
        }
        self.integrate(&self.top_basis[j], false)
    }

    /// `ln int exp(n rho)` over `[bottom, t[m]]`, the bottom of node `k`'s `l` integral.
    fn bottom_part(&mut self, k: usize, m: usize, bottom: f64) -> T {
        let (lo, hi) = self.stencil(m);
        let b = self.t[m];
        if !Basis::fits(&self.bottom_basis[k], lo, hi, bottom, b) {
            self.bottom_basis[k] = Some(self.make_basis(m, bottom, b));
        }
        self.integrate(&self.bottom_basis[k], true)
    }

    /// `ln int exp(l)` over interval `m`, cached.
    fn interval_l(&mut self, m: usize) -> Result<T> {
        if self.growing {
            self.ensure_len(m + self.q + 1)?;
        }
        if self.cache_l[m].dirty {
            let value = self.whole_interval(m, false);
            self.cache_l[m] = Cached {
                value: Some(value),
                dirty: false,
            };
        }
        Ok(self.cached(&self.cache_l[m]))
    }

    /// `ln int exp(n rho)` over interval `m`, cached (its stencil's `rho` must be current).
    fn interval_rho(&mut self, m: usize) -> T {
        if self.cache_rho[m].dirty {
            let value = self.whole_interval(m, true);
            self.cache_rho[m] = Cached {
                value: Some(value),
                dirty: false,
            };
        }
        self.cached(&self.cache_rho[m])
    }

    fn cached(&self, c: &Cached<T>) -> T {
        c.value.clone().unwrap_or_else(|| self.zero.lift(f64::NAN))
    }

    /// `rho[j]` up to date: computed once for good on the spectral nodes; elsewhere once per
    /// sweep, and, if `strict`, again whenever the frontier has moved if it depended on
    /// values beyond the frontier by more than `e^-fuzzy` of itself.
    fn ensure_rho(&mut self, j: usize, strict: bool) -> Result<()> {
        let done = if j <= self.start {
            self.rho_sweep[j] == FINAL
        } else {
            self.rho_sweep[j] == self.sweep
                && !(strict
                    && self.rho_fuzzy[j]
                    && self
                        .lag
                        .is_some_and(|lag| self.rho_front[j] + lag <= self.frontier))
        };
        if !done {
            let (value, fuzzy) = self.compute_rho(j)?;
            self.set_rho(j, value);
            self.rho_sweep[j] = if j <= self.start { FINAL } else { self.sweep };
            self.rho_front[j] = self.frontier;
            self.rho_fuzzy[j] = fuzzy;
        }
        Ok(())
    }

    /// `rho(t_j) = ln R(t_j) = ln int_{t_j}^{t_j + 1} v`, summed from the top down; also
    /// whether the intervals whose interpolants reach beyond the frontier carry more than
    /// `e^-fuzzy` of it.
    fn compute_rho(&mut self, j: usize) -> Result<(T, bool)> {
        let top = self.t[j] + 1.0;
        let i = self.interval_of(top)?;
        self.ensure_len(i + self.q + 1)?;
        let uncertain_from = self.frontier.saturating_sub(self.q);
        let mut sum = LogSum::new();
        let mut uncertain = LogSum::new();
        let first = self.top_part(j, i, top);
        if i >= uncertain_from {
            uncertain.add(first.clone());
        }
        sum.add(first);
        for m in i + 1..j {
            let term = self.interval_l(m)?;
            let negligible = self.t[m] <= 0.0 && sum.negligible(&term, self.cut);
            if m >= uncertain_from {
                uncertain.add(term.clone());
            }
            sum.add(term);
            // (Tested before adding: a term that raises the largest is never negligible.)
            if negligible {
                break;
            }
        }
        let value = finite(sum.value(&self.zero), "ln R", self.t[j])?;
        let fuzzy = uncertain.value(&self.zero) > value.clone() - self.zero.lift(self.fuzzy);
        Ok((value, fuzzy))
    }

    /// `l(t_k) = ln v(t_k) = ln int_{t_k - 1}^{t_k} R^n`, summed from the top down.
    fn compute_l(&mut self, k: usize) -> Result<T> {
        let bottom = self.t[k] - 1.0;
        let mut sum = LogSum::new();
        let mut last_term: Option<T> = None;
        // Stencils move down one node per interval: `rho` is brought up to date on the nodes
        // `..=ensured` only once per call.
        let mut ensured: Option<usize> = None;
        let mut m = k;
        loop {
            self.ensure_len(m + 2)?;
            if m + 1 >= self.t.len() {
                // The end of the grid (in the margin, beyond anything reported): close the
                // sum with the tangent line of rho there, int exp(n rho) ~ exp(n rho)/(n rho').
                sum.add(self.tail_beyond(bottom)?);
                break;
            }
            self.ensure_len(m + self.q + 1)?;
            let (lo, hi) = self.stencil(m);
            // Only the leading terms need rho refreshed as the frontier moves.
            let strict = match &last_term {
                Some(term) => !sum.negligible(term, self.fuzzy),
                None => true,
            };
            let from = match ensured {
                Some(e) if e >= lo => e + 1,
                _ => lo,
            };
            for j in from..=hi {
                self.ensure_rho(j, strict)?;
            }
            ensured = Some(ensured.map_or(hi, |e| e.max(hi)));
            if self.t[m + 1] <= bottom {
                sum.add(self.bottom_part(k, m, bottom));
                break;
            }
            let term = self.interval_rho(m);
            let negligible = self.t[m] <= -0.5 && sum.negligible(&term, self.cut);
            sum.add(term.clone());
            last_term = Some(term);
            if negligible {
                break;
            }
            m += 1;
        }
        finite(sum.value(&self.zero), "ln v", self.t[k])
    }

    /// `ln int_bottom^t_last exp(n rho)` with `rho` continued by its tangent line at the last
    /// node.
    fn tail_beyond(&mut self, bottom: f64) -> Result<T> {
        let last = self.t.len() - 1;
        if last == 0 || self.t[last] <= bottom {
            return Ok(self.zero.lift(f64::NEG_INFINITY));
        }
        let (lo, hi) = self.stencil(last - 1);
        for j in lo..=hi {
            self.ensure_rho(j, false)?;
        }
        let p = Interpolant::new(&self.t[lo..=hi], &self.zero);
        let at = self.zero.lift(self.t[last]);
        let slope = self.n_real.clone() * p.slope(&self.rho[lo..=hi], &at);
        let top = self.n_real.clone() * &self.rho[last];
        let width = self.zero.lift(self.t[last] - bottom);
        if !(slope > self.zero && slope.is_finite()) {
            return Ok(top + width.ln());
        }
        // ln[(1 - exp(-slope width)) / slope] + top
        let decay = (-(-slope.clone() * &width).exp()).ln_1p();
        Ok(top - slope.ln() + decay)
    }
}

/// Whether two values are the same number (bit for bit in `f64`, so that a recomputed
/// value that did not change leaves the caches alone).
fn same<T: Real>(a: &T, b: &T) -> bool {
    a == b || (!a.is_finite() && !b.is_finite() && a.to_f64().to_bits() == b.to_f64().to_bits())
}

/// The `2q` nodes around interval `m` (of `len` nodes), within the spectral nodes
/// `0..=start` for an interval among them.
fn stencil_of(m: usize, start: usize, len: usize, q: usize) -> (usize, usize) {
    let top = if m < start { start } else { len - 1 };
    let width = 2 * q;
    let hi = (m + q).min(top);
    let lo = hi.saturating_sub(width - 1);
    let hi = (lo + width - 1).min(top);
    (lo, hi)
}

fn finite<T: Real>(value: T, what: &'static str, t: f64) -> Result<T> {
    if value.is_finite() {
        Ok(value)
    } else {
        Err(WaveError::BadValue {
            what,
            t,
            value: value.to_f64(),
        }
        .into())
    }
}
