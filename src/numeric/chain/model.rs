//! The chain as an ODE system over the balls that move non-trivially: a set of runs of
//! neighbouring balls, each integrated in compressions and velocities, while every other ball
//! flies freely or rests, exactly, outside the integrator.
//!
//! Contacts are numbered `0..=N`: contact `i` acts between ball `i-1` and ball `i`, so that
//! contact 0 is the left wall and contact `N` the right wall (absent at a free end). Ball `j`
//! is pushed forward by contact `j` and back by contact `j+1`.

use std::cell::Cell;

use super::setup::{ContactLaw, End, Setup};
use crate::ode::{Direction, EventKind, StateView, System};

/// The smallest compression whose Hertz force `x sqrt(x)` is a normal number.
///
/// Ahead of a wave the compressions fall through the whole exponent range to zero within a
/// ball or two, and the forces of those below this are subnormal: arithmetic on them is
/// done in microcode, one hundred times slower, and cost a quarter of the 100-ball chain's
/// time (3.61 ms against 2.70 ms with the processor flushing subnormals to zero). Such a
/// force is below every normal number, has lost part of its precision anyway, and changes
/// no normal velocity; it is taken as zero, as the compressions below it already were.
pub(super) const HERTZ_FLUSH: f64 = 7.910_967_875_272_202e-206;

/// A contact law ready for evaluation. `stiffness` 0 marks an absent contact (a free end).
#[derive(Clone, Copy, Debug)]
pub(super) struct Law {
    pub stiffness: f64,
    pub exponent: f64,
    /// `n = 3/2` with unit stiffness, whose power is cheaper as `x sqrt(x)`.
    hertz: bool,
    /// Below this compression the force would be subnormal, and is zero (see
    /// [`HERTZ_FLUSH`]).
    flush: f64,
}

impl Law {
    const ABSENT: Law = Law {
        stiffness: 0.0,
        exponent: 2.0,
        hertz: false,
        flush: f64::INFINITY,
    };

    fn new(law: ContactLaw) -> Law {
        let hertz = law.stiffness == 1.0 && law.exponent == 1.5;
        Law {
            stiffness: law.stiffness,
            exponent: law.exponent,
            hertz,
            flush: if hertz {
                HERTZ_FLUSH
            } else {
                (f64::MIN_POSITIVE / law.stiffness).powf(1.0 / law.exponent)
            },
        }
    }

    pub fn present(&self) -> bool {
        self.stiffness > 0.0
    }

    /// The force at compression `x` (no force when `x <= 0`).
    #[inline(always)]
    pub fn force(&self, x: f64) -> f64 {
        if x < self.flush || x.is_nan() {
            0.0
        } else if self.hertz {
            x * x.sqrt()
        } else {
            self.stiffness * x.powf(self.exponent)
        }
    }

    /// The elastic energy stored at compression `x`.
    pub fn energy(&self, x: f64) -> f64 {
        if x > 0.0 {
            x * self.force(x) / (self.exponent + 1.0)
        } else {
            0.0
        }
    }
}

/// The constants of a chain.
#[derive(Clone, Debug)]
pub(super) struct Model {
    pub balls: usize,
    pub mass: Vec<f64>,
    pub inv_mass: Vec<f64>,
    /// `N + 1` laws, walls at both ends.
    pub law: Vec<Law>,
    /// The compression of each contact at rest before the impact (the precompression).
    pub rest: Vec<f64>,
    /// Every contact is Hertz's and every mass 1: the common case, computed without the
    /// per-contact laws.
    pub uniform_hertz: bool,
    /// Which balls' velocity maxima are watched: all but a free end's ball, whose velocity
    /// changes monotonically when struck from the other end.
    pub peaks: Vec<bool>,
}

impl Model {
    pub fn new(setup: &Setup) -> Model {
        let balls = setup.balls();
        let wall = |end: End| match end {
            End::Free => Law::ABSENT,
            End::Wall(law) => Law::new(law),
        };
        let mut law = Vec::with_capacity(balls + 1);
        law.push(wall(setup.left));
        law.extend(setup.contacts.iter().map(|&l| Law::new(l)));
        law.push(wall(setup.right));
        let f0 = setup.precompression;
        let rest = law
            .iter()
            .map(|l| {
                if f0 > 0.0 && l.present() {
                    (f0 / l.stiffness).powf(1.0 / l.exponent)
                } else {
                    0.0
                }
            })
            .collect();
        // An absent contact is never engaged, so its force is zero on either path.
        let uniform_hertz =
            setup.masses.iter().all(|&m| m == 1.0) && law.iter().all(|l| l.hertz || !l.present());
        let mut peaks = vec![true; balls];
        peaks[0] = setup.left != End::Free;
        peaks[balls - 1] = setup.right != End::Free;
        Model {
            balls,
            inv_mass: setup.masses.iter().map(|m| 1.0 / m).collect(),
            mass: setup.masses.clone(),
            law,
            rest,
            uniform_hertz,
            peaks,
        }
    }
}

/// What an event function of the chain watches.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(super) enum Watch {
    /// The compression of contact `c` reaching the level at which it switches.
    Contact(usize),
    /// The acceleration of ball `j` turning from positive to negative: its velocity peaks.
    Peak(usize),
}

/// A run of neighbouring balls `first..=last` integrated together, with the contacts on
/// both sides of each (`first..=last+1`). Its block of the state holds the compressions of
/// those contacts, then the velocities of the balls.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(super) struct Run {
    pub first: usize,
    pub last: usize,
    /// Where the block starts in the state.
    pub offset: usize,
    /// Velocities of the balls just outside, which fly or rest at constant speed (0 beyond
    /// a wall or a free end).
    pub outside: [f64; 2],
    /// Forces of the two boundary contacts at the start of the step when they are closed
    /// against a resting ball, which must not feel any change; `None` when open or absent.
    pub held: [Option<f64>; 2],
}

impl Run {
    pub fn contacts(&self) -> usize {
        self.last - self.first + 2
    }

    pub fn len(&self) -> usize {
        2 * (self.last - self.first) + 3
    }

    /// Index in the state of the compression of contact `c` (`first..=last+1`).
    pub fn x(&self, c: usize) -> usize {
        self.offset + c - self.first
    }

    /// Index in the state of the velocity of ball `j` (`first..=last`).
    pub fn v(&self, j: usize) -> usize {
        self.offset + self.contacts() + j - self.first
    }
}

/// The integrated part of the chain, as an ODE system.
#[derive(Clone, Debug)]
pub(super) struct Active {
    pub model: Model,
    /// 1 for a closed contact, 0 for an open one: a factor, so that forces need no branch.
    pub engaged: Vec<f64>,
    /// The compression at which each contact switches: 0, or for one released behind the
    /// wave the level at which it closes again (see the module documentation).
    pub closing_at: Vec<f64>,
    pub runs: Vec<Run>,
    /// The event functions of the current state, in order.
    pub watches: Vec<Watch>,
    /// Where each watch reads the state (a contact's compression) or the derivative (a
    /// ball's acceleration), found once per change of the runs rather than at every step.
    slots: Vec<usize>,
    /// Balls whose displacement is integrated (for position output), and where in the state.
    pub tracked: Vec<usize>,
    pub tracked_offset: usize,
    /// Their velocity when they are outside every run.
    pub tracked_outside: Vec<Option<f64>>,
    /// Set when a closed boundary contact changed its force during a step: the ball beyond
    /// it should have been integrated.
    pub leaked: Cell<bool>,
    forces: Vec<f64>,
}

impl Active {
    pub fn new(model: Model, engaged: Vec<f64>) -> Active {
        let contacts = model.balls + 1;
        Active {
            model,
            engaged,
            closing_at: vec![0.0; contacts],
            runs: Vec::new(),
            watches: Vec::new(),
            slots: Vec::new(),
            tracked: Vec::new(),
            tracked_offset: 0,
            tracked_outside: Vec::new(),
            leaked: Cell::new(false),
            forces: Vec::new(),
        }
    }

    pub fn is_open(&self, c: usize) -> bool {
        self.engaged[c] == 0.0
    }

    /// Opens a closed contact or closes an open one.
    pub fn toggle(&mut self, c: usize) {
        self.engaged[c] = 1.0 - self.engaged[c];
        self.closing_at[c] = 0.0;
    }

    /// The force across contact `c` at compression `x`, zero when it is open.
    #[inline(always)]
    pub fn force(&self, c: usize, x: f64) -> f64 {
        self.engaged[c] * self.model.law[c].force(x)
    }

    /// Lists the event functions of the current runs.
    pub fn index_events(&mut self) {
        self.watches.clear();
        for run in &self.runs {
            for c in run.first..=run.last + 1 {
                if self.model.law[c].present() {
                    self.watches.push(Watch::Contact(c));
                }
            }
            for j in run.first..=run.last {
                if self.model.peaks[j] {
                    self.watches.push(Watch::Peak(j));
                }
            }
        }
        self.slots.clear();
        for &watch in &self.watches {
            self.slots.push(match watch {
                Watch::Contact(c) => self.run_of(c.saturating_sub(1)).x(c),
                Watch::Peak(j) => self.run_of(j).v(j),
            });
        }
        let longest = self.runs.iter().map(Run::contacts).max().unwrap_or(0);
        self.forces.resize(longest, 0.0);
    }

    fn run_of(&self, j: usize) -> &Run {
        let i = self.runs.partition_point(|r| r.last < j);
        &self.runs[i]
    }

    /// The acceleration of ball `j` (inside a run) in state `y`.
    fn acceleration<V: StateView + ?Sized>(&self, j: usize, y: &V) -> f64 {
        let run = self.run_of(j);
        let behind = self.force(j, y.component(run.x(j)));
        let ahead = self.force(j + 1, y.component(run.x(j + 1)));
        (behind - ahead) * self.model.inv_mass[j]
    }

    #[inline(always)]
    fn run_rhs(&self, run: &Run, y: &[f64], dy: &mut [f64], forces: &mut [f64]) {
        let nc = run.contacts();
        let nb = nc - 1;
        let (xs, vs) = y[run.offset..run.offset + run.len()].split_at(nc);
        let (dxs, dvs) = dy[run.offset..run.offset + run.len()].split_at_mut(nc);
        let forces = &mut forces[..nc];
        let engaged = &self.engaged[run.first..run.first + nc];
        if self.model.uniform_hertz {
            for ((f, &x), &e) in forces.iter_mut().zip(xs).zip(engaged) {
                let x = if x >= HERTZ_FLUSH { x } else { 0.0 };
                *f = e * (x * x.sqrt());
            }
            // Zipped rather than indexed, so that the loop has no bounds checks and vectorizes.
            for ((dv, &behind), &ahead) in dvs.iter_mut().zip(&forces[..nb]).zip(&forces[1..]) {
                *dv = behind - ahead;
            }
        } else {
            let laws = &self.model.law[run.first..run.first + nc];
            for (((f, &x), &e), law) in forces.iter_mut().zip(xs).zip(engaged).zip(laws) {
                *f = e * law.force(x);
            }
            let inv_mass = &self.model.inv_mass[run.first..=run.last];
            let pairs = forces[..nb].iter().zip(&forces[1..]);
            for ((dv, (&behind, &ahead)), &w) in dvs.iter_mut().zip(pairs).zip(inv_mass) {
                *dv = (behind - ahead) * w;
            }
        }
        dxs[0] = run.outside[0] - vs[0];
        for ((dx, &behind), &ahead) in dxs[1..nb].iter_mut().zip(&vs[..nb - 1]).zip(&vs[1..]) {
            *dx = behind - ahead;
        }
        dxs[nb] = vs[nb - 1] - run.outside[1];
        let changed = |held: Option<f64>, f: f64| held.is_some_and(|h| h != f);
        if changed(run.held[0], forces[0]) || changed(run.held[1], forces[nc - 1]) {
            self.leaked.set(true);
        }
    }
}

impl System for Active {
    // Inlined into the integrator's stages, which are compiled for AVX2 where the processor
    // has it, so that the force loop is vectorized with them.
    #[inline(always)]
    fn rhs(&mut self, _t: f64, y: &[f64], dy: &mut [f64]) {
        let mut forces = std::mem::take(&mut self.forces);
        for run in &self.runs {
            self.run_rhs(run, y, dy, &mut forces);
        }
        self.forces = forces;
        for (k, &j) in self.tracked.iter().enumerate() {
            dy[self.tracked_offset + k] = match self.tracked_outside[k] {
                Some(v) => v,
                None => y[self.run_of(j).v(j)],
            };
        }
    }

    fn event_count(&self) -> usize {
        self.watches.len()
    }

    fn event_kind(&self, k: usize) -> EventKind {
        match self.watches[k] {
            // A closed contact opens when x falls through its level, an open one closes when
            // it rises through it; either way the force law changes there.
            Watch::Contact(c) => EventKind {
                direction: if self.is_open(c) {
                    Direction::Rising
                } else {
                    Direction::Falling
                },
                terminal: true,
            },
            Watch::Peak(_) => EventKind {
                direction: Direction::Falling,
                terminal: false,
            },
        }
    }

    /// Contacts from the state, peaks from the accelerations already in the derivative.
    fn event_values(&self, _t: f64, y: &[f64], dy: &[f64], out: &mut [f64]) {
        for ((o, watch), &slot) in out.iter_mut().zip(&self.watches).zip(&self.slots) {
            *o = match *watch {
                Watch::Contact(c) => y[slot] - self.closing_at[c],
                Watch::Peak(_) => dy[slot],
            };
        }
    }

    fn event_value<V: StateView + ?Sized>(&self, k: usize, _t: f64, y: &V) -> f64 {
        match self.watches[k] {
            Watch::Contact(c) => y.component(self.slots[k]) - self.closing_at[c],
            Watch::Peak(j) => self.acceleration(j, y),
        }
    }
}
