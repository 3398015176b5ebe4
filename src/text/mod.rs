//! Numbers as people read them, in captions, notes and messages: a few significant digits,
//! short fractions, and scientific notation where plain decimals would run to hundreds of
//! digits.

pub mod table;

/// `x` with `digits` significant digits: plain decimals for moderate magnitudes, otherwise
/// scientific (`3.1e-8`).
pub fn sig(x: f64, digits: usize) -> String {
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
pub fn fraction(n: f64) -> String {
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

/// `x` as written in the shortest form that reads back exactly, with an exponent where plain
/// decimals would run long: `-0.004`, `1.5`, `1e300`.
pub fn shortest(x: f64) -> String {
    if x == 0.0 || !x.is_finite() || (1e-4..1e6).contains(&x.abs()) {
        format!("{x}")
    } else {
        format!("{x:e}")
    }
}

/// A duration for people: `0.3 s`, `42 s`, `12 min`, `3.5 h`, `2.1 days`.
pub fn duration(seconds: f64) -> String {
    if seconds < 10.0 {
        format!("{} s", sig(seconds, 1))
    } else if seconds < 120.0 {
        format!("{seconds:.0} s")
    } else if seconds < 7200.0 {
        format!("{:.0} min", seconds / 60.0)
    } else if seconds < 2.0 * 86400.0 {
        format!("{} h", sig(seconds / 3600.0, 2))
    } else {
        format!("{} days", sig(seconds / 86400.0, 2))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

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
        assert_eq!(duration(0.31), "0.3 s");
        assert_eq!(duration(283.0), "5 min");
        assert_eq!(duration(1.2e6), "14 days");
    }
}
