//! An adaptive explicit Runge–Kutta integrator with dense output and event location.
//!
//! The method is DOP853, the Dormand–Prince 8(5,3) pair of Hairer, Nørsett and Wanner: an
//! 8th-order step whose error is estimated from embedded 5th- and 3rd-order solutions, and
//! a 7th-order interpolant (dense output) of every accepted step.
//!
//! # Using it
//!
//! Describe the problem by implementing [`System`] (any `FnMut(t, y, dy)` closure already is
//! one, without events), create a [`Dop853`] at the initial point and call
//! [`Dop853::advance`] until it reports [`Advance::Reached`]. Each call takes one accepted
//! step; [`Dop853::dense`] then gives the solution anywhere inside that step.
//!
//! ```
//! use solitary::ode::{Advance, Dop853, Options};
//!
//! // y'' = -y, y(0) = 1, y'(0) = 0: y = cos t.
//! let mut oscillator = |_t: f64, y: &[f64], dy: &mut [f64]| {
//!     dy[0] = y[1];
//!     dy[1] = -y[0];
//! };
//! let options = Options { rtol: 1e-12, atol: 1e-12, ..Options::default() };
//! let mut solver = Dop853::new(&mut oscillator, 0.0, &[1.0, 0.0], options)?;
//! while solver.advance(&mut oscillator, 10.0)? != Advance::Reached {}
//! assert!((solver.state()[0] - 10f64.cos()).abs() < 1e-10);
//! # Ok::<(), solitary::error::Error>(())
//! ```
//!
//! # Events
//!
//! A system may declare event functions `g_k(t, y)` ([`System::event_value`]), each with a
//! direction and a flag saying whether it stops the integration ([`EventKind`]). After every
//! accepted step the integrator looks for sign changes between the ends of the step and
//! places each root on the dense output with Brent's method, to a few ulps of `t`.
//! Non-terminal events are reported in [`Dop853::events`] and the step stands. At the first
//! terminal event the step is redone so that it ends exactly at the event time (the state
//! there is an integrated one, not an interpolated one) and [`Advance::Stopped`] is returned:
//! the caller may stop, or change its system (for example switch to another right-hand
//! side) and call [`Dop853::system_changed`] before advancing again, after which every
//! function is watched from its new value. If it carries on unchanged, a function that has
//! just fired but lies, by a rounding, still on its old side at the stop is not reported
//! again, so a root is never found twice. As with any such scheme, two roots of one
//! function inside a single step cancel out and go unseen.
//!
//! # Changing the state
//!
//! A system whose activity is confined to a changing part of a large problem (a wave
//! crossing a long chain) integrates only that part and changes its state vector as the part
//! moves: [`Dop853::replace_state`] swaps in a new state, of any dimension, at the current
//! time, and keeps the step size the controller had reached. [`Dop853::retreat`] takes back
//! the last step, for a system that finds after a step that it should have been set up
//! differently for it.
//!
//! # Step-size control
//!
//! The error of a step is measured in the max-norm over components, each scaled by
//! `atol + rtol * max(|y_i|, |y_new_i|)`; a step is accepted when that is at most 1. The next
//! step is `0.9 * err^(-1/8)` times the current one, at least a third and at most six times
//! it, and not larger than the last one after a rejection. If the step would have to fall
//! below `1e-14 |t|`, or the allowed number of steps is used up, the integration fails with
//! [`OdeError::StepSizeTooSmall`] or [`OdeError::TooManySteps`]. The work arrays are allocated
//! in [`Dop853::new`] and only grow when a larger state is swapped in.

mod dense;
mod error;
mod root;
mod tableau;
#[cfg(test)]
mod tests;

pub use dense::{DenseOutput, DenseState};
pub use error::OdeError;

use crate::error::Result;
use tableau::{A, A_EXTRA, ALL_STAGES, B, B3, C, C_EXTRA, D, DENSE_TERMS, E5, FSAL, STAGES};

/// Fraction of the step the error estimate asks for that is actually taken.
const SAFETY: f64 = 0.9;
/// Bounds on the ratio of consecutive steps.
const MIN_GROWTH: f64 = 1.0 / 3.0;
const MAX_GROWTH: f64 = 6.0;
/// The estimate behaves like `h^8`.
const ERROR_EXPONENT: f64 = 1.0 / 8.0;
/// The largest shrink of a step whose error's order was measured by two rejections.
const MAX_MEASURED_SHRINK: f64 = 100.0;
/// A measured order above this is left to the 8th-order rule: a step across a contact
/// opening shows about 5.4, a mix of the kink inside it and the smooth parts, and aiming at
/// it moved the landings that decide when a two-ball contact ends. A step from a closing
/// shows `n + 1` (2.5 for Hertz contacts).
const MAX_MEASURED_ORDER: f64 = 5.0;
/// How much the 3rd-order estimate tempers the 5th-order one (Hairer's choice).
const THIRD_ORDER_WEIGHT: f64 = 0.01;
/// A step that would end this close to the end time is stretched to land on it, rather
/// than leaving a sliver for the next step.
const LANDING_SLACK: f64 = 1.01;
/// The smallest step, relative to `|t|`, before the integrator gives up.
const MIN_STEP_RELATIVE: f64 = 1e-14;
/// Event roots are located to this many ulps of `t`.
const ROOT_ULPS: f64 = 4.0;

/// Read access to one state vector, stored or interpolated.
pub trait StateView {
    /// Component `i` of the state.
    fn component(&self, i: usize) -> f64;
}

impl StateView for [f64] {
    fn component(&self, i: usize) -> f64 {
        self[i]
    }
}

/// Which sign changes of an event function count.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Direction {
    /// From positive to zero or negative.
    Falling,
    /// From negative to zero or positive.
    Rising,
    /// Either way.
    Either,
}

impl Direction {
    /// Whether going from `before` to `after` is a crossing of this kind. A zero `before`
    /// never counts: that is where a function starts or has just fired.
    fn crossed(self, before: f64, after: f64) -> bool {
        let falling = before > 0.0 && after <= 0.0;
        let rising = before < 0.0 && after >= 0.0;
        match self {
            Direction::Falling => falling,
            Direction::Rising => rising,
            Direction::Either => falling || rising,
        }
    }
}

/// How an event function is watched.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct EventKind {
    pub direction: Direction,
    /// Stop the integration at the event (see [`Advance::Stopped`]) instead of just
    /// reporting it.
    pub terminal: bool,
}

/// An ordinary differential equation `y' = f(t, y)`, optionally with event functions.
pub trait System {
    /// Writes `f(t, y)` into `dy` (both have the system's dimension). Non-finite values make
    /// the step fail and be retried smaller.
    fn rhs(&mut self, t: f64, y: &[f64], dy: &mut [f64]);

    /// Number of event functions. It may change only when the state is replaced
    /// ([`Dop853::replace_state`]).
    fn event_count(&self) -> usize {
        0
    }

    /// How event `k` is watched. It may change when the system does (between
    /// [`Dop853::advance`] calls, announced by [`Dop853::system_changed`]).
    fn event_kind(&self, _k: usize) -> EventKind {
        EventKind {
            direction: Direction::Either,
            terminal: false,
        }
    }

    /// The value of event function `k` at `(t, y)`. It is called on stored states and on
    /// the dense output, so it should read only the components it needs.
    fn event_value<V: StateView + ?Sized>(&self, _k: usize, _t: f64, _y: &V) -> f64 {
        0.0
    }

    /// All event values at a stored state, into `out` (of length [`System::event_count`]);
    /// `dy` is `f(t, y)`. Called at the end of every step; override it when the functions
    /// share work or can be read off the derivative.
    fn event_values(&self, t: f64, y: &[f64], _dy: &[f64], out: &mut [f64]) {
        for (k, g) in out.iter_mut().enumerate() {
            *g = self.event_value(k, t, y);
        }
    }
}

impl<F: FnMut(f64, &[f64], &mut [f64])> System for F {
    fn rhs(&mut self, t: f64, y: &[f64], dy: &mut [f64]) {
        self(t, y, dy)
    }
}

/// Tolerances and limits of an integration.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Options {
    /// Relative tolerance.
    pub rtol: f64,
    /// Absolute tolerance.
    pub atol: f64,
    /// First step to try; by default it is estimated from the derivatives at the start.
    pub initial_step: Option<f64>,
    /// Largest step allowed.
    pub max_step: f64,
    /// Steps allowed (accepted and rejected together) before giving up.
    pub max_steps: usize,
}

impl Default for Options {
    fn default() -> Options {
        Options {
            rtol: 1e-10,
            atol: 1e-10,
            initial_step: None,
            max_step: f64::INFINITY,
            max_steps: 1_000_000,
        }
    }
}

impl Options {
    fn validate(&self) -> Result<()> {
        let positive = |x: f64| x > 0.0 && x.is_finite();
        if !positive(self.rtol) || !positive(self.atol) {
            return Err(OdeError::Tolerance {
                rtol: self.rtol,
                atol: self.atol,
            }
            .into());
        }
        if let Some(step) = self.initial_step
            && !positive(step)
        {
            return Err(OdeError::InitialStep { step }.into());
        }
        if self.max_step.is_nan() || self.max_step <= 0.0 {
            return Err(OdeError::MaxStep {
                step: self.max_step,
            }
            .into());
        }
        if self.max_steps == 0 {
            return Err(OdeError::NoStepsAllowed.into());
        }
        Ok(())
    }
}

/// What one [`Dop853::advance`] did.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Advance {
    /// Took a step; the end time is still ahead.
    Stepped,
    /// Took a step that ends exactly at the end time.
    Reached,
    /// Stopped exactly at a terminal event (listed in [`Dop853::events`]).
    Stopped,
}

/// An event located during the last step.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct EventHit {
    /// Index of the event function.
    pub index: usize,
    /// Where its root was placed.
    pub t: f64,
    /// Whether it is terminal (and so the integration stopped here).
    pub terminal: bool,
}

/// Work counters.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, serde::Serialize)]
pub struct Stats {
    /// Accepted steps, including the redone steps that end at terminal events.
    pub steps: usize,
    /// Rejected step attempts.
    pub rejected: usize,
    /// Evaluations of the right-hand side.
    pub rhs_evaluations: usize,
    /// Events located (terminal or not).
    pub events: usize,
}

/// The DOP853 integrator: its current point, its last step and its work arrays.
#[derive(Clone, Debug)]
pub struct Dop853 {
    options: Options,
    dim: usize,
    /// The last accepted step runs from `t_prev` to `t`.
    t_prev: f64,
    t: f64,
    /// Next step to try.
    h: f64,
    /// Whether the CPU has AVX2, detected once.
    #[cfg(target_arch = "x86_64")]
    wide: bool,
    y_prev: Vec<f64>,
    y: Vec<f64>,
    trial: Vec<f64>,
    stage: Vec<f64>,
    /// Stage derivatives, stage-major. Between steps `k[FSAL]` holds `f(t, y)` and `k[0]`
    /// `f(t_prev, y_prev)`.
    k: Vec<f64>,
    dense: Vec<f64>,
    dense_ready: bool,
    dense_t0: f64,
    dense_h: f64,
    dense_end: f64,
    /// Event values at the current point; 0 marks a function that has just fired and is
    /// to be ignored until it moves off zero.
    g: Vec<f64>,
    g_new: Vec<f64>,
    /// The event values before the last step, for [`Dop853::retreat`].
    g_prev: Vec<f64>,
    /// Whether the last step can still be taken back.
    retreatable: bool,
    hits: Vec<EventHit>,
    stats: Stats,
}

impl Dop853 {
    /// Starts an integration of `sys` at `(t0, y0)`.
    pub fn new<S: System>(sys: &mut S, t0: f64, y0: &[f64], options: Options) -> Result<Dop853> {
        options.validate()?;
        if y0.is_empty() {
            return Err(OdeError::EmptyState.into());
        }
        if !t0.is_finite() || y0.iter().any(|y| !y.is_finite()) {
            return Err(OdeError::NonFiniteStart.into());
        }
        let mut solver = Dop853 {
            options,
            dim: 0,
            t_prev: t0,
            t: t0,
            h: 0.0,
            #[cfg(target_arch = "x86_64")]
            wide: std::arch::is_x86_feature_detected!("avx2"),
            y_prev: Vec::new(),
            y: Vec::new(),
            trial: Vec::new(),
            stage: Vec::new(),
            k: Vec::new(),
            dense: Vec::new(),
            dense_ready: false,
            dense_t0: t0,
            dense_h: 0.0,
            dense_end: t0,
            g: Vec::new(),
            g_new: Vec::new(),
            g_prev: Vec::new(),
            retreatable: false,
            hits: Vec::new(),
            stats: Stats::default(),
        };
        solver.install(y0);
        solver.evaluate_here(sys)?;
        solver.collapse_dense();
        solver.h = match options.initial_step {
            Some(h) => h.min(options.max_step),
            None => solver.initial_step(sys),
        };
        Ok(solver)
    }

    /// Sizes the work arrays for `y` and makes it the current state.
    fn install(&mut self, y: &[f64]) {
        let dim = y.len();
        self.dim = dim;
        self.y.clear();
        self.y.extend_from_slice(y);
        self.y_prev.clear();
        self.y_prev.extend_from_slice(y);
        self.trial.resize(dim, 0.0);
        self.stage.resize(dim, 0.0);
        self.k.resize(ALL_STAGES * dim, 0.0);
        self.dense.resize(DENSE_TERMS * dim, 0.0);
    }

    /// The current time.
    pub fn t(&self) -> f64 {
        self.t
    }

    /// The current state.
    pub fn state(&self) -> &[f64] {
        &self.y
    }

    /// `f(t, y)` at the current point.
    pub fn derivative(&self) -> &[f64] {
        &self.k[FSAL * self.dim..(FSAL + 1) * self.dim]
    }

    /// Events located in the last [`Dop853::advance`], in time order. After
    /// [`Advance::Stopped`] they are the terminal event and any found at the same time.
    pub fn events(&self) -> &[EventHit] {
        &self.hits
    }

    /// Work done so far.
    pub fn stats(&self) -> Stats {
        self.stats
    }

    /// Takes one accepted step towards `t_end` (landing on it exactly when it is reached),
    /// then looks for events in it.
    pub fn advance<S: System>(&mut self, sys: &mut S, t_end: f64) -> Result<Advance> {
        if t_end.is_nan() || t_end < self.t {
            return Err(OdeError::Backward { t_end, t: self.t }.into());
        }
        self.hits.clear();
        if t_end == self.t {
            return Ok(Advance::Reached);
        }
        std::mem::swap(&mut self.g_prev, &mut self.g);
        self.g.clone_from(&self.g_prev);
        let reached = self.step(sys, t_end)?;
        self.retreatable = true;
        if !self.g.is_empty() && self.locate_events(sys)? {
            return Ok(Advance::Stopped);
        }
        Ok(if reached {
            Advance::Reached
        } else {
            Advance::Stepped
        })
    }

    /// Takes back the last step of [`Dop853::advance`]: the integrator returns to the point
    /// where it started, with the events watched as they were there. The work counters keep
    /// the step (as rejected). Possible once per step, and not after the state was replaced.
    pub fn retreat(&mut self) -> Result<()> {
        if !self.retreatable {
            return Err(OdeError::NothingToRetreat.into());
        }
        let dim = self.dim;
        std::mem::swap(&mut self.y, &mut self.y_prev);
        self.t = self.t_prev;
        // `k[0]` still holds f at the start of the step.
        self.k.copy_within(0..dim, FSAL * dim);
        std::mem::swap(&mut self.g, &mut self.g_prev);
        self.hits.clear();
        self.stats.steps -= 1;
        self.stats.rejected += 1;
        self.retreatable = false;
        self.collapse_dense();
        Ok(())
    }

    /// Tells the integrator that the system changed at the current point (after
    /// [`Advance::Stopped`], typically): the derivative and the event values are evaluated
    /// afresh, and every event function is watched from its new value on.
    ///
    /// The dense output of the step that ended here remains available only if it was
    /// requested before this call; otherwise it shrinks to the current point.
    pub fn system_changed<S: System>(&mut self, sys: &mut S) -> Result<()> {
        self.evaluate_here(sys)?;
        self.retreatable = false;
        if !self.dense_ready {
            self.collapse_dense();
        }
        Ok(())
    }

    /// Replaces the state, at the current time, by `y` (of any dimension; the system must
    /// already describe it), keeping the step size the controller had reached. As after
    /// [`Dop853::system_changed`], every event function is watched from its new value, and
    /// the dense output shrinks to the current point.
    pub fn replace_state<S: System>(&mut self, sys: &mut S, y: &[f64]) -> Result<()> {
        if y.is_empty() {
            return Err(OdeError::EmptyState.into());
        }
        if y.iter().any(|v| !v.is_finite()) {
            return Err(OdeError::NonFiniteStart.into());
        }
        self.install(y);
        self.t_prev = self.t;
        self.evaluate_here(sys)?;
        self.retreatable = false;
        self.collapse_dense();
        Ok(())
    }

    /// The solution inside the last step (computing the three extra stages it needs the
    /// first time it is asked for). `sys` must be the system that took the step.
    pub fn dense<S: System>(&mut self, sys: &mut S) -> DenseOutput<'_> {
        self.ensure_dense(sys);
        DenseOutput::new(self.dense_t0, self.dense_h, self.dense_end, &self.dense)
    }

    /// Evaluates `f` and the event values at the current point.
    fn evaluate_here<S: System>(&mut self, sys: &mut S) -> Result<()> {
        let dim = self.dim;
        let f = &mut self.k[FSAL * dim..(FSAL + 1) * dim];
        sys.rhs(self.t, &self.y, f);
        self.stats.rhs_evaluations += 1;
        if f.iter().any(|v| !v.is_finite()) {
            return Err(OdeError::NonFiniteDerivative { t: self.t }.into());
        }
        // The next step starts here: f is its first stage.
        self.k.copy_within(FSAL * dim..(FSAL + 1) * dim, 0);
        let events = sys.event_count();
        self.g.resize(events, 0.0);
        self.g_new.resize(events, 0.0);
        let f = &self.k[FSAL * dim..(FSAL + 1) * dim];
        sys.event_values(self.t, &self.y, f, &mut self.g);
        Ok(())
    }

    /// Makes the dense output the current point alone.
    fn collapse_dense(&mut self) {
        self.dense.fill(0.0);
        for (i, &y) in self.y.iter().enumerate() {
            self.dense[i * DENSE_TERMS] = y;
        }
        (self.dense_t0, self.dense_h, self.dense_end) = (self.t, 0.0, self.t);
        self.dense_ready = true;
    }

    /// The starting step of Hairer, Nørsett and Wanner (II.4): a step over which an explicit
    /// Euler step would change the solution by about 1% of its scale, adjusted by the
    /// estimated second derivative.
    fn initial_step<S: System>(&mut self, sys: &mut S) -> f64 {
        let dim = self.dim;
        let Options {
            rtol,
            atol,
            max_step,
            ..
        } = self.options;
        let (f0, rest) = self.k.split_at_mut(dim);
        let f1 = &mut rest[..dim];
        let scale = |y: f64| atol + rtol * y.abs();
        let mut d0: f64 = 0.0;
        let mut d1: f64 = 0.0;
        for (&y, &f) in self.y.iter().zip(f0.iter()) {
            d0 = d0.max(y.abs() / scale(y));
            d1 = d1.max(f.abs() / scale(y));
        }
        let h0 = if d0 < 1e-5 || d1 < 1e-5 {
            1e-6
        } else {
            0.01 * d0 / d1
        };
        let h0 = h0.min(max_step);
        for ((euler, &y), &f) in self.trial.iter_mut().zip(&self.y).zip(f0.iter()) {
            *euler = y + h0 * f;
        }
        sys.rhs(self.t + h0, &self.trial, f1);
        self.stats.rhs_evaluations += 1;
        let mut d2: f64 = 0.0;
        for ((&y, &a), &b) in self.y.iter().zip(f0.iter()).zip(f1.iter()) {
            d2 = d2.max((b - a).abs() / scale(y));
        }
        let d2 = d2 / h0;
        let h1 = if !d2.is_finite() {
            h0 * 1e-3
        } else if d1.max(d2) <= 1e-15 {
            (h0 * 1e-3).max(1e-6)
        } else {
            (0.01 / d1.max(d2)).powf(ERROR_EXPONENT)
        };
        (100.0 * h0).min(h1).min(max_step)
    }

    /// One accepted step from the current point, towards `t_end`, without looking for
    /// events. Returns whether it landed on `t_end`.
    fn step<S: System>(&mut self, sys: &mut S, t_end: f64) -> Result<bool> {
        let dim = self.dim;
        self.k.copy_within(FSAL * dim..(FSAL + 1) * dim, 0);
        std::mem::swap(&mut self.y_prev, &mut self.y);
        let t0 = self.t;
        let mut after_rejection = false;
        // The last rejected attempt from `t0`: its step and error.
        let mut rejected: Option<(f64, f64)> = None;
        loop {
            let mut h = self.h.min(self.options.max_step);
            let landing = t0 + LANDING_SLACK * h >= t_end;
            if landing {
                h = t_end - t0;
            }
            if landing && h < MIN_STEP_RELATIVE * t0.abs() {
                self.sliver(sys, t0, t_end);
                return Ok(true);
            }
            let out_of_steps = self.stats.steps + self.stats.rejected >= self.options.max_steps;
            if out_of_steps || h.is_nan() || h < MIN_STEP_RELATIVE * t0.abs() || t0 + h == t0 {
                // Leave the integrator at the start of the failed step.
                std::mem::swap(&mut self.y_prev, &mut self.y);
                return Err(if out_of_steps {
                    OdeError::TooManySteps {
                        t: t0,
                        max_steps: self.options.max_steps,
                    }
                } else {
                    OdeError::StepSizeTooSmall { t: t0 }
                }
                .into());
            }
            let err = self.attempt(sys, t0, h);
            // `err <= 1.0` is false for NaN too.
            if err <= 1.0 {
                let shrink =
                    (err.powf(ERROR_EXPONENT) / SAFETY).clamp(1.0 / MAX_GROWTH, 1.0 / MIN_GROWTH);
                let mut h_next = h / shrink;
                if after_rejection {
                    h_next = h_next.min(h);
                }
                let t1 = if landing { t_end } else { t0 + h };
                let f1 = &mut self.k[FSAL * dim..(FSAL + 1) * dim];
                sys.rhs(t1, &self.trial, f1);
                self.stats.rhs_evaluations += 1;
                std::mem::swap(&mut self.y, &mut self.trial);
                self.t_prev = t0;
                self.t = t1;
                // A step cut short to land keeps the proposal it interrupted.
                self.h = if landing { h_next.max(self.h) } else { h_next };
                self.dense_ready = false;
                self.stats.steps += 1;
                return Ok(landing);
            }
            after_rejection = true;
            self.stats.rejected += 1;
            self.h = h / rejection_shrink(h, err, rejected);
            rejected = err.is_finite().then_some((h, err));
        }
    }

    /// Lands on `t_end`, closer to `t0` than the smallest step (a time the caller predicted,
    /// a rounding away), by an Euler step: its error, `h^2 |y''| / 2`, is far below any
    /// tolerance. The dense output of the sliver is the straight line.
    fn sliver<S: System>(&mut self, sys: &mut S, t0: f64, t_end: f64) {
        let dim = self.dim;
        let h = t_end - t0;
        for ((y1, &y0), &f0) in self.trial[..dim].iter_mut().zip(&self.y_prev).zip(&self.k) {
            *y1 = y0 + h * f0;
        }
        sys.rhs(
            t_end,
            &self.trial,
            &mut self.k[FSAL * dim..(FSAL + 1) * dim],
        );
        self.stats.rhs_evaluations += 1;
        std::mem::swap(&mut self.y, &mut self.trial);
        self.t_prev = t0;
        self.t = t_end;
        self.stats.steps += 1;
        self.dense.fill(0.0);
        for (i, p) in self.dense[..dim * DENSE_TERMS]
            .chunks_exact_mut(DENSE_TERMS)
            .enumerate()
        {
            p[0] = self.y_prev[i];
            p[1] = self.y[i] - self.y_prev[i];
        }
        (self.dense_t0, self.dense_h, self.dense_end) = (t0, h, t_end);
        self.dense_ready = true;
    }

    /// Computes the stages of a step of size `h` from `(t0, y_prev)` (with `k[0]` already
    /// `f(t0, y_prev)`), puts the 8th-order result in `trial` and returns the scaled error
    /// estimate (infinite if the result is not finite).
    fn attempt<S: System>(&mut self, sys: &mut S, t0: f64, h: f64) -> f64 {
        #[cfg(target_arch = "x86_64")]
        if self.wide {
            // SAFETY: `wide` is set only where the CPU reported AVX2 at run time.
            return unsafe { self.attempt_avx2(sys, t0, h) };
        }
        self.attempt_portable(sys, t0, h)
    }

    /// The same code compiled for 4-wide vectors. Without contraction into fused
    /// multiply-adds (Rust never contracts), the results are bit-for-bit those of the
    /// portable version.
    #[cfg(target_arch = "x86_64")]
    #[target_feature(enable = "avx2")]
    fn attempt_avx2<S: System>(&mut self, sys: &mut S, t0: f64, h: f64) -> f64 {
        self.attempt_portable(sys, t0, h)
    }

    #[inline(always)]
    fn attempt_portable<S: System>(&mut self, sys: &mut S, t0: f64, h: f64) -> f64 {
        let dim = self.dim;
        for s in 1..STAGES {
            let (done, rest) = self.k.split_at_mut(s * dim);
            combine(&mut self.stage, &self.y_prev, h, A[s], done, dim);
            sys.rhs(t0 + C[s] * h, &self.stage, &mut rest[..dim]);
        }
        self.stats.rhs_evaluations += STAGES - 1;
        let Options { rtol, atol, .. } = self.options;
        let (steps, spare) = self.k.split_at_mut((FSAL + 1) * dim);
        let ks: [&[f64]; STAGES] = std::array::from_fn(|j| &steps[j * dim..][..dim]);
        let y0s = &self.y_prev[..dim];
        let trial = &mut self.trial[..dim];
        // The scaled error estimates per component go into the two free stage slots (the
        // extra dense-output stages are computed only after a step is accepted), so that
        // this loop has no reduction in it and vectorizes.
        let (e5s, e3s) = spare[..2 * dim].split_at_mut(dim);
        for i in 0..dim {
            let (mut sum8, mut sum5, mut sum3) = (0.0, 0.0, 0.0);
            for j in 0..STAGES {
                let kj = ks[j][i];
                sum8 += B[j] * kj;
                sum5 += E5[j] * kj;
                sum3 += B3[j] * kj;
            }
            let y0 = y0s[i];
            let y1 = y0 + h * sum8;
            trial[i] = y1;
            let inverse_scale = 1.0 / (atol + rtol * y0.abs().max(y1.abs()));
            e5s[i] = sum5.abs() * inverse_scale;
            e3s[i] = (sum8 - sum3).abs() * inverse_scale;
        }
        if !trial.iter().all(|y| y.is_finite()) {
            return f64::INFINITY;
        }
        let err5 = e5s.iter().fold(0.0, |m: f64, &e| m.max(e));
        let err3 = e3s.iter().fold(0.0, |m: f64, &e| m.max(e));
        // Hairer's blend: behaves like the 5th-order estimate, but is damped where the
        // 3rd-order one shows it to be unreliably small.
        let denominator = (err5 * err5 + THIRD_ORDER_WEIGHT * err3 * err3).sqrt();
        if denominator == 0.0 {
            0.0
        } else {
            h * err5 * err5 / denominator
        }
    }

    /// Looks for sign changes of the event functions over the last step, locates them, and
    /// at the first terminal one cuts the step short. Returns whether it did.
    fn locate_events<S: System>(&mut self, sys: &mut S) -> Result<bool> {
        let dim = self.dim;
        sys.event_values(
            self.t,
            &self.y,
            &self.k[FSAL * dim..(FSAL + 1) * dim],
            &mut self.g_new,
        );
        let crossed = |sys: &S, before: f64, after: f64, k: usize| {
            // Most functions keep their sign; ask for the direction only when one did not.
            let kept =
                before == 0.0 || (before > 0.0 && after > 0.0) || (before < 0.0 && after < 0.0);
            !kept && sys.event_kind(k).direction.crossed(before, after)
        };
        let mut any = false;
        for (k, (&before, &after)) in self.g.iter().zip(&self.g_new).enumerate() {
            any |= crossed(sys, before, after, k);
        }
        if !any {
            std::mem::swap(&mut self.g, &mut self.g_new);
            return Ok(false);
        }
        self.ensure_dense(sys);
        let (t0, t1) = (self.t_prev, self.t);
        let tol = ROOT_ULPS * f64::EPSILON * t0.abs().max(t1.abs());
        let dense = DenseOutput::new(self.dense_t0, self.dense_h, self.dense_end, &self.dense);
        for k in 0..self.g.len() {
            if !crossed(sys, self.g[k], self.g_new[k], k) {
                continue;
            }
            let value = |t: f64| sys.event_value(k, t, &dense.at(t));
            let t = root::brent(value, t0, t1, self.g[k], self.g_new[k], tol);
            self.hits.push(EventHit {
                index: k,
                t,
                terminal: sys.event_kind(k).terminal,
            });
        }
        self.hits.sort_by(|a, b| a.t.total_cmp(&b.t));
        self.stats.events += self.hits.len();
        let Some(stop) = self.hits.iter().find(|hit| hit.terminal).map(|hit| hit.t) else {
            std::mem::swap(&mut self.g, &mut self.g_new);
            return Ok(false);
        };
        // Whatever lies beyond the stop belongs to a trajectory that may now change.
        let dropped = self
            .hits
            .iter()
            .filter(|hit| hit.t > stop + 2.0 * tol)
            .count();
        self.hits.truncate(self.hits.len() - dropped);
        self.stats.events -= dropped;
        self.stop_at(sys, stop)?;
        sys.event_values(
            self.t,
            &self.y,
            &self.k[FSAL * dim..(FSAL + 1) * dim],
            &mut self.g_new,
        );
        // A function placed at the stop but still (by a rounding) on its old side would be
        // found again at once: mark it as just fired instead.
        for hit in &self.hits {
            let (before, now) = (self.g[hit.index], &mut self.g_new[hit.index]);
            if (before > 0.0 && *now > 0.0) || (before < 0.0 && *now < 0.0) {
                *now = 0.0;
            }
        }
        std::mem::swap(&mut self.g, &mut self.g_new);
        Ok(true)
    }

    /// Moves the current point back from the end of the last step to `stop` inside it, by
    /// redoing the step so that it ends there.
    fn stop_at<S: System>(&mut self, sys: &mut S, stop: f64) -> Result<()> {
        let dim = self.dim;
        let proposal = self.h;
        let t0 = self.t_prev;
        let h = stop - t0;
        if h.is_nan() || h < MIN_STEP_RELATIVE * t0.abs() || t0 + h == t0 {
            // Too close to the start to take a step: the interpolant is exact enough, and
            // the dense output of the whole step stays valid up to `stop`.
            let dense = DenseOutput::new(self.dense_t0, self.dense_h, self.dense_end, &self.dense);
            dense.state(stop, &mut self.trial);
            std::mem::swap(&mut self.y, &mut self.trial);
            self.t = stop;
            self.dense_end = stop;
            sys.rhs(self.t, &self.y, &mut self.k[FSAL * dim..(FSAL + 1) * dim]);
            self.stats.rhs_evaluations += 1;
            return Ok(());
        }
        std::mem::swap(&mut self.y, &mut self.y_prev);
        self.t = t0;
        self.k.copy_within(0..dim, FSAL * dim);
        self.h = h;
        while !self.step(sys, stop)? {}
        self.h = proposal;
        Ok(())
    }

    /// Computes the dense output of the last step if it is not there yet.
    fn ensure_dense<S: System>(&mut self, sys: &mut S) {
        if self.dense_ready {
            return;
        }
        let dim = self.dim;
        let t0 = self.t_prev;
        let h = self.t - t0;
        for (e, (&row, &c)) in A_EXTRA.iter().zip(&C_EXTRA).enumerate() {
            let s = FSAL + 1 + e;
            let (done, rest) = self.k.split_at_mut(s * dim);
            combine(&mut self.stage, &self.y_prev, h, row, done, dim);
            sys.rhs(t0 + c * h, &self.stage, &mut rest[..dim]);
        }
        self.stats.rhs_evaluations += A_EXTRA.len();
        let k = &self.k;
        let ks: [&[f64]; ALL_STAGES] = std::array::from_fn(|j| &k[j * dim..][..dim]);
        for (i, p) in self.dense[..dim * DENSE_TERMS]
            .chunks_exact_mut(DENSE_TERMS)
            .enumerate()
        {
            let y0 = self.y_prev[i];
            let diff = self.y[i] - y0;
            let first = h * ks[0][i] - diff;
            p[0] = y0;
            p[1] = diff;
            p[2] = first;
            p[3] = diff - h * ks[FSAL][i] - first;
            for (r, row) in D.iter().enumerate() {
                let mut sum = 0.0;
                for j in 0..ALL_STAGES {
                    sum += row[j] * ks[j][i];
                }
                p[4 + r] = h * sum;
            }
        }
        (self.dense_t0, self.dense_h, self.dense_end) = (t0, h, self.t);
        self.dense_ready = true;
    }
}

/// How much to shrink a rejected step `h` of error `err`, given the attempt rejected before
/// it from the same point. Where the solution is not smooth at the start of the step (a
/// Hertz contact that has just closed: its force grows like `s^1.5`), the error behaves like
/// `h^2.5`, not `h^8`: shrinking by the 8th root, at most 3 times per try, took about nine
/// rejections to find the step. Two rejections measure the order the error actually has, and
/// the third try aims at it.
fn rejection_shrink(h: f64, err: f64, before: Option<(f64, f64)>) -> f64 {
    if !err.is_finite() {
        return 1.0 / MIN_GROWTH;
    }
    let default = (err.powf(ERROR_EXPONENT) / SAFETY).min(1.0 / MIN_GROWTH);
    let Some((h0, e0)) = before else {
        return default;
    };
    let order = (e0 / err).ln() / (h0 / h).ln();
    if !(order.is_finite() && order > 1.0 && order < MAX_MEASURED_ORDER) {
        return default;
    }
    (err.powf(1.0 / order) / SAFETY).clamp(default, MAX_MEASURED_SHRINK)
}

/// `out = y0 + h * sum_j row[j] * k[j]`, accumulating the increment before adding it so
/// that a small increment to a large value is rounded once.
#[inline(always)]
fn combine(out: &mut [f64], y0: &[f64], h: f64, row: &[f64], k: &[f64], dim: usize) {
    // One pass per stage with the row length known at compile time, so that the sum over
    // stages stays in registers.
    macro_rules! by_length {
        ($($n:literal)*) => {
            match row.len() {
                $($n => combine_fixed::<$n>(out, y0, h, row, k, dim),)*
                _ => unreachable!("DOP853 rows have 1 to 15 entries"),
            }
        };
    }
    by_length!(1 2 3 4 5 6 7 8 9 10 11 12 13 14 15)
}

#[inline(always)]
fn combine_fixed<const S: usize>(
    out: &mut [f64],
    y0: &[f64],
    h: f64,
    row: &[f64],
    k: &[f64],
    dim: usize,
) {
    let row: [f64; S] = std::array::from_fn(|j| row[j]);
    let ks: [&[f64]; S] = std::array::from_fn(|j| &k[j * dim..][..dim]);
    let out = &mut out[..dim];
    let y0 = &y0[..dim];
    for i in 0..dim {
        let mut sum = 0.0;
        for j in 0..S {
            sum += row[j] * ks[j][i];
        }
        out[i] = y0[i] + h * sum;
    }
}
