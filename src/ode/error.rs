//! Why an integration failed.

use crate::error::Kind;

#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum OdeError {
    #[error("the tolerances must be positive and finite (got rtol = {rtol:e}, atol = {atol:e})")]
    Tolerance { rtol: f64, atol: f64 },
    #[error("the initial step must be positive and finite (got {step:e})")]
    InitialStep { step: f64 },
    #[error("the largest step must be positive (got {step:e})")]
    MaxStep { step: f64 },
    #[error("at least one step must be allowed")]
    NoStepsAllowed,
    #[error("the initial state must have at least one component")]
    EmptyState,
    #[error("the initial time and state must be finite")]
    NonFiniteStart,
    #[error(
        "the end time {t_end:e} precedes the current time {t:e} (only forward integration is supported)"
    )]
    Backward { t_end: f64, t: f64 },
    #[error("the right-hand side is not finite at t = {t:e}")]
    NonFiniteDerivative { t: f64 },
    #[error(
        "the integrator could not meet the tolerance at t = {t:e}: the step fell below 1e-14 t"
    )]
    StepSizeTooSmall { t: f64 },
    #[error("the integration used up its budget of {max_steps} steps at t = {t:e}")]
    TooManySteps { t: f64, max_steps: usize },
    #[error("there is no step to take back")]
    NothingToRetreat,
}

impl OdeError {
    /// Bad input or a failed computation; see [`crate::error::Kind`].
    pub fn kind(&self) -> Kind {
        match self {
            OdeError::Tolerance { .. }
            | OdeError::InitialStep { .. }
            | OdeError::MaxStep { .. }
            | OdeError::NoStepsAllowed
            | OdeError::EmptyState
            | OdeError::NonFiniteStart
            | OdeError::Backward { .. }
            | OdeError::NothingToRetreat => Kind::BadInput,
            OdeError::NonFiniteDerivative { .. }
            | OdeError::StepSizeTooSmall { .. }
            | OdeError::TooManySteps { .. } => Kind::Failed,
        }
    }
}
