//! What `solitary wave --digits` reports: the invariants as decimals of the digits asked, how
//! well they hold, and the wave at chosen times. JSON is the serialisation of
//! [`PreciseSummary`]; the text report is its `Display`.

use std::fmt;

use serde::Serialize;

use super::{Accuracy, PreciseWave};
use crate::bignum::float::Float;
use crate::error::Result;
use crate::numeric::wave::Grid;

/// The multiprecision wave's report.
#[derive(Clone, Debug, Serialize)]
pub struct PreciseSummary {
    pub n: f64,
    pub digits: usize,
    pub bits: usize,
    pub peak_velocity: String,
    pub peak_compression: String,
    pub momentum: String,
    pub kinetic_energy: String,
    pub potential_energy: String,
    pub accuracy: Accuracy,
    pub grids: [Grid; 2],
    /// Values are given for `|t|` up to this ([`PreciseWave::domain`]).
    pub domain: f64,
    pub at: Values,
}

/// The wave at chosen times, as decimals; `t` is the time as given.
#[derive(Clone, Debug, Default, Serialize)]
pub struct Values {
    pub t: Vec<String>,
    pub v: Vec<String>,
    pub compression: Vec<String>,
    pub force: Vec<String>,
    pub ln_v: Vec<String>,
}

impl PreciseSummary {
    /// The report of `w` with its values at `times`, each given as an `f64` (printed) and in
    /// the working precision (evaluated).
    pub fn of(w: &PreciseWave, times: &[(f64, Float)]) -> Result<PreciseSummary> {
        let d = |x: &Float| x.to_decimal(w.digits());
        let mut at = Values::default();
        for (t, exact) in times {
            let ln_v = w.ln_velocity_at(exact)?;
            let ln_r = w.ln_compression_at(exact)?;
            at.t.push(format!("{t}"));
            at.v.push(d(&ln_v.exp()));
            at.compression.push(d(&ln_r.exp()));
            at.force.push(d(&w.force_at(exact)?));
            at.ln_v.push(d(&ln_v));
        }
        Ok(PreciseSummary {
            n: w.n(),
            digits: w.digits(),
            bits: w.bits(),
            peak_velocity: d(w.peak_velocity()),
            peak_compression: d(w.peak_compression()),
            momentum: d(w.momentum()),
            kinetic_energy: d(w.kinetic_energy()),
            potential_energy: d(w.potential_energy()),
            accuracy: w.accuracy(),
            grids: w.grids(),
            domain: w.domain(),
            at,
        })
    }
}

impl fmt::Display for PreciseSummary {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let (acc, g) = (&self.accuracy, &self.grids);
        writeln!(
            f,
            "exact travelling wave, n = {}, {} digits ({} bits), delay 1",
            self.n, self.digits, self.bits
        )?;
        writeln!(f, "peak velocity          {}", self.peak_velocity)?;
        writeln!(f, "peak compression       {}", self.peak_compression)?;
        writeln!(f, "momentum  int v dt     {}", self.momentum)?;
        writeln!(f, "kinetic   int v^2/2    {}", self.kinetic_energy)?;
        writeln!(f, "potential int R^(n+1)/(n+1) {}", self.potential_energy)?;
        writeln!(
            f,
            "residual               {:.1e} (fixed point r = hat * r^n), {:.1e} (v' = R(t)^n - R(t-1)^n)",
            acc.fixed_point, acc.equation
        )?;
        writeln!(
            f,
            "two grids agree to     {:.1e} of the peak ({} and {} points, spacing 1/{} and 1/{})",
            acc.grid_agreement,
            g[0].points,
            g[1].points,
            2 * g[0].per_half_delay,
            2 * g[1].per_half_delay,
        )?;
        if let (Some(edge), Some(overlap)) = (acc.edge_agreement, acc.overlap) {
            writeln!(
                f,
                "far field              two marches agree to {edge:.1e} in v and R (relative), the core to {overlap:.1e}"
            )?;
        }
        let source = if acc.edge_agreement.is_some() {
            "the core, then the far field"
        } else {
            "the core"
        };
        writeln!(
            f,
            "values for             |t| <= {:.2} (from {source})",
            self.domain
        )?;
        let at = &self.at;
        if !at.t.is_empty() {
            writeln!(f, "t,v,R,force,ln_v")?;
            for i in 0..at.t.len() {
                writeln!(
                    f,
                    "{},{},{},{},{}",
                    at.t[i], at.v[i], at.compression[i], at.force[i], at.ln_v[i]
                )?;
            }
        }
        Ok(())
    }
}
