//! `simulate`: the struck chain of Sec. III, or any chain the command line's flags describe,
//! as the fields of `solitary simulate --format json`.

use pyo3::exceptions::PyTypeError;
use pyo3::prelude::*;
use pyo3::types::PyDict;
use solitary::bignum::Int;
use solitary::numeric::chain::{
    self, ChainConfig, ContactLaw, End, MAX_BALLS, Observe, SeriesTimes, Setup, Start, Striker,
    Trace,
};

use crate::args::{self, Times};
use crate::arrays::{shaped, vector, with_nan};
use crate::errors::{self, input_error};
use crate::json::to_python;
use crate::progress::PyProgress;

/// The step of the series' times when neither `series_times` nor `series_step` is given (as
/// the CLI).
const SERIES_STEP: f64 = 0.5;

/// Where `profile_ball` samples the rescaled velocity: s = -6..6, step 0.05 (as the CLI).
fn profile_samples() -> Vec<f64> {
    (0..=240).map(|i| -6.0 + 0.05 * i as f64).collect()
}

/// Chains longer than this are refused even when forced: the state grows by about 600 bytes a
/// ball, and the setup is allocated before the library's own limit is checked.
const MAX_FORCED_BALLS: usize = 1_000_000;

/// The keyword arguments that describe the chain, as the command line's flags.
struct Chain {
    balls: usize,
    /// `balls` as given (it saturates at `usize::MAX`).
    shown_balls: Int,
    n: f64,
    striker: f64,
    tol: Option<f64>,
    striker_mass: Option<f64>,
    masses: Option<Vec<f64>>,
    wall: Option<String>,
    precompression: Option<f64>,
    init: String,
    velocities: Option<Vec<f64>>,
    until: Option<f64>,
    force: bool,
}

/// The setup those arguments describe (the command line's rules), checked for what would
/// otherwise index or allocate out of bounds before the library's own checks.
fn setup(py: Python<'_>, c: &Chain) -> PyResult<Setup> {
    let (balls, shown) = match (&c.masses, &c.velocities) {
        (Some(m), _) => (m.len(), m.len().to_string()),
        (None, Some(v)) => (v.len(), v.len().to_string()),
        _ => (c.balls, c.shown_balls.to_string()),
    };
    if balls > MAX_FORCED_BALLS {
        return Err(input_error(
            py,
            format!(
                "at most {MAX_FORCED_BALLS} balls are simulated even with force=True (got {shown}; about 600 MB at the limit)"
            ),
        ));
    }
    if balls > MAX_BALLS && !c.force {
        return Err(crate::errors::to_py(
            py,
            &chain::ChainError::TooManyBalls {
                balls,
                limit: MAX_BALLS,
            }
            .into(),
        ));
    }
    let law = ContactLaw {
        stiffness: 1.0,
        exponent: c.n,
    };
    let tolerance = c.tol.unwrap_or_else(|| chain::tolerance_for(balls));
    let mut s = Setup::struck(balls.max(2), law, c.striker, tolerance);
    s.masses.truncate(balls);
    s.contacts.truncate(balls.saturating_sub(1));
    if let Some(m) = &c.masses {
        s.masses.clone_from(m);
    }
    if let Some(m) = c.striker_mass
        && let Some(first) = s.masses.first_mut()
    {
        *first = m;
    }
    match c.wall.as_deref() {
        None => {}
        Some("left") => s.left = End::Wall(law),
        Some("right") => s.right = End::Wall(law),
        Some("both") => (s.left, s.right) = (End::Wall(law), End::Wall(law)),
        Some(other) => {
            return Err(input_error(
                py,
                format!("unknown wall '{other}' (expected left, right or both)"),
            ));
        }
    }
    s.precompression = c.precompression.unwrap_or(0.0);
    s.end_time = c.until;
    s.start = match (&c.velocities, c.init.as_str()) {
        (Some(v), "striker") => Start::Velocities(v.clone()),
        (Some(_), _) => {
            return Err(input_error(py, "give velocities or init='wave', not both"));
        }
        (None, "striker") => Start::Strikers(vec![Striker {
            ball: 1,
            velocity: c.striker,
        }]),
        (None, "wave") => Start::Wave {
            crest: 20.min(balls),
            peak: c.striker,
        },
        (None, other) => {
            return Err(input_error(
                py,
                format!("unknown init '{other}' (expected striker or wave)"),
            ));
        }
    };
    Ok(s)
}

/// Simulates a chain of touching balls (by default the paper's: 100 balls, n = 3/2, struck at
/// one end, Sec. III) with DOP853, every contact opening located as an event, until nothing can
/// change (or ``until``). Keyword arguments are those of ``solitary simulate``.
///
/// Parameters
/// ----------
/// balls : int
///     Number of balls, at least 2 (at most 100000 unless ``force=True``).
/// n : float
///     The force exponent of every contact, n > 1.
/// striker : float
///     The initial velocity of ball 1 (or the peak velocity, with ``init="wave"``).
/// tol : float, optional
///     The integration tolerance; default 1e-14 up to 1000 balls, then 1e-14 * 1000/N down
///     to 1e-15.
/// striker_mass : float, optional
///     The mass of ball 1 (the others have mass 1).
/// masses : sequence of float, optional
///     The mass of every ball, ball 1 first (sets the number of balls).
/// wall : {"left", "right", "both"}, optional
///     A fixed wall at one or both ends, with the contacts' law.
/// precompression : float, optional
///     A static force pressing the chain together first (needs walls at both ends).
/// init : {"striker", "wave"}
///     Ball 1 struck, or the exact travelling wave with its crest at ball 20.
/// velocities : sequence of float, optional
///     Every ball's initial velocity instead (sets the number of balls).
/// until : float, optional
///     Stop at this time (needed between two walls): at most 1e7 units of the motion's own
///     time x/v (1.09 for the paper's striker), 1e10 with ``force``.
/// force : bool
///     Go past the limits of 100000 balls and of 1e7 time units.
/// snapshot : float, optional
///     Also record every ball's velocity at this time (integrated to it, not interpolated).
/// profile_ball : int, optional
///     Also give this ball's velocity rescaled to unit delay, for s = -6..6 (step 0.05); the
///     paper's chain only.
/// series : sequence of int, optional
///     Balls (1 to N) to record over time: velocity, displacement and the forces of their two
///     contacts, read off the integration's dense output, with the chain's energy and momentum.
/// series_times : array_like, optional
///     The times of the series (any order, not negative, not after ``until``).
/// series_step : float, optional
///     Instead, every ``series_step`` from 0 to the end of the run, which need not be known
///     in advance (default 0.5 when ``series_times`` is not given).
/// progress : callable, optional
///     As for :func:`coefficients`; Ctrl-C stops the run.
///
/// Returns
/// -------
/// dict
///     The fields of ``solitary simulate --format json``: ``balls``, ``n``,
///     ``striker_velocity``, ``tolerance``, ``final_velocities`` (array, ball 1 first),
///     ``energy_error``, ``max_energy_drift``, ``momentum_error``, ``delay``, ``delay_spread``,
///     ``delay_balls`` and ``delay_steady`` (None for a chain too short to measure them;
///     ``delay_steady`` False where the gaps never settle, as between walls), ``peak_times`` and
///     ``peak_velocities`` (arrays, NaN for a ball without a maximum), ``final_time``,
///     ``stats`` (dict); ``setup`` for a chain other than uniform with free ends; with
///     ``init="wave"``, ``launched`` = ``{"delay", "peak", "time", "crest_at",
///     "shape_change", "unchanged", "delay_change", "peak_change"}``, the chain against the exact wave
///     when its crest is due ten balls short of the end (or at ``until``); with
///     ``snapshot``, ``snapshot`` = ``{"time", "crest", "velocities"}``; with
///     ``profile_ball``, ``profile`` = ``{"ball", "delay", "peak_time", "s", "v"}``; with
///     ``series``, ``series`` = ``{"balls", "times", "velocities", "positions",
///     "forces_behind", "forces_ahead", "energy", "momentum"}``, the per-ball ones arrays of
///     shape ``(len(balls), len(times))`` (the CLI's ``--series`` CSV).
///
/// Raises
/// ------
/// ValueError
///     For a parameter out of range, a negative snapshot time, a ball not in the chain.
/// solitary.ComputationError
///     If the integration fails.
/// solitary.Interrupted
///     On Ctrl-C.
#[pyfunction]
#[pyo3(signature = (balls = Int::from(100), n = 1.5, *, striker = 1.0, tol = None, striker_mass = None, masses = None, wall = None, precompression = None, init = "striker", velocities = None, until = None, force = false, snapshot = None, profile_ball = None, series = None, series_times = None, series_step = None, progress = None),
    text_signature = "(balls=100, n=1.5, *, striker=1.0, tol=None, striker_mass=None, masses=None, wall=None, precompression=None, init='striker', velocities=None, until=None, force=False, snapshot=None, profile_ball=None, series=None, series_times=None, series_step=None, progress=None)")]
#[allow(clippy::too_many_arguments)]
pub fn simulate<'py>(
    py: Python<'py>,
    balls: Int,
    n: f64,
    striker: f64,
    tol: Option<f64>,
    striker_mass: Option<f64>,
    masses: Option<Vec<f64>>,
    wall: Option<String>,
    precompression: Option<f64>,
    init: &str,
    velocities: Option<Vec<f64>>,
    until: Option<f64>,
    force: bool,
    snapshot: Option<f64>,
    profile_ball: Option<Int>,
    series: Option<Vec<Int>>,
    series_times: Option<Times<'py>>,
    series_step: Option<f64>,
    progress: Option<Py<PyAny>>,
) -> PyResult<Bound<'py, PyDict>> {
    if let Some(callback) = &progress
        && !callback.bind(py).is_callable()
    {
        return Err(PyTypeError::new_err(
            "progress must be callable as progress(label, done, total)",
        ));
    }
    let described = Chain {
        balls: args::count(py, "the number of balls", &balls)?,
        shown_balls: balls.clone(),
        n,
        striker,
        tol,
        striker_mass,
        masses,
        wall,
        precompression,
        init: init.to_string(),
        velocities,
        until,
        force,
    };
    let setup = setup(py, &described)?;
    let paper = setup
        == ChainConfig {
            balls: setup.balls(),
            exponent: n,
            striker_velocity: striker,
            tolerance: setup.tolerance,
        }
        .setup();
    let profile_ball = profile_ball
        .map(|b| args::count(py, "the profile ball", &b))
        .transpose()?;
    if profile_ball.is_some() && !paper {
        return Err(input_error(
            py,
            "profile_ball needs the paper's chain (no other chain arguments)",
        ));
    }
    let mut observe = Observe {
        snapshot_times: snapshot.into_iter().collect(),
        ..Observe::default()
    };
    if let Some(balls) = &series {
        if balls.is_empty() {
            return Err(input_error(py, "series needs at least one ball"));
        }
        observe.series_balls = balls
            .iter()
            .map(|b| args::count(py, "a series ball", b))
            .collect::<PyResult<_>>()?;
        observe.positions = true;
        observe.series_times = match (&series_times, series_step) {
            (Some(_), Some(_)) => {
                return Err(input_error(
                    py,
                    "give series_times or series_step, not both",
                ));
            }
            (Some(t), None) => SeriesTimes::At(args::finite_times(py, t)?.1.into_owned()),
            (None, step) => SeriesTimes::Every(step.unwrap_or(SERIES_STEP)),
        };
    } else if series_times.is_some() || series_step.is_some() {
        return Err(input_error(
            py,
            "series_times and series_step need series (the balls to record)",
        ));
    }
    let config = ChainConfig {
        balls: setup.balls(),
        exponent: n,
        striker_velocity: striker,
        tolerance: setup.tolerance,
    };
    let samples = profile_samples();
    if let Some(ball) = profile_ball {
        chain::check_profile(&config, ball, &samples).map_err(|e| errors::to_py(py, &e))?;
    }
    let progress = PyProgress::new(progress);
    let result = py.detach(|| {
        let run = chain::simulate_setup(&setup, &observe, force, &progress)?;
        let profile = profile_ball
            .map(|ball| chain::profile_after(&config, &run, ball, &samples))
            .transpose()?;
        Ok((run, profile))
    });
    let (run, profile) = progress.finish(py, result)?;
    let d = PyDict::new(py);
    d.set_item("balls", setup.balls())?;
    d.set_item("n", n)?;
    d.set_item("striker_velocity", setup.striker_velocity())?;
    d.set_item("tolerance", setup.tolerance)?;
    d.set_item("final_velocities", vector(py, run.final_velocities))?;
    d.set_item("energy_error", run.energy_error)?;
    d.set_item("max_energy_drift", run.max_energy_drift)?;
    d.set_item("momentum_error", run.momentum_error)?;
    d.set_item("delay", run.delay.map(|x| x.mean))?;
    d.set_item("delay_spread", run.delay.map(|x| x.spread))?;
    d.set_item(
        "delay_balls",
        run.delay.map(|x| (x.first_ball, x.last_ball)),
    )?;
    d.set_item("delay_steady", run.delay.map(|x| x.steady))?;
    d.set_item("peak_times", with_nan(py, &run.peak_times))?;
    d.set_item("peak_velocities", with_nan(py, &run.peak_velocities))?;
    d.set_item("final_time", run.final_time)?;
    d.set_item("stats", to_python(py, &run.stats)?)?;
    if !setup.has_unit_masses_and_free_ends() {
        d.set_item("setup", setup_dict(py, &setup)?)?;
    }
    if let Some(launched) = &run.launched {
        d.set_item("launched", to_python(py, launched)?)?;
    }
    if let Some(snap) = run.snapshots.into_iter().next() {
        let s = PyDict::new(py);
        s.set_item("time", snap.time)?;
        s.set_item("crest", snap.crest)?;
        s.set_item("velocities", vector(py, snap.velocities))?;
        d.set_item("snapshot", s)?;
    }
    if let Some(trace) = run.series {
        d.set_item("series", series_dict(py, trace)?)?;
    }
    if let Some(p) = profile {
        let s = PyDict::new(py);
        s.set_item("ball", p.ball)?;
        s.set_item("delay", p.delay)?;
        s.set_item("peak_time", p.peak_time)?;
        s.set_item("s", vector(py, p.s))?;
        s.set_item("v", vector(py, p.velocity))?;
        d.set_item("profile", s)?;
    }
    Ok(d)
}

/// A series as arrays: one row per ball.
fn series_dict(py: Python<'_>, trace: Trace) -> PyResult<Bound<'_, PyDict>> {
    let shape = [trace.balls.len(), trace.times.len()];
    let rows = |rows: Vec<Vec<f64>>| shaped(py, &shape, rows.concat());
    let d = PyDict::new(py);
    d.set_item("balls", trace.balls)?;
    d.set_item("times", vector(py, trace.times))?;
    d.set_item("velocities", rows(trace.velocities)?)?;
    if let Some(positions) = trace.positions {
        d.set_item("positions", rows(positions)?)?;
    }
    d.set_item("forces_behind", rows(trace.forces_behind)?)?;
    d.set_item("forces_ahead", rows(trace.forces_ahead)?)?;
    d.set_item("energy", vector(py, trace.energy))?;
    d.set_item("momentum", vector(py, trace.momentum))?;
    Ok(d)
}

/// The setup as the command line's JSON lays it out, field by field: serde cannot serialise
/// the library's internally tagged `Start::Strikers(Vec<_>)` (the command line's `setup` field
/// fails for that reason), so the start is written out here.
fn setup_dict<'py>(py: Python<'py>, setup: &Setup) -> PyResult<Bound<'py, PyDict>> {
    let d = PyDict::new(py);
    d.set_item("masses", vector(py, setup.masses.clone()))?;
    d.set_item("contacts", to_python(py, &setup.contacts)?)?;
    d.set_item("left", to_python(py, &setup.left)?)?;
    d.set_item("right", to_python(py, &setup.right)?)?;
    let start = PyDict::new(py);
    match &setup.start {
        Start::Strikers(strikers) => {
            start.set_item("kind", "strikers")?;
            start.set_item("strikers", to_python(py, strikers)?)?;
        }
        Start::Velocities(v) => {
            start.set_item("kind", "velocities")?;
            start.set_item("velocities", vector(py, v.clone()))?;
        }
        other => start.update(to_python(py, other)?.cast::<pyo3::types::PyMapping>()?)?,
    }
    d.set_item("start", start)?;
    d.set_item("precompression", setup.precompression)?;
    d.set_item("tolerance", setup.tolerance)?;
    d.set_item("end_time", setup.end_time)?;
    Ok(d)
}
