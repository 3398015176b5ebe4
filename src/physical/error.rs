//! Why a request in physical units could not be answered.

use crate::error::Kind;
use crate::text::{shortest, sig};

#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum PhysicalError {
    #[error("unknown material '{name}' (known: {known})")]
    UnknownMaterial { name: String, known: String },
    #[error("'{text}' is not a number (optionally followed by a unit)")]
    NotANumber { text: String },
    #[error("unknown unit '{unit}' in '{text}' ({quantity} takes {expected})")]
    UnknownUnit {
        text: String,
        unit: String,
        quantity: &'static str,
        expected: String,
    },
    #[error("'{text}' is not {quantity} ({quantity} takes {expected})")]
    WrongUnit {
        text: String,
        quantity: &'static str,
        expected: String,
    },
    #[error("the {quantity} must be a positive finite number, got {}{unit}", shortest(*value))]
    NotPositive {
        quantity: &'static str,
        value: f64,
        /// The SI unit of `value`, with a leading space (empty for a number without one).
        unit: &'static str,
    },
    #[error("poisson's ratio must lie strictly between -1 and 0.5, got {value}")]
    PoissonOutOfRange { value: f64 },
    #[error("the contact exponent must lie between {min} and {max}, got {value}")]
    ExponentOutOfRange { value: f64, min: f64, max: f64 },
    #[error(
        "the hertz contact needs young's modulus and poisson's ratio: name a material or give both"
    )]
    MissingElastic,
    #[error("young's modulus and poisson's ratio go together: give both or neither")]
    HalfElastic,
    #[error("a named material fixes its constants: give the material or the constants, not both")]
    MaterialAndConstants,
    #[error("the beads need a density: name a material or give the density")]
    MissingDensity,
    #[error("the digits must be between 1 and {max}, got {digits}")]
    DigitsOutOfRange { digits: usize, max: usize },
    #[error(
        "more digits than double precision need the multiprecision wave, which is solved for \
         exponents from {min} to {max}, not {exponent}"
    )]
    PreciseExponent { exponent: f64, min: f64, max: f64 },
    #[error(
        "--digits {digits} would take about {} s; the limit without --force is {limit} (the most is {max})",
        sig(*seconds, 1)
    )]
    DigitsNeedForce {
        digits: usize,
        limit: usize,
        max: usize,
        seconds: f64,
    },
    #[error("at this amplitude the {quantity} of the wave is beyond the range of floating point")]
    OutOfRange { quantity: &'static str },
    #[error(
        "the wave a striker leaves at n = {exponent} needs a chain of about {balls} beads to settle, \
         more than the {limit} simulated: give its peak velocity or force instead"
    )]
    ChainTooLong {
        exponent: f64,
        balls: f64,
        limit: usize,
    },
    #[error(
        "the wave left by the striker did not settle in {balls} balls: its peak velocities still vary by {}",
        sig(*spread, 2)
    )]
    Unsettled { balls: usize, spread: f64 },
    #[error(
        "the simulated steady wave disagrees with the exact wave: delays differ by {} (limit {})",
        sig(*relative, 2),
        sig(*limit, 1)
    )]
    SimulationMismatch { relative: f64, limit: f64 },
}

impl PhysicalError {
    /// Bad input or a failed computation; see [`crate::error::Kind`].
    pub fn kind(&self) -> Kind {
        match self {
            PhysicalError::Unsettled { .. } | PhysicalError::SimulationMismatch { .. } => {
                Kind::Failed
            }
            PhysicalError::UnknownMaterial { .. }
            | PhysicalError::NotANumber { .. }
            | PhysicalError::UnknownUnit { .. }
            | PhysicalError::WrongUnit { .. }
            | PhysicalError::NotPositive { .. }
            | PhysicalError::PoissonOutOfRange { .. }
            | PhysicalError::ExponentOutOfRange { .. }
            | PhysicalError::MissingElastic
            | PhysicalError::HalfElastic
            | PhysicalError::MissingDensity
            | PhysicalError::MaterialAndConstants
            | PhysicalError::DigitsOutOfRange { .. }
            | PhysicalError::PreciseExponent { .. }
            | PhysicalError::DigitsNeedForce { .. }
            | PhysicalError::OutOfRange { .. }
            | PhysicalError::ChainTooLong { .. } => Kind::BadInput,
        }
    }
}
