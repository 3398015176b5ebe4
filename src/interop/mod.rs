//! Optional bridges to other systems.
//!
//! With the `symbolica` cargo feature, [`symbolica`] hands the exact results to Symbolica users
//! as Symbolica expressions. It goes through Symbolica's public parser with the input syntax
//! that `--format symbolica` prints, and it is never used to check this crate's algebra (see
//! README for Symbolica's licence terms).

#[cfg(feature = "symbolica")]
pub mod symbolica;
