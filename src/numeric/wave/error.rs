//! Why the exact wave could not be computed.

use crate::error::Kind;

#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum WaveError {
    /// `n` outside the range a solver handles.
    #[error("the force exponent n must be from {min} to {max} here, got {n:e}")]
    ExponentOutOfRange { n: f64, min: f64, max: f64 },
    /// `n` is not a finite number above 1.
    #[error("the force exponent n must be a finite number above 1, got {n:e}")]
    ExponentNotAboveOne { n: f64 },
    /// A setting outside its range (`range` says which, in words).
    #[error("the {name} must be {range}, got {value:e}")]
    OutOfRange {
        name: &'static str,
        value: f64,
        range: &'static str,
    },
    /// The periodic grid the wave needs is larger than allowed.
    #[error(
        "the wave for n = {n:e} would need a grid of {points:.1e} points, more than the {limit} allowed"
    )]
    GridTooLarge { n: f64, points: f64, limit: usize },
    /// The leading edge would need more nodes than allowed.
    #[error("the leading edge down to ln v = {ln_v:.3e} would need more than {limit} nodes")]
    EdgeTooDeep { ln_v: f64, limit: usize },
    /// The multiprecision far field out to the reach asked would need more nodes than allowed.
    #[error(
        "the far field for n = {n:e} at {digits} digits reaches |t| = {max_reach:.2} at most (its {limit}-node budget), not {reach}"
    )]
    FarFieldTooDeep {
        n: f64,
        digits: usize,
        reach: f64,
        max_reach: f64,
        limit: usize,
    },
    /// The far field was marched but does not hold the digits asked for: its two marches or
    /// its overlap with the core disagree by more than `10^(1 - digits)`.
    #[error(
        "the far field for n = {n} at {digits} digits is not accurate enough: its two marches \
         agree to {agreement:.1e} and the core to {overlap:.1e}; ask for fewer digits or \
         |t| <= {core:.2} (the core's reach)"
    )]
    FarFieldInaccurate {
        n: f64,
        digits: usize,
        agreement: f64,
        overlap: f64,
        core: f64,
    },
    /// A time beyond both the core's domain and the largest far field marched.
    #[error(
        "|t| = {reach:e} is beyond the wave's domain: at {digits} digits the core serves |t| <= {core:.2} for n = {n}, and the far field is marched to |t| <= {max_reach} at most"
    )]
    BeyondReach {
        n: f64,
        digits: usize,
        reach: f64,
        core: f64,
        max_reach: f64,
    },
    /// The number of significant digits asked for is outside what is computed.
    #[error("the digits must be from 1 to {max}, got {digits}")]
    DigitsOutOfRange { digits: usize, max: usize },
    /// A time where the computed wave has no value.
    #[error("t = {t} is outside the computed domain [{from:.4}, {to:.4}]")]
    OutsideDomain { t: f64, from: f64, to: f64 },
    /// Scaling to another delay or peak would leave the floating-point range.
    #[error(
        "scaling the n = {n:e} wave to delay {delay:e} puts its velocities or energies beyond the range of floating point"
    )]
    ScaleOutOfRange { n: f64, delay: f64 },
    /// An iteration ended above its tolerance.
    #[error(
        "the {method} for n = {n:e} reached {reached:.1e} in {iterations} steps, above the tolerance {tolerance:.1e}"
    )]
    NotConverged {
        method: &'static str,
        n: f64,
        reached: f64,
        tolerance: f64,
        iterations: usize,
    },
    /// The wave did not fit the domain, or was not resolved, after the allowed regrids.
    #[error(
        "the wave for n = {n:e} was not contained or resolved after {regrids} regrids (edge {domain_tail:.1e}, spectral tail {spectral_tail:.1e}, {points} points)"
    )]
    NotResolved {
        n: f64,
        regrids: usize,
        domain_tail: f64,
        spectral_tail: f64,
        points: usize,
    },
    /// A value that must be finite (or positive) was not.
    #[error("{what} at t = {t:e} came out as {value:e}")]
    BadValue {
        what: &'static str,
        t: f64,
        value: f64,
    },
    /// The Jacobian of the fixed point has no inverse.
    #[error("the Jacobian of the wave's fixed point is singular for n = {n:e}")]
    SingularJacobian { n: f64 },
}

impl WaveError {
    /// Bad input or a failed computation; see [`crate::error::Kind`].
    pub fn kind(&self) -> Kind {
        match self {
            WaveError::ExponentOutOfRange { .. }
            | WaveError::ExponentNotAboveOne { .. }
            | WaveError::OutOfRange { .. }
            | WaveError::GridTooLarge { .. }
            | WaveError::EdgeTooDeep { .. }
            | WaveError::FarFieldTooDeep { .. }
            | WaveError::BeyondReach { .. }
            | WaveError::DigitsOutOfRange { .. }
            | WaveError::OutsideDomain { .. }
            | WaveError::ScaleOutOfRange { .. } => Kind::BadInput,
            WaveError::NotConverged { .. }
            | WaveError::NotResolved { .. }
            | WaveError::BadValue { .. }
            | WaveError::FarFieldInaccurate { .. }
            | WaveError::SingularJacobian { .. } => Kind::Failed,
        }
    }
}
