//! What `solitary simulate` reports of a run: JSON is the serialisation of [`Report`], the
//! text report its `Display`.

use std::fmt::{self, Write};

use serde::{Serialize, Serializer};

use crate::text::shortest;

use super::{
    ChainRun, End, Launched, Profile, RunStats, STEADY_SPREAD, Setup, Snapshot, Start, Trace,
    UNCHANGED,
};

/// A run with what it was started from.
#[derive(Clone, Copy, Debug)]
pub struct Report<'a> {
    pub setup: &'a Setup,
    pub run: &'a ChainRun,
    /// A ball's velocity rescaled to unit delay, if asked for.
    pub profile: Option<&'a Profile>,
    /// Whether the JSON carries the whole `setup` (worth it only when it is not the paper's
    /// uniform free chain).
    pub with_setup: bool,
}

#[derive(Serialize)]
struct Json<'a> {
    balls: usize,
    /// The first contact's exponent (every contact's, unless `setup` says otherwise).
    n: f64,
    /// The first striker's velocity, or the launched wave's peak; none for velocities given
    /// ball by ball.
    striker_velocity: Option<f64>,
    tolerance: f64,
    final_velocities: &'a [f64],
    energy_error: f64,
    max_energy_drift: f64,
    momentum_error: f64,
    delay: Option<f64>,
    delay_spread: Option<f64>,
    delay_balls: Option<[usize; 2]>,
    /// Whether the gaps between successive peaks settled (see [`super::Delay::steady`]).
    delay_steady: Option<bool>,
    peak_times: &'a [Option<f64>],
    peak_velocities: &'a [Option<f64>],
    final_time: f64,
    stats: RunStats,
    #[serde(skip_serializing_if = "Option::is_none")]
    setup: Option<&'a Setup>,
    #[serde(skip_serializing_if = "Option::is_none")]
    launched: Option<&'a Launched>,
    #[serde(skip_serializing_if = "Option::is_none")]
    snapshot: Option<&'a Snapshot>,
    #[serde(skip_serializing_if = "Option::is_none")]
    profile: Option<ProfileJson<'a>>,
}

#[derive(Serialize)]
struct ProfileJson<'a> {
    ball: usize,
    delay: f64,
    peak_time: f64,
    s: &'a [f64],
    v: &'a [f64],
}

impl Serialize for Report<'_> {
    fn serialize<S: Serializer>(&self, serializer: S) -> Result<S::Ok, S::Error> {
        let run = self.run;
        Json {
            balls: self.setup.balls(),
            n: self.setup.contacts[0].exponent,
            striker_velocity: self.setup.striker_velocity(),
            tolerance: self.setup.tolerance,
            final_velocities: &run.final_velocities,
            energy_error: run.energy_error,
            max_energy_drift: run.max_energy_drift,
            momentum_error: run.momentum_error,
            delay: run.delay.map(|d| d.mean),
            delay_spread: run.delay.map(|d| d.spread),
            delay_balls: run.delay.map(|d| [d.first_ball, d.last_ball]),
            delay_steady: run.delay.map(|d| d.steady),
            peak_times: &run.peak_times,
            peak_velocities: &run.peak_velocities,
            final_time: run.final_time,
            stats: run.stats,
            setup: self.with_setup.then_some(self.setup),
            launched: run.launched.as_ref(),
            snapshot: run.snapshots.first(),
            profile: self.profile.map(|p| ProfileJson {
                ball: p.ball,
                delay: p.delay,
                peak_time: p.peak_time,
                s: &p.s,
                v: &p.velocity,
            }),
        }
        .serialize(serializer)
    }
}

impl fmt::Display for Report<'_> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let (setup, run) = (self.setup, self.run);
        let v = &run.final_velocities;
        let n = v.len();
        write!(
            f,
            "chain of {n} balls, n = {}, ",
            setup.contacts[0].exponent
        )?;
        match &setup.start {
            Start::Strikers(s) => write!(f, "striker velocity {}", shortest(s[0].velocity))?,
            Start::Velocities(_) => write!(f, "velocities given")?,
            Start::Wave { peak, .. } => {
                write!(f, "exact wave of peak velocity {}", shortest(*peak))?
            }
        }
        writeln!(f, ", tolerance {:e}", run.tolerance)?;
        let st = run.stats;
        writeln!(
            f,
            "ran to t = {}: {} steps, {} rejected, {} events",
            Decimals(run.final_time, 6),
            st.steps,
            st.rejected,
            st.events
        )?;
        // A wall pushes: the chain's momentum then changes by the walls' impulse.
        let walled = matches!(setup.left, End::Wall(_)) || matches!(setup.right, End::Wall(_));
        let momentum = if walled {
            "momentum change (P_final - P_0)/|P_0| (the walls push)"
        } else {
            "momentum error"
        };
        writeln!(
            f,
            "energy error (E_final - E_0)/E_0 = {:.2e}; largest drift of KE + PE = {:.2e}; {momentum} = {:.2e}",
            run.energy_error, run.max_energy_drift, run.momentum_error
        )?;
        if let Some(d) = run.delay {
            let fit = if d.steady {
                "steady".to_string()
            } else {
                format!("NOT STEADY: the gaps differ by more than {STEADY_SPREAD:e} of it")
            };
            writeln!(
                f,
                "delay between successive peaks ({fit}; fitted over balls {}..{}) = {} (spread {:.1e})",
                d.first_ball,
                d.last_ball,
                Decimals(d.mean, 12),
                d.spread
            )?;
        }
        if let Some(l) = &run.launched {
            write!(
                f,
                "launched wave (exact delay {}, peak {}): at t = {} its crest is due at ball {:.1}, \
                 and the velocities differ from the exact wave's by at most {:.1e} of the peak",
                Decimals(l.delay, 12),
                shortest(l.peak),
                Decimals(l.time, 6),
                l.crest_at,
                l.shape_change
            )?;
            if !l.unchanged {
                write!(
                    f,
                    " (NOT UNCHANGED: more than {UNCHANGED:e}; a wave wider than the chain is cut \
                     off at its ends)"
                )?;
            }
            if let (Some(d), Some(p)) = (l.delay_change, l.peak_change) {
                write!(
                    f,
                    "; the fitted delay is {d:.1e} off the exact one, the peaks at most {p:.1e}"
                )?;
            }
            writeln!(f)?;
        }
        writeln!(f, "final velocities:")?;
        for (i, x) in v.iter().enumerate() {
            if i < 3 || i + 3 >= n {
                writeln!(f, "  ball {:>4}  {:+.6e}", i + 1, x)?;
            } else if i == 3 {
                writeln!(f, "  ...")?;
            }
        }
        if let Some(snap) = run.snapshots.first() {
            writeln!(
                f,
                "snapshot at t = {} (crest at ball {}):",
                snap.time, snap.crest
            )?;
            for (i, x) in snap.velocities.iter().enumerate() {
                writeln!(f, "  ball {:>4}  {:+.6e}", i + 1, x)?;
            }
        }
        if let Some(p) = self.profile {
            writeln!(
                f,
                "ball {} rescaled to unit delay (b = {:.12}, peak at t = {:.6}):",
                p.ball, p.delay, p.peak_time
            )?;
            for (x, y) in p.s.iter().zip(&p.velocity).step_by(10) {
                writeln!(f, "  s = {x:+.2}  v = {y:.6e}")?;
            }
        }
        Ok(())
    }
}

impl Trace {
    /// `t,energy,momentum` and, per ball `b`, `vb,ub,f_behindb,f_aheadb` (`u` is NaN when
    /// positions were not recorded).
    pub fn csv(&self) -> String {
        let mut s = String::from("t,energy,momentum");
        for b in &self.balls {
            let _ = write!(s, ",v{b},u{b},f_behind{b},f_ahead{b}");
        }
        s.push('\n');
        let positions = self.positions.as_ref();
        for (i, time) in self.times.iter().enumerate() {
            let _ = write!(s, "{time},{:e},{:e}", self.energy[i], self.momentum[i]);
            for b in 0..self.balls.len() {
                let u = positions.map_or(f64::NAN, |p| p[b][i]);
                let _ = write!(
                    s,
                    ",{:e},{:e},{:e},{:e}",
                    self.velocities[b][i], u, self.forces_behind[b][i], self.forces_ahead[b][i]
                );
            }
            s.push('\n');
        }
        s
    }
}

/// A value with a fixed number of decimals, or in scientific notation with as many digits
/// where fixed decimals would print hundreds of digits or none (a chain of stiffness 1e-300
/// runs to t = 1e122).
struct Decimals(f64, usize);

impl fmt::Display for Decimals {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let Decimals(x, digits) = *self;
        if x == 0.0 || (1e-3..1e6).contains(&x.abs()) {
            write!(f, "{x:.digits$}")
        } else {
            write!(f, "{x:.digits$e}")
        }
    }
}
