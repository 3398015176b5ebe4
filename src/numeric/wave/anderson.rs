//! Anderson mixing for a fixed-point map `x = P(x)`.
//!
//! Walker & Ni's form with mixing parameter 1: with `f_k = P(x_k) - x_k` and the last `depth`
//! differences `dF`, `dP` of `f` and of `P(x)`, the next iterate is `P(x_k) - dP g` where `g`
//! minimises `|f_k - dF g|`. On a linear map this is GMRES, which is why it rescues the
//! Petviashvili iteration near `n = 1`, where the plain iteration's contraction factor is
//! `1 - (n - 1)` and thousands of steps would be needed.

use std::collections::VecDeque;

/// A difference column whose part orthogonal to the newer columns is below this fraction of
/// its length is left out of the least-squares problem. Keeping nearly dependent columns
/// lets round-off in them produce huge mixing coefficients; at `1e-9` the mixing stalled
/// near `1e-13` for `n = 1.001` with depth 16, at `1e-3` it converges for every depth tried
/// (2 to 24) and `n` from 1.001 to 4, in as few or fewer iterations.
const DEPENDENCE: f64 = 1e-3;

pub(super) struct Anderson {
    depth: usize,
    /// `f` and `P(x)` of the previous step.
    previous: Option<(Vec<f64>, Vec<f64>)>,
    /// Newest first.
    df: VecDeque<Vec<f64>>,
    dp: VecDeque<Vec<f64>>,
    /// Orthonormal basis of the accepted `df` columns, and which columns they are.
    q: Vec<Vec<f64>>,
    accepted: Vec<usize>,
    /// Upper-triangular factor, `r[i][j]` for accepted positions `i <= j`.
    r: Vec<Vec<f64>>,
    f: Vec<f64>,
    work: Vec<f64>,
}

impl Anderson {
    pub(super) fn new(depth: usize, len: usize) -> Self {
        Anderson {
            depth,
            previous: None,
            df: VecDeque::with_capacity(depth + 1),
            dp: VecDeque::with_capacity(depth + 1),
            q: (0..depth).map(|_| vec![0.0; len]).collect(),
            accepted: Vec::with_capacity(depth),
            r: vec![vec![0.0; depth]; depth],
            f: vec![0.0; len],
            work: vec![0.0; len],
        }
    }

    /// Forgets the history, when the mixing has stalled.
    pub(super) fn reset(&mut self) {
        self.previous = None;
        self.df.clear();
        self.dp.clear();
    }

    /// Given `x_k` and `P(x_k)`, writes `x_{k+1}` into `next`.
    pub(super) fn step(&mut self, x: &[f64], p: &[f64], next: &mut [f64]) {
        for ((f, &x), &p) in self.f.iter_mut().zip(x).zip(p) {
            *f = p - x;
        }
        if self.depth == 0 {
            next.copy_from_slice(p);
            return;
        }
        match self.previous.as_mut() {
            Some((f_prev, p_prev)) => {
                let (mut df, mut dp) = if self.df.len() == self.depth {
                    (
                        self.df.pop_back().unwrap_or_default(),
                        self.dp.pop_back().unwrap_or_default(),
                    )
                } else {
                    (vec![0.0; x.len()], vec![0.0; x.len()])
                };
                for i in 0..x.len() {
                    df[i] = self.f[i] - f_prev[i];
                    dp[i] = p[i] - p_prev[i];
                }
                self.df.push_front(df);
                self.dp.push_front(dp);
                f_prev.copy_from_slice(&self.f);
                p_prev.copy_from_slice(p);
            }
            None => self.previous = Some((self.f.clone(), p.to_vec())),
        }
        next.copy_from_slice(p);
        let gamma = self.least_squares();
        for (&column, g) in self.accepted.iter().zip(gamma) {
            for (n, d) in next.iter_mut().zip(&self.dp[column]) {
                *n -= g * d;
            }
        }
    }

    /// Minimises `|f - dF g|` over the accepted columns by modified Gram-Schmidt; returns `g`
    /// in the order of `self.accepted`.
    fn least_squares(&mut self) -> Vec<f64> {
        self.accepted.clear();
        for (j, column) in self.df.iter().enumerate() {
            let position = self.accepted.len();
            let (done, rest) = self.q.split_at_mut(position);
            let q = &mut rest[0];
            q.copy_from_slice(column);
            for (i, qi) in done.iter().enumerate() {
                let c = dot(qi, q);
                self.r[i][position] = c;
                axpy(-c, qi, q);
            }
            let norm = dot(q, q).sqrt();
            if norm > DEPENDENCE * dot(column, column).sqrt() && norm > 0.0 {
                q.iter_mut().for_each(|v| *v /= norm);
                self.r[position][position] = norm;
                self.accepted.push(j);
            }
        }
        let k = self.accepted.len();
        let mut b = vec![0.0; k];
        self.work.copy_from_slice(&self.f);
        for (i, qi) in self.q[..k].iter().enumerate() {
            b[i] = dot(qi, &self.work);
            axpy(-b[i], qi, &mut self.work);
        }
        for i in (0..k).rev() {
            let tail: f64 = (i + 1..k).map(|j| self.r[i][j] * b[j]).sum();
            b[i] = (b[i] - tail) / self.r[i][i];
        }
        b
    }
}

fn dot(a: &[f64], b: &[f64]) -> f64 {
    a.iter().zip(b).map(|(x, y)| x * y).sum()
}

fn axpy(a: f64, x: &[f64], y: &mut [f64]) {
    for (y, x) in y.iter_mut().zip(x) {
        *y += a * x;
    }
}
