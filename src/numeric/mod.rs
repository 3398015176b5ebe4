//! The floating-point side: the series as numbers, and independent numerical solutions to hold
//! it against. Nothing here re-derives coefficients: formulas come from
//! [`crate::coefficients`].

pub mod chain;
pub mod eval;
pub mod grid;
pub mod integrator;
pub mod mp;
pub mod nesterenko;
pub mod tail;
pub mod validate;
pub mod wave;
