//! The library's typed errors. The binary maps them to one-line messages and exit codes.

use std::path::PathBuf;

#[derive(Debug, thiserror::Error)]
pub enum Error {
    /// An algebraic precondition failed (for example `exp` of a series with a non-zero
    /// constant term). Reaching it from the engine is a bug, and the message says which step.
    #[error("algebra: {0}")]
    Algebra(String),
    /// The expansion did not behave as the theory requires (no even polynomial solution,
    /// a non-zero residual after substitution, ...).
    #[error("expansion: {0}")]
    Expansion(String),
    /// A user-supplied value is outside what the computation accepts.
    #[error("{0}")]
    InvalidInput(String),
    /// A numerical method failed to meet its requirements.
    #[error("numerics: {0}")]
    Numeric(String),
    #[error("{path}: {source}")]
    Io {
        path: PathBuf,
        source: std::io::Error,
    },
}

pub type Result<T> = std::result::Result<T, Error>;
