//! The series held against the numerics: validation tables and convergence rates
//! ([`validate`]), the leading edge ([`tail`]), and the divergence of the series: where its
//! truncations are best and how fast its coefficients grow ([`divergence`]); the summations
//! against the exact wave ([`summation`]) and the large-order behaviour behind them
//! ([`borel`]).

pub mod borel;
pub mod divergence;
mod error;
pub mod fit;
pub mod reference;
mod report;
pub mod summation;
pub mod tail;
pub mod validate;

pub use error::AnalysisError;
pub use report::{LargeOrders, truncation_label};
