//! The Symbolica bridge (feature `symbolica`). One test only: Symbolica's unlicensed mode
//! aborts if a second thread uses it.
#![cfg(feature = "symbolica")]

use symbolica::parse;
use solitary::coefficients::compute;
use solitary::interop::symbolica::{series_to_symbolica, to_symbolica};
use solitary::param::Parameterization;

#[test]
fn coefficients_arrive_in_symbolica_intact() {
    let c = compute(Parameterization::Paper, 2, |_, _| {}).unwrap();
    assert_eq!(to_symbolica(&c.v[0], "tau"), parse!("-1/20 + 12/5*tau^2 - 12/5*tau^4"));
    assert_eq!(to_symbolica(&c.w0, "x"), parse!("1/2 - 6*x^2"));
    let w = series_to_symbolica(&c);
    let expected = parse!("1/2 - 6*tau^2 + e^2*(-1/20 + 12/5*tau^2 - 12/5*tau^4) + e^4*(-211/2100 + 6/25*tau^2 + 48/175*tau^4 - 96/175*tau^6)");
    assert_eq!(w.expand(), expected.expand());
}
