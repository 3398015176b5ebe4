//! The exact wave as the yardstick of the series, in the precision the errors need.
//!
//! The errors of high truncations near `n = 1` are far below double precision (at
//! `n = 17/16` the best truncation is good to about `1e-57`), and far from the crest the
//! double-precision spectral wave is round-off (at `n = 2`, `t = 4`, it is `-2e-16` where
//! the wave is `2.2e-26`). A [`Reference`] measures instead against
//!
//! * the multiprecision core ([`PreciseWave`]) to [`Reference::digits`] digits: absolute
//!   accuracy [`Reference::accuracy`] of the peak, which is what a maximum error over the
//!   core needs, and relative accuracy where `v` is large enough;
//! * the double-precision leading-edge march ([`Edge`]) where the core's relative accuracy
//!   runs out: relative accuracy of about `1e-14` at any depth (measured against the
//!   multiprecision far field: `5e-13` at worst for `n <= 3`, `t <= 4`).
//!
//! The truncations themselves are evaluated in the same precision
//! ([`PreciseTruncations`]), and [`max_error`] locates the largest error by refining the
//! best sample with golden-section search, so it is not read off a grid.

use crate::bignum::float::Float;
use crate::error::Result;
use crate::numeric::eval::PreciseTruncations;
use crate::numeric::sum::terms::ExactTerms;
use crate::numeric::wave::precise::{PreciseOptions, PreciseWave};
use crate::numeric::wave::{Edge, EdgeOptions, solve};

/// Relative accuracy taken for the leading-edge march (the worst measured, with margin).
pub const EDGE_ACCURACY: f64 = 1e-12;
/// The fewest digits a reference is computed with: below that the double-precision wave's
/// arithmetic is already as good.
pub const MIN_DIGITS: usize = 20;
/// Golden-section steps refining a maximum: each shrinks the bracket by 0.618, and a smooth
/// maximum's value converges twice as fast as its place.
const REFINEMENT_STEPS: usize = 40;

/// The exact wave at one `n`, accurate to a chosen number of digits.
pub struct Reference {
    wave: PreciseWave,
    edge: Option<Edge>,
    peak: f64,
    accuracy: f64,
}

impl Reference {
    /// The wave at exponent `n` to `digits` digits (at least [`MIN_DIGITS`]).
    pub fn new(n: f64, digits: usize) -> Result<Reference> {
        let digits = digits.max(MIN_DIGITS);
        let wave = PreciseWave::solve(n, &PreciseOptions { digits, reach: 0.0 })?;
        // The march is only a fallback far from the crest; where it cannot be marched
        // (very close to n = 1) every report time lies in the core anyway.
        let edge = solve(n)
            .and_then(|w| w.leading_edge(&EdgeOptions::default()))
            .ok();
        let a = wave.accuracy();
        let accuracy = a
            .grid_agreement
            .max(a.equation)
            .max(10f64.powi(-(digits as i32)));
        Ok(Reference {
            peak: wave.peak_velocity().to_f64(),
            wave,
            edge,
            accuracy,
        })
    }

    pub fn n(&self) -> f64 {
        self.wave.n()
    }

    pub fn digits(&self) -> usize {
        self.wave.digits()
    }

    /// The working precision in bits.
    pub fn bits(&self) -> usize {
        self.wave.bits()
    }

    /// `v(0)`.
    pub fn peak(&self) -> f64 {
        self.peak
    }

    /// The absolute accuracy of [`Reference::velocity`], relative to the peak: the larger of
    /// the two grids' agreement, the equation's residual and `10^-digits`.
    pub fn accuracy(&self) -> f64 {
        self.accuracy
    }

    /// The advance-delay equation's residual in the working precision, relative to the peak
    /// force.
    pub fn equation_residual(&self) -> f64 {
        self.wave.accuracy().equation
    }

    /// `v(t)` to an absolute error of [`Reference::accuracy`] times the peak. Beyond the
    /// core's grid, where `v` is far below that, the leading edge's value (or 0).
    pub fn velocity(&self, t: f64) -> Float {
        self.wave.core_velocity(t).unwrap_or_else(|| {
            let far = self.far(t).unwrap_or(0.0);
            Float::from_f64(far, self.bits())
        })
    }

    /// `v(t)` accurate relative to itself, with that relative accuracy: the core where its
    /// absolute accuracy is small against `v`, else the leading-edge march. `None` where
    /// neither holds (beyond the march, or where it could not be marched).
    pub fn relative_velocity(&self, t: f64) -> Option<(Float, f64)> {
        if let Some(v) = self.wave.core_velocity(t) {
            let relative = self.accuracy * self.peak / v.to_f64().abs();
            if relative <= EDGE_ACCURACY {
                return Some((v, relative.max(10f64.powi(-(self.digits() as i32)))));
            }
        }
        let far = self.far(t)?;
        Some((Float::from_f64(far, self.bits()), EDGE_ACCURACY))
    }

    fn far(&self, t: f64) -> Option<f64> {
        self.edge
            .as_ref()?
            .velocity_at(-t.abs())
            .ok()
            .filter(|v| v.is_finite())
    }
}

/// Every truncation `K = 0 ..= order` held against a [`Reference`] on sample times.
pub struct Measured {
    reference: Reference,
    truncations: PreciseTruncations,
    times: Vec<f64>,
    exact: Vec<Float>,
    /// `values[i][K] = v_K(times[i])`.
    values: Vec<Vec<Float>>,
}

impl Measured {
    /// The truncations up to `order` at the reference's `n`, sampled at `times` (increasing,
    /// from 0: both waves are even).
    pub fn new(
        c: &(impl ExactTerms + ?Sized),
        order: usize,
        reference: Reference,
        times: &[f64],
    ) -> Result<Measured> {
        let reach = times.iter().fold(0.0, |m: f64, t| m.max(t.abs()));
        let truncations =
            PreciseTruncations::new(c, order, reference.n(), reference.bits(), reach)?;
        Ok(Measured {
            exact: times.iter().map(|&t| reference.velocity(t)).collect(),
            values: times.iter().map(|&t| truncations.velocities(t)).collect(),
            times: times.to_vec(),
            truncations,
            reference,
        })
    }

    /// `max |v_K - v|` over the sample range, located by refinement.
    pub fn max_error(&self, order: usize) -> f64 {
        let sampled: Vec<f64> = self
            .values
            .iter()
            .zip(&self.exact)
            .map(|(v, x)| (&v[order] - x).to_f64())
            .collect();
        let error =
            |t: f64| (&self.truncations.velocity(order, t) - &self.reference.velocity(t)).to_f64();
        max_error(&error, &self.times, &sampled).1
    }

    /// `max |v_approx - v|` for any other approximation, located by refinement.
    pub fn max_error_of(&self, approx: &dyn Fn(f64) -> f64) -> f64 {
        let error = |t: f64| {
            (&Float::from_f64(approx(t), self.reference.bits()) - &self.reference.velocity(t))
                .to_f64()
        };
        let bits = self.reference.bits();
        let sampled: Vec<f64> = self
            .times
            .iter()
            .zip(&self.exact)
            .map(|(&t, x)| (&Float::from_f64(approx(t), bits) - x).to_f64())
            .collect();
        max_error(&error, &self.times, &sampled).1
    }

    pub fn reference(&self) -> &Reference {
        &self.reference
    }

    /// The reference's values at the sample times, rounded.
    pub fn exact(&self) -> Vec<f64> {
        self.exact.iter().map(Float::to_f64).collect()
    }

    /// `(v_K(t) - v(t)) / v(t)` against the relatively accurate wave; NaN where it has no
    /// value.
    pub fn relative_error_at(&self, order: usize, t: f64) -> f64 {
        self.relative(&self.truncations.velocity(order, t), t)
    }

    /// The same for another approximation.
    pub fn relative_error_of(&self, approx: f64, t: f64) -> f64 {
        self.relative(&Float::from_f64(approx, self.reference.bits()), t)
    }

    fn relative(&self, approx: &Float, t: f64) -> f64 {
        match self.reference.relative_velocity(t) {
            Some((v, _)) => (&(approx - &v) / &v).to_f64(),
            None => f64::NAN,
        }
    }
}

/// `max |error(t)|` over `times` (increasing), given its values `sampled` there, refined
/// around the largest sample by golden-section search between its neighbours:
/// `(t, |error|)`.
///
/// The maximum of a smooth error between samples is missed by up to the square of the
/// spacing times the curvature; the search reads it to the working precision.
pub fn max_error(error: &dyn Fn(f64) -> f64, times: &[f64], sampled: &[f64]) -> (f64, f64) {
    let size = |t: f64| error(t).abs();
    let Some((best, top)) = sampled
        .iter()
        .map(|e| e.abs())
        .enumerate()
        .max_by(|a, b| a.1.total_cmp(&b.1))
    else {
        return (f64::NAN, f64::NAN);
    };
    if !top.is_finite() {
        return (times[best], top);
    }
    let (mut lo, mut hi) = (
        times[best.saturating_sub(1)],
        times[(best + 1).min(times.len() - 1)],
    );
    let ratio = (5f64.sqrt() - 1.0) / 2.0;
    let mut a = hi - ratio * (hi - lo);
    let mut b = lo + ratio * (hi - lo);
    let (mut fa, mut fb) = (size(a), size(b));
    for _ in 0..REFINEMENT_STEPS {
        if fa >= fb {
            hi = b;
            b = a;
            fb = fa;
            a = hi - ratio * (hi - lo);
            fa = size(a);
        } else {
            lo = a;
            a = b;
            fa = fb;
            b = lo + ratio * (hi - lo);
            fb = size(b);
        }
    }
    // The bracket's ends are samples or search points: keep the largest value seen.
    [(times[best], top), (a, fa), (b, fb)]
        .into_iter()
        .filter(|(_, f)| f.is_finite())
        .max_by(|x, y| x.1.total_cmp(&y.1))
        .unwrap_or((times[best], top))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_maximum_is_found_between_samples() {
        // A peak at an irrational place between coarse samples.
        let place = std::f64::consts::FRAC_1_SQRT_2;
        let error = |t: f64| 1e-20 * (-30.0 * (t - place).powi(2)).exp();
        let times: Vec<f64> = (0..=10).map(|i| i as f64 / 10.0).collect();
        let sample = |f: &dyn Fn(f64) -> f64| times.iter().map(|&t| f(t)).collect::<Vec<_>>();
        let (t, m) = max_error(&error, &times, &sample(&error));
        assert!((t - place).abs() < 1e-7, "{t}");
        assert!((m - 1e-20).abs() < 1e-33, "{m:e}");
        // At an end of the range the end sample is the answer.
        let square = |t: f64| t * t;
        let (t, m) = max_error(&square, &times, &sample(&square));
        assert_eq!((t, m), (1.0, 1.0));
    }

    #[test]
    fn the_reference_holds_the_double_wave_and_is_far_more_accurate() {
        let r = Reference::new(1.5, 24).unwrap();
        let double = solve(1.5).unwrap();
        assert!(r.accuracy() < 2e-24, "{:e}", r.accuracy());
        for t in [0.0, 1.3, 2.0, 4.0] {
            let v = r.velocity(t).to_f64();
            let d = v - double.velocity_at(t);
            assert!(d.abs() < 1e-14, "t = {t}: {d:e}");
        }
        // v(4) = 1.2207568e-10 (the multiprecision far field); the spectral double has
        // 6 digits of it, the reference 12 or more.
        let (v, relative) = r.relative_velocity(4.0).unwrap();
        assert!(((v.to_f64() - 1.220756784818443e-10) / 1.22e-10).abs() < 1e-12);
        assert!(relative <= EDGE_ACCURACY);
        // Near the crest the core is relative to its own digits.
        let (_, near) = r.relative_velocity(1.0).unwrap();
        assert!(near < 1e-22, "{near:e}");
    }
}
