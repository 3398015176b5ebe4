//! Why a chain could not be set up or simulated.

use crate::error::Kind;

#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum ChainError {
    #[error("a chain needs at least 2 balls (got {balls})")]
    TooFewBalls { balls: usize },
    #[error(
        "at most {limit} balls are simulated without --force (got {balls}; time and memory grow in proportion)"
    )]
    TooManyBalls { balls: usize, limit: usize },
    #[error("at most {limit} balls fit in memory, even with --force (got {balls})")]
    FarTooManyBalls { balls: usize, limit: usize },
    #[error("a chain of {balls} balls has {} contacts (got {contacts})", balls - 1)]
    ContactCount { contacts: usize, balls: usize },
    #[error("{velocities} initial velocities given for a chain of {balls} balls")]
    VelocityCount { velocities: usize, balls: usize },
    #[error("the mass of ball {ball} must be positive and finite (got {mass:e})")]
    Mass { ball: usize, mass: f64 },
    #[error("the stiffness of {what} must be positive and finite (got {stiffness:e})")]
    Stiffness { what: String, stiffness: f64 },
    #[error(
        "the exponent of {what} must be a finite number greater than 1 (got {exponent}): the contact law [x]^n needs n > 1"
    )]
    Exponent { what: String, exponent: f64 },
    #[error("the tolerance must lie in [{min:e}, 1) (got {tolerance:e})")]
    Tolerance { tolerance: f64, min: f64 },
    #[error("the precompression must be a finite force, zero or positive (got {force:e})")]
    Precompression { force: f64 },
    #[error("a precompressed chain needs walls at both ends to hold the static force")]
    PrecompressionNeedsWalls,
    #[error("the end time must be positive and finite (got {t:e})")]
    EndTime { t: f64 },
    #[error(
        "an end time of {t:e} is {units:.1e} units of the motion's own time x/v = {unit:.3} (about 100 to 200 steps each between walls); at most {limit:e} are simulated without --force"
    )]
    LongRun {
        t: f64,
        units: f64,
        unit: f64,
        limit: f64,
    },
    #[error(
        "an end time of {t:e} is {units:.1e} units of the motion's own time x/v = {unit:.3}; at most {limit:e} are simulated, even with --force"
    )]
    FarTooLongRun {
        t: f64,
        units: f64,
        unit: f64,
        limit: f64,
    },
    #[error("a chain between two walls never comes to rest: give an end time")]
    ConfinedWithoutEnd,
    #[error("nothing moves at the start: give a striker or non-zero velocities")]
    NothingMoves,
    #[error("ball {ball} is not in the chain of balls 1 to {balls}")]
    NoSuchBall { ball: usize, balls: usize },
    #[error("the initial velocity of ball {ball} must be finite and not zero (got {velocity:e})")]
    StrikerVelocity { ball: usize, velocity: f64 },
    #[error("ball {ball} is given two initial velocities")]
    DuplicateStriker { ball: usize },
    #[error(
        "the exact wave is launched only on the uniform chain of the paper (unit masses, equal contacts of unit stiffness, free ends, no precompression)"
    )]
    WaveNeedsUniformChain,
    #[error("the exact wave needs a contact exponent greater than 1 (got {exponent})")]
    WaveExponent { exponent: f64 },
    #[error(
        "the scale of the motion is out of range: {what} would be {value:e} (the integration resolves {low:e} to 1e150)"
    )]
    Scale {
        what: &'static str,
        value: f64,
        low: f64,
    },
    #[error("{what} times must be finite and not negative (got {t:e})")]
    ObservationTime { what: &'static str, t: f64 },
    #[error(
        "a {what} time of {t} is after the end time {end}, where the motion stops being computed"
    )]
    AfterEnd {
        what: &'static str,
        t: f64,
        end: f64,
    },
    #[error("the series step must be positive and finite (got {step:e})")]
    SeriesStep { step: f64 },
    #[error("{count} samples requested; at most {limit} are recorded")]
    TooManySamples { count: usize, limit: usize },
    #[error("the profile needs a ball between 2 and {last} (got {ball})")]
    ProfileBall { ball: usize, last: usize },
    #[error("profile samples must be finite (got s = {s:e})")]
    ProfileSample { s: f64 },
    #[error("the sample s = {s} falls before the impact (s must be at least {min})")]
    ProfileBeforeImpact { s: f64, min: f64 },
    #[error("a chain of {balls} balls is too short to measure the delay")]
    TooShortForDelay { balls: usize },
    #[error("ball {ball} has no velocity maximum")]
    NoPeak { ball: usize },
    #[error("the rescaled velocities overflow (delay {delay} to the power {exponent})")]
    ProfileOverflow { delay: f64, exponent: f64 },
    #[error("the simulation produced non-finite values")]
    NonFinite,
    #[error(
        "the chain's energy changed by {error:.2e} of its initial value over the run (more than {limit:e}): the motion is not to be trusted"
    )]
    EnergyNotKept { error: f64, limit: f64 },
    #[error("chain file {path}: {message}")]
    File { path: String, message: String },
}

impl ChainError {
    /// Bad input or a failed computation; see [`crate::error::Kind`].
    pub fn kind(&self) -> Kind {
        match self {
            ChainError::NoPeak { .. }
            | ChainError::ProfileOverflow { .. }
            | ChainError::NonFinite
            | ChainError::EnergyNotKept { .. } => Kind::Failed,
            _ => Kind::BadInput,
        }
    }
}
