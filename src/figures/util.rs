//! Small helpers shared by the figure builders: sampling grids, number formatting for
//! captions, magnitudes of exact rationals, and splitting curves where they cannot be drawn.

use crate::exact::{Int, Rat, Signed, ToPrimitive, Zero};

/// `count` equally spaced points from `a` to `b` inclusive (`count >= 2`).
pub(super) fn linspace(a: f64, b: f64, count: usize) -> Vec<f64> {
    let last = (count - 1) as f64;
    (0..count).map(|i| a + (b - a) * i as f64 / last).collect()
}

/// `x` with `digits` significant digits: plain decimals for moderate magnitudes, otherwise
/// scientific (`3.1e-8`).
pub(super) fn sig(x: f64, digits: usize) -> String {
    if x == 0.0 || !x.is_finite() {
        return format!("{x}");
    }
    let exponent = x.abs().log10().floor() as i32;
    if (-3..5).contains(&exponent) {
        let decimals = (digits as i32 - 1 - exponent).max(0) as usize;
        format!("{x:.decimals$}")
    } else {
        // Rust writes `3.1e-8`: no `+`, no padding.
        format!("{x:.*e}", digits.saturating_sub(1))
    }
}

/// `n` as a short fraction when it is one with a small denominator (`3/2`, `17/16`),
/// otherwise as a decimal.
pub(super) fn fraction(n: f64) -> String {
    for q in 1..=64u32 {
        let p = n * f64::from(q);
        if (p - p.round()).abs() < 1e-12 && p.abs() < 1e6 {
            let p = p.round() as i64;
            return if q == 1 {
                format!("{p}")
            } else {
                format!("{p}/{q}")
            };
        }
    }
    format!("{n}")
}

/// `log10 |x|` of a big integer without converting it to `f64` (which would overflow for
/// more than about 308 digits); `-inf` for zero.
fn log10_abs_int(x: &Int) -> f64 {
    if x.is_zero() {
        return f64::NEG_INFINITY;
    }
    let bits = x.bits();
    let shift = bits.saturating_sub(60);
    let top: Int = x.abs() >> shift;
    top.to_f64().unwrap_or(f64::NAN).log10() + shift as f64 * std::f64::consts::LOG10_2
}

/// `log10 |r|` of an exact rational; `-inf` for zero.
pub(super) fn log10_abs(r: &Rat) -> f64 {
    log10_abs_int(r.numer()) - log10_abs_int(r.denom())
}

/// Splits a curve into the runs of consecutive points that exist, so that each run can be
/// drawn as its own line (a gap in the data then shows as a gap in the figure).
pub(super) fn runs(points: &[(f64, Option<f64>)]) -> Vec<Vec<(f64, f64)>> {
    let mut out = Vec::new();
    let mut current = Vec::new();
    for &(x, y) in points {
        match y {
            Some(y) => current.push((x, y)),
            None if !current.is_empty() => out.push(std::mem::take(&mut current)),
            None => {}
        }
    }
    if !current.is_empty() {
        out.push(current);
    }
    out
}

/// Least-squares solution of the normal equations for the columns `basis(x)`; small
/// dense systems only (Gaussian elimination with partial pivoting).
pub(super) fn least_squares<const P: usize>(
    data: &[(f64, f64)],
    basis: impl Fn(f64) -> [f64; P],
) -> Option<[f64; P]> {
    let mut a = [[0.0; P]; P];
    let mut b = [0.0; P];
    for &(x, y) in data {
        let row = basis(x);
        for i in 0..P {
            b[i] += row[i] * y;
            for j in 0..P {
                a[i][j] += row[i] * row[j];
            }
        }
    }
    for col in 0..P {
        let pivot = (col..P).max_by(|&i, &j| a[i][col].abs().total_cmp(&a[j][col].abs()))?;
        if a[pivot][col].abs() < 1e-300 {
            return None;
        }
        a.swap(col, pivot);
        b.swap(col, pivot);
        let top = a[col];
        for row in col + 1..P {
            let f = a[row][col] / top[col];
            for (x, t) in a[row][col..].iter_mut().zip(&top[col..]) {
                *x -= f * t;
            }
            b[row] -= f * b[col];
        }
    }
    let mut x = [0.0; P];
    for i in (0..P).rev() {
        let rest: f64 = (i + 1..P).map(|j| a[i][j] * x[j]).sum();
        x[i] = (b[i] - rest) / a[i][i];
    }
    x.iter().all(|v| v.is_finite()).then_some(x)
}

/// `log10(k!)`.
pub(super) fn log10_factorial(k: usize) -> f64 {
    (2..=k).map(|j| (j as f64).log10()).sum()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::exact::rat;

    #[test]
    fn formats_numbers_for_captions() {
        assert_eq!(sig(0.0710850, 3), "0.0711");
        assert_eq!(sig(-0.0710850, 3), "-0.0711");
        assert_eq!(sig(3.12e-8, 2), "3.1e-8");
        assert_eq!(sig(119.2287, 4), "119.2");
        assert_eq!(fraction(1.5), "3/2");
        assert_eq!(fraction(1.0625), "17/16");
        assert_eq!(fraction(1.05), "21/20");
        assert_eq!(fraction(1.0123456), "1.0123456");
    }

    #[test]
    fn magnitudes_of_rationals() {
        assert!((log10_abs(&rat(-1, 20)) - 0.05f64.log10()).abs() < 1e-12);
        let huge = Rat::from_integer(Int::from(10).pow(400u32));
        assert!((log10_abs(&huge) - 400.0).abs() < 1e-9);
        assert_eq!(log10_abs(&rat(0, 1)), f64::NEG_INFINITY);
    }

    #[test]
    fn splits_runs_and_fits() {
        let r = runs(&[
            (0.0, None),
            (1.0, Some(1.0)),
            (2.0, None),
            (3.0, Some(3.0)),
            (4.0, Some(4.0)),
        ]);
        assert_eq!(r, vec![vec![(1.0, 1.0)], vec![(3.0, 3.0), (4.0, 4.0)]]);
        let data: Vec<(f64, f64)> = (0..10).map(|i| (i as f64, 2.0 + 3.0 * i as f64)).collect();
        let [a, b] = least_squares(&data, |x| [1.0, x]).unwrap();
        assert!((a - 2.0).abs() < 1e-12 && (b - 3.0).abs() < 1e-12);
        assert!((log10_factorial(5) - 120f64.log10()).abs() < 1e-12);
    }
}
