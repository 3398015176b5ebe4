//! The asymptotic series is divergent: the error of every truncation against the exact wave
//! ([`study`], Fig. 9), the factorial growth of the coefficients that makes the error
//! eventually grow again, and where the smallest term lies ([`growth`], Fig. 10).

use serde::Serialize;

use super::AnalysisError;
use super::fit::{least_squares, log10_factorial};
use super::validate::{CORE_TAU, core_times, measure};
use crate::bignum::log10_abs;
use crate::engine::coefficients::Coefficients;
use crate::error::{Error, Result};
use crate::numeric::EvalError;
use crate::numeric::eval::Formula;
use crate::numeric::sum::terms::e_of;
use crate::text::{fraction, sig};

/// The exponents of Fig. 9: Hertz, and two closer to 1. They are dyadic so that `e^2 =
/// (n-1)/(n+1)` is a small exact rational (1/5, 1/9, 1/33), which keeps the exact assembly
/// of the exponent in [`Formula::new`] cheap.
pub const EXPONENTS: [f64; 3] = [1.5, 1.25, 1.0625];
/// Samples of the core `0 <= t <= CORE_TAU / e`, as in [`crate::analysis::validate`].
pub const CORE_SAMPLES: usize = 601;
/// The coefficients of Fig. 10 are fitted from this `k` on.
pub const FIT_FROM: usize = 10;
/// An error is taken as resolved when it exceeds the exact wave's accuracy by this factor.
pub const RESOLUTION: f64 = 10.0;
/// The most digits of the exact wave: enough for the `n = 17/16` curve to reach `1e-30`.
pub const MAX_DIGITS: usize = 36;

/// The error of the truncation after `V_2K` at one `n`.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct TruncationRow {
    /// `K`.
    pub order: usize,
    /// `max |v_K - v_exact|` over the core `|tau| <= 3`; `inf` where the truncated velocity
    /// overflows there (a positive leading coefficient), `NaN` if the exponent of the
    /// truncation does not fit in double precision.
    pub max_error_core: f64,
    /// `|v_K(0) - v_exact(0)|`.
    pub peak_error: f64,
    /// Where the truncated exponent turns upward ([`Formula::turning_point`]).
    pub turns_upward_at: Option<f64>,
}

/// A truncation order and its error.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct Best {
    pub order: usize,
    pub error: f64,
}

/// Fig. 9 for one exponent.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct TruncationStudy {
    pub n: f64,
    pub e_squared: f64,
    /// The core is `0 <= |t| <= core_t = 3/e`.
    pub core_t: f64,
    /// `v_exact(0)`.
    pub peak: f64,
    /// The exact wave's own accuracy (absolute): its two grids' agreement, its equation's
    /// residual or `10^-digits` of the peak, whichever is largest.
    pub floor: f64,
    /// `K = 0 ..= order` of the coefficients.
    pub rows: Vec<TruncationRow>,
    /// The best truncation `K*` by the largest error over the core, if that minimum is
    /// resolved (above `RESOLUTION * floor`) and lies inside the range of `K`.
    pub best_core: Option<Best>,
    /// The same by the error at the crest.
    pub best_peak: Option<Best>,
}

impl TruncationStudy {
    /// `K*`: the best truncation by the error over the core, else by the error at the crest.
    pub fn best(&self) -> Option<Best> {
        self.best_core.or(self.best_peak)
    }
}

/// The minimum of `errors` (finite values only), if it is resolved and not at either end.
fn interior_minimum(errors: &[f64], floor: f64) -> Option<Best> {
    let (order, &error) = errors
        .iter()
        .enumerate()
        .filter(|(_, e)| e.is_finite())
        .min_by(|a, b| a.1.total_cmp(b.1))?;
    (order > 0 && order + 1 < errors.len() && error > RESOLUTION * floor)
        .then_some(Best { order, error })
}

/// Every truncation `K = 0 ..= c.order()` at exponent `n` against the exact wave, in as
/// many digits as the smallest error needs, up to [`MAX_DIGITS`].
pub fn study(c: &Coefficients, n: f64) -> Result<TruncationStudy> {
    let e = e_of(c.param, n)?;
    let core_t = CORE_TAU / e;
    let times = core_times(e);
    let orders: Vec<usize> = (0..=c.order()).collect();
    let (measured, rows) = measure(c, n, &orders, &times, MAX_DIGITS)?;
    let reference = measured.reference();
    let peak = reference.peak();
    let rows: Vec<TruncationRow> = rows
        .iter()
        .zip(&orders)
        .map(|(row, &order)| {
            // The place where the exponent turns upward is read from the double formula,
            // which does not exist where the exponent overflows a double.
            let turns_upward_at = match Formula::new(c, order, n) {
                Ok(f) => Ok(f.turning_point()),
                Err(Error::Eval(EvalError::ExponentOverflow { .. })) => Ok(None),
                Err(other) => Err(other),
            }?;
            Ok(TruncationRow {
                order,
                max_error_core: row.max_error_wave,
                peak_error: (row.relative_error_wave[0] * peak).abs(),
                turns_upward_at,
            })
        })
        .collect::<Result<_>>()?;
    let floor = reference.accuracy() * peak;
    let core: Vec<f64> = rows.iter().map(|r| r.max_error_core).collect();
    let crest: Vec<f64> = rows.iter().map(|r| r.peak_error).collect();
    Ok(TruncationStudy {
        n,
        e_squared: e * e,
        core_t,
        peak,
        floor,
        best_core: interior_minimum(&core, floor),
        best_peak: interior_minimum(&crest, floor),
        rows,
    })
}

/// `log10 |y_k| ≈ a + b k + gamma log10(k!)`, least squares over `from <= k <= to`.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct Fit {
    pub a: f64,
    pub b: f64,
    pub gamma: f64,
    pub from: usize,
    pub to: usize,
    /// Root-mean-square residual in decades.
    pub rms: f64,
}

impl Fit {
    /// The fitted `log10 |y_k|`.
    pub fn at(&self, k: usize) -> f64 {
        self.a + self.b * k as f64 + self.gamma * log10_factorial(k)
    }

    /// `10^a (10^b)^k (k!)^gamma` in words.
    pub fn law(&self) -> String {
        format!(
            "10^({}) · {}^k · (k!)^{}",
            sig(self.a, 3),
            sig(10f64.powf(self.b), 3),
            sig(self.gamma, 3)
        )
    }
}

/// The smallest first omitted term at the crest for one `n`: `e^(2k) |V_2k(0)|` over `k`.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct SmallestTerm {
    pub n: f64,
    /// The `k` of the smallest term among `1 ..= order`, if it is not the last one.
    pub computed: Option<usize>,
    /// Its size times the exact peak velocity, the error it predicts at the crest.
    pub computed_error: Option<f64>,
    /// The `k` of the smallest term by the fitted growth law of `|V_2k(0)|`, and the error
    /// it predicts (`peak * e^(2k) * 10^(fit)`).
    pub predicted: Option<usize>,
    pub predicted_error: Option<f64>,
}

impl SmallestTerm {
    /// Truncating just before the smallest term: `K* = k - 1`.
    pub fn best_order(&self) -> Option<usize> {
        self.computed
            .or(self.predicted)
            .map(|k| k.saturating_sub(1))
    }
}

/// Fig. 10's data: the sizes of the coefficients and their growth.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Growth {
    /// `(k, log10 |V_2k(0)|, log10 max_j |[tau^j] V_2k|)` for `k = 1 ..= order`.
    pub sizes: Vec<(usize, f64, f64)>,
    pub at_zero: Fit,
    pub largest: Fit,
    /// For each of [`EXPONENTS`].
    pub smallest_terms: Vec<SmallestTerm>,
}

/// The growth law fitted to `(k, log10 |y_k|)` over `k >= from`.
pub fn fit(points: &[(usize, f64)], from: usize) -> Result<Fit> {
    let data: Vec<(f64, f64)> = points
        .iter()
        .filter(|(k, y)| *k >= from && y.is_finite())
        .map(|&(k, y)| (k as f64, y))
        .collect();
    let to = points.last().map_or(0, |p| p.0);
    if data.len() < 4 {
        return Err(AnalysisError::TooFewOrdersToFit {
            needed: 4,
            from,
            computed: to,
        }
        .into());
    }
    let [a, b, gamma] = least_squares(&data, |k| [1.0, k, log10_factorial(k as usize)]).ok_or(
        AnalysisError::SingularFit {
            what: "coefficients' growth",
        },
    )?;
    let f = Fit {
        a,
        b,
        gamma,
        from,
        to,
        rms: 0.0,
    };
    let rms = (data
        .iter()
        .map(|&(k, y)| (y - f.at(k as usize)).powi(2))
        .sum::<f64>()
        / data.len() as f64)
        .sqrt();
    Ok(Fit { rms, ..f })
}

/// `log10 |V_2k(0)|` and `log10` of the largest coefficient, and their fitted growth.
pub fn growth(c: &Coefficients, peaks: &[(f64, f64)]) -> Result<Growth> {
    let sizes: Vec<(usize, f64, f64)> = (1..=c.order())
        .map(|k| {
            let coeffs = c.term(k).coeffs();
            let at_zero = coeffs.first().map_or(f64::NEG_INFINITY, log10_abs);
            let largest = coeffs
                .iter()
                .map(log10_abs)
                .fold(f64::NEG_INFINITY, f64::max);
            (k, at_zero, largest)
        })
        .collect();
    let from = FIT_FROM.min(c.order() / 3).max(1);
    let at_zero = fit(&sizes.iter().map(|s| (s.0, s.1)).collect::<Vec<_>>(), from)?;
    let largest = fit(&sizes.iter().map(|s| (s.0, s.2)).collect::<Vec<_>>(), from)?;
    let smallest_terms = peaks
        .iter()
        .map(|&(n, peak)| smallest_term(&sizes, &at_zero, n, peak, c))
        .collect::<Result<_>>()?;
    Ok(Growth {
        sizes,
        at_zero,
        largest,
        smallest_terms,
    })
}

fn smallest_term(
    sizes: &[(usize, f64, f64)],
    law: &Fit,
    n: f64,
    peak: f64,
    c: &Coefficients,
) -> Result<SmallestTerm> {
    let e = e_of(c.param, n)?;
    let log_e2 = (e * e).log10();
    let terms: Vec<(usize, f64)> = sizes
        .iter()
        .map(|&(k, v0, _)| (k, v0 + k as f64 * log_e2))
        .collect();
    let min = terms
        .iter()
        .filter(|t| t.1.is_finite())
        .min_by(|a, b| a.1.total_cmp(&b.1));
    let computed = min.filter(|m| m.0 < sizes.len()).copied();
    // By the law, the term ratio is e^2 10^b (k+1)^gamma, which reaches 1 at the smallest
    // term (it grows without bound when gamma > 0).
    let predicted = (law.gamma > 0.0)
        .then(|| 10f64.powf(-(law.b + log_e2) / law.gamma).ceil() - 1.0)
        .filter(|k| k.is_finite() && *k < 1e6)
        .map(|k| (k as usize).max(1));
    let predicted_error = predicted.map(|k| peak * 10f64.powf(law.at(k) + log_e2 * k as f64));
    Ok(SmallestTerm {
        n,
        computed: computed.map(|m| m.0),
        computed_error: computed.map(|m| peak * 10f64.powf(m.1)),
        predicted,
        predicted_error,
    })
}

/// One sentence on the best truncation at one `n`, for the caption and the notes.
pub fn describe(s: &TruncationStudy, term: Option<&SmallestTerm>) -> String {
    let name = fraction(s.n);
    let term_text = term.and_then(|t| match (t.computed, t.computed_error) {
        (Some(k), Some(err)) => Some(format!(
            "smallest omitted term at k = {k}, i.e. K* ≈ {}, error ≈ {}",
            k - 1,
            sig(err, 2)
        )),
        _ => t.predicted.zip(t.predicted_error).map(|(k, err)| {
            format!(
                "smallest omitted term beyond the computed orders; the fitted growth puts it \
                 at k ≈ {k}, i.e. K* ≈ {}, error ≈ {}",
                k.saturating_sub(1),
                sig(err, 1)
            )
        }),
    });
    let accuracy = RESOLUTION * s.floor;
    let reached = |errors: Vec<f64>| errors.iter().position(|&e| e <= accuracy);
    let mut parts = Vec::new();
    parts.push(match s.best_core {
        Some(b) => format!(
            "K* = {} by the max error over the core ({})",
            b.order,
            sig(b.error, 2)
        ),
        None => format!(
            "the max error over the core falls to the exact wave's accuracy (~{}){} without a \
             resolved minimum",
            sig(accuracy, 1),
            reached(s.rows.iter().map(|r| r.max_error_core).collect())
                .map_or(String::new(), |k| format!(" at K = {k}"))
        ),
    });
    parts.push(match s.best_peak {
        Some(b) => format!("at the crest K* = {} ({})", b.order, sig(b.error, 2)),
        None => format!(
            "at the crest the error reaches the exact wave's accuracy{}",
            reached(s.rows.iter().map(|r| r.peak_error).collect())
                .map_or(String::new(), |k| format!(" at K = {k}"))
        ),
    });
    parts.extend(term_text);
    format!(
        "n = {name} (ε² = {}): {}.",
        sig(s.e_squared, 3),
        parts.join("; ")
    )
}
