//! Fixed-point multiprecision reals, just enough for extended-precision residual checks.
//!
//! A [`Fixed`] is `m / 2^bits` with a big integer `m`; all values in one computation share
//! `bits`. Absolute precision `2^-bits` is what the checks need: the quantities are `O(1)`
//! and the residuals being measured are far above `2^-bits`.

use std::ops::{Add, Mul, Neg, Sub};

use crate::bignum::float::Float;
use crate::bignum::{Int, Rat, Signed, ToPrimitive, Zero};

#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Fixed {
    m: Int,
    bits: u32,
}

impl Fixed {
    pub fn zero(bits: u32) -> Fixed {
        Fixed {
            m: Int::zero(),
            bits,
        }
    }

    pub fn from_rat(x: &Rat, bits: u32) -> Fixed {
        Fixed {
            m: (x.numer() << bits) / x.denom(),
            bits,
        }
    }

    pub fn from_f64(x: f64, bits: u32) -> Fixed {
        let r = Rat::from_float(x).expect("finite");
        Fixed::from_rat(&r, bits)
    }

    pub fn from_int(k: i64, bits: u32) -> Fixed {
        Fixed {
            m: Int::from(k) << bits,
            bits,
        }
    }

    pub fn to_f64(&self) -> f64 {
        // Keep 64 significant bits before converting so tiny values are not flushed.
        let shift = self.m.bits().saturating_sub(64);
        let top = (&self.m >> shift).to_f64().unwrap_or(0.0);
        top * 2f64.powi(shift as i32 - self.bits as i32)
    }

    /// The value rounded to a [`Float`] of `precision` bits.
    pub fn to_float(&self, precision: usize) -> Float {
        Float::from_int(&self.m, precision).mul_pow2(-(self.bits as i32))
    }

    pub fn abs(&self) -> Fixed {
        Fixed {
            m: self.m.abs(),
            bits: self.bits,
        }
    }

    pub fn is_negative(&self) -> bool {
        self.m.is_negative()
    }

    pub fn div(&self, other: &Fixed) -> Fixed {
        Fixed {
            m: (&self.m << self.bits) / &other.m,
            bits: self.bits,
        }
    }

    pub fn div_int(&self, k: i64) -> Fixed {
        Fixed {
            m: &self.m / Int::from(k),
            bits: self.bits,
        }
    }

    fn ulp_scale(&self, x: i64) -> Fixed {
        Fixed::from_int(x, self.bits)
    }

    /// `exp(x)` by halving the argument until it is below `2^-16`, summing the Taylor series,
    /// and squaring back.
    pub fn exp(&self) -> Fixed {
        let bits = self.bits;
        let mag = self.m.bits() as i64 - bits as i64;
        let halvings = (mag + 16).max(0) as u32 + 4;
        let r = Fixed {
            m: &self.m >> halvings,
            bits,
        };
        let mut term = Fixed::from_int(1, bits);
        let mut sum = term.clone();
        for k in 1.. {
            term = (&term * &r).div_int(k);
            if term.m.is_zero() {
                break;
            }
            sum = &sum + &term;
        }
        for _ in 0..halvings {
            sum = &sum * &sum;
        }
        sum
    }

    /// `ln(x)` for `x > 0`, by Halley's iteration on `exp(y) = x` from the `f64` logarithm.
    pub fn ln(&self) -> Fixed {
        let mut y = Fixed::from_f64(self.to_f64().ln(), self.bits);
        let two = self.ulp_scale(2);
        // Each step triples the number of correct bits, starting from ~50.
        let mut good = 50u32;
        while good < self.bits + 16 {
            let ey = y.exp();
            y = &y + &(&two * &(self - &ey)).div(&(self + &ey));
            good *= 3;
        }
        y
    }

    /// `x^p = exp(p ln x)` for `x > 0`.
    pub fn pow(&self, p: &Fixed) -> Fixed {
        (p * &self.ln()).exp()
    }
}

impl Add for &Fixed {
    type Output = Fixed;
    fn add(self, o: &Fixed) -> Fixed {
        Fixed {
            m: &self.m + &o.m,
            bits: self.bits,
        }
    }
}

impl Sub for &Fixed {
    type Output = Fixed;
    fn sub(self, o: &Fixed) -> Fixed {
        Fixed {
            m: &self.m - &o.m,
            bits: self.bits,
        }
    }
}

impl Mul for &Fixed {
    type Output = Fixed;
    fn mul(self, o: &Fixed) -> Fixed {
        Fixed {
            m: (&self.m * &o.m) >> self.bits,
            bits: self.bits,
        }
    }
}

impl Neg for &Fixed {
    type Output = Fixed;
    fn neg(self) -> Fixed {
        Fixed {
            m: -&self.m,
            bits: self.bits,
        }
    }
}

/// Gauss–Legendre nodes and weights on `[0, 1]` with `m` points, to `bits` of precision:
/// Newton's method on the Legendre polynomial from the classical `f64` starting values.
pub fn gauss_legendre(m: usize, bits: u32) -> Vec<(Fixed, Fixed)> {
    let one = Fixed::from_int(1, bits);
    let legendre = |x: &Fixed| -> (Fixed, Fixed) {
        // (P_m(x), P_{m-1}(x)) by the three-term recurrence.
        let (mut p0, mut p1) = (one.clone(), x.clone());
        for k in 1..m {
            let k = k as i64;
            let p2 = (&(&Fixed::from_int(2 * k + 1, bits) * &(x * &p1))
                - &(&Fixed::from_int(k, bits) * &p0))
                .div_int(k + 1);
            p0 = p1;
            p1 = p2;
        }
        (p1, p0)
    };
    let derivative = |x: &Fixed, pm: &Fixed, pm1: &Fixed| -> Fixed {
        // P_m'(x) = m (x P_m - P_{m-1}) / (x^2 - 1)
        (&Fixed::from_int(m as i64, bits) * &(&(x * pm) - pm1)).div(&(&(x * x) - &one))
    };
    let mut out = Vec::with_capacity(m);
    for i in 0..m {
        let guess = (std::f64::consts::PI * (i as f64 + 0.75) / (m as f64 + 0.5)).cos();
        let mut x = Fixed::from_f64(guess, bits);
        let mut good = 10u32;
        while good < 2 * bits {
            let (pm, pm1) = legendre(&x);
            x = &x - &pm.div(&derivative(&x, &pm, &pm1));
            good *= 2;
        }
        let (pm, pm1) = legendre(&x);
        let d = derivative(&x, &pm, &pm1);
        let w = Fixed::from_int(2, bits).div(&(&(&one - &(&x * &x)) * &(&d * &d)));
        // Map [-1, 1] to [0, 1].
        let node = (&x + &one).div_int(2);
        out.push((node, w.div_int(2)));
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    const BITS: u32 = 256;

    fn close(a: &Fixed, b: &Fixed, tol_bits: u32) -> bool {
        (a - b).abs().m.bits() < u64::from(BITS - tol_bits)
    }

    #[test]
    fn exp_and_ln_are_inverse_and_match_f64() {
        for x in [-30.5, -1.0, 0.0, 0.3, 2.25] {
            let fx = Fixed::from_f64(x, BITS);
            let e = fx.exp();
            assert!((e.to_f64() - x.exp()).abs() <= 1e-15 * x.exp(), "{x}");
            if x > -20.0 {
                assert!(close(&e.ln(), &fx, 16), "{x}");
            }
        }
    }

    #[test]
    fn gauss_legendre_integrates_polynomials_exactly() {
        let rule = gauss_legendre(8, BITS);
        // int_0^1 s^k ds = 1/(k+1) for k <= 15
        for k in [0u32, 3, 15] {
            let mut sum = Fixed::zero(BITS);
            for (x, w) in &rule {
                let mut p = Fixed::from_int(1, BITS);
                for _ in 0..k {
                    p = &p * x;
                }
                sum = &sum + &(&p * w);
            }
            assert!(
                close(&sum, &Fixed::from_int(1, BITS).div_int(k as i64 + 1), 16),
                "k = {k}"
            );
        }
    }
}
