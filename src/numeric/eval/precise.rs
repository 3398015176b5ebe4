//! The truncations `exp(W_K(e t))`, `K = 0 ..= order`, in multiprecision: what their errors
//! are measured with when those errors are far below double precision.
//!
//! A [`Formula`](super::Formula) rounds each `d_j` and the result to `f64`, so its velocity
//! is good to about `1e-16` relative, which is above the error of a high truncation near
//! `n = 1`. Here every term `T_k(t) = e^(2k) V_2k(e t)` keeps its fixed-point coefficients
//! (exact to far more bits than asked) as [`Float`]s, and `W_K = T_0 + ... + T_K` and its
//! exponential are formed in the working precision plus the bits that cancellation inside a
//! term can cost over the times asked.

use crate::bignum::float::Float;
use crate::error::Result;
use crate::numeric::sum::terms::{ExactTerms, checked_e, exact_e_squared, term_coefficients};

/// The terms of every truncation up to one order at one `n`.
#[derive(Clone, Debug)]
pub struct PreciseTruncations {
    /// `rows[k][j]`: the coefficient of `t^(2j)` in `T_k(t)`.
    rows: Vec<Vec<Float>>,
    bits: usize,
}

impl PreciseTruncations {
    /// `T_0 .. T_order` at exponent `n`, for values good to `bits` bits (absolute in the
    /// exponent, so relative in `v`) at every `|t| <= reach`.
    pub fn new(
        c: &(impl ExactTerms + ?Sized),
        order: usize,
        n: f64,
        bits: usize,
        reach: f64,
    ) -> Result<PreciseTruncations> {
        checked_e(c, order, n)?;
        let (_, fixed) = term_coefficients(c, order, &exact_e_squared(c.param(), n));
        let guard = fixed
            .iter()
            .map(|row| log2_size(&row.iter().map(|p| p.to_f64()).collect::<Vec<_>>(), reach))
            .fold(0.0, f64::max);
        let working = bits + guard.ceil() as usize + 64;
        let rows = fixed
            .iter()
            .map(|row| row.iter().map(|p| p.to_float(working)).collect())
            .collect();
        Ok(PreciseTruncations {
            rows,
            bits: working,
        })
    }

    /// The highest `K`.
    pub fn order(&self) -> usize {
        self.rows.len() - 1
    }

    /// The working precision in bits.
    pub fn bits(&self) -> usize {
        self.bits
    }

    /// `W_K(e t)` for `K = 0 ..= order`.
    pub fn exponents(&self, t: f64) -> Vec<Float> {
        self.partial_sums(self.order(), t)
    }

    /// `v_K(t)` for one `K <= order`.
    pub fn velocity(&self, order: usize, t: f64) -> Float {
        self.partial_sums(order, t)[order].exp()
    }

    fn partial_sums(&self, order: usize, t: f64) -> Vec<Float> {
        let s = {
            let t = Float::from_f64(t, self.bits);
            &t * &t
        };
        let mut sum = Float::zero(self.bits);
        self.rows[..=order]
            .iter()
            .map(|row| {
                let term = row
                    .iter()
                    .rev()
                    .fold(Float::zero(self.bits), |acc, d| &(&acc * &s) + d);
                sum = &sum + &term;
                sum.clone()
            })
            .collect()
    }

    /// `v_K(t) = exp(W_K(e t))` for `K = 0 ..= order`.
    pub fn velocities(&self, t: f64) -> Vec<Float> {
        self.exponents(t).iter().map(Float::exp).collect()
    }
}

/// `log2 sum_j |c_j| reach^(2j)`, the size of the largest partial sum of a term, from
/// logarithms so that it cannot overflow; at least 0.
fn log2_size(c: &[f64], reach: f64) -> f64 {
    let logs: Vec<f64> = c
        .iter()
        .enumerate()
        .filter(|(_, x)| **x != 0.0)
        .map(|(j, x)| x.abs().log2() + 2.0 * j as f64 * reach.max(1.0).log2())
        .collect();
    let top = logs.iter().copied().fold(f64::NEG_INFINITY, f64::max);
    if !top.is_finite() {
        return 0.0;
    }
    let sum: f64 = logs.iter().map(|l| (l - top).exp2()).sum();
    (top + sum.log2()).max(0.0)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::bignum::Rat;
    use crate::engine::coefficients::{Request, compute};
    use crate::engine::param::Parameterization;
    use crate::numeric::eval::Formula;
    use crate::numeric::sum::terms::raw_ratio;
    use crate::progress::Quiet;

    #[test]
    fn agrees_with_the_double_formula_and_with_exact_rationals() {
        let c = compute(&Request::new(Parameterization::Paper, 6), &Quiet).unwrap();
        let p = PreciseTruncations::new(&c, 6, 1.5, 128, 8.0).unwrap();
        for t in [0.0, 0.7, 3.0, 6.5] {
            for (k, vk) in p.velocities(t).iter().enumerate() {
                let f = Formula::new(&c, k, 1.5).unwrap().velocity(t);
                // The double formula's own rounding: a few ulps of |W|, which is 50 at t = 6.5.
                let rel = (vk.to_f64() - f) / f;
                assert!(rel.abs() < 1e-13, "K = {k}, t = {t}: {rel:e}");
            }
        }
        // At t = 1 and n = 3/2, e^2 = 1/5 and tau^2 = 1/5: W_K is an exact rational.
        let one_fifth = Rat::new(1.into(), 5.into());
        let mut exact = Rat::from_integer(0.into());
        for (k, wk) in p.exponents(1.0).iter().enumerate() {
            for (j, num) in c.numerators(k).iter().step_by(2).enumerate() {
                exact += raw_ratio(num, c.denominator(k)) * one_fifth.pow((k + j) as i32);
            }
            let difference = (wk - &Float::from_rat(&exact, p.bits())).to_f64();
            assert!(difference.abs() < 1e-36, "K = {k}: {difference:e}");
        }
    }
}
