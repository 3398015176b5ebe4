//! The outward march and its Gauss–Seidel sweeps (see the parent module for the method).
//!
//! Nodes are stored in outward order: index 0 is the highest time, `t` decreases with the
//! index. Nodes `0..=start` carry the spectral wave; the rest are unknowns. Interval `m` is
//! `[t[m+1], t[m]]`.

use super::super::anderson::Anderson;
use super::quadrature::{Gauss, Interpolant, LogSum};
use crate::error::{Error, Result};

/// A term this many e-folds below the largest one ends a sum: the integrands fall
/// monotonically and at least geometrically from there on, so everything left out is below
/// `1e-17` of the total.
const CUT: f64 = 42.0;

/// Differences kept by the Anderson mixing of the sweeps.
const MIXING_DEPTH: usize = 4;

/// `rho[j]` has not been computed.
const NEVER: u32 = u32::MAX;
/// `rho[j]` depends on spectral data only and is final.
const FINAL: u32 = u32::MAX - 1;

/// Where the reported part of the edge ends.
#[derive(Clone, Copy, Debug)]
pub(super) enum Stop {
    /// At the first node with `ln v` at or below this.
    LnVelocity(f64),
    /// At the first node at or before this time.
    Time(f64),
}

pub(super) struct Setup<'a> {
    pub(super) n: f64,
    /// Spectral nodes in outward order; the last is the start of the march.
    pub(super) data_t: &'a [f64],
    pub(super) data_l: &'a [f64],
    /// Target change of `ln v` per step.
    pub(super) step: f64,
    pub(super) max_step: f64,
    /// Nodes per side of an interval in the local interpolants.
    pub(super) half_stencil: usize,
    pub(super) gauss_points: usize,
    pub(super) stop: Stop,
    /// The grid continues until `ln v` is this far below its value at the reported end.
    pub(super) margin: f64,
    pub(super) tolerance: f64,
    pub(super) max_sweeps: usize,
    pub(super) max_nodes: usize,
}

/// The converged march, in outward order.
pub(super) struct Solution {
    pub(super) t: Vec<f64>,
    pub(super) l: Vec<f64>,
    pub(super) rho: Vec<f64>,
    /// Index of the start node (the last spectral one).
    pub(super) start: usize,
    /// Index of the last reported node.
    pub(super) end: usize,
    /// Sweeps after the first (grid-building) one.
    pub(super) sweeps: usize,
    /// The largest `|change of ln v| / (1 + |ln v|)` in the last sweep, over the reported
    /// nodes and the interpolation stencil beyond them.
    pub(super) change: f64,
}

/// A cached interval integral and the stencil and time it was computed with.
#[derive(Clone, Copy)]
struct Cached {
    value: f64,
    stamp: u64,
    lo: usize,
    hi: usize,
}

const EMPTY: Cached = Cached {
    value: 0.0,
    stamp: 0,
    lo: 0,
    hi: 0,
};

/// The interpolation weights of one interval's stencil at its Gauss points, row by row.
#[derive(Clone)]
struct Basis {
    lo: usize,
    hi: usize,
    ln_half: f64,
    weights: Vec<f64>,
}

struct March {
    n: f64,
    q: usize,
    gauss: Gauss,
    step: f64,
    max_step: f64,
    max_nodes: usize,
    t: Vec<f64>,
    l: Vec<f64>,
    rho: Vec<f64>,
    l_stamp: Vec<u64>,
    rho_stamp: Vec<u64>,
    rho_sweep: Vec<u32>,
    /// The frontier when `rho[j]` was computed, and whether values beyond it mattered.
    rho_front: Vec<usize>,
    rho_fuzzy: Vec<bool>,
    /// Per interval: `ln int exp(l)` and `ln int exp(n rho)`, and the interpolation weights.
    cache_l: Vec<Cached>,
    cache_rho: Vec<Cached>,
    basis: Vec<Option<Basis>>,
    clock: u64,
    start: usize,
    sweep: u32,
    /// While true (the first sweep), nodes are added on demand beyond the frontier.
    growing: bool,
    /// The last node whose `l` has been computed in the current sweep.
    frontier: usize,
}

pub(super) fn solve(setup: &Setup) -> Result<Solution> {
    let mut march = March::new(setup);
    let end = march.first_sweep(setup)?;
    let first = march.start + 1;
    let len = march.t.len();
    let checked = (end + 2 * march.q).min(len - 1) + 1 - first;
    // Mix in units of 1 + |ln v|, the scale of the tolerance.
    let scale: Vec<f64> = march.l[first..].iter().map(|l| 1.0 + l.abs()).collect();
    let scaled = |l: &[f64]| -> Vec<f64> { l.iter().zip(&scale).map(|(l, s)| l / s).collect() };
    let mut x = scaled(&march.l[first..]);
    let mut next = vec![0.0; x.len()];
    let mut anderson = Anderson::new(MIXING_DEPTH, x.len());
    let mut sweeps = 0;
    let change = loop {
        if sweeps == setup.max_sweeps {
            return Err(Error::Numeric(format!(
                "the leading edge did not converge in {} sweeps (tolerance {:.1e})",
                setup.max_sweeps, setup.tolerance
            )));
        }
        sweeps += 1;
        march.sweep()?;
        let image = scaled(&march.l[first..]);
        let change = image[..checked]
            .iter()
            .zip(&x[..checked])
            .map(|(a, b)| (a - b).abs())
            .fold(0.0, f64::max);
        if change <= setup.tolerance {
            break change;
        }
        anderson.step(&x, &image, &mut next);
        for (i, (y, s)) in next.iter().zip(&scale).enumerate() {
            march.set_l(first + i, y * s);
        }
        if let Some(bad) = next.iter().find(|y| !y.is_finite()) {
            return Err(Error::Numeric(format!(
                "the leading-edge sweeps produced {bad}"
            )));
        }
        std::mem::swap(&mut x, &mut next);
    };
    // rho consistent with the final l, for the report.
    march.sweep += 1;
    march.frontier = len - 1;
    for j in march.start..=end {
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

impl March {
    fn new(setup: &Setup) -> March {
        let len = setup.data_t.len();
        March {
            n: setup.n,
            q: setup.half_stencil,
            gauss: Gauss::new(setup.gauss_points),
            step: setup.step,
            max_step: setup.max_step,
            max_nodes: setup.max_nodes,
            t: setup.data_t.to_vec(),
            l: setup.data_l.to_vec(),
            rho: vec![f64::NAN; len],
            l_stamp: vec![1; len],
            rho_stamp: vec![1; len],
            rho_sweep: vec![NEVER; len],
            rho_front: vec![0; len],
            rho_fuzzy: vec![false; len],
            cache_l: vec![EMPTY; len],
            cache_rho: vec![EMPTY; len],
            basis: vec![None; len],
            clock: 1,
            start: len - 1,
            sweep: 0,
            growing: true,
            frontier: len - 1,
        }
    }

    /// March outward, adding nodes as they are needed, until the stop and the margin beyond
    /// it are reached; then fix the grid. Returns the index of the reported end.
    fn first_sweep(&mut self, setup: &Setup) -> Result<usize> {
        let mut end: Option<usize> = None;
        let mut k = self.start;
        loop {
            k += 1;
            self.ensure_len(k + 1)?;
            let value = self.compute_l(k)?;
            self.set_l(k, value);
            self.frontier = k;
            // Everything beyond the frontier is only a guess: its tangent line.
            let slope = self.frontier_slope();
            for j in k + 1..self.t.len() {
                let guess = value + slope * (self.t[j] - self.t[k]);
                self.set_l(j, guess);
            }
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
                    let depth = self.l[e] - value;
                    let span = self.t[e] - self.t[k];
                    let reach = 1.0 + 2.0 * (self.q as f64 + 1.0) * self.max_step;
                    if depth > setup.margin || span > reach {
                        break;
                    }
                }
            }
        }
        let len = k + 1;
        self.t.truncate(len);
        self.l.truncate(len);
        self.rho.truncate(len);
        self.l_stamp.truncate(len);
        self.rho_stamp.truncate(len);
        self.rho_sweep.truncate(len);
        self.rho_front.truncate(len);
        self.rho_fuzzy.truncate(len);
        self.cache_l.truncate(len);
        self.cache_rho.truncate(len);
        self.basis.truncate(len);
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

    fn set_l(&mut self, k: usize, value: f64) {
        if value.to_bits() != self.l[k].to_bits() {
            self.clock += 1;
            self.l[k] = value;
            self.l_stamp[k] = self.clock;
        }
    }

    fn set_rho(&mut self, j: usize, value: f64) {
        if value.to_bits() != self.rho[j].to_bits() {
            self.clock += 1;
            self.rho[j] = value;
            self.rho_stamp[j] = self.clock;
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
    /// at least the slope at the frontier (`l` is concave). The value is a first guess, the
    /// frontier's tangent line.
    fn grow(&mut self) -> Result<()> {
        if self.t.len() >= self.max_nodes {
            return Err(Error::InvalidInput(format!(
                "the leading edge would need more than {} nodes; ask for less depth or a \
                 larger step",
                self.max_nodes
            )));
        }
        let last = self.t[self.t.len() - 1];
        let f = self.frontier;
        let tf = self.t[f];
        let front_slope = self.frontier_slope();
        let probe = (last + 1.0).max(tf);
        let slope = (self.n * self.slope_at(probe)).max(front_slope);
        let h = if slope > 0.0 && slope.is_finite() {
            (self.step / slope).min(self.max_step)
        } else {
            self.max_step
        };
        let t = last - h;
        let guess = self.l[f] + front_slope * (t - tf);
        if !(t.is_finite() && guess.is_finite() && t < last) {
            return Err(Error::Numeric(format!(
                "the leading-edge grid stopped at t = {last} (slope {slope:e})"
            )));
        }
        self.clock += 1;
        self.t.push(t);
        self.l.push(guess);
        self.rho.push(f64::NAN);
        self.l_stamp.push(self.clock);
        self.rho_stamp.push(self.clock);
        self.rho_sweep.push(NEVER);
        self.rho_front.push(0);
        self.rho_fuzzy.push(false);
        self.cache_l.push(EMPTY);
        self.cache_rho.push(EMPTY);
        self.basis.push(None);
        Ok(())
    }

    /// The nodes of the interpolant on interval `m`: `2q` around it, within the spectral
    /// nodes for an interval among them, within the grid otherwise.
    fn stencil(&self, m: usize) -> (usize, usize) {
        let top = if m < self.start {
            self.start
        } else {
            self.t.len() - 1
        };
        let width = 2 * self.q;
        let hi = (m + self.q).min(top);
        let lo = hi.saturating_sub(width - 1);
        let hi = (lo + width - 1).min(top);
        (lo, hi)
    }

    /// The interval `m` with `t[m] >= x > t[m+1]`.
    fn interval_of(&self, x: f64) -> Result<usize> {
        let above = self.t.partition_point(|&t| t >= x);
        if above == 0 || above >= self.t.len() {
            return Err(Error::Numeric(format!(
                "t = {x} is outside the leading-edge grid [{}, {}]",
                self.t[self.t.len() - 1],
                self.t[0]
            )));
        }
        Ok(above - 1)
    }

    /// `l'(x)` from the local interpolant (extrapolated beyond the last node).
    fn slope_at(&self, x: f64) -> f64 {
        let len = self.t.len();
        let m = self.t.partition_point(|&t| t >= x).clamp(1, len - 1) - 1;
        let (lo, hi) = self.stencil(m);
        let p = Interpolant::new(&self.t[lo..=hi]);
        p.slope(&self.l[lo..=hi], x)
    }

    /// `l'` at the frontier from the frontier and the nodes above it only (not negative).
    fn frontier_slope(&self) -> f64 {
        let f = self.frontier;
        let lo = (f + 1).saturating_sub(2 * self.q);
        let p = Interpolant::new(&self.t[lo..=f]);
        p.slope(&self.l[lo..=f], self.t[f]).max(0.0)
    }

    fn valid(cache: &Cached, lo: usize, hi: usize, stamps: &[u64]) -> bool {
        cache.stamp != 0
            && cache.lo == lo
            && cache.hi == hi
            && stamps[lo..=hi].iter().all(|&s| s <= cache.stamp)
    }

    /// The interpolation weights of interval `m` at its Gauss points, made once per stencil.
    fn basis(&mut self, m: usize) -> (usize, usize) {
        let (lo, hi) = self.stencil(m);
        if let Some(b) = &self.basis[m]
            && b.lo == lo
            && b.hi == hi
        {
            return (lo, hi);
        }
        let (a, b) = (self.t[m + 1], self.t[m]);
        let p = Interpolant::new(&self.t[lo..=hi]);
        let width = hi + 1 - lo;
        let mut weights = Vec::with_capacity(self.gauss.nodes.len() * width);
        let mut unit = vec![0.0; width];
        for x in &self.gauss.nodes {
            let at = 0.5 * (a + b) + 0.5 * (b - a) * x;
            for i in 0..width {
                unit[i] = 1.0;
                weights.push(p.eval(&unit, at));
                unit[i] = 0.0;
            }
        }
        self.basis[m] = Some(Basis {
            lo,
            hi,
            ln_half: (0.5 * (b - a)).ln(),
            weights,
        });
        (lo, hi)
    }

    /// `ln int exp(scale y)` over the whole interval `m`, `y` its interpolated node values.
    fn whole_interval(&self, m: usize, y: &[f64], scale: f64) -> f64 {
        let Some(b) = &self.basis[m] else {
            return f64::NAN;
        };
        let width = b.hi + 1 - b.lo;
        let y = &y[b.lo..=b.hi];
        let mut sum = LogSum::new();
        for (row, w) in b.weights.chunks_exact(width).zip(&self.gauss.ln_weights) {
            let value: f64 = row.iter().zip(y).map(|(c, y)| c * y).sum();
            sum.add(w + scale * value);
        }
        sum.value() + b.ln_half
    }

    /// `ln int exp(scale y)` over `[a, b]` inside interval `m`.
    fn part_of_interval(&self, m: usize, y: &[f64], scale: f64, a: f64, b: f64) -> f64 {
        let (lo, hi) = self.stencil(m);
        let p = Interpolant::new(&self.t[lo..=hi]);
        let y = &y[lo..=hi];
        self.gauss.ln_integral(a, b, |x| scale * p.eval(y, x))
    }

    /// `ln int exp(l)` over interval `m`, cached.
    fn interval_l(&mut self, m: usize) -> Result<f64> {
        self.ensure_len(m + self.q + 1)?;
        let (lo, hi) = self.basis(m);
        if !Self::valid(&self.cache_l[m], lo, hi, &self.l_stamp) {
            let value = self.whole_interval(m, &self.l, 1.0);
            self.cache_l[m] = Cached {
                value,
                stamp: self.clock,
                lo,
                hi,
            };
        }
        Ok(self.cache_l[m].value)
    }

    /// `ln int exp(n rho)` over interval `m`, cached.
    fn interval_rho(&mut self, m: usize) -> Result<f64> {
        self.ensure_len(m + self.q + 1)?;
        let (lo, hi) = self.basis(m);
        for j in lo..=hi {
            self.ensure_rho(j)?;
        }
        if !Self::valid(&self.cache_rho[m], lo, hi, &self.rho_stamp) {
            let value = self.whole_interval(m, &self.rho, self.n);
            self.cache_rho[m] = Cached {
                value,
                stamp: self.clock,
                lo,
                hi,
            };
        }
        Ok(self.cache_rho[m].value)
    }

    /// `rho[j]` up to date: computed once for good on the spectral nodes; elsewhere once per
    /// sweep, and again whenever the frontier has moved if it depended on values beyond
    /// the frontier by more than `e^-CUT` of itself (near the start, where `R(t)` still
    /// feels `v` well below `t + 1`).
    fn ensure_rho(&mut self, j: usize) -> Result<()> {
        let done = if j <= self.start {
            self.rho_sweep[j] == FINAL
        } else {
            self.rho_sweep[j] == self.sweep
                && !(self.rho_fuzzy[j] && self.rho_front[j] != self.frontier)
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
    /// `e^-CUT` of it.
    fn compute_rho(&mut self, j: usize) -> Result<(f64, bool)> {
        let top = self.t[j] + 1.0;
        let i = self.interval_of(top)?;
        self.ensure_len(i + self.q + 1)?;
        let uncertain_from = self.frontier.saturating_sub(self.q);
        let mut sum = LogSum::new();
        let mut uncertain = LogSum::new();
        let first = self.part_of_interval(i, &self.l, 1.0, self.t[i + 1], top);
        sum.add(first);
        if i >= uncertain_from {
            uncertain.add(first);
        }
        for m in i + 1..j {
            let term = self.interval_l(m)?;
            sum.add(term);
            if m >= uncertain_from {
                uncertain.add(term);
            }
            if self.t[m] <= 0.0 && sum.negligible(term, CUT) {
                break;
            }
        }
        let value = finite(sum.value(), "ln R", self.t[j])?;
        Ok((value, uncertain.value() > value - CUT))
    }

    /// `l(t_k) = ln v(t_k) = ln int_{t_k - 1}^{t_k} R^n`, summed from the top down.
    fn compute_l(&mut self, k: usize) -> Result<f64> {
        let bottom = self.t[k] - 1.0;
        let mut sum = LogSum::new();
        let mut m = k;
        loop {
            self.ensure_len(m + 2)?;
            if m + 1 >= self.t.len() {
                // The end of the grid (in the margin, beyond anything reported): close the
                // sum with the tangent line of rho there, int exp(n rho) ~ exp(n rho)/(n rho').
                sum.add(self.tail_beyond(bottom)?);
                break;
            }
            if self.t[m + 1] <= bottom {
                self.ensure_len(m + self.q + 1)?;
                let (lo, hi) = self.stencil(m);
                for j in lo..=hi {
                    self.ensure_rho(j)?;
                }
                sum.add(self.part_of_interval(m, &self.rho, self.n, bottom, self.t[m]));
                break;
            }
            let term = self.interval_rho(m)?;
            sum.add(term);
            if self.t[m] <= -0.5 && sum.negligible(term, CUT) {
                break;
            }
            m += 1;
        }
        finite(sum.value(), "ln v", self.t[k])
    }

    /// `ln int_bottom^t_last exp(n rho)` with `rho` continued by its tangent line at the last
    /// node.
    fn tail_beyond(&mut self, bottom: f64) -> Result<f64> {
        let last = self.t.len() - 1;
        if last == 0 || self.t[last] <= bottom {
            return Ok(f64::NEG_INFINITY);
        }
        let (lo, hi) = self.stencil(last - 1);
        for j in lo..=hi {
            self.ensure_rho(j)?;
        }
        let p = Interpolant::new(&self.t[lo..=hi]);
        let slope = self.n * p.slope(&self.rho[lo..=hi], self.t[last]);
        let top = self.n * self.rho[last];
        let width = self.t[last] - bottom;
        if !(slope > 0.0 && slope.is_finite()) {
            return Ok(top + width.ln());
        }
        // ln[(1 - exp(-slope width)) / slope] + top
        Ok(top - slope.ln() + (-(-slope * width).exp()).ln_1p())
    }
}

fn finite(value: f64, what: &str, t: f64) -> Result<f64> {
    if value.is_finite() {
        Ok(value)
    } else {
        Err(Error::Numeric(format!(
            "{what} at t = {t} came out as {value}"
        )))
    }
}
