//! What a user can say about a chain: its balls, its contacts, its ends, how it starts.

use serde::Serialize;

use super::error::ChainError;
use super::{HARD_MAX_BALLS, MAX_BALLS, MIN_TOLERANCE};
use crate::error::Result;

/// The force `stiffness * [x]_+^exponent` of a contact compressed by `x`.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct ContactLaw {
    pub stiffness: f64,
    pub exponent: f64,
}

impl ContactLaw {
    /// Hertz's law for two equal spheres in the paper's scaled units.
    pub const HERTZ: ContactLaw = ContactLaw {
        stiffness: 1.0,
        exponent: 1.5,
    };
}

/// What holds an end of the chain.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
#[serde(rename_all = "lowercase", tag = "kind")]
pub enum End {
    /// Nothing: the end ball flies off when its contact opens.
    Free,
    /// A fixed wall, touching the end ball at the start, pushing back with its own law when
    /// the ball presses into it.
    Wall(ContactLaw),
}

/// How the chain moves at `t = 0`. In JSON `{"kind": "strikers", "value": [...]}`: the list
/// of a variant cannot sit beside the tag.
#[derive(Clone, Debug, PartialEq, Serialize)]
#[serde(rename_all = "lowercase", tag = "kind", content = "value")]
pub enum Start {
    /// Everything at rest except the listed balls (`1..=N`), which move at their velocities.
    Strikers(Vec<Striker>),
    /// One velocity per ball, ball 1 first.
    Velocities(Vec<f64>),
    /// The exact travelling wave of [`crate::numeric::wave`], moving to the right with its
    /// crest at ball `crest` (`1..=N`) and peak velocity `peak`: positions and velocities
    /// both from the wave. Needs a uniform chain with free ends or walls far away.
    Wave { crest: usize, peak: f64 },
}

/// A ball set moving at `t = 0`.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct Striker {
    /// Ball number, `1..=N`.
    pub ball: usize,
    pub velocity: f64,
}

/// A chain and how it starts: everything a simulation needs besides what to record.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Setup {
    /// Mass of each ball, ball 1 first (all 1 in the paper's units).
    pub masses: Vec<f64>,
    /// The law of each contact between neighbours: `contacts[i]` acts between balls `i+1`
    /// and `i+2`.
    pub contacts: Vec<ContactLaw>,
    pub left: End,
    pub right: End,
    pub start: Start,
    /// A static force pressing the chain together before the impact (0: touching,
    /// unstressed), held by walls at both ends. The chain starts in equilibrium under it:
    /// every contact, the walls' included, compressed so that it carries this force.
    pub precompression: f64,
    /// Integration tolerance: see [`super::ChainConfig::tolerance`].
    pub tolerance: f64,
    /// Stop here even if the balls could still collide; a chain confined at both ends (two
    /// walls, or precompression) needs one.
    pub end_time: Option<f64>,
}

impl Setup {
    /// Unit masses and free ends, as in the paper's chain (whatever the contacts).
    pub fn has_unit_masses_and_free_ends(&self) -> bool {
        self.masses.iter().all(|&m| m == 1.0) && self.left == End::Free && self.right == End::Free
    }

    /// The first striker's velocity, or the launched wave's peak; none for velocities given
    /// ball by ball.
    pub fn striker_velocity(&self) -> Option<f64> {
        match &self.start {
            Start::Strikers(s) => s.first().map(|s| s.velocity),
            Start::Wave { peak, .. } => Some(*peak),
            Start::Velocities(_) => None,
        }
    }

    /// A uniform chain of `balls` balls of unit mass with free ends, contacts of `law`,
    /// struck at ball 1 with `velocity`.
    pub fn struck(balls: usize, law: ContactLaw, velocity: f64, tolerance: f64) -> Setup {
        Setup {
            masses: vec![1.0; balls],
            contacts: vec![law; balls.saturating_sub(1)],
            left: End::Free,
            right: End::Free,
            start: Start::Strikers(vec![Striker { ball: 1, velocity }]),
            precompression: 0.0,
            tolerance,
            end_time: None,
        }
    }

    pub fn balls(&self) -> usize {
        self.masses.len()
    }

    /// Whether every ball has the same mass, every contact the same law, and the ends are
    /// free: the chain the exact wave travels on.
    pub fn is_uniform(&self) -> bool {
        let m = self.masses[0];
        self.masses.iter().all(|&x| x == m)
            && self.contacts.windows(2).all(|w| w[0] == w[1])
            && self.left == End::Free
            && self.right == End::Free
    }

    /// Checks everything, each problem reported with the ball or contact it concerns. The
    /// size limit comes first, before anything of that size is looked at.
    pub fn validate(&self, force: bool) -> Result<()> {
        let balls = self.balls();
        if balls < 2 {
            return Err(ChainError::TooFewBalls { balls }.into());
        }
        if balls > HARD_MAX_BALLS {
            return Err(ChainError::FarTooManyBalls {
                balls,
                limit: HARD_MAX_BALLS,
            }
            .into());
        }
        if balls > MAX_BALLS && !force {
            return Err(ChainError::TooManyBalls {
                balls,
                limit: MAX_BALLS,
            }
            .into());
        }
        if self.contacts.len() != balls - 1 {
            return Err(ChainError::ContactCount {
                contacts: self.contacts.len(),
                balls,
            }
            .into());
        }
        if let Some(i) = self
            .masses
            .iter()
            .position(|m| !(*m > 0.0 && m.is_finite()))
        {
            return Err(ChainError::Mass {
                ball: i + 1,
                mass: self.masses[i],
            }
            .into());
        }
        for (i, law) in self.contacts.iter().enumerate() {
            check_law(
                law,
                &format!("contact {} (balls {} and {})", i + 1, i + 1, i + 2),
            )?;
        }
        for (end, name) in [(self.left, "left wall"), (self.right, "right wall")] {
            if let End::Wall(law) = end {
                check_law(&law, &format!("the {name}"))?;
            }
        }
        if !(self.tolerance >= MIN_TOLERANCE && self.tolerance < 1.0) {
            return Err(ChainError::Tolerance {
                tolerance: self.tolerance,
                min: MIN_TOLERANCE,
            }
            .into());
        }
        if !(self.precompression >= 0.0 && self.precompression.is_finite()) {
            return Err(ChainError::Precompression {
                force: self.precompression,
            }
            .into());
        }
        if let Some(t) = self.end_time
            && !(t > 0.0 && t.is_finite())
        {
            return Err(ChainError::EndTime { t }.into());
        }
        let walls = matches!(self.left, End::Wall(_)) && matches!(self.right, End::Wall(_));
        if self.precompression > 0.0 && !walls {
            return Err(ChainError::PrecompressionNeedsWalls.into());
        }
        if walls && self.end_time.is_none() {
            return Err(ChainError::ConfinedWithoutEnd.into());
        }
        self.validate_start()
    }

    fn validate_start(&self) -> Result<()> {
        let balls = self.balls();
        match &self.start {
            Start::Strikers(strikers) => {
                if strikers.is_empty() {
                    return Err(ChainError::NothingMoves.into());
                }
                for s in strikers {
                    if s.ball == 0 || s.ball > balls {
                        return Err(ChainError::NoSuchBall {
                            ball: s.ball,
                            balls,
                        }
                        .into());
                    }
                    if !(s.velocity.is_finite() && s.velocity != 0.0) {
                        return Err(ChainError::StrikerVelocity {
                            ball: s.ball,
                            velocity: s.velocity,
                        }
                        .into());
                    }
                }
                let mut seen: Vec<usize> = strikers.iter().map(|s| s.ball).collect();
                seen.sort_unstable();
                if let Some(w) = seen.windows(2).find(|w| w[0] == w[1]) {
                    return Err(ChainError::DuplicateStriker { ball: w[0] }.into());
                }
            }
            Start::Velocities(v) => {
                if v.len() != balls {
                    return Err(ChainError::VelocityCount {
                        velocities: v.len(),
                        balls,
                    }
                    .into());
                }
                if let Some(i) = v.iter().position(|v| !v.is_finite()) {
                    return Err(ChainError::StrikerVelocity {
                        ball: i + 1,
                        velocity: v[i],
                    }
                    .into());
                }
                if v.iter().all(|&v| v == 0.0) {
                    return Err(ChainError::NothingMoves.into());
                }
            }
            Start::Wave { crest, peak } => {
                let units = self.masses[0] == 1.0 && self.contacts[0].stiffness == 1.0;
                if !self.is_uniform() || !units || self.precompression != 0.0 {
                    return Err(ChainError::WaveNeedsUniformChain.into());
                }
                if self.contacts[0].exponent <= 1.0 {
                    return Err(ChainError::WaveExponent {
                        exponent: self.contacts[0].exponent,
                    }
                    .into());
                }
                if *crest == 0 || *crest > balls {
                    return Err(ChainError::NoSuchBall {
                        ball: *crest,
                        balls,
                    }
                    .into());
                }
                if !(*peak > 0.0 && peak.is_finite()) {
                    return Err(ChainError::StrikerVelocity {
                        ball: *crest,
                        velocity: *peak,
                    }
                    .into());
                }
            }
        }
        Ok(())
    }
}

fn check_law(law: &ContactLaw, what: &str) -> Result<()> {
    if !(law.stiffness > 0.0 && law.stiffness.is_finite()) {
        return Err(ChainError::Stiffness {
            what: what.to_string(),
            stiffness: law.stiffness,
        }
        .into());
    }
    if !(law.exponent > 1.0 && law.exponent.is_finite()) {
        return Err(ChainError::Exponent {
            what: what.to_string(),
            exponent: law.exponent,
        }
        .into());
    }
    Ok(())
}
