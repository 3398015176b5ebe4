//! The fixed point `r = Lambda * r^n` in multiprecision, by Newton steps whose Jacobian is
//! taken in double precision (iterative refinement).
//!
//! The residual `F(r) = r - Lambda * r^n` is evaluated in the working precision; the
//! correction solves `J d = -F` with the double-precision Jacobian
//! `J = I - Lambda diag(n r^(n-1))` at the current iterate (dense, factored by LU: the
//! half grid has a few hundred nodes). Each step
//! multiplies the error by about `|I - J_f64^-1 J|`, round-off in `J_f64` times its condition
//! (below 100 for `n >= 1.02`: the amplitude mode has eigenvalue `1 - n`, the even
//! oscillator modes about `2 k e^2`), so each step gains about 13 digits; the condition grows
//! like `1/(n - 1)`, and at `n = 1.01` a step may gain only a few. On the even
//! functions `J` is invertible: the only neutral direction, the translation `r'`, is odd.

use super::cosine::Cosine;
use crate::bignum::float::Float;
use crate::error::Result;
use crate::numeric::wave::Grid;
use crate::numeric::wave::WaveError;
use crate::numeric::wave::spectral::Spectral;

/// More steps than 1000 digits need.
const MAX_STEPS: usize = 90;

pub(super) struct Refined {
    /// The centred compression on the half grid.
    pub(super) r: Vec<Float>,
    /// `max |r - Lambda * r^n| / max r` after the last step.
    pub(super) residual: f64,
    pub(super) steps: usize,
}

/// `Lambda * max(r, 0)^n` on the half grid, and `max(r, 0)^n` itself.
pub(super) fn hat_of_power(cosine: &Cosine, r: &[Float], n: &Float) -> (Vec<Float>, Vec<Float>) {
    let force: Vec<Float> = r
        .iter()
        .map(|x| {
            if x.is_negative() || x.is_zero() {
                Float::zero(cosine.bits)
            } else {
                x.powf(n)
            }
        })
        .collect();
    let a = cosine.coefficients(&force);
    let scaled: Vec<Float> = a
        .iter()
        .zip(&cosine.hat_symbol)
        .map(|(a, s)| a * s)
        .collect();
    (cosine.synthesize(&scaled), force)
}

/// Refines `guess` (the double-precision wave on `grid`, half grid) until the residual is
/// at or below `target` or stops falling; fails if it ends above `target`.
pub(super) fn refine(
    grid: &Grid,
    cosine: &Cosine,
    n_big: &Float,
    guess: &[f64],
    target: f64,
) -> Result<Refined> {
    let n = n_big.to_f64();
    let bits = cosine.bits;
    let mut r: Vec<Float> = guess.iter().map(|&x| Float::from_f64(x, bits)).collect();
    let mut best = f64::INFINITY;
    let mut steps = 0;
    loop {
        let (image, _) = hat_of_power(cosine, &r, n_big);
        let defect: Vec<Float> = r.iter().zip(&image).map(|(x, y)| x - y).collect();
        let peak = r[0].to_f64();
        let residual = defect.iter().map(|d| d.to_f64().abs()).fold(0.0, f64::max) / peak;
        if !residual.is_finite() {
            return Err(WaveError::BadValue {
                what: "the multiprecision residual",
                t: 0.0,
                value: residual,
            }
            .into());
        }
        // Stop at the target, or once a step no longer gains a factor of 2 (the round-off
        // floor of the working precision). Near n = 1 a step gains only a few digits.
        let stalled = residual > 0.5 * best;
        best = best.min(residual);
        if residual <= target || stalled || steps == MAX_STEPS {
            if best > target {
                return Err(WaveError::NotConverged {
                    method: "multiprecision Newton iteration",
                    n,
                    reached: best,
                    tolerance: target,
                    iterations: steps,
                }
                .into());
            }
            return Ok(Refined { r, residual, steps });
        }
        // The Jacobian from the current iterate: near n = 1, r^(n-1) is far from 0 even
        // where r is tiny, so the double-precision guess, whose far tails are round-off of
        // either sign, would give it wrong there and the steps would stall.
        let current: Vec<f64> = r.iter().map(Float::to_f64).collect();
        let jacobian = Lu::jacobian(grid, n, &current)?;
        let mut rhs: Vec<f64> = defect.iter().map(|d| -d.to_f64()).collect();
        jacobian.solve(&mut rhs);
        for (x, d) in r.iter_mut().zip(&rhs) {
            *x = &*x + &Float::from_f64(*d, bits);
        }
        steps += 1;
    }
}

/// A dense LU factorisation with partial pivoting.
struct Lu {
    size: usize,
    /// Row-major `L` (unit diagonal, below) and `U` (on and above).
    a: Vec<f64>,
    pivot: Vec<usize>,
}

impl Lu {
    /// `J = I - Lambda diag(n r^(n-1))` on the half grid, from the double-precision `r`.
    fn jacobian(grid: &Grid, n: f64, r: &[f64]) -> Result<Lu> {
        let size = r.len();
        let mut spectral = Spectral::new(grid);
        let mut a = vec![0.0; size * size];
        let mut unit = vec![0.0; size];
        let mut column = vec![0.0; size];
        for j in 0..size {
            unit[j] = 1.0;
            // Lambda applied to the even unit vector at node j (the power 1 leaves it alone).
            spectral.hat_of_power(&unit, 1.0, &mut column);
            unit[j] = 0.0;
            let weight = n * r[j].max(0.0).powf(n - 1.0);
            for i in 0..size {
                a[i * size + j] = -column[i] * weight;
            }
            a[j * size + j] += 1.0;
        }
        Lu::factor(n, size, a)
    }

    fn factor(n: f64, size: usize, mut a: Vec<f64>) -> Result<Lu> {
        let mut pivot = vec![0; size];
        for k in 0..size {
            let p = (k..size)
                .max_by(|&i, &j| a[i * size + k].abs().total_cmp(&a[j * size + k].abs()))
                .unwrap_or(k);
            if a[p * size + k] == 0.0 {
                return Err(WaveError::SingularJacobian { n }.into());
            }
            pivot[k] = p;
            if p != k {
                for c in 0..size {
                    a.swap(k * size + c, p * size + c);
                }
            }
            let diagonal = a[k * size + k];
            for i in k + 1..size {
                let factor = a[i * size + k] / diagonal;
                a[i * size + k] = factor;
                if factor != 0.0 {
                    let (upper, lower) = a.split_at_mut(i * size);
                    let row_k = &upper[k * size + k + 1..k * size + size];
                    for (x, &y) in lower[k + 1..size].iter_mut().zip(row_k) {
                        *x -= factor * y;
                    }
                }
            }
        }
        Ok(Lu { size, a, pivot })
    }

    /// Overwrites `b` with `J^-1 b`.
    fn solve(&self, b: &mut [f64]) {
        let size = self.size;
        for k in 0..size {
            b.swap(k, self.pivot[k]);
        }
        for i in 0..size {
            let row = &self.a[i * size..i * size + i];
            let sum: f64 = row.iter().zip(&b[..i]).map(|(x, y)| x * y).sum();
            b[i] -= sum;
        }
        for i in (0..size).rev() {
            let row = &self.a[i * size + i + 1..(i + 1) * size];
            let sum: f64 = row.iter().zip(&b[i + 1..]).map(|(x, y)| x * y).sum();
            b[i] = (b[i] - sum) / self.a[i * size + i];
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn lu_solves_a_small_system() {
        // [[0, 2], [1, 1]] x = [4, 3]: x = [1, 2], with a pivot swap.
        let lu = Lu::factor(1.5, 2, vec![0.0, 2.0, 1.0, 1.0]).unwrap();
        let mut b = vec![4.0, 3.0];
        lu.solve(&mut b);
        assert!(
            (b[0] - 1.0).abs() < 1e-15 && (b[1] - 2.0).abs() < 1e-15,
            "{b:?}"
        );
        assert!(Lu::factor(1.5, 2, vec![1.0, 1.0, 1.0, 1.0]).is_err());
    }
}
