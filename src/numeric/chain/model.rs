//! The chain as an ODE system: Eq. (3) of the paper in compressions and velocities, with
//! each contact either closed (pushing with `[x]_+^n`) or open (no force).

use crate::numeric::integrator::{Direction, EventKind, StateView, System};

/// What an event function of the chain watches.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(super) enum Watch {
    /// The compression of contact `c` (between balls `c` and `c + 1`, 0-based) reaching 0.
    Contact(usize),
    /// The acceleration of ball `j` (0-based) turning from positive to negative: its
    /// velocity peaks.
    Peak(usize),
}

/// `N` balls; the state is `[x_0 .. x_(N-2), v_0 .. v_(N-1)]` with `x_c = u_c - u_(c+1)`.
///
/// Compressions rather than displacements: ahead of the wave every `x` and `v` grows from
/// exactly 0 by increments of one sign, so tiny values keep their relative accuracy
/// (Appendix A), and behind it no difference of two large displacements is ever formed.
#[derive(Clone, Debug)]
pub(super) struct Chain {
    balls: usize,
    exponent: f64,
    /// `n = 3/2`, whose power is cheaper as `x sqrt(x)`.
    hertz: bool,
    open: Vec<bool>,
}

impl Chain {
    /// A chain at rest in touching, unstressed contact: every contact closed.
    pub(super) fn new(balls: usize, exponent: f64) -> Chain {
        Chain { balls, exponent, hertz: exponent == 1.5, open: vec![false; balls - 1] }
    }

    pub(super) fn contacts(&self) -> usize {
        self.balls - 1
    }

    /// Eq. (4): all displacements zero, the first ball moving at `striker`.
    pub(super) fn initial_state(&self, striker: f64) -> Vec<f64> {
        let mut y = vec![0.0; self.contacts() + self.balls];
        y[self.contacts()] = striker;
        y
    }

    /// The velocities inside a state.
    pub(super) fn velocities<'a>(&self, y: &'a [f64]) -> &'a [f64] {
        &y[self.contacts()..]
    }

    /// Index in the state of the velocity of ball `j` (0-based).
    pub(super) fn velocity_index(&self, j: usize) -> usize {
        self.contacts() + j
    }

    pub(super) fn watch(&self, k: usize) -> Watch {
        if k < self.contacts() { Watch::Contact(k) } else { Watch::Peak(k - self.contacts() + 1) }
    }

    /// Opens a closed contact or closes an open one.
    pub(super) fn toggle(&mut self, contact: usize) {
        self.open[contact] = !self.open[contact];
    }

    pub(super) fn is_open(&self, contact: usize) -> bool {
        self.open[contact]
    }

    /// The energy that contacts could still exchange: the elastic energy of closed
    /// contacts plus, for each pair of neighbours closing in on each other, the kinetic
    /// energy of their relative motion, `(v_i - v_(i+1))^2 / 4`. Zero exactly when every
    /// contact is open and the velocities increase along the chain: nothing can collide.
    pub(super) fn unspent_energy(&self, y: &[f64]) -> f64 {
        let (x, v) = y.split_at(self.contacts());
        let mut energy = 0.0;
        for (c, &x) in x.iter().enumerate() {
            let closing = (v[c] - v[c + 1]).max(0.0);
            energy += 0.25 * closing * closing + x * self.force(c, x) / (self.exponent + 1.0);
        }
        energy
    }

    /// Kinetic plus elastic energy, `sum v^2/2 + sum_closed [x]_+^(n+1)/(n+1)`.
    pub(super) fn energy(&self, y: &[f64]) -> f64 {
        let (x, v) = y.split_at(self.contacts());
        let kinetic: f64 = v.iter().map(|v| 0.5 * v * v).sum();
        let elastic: f64 = x.iter().enumerate().map(|(c, &x)| x * self.force(c, x)).sum();
        kinetic + elastic / (self.exponent + 1.0)
    }

    /// The force across contact `c` at compression `x`.
    fn force(&self, c: usize, x: f64) -> f64 {
        if self.open[c] || x <= 0.0 {
            0.0
        } else if self.hertz {
            x * x.sqrt()
        } else {
            x.powf(self.exponent)
        }
    }

    fn acceleration<V: StateView + ?Sized>(&self, j: usize, y: &V) -> f64 {
        let behind = if j > 0 { self.force(j - 1, y.component(j - 1)) } else { 0.0 };
        let ahead = if j + 1 < self.balls { self.force(j, y.component(j)) } else { 0.0 };
        behind - ahead
    }
}

impl System for Chain {
    fn rhs(&mut self, _t: f64, y: &[f64], dy: &mut [f64]) {
        let m = self.contacts();
        let (x, v) = y.split_at(m);
        let (dx, dv) = dy.split_at_mut(m);
        let mut behind = 0.0;
        for c in 0..m {
            dx[c] = v[c] - v[c + 1];
            let f = self.force(c, x[c]);
            dv[c] = behind - f;
            behind = f;
        }
        dv[m] = behind;
    }

    /// One function per contact, then one per ball that can peak. The first ball only
    /// decelerates and the last only accelerates, so neither has an interior maximum.
    fn event_count(&self) -> usize {
        self.contacts() + self.balls.saturating_sub(2)
    }

    fn event_kind(&self, k: usize) -> EventKind {
        match self.watch(k) {
            // A closed contact opens when x falls through 0, an open one closes when it
            // rises through 0; either way the force law changes there.
            Watch::Contact(c) => EventKind {
                direction: if self.open[c] { Direction::Rising } else { Direction::Falling },
                terminal: true,
            },
            Watch::Peak(_) => EventKind { direction: Direction::Falling, terminal: false },
        }
    }

    fn event_value<V: StateView + ?Sized>(&self, k: usize, _t: f64, y: &V) -> f64 {
        match self.watch(k) {
            Watch::Contact(c) => y.component(c),
            Watch::Peak(j) => self.acceleration(j, y),
        }
    }
}
