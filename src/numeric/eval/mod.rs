//! The asymptotic solution as numbers: `v(t) = exp(W(e t))` truncated after `V_2K`.
//!
//! **Accuracy.** Summing `sum_k e^2k V_2k(e t)` in floating point would add terms of both signs
//! from different orders and lose digits to cancellation. Instead the exponent is assembled
//! before any rounding: with `e^2` known as a rational (exactly, for the `paper` and `linear`
//! parameterisations, from the binary value of `n`), `W(e t) = sum_j d_j t^(2j)` with
//! `d_j = e^(2j) sum_k e^(2k) [tau^(2j)] V_2k` formed from the exact coefficients in fixed-point
//! arithmetic with more than a hundred guard bits, and each `d_j` is rounded to `f64` once. The
//! only floating-point work left is one Horner pass in `t^2` and one `exp`, both accurate to a
//! few ulps relative to `|W|`. Where `exp` underflows the result is exactly `0.0`. (For
//! `n = exp(e^2)`, `e^2 = ln n` is irrational; it is rounded once and the rest is the same.)

mod precise;
pub use precise::PreciseTruncations;

use serde::Serialize;

use super::EvalError;
use super::sum::terms::{ExactTerms, checked_e, exact_e_squared, term_coefficients};
use crate::bignum::fixed::{Fixed, gauss_legendre};
use crate::engine::param::Parameterization;
use crate::error::Result;

/// Gauss–Legendre points for `R(t) = int_t^{t+1} v`: `v` is entire and varies on the scale
/// `1/e >= 1`, so this many nodes reach double precision.
const QUADRATURE_NODES: usize = 24;

/// `d_j = sum_k e^(2(k+j)) [tau^(2j)] V_2k` in fixed point, each rounded to `f64` once.
///
/// The fixed-point precision covers the smallest power of `e^2` that occurs plus 128 guard
/// bits, so the partial sums (which may cancel to many digits) carry far more precision than
/// the result needs; exact rational arithmetic would give the same doubles at much greater
/// cost when `e^2` has a large denominator (as the binary value of `n` gives it).
fn assemble(c: &(impl ExactTerms + ?Sized), order: usize, n: f64) -> Vec<f64> {
    let (bits, rows) = term_coefficients(c, order, &exact_e_squared(c.param(), n));
    let terms = rows.iter().map(Vec::len).max().unwrap_or(0);
    let mut d = vec![Fixed::zero(bits); terms];
    for row in &rows {
        for (j, p) in row.iter().enumerate() {
            d[j] = &d[j] + p;
        }
    }
    d.iter().map(Fixed::to_f64).collect()
}

/// Which of the values at one time a [`Refusal`] is about.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Quantity {
    Velocity,
    Compression,
    Force,
}

impl Quantity {
    fn name(self) -> &'static str {
        match self {
            Quantity::Velocity => "v",
            Quantity::Compression => "the compression R",
            Quantity::Force => "the force R^n",
        }
    }
}

/// Why the value at one time cannot be stood behind.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
#[serde(tag = "reason", rename_all = "snake_case")]
pub enum Refusal {
    /// The truncation after `order` is past its best there
    /// ([`past_best`](super::sum::terms::past_best)); `best_order` is `K*`.
    PastBest { order: usize, best_order: usize },
    /// Beyond the largest double; `log10` of the value.
    Overflow { quantity: Quantity, log10: f64 },
    /// Below the smallest normal double (including an exact `0`); `log10` of the value.
    Underflow { quantity: Quantity, log10: f64 },
    /// The terms still fall at the last order given: the smallest lies beyond it.
    StillFalling { order: usize },
    /// Too few Padé approximants of the Borel transform are free of poles on the positive
    /// real axis; `(re, im)` is the pole nearest the axis, in the Borel plane `s = y/x`.
    PoleOnPath { re: f64, im: f64 },
    /// The summed exponent `W` is far above any value of the wave (whose `W` is at most about
    /// `1/2`, at the crest): the summation has failed there, whatever `exp W` would be.
    AboveCrest { w: f64 },
    /// The summation's own error estimate (relative) is at least 1: not one digit holds.
    NoDigits { estimate: f64 },
}

impl std::fmt::Display for Refusal {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        let magnitude = |log10: f64| {
            if log10.is_finite() {
                format!(" (about 1e{log10:.0})")
            } else {
                String::new()
            }
        };
        match *self {
            Refusal::PastBest { order, best_order } => write!(
                f,
                "truncated after V{} the series is past its best: its last term exceeds the \
                 one of order K* = {best_order} (use --order {best_order} or --sum optimal)",
                2 * order
            ),
            Refusal::Overflow { quantity, log10 } => write!(
                f,
                "{}{} overflows the double range",
                quantity.name(),
                magnitude(log10)
            ),
            Refusal::Underflow { quantity, log10 } => write!(
                f,
                "{}{} underflows the double range",
                quantity.name(),
                magnitude(log10)
            ),
            Refusal::PoleOnPath { re, im } => write!(
                f,
                "the Padé approximants of the Borel transform have poles on the integration \
                 path (nearest the positive axis at s = {re:.4}{im:+.2e}i): no Borel-Padé sum \
                 (try --sum optimal)"
            ),
            Refusal::AboveCrest { w } => write!(
                f,
                "the sum of the series gives W = {} there, far above the crest's 1/2: not a \
                 value of the wave (the summation fails this far out; try a smaller |t|)",
                crate::text::sig(w, 3)
            ),
            Refusal::NoDigits { estimate } => write!(
                f,
                "the sum's own error estimate is {} (relative): not one digit holds (give \
                 more orders, or a smaller |t|)",
                crate::text::sig(estimate, 2)
            ),
            Refusal::StillFalling { order } => write!(
                f,
                "the terms of the series still fall at the last order given, K = {order}: its \
                 smallest term lies beyond (give a higher --order)"
            ),
        }
    }
}

/// `value` if it is a normal double, otherwise why not (`log10` its magnitude, as far as
/// `ln_value` knows it).
pub fn checked(quantity: Quantity, value: f64, log10: f64) -> std::result::Result<f64, Refusal> {
    if value.is_finite() && value.abs() >= f64::MIN_POSITIVE {
        Ok(value)
    } else if value.is_infinite() || log10 > 0.0 {
        Err(Refusal::Overflow { quantity, log10 })
    } else {
        Err(Refusal::Underflow { quantity, log10 })
    }
}

/// The truncated asymptotic velocity for one `n`, optionally rescaled.
#[derive(Clone, Debug)]
pub struct Formula {
    pub n: f64,
    pub e: f64,
    pub param: Parameterization,
    /// The series includes `V_2K` for this `K`.
    pub order: usize,
    /// `d_j`: `W(e t) = sum_j d_j t^(2j)` at unit delay.
    pub exponent: Vec<f64>,
    /// The scaling symmetry: `alpha^((n+1)/(n-1)) v(alpha t)` has delay `1/alpha`.
    pub alpha: f64,
    nodes: Vec<(f64, f64)>,
}

impl Formula {
    /// The series truncated after `V_2K` (`K <= c.order()`) at exponent `n > 1`.
    pub fn new(c: &(impl ExactTerms + ?Sized), order: usize, n: f64) -> Result<Formula> {
        let e = checked_e(c, order, n)?;
        let exponent = assemble(c, order, n);
        if exponent.iter().any(|x| !x.is_finite()) {
            return Err(EvalError::ExponentOverflow { n, order }.into());
        }
        let nodes = gauss_legendre(QUADRATURE_NODES, 128)
            .iter()
            .map(|(x, w)| (x.to_f64(), w.to_f64()))
            .collect();
        Ok(Formula {
            n,
            e,
            param: c.param(),
            order,
            exponent,
            alpha: 1.0,
            nodes,
        })
    }

    /// The same wave with delay `delay` between balls instead of 1.
    pub fn with_delay(self, delay: f64) -> Result<Formula> {
        if !(delay.is_finite() && delay > 0.0) {
            return Err(EvalError::InvalidScale {
                what: "delay",
                value: delay,
            }
            .into());
        }
        self.scaled("delay", delay, 1.0 / delay)
    }

    /// The same wave scaled to the peak velocity `peak`.
    pub fn with_peak_velocity(self, peak: f64) -> Result<Formula> {
        if !(peak.is_finite() && peak > 0.0) {
            return Err(EvalError::InvalidScale {
                what: "peak velocity",
                value: peak,
            }
            .into());
        }
        let unit_peak = self.exponent[0].exp();
        let alpha = (peak / unit_peak).powf((self.n - 1.0) / (self.n + 1.0));
        self.scaled("peak velocity", peak, alpha)
    }

    /// `alpha`, refused where the amplitude `alpha^((n+1)/(n-1))` or the time scale leaves the
    /// double range: then no velocity at all could be represented.
    fn scaled(mut self, what: &'static str, value: f64, alpha: f64) -> Result<Formula> {
        let log10_factor = (self.n + 1.0) / (self.n - 1.0) * alpha.log10();
        if !(alpha.is_finite() && alpha > 0.0 && log10_factor.abs() < f64::MAX_10_EXP as f64) {
            return Err(EvalError::ScaleOutOfRange {
                what,
                value,
                log10_factor,
            }
            .into());
        }
        self.alpha = alpha;
        Ok(self)
    }

    /// `log10 v(t)`, also where `v` itself is beyond the double range.
    pub fn log10_velocity(&self, t: f64) -> f64 {
        ((self.n + 1.0) / (self.n - 1.0) * self.alpha.ln() + self.unit_exponent(self.alpha * t))
            / std::f64::consts::LN_10
    }

    /// `v(t)`, or why it is not a normal double.
    pub fn checked_velocity(&self, t: f64) -> std::result::Result<f64, Refusal> {
        checked(Quantity::Velocity, self.velocity(t), self.log10_velocity(t))
    }

    /// `(R(t), R(t)^n)`, or why either is not a normal double.
    pub fn checked_compression(&self, t: f64) -> std::result::Result<(f64, f64), Refusal> {
        let r = self.compression(t);
        let log10_r = r.log10();
        let r = checked(Quantity::Compression, r, log10_r)?;
        let force = checked(Quantity::Force, r.powf(self.n), self.n * log10_r)?;
        Ok((r, force))
    }

    /// `alpha^((n+1)/(n-1))`, the factor of the scaling symmetry on the velocity.
    pub fn amplitude(&self) -> f64 {
        self.alpha.powf((self.n + 1.0) / (self.n - 1.0))
    }

    /// `W(e t)` at unit delay.
    pub fn unit_exponent(&self, t: f64) -> f64 {
        let s = t * t;
        self.exponent.iter().rev().fold(0.0, |acc, d| acc * s + d)
    }

    /// `v(t)`; exactly `0.0` where it underflows, `+inf` only where a truncation with a
    /// positive leading coefficient has grown past the double range (see
    /// [`Formula::checked_velocity`]).
    pub fn velocity(&self, t: f64) -> f64 {
        self.amplitude() * self.unit_exponent(self.alpha * t).exp()
    }

    /// `R(t) = int_t^{t+1/alpha} v`, the compression of the contact ahead of the ball.
    pub fn compression(&self, t: f64) -> f64 {
        // Substituting s = alpha t': amplitude / alpha * int_{alpha t}^{alpha t + 1} v_unit.
        let start = self.alpha * t;
        let unit: f64 = self
            .nodes
            .iter()
            .map(|(x, w)| w * self.unit_exponent(start + x).exp())
            .sum();
        self.amplitude() / self.alpha * unit
    }

    /// `R(t)^n`, the contact force.
    pub fn force(&self, t: f64) -> f64 {
        self.compression(t).powf(self.n)
    }

    /// The largest `|t|` up to which the truncated exponent keeps decreasing, if it turns
    /// upward at all (a positive leading coefficient: the paper's warning about `V_6`).
    pub fn turning_point(&self) -> Option<f64> {
        let lead = *self.exponent.last()?;
        if lead <= 0.0 || self.exponent.len() < 2 {
            return None;
        }
        // W'(t) = sum_j 2j d_j t^(2j-1) changes sign where the exponent stops falling: scan out
        // from the crest and bisect the first sign change of W'(t)/t.
        let slope = |t: f64| -> f64 {
            let s = t * t;
            self.exponent
                .iter()
                .enumerate()
                .skip(1)
                .rev()
                .fold(0.0, |acc, (j, d)| acc * s + 2.0 * j as f64 * d)
        };
        let (mut lo, mut hi) = (0.0, 1e-3);
        while slope(hi) < 0.0 {
            lo = hi;
            hi *= 1.25;
            if hi > 1e12 {
                return None;
            }
        }
        for _ in 0..200 {
            let mid = 0.5 * (lo + hi);
            if slope(mid) < 0.0 { lo = mid } else { hi = mid }
        }
        Some(0.5 * (lo + hi) / self.alpha)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::engine::coefficients::{Request, compute};
    use crate::progress::Quiet;

    #[test]
    fn matches_the_paper_formula_at_three_halves() {
        let c = compute(&Request::new(Parameterization::Paper, 2), &Quiet).unwrap();
        let f = Formula::new(&c, 2, 1.5).unwrap();
        let e: f64 = 0.2f64.sqrt();
        assert!((f.e - e).abs() < 1e-15);
        for t in [0.0, 0.7, 1.9, 3.3] {
            let tau: f64 = e * t;
            let v2 = -1.0 / 20.0 + 12.0 / 5.0 * tau.powi(2) - 12.0 / 5.0 * tau.powi(4);
            let v4 = -211.0 / 2100.0 + 6.0 / 25.0 * tau.powi(2) + 48.0 / 175.0 * tau.powi(4)
                - 96.0 / 175.0 * tau.powi(6);
            let direct = (0.5 - 6.0 * tau * tau + e * e * v2 + e.powi(4) * v4).exp();
            assert!((f.velocity(t) - direct).abs() <= 1e-14 * direct, "t = {t}");
        }
        assert_eq!(f.velocity(60.0), 0.0);
    }

    #[test]
    fn compression_is_the_integral_of_velocity() {
        let c = compute(&Request::new(Parameterization::Paper, 3), &Quiet).unwrap();
        let f = Formula::new(&c, 3, 1.5).unwrap();
        // Composite Simpson with many panels as an independent reference.
        let t0 = -0.4;
        let m = 2000;
        let h = 1.0 / m as f64;
        let simpson: f64 = (0..=m)
            .map(|i| {
                let w = if i == 0 || i == m {
                    1.0
                } else if i % 2 == 1 {
                    4.0
                } else {
                    2.0
                };
                w * f.velocity(t0 + i as f64 * h)
            })
            .sum::<f64>()
            * h
            / 3.0;
        assert!((f.compression(t0) - simpson).abs() < 1e-12);
    }

    #[test]
    fn scaling_changes_delay_and_peak_consistently() {
        let c = compute(&Request::new(Parameterization::Paper, 2), &Quiet).unwrap();
        let unit = Formula::new(&c, 2, 1.5).unwrap();
        let slow = unit.clone().with_delay(2.0).unwrap();
        // Delay 2 at n = 3/2: v_2(t) = 2^-5 v(t/2).
        assert!((slow.velocity(1.4) - unit.velocity(0.7) / 32.0).abs() < 1e-16);
        let peaked = unit.clone().with_peak_velocity(0.9).unwrap();
        assert!((peaked.velocity(0.0) - 0.9).abs() < 1e-15);
        assert!(unit.clone().with_delay(-1.0).is_err());
    }

    #[test]
    fn a_positive_leading_coefficient_is_located() {
        let c = compute(&Request::new(Parameterization::Paper, 4), &Quiet).unwrap();
        assert!(Formula::new(&c, 2, 1.5).unwrap().turning_point().is_none());
        let after_v6 = Formula::new(&c, 3, 1.5).unwrap();
        let t = after_v6
            .turning_point()
            .expect("V6 has a positive leading coefficient");
        assert!(after_v6.velocity(t * 1.5) > after_v6.velocity(t));
        assert!(Formula::new(&c, 4, 1.5).unwrap().turning_point().is_none());
    }
}
