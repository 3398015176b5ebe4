//! One integration of a chain, from the start until nothing can change any more: the
//! driver that keeps the runs of moving balls in the integrator, everything else in free
//! flight or at rest, and moves balls between the two at located events.

use std::cmp::Reverse;
use std::collections::BinaryHeap;

use super::MAX_SAMPLES;
use super::clock::{Clock, SeriesTimes, chronological};
use super::earliest::Earliest;
use super::error::ChainError;
use super::model::{Active, Model, Run, Watch};
use super::setup::{Setup, Start};
use super::wave_start::Launch;
use crate::error::Result;
use crate::ode::{Advance, Direction, Dop853, EventHit, Options, Stats};
use crate::progress::{Progress, checkpoint};

/// Balls at rest kept in a run beyond the last disturbed one, on a side where the run meets
/// balls at rest, and how many are added when fewer remain. Ahead of a wave every
/// compression rises from exactly zero and the forces underflow to zero within a ball of
/// the last non-zero value, so two suffice; a step that reaches the boundary anyway is
/// taken back and redone with more.
const MARGIN: usize = 2;
const GROW: usize = 3;
/// The margin at the start, before any value has had time to underflow: a DOP853 step and
/// its dense output have 15 stages, each of which spreads a disturbance by one component,
/// so 8 balls are always enough for one step.
const FIRST_MARGIN: usize = 8;

/// Velocities that were of the order of `v_scale` carry rounding errors of a few units of
/// `f64::EPSILON * v_scale` after the wave has passed, whatever the tolerance: at 100 000
/// balls and tolerance `1e-15` the balls behind the wave met at up to `1.13e-15` (5 units),
/// and 33 such meetings just above `atol` were integrated as collisions, each for thousands
/// of time units. Approaches below this many units are not resolved.
const ROUNDING: f64 = 16.0;

/// What to record besides the always-kept results.
pub(super) struct Plan<'a> {
    /// Times (any order) at which to stop exactly and keep every velocity.
    pub landings: &'a [f64],
    /// Balls (0-based) whose velocities, forces and (if `positions`) displacements are read
    /// off the dense output at `series_times`; energy and momentum are recorded there too.
    pub series_balls: &'a [usize],
    pub series_times: &'a SeriesTimes,
    pub positions: bool,
}

/// Samples at the series times.
#[derive(Clone, Debug, Default)]
pub(super) struct Samples {
    /// `[ball][time]`, for the series balls.
    pub velocity: Vec<Vec<f64>>,
    pub position: Vec<Vec<f64>>,
    /// Force of the contact behind and ahead of each series ball.
    pub force_behind: Vec<Vec<f64>>,
    pub force_ahead: Vec<Vec<f64>>,
    pub energy: Vec<f64>,
    pub momentum: Vec<f64>,
}

impl Samples {
    /// Makes sure sample `i` of `balls` balls has its place: a grid to the run's end grows
    /// as the run goes, within `limit` samples (times times balls) like a listed one.
    pub(super) fn make_room(&mut self, i: usize, balls: usize, limit: usize) -> Result<()> {
        if i < self.energy.len() {
            return Ok(());
        }
        let count = (i + 1).saturating_mul(balls.max(1));
        if count > limit {
            return Err(ChainError::TooManySamples { count, limit }.into());
        }
        let rows = [
            &mut self.velocity,
            &mut self.position,
            &mut self.force_behind,
            &mut self.force_ahead,
        ];
        for row in rows.into_iter().flatten() {
            row.resize(i + 1, 0.0);
        }
        self.energy.resize(i + 1, 0.0);
        self.momentum.resize(i + 1, 0.0);
        Ok(())
    }
}

pub(super) struct Record {
    pub final_time: f64,
    pub initial_energy: f64,
    pub initial_momentum: f64,
    pub final_energy: f64,
    pub final_momentum: f64,
    pub final_velocities: Vec<f64>,
    /// `(time, velocity)` of each ball's highest velocity maximum.
    pub peaks: Vec<Option<(f64, f64)>>,
    /// Largest `|E(t) - E(0)| / E(0)` over the ends of all steps.
    pub max_energy_drift: f64,
    /// Velocities at each landing, in the order of `Plan::landings`, then at the probe's.
    pub landed: Vec<Vec<f64>>,
    /// A launched wave, with the time at which it is compared with the exact one.
    pub probe: Option<(Launch, f64)>,
    pub samples: Samples,
    /// The exchangeable energy at the end, relative to the initial energy.
    pub unspent_energy: f64,
    pub stats: Stats,
    pub openings: usize,
    pub closings: usize,
    /// Contacts opened behind the wave because their force no longer mattered.
    pub releases: usize,
    /// Collisions slower than the velocity resolution, resolved as instantaneous.
    pub instantaneous: usize,
    /// Steps taken back because a run was too short for them.
    pub retreats: usize,
    /// Largest number of balls integrated at once.
    pub widest: usize,
}

/// A sum of many terms of either sign, carried with its rounding error (Neumaier).
#[derive(Clone, Copy, Debug, Default)]
struct Sum {
    sum: f64,
    carry: f64,
}

impl Sum {
    fn add(&mut self, x: f64) {
        let t = self.sum + x;
        self.carry += if self.sum.abs() >= x.abs() {
            (self.sum - t) + x
        } else {
            (x - t) + self.sum
        };
        self.sum = t;
    }

    fn value(&self) -> f64 {
        self.sum + self.carry
    }
}

/// A predicted closing of a contact between balls in free flight (or a ball and a wall).
#[derive(Clone, Copy, Debug, PartialEq)]
struct Closing {
    t: f64,
    contact: usize,
    stamp: u32,
}

impl Eq for Closing {}

impl Ord for Closing {
    fn cmp(&self, other: &Self) -> std::cmp::Ordering {
        self.t
            .total_cmp(&other.t)
            .then(self.contact.cmp(&other.contact))
            .then(self.stamp.cmp(&other.stamp))
    }
}

impl PartialOrd for Closing {
    fn partial_cmp(&self, other: &Self) -> Option<std::cmp::Ordering> {
        Some(self.cmp(other))
    }
}

/// The whole chain: the integrated runs, and the state of everything outside them.
struct Chain {
    sys: Active,
    /// Velocity of every ball outside the runs (stale inside).
    v: Vec<f64>,
    /// Compression of every contact outside the runs at time `tx` (stale inside); it changes
    /// at the constant rate `v[c-1] - v[c]`.
    x: Vec<f64>,
    tx: Vec<f64>,
    /// Displacement of each tracked ball when outside the runs, at time `tu`.
    u: Vec<f64>,
    tu: Vec<f64>,
    active: Vec<bool>,
    /// The pending closing of each contact outside the runs (infinite when none); `stamp`
    /// invalidates superseded predictions in `real_queue`.
    predicted: Earliest,
    stamp: Vec<u32>,
    /// Whether the valid prediction of each contact is fast enough to be integrated (it
    /// starts a run), and those predictions again, to find the earliest.
    real: Vec<bool>,
    real_queue: BinaryHeap<Reverse<Closing>>,
    /// Balls that joined the runs away from the existing ones.
    extra_members: Vec<usize>,
    /// Energy and momentum outside the runs.
    quiet_energy: Sum,
    quiet_momentum: Sum,
    /// Approaches slower than this are below the velocity resolution.
    resolution: f64,
    /// Membership of the runs changed: rebuild them. `flips` has the old membership of each
    /// ball changed since the last rebuild.
    changed: bool,
    flips: Vec<(usize, bool)>,
    /// The runs' state or outside velocities changed: hand the state back to the integrator.
    params_changed: bool,
    /// A contact of the runs switched: the integrator must re-evaluate.
    switched: bool,
}

impl Chain {
    fn balls(&self) -> usize {
        self.sys.model.balls
    }

    /// Velocity of ball `j` (`-1`, `N`: the walls), outside the runs.
    fn v_out(&self, j: isize) -> f64 {
        if j < 0 || j as usize >= self.balls() {
            0.0
        } else {
            self.v[j as usize]
        }
    }

    fn rate(&self, c: usize) -> f64 {
        self.v_out(c as isize - 1) - self.v_out(c as isize)
    }

    /// Compression of contact `c` (outside the runs) at time `t`.
    fn x_at(&self, c: usize, t: f64) -> f64 {
        self.x[c] + self.rate(c) * (t - self.tx[c])
    }

    fn settle(&mut self, c: usize, t: f64) {
        self.x[c] = self.x_at(c, t);
        self.tx[c] = t;
    }

    fn in_runs(&self, c: usize) -> bool {
        (c > 0 && self.active[c - 1]) || (c < self.balls() && self.active[c])
    }

    fn quiet_contact_energy(&self, c: usize, t: f64) -> f64 {
        if self.sys.is_open(c) {
            0.0
        } else {
            self.sys.model.law[c].energy(self.x_at(c, t))
        }
    }

    fn ball_energy(&self, j: usize, v: f64) -> f64 {
        0.5 * self.sys.model.mass[j] * v * v
    }

    /// Predicts when contact `c`, outside the runs, closes.
    fn predict(&mut self, c: usize) {
        self.stamp[c] = self.stamp[c].wrapping_add(1);
        self.real[c] = false;
        let rate = self.rate(c);
        if self.in_runs(c)
            || !self.sys.model.law[c].present()
            || !self.sys.is_open(c)
            || rate <= 0.0
        {
            self.predicted.set(c, f64::INFINITY);
            return;
        }
        let t = self.tx[c] + ((self.sys.closing_at[c] - self.x[c]) / rate).max(0.0);
        self.predicted.set(c, t);
        if rate >= self.resolution {
            self.real[c] = true;
            self.real_queue.push(Reverse(Closing {
                t,
                contact: c,
                stamp: self.stamp[c],
            }));
        }
    }

    fn valid(&self, closing: &Closing) -> bool {
        closing.stamp == self.stamp[closing.contact]
            && self.predicted.time(closing.contact) == closing.t
    }

    /// Whether a closing fast enough to be integrated is still to come.
    fn real_pending(&mut self) -> Option<f64> {
        while let Some(&Reverse(next)) = self.real_queue.peek() {
            if self.valid(&next) {
                return Some(next.t);
            }
            self.real_queue.pop();
        }
        None
    }

    /// The next predicted closing, without removing it.
    fn next_closing(&self) -> Option<Closing> {
        self.predicted.first().map(|(t, contact)| Closing {
            t,
            contact,
            stamp: self.stamp[contact],
        })
    }

    /// The earliest time at which something outside the runs changes what the integrator
    /// sees: a closing that starts a run, or one next to a run or a tracked ball.
    fn next_landing(&mut self) -> f64 {
        let mut t = f64::INFINITY;
        let n = self.balls();
        for run in &self.sys.runs {
            if run.first >= 1 {
                t = t.min(self.predicted.time(run.first - 1));
            }
            if run.last + 2 <= n {
                t = t.min(self.predicted.time(run.last + 2));
            }
        }
        for &j in &self.sys.tracked {
            t = t
                .min(self.predicted.time(j))
                .min(self.predicted.time(j + 1));
        }
        t.min(self.real_pending().unwrap_or(f64::INFINITY))
    }

    /// Writes the runs' part of `z` (at time `t`) back into the outside state.
    fn write_back(&mut self, z: &[f64], t: f64) {
        for run in &self.sys.runs {
            for j in run.first..=run.last {
                self.v[j] = z[run.v(j)];
            }
            for c in run.first..=run.last + 1 {
                self.x[c] = z[run.x(c)];
                self.tx[c] = t;
            }
        }
        let offset = self.sys.tracked_offset;
        for k in 0..self.sys.tracked.len() {
            self.u[k] = z[offset + k];
            self.tu[k] = t;
        }
    }

    /// Rebuilds the runs from `self.active` and the integrator's state at `t`, moving energy
    /// and momentum between the runs and the outside with the balls and contacts.
    fn set_active(&mut self, j: usize, value: bool) {
        if self.active[j] != value {
            self.flips.push((j, self.active[j]));
            self.active[j] = value;
            self.changed = true;
        }
    }

    fn rebuild(&mut self, t: f64) -> Vec<f64> {
        let n = self.balls();
        let mut flips = std::mem::take(&mut self.flips);
        // The first recorded value of each ball is its membership before.
        flips.sort_by_key(|&(j, _)| j);
        flips.dedup_by_key(|&mut (j, _)| j);
        let was_active = |j: usize| match flips.binary_search_by_key(&j, |&(k, _)| k) {
            Ok(i) => flips[i].1,
            Err(_) => self.active[j],
        };
        // The balls and contacts whose side changed, from the old and new runs.
        let mut candidates: Vec<(usize, usize)> =
            self.sys.runs.iter().map(|r| (r.first, r.last)).collect();
        let mut runs: Vec<(usize, usize)> = Vec::new();
        // Re-derive runs from the membership near the old ones and any new members.
        candidates.sort_unstable();
        let mut touched: Vec<usize> = Vec::new();
        for &(a, b) in &candidates {
            let lo = a.saturating_sub(GROW + 2 * MARGIN + 2);
            let hi = (b + GROW + 2 * MARGIN + 2).min(n - 1);
            touched.extend(lo..=hi);
        }
        touched.append(&mut self.extra_members);
        touched.sort_unstable();
        touched.dedup();
        for &j in &touched {
            if !self.active[j] {
                continue;
            }
            match runs.last_mut() {
                Some((_, last)) if *last + 1 == j => *last = j,
                Some((_, last)) if *last >= j => {}
                _ => runs.push((j, j)),
            }
        }
        // A run may continue past the scanned neighbourhood (it grew): extend each to its
        // full membership.
        for r in &mut runs {
            while r.0 > 0 && self.active[r.0 - 1] {
                r.0 -= 1;
            }
            while r.1 + 1 < n && self.active[r.1 + 1] {
                r.1 += 1;
            }
        }
        runs.sort_unstable();
        runs.dedup();
        let mut merged: Vec<(usize, usize)> = Vec::new();
        for (a, b) in runs {
            match merged.last_mut() {
                Some((_, last)) if a <= *last + 1 => *last = (*last).max(b),
                _ => merged.push((a, b)),
            }
        }
        // Energy and momentum of balls and contacts changing sides.
        for &j in &touched {
            let (was, is) = (was_active(j), self.active[j]);
            if was != is {
                let e = self.ball_energy(j, self.v[j]);
                let p = self.sys.model.mass[j] * self.v[j];
                if is {
                    self.quiet_energy.add(-e);
                    self.quiet_momentum.add(-p);
                } else {
                    self.quiet_energy.add(e);
                    self.quiet_momentum.add(p);
                }
            }
        }
        let mut contacts: Vec<usize> = touched.iter().flat_map(|&j| [j, j + 1]).collect();
        contacts.dedup();
        for &c in &contacts {
            let was = (c > 0 && was_active(c - 1)) || (c < n && was_active(c));
            let is = self.in_runs(c);
            if was != is {
                let e = self.quiet_contact_energy(c, t);
                self.quiet_energy.add(if is { -e } else { e });
                if !is {
                    self.tx[c] = t;
                }
            }
        }
        // New runs and their state.
        let mut z = Vec::new();
        self.sys.runs.clear();
        for (first, last) in merged {
            let mut run = Run {
                first,
                last,
                offset: z.len(),
                outside: [
                    self.v_out(first as isize - 1),
                    self.v_out(last as isize + 1),
                ],
                held: [None, None],
            };
            for c in first..=last + 1 {
                z.push(self.x_at(c, t));
            }
            z.extend_from_slice(&self.v[first..=last]);
            // A boundary contact closed against a ball at rest must keep its force.
            if first > 0 && !self.sys.is_open(first) {
                run.held[0] = Some(self.sys.force(first, z[run.x(first)]));
            }
            if last + 1 < n && !self.sys.is_open(last + 1) {
                run.held[1] = Some(self.sys.force(last + 1, z[run.x(last + 1)]));
            }
            self.sys.runs.push(run);
        }
        self.sys.tracked_offset = z.len();
        for k in 0..self.sys.tracked.len() {
            let j = self.sys.tracked[k];
            z.push(self.u[k] + self.v[j] * (t - self.tu[k]));
            self.sys.tracked_outside[k] = (!self.active[j]).then_some(self.v[j]);
        }
        self.sys.index_events();
        // Predictions for the contacts that left or joined the runs.
        for &c in &contacts {
            self.predict(c);
        }
        self.changed = false;
        z
    }
}

/// The scales the tolerance refers to: the largest initial velocity, and the compression
/// that would hold its kinetic energy in one contact.
pub(super) fn scales(setup: &Setup, v0: f64) -> (f64, f64) {
    let law = setup.contacts[0];
    let m = setup.masses[0];
    let n = law.exponent;
    // ((n+1) m v^2 / (2k))^(1/(n+1)), in logarithms so that tiny or huge speeds do not
    // underflow on the way.
    let ln_x = (((n + 1.0) * m / (2.0 * law.stiffness)).ln() + 2.0 * v0.ln()) / (n + 1.0);
    (v0, ln_x.exp())
}

/// The steps of a run's progress to its end time.
const PERMILLE: u64 = 1000;

/// The motion's own time: the compression scale over the velocity scale.
pub(super) fn time_unit(setup: &Setup, v0: f64) -> f64 {
    let (v, x) = scales(setup, v0);
    x / v
}

/// Steps (accepted and rejected) a run may take before it is taken to be stuck: about 25
/// a ball cross the chain, and a run to an end time keeps colliding between walls (110 to
/// 180 a unit of [`time_unit`] for 20 to 60 balls, growing with the length), so it gets
/// ten times that for its duration.
fn step_budget(balls: usize, duration: Option<f64>) -> usize {
    let crossing = 100_000.0 + 10_000.0 * balls as f64;
    let colliding = duration.map_or(0.0, |units| units * (1_000.0 + 20.0 * balls as f64));
    // Saturates: the duration is bounded before the run (HARD_MAX_DURATION).
    (crossing + colliding) as usize
}

/// Velocities, compressions, and the exact wave a run starts from if it does.
type InitialState = (Vec<f64>, Vec<f64>, Option<Launch>);

/// The initial velocities and compressions of a setup, and the exact wave it launches.
pub(super) fn initial_state(setup: &Setup, model: &Model) -> Result<InitialState> {
    let n = setup.balls();
    let mut x = model.rest.clone();
    let v = match &setup.start {
        Start::Strikers(strikers) => {
            let mut v = vec![0.0; n];
            for s in strikers {
                v[s.ball - 1] = s.velocity;
            }
            v
        }
        Start::Velocities(v) => v.clone(),
        Start::Wave { crest, peak } => {
            let launch = Launch::new(setup, *crest, *peak)?;
            let (v, xw) = launch.place(n)?;
            x[1..n].copy_from_slice(&xw);
            return Ok((v, x, Some(launch)));
        }
    };
    Ok((v, x, None))
}

/// Integrates `setup` (already validated).
pub(super) fn run(setup: &Setup, plan: &Plan, progress: &dyn Progress) -> Result<Record> {
    let model = Model::new(setup);
    let n = model.balls;
    let (v0s, x0s, launch) = initial_state(setup, &model)?;
    // A launched wave is compared with the exact one at a time of its own, after the
    // landings asked for.
    let probe = match &launch {
        Some(l) => l.probe(n, setup.end_time)?,
        None => None,
    };
    let landings: Vec<f64> = plan.landings.iter().copied().chain(probe).collect();
    let v_max = v0s.iter().fold(0.0f64, |m, v| m.max(v.abs()));
    let (v_scale, x_scale) = scales(setup, v_max);
    let atol = setup.tolerance * v_scale.min(x_scale);
    let engaged: Vec<f64> = model
        .law
        .iter()
        .map(|l| if l.present() { 1.0 } else { 0.0 })
        .collect();
    let mut sys = Active::new(model, engaged);
    if plan.positions {
        sys.tracked = plan.series_balls.to_vec();
    }
    sys.tracked_outside = vec![None; sys.tracked.len()];
    let tracked = sys.tracked.len();
    let mut chain = Chain {
        sys,
        v: v0s,
        x: x0s,
        tx: vec![0.0; n + 1],
        u: vec![0.0; tracked],
        tu: vec![0.0; tracked],
        active: vec![false; n],
        predicted: Earliest::new(n + 1),
        stamp: vec![0; n + 1],
        real: vec![false; n + 1],
        real_queue: BinaryHeap::new(),
        extra_members: Vec::new(),
        quiet_energy: Sum::default(),
        quiet_momentum: Sum::default(),
        resolution: atol.max(ROUNDING * f64::EPSILON * v_scale),
        changed: false,
        params_changed: false,
        switched: false,
        flips: Vec::new(),
    };
    // Everything starts outside; the disturbed balls and their margins join the runs.
    for j in 0..n {
        chain.quiet_energy.add(chain.ball_energy(j, chain.v[j]));
        chain
            .quiet_momentum
            .add(chain.sys.model.mass[j] * chain.v[j]);
    }
    for c in 0..=n {
        let e = chain.quiet_contact_energy(c, 0.0);
        chain.quiet_energy.add(e);
    }
    let initial_energy = chain.quiet_energy.value();
    let initial_momentum = chain.quiet_momentum.value();
    let disturbed: Vec<usize> = (0..n).filter(|&j| disturbed_outside(&chain, j)).collect();
    for &j in &disturbed {
        for k in j.saturating_sub(FIRST_MARGIN)..=(j + FIRST_MARGIN).min(n - 1) {
            chain.set_active(k, true);
            chain.extra_members.push(k);
        }
    }
    let z = chain.rebuild(0.0);
    for c in 0..=n {
        chain.predict(c);
    }

    let options = Options {
        rtol: setup.tolerance,
        atol,
        max_steps: step_budget(n, setup.end_time.map(|t| t / time_unit(setup, v_max))),
        ..Options::default()
    };
    let mut solver = if z.is_empty() {
        None
    } else {
        Some(Dop853::new(&mut chain.sys, 0.0, &z, options)?)
    };
    // Work of the integrators already dropped (when every ball flew freely).
    let mut spent = Stats::default();
    let mut now = 0.0;
    let landing_order = chronological(&landings);
    let mut clock = Clock::new(plan.series_times);
    let nseries = plan.series_balls.len();
    let ntimes = clock.listed();
    let grid = |rows: usize| vec![vec![0.0; ntimes]; rows];
    let mut record = Record {
        final_time: 0.0,
        initial_energy,
        initial_momentum,
        final_energy: 0.0,
        final_momentum: 0.0,
        final_velocities: Vec::new(),
        peaks: vec![None; n],
        max_energy_drift: 0.0,
        landed: vec![Vec::new(); landings.len()],
        probe: None,
        samples: Samples {
            velocity: grid(nseries),
            position: grid(if plan.positions { nseries } else { 0 }),
            force_behind: grid(nseries),
            force_ahead: grid(nseries),
            energy: vec![0.0; ntimes],
            momentum: vec![0.0; ntimes],
        },
        unspent_energy: 0.0,
        stats: Stats::default(),
        openings: 0,
        closings: 0,
        releases: 0,
        instantaneous: 0,
        retreats: 0,
        widest: 0,
    };
    let mut next_landing = 0;
    // Compression below which a contact behind the wave is released; known once a ball has
    // peaked. A force F sustained for the whole run changes a velocity by F/m times its
    // duration, which the pace of the wave so far estimates; below `atol` it does not matter.
    let mut latest_peak: Option<usize> = None;
    let mut duration = setup.end_time.unwrap_or(0.0);
    let m_min = setup.masses.iter().copied().fold(f64::INFINITY, f64::min);
    let mut hits: Vec<EventHit> = Vec::new();
    // The runs' state after each step, in one buffer for the whole run.
    let mut z: Vec<f64> = Vec::new();
    let end_time = setup.end_time.unwrap_or(f64::INFINITY);
    // A run to an end time is measured by its time (between walls the wave reaches the far
    // end early and keeps going), any other by the balls the wave has reached.
    let (label, total) = if end_time.is_finite() {
        (
            format!("simulating the chain of {n} balls to t = {end_time}"),
            PERMILLE,
        )
    } else {
        (format!("simulating the chain of {n} balls"), n as u64)
    };
    progress.stage(&label, total);
    let mut iterations: u64 = 0;
    loop {
        iterations += 1;
        if iterations.is_multiple_of(1024) {
            checkpoint(progress)?;
            progress.advance(if end_time.is_finite() {
                (now / end_time * PERMILLE as f64) as u64
            } else {
                latest_peak.map_or(0, |j| j as u64 + 1)
            });
        }
        let landing = landing_order
            .get(next_landing)
            .map_or(f64::INFINITY, |&i| landings[i]);
        let target = landing.min(chain.next_landing()).min(end_time);
        hits.clear();
        let mut outcome = Advance::Reached;
        match solver.as_mut() {
            Some(s) => {
                outcome = s.advance(&mut chain.sys, target)?;
                if chain.sys.leaked.replace(false) {
                    // A resting ball outside felt the step: take it back, integrate more balls.
                    s.retreat()?;
                    record.retreats += 1;
                    let z = s.state().to_vec();
                    chain.write_back(&z, now);
                    widen(&mut chain, &z, GROW + MARGIN, true);
                    let z = chain.rebuild(now);
                    s.replace_state(&mut chain.sys, &z)?;
                    continue;
                }
                now = s.t();
                hits.extend_from_slice(s.events());
            }
            None => {
                // Every ball flies freely: go to the next thing that happens.
                let next = chain.next_closing().map_or(f64::INFINITY, |c| c.t);
                let t = target.min(next);
                if !t.is_finite() {
                    break;
                }
                now = t;
            }
        }
        let t = now;

        // Peaks and samples inside the step, in time order with the free-flight collisions
        // (which change velocities outside the runs).
        if let Some(s) = solver.as_mut()
            && hits.iter().any(|hit| !hit.terminal)
        {
            let dense = s.dense(&mut chain.sys);
            for hit in hits.iter().filter(|hit| !hit.terminal) {
                if let Watch::Peak(j) = chain.sys.watches[hit.index] {
                    let v = dense.component(run_of(&chain.sys.runs, j).v(j), hit.t);
                    if record.peaks[j].is_none_or(|(_, best)| v > best) {
                        record.peaks[j] = Some((hit.t, v));
                    }
                    if latest_peak.is_none_or(|ball| j > ball) {
                        latest_peak = Some(j);
                        if setup.end_time.is_none() {
                            duration = hit.t / j.max(1) as f64 * n as f64;
                        }
                    }
                }
            }
        }
        z.clear();
        if let Some(s) = solver.as_ref() {
            z.extend_from_slice(s.state());
        }
        loop {
            let closing = chain.next_closing().filter(|c| c.t <= t);
            let sample = clock.due(t);
            match (closing, sample) {
                (Some(c), s) if s.is_none_or(|(_, ts)| c.t < ts) => {
                    collide_outside(&mut chain, c, &mut record);
                }
                (_, Some((i, ts))) => {
                    record.samples.make_room(i, nseries, MAX_SAMPLES)?;
                    sample_at(&mut chain, solver.as_mut(), plan, i, ts, &mut record);
                    clock.advance();
                }
                (None, None) => break,
                (Some(_), None) => unreachable!("handled by the first arm"),
            }
        }
        if outcome == Advance::Stopped {
            for hit in hits.iter().filter(|hit| hit.terminal) {
                if let Watch::Contact(c) = chain.sys.watches[hit.index] {
                    switch_contact(&mut chain, &mut z, c, t, &mut record);
                }
            }
        }
        // Release contacts behind the wave whose force no longer matters.
        if latest_peak.is_some() && duration > 0.0 {
            let released = release(&mut chain, &z, &record.peaks, atol, m_min, duration);
            record.releases += released;
            chain.switched |= released > 0;
        }
        // Balls that stopped interacting leave the runs; runs approaching balls at rest grow.
        trim(&mut chain);
        widen(&mut chain, &z, GROW, false);
        if chain.changed {
            chain.write_back(&z, t);
            z = chain.rebuild(t);
            if z.is_empty() {
                if let Some(s) = solver.take() {
                    add_stats(&mut spent, s.stats());
                }
            } else {
                match solver.as_mut() {
                    Some(s) => s.replace_state(&mut chain.sys, &z)?,
                    None => solver = Some(Dop853::new(&mut chain.sys, t, &z, options)?),
                }
            }
        } else if let Some(s) = solver.as_mut() {
            if chain.params_changed {
                s.replace_state(&mut chain.sys, &z)?;
            } else if chain.switched || outcome == Advance::Stopped {
                s.system_changed(&mut chain.sys)?;
            }
        }
        chain.params_changed = false;
        chain.switched = false;
        let widest: usize = chain.sys.runs.iter().map(|r| r.last - r.first + 1).sum();
        record.widest = record.widest.max(widest);

        let (active_energy, unspent) = run_energies(&chain, &z);
        let energy = chain.quiet_energy.value() + active_energy;
        record.max_energy_drift = record
            .max_energy_drift
            .max((energy - initial_energy).abs() / initial_energy);
        while let Some(&i) = landing_order.get(next_landing) {
            if landings[i] > t {
                break;
            }
            record.landed[i] = velocities(&chain, &z);
            next_landing += 1;
        }
        if t >= end_time {
            record.unspent_energy = unspent / initial_energy;
            break;
        }
        let quiet_now = chain.sys.runs.is_empty() || unspent <= setup.tolerance * initial_energy;
        if quiet_now && chain.real_pending().is_none() && setup.end_time.is_none() {
            record.unspent_energy = unspent / initial_energy;
            break;
        }
    }
    progress.advance(total);

    // From here on every ball flies freely: later requests see the final state.
    let t = now;
    if let Some(s) = solver.as_ref() {
        let z = s.state().to_vec();
        chain.write_back(&z, t);
        add_stats(&mut spent, s.stats());
    }
    let final_velocities = chain.v.clone();
    for &i in &landing_order[next_landing..] {
        record.landed[i] = final_velocities.clone();
    }
    while let Some((i, ts)) = clock.after_end(t) {
        record.samples.make_room(i, nseries, MAX_SAMPLES)?;
        sample_outside(&chain, plan, i, ts, &mut record);
        clock.advance();
    }
    let mut energy = Sum::default();
    let mut momentum = Sum::default();
    for (j, &v) in final_velocities.iter().enumerate() {
        energy.add(chain.ball_energy(j, v));
        momentum.add(chain.sys.model.mass[j] * v);
    }
    for c in 0..=n {
        energy.add(chain.quiet_contact_energy(c, t));
    }
    record.final_energy = energy.value();
    record.final_momentum = momentum.value();
    record.final_time = t;
    record.final_velocities = final_velocities;
    record.stats = spent;
    record.probe = launch.zip(probe);
    Ok(record)
}

fn add_stats(total: &mut Stats, more: Stats) {
    total.steps += more.steps;
    total.rejected += more.rejected;
    total.rhs_evaluations += more.rhs_evaluations;
    total.events += more.events;
}

fn run_of(runs: &[Run], j: usize) -> &Run {
    &runs[runs.partition_point(|r| r.last < j)]
}

/// Whether ball `j`, outside the runs, differs from rest.
fn disturbed_outside(chain: &Chain, j: usize) -> bool {
    let model = &chain.sys.model;
    chain.v[j] != 0.0 || chain.x[j] != model.rest[j] || chain.x[j + 1] != model.rest[j + 1]
}

/// Everything outside the runs, at time `ts`, into sample `i`.
fn sample_outside(chain: &Chain, plan: &Plan, i: usize, ts: f64, record: &mut Record) {
    let s = &mut record.samples;
    for (b, &j) in plan.series_balls.iter().enumerate() {
        s.velocity[b][i] = chain.v[j];
        s.force_behind[b][i] = chain.sys.force(j, chain.x_at(j, ts));
        s.force_ahead[b][i] = chain.sys.force(j + 1, chain.x_at(j + 1, ts));
        if plan.positions {
            s.position[b][i] = chain.u[b] + chain.v[j] * (ts - chain.tu[b]);
        }
    }
    let mut energy = chain.quiet_energy;
    let mut momentum = chain.quiet_momentum;
    for run in &chain.sys.runs {
        for j in run.first..=run.last {
            energy.add(chain.ball_energy(j, chain.v[j]));
            momentum.add(chain.sys.model.mass[j] * chain.v[j]);
        }
        for c in run.first..=run.last + 1 {
            energy.add(chain.quiet_contact_energy(c, ts));
        }
    }
    s.energy[i] = energy.value();
    s.momentum[i] = momentum.value();
}

/// Sample `i` at `ts` inside the last step: the runs from the dense output.
fn sample_at(
    chain: &mut Chain,
    solver: Option<&mut Dop853>,
    plan: &Plan,
    i: usize,
    ts: f64,
    record: &mut Record,
) {
    let Some(solver) = solver else {
        sample_outside(chain, plan, i, ts, record);
        return;
    };
    let dense = solver.dense(&mut chain.sys);
    let sys = &chain.sys;
    let s = &mut record.samples;
    let x_of = |c: usize| {
        if chain.in_runs(c) {
            dense.component(run_of(&sys.runs, c.saturating_sub(1)).x(c), ts)
        } else {
            chain.x_at(c, ts)
        }
    };
    for (b, &j) in plan.series_balls.iter().enumerate() {
        s.velocity[b][i] = if chain.active[j] {
            dense.component(run_of(&sys.runs, j).v(j), ts)
        } else {
            chain.v[j]
        };
        s.force_behind[b][i] = sys.force(j, x_of(j));
        s.force_ahead[b][i] = sys.force(j + 1, x_of(j + 1));
        if plan.positions {
            s.position[b][i] = dense.component(sys.tracked_offset + b, ts);
        }
    }
    let mut energy = chain.quiet_energy;
    let mut momentum = chain.quiet_momentum;
    for run in &sys.runs {
        for j in run.first..=run.last {
            let v = dense.component(run.v(j), ts);
            energy.add(chain.ball_energy(j, v));
            momentum.add(sys.model.mass[j] * v);
        }
        for c in run.first..=run.last + 1 {
            if !sys.is_open(c) {
                energy.add(sys.model.law[c].energy(dense.component(run.x(c), ts)));
            }
        }
    }
    s.energy[i] = energy.value();
    s.momentum[i] = momentum.value();
}

/// Every velocity, inside the runs from `z`.
fn velocities(chain: &Chain, z: &[f64]) -> Vec<f64> {
    let mut v = chain.v.clone();
    for run in &chain.sys.runs {
        for (j, vj) in v.iter_mut().enumerate().take(run.last + 1).skip(run.first) {
            *vj = z[run.v(j)];
        }
    }
    v
}

/// The energy of the runs, and the part of it (with the approaches at their contacts) that
/// contacts could still exchange.
fn run_energies(chain: &Chain, z: &[f64]) -> (f64, f64) {
    let sys = &chain.sys;
    let mut kinetic = 0.0;
    let mut elastic = 0.0;
    let mut closing = 0.0;
    for run in &sys.runs {
        for j in run.first..=run.last {
            let v = z[run.v(j)];
            kinetic += 0.5 * sys.model.mass[j] * v * v;
        }
        for c in run.first..=run.last + 1 {
            let law = &sys.model.law[c];
            if !law.present() {
                continue;
            }
            if !sys.is_open(c) {
                elastic += law.energy(z[run.x(c)]);
            }
            let behind = if c > run.first {
                z[run.v(c - 1)]
            } else {
                run.outside[0]
            };
            let ahead = if c <= run.last {
                z[run.v(c)]
            } else {
                run.outside[1]
            };
            let approach = (behind - ahead).max(0.0);
            closing += 0.25 * approach * approach;
        }
    }
    (kinetic + elastic, elastic + closing)
}

/// Instantaneous elastic collision of balls `c-1` and `c` (either may be a wall, of
/// infinite mass) moving at `va` and `vb`: the velocities after it.
fn bounce(model: &Model, c: usize, va: f64, vb: f64) -> (f64, f64) {
    let n = model.balls;
    if c == 0 {
        return (0.0, -vb);
    }
    if c == n {
        return (-va, 0.0);
    }
    let (ma, mb) = (model.mass[c - 1], model.mass[c]);
    if ma == mb {
        return (vb, va);
    }
    let total = ma + mb;
    (
        ((ma - mb) * va + 2.0 * mb * vb) / total,
        ((mb - ma) * vb + 2.0 * ma * va) / total,
    )
}

/// A predicted closing outside the runs, at or before the current time (at it when it
/// touches a run or a tracked ball, or starts a run).
fn collide_outside(chain: &mut Chain, closing: Closing, record: &mut Record) {
    let c = closing.contact;
    let n = chain.balls();
    let tc = closing.t;
    for j in [c.wrapping_sub(1), c] {
        if j < n && !chain.active[j] {
            chain.settle_ball(j, tc);
        }
    }
    if chain.real[c] {
        // Fast enough to integrate: the balls start a run, with the contact closed.
        chain.predicted.set(c, f64::INFINITY);
        chain.real[c] = false;
        chain.sys.toggle(c);
        record.closings += 1;
        for j in [c.wrapping_sub(1), c] {
            if j < n {
                chain.set_active(j, true);
                chain.extra_members.push(j);
            }
        }
        chain.changed = true;
        return;
    }
    // Below the velocity resolution: an instantaneous elastic collision.
    let va = chain.v_out(c as isize - 1);
    let vb = chain.v_out(c as isize);
    let (wa, wb) = bounce(&chain.sys.model, c, va, vb);
    record.instantaneous += 1;
    if c >= 1 {
        chain.set_outside_velocity(c - 1, wa);
        chain.predict(c - 1);
    }
    chain.predict(c);
    if c < n {
        chain.set_outside_velocity(c, wb);
        chain.predict(c + 1);
    }
}

impl Chain {
    /// Brings the contacts and displacement of ball `j` (outside the runs) to time `t`
    /// before its velocity changes.
    fn settle_ball(&mut self, j: usize, t: f64) {
        for c in [j, j + 1] {
            if !self.in_runs(c) {
                self.settle(c, t);
            }
        }
        for k in 0..self.sys.tracked.len() {
            if self.sys.tracked[k] == j {
                self.u[k] += self.v[j] * (t - self.tu[k]);
                self.tu[k] = t;
            }
        }
    }

    /// Changes the velocity of ball `j`, outside the runs and already settled, in a
    /// collision: its bookkeeping, and the runs and tracks that see it. The caller
    /// predicts its contacts again (once each when both balls of a contact change).
    fn set_outside_velocity(&mut self, j: usize, w: f64) {
        let old = self.v[j];
        self.quiet_energy
            .add(self.ball_energy(j, w) - self.ball_energy(j, old));
        self.quiet_momentum.add(self.sys.model.mass[j] * (w - old));
        self.v[j] = w;
        let n = self.balls();
        for run in self.sys.runs.iter_mut() {
            if run.first >= 1 && run.first - 1 == j {
                run.outside[0] = w;
                self.params_changed = true;
            }
            if run.last + 1 < n && run.last + 1 == j {
                run.outside[1] = w;
                self.params_changed = true;
            }
        }
        for k in 0..self.sys.tracked.len() {
            if self.sys.tracked[k] == j {
                self.sys.tracked_outside[k] = Some(w);
                self.params_changed = true;
            }
        }
    }
}

/// A contact of a run reached its switching level at `t`: `z` is the state there.
fn switch_contact(chain: &mut Chain, z: &mut [f64], c: usize, t: f64, record: &mut Record) {
    let n = chain.balls();
    let left_in = c >= 1 && chain.active[c - 1];
    let right_in = c < n && chain.active[c];
    let join = |chain: &mut Chain| {
        for (inside, j) in [(left_in, c.wrapping_sub(1)), (right_in, c)] {
            if !inside && j < n {
                chain.set_active(j, true);
                chain.extra_members.push(j);
                chain.changed = true;
            }
        }
    };
    let run = *run_of(&chain.sys.runs, c.saturating_sub(1));
    if !chain.sys.is_open(c) {
        chain.sys.toggle(c);
        chain.switched = true;
        record.openings += 1;
        onto_its_side(chain, z, run.x(c), c, Direction::Falling);
        // A ball at rest beyond a boundary contact that opens feels the change.
        join(chain);
        return;
    }
    let va = if left_in {
        z[run.v(c - 1)]
    } else {
        run.outside[0]
    };
    let vb = if right_in {
        z[run.v(c)]
    } else {
        run.outside[1]
    };
    if va - vb >= chain.resolution {
        chain.sys.toggle(c);
        chain.switched = true;
        record.closings += 1;
        onto_its_side(chain, z, run.x(c), c, Direction::Rising);
        join(chain);
        return;
    }
    // The balls meet slower than the velocity resolution: an instantaneous collision, after
    // which the contact stays open.
    let (wa, wb) = bounce(&chain.sys.model, c, va, vb);
    record.instantaneous += 1;
    onto_its_side(chain, z, run.x(c), c, Direction::Falling);
    for (inside, j, w) in [(left_in, c.wrapping_sub(1), wa), (right_in, c, wb)] {
        if j >= n {
            continue;
        }
        if inside {
            z[run.v(j)] = w;
            chain.params_changed = true;
        } else {
            chain.settle_ball(j, t);
            chain.set_outside_velocity(j, w);
            chain.predict(j);
            chain.predict(j + 1);
        }
    }
}

/// Puts contact `c` (its compression in `z[slot]`), which has just crossed its level going
/// `towards`, strictly on the side it crossed to. The root is located to a few ulps of the
/// time, so the compression there can lie a rounding on the side it came from; the watch
/// for the crossing back then starts on the wrong side and sees no sign change if the
/// contact turns back within the next step. A wall contact that opened at `+3.6e-16` and
/// closed again 0.005 later, inside one step, stayed open while its ball went 0.34 into the
/// wall. Starting strictly below suffices for an open contact: with its own force off, its
/// compression is convex in time (its balls' accelerations are `>= 0` behind and `<= 0`
/// ahead), so within a step it falls and rises again at most once.
fn onto_its_side(chain: &mut Chain, z: &mut [f64], slot: usize, c: usize, towards: Direction) {
    let (x, level) = (z[slot], chain.sys.closing_at[c]);
    let placed = match towards {
        Direction::Falling if x >= level => level.next_down(),
        Direction::Rising if x <= level => level.next_up(),
        _ => return,
    };
    z[slot] = placed;
    chain.params_changed = true;
}

/// Opens the closed contacts of the runs whose balls have both passed their peak and whose
/// compression is below the level at which, kept up for `duration`, its force could not
/// change a velocity by `atol`. Such compressions are integration error rather than motion
/// (behind the wave errors are absolute, Appendix A). Each closes again only if its
/// compression climbs back to that level.
///
/// The compression itself must be below the level's compression, not only its force: a
/// contact that had just closed at that compression has a force a rounding below the level
/// (the power does not invert exactly), and was opened again at once with its compression
/// above its closing level, where its further rise was no crossing. Its balls then passed
/// through each other (at an interface of two contact laws, one ball 0.36 into the next,
/// and the chain gained 3% of its energy).
fn release(
    chain: &mut Chain,
    z: &[f64],
    peaks: &[Option<(f64, f64)>],
    atol: f64,
    m_min: f64,
    duration: f64,
) -> usize {
    let mut released = 0;
    // Compared as forces, so that the power is taken only for a contact released.
    let level = atol * m_min / duration;
    for r in 0..chain.sys.runs.len() {
        let run = chain.sys.runs[r];
        for c in run.first + 1..=run.last {
            if chain.sys.is_open(c) || peaks[c - 1].is_none() || peaks[c].is_none() {
                continue;
            }
            let law = chain.sys.model.law[c];
            let x = z[run.x(c)];
            if law.force(x) < level {
                let closing_at = (level / law.stiffness).powf(1.0 / law.exponent);
                if x < closing_at {
                    chain.sys.toggle(c);
                    chain.sys.closing_at[c] = closing_at;
                    released += 1;
                }
            }
        }
    }
    released
}

/// Takes out of the runs the balls at their ends that have no closed contact.
fn trim(chain: &mut Chain) {
    let free = |sys: &Active, j: usize| sys.is_open(j) && sys.is_open(j + 1);
    for r in 0..chain.sys.runs.len() {
        let run = chain.sys.runs[r];
        let mut first = run.first;
        while first <= run.last && free(&chain.sys, first) {
            first += 1;
        }
        let mut last = run.last;
        while last > first && free(&chain.sys, last) {
            last -= 1;
        }
        let keep = first..=last;
        for j in run.first..=run.last {
            if !keep.contains(&j) || first > run.last {
                chain.set_active(j, false);
            }
        }
    }
}

/// Adds balls at rest to the runs that approach them, keeping `MARGIN` undisturbed ones
/// (`grow` more whenever fewer remain, or always when `force`). A ball is undisturbed when it
/// moves like the resting balls beyond (at their common velocity) and its contact towards
/// them holds its resting compression.
fn widen(chain: &mut Chain, z: &[f64], grow: usize, force: bool) {
    let n = chain.balls();
    for r in 0..chain.sys.runs.len() {
        let run = chain.sys.runs[r];
        let rest = &chain.sys.model.rest;
        let right = run.last + 1 < n && !chain.sys.is_open(run.last + 1);
        let left = run.first > 0 && !chain.sys.is_open(run.first);
        let spare_right = (run.first..=run.last)
            .rev()
            .take_while(|&j| z[run.v(j)] == run.outside[1] && z[run.x(j + 1)] == rest[j + 1])
            .count();
        let spare_left = (run.first..=run.last)
            .take_while(|&j| z[run.v(j)] == run.outside[0] && z[run.x(j)] == rest[j])
            .count();
        if right && (force || spare_right < MARGIN) {
            let end = (run.last + grow + MARGIN - spare_right.min(MARGIN)).min(n - 1);
            let mut j = run.last + 1;
            while j <= end && !chain.active[j] {
                chain.set_active(j, true);
                j += 1;
            }
        }
        if left && (force || spare_left < MARGIN) {
            let start = run
                .first
                .saturating_sub(grow + MARGIN - spare_left.min(MARGIN));
            let mut j = run.first;
            while j > start && !chain.active[j - 1] {
                chain.set_active(j - 1, true);
                j -= 1;
            }
        }
    }
}
