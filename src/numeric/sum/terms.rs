//! The terms of the series of `W` in `x = e^2` at fixed `tau = e t`:
//! `W = sum_k T_k(t)`, `T_k(t) = a_k(tau) x^k`, `a_0 = W_0`, `a_k = V_2k`.
//!
//! Each `T_k` is an even polynomial in `t`: `T_k(t) = sum_j p_kj t^(2j)` with
//! `p_kj = x^(k+j) [tau^(2j)] V_2k`. The `p_kj` are formed from the exact coefficients and the
//! exact `x` in fixed point (the same assembly as the truncated formula's exponent) and
//! rounded to `f64` once. A term is then evaluated by Horner's rule with a running bound on
//! its rounding error; where that bound is not small against the term (near a zero of
//! `V_2k(tau)`, where the polynomial cancels), the term is evaluated again in fixed point.

use crate::bignum::fixed::Fixed;
use crate::bignum::{Int, Rat};
use crate::engine::coefficients::Coefficients;
use crate::engine::param::Parameterization;
use crate::error::Result;
use crate::numeric::EvalError;

/// The rounding-error bound of a term may be at most this fraction of the term.
const TRUSTED_BOUND: f64 = 1e-6;

/// The exact series `W_0, V_2, ..., V_2K` of one parameterisation, as the numerics read it:
/// computed here ([`Coefficients`]) or read back from a file ([`crate::cache::Stored`]).
pub trait ExactTerms {
    fn param(&self) -> Parameterization;
    /// The highest `k` held.
    fn order(&self) -> usize;
    /// The numerators of `W_0` (`k = 0`) or `V_2k`, `tau^0` first, over
    /// [`ExactTerms::denominator`] (not necessarily in lowest terms: only their ratios are
    /// read, which spares a gcd per coefficient).
    ///
    /// # Panics
    /// If `k > self.order()`.
    fn numerators(&self, k: usize) -> &[Int];
    /// The positive common denominator of term `k`.
    fn denominator(&self, k: usize) -> &Int;
}

/// `numerator / denominator`, unreduced.
pub(crate) fn raw_ratio(numerator: &Int, denominator: &Int) -> Rat {
    Rat::new_raw(numerator.clone(), denominator.clone())
}

impl ExactTerms for Coefficients {
    fn param(&self) -> Parameterization {
        self.param
    }
    fn order(&self) -> usize {
        Coefficients::order(self)
    }
    fn numerators(&self, k: usize) -> &[Int] {
        self.term(k).numerators()
    }
    fn denominator(&self, k: usize) -> &Int {
        self.term(k).denominator()
    }
}

/// `e` at `n`, once `n` and the truncation `order` (at most what `c` holds) are checked: what
/// every evaluation of the terms through `order` needs first.
pub fn checked_e(c: &(impl ExactTerms + ?Sized), order: usize, n: f64) -> Result<f64> {
    let e = e_of(c.param(), n)?;
    if order > c.order() {
        return Err(EvalError::OrderNotComputed {
            order,
            computed: c.order(),
        }
        .into());
    }
    Ok(e)
}

/// `x = e^2` exactly where the parameterisation allows it: `(n-1)/(n+1)` and `n-1` from the
/// binary value of `n`; for `n = exp(e^2)` the square of the rounded `e = sqrt(ln n)`.
///
/// # Panics
/// If `n` is not finite (callers check `n > 1` first).
pub fn exact_e_squared(param: Parameterization, n: f64) -> Rat {
    let exact_n = Rat::from_float(n).expect("finite n");
    let one = Rat::from_integer(1.into());
    match param {
        Parameterization::Paper => (&exact_n - &one) / (&exact_n + &one),
        Parameterization::Linear => exact_n - one,
        Parameterization::Exp => {
            let e = n.ln().sqrt();
            Rat::from_float(e * e).expect("finite ln n")
        }
    }
}

/// `e` for `n`, refusing `n` outside `(1, inf)` with a typed error.
pub fn e_of(param: Parameterization, n: f64) -> std::result::Result<f64, EvalError> {
    if !(n.is_finite() && n > 1.0) {
        return Err(EvalError::InvalidExponent { n });
    }
    param
        .e_of_n(n)
        .map_err(|_| EvalError::InvalidExponent { n })
}

/// `p_kj = x^(k+j) [tau^(2j)] V_2k` for `k = 0..=order`, in fixed point with enough bits
/// that their sums over `k` keep every digit a double can hold.
pub(crate) fn term_coefficients(
    c: &(impl ExactTerms + ?Sized),
    order: usize,
    x: &Rat,
) -> (u32, Vec<Vec<Fixed>>) {
    let top_power = (0..=order)
        .map(|k| k + c.numerators(k).len() / 2)
        .max()
        .unwrap_or(0);
    let x_bits = (x.denom().bits() as f64 - x.numer().bits() as f64 + 1.0).max(1.0);
    let bits = 128 + (x_bits * top_power as f64) as u32 + 64;
    let xf = Fixed::from_rat(x, bits);
    let mut powers = vec![Fixed::from_int(1, bits)];
    for m in 1..=top_power {
        powers.push(&powers[m - 1] * &xf);
    }
    let rows = (0..=order)
        .map(|k| {
            let den = c.denominator(k);
            c.numerators(k)
                .iter()
                .step_by(2)
                .enumerate()
                .map(|(j, num)| &Fixed::from_rat(&raw_ratio(num, den), bits) * &powers[k + j])
                .collect()
        })
        .collect();
    (bits, rows)
}

/// A term in `f64` with its rounding-error bound.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Rough {
    pub value: f64,
    pub error: f64,
    /// Whether `value` is the term's value (the error is small against it).
    pub trusted: bool,
}

/// The terms `T_0 .. T_K` at one `n`.
#[derive(Clone, Debug)]
pub struct Terms {
    pub n: f64,
    pub e: f64,
    /// `p_kj` rounded to `f64`.
    rounded: Vec<Vec<f64>>,
    /// `p_kj` in fixed point, for the terms whose rounded evaluation cannot be trusted.
    exact: Vec<Vec<Fixed>>,
    bits: u32,
}

impl Terms {
    /// `T_0 .. T_order` at exponent `n > 1`.
    pub fn new(c: &(impl ExactTerms + ?Sized), order: usize, n: f64) -> Result<Terms> {
        let e = checked_e(c, order, n)?;
        let (bits, exact) = term_coefficients(c, order, &exact_e_squared(c.param(), n));
        let rounded: Vec<Vec<f64>> = exact
            .iter()
            .map(|row| row.iter().map(Fixed::to_f64).collect())
            .collect();
        if rounded.iter().flatten().any(|p| !p.is_finite()) {
            return Err(EvalError::ExponentOverflow { n, order }.into());
        }
        Ok(Terms {
            n,
            e,
            rounded,
            exact,
            bits,
        })
    }

    /// The highest order `K`.
    pub fn order(&self) -> usize {
        self.rounded.len() - 1
    }

    /// `T_k(t)`.
    ///
    /// # Panics
    /// If `k > self.order()`.
    pub fn term(&self, k: usize, t: f64) -> f64 {
        let r = self.rough(k, t);
        if r.trusted {
            r.value
        } else {
            self.fixed_term(k, t)
        }
    }

    /// `T_k(t)` by Horner's rule in `f64`, with a bound on its rounding error; where the
    /// bound is not small against the value, [`Terms::term`] evaluates it again in fixed
    /// point (the same value as [`Terms::term`] where `trusted`).
    ///
    /// # Panics
    /// If `k > self.order()`.
    pub fn rough(&self, k: usize, t: f64) -> Rough {
        let s = t * t;
        let (mut value, mut bound) = (0.0f64, 0.0f64);
        for p in self.rounded[k].iter().rev() {
            value = value * s + p;
            bound = bound * s + p.abs();
        }
        let degree = self.rounded[k].len() as f64;
        // Horner's rounding (2 per step), the rounded p_kj and t^2 (j ulps for s^j).
        let error = (4.0 * degree + 2.0) * f64::EPSILON * bound;
        Rough {
            value,
            error,
            trusted: error <= TRUSTED_BOUND * value.abs() || !error.is_finite(),
        }
    }

    pub(crate) fn fixed_term(&self, k: usize, t: f64) -> f64 {
        let bits = self.bits;
        let tf = Fixed::from_f64(t, bits);
        let s = &tf * &tf;
        self.exact[k]
            .iter()
            .rev()
            .fold(Fixed::zero(bits), |acc, p| &(&acc * &s) + p)
            .to_f64()
    }

    /// `T_0(t) .. T_K(t)`.
    pub fn at(&self, t: f64) -> Vec<f64> {
        (0..=self.order()).map(|k| self.term(k, t)).collect()
    }
}

/// The rule for a truncation of a divergent series: the truncation after `K` is past its
/// best where its last term is larger than an earlier correction,
/// `|T_K| > min over 0 < k < K of |T_k|`. Returns the `k` of that minimum, the best order
/// there, or `None` where the truncation is not past its best.
///
/// # Panics
/// If `terms` has fewer than `order + 1` entries.
pub fn past_best(terms: &[f64], order: usize) -> Option<usize> {
    let (best, smallest) = (1..order)
        .map(|k| (k, terms[k].abs()))
        .min_by(|a, b| a.1.total_cmp(&b.1))?;
    (terms[order].abs() > smallest || !terms[order].is_finite()).then_some(best)
}

/// The smallest correction `|T_k|`, `1 <= k <= K`: `(k, |T_k|)`.
pub fn smallest_term(terms: &[f64]) -> Option<(usize, f64)> {
    terms
        .iter()
        .enumerate()
        .skip(1)
        .map(|(k, t)| (k, t.abs()))
        .filter(|(_, t)| t.is_finite())
        .min_by(|a, b| a.1.total_cmp(&b.1))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::engine::coefficients::{Request, compute};
    use crate::progress::Quiet;

    #[test]
    fn terms_sum_to_the_truncated_exponent() {
        let c = compute(&Request::new(Parameterization::Paper, 6), &Quiet).unwrap();
        let terms = Terms::new(&c, 6, 1.5).unwrap();
        let f = crate::numeric::eval::Formula::new(&c, 6, 1.5).unwrap();
        for t in [0.0, 0.8, 2.5, 7.0] {
            let sum: f64 = terms.at(t).iter().sum();
            let w = f.unit_exponent(t);
            assert!((sum - w).abs() <= 1e-14 * w.abs().max(1.0), "t = {t}");
        }
        // T_1 = x V2(e t) at n = 3/2, x = 1/5: V2 = -1/20 + 12/5 tau^2 - 12/5 tau^4.
        let tau2: f64 = 0.2 * 0.49;
        let v2 = -0.05 + 2.4 * tau2 - 2.4 * tau2 * tau2;
        assert!((terms.term(1, 0.7) - 0.2 * v2).abs() < 1e-16);
    }

    #[test]
    fn a_cancelling_term_is_evaluated_in_fixed_point() {
        let c = compute(&Request::new(Parameterization::Paper, 2), &Quiet).unwrap();
        let terms = Terms::new(&c, 2, 1.5).unwrap();
        // V2 vanishes where 12/5 tau^2 - 12/5 tau^4 = 1/20: tau^2 = (1 - sqrt(1 - 1/12))/2.
        let tau2 = (1.0 - (1.0 - 1.0 / 12.0f64).sqrt()) / 2.0;
        let t = (tau2 / 0.2).sqrt();
        let value = terms.term(1, t);
        let direct = terms.fixed_term(1, t);
        assert_eq!(value, direct);
        assert!(value.abs() < 1e-15);
    }

    #[test]
    fn the_rule_names_the_smallest_earlier_term() {
        assert_eq!(past_best(&[1.0, 0.1, 0.01, 0.001], 3), None);
        assert_eq!(past_best(&[1.0, 0.1, 0.01, 0.02], 3), Some(2));
        assert_eq!(past_best(&[1.0, 0.1, 0.01, 0.05, 0.03], 4), Some(2));
        assert_eq!(past_best(&[1.0, 5.0], 1), None);
        assert_eq!(smallest_term(&[1.0, 0.1, -0.01, 0.05]), Some((2, 0.01)));
    }
}
