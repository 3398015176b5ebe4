//! Figs. 9 and 10, from the truncation studies and the growth fit of
//! [`crate::analysis::divergence`].

use super::util::runs;
use crate::analysis::divergence::{
    CORE_SAMPLES, Fit, Growth, MAX_DIGITS, RESOLUTION, TruncationStudy, describe,
};
use crate::analysis::validate::CORE_TAU;
use crate::engine::coefficients::Coefficients;
use crate::error::Result;
use crate::plot::{Annotation, Axis, Chart, Color, Curve, Legend, Marker};
use crate::text::{fraction, sig};

const COLORS: [Color; 3] = [Color::Blue, Color::Vermillion, Color::Green];

/// Fig. 9's vertical range: room above the data for the legend, and below it for the marks
/// of truncations that blow up.
const FIG9_Y: (f64, f64) = (1e-39, 1e8);
/// The heights at which blown-up truncations are marked, per exponent.
const BLOWUP_Y: [f64; 3] = [1e-37, 2.5e-38, 6e-39];

pub fn fig9(studies: &[TruncationStudy], growth: &Growth, order: usize) -> Result<Chart> {
    let mut chart = Chart::new(
        "Error of the asymptotic solution against truncation order",
        Axis::linear("truncation order K (series up to ε^2K V_2K)").range(0.0, order as f64),
        Axis::log10("error in v (nondimensional)").range(FIG9_Y.0, FIG9_Y.1),
    )
    .size(1000, 1000)
    .legend(Legend::UpperRight);
    let mut minima = Vec::new();
    let mut notes = Vec::new();
    for (i, s) in studies.iter().enumerate() {
        let color = COLORS[i % COLORS.len()];
        let name = fraction(s.n);
        // Errors within RESOLUTION of the exact wave's accuracy are not drawn: they measure
        // the reference, not the truncation.
        let resolved = |e: f64| e.is_finite() && e > RESOLUTION * s.floor;
        let core: Vec<(f64, Option<f64>)> = s
            .rows
            .iter()
            .map(|r| {
                let e = r.max_error_core;
                (r.order as f64, (resolved(e) && e <= 1.0).then_some(e))
            })
            .collect();
        for (j, run) in runs(&core).into_iter().enumerate() {
            let label = if j == 0 {
                format!("n = {name}: max |error| over |τ| ≤ 3")
            } else {
                String::new()
            };
            chart = chart.series(Curve::line(label, run, color));
        }
        let crest: Vec<(f64, Option<f64>)> = s
            .rows
            .iter()
            .map(|r| {
                (
                    r.order as f64,
                    resolved(r.peak_error).then_some(r.peak_error),
                )
            })
            .collect();
        for (j, run) in runs(&crest).into_iter().enumerate() {
            let label = if j == 0 {
                format!("n = {name}: error at the crest")
            } else {
                String::new()
            };
            chart = chart.series(Curve::dashed(label, run, color));
        }
        let blown: Vec<(f64, f64)> = s
            .rows
            .iter()
            .filter(|r| r.max_error_core.is_nan() || r.max_error_core > 1.0)
            .map(|r| (r.order as f64, BLOWUP_Y[i % BLOWUP_Y.len()]))
            .collect();
        if !blown.is_empty() {
            let label = if i == 0 {
                "max |error| > 1: turns upward for |τ| ≤ 3 (colour as n)".to_string()
            } else {
                String::new()
            };
            chart = chart.series(Curve::markers(label, blown, Marker::Square, color));
        }
        minima.extend(
            s.best_core
                .iter()
                .chain(&s.best_peak)
                .map(|b| (b.order as f64, b.error)),
        );
        let term = growth.smallest_terms.iter().find(|t| t.n == s.n);
        notes.push(describe(s, term));
    }
    if !minima.is_empty() {
        chart = chart.series(Curve::markers(
            "measured minimum (best truncation K*)",
            minima,
            Marker::FilledCircle,
            Color::Black,
        ));
    }
    if let Some(s) = studies.iter().find(|s| s.best().is_none()) {
        chart = chart.annotation(Annotation::new(
            0.68 * order as f64,
            0.8 * RESOLUTION * s.floor,
            "↓ accuracy of the exact wave",
        ));
    }
    Ok(chart.caption(format!(
        "Truncations after V_2K (K = 0 to {order}) at unit delay, against the exact travelling \
         wave to as many digits as its smallest error needs (at most {MAX_DIGITS}); the largest \
         error over 0 ≤ τ ≤ {CORE_TAU} ({CORE_SAMPLES} samples, the largest refined), and at \
         t = 0. Squares \
         along the bottom: truncations whose max error exceeds 1 (a positive leading \
         coefficient makes them turn upward inside the core). {}",
        notes.join(" ")
    )))
}

pub fn fig10(growth: &Growth, c: &Coefficients) -> Result<Chart> {
    let order = growth.sizes.len();
    let at_zero: Vec<(f64, f64)> = growth.sizes.iter().map(|s| (s.0 as f64, s.1)).collect();
    let largest: Vec<(f64, f64)> = growth.sizes.iter().map(|s| (s.0 as f64, s.2)).collect();
    let fitted =
        |f: &Fit| -> Vec<(f64, f64)> { (f.from..=f.to).map(|k| (k as f64, f.at(k))).collect() };
    let low = growth
        .smallest_terms
        .iter()
        .filter_map(|t| c.param.e_of_n(t.n).ok())
        .map(|e| (e * e).log10() * order as f64)
        .fold(-2.0, f64::min)
        + growth.sizes.last().map_or(0.0, |s| s.1);
    let high = growth.sizes.iter().map(|s| s.2).fold(0.0, f64::max);
    // Room above the data for the legend.
    let top = (high + 0.5 * (high - low.min(0.0))) / 10.0;
    let mut chart = Chart::new(
        "Size of the coefficients of the asymptotic series",
        Axis::linear("order k"),
        Axis::linear("log10 of the magnitude")
            .range(10.0 * (low.min(0.0) / 10.0).floor(), 10.0 * top.ceil()),
    )
    .legend(Legend::UpperLeft)
    .series(Curve::markers(
        "log10 |V_2k(0)|",
        at_zero,
        Marker::Circle,
        Color::Blue,
    ))
    .series(Curve::markers(
        "log10 max_j |coefficient of τ^j in V_2k|",
        largest,
        Marker::Square,
        Color::Vermillion,
    ))
    .series(Curve::dashed(
        format!("fit {}", growth.at_zero.law()),
        fitted(&growth.at_zero),
        Color::Blue,
    ))
    .series(Curve::dashed(
        format!("fit {}", growth.largest.law()),
        fitted(&growth.largest),
        Color::Vermillion,
    ));
    let term_colors = [Color::Green, Color::Purple, Color::Orange];
    let mut minima = Vec::new();
    for (i, t) in growth.smallest_terms.iter().enumerate() {
        let e = c.param.e_of_n(t.n)?;
        let log_e2 = (e * e).log10();
        let points: Vec<(f64, f64)> = growth
            .sizes
            .iter()
            .map(|&(k, v0, _)| (k as f64, v0 + k as f64 * log_e2))
            .collect();
        if let Some(k) = t.computed {
            minima.push(points[k - 1]);
        }
        chart = chart.series(Curve::line(
            format!("log10 ε^2k |V_2k(0)|, n = {}", fraction(t.n)),
            points,
            term_colors[i % term_colors.len()],
        ));
    }
    if !minima.is_empty() {
        chart = chart.series(Curve::markers(
            "smallest term (truncate before it)",
            minima,
            Marker::FilledCircle,
            Color::Black,
        ));
    }
    let terms: Vec<String> = growth
        .smallest_terms
        .iter()
        .map(|t| match t.computed {
            Some(k) => format!(
                "n = {}: smallest at k = {k} (K* = {})",
                fraction(t.n),
                k - 1
            ),
            None => format!(
                "n = {}: still falling at k = {order}; the fit puts the smallest at k ≈ {} \
                 (error ≈ {})",
                fraction(t.n),
                t.predicted.map_or("?".into(), |k| k.to_string()),
                t.predicted_error.map_or("?".into(), |e| sig(e, 1))
            ),
        })
        .collect();
    Ok(chart.caption(format!(
        "Exact coefficients of V_2k (paper's parameterisation n = (1+ε²)/(1−ε²)), k = 1 to \
         {order}. Least-squares fits over {} ≤ k ≤ {order}: |V_2k(0)| ≈ {} (rms {} decades), \
         largest coefficient ≈ {} (rms {}). Growth like a power of k! means a zero radius of \
         convergence: the series is asymptotic, not convergent, for every ε > 0. The terms \
         ε^2k |V_2k(0)| at the crest fall, then grow: {}.",
        growth.at_zero.from,
        growth.at_zero.law(),
        sig(growth.at_zero.rms, 2),
        growth.largest.law(),
        sig(growth.largest.rms, 2),
        terms.join("; ")
    )))
}
