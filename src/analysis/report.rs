//! The text reports of the analyses, as `Display`: what `solitary validate`, `tail` and
//! `borel` print (their JSON is the serialisation of the same types).

use std::fmt;

use serde::Serialize;

use super::borel::LargeOrder;
use super::tail::{Tail, TailCurve};
use super::validate::{RESOLVED, Report, Row, Sweep, Validation};
use crate::text::table::{Align, Table};

/// `V0` for the Gaussian alone, `V0..V2K` for the truncation after `K`.
pub fn truncation_label(order: usize) -> String {
    if order == 0 {
        "V0".to_string()
    } else {
        format!("V0..V{}", 2 * order)
    }
}

/// The rows of one comparison: label, max error, relative errors at the report times.
fn error_table(v: &Validation, cells: impl Fn(&Row) -> (String, Vec<f64>)) -> Table {
    let times: Vec<String> = v.report_times.iter().map(|t| format!("t={t}")).collect();
    let mut table = Table::new(2)
        .column("approx.", Align::Left, 12, 0)
        .column("max |err|", Align::Right, 11, 1)
        .column(
            &format!("relative error at {}", times.join(", ")),
            Align::Left,
            0,
            2,
        );
    for r in &v.rows {
        let (max, rel) = cells(r);
        let rel: Vec<String> = rel.iter().map(|x| format!("{x:+.3e}")).collect();
        table.row(vec![r.label.clone(), max, rel.join("  ")]);
    }
    table
}

impl fmt::Display for Validation {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        writeln!(
            f,
            "n = {}, e = {:.6} ({} parameterisation); core |tau| <= 3, i.e. |t| <= {:.4}; exact wave residual {:.1e}",
            self.n, self.e, self.parameterization, self.core_t, self.exact_wave_residual
        )?;
        writeln!(
            f,
            "\n(a) against the exact travelling wave ({} digits, accurate to {:.0e} of its peak)",
            self.reference_digits, self.reference_accuracy
        )?;
        write!(
            f,
            "{}",
            error_table(self, |r| {
                let bound = if r.resolved { "" } else { "<= " };
                (
                    format!("{bound}{:.3e}", r.max_error_wave),
                    r.relative_error_wave.clone(),
                )
            })
        )?;
        if let (Some(ball), Some(diff)) = (self.simulated_ball, self.wave_vs_simulation) {
            writeln!(
                f,
                "\n(b) against ball {ball} of the simulated chain, rescaled to unit delay"
            )?;
            let table = error_table(self, |r| {
                (
                    format!("{:.3e}", r.max_error_simulation.unwrap_or(f64::NAN)),
                    r.relative_error_simulation.clone().unwrap_or_default(),
                )
            });
            write!(f, "{table}")?;
            writeln!(
                f,
                "\n(a) vs (b): max |v_simulation - v_exact| over the core = {diff:.2e}"
            )?;
            let amplification = (self.n + 1.0) / (self.n - 1.0);
            if amplification > 10.0 {
                writeln!(
                    f,
                    "note: rescaling to unit delay multiplies the simulated delay's relative error by (n+1)/(n-1) = {amplification:.0} in v"
                )?;
            }
        }
        if self.rows.iter().any(|r| !r.resolved) {
            writeln!(
                f,
                "note: <= marks errors within {RESOLVED:.0e} times the exact wave's accuracy (upper bounds)"
            )?;
        }
        for r in &self.rows {
            if let Some(t) = r.turns_upward_at {
                writeln!(
                    f,
                    "note: {} has a positive leading coefficient: its exponent turns upward for |t| > {t:.4}",
                    r.label
                )?;
            }
        }
        Ok(())
    }
}

impl fmt::Display for Sweep {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let ns: Vec<String> = self.ns.iter().map(|n| format!("{n:.6}")).collect();
        writeln!(
            f,
            "\nconvergence sweep over n = {} (max error over the core against the exact wave)",
            ns.join(", ")
        )?;
        for r in &self.rows {
            writeln!(
                f,
                "  {:<9} slope {:>7.3}  expected {:>2}  {}",
                truncation_label(r.order),
                r.fitted_slope,
                r.expected_slope,
                if r.passed { "ok" } else { "FAILED" }
            )?;
        }
        writeln!(
            f,
            "{}",
            if self.passed() {
                "sweep: every slope is 2K+2 within the tolerance"
            } else {
                "sweep: FAILED"
            }
        )
    }
}

impl fmt::Display for Report {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}", self.validation)?;
        match &self.sweep {
            Some(sweep) => write!(f, "{sweep}"),
            None => Ok(()),
        }
    }
}

impl Tail {
    /// Why the simulated slope is not yet the asymptotic one, and what reaches it.
    pub fn unconverged(&self) -> String {
        format!(
            "its slope is fitted where v is still far above 1e-300 (try --depth {:.0} with --ball {:.0} or more)",
            self.depth_needed,
            self.depth_needed + 2.0
        )
    }
}

fn slope_line(f: &mut fmt::Formatter<'_>, c: &TailCurve) -> fmt::Result {
    writeln!(
        f,
        "  {:<11} slope {:.5} fitted over t in [{:.2}, {:.2}] (smallest v used {:.1e})",
        c.source, c.fitted_slope, c.fit_range.0, c.fit_range.1, c.smallest_velocity
    )
}

impl fmt::Display for Tail {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        writeln!(
            f,
            "leading edge, n = {}: ln(-ln(C2 v(t))) with C2 = {}; predicted slope -ln n = {:.5}",
            self.n, self.c2, self.predicted_slope
        )?;
        slope_line(f, &self.wave)?;
        if let Some(sim) = &self.simulation {
            slope_line(f, sim)?;
            if self.simulation_converged == Some(false) {
                writeln!(
                    f,
                    "  note: the simulation has not converged at depth {}: {}",
                    self.depth.unwrap_or(f64::NAN),
                    self.unconverged()
                )?;
            }
        }
        if !self.simulation_vs_exact.is_empty() {
            writeln!(
                f,
                "  simulation against the exact edge (how many digits the chain keeps ahead of the wave):"
            )?;
            for c in &self.simulation_vs_exact {
                writeln!(
                    f,
                    "    v ~ {:.0e} (t = {:.2}): relative difference {:+.1e}",
                    c.level, c.t, c.relative_difference
                )?;
            }
        }
        if !self.deep.is_empty() {
            writeln!(
                f,
                "  exact edge far below the floating-point range, slope over one delay:"
            )?;
            for d in &self.deep {
                writeln!(
                    f,
                    "    ln v = {:.0} (v ~ 1e{:.0}, t = {:.2}): local slope {:.5}",
                    d.ln_v,
                    d.ln_v / std::f64::consts::LN_10,
                    d.t,
                    d.slope
                )?;
            }
        }
        Ok(())
    }
}

/// The large-order behaviour at several times: a JSON array, a table as text.
#[derive(Clone, Debug, Serialize)]
#[serde(transparent)]
pub struct LargeOrders(pub Vec<LargeOrder>);

impl fmt::Display for LargeOrders {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        if let Some(first) = self.0.first() {
            writeln!(
                f,
                "large-order behaviour at n = {}: a_k(tau) ~ 10^a (10^b)^k (k!)^gamma fitted over k = {}..{}; y0 = nearest Borel singularity (Im > 0; its conjugate too)",
                first.n, first.growth.from, first.growth.to
            )?;
        }
        let mut table = Table::new(2).column("t", Align::Right, 0, 0);
        for header in [
            "tau",
            "gamma",
            "10^b",
            "y0",
            "|y0|",
            "arg y0",
            "moved",
            "K*",
            "exp(-|y0|/x)",
            "measured",
            "smallest term",
        ] {
            table = table.column(header, Align::Right, 0, 2);
        }
        for r in &self.0 {
            table.row(vec![
                format!("{}", r.t),
                format!("{:.4}", r.tau),
                format!("{:.3}", r.growth.gamma),
                format!("{:.4}", 10f64.powf(r.growth.b)),
                format!("{:.4}{:+.4}i", r.nearest.re, r.nearest.im),
                format!("{:.4}", r.nearest.modulus),
                format!("{:.4}", r.nearest.argument),
                format!("{:.1e}", r.stability),
                format!("{}", r.optimal_order),
                format!("{:.2e}", r.predicted_error),
                format!("{:.2e}", r.measured_error),
                format!("{:.2e}", r.smallest_term),
            ]);
        }
        write!(f, "{table}")?;
        writeln!(
            f,
            "  moved: |y0 - y0'| / |y0| between the diagonal approximants [m/m] and [m-3/m-3]"
        )
    }
}
