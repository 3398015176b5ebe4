//! Borel–Padé summation of the series of `W` in `x = e^2` at fixed `tau`.
//!
//! With `T_k = a_k(tau) x^k` the terms of the series, the Borel transform in the scaled
//! variable `s = y/x` is `B(s) = sum_k T_k s^k / k!`, and `W = int_0^inf e^(-s) B(s) ds`
//! term by term. `B` has a finite radius of convergence (its nearest singularities are a
//! complex pair, off the real axis), so it is continued by near-diagonal Padé approximants
//! and the Laplace integral is taken along the positive real axis. Several neighbouring
//! approximants are summed: the result is their median; the error estimate is the largest
//! distance of the others from it plus the largest ambiguity of a real pole on the path
//! (such poles are integrated as principal values).
//! See `derivations/summation.md`.

use num_complex::Complex64;
use serde::Serialize;

use super::laplace::{END, RealPole, integral};
use super::mp::{self, Mp};
use super::pade::{Pade, approximants, horner};
use super::roots::roots;
use super::terms::{ExactTerms, checked_e, exact_e_squared, raw_ratio};
use crate::bignum::Int;
use crate::error::Result;
use crate::numeric::eval::Refusal;

/// Fewer orders than this leave too short a Padé table to compare neighbours.
pub const FEWEST_ORDERS: usize = 16;
/// At least this many approximants free of poles on the path must agree.
const FEWEST_ACCEPTED: usize = 3;

/// The terms `T_k(t)` in [`Mp`] precision: `p_kj = x^(k+j) [tau^(2j)] V_2k` from the exact
/// coefficients, so that `T_k(t) = sum_j p_kj t^(2j)`.
#[derive(Clone, Debug)]
pub struct Series {
    p: Vec<Vec<Mp>>,
    /// `1/k!`.
    inverse_factorials: Vec<Mp>,
}

impl Series {
    /// The terms through `order` at exponent `n`.
    pub fn new(c: &(impl ExactTerms + ?Sized), order: usize, n: f64) -> Result<Series> {
        checked_e(c, order, n)?;
        let x = mp::from_rat(&exact_e_squared(c.param(), n));
        let mut powers = vec![mp::from_f64(1.0)];
        let p = (0..=order)
            .map(|k| {
                let den = c.denominator(k);
                let coeffs: Vec<Mp> = c
                    .numerators(k)
                    .iter()
                    .step_by(2)
                    .map(|num| mp::from_rat(&raw_ratio(num, den)))
                    .collect();
                while powers.len() < k + coeffs.len() {
                    let next = &powers[powers.len() - 1] * &x;
                    powers.push(next);
                }
                coeffs
                    .iter()
                    .enumerate()
                    .map(|(j, a)| a * &powers[k + j])
                    .collect()
            })
            .collect();
        let mut factorial = Int::from(1);
        let inverse_factorials = (0..=order)
            .map(|k| {
                if k > 0 {
                    factorial *= k;
                }
                &mp::from_f64(1.0) / &mp::from_int(&factorial)
            })
            .collect();
        Ok(Series {
            p,
            inverse_factorials,
        })
    }

    pub fn order(&self) -> usize {
        self.p.len() - 1
    }

    /// The Borel coefficients `T_k(t) / k!`.
    pub fn borel(&self, t: f64) -> Vec<Mp> {
        let tm = mp::from_f64(t);
        let s = &tm * &tm;
        self.p
            .iter()
            .zip(&self.inverse_factorials)
            .map(|(row, f)| &horner(row, &s) * f)
            .collect()
    }
}

/// One approximant tried.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Candidate {
    pub pade: [usize; 2],
    /// Its Laplace integral, or `None` if it has a pole on the path (or none could be made).
    pub w: Option<f64>,
    /// `pi |residue| e^(-p)` summed over its real poles `p` on the path: half the difference
    /// between passing them above and below (the value is their principal value).
    pub ambiguity: f64,
    /// Its poles in the Borel plane `s = y/x`, nearest first.
    pub poles: Vec<(f64, f64)>,
}

/// The Borel–Padé sum at one time.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Summed {
    pub w: f64,
    /// The largest distance of the other approximants' values from `w`, plus the ambiguity
    /// of real poles on the path.
    pub error_estimate: f64,
    /// The approximant whose value is `w`.
    pub pade: [usize; 2],
    pub candidates: Vec<Candidate>,
}

/// The near-diagonal `[L/M]` tried: `L + M = K, K-1, K-2` and `M = (L+M)/2 - 1 .. +1`.
fn orders(order: usize) -> Vec<[usize; 2]> {
    let mut out = Vec::new();
    for total in (order.saturating_sub(2)..=order).rev() {
        let centre = total / 2;
        for m in [centre, centre + 1, centre.saturating_sub(1)] {
            if m <= total && !out.contains(&[total - m, m]) {
                out.push([total - m, m]);
            }
        }
    }
    out
}

/// The poles of `r` (the roots of its denominator), nearest the origin first.
pub fn poles(r: &Pade) -> Option<Vec<Complex64>> {
    let q: Vec<f64> = r.q.iter().map(|x| x.to_f64()).collect();
    let mut z = roots(&q)?;
    z.sort_by(|a, b| a.norm().total_cmp(&b.norm()));
    Some(z)
}

/// `Q'` of `r`'s denominator.
fn derivative(q: &[Mp]) -> Vec<Mp> {
    q.iter()
        .enumerate()
        .skip(1)
        .map(|(j, c)| c * &mp::from_f64(j as f64))
        .collect()
}

/// A real pole near `p` polished by Newton's method in [`Mp`] precision (the double-precision
/// root is far too coarse for its residue), and its residue `P(p)/Q'(p)`.
pub fn real_pole(r: &Pade, p: f64) -> RealPole {
    let dq = derivative(&r.q);
    let mut s = mp::from_f64(p);
    for _ in 0..6 {
        let step = &horner(&r.q, &s) / &horner(&dq, &s);
        s = &s - &step;
    }
    RealPole {
        residue: &horner(&r.p, &s) / &horner(&dq, &s),
        pole: s,
    }
}

/// The poles on the positive real axis inside the path (integrated as principal values),
/// and the others (steered around).
fn split_poles(r: &Pade, poles: &[Complex64]) -> (Vec<RealPole>, Vec<Complex64>) {
    let mut real = Vec::new();
    let mut other = Vec::new();
    for &z in poles {
        if z.re > 0.0 && z.re < END && z.im.abs() <= 1e-10 * z.norm() {
            real.push(real_pole(r, z.re));
        } else {
            other.push(z);
        }
    }
    (real, other)
}

fn candidate(r: Option<Pade>, [l, m]: [usize; 2]) -> Candidate {
    let Some(r) = r else {
        return Candidate {
            pade: [l, m],
            w: None,
            ambiguity: 0.0,
            poles: Vec::new(),
        };
    };
    let p = poles(&r);
    let (w, ambiguity) = match &p {
        Some(p) => {
            let (real, other) = split_poles(&r, p);
            // A pole on the path makes the sum ambiguous by the residue's contribution.
            let ambiguity: f64 = real
                .iter()
                .map(|q| std::f64::consts::PI * q.residue.to_f64().abs() * (-q.pole.to_f64()).exp())
                .sum();
            (integral(&r, &other, &real), ambiguity)
        }
        None => (None, 0.0),
    };
    Candidate {
        pade: [l, m],
        w,
        ambiguity,
        poles: p.unwrap_or_default().iter().map(|z| (z.re, z.im)).collect(),
    }
}

/// Every candidate approximant of the Borel transform at `t`, summed.
pub fn candidates(series: &Series, t: f64) -> Vec<Candidate> {
    let b = series.borel(t);
    let orders = orders(series.order());
    approximants(&b, &orders)
        .into_iter()
        .zip(orders)
        .map(|(r, lm)| candidate(r, lm))
        .collect()
}

/// The Borel–Padé sum of `W` at unit-delay time `t`.
pub fn sum(series: &Series, t: f64) -> std::result::Result<Summed, Refusal> {
    let candidates = candidates(series, t);
    let mut accepted: Vec<(f64, [usize; 2], f64)> = candidates
        .iter()
        .filter_map(|c| c.w.map(|w| (w, c.pade, c.ambiguity)))
        .collect();
    if accepted.len() < FEWEST_ACCEPTED {
        let nearest = candidates
            .iter()
            .flat_map(|c| c.poles.iter())
            .filter(|p| p.0 > 0.0)
            .min_by(|a, b| a.1.abs().total_cmp(&b.1.abs()))
            .copied()
            .unwrap_or((f64::NAN, f64::NAN));
        return Err(Refusal::PoleOnPath {
            re: nearest.0,
            im: nearest.1,
        });
    }
    accepted.sort_by(|a, b| a.0.total_cmp(&b.0));
    let (w, pade, _) = accepted[(accepted.len() - 1) / 2];
    // The approximants place the real poles differently: the largest of their ambiguities.
    let ambiguity = accepted.iter().map(|a| a.2).fold(0.0, f64::max);
    // The farthest of the others, not a typical one: the approximants share much of their
    // error, so the median distance fell below the true error at 39 of 100 times in 0..3 at
    // n = 3/2, the largest at 22 (derivations/summation.md).
    let spread = accepted
        .iter()
        .filter(|a| a.1 != pade)
        .map(|a| (a.0 - w).abs())
        .fold(0.0, f64::max);
    let error_estimate = (spread + ambiguity).max(f64::EPSILON * w.abs());
    Ok(Summed {
        w,
        error_estimate,
        pade,
        candidates,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn near_diagonal_orders_are_distinct() {
        let o = orders(86);
        assert_eq!(o.len(), 9);
        assert_eq!(o[0], [43, 43]);
        assert!(
            o.iter()
                .all(|[l, m]| l + m <= 86 && l + m >= 84 && l.abs_diff(*m) <= 3)
        );
    }
}
