//! Coefficients as Symbolica [`Atom`]s.
//!
//! Symbolica's unlicensed mode allows one thread per user: call these from a single thread.

use ::symbolica::atom::Atom;
use ::symbolica::parse;

use crate::coefficients::Coefficients;
use crate::export::{Format, document, expression};
use crate::poly::Poly;

/// `p` as a Symbolica expression in the variable `var`.
pub fn to_symbolica(p: &Poly, var: &str) -> Atom {
    parse!(expression(p, var, Format::Symbolica).as_str())
}

/// The exponent `W(tau, e) = W_0 + e^2 V_2 + ... + e^2K V_2K` as one Symbolica expression in
/// the variables `tau` and `e`.
pub fn series_to_symbolica(c: &Coefficients) -> Atom {
    parse!(document(c, Format::Symbolica).trim())
}
