//! The three numerical pieces of the edge march: a Gauss–Legendre rule, sums of
//! exponentials kept as logarithms, and local polynomial interpolation on a non-uniform grid.

/// The most nodes a local interpolant may have.
pub(super) const MAX_STENCIL: usize = 16;

/// The `points`-point Gauss–Legendre rule on `[-1, 1]`, with the logarithms of its weights.
#[derive(Clone, Debug)]
pub(super) struct Gauss {
    pub(super) nodes: Vec<f64>,
    pub(super) ln_weights: Vec<f64>,
}

impl Gauss {
    /// The nodes by Newton's method on the Legendre polynomial from the usual cosine guesses;
    /// they and the weights come out within a few ulp.
    pub(super) fn new(points: usize) -> Gauss {
        let m = points.max(1);
        let mut nodes = Vec::with_capacity(m);
        let mut ln_weights = Vec::with_capacity(m);
        for i in 0..m {
            let mut x = (std::f64::consts::PI * (i as f64 + 0.75) / (m as f64 + 0.5)).cos();
            let mut derivative = 1.0;
            for _ in 0..100 {
                let (p, dp) = legendre(m, x);
                derivative = dp;
                let dx = p / dp;
                x -= dx;
                if dx.abs() < 1e-17 {
                    break;
                }
            }
            let (_, dp) = legendre(m, x);
            if dp.is_finite() && dp != 0.0 {
                derivative = dp;
            }
            nodes.push(x);
            ln_weights.push((2.0 / ((1.0 - x * x) * derivative * derivative)).ln());
        }
        Gauss { nodes, ln_weights }
    }

    /// `ln int_a^b exp(f(x)) dx` for `a < b`, with `f` evaluated at the mapped nodes.
    #[cfg(test)]
    pub(super) fn ln_integral(&self, a: f64, b: f64, mut f: impl FnMut(f64) -> f64) -> f64 {
        let half = 0.5 * (b - a);
        let mid = 0.5 * (a + b);
        let mut sum = LogSum::new();
        for (x, w) in self.nodes.iter().zip(&self.ln_weights) {
            sum.add(w + f(mid + half * x));
        }
        sum.value() + half.ln()
    }
}

/// `(P_m(x), P_m'(x))` by the three-term recurrence.
fn legendre(m: usize, x: f64) -> (f64, f64) {
    let (mut p0, mut p1) = (1.0, x);
    if m == 0 {
        return (1.0, 0.0);
    }
    for k in 2..=m {
        let k = k as f64;
        let p2 = ((2.0 * k - 1.0) * x * p1 - (k - 1.0) * p0) / k;
        p0 = p1;
        p1 = p2;
    }
    let m = m as f64;
    (p1, m * (x * p1 - p0) / (x * x - 1.0))
}

/// `ln sum exp(x_i)` accumulated term by term without overflow or underflow: the value is
/// `max + ln(sum)` with every term scaled by the largest seen so far.
#[derive(Clone, Copy, Debug)]
pub(super) struct LogSum {
    max: f64,
    sum: f64,
}

impl LogSum {
    pub(super) fn new() -> LogSum {
        LogSum {
            max: f64::NEG_INFINITY,
            sum: 0.0,
        }
    }

    pub(super) fn add(&mut self, x: f64) {
        if x > self.max {
            self.sum = self.sum * (self.max - x).exp() + 1.0;
            self.max = x;
        } else {
            self.sum += (x - self.max).exp();
        }
    }

    /// Whether a term `x` is below `e^-cut` of the sum so far (tested against the largest
    /// term, which needs no logarithm).
    pub(super) fn negligible(&self, x: f64, cut: f64) -> bool {
        x < self.max - cut
    }

    /// `-inf` for an empty sum.
    pub(super) fn value(&self) -> f64 {
        if self.sum > 0.0 {
            self.max + self.sum.ln()
        } else {
            f64::NEG_INFINITY
        }
    }
}

/// The polynomial through a few nodes, in barycentric form.
#[derive(Clone, Copy, Debug)]
pub(super) struct Interpolant {
    len: usize,
    x: [f64; MAX_STENCIL],
    w: [f64; MAX_STENCIL],
}

impl Interpolant {
    /// For distinct nodes `x` (at most [`MAX_STENCIL`]; extra ones are ignored).
    pub(super) fn new(x: &[f64]) -> Interpolant {
        let len = x.len().min(MAX_STENCIL);
        let mut nodes = [0.0; MAX_STENCIL];
        nodes[..len].copy_from_slice(&x[..len]);
        let mut w = [1.0; MAX_STENCIL];
        for j in 0..len {
            for i in 0..len {
                if i != j {
                    w[j] /= nodes[j] - nodes[i];
                }
            }
        }
        Interpolant { len, x: nodes, w }
    }

    /// The Lagrange basis polynomials at `at` (so that the interpolant is `sum out[i] y[i]`).
    pub(super) fn basis_at(&self, at: f64, out: &mut [f64]) {
        let out = &mut out[..self.len];
        if let Some(j) = self.x[..self.len].iter().position(|&x| x == at) {
            out.fill(0.0);
            out[j] = 1.0;
            return;
        }
        let mut den = 0.0;
        for (j, o) in out.iter_mut().enumerate() {
            *o = self.w[j] / (at - self.x[j]);
            den += *o;
        }
        out.iter_mut().for_each(|o| *o /= den);
    }

    /// The interpolant of the values `y` (one per node) at `at`.
    pub(super) fn eval(&self, y: &[f64], at: f64) -> f64 {
        let mut num = 0.0;
        let mut den = 0.0;
        for ((&x, &w), &y) in self.x[..self.len].iter().zip(&self.w).zip(y) {
            let d = at - x;
            if d == 0.0 {
                return y;
            }
            let c = w / d;
            num += c * y;
            den += c;
        }
        num / den
    }

    /// The derivative of the interpolant at `at`.
    pub(super) fn slope(&self, y: &[f64], at: f64) -> f64 {
        let (x, w) = (&self.x[..self.len], &self.w[..self.len]);
        let y = &y[..self.len];
        if let Some(j) = x.iter().position(|&x| x == at) {
            // At a node: p'(x_j) = sum_i (w_i / w_j) (y_i - y_j) / (x_j - x_i).
            return x
                .iter()
                .zip(w)
                .zip(y)
                .enumerate()
                .filter(|(i, _)| *i != j)
                .map(|(_, ((&xi, &wi), &yi))| wi / w[j] * (yi - y[j]) / (x[j] - xi))
                .sum();
        }
        let p = self.eval(y, at);
        let mut num = 0.0;
        let mut den = 0.0;
        for ((&x, &w), &y) in x.iter().zip(w).zip(y) {
            let d = at - x;
            let c = w / d;
            num += c * (p - y) / d;
            den += c;
        }
        num / den
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn gauss_rule_is_exact_to_degree_2m_minus_1() {
        let g = Gauss::new(8);
        let sum: f64 = g.ln_weights.iter().map(|w| w.exp()).sum();
        assert!((sum - 2.0).abs() < 1e-15);
        for k in 0..16 {
            let integral: f64 = g
                .nodes
                .iter()
                .zip(&g.ln_weights)
                .map(|(x, w)| w.exp() * x.powi(k))
                .sum();
            let exact = if k % 2 == 0 {
                2.0 / (k as f64 + 1.0)
            } else {
                0.0
            };
            assert!((integral - exact).abs() < 1e-15, "x^{k}: {integral}");
        }
        // exp(x) over [0, 3] in log form, and far below the floating-point range.
        let ln = g.ln_integral(0.0, 3.0, |x| x);
        assert!((ln - (3f64.exp() - 1.0).ln()).abs() < 1e-15);
        let deep = g.ln_integral(0.0, 1.0, |x| -5000.0 + x);
        assert!((deep - (-5000.0 + (1f64.exp() - 1.0).ln())).abs() < 1e-12);
    }

    #[test]
    fn log_sum_and_interpolant() {
        let mut s = LogSum::new();
        assert_eq!(s.value(), f64::NEG_INFINITY);
        for x in [-800.0, -700.0, -800.0] {
            s.add(x);
        }
        let expected = -700.0 + (1.0 + 2.0 * (-100f64).exp()).ln();
        assert!((s.value() - expected).abs() < 1e-13);
        let x: [f64; 5] = [0.0, 0.3, 0.5, 0.9, 1.4];
        let y: Vec<f64> = x.iter().map(|&t| 1.0 - 2.0 * t + t.powi(4)).collect();
        let p = Interpolant::new(&x);
        assert!((p.eval(&y, 0.7) - (1.0 - 1.4 + 0.7f64.powi(4))).abs() < 1e-14);
        assert_eq!(p.eval(&y, 0.5), y[2]);
        assert!((p.slope(&y, 0.7) - (-2.0 + 4.0 * 0.7f64.powi(3))).abs() < 1e-13);
        assert!((p.slope(&y, 0.9) - (-2.0 + 4.0 * 0.9f64.powi(3))).abs() < 1e-13);
        let mut basis = [0.0; 5];
        p.basis_at(0.7, &mut basis);
        let sum: f64 = basis.iter().zip(&y).map(|(b, y)| b * y).sum();
        assert!((sum - p.eval(&y, 0.7)).abs() < 1e-15);
    }
}
