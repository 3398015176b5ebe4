use super::*;

use crate::bignum::{Rat, Zero, rat};
use crate::engine::coefficients::{Coefficients, Request, compute};
use crate::engine::param::Parameterization;
use crate::progress::Quiet;

/// `ln v(t) = W_0 + e^2 V_2 + ... + e^2K V_2K` of the exact series at the rational `t`, for the
/// rational exponent `n`, summed exactly (the `V_2k` are even in `tau = e t`, so only
/// `e^2 = (n-1)/(n+1)` and `tau^2 = e^2 t^2` appear), with the size of each term.
fn series_ln_v(c: &Coefficients, n: &Rat, t: &Rat) -> (Rat, Vec<f64>) {
    let one = rat(1, 1);
    let e2 = (n - &one) / (n + &one);
    let tau2 = &e2 * t * t;
    let mut sum = Rat::zero();
    let mut sizes = Vec::new();
    let mut weight = one.clone();
    for poly in c.terms() {
        let mut term = Rat::zero();
        let mut power = one.clone();
        for (j, coefficient) in poly.coeffs().iter().enumerate() {
            if j % 2 == 0 {
                term += coefficient * &power;
                power *= &tau2;
            }
        }
        let term = term * &weight;
        sizes.push(crate::bignum::log10_abs(&term));
        sum += term.clone();
        weight *= &e2;
    }
    (sum, sizes)
}

/// The exact series as an independent reference near `n = 1`: at `n = 51/50` its terms fall
/// below `1e-40` within 40 orders for `|t| <= 4`, so the sum is good to far more digits
/// than the wave is asked for. (Release build: 6 s.)
#[test]
fn matches_the_exact_series_near_one() {
    let n = rat(51, 50);
    let c = compute(&Request::new(Parameterization::Paper, 40), &Quiet).unwrap();
    let digits = 32;
    let w = PreciseWave::solve_rational(&n, &PreciseOptions { digits, reach: 4.0 }).unwrap();
    let bits = w.bits();
    for (p, q) in [(0, 1), (1, 2), (1, 1), (2, 1), (3, 1), (4, 1)] {
        let t = rat(p, q);
        let (exact, sizes) = series_ln_v(&c, &n, &t);
        // The series has converged far below the digits asked: its last terms are tiny.
        let last = sizes[sizes.len() - 3..]
            .iter()
            .copied()
            .fold(f64::MIN, f64::max);
        assert!(last < -40.0, "t = {t}: last terms 1e{last:.1}");
        let exact = Float::from_rat(&exact, bits);
        let got = w.ln_velocity_at(&Float::from_rat(&t, bits)).unwrap();
        let gap = (&got - &exact).abs().to_f64();
        println!("t = {t}: ln v = {}, |gap| = {gap:.1e}", got.to_decimal(36));
        assert!(gap < 1e-31, "t = {t}: {gap:e}");
    }
}

/// At few digits the core's domain is short: the march must start from the wave's own side of
/// the crest, not from its periodic image (which once put the far field near t = -13 for
/// n = 2 at 8 digits and refused every t past the join). Held against the double-precision
/// wave, whose relative error at v(2.5) = 4e-7 of the peak is about 1e-9.
#[test]
fn the_far_field_at_few_digits_continues_the_core() {
    let w = PreciseWave::solve(
        2.0,
        &PreciseOptions {
            digits: 8,
            reach: 2.5,
        },
    )
    .unwrap();
    let double = super::super::solve(2.0).unwrap();
    let ln_v = w.ln_velocity(2.5).unwrap().to_f64();
    let expected = double.velocity_at(2.5).ln();
    assert!((ln_v - expected).abs() < 1e-7, "{ln_v} vs {expected}");
}

/// Near `n = 1` the core holds far out: at `n = 1.1`, 20 digits, `v(5)` is 8e-4 of the peak
/// and the core is good there to 30 digits, while the far field marched from 1% of the peak
/// agreed with it only to 1e-6 (and printed `v(5)` wrong in its 10th digit). The values come
/// from the core wherever its accuracy allows, and agree with a 24-digit wave's.
#[test]
fn near_one_the_core_serves_as_far_as_it_is_accurate() {
    let solve = |digits| PreciseWave::solve(1.1, &PreciseOptions { digits, reach: 5.0 }).unwrap();
    let (w, finer) = (solve(20), solve(24));
    assert!(w.accuracy().edge_agreement.is_none(), "marched");
    let (v, exact) = (w.velocity(5.0).unwrap(), finer.velocity(5.0).unwrap());
    let relative = ((&v - &exact) / &exact).abs().to_f64();
    assert!(relative < 1e-20, "{relative:e}");
    let (r, exact) = (w.compression(5.0).unwrap(), finer.compression(5.0).unwrap());
    let relative = ((&r - &exact) / &exact).abs().to_f64();
    assert!(relative < 1e-20, "{relative:e}");
}

/// Near `n = 1` the wave is wide and the core serves beyond `MAX_REACH` (at 16 digits,
/// `n = 1.1`, to about `|t| = 9.5`), where the far field is not marched; further out the
/// time is refused, saying how far each reaches. The reference is a 20-digit core read
/// past its own domain: its error there is absolute, `1e-34` of the peak.
#[test]
fn near_one_the_core_serves_beyond_max_reach() {
    let solve = |digits, reach| PreciseWave::solve(1.1, &PreciseOptions { digits, reach });
    let (w, finer) = (solve(16, 9.0).unwrap(), solve(20, 0.0).unwrap());
    assert!(w.domain() >= 9.0 && w.accuracy().edge_agreement.is_none());
    assert!(finer.accuracy().grid_agreement < 1e-30);
    for t in [7.0, 9.0] {
        let (v, exact) = (w.velocity(t).unwrap(), finer.core_velocity(t).unwrap());
        let relative = ((&v - &exact) / &exact).abs().to_f64();
        assert!(relative < 1e-16, "t = {t}: {relative:e}");
    }
    assert!(w.velocity(9.0).unwrap().to_f64() < 1e-5, "not far out");
    match solve(16, 50.0) {
        Err(crate::error::Error::Wave(WaveError::BeyondReach {
            core, max_reach, ..
        })) => assert!(core == w.domain() && max_reach == MAX_REACH),
        other => panic!("{other:?}"),
    }
}

/// Out to `MAX_REACH`: the far field once failed to converge (n = 3/2, 20 digits, t = 5 and
/// 6) or converged to nonsense (16 digits, t = 6) from a first sweep that extrapolated a
/// delay ahead; here against the double-precision edge, good to about `1e-12` in `ln v`
/// there. (Release build: 1.5 s.)
#[test]
fn the_far_field_reaches_max_reach() {
    let w = PreciseWave::solve(
        1.5,
        &PreciseOptions {
            digits: 8,
            reach: MAX_REACH,
        },
    )
    .unwrap();
    assert!(w.domain() >= MAX_REACH, "domain {}", w.domain());
    let edge = super::super::solve(1.5)
        .unwrap()
        .leading_edge(&EdgeOptions::default())
        .unwrap();
    for t in [5.0, 5.5, MAX_REACH] {
        let ln_v = w.ln_velocity(t).unwrap().to_f64();
        let expected = edge.ln_velocity_at(-t).unwrap();
        assert!(
            (ln_v - expected).abs() < 1e-10,
            "t = {t}: {ln_v} vs {expected}"
        );
    }
    let agreement = w.accuracy().edge_agreement.unwrap();
    assert!(agreement < 1e-12, "{agreement:e}");
}

/// The cases that failed. `cargo test --release -- --ignored far_field_at_16_and_20_digits`
/// (release build: 20 s).
#[test]
#[ignore]
fn the_far_field_at_16_and_20_digits() {
    // (20 digits at t = 5 failed too; the core now serves it, the march starting further out.)
    for (digits, reach) in [(16, 6.0), (12, 5.0), (20, 6.0)] {
        let w = PreciseWave::solve(1.5, &PreciseOptions { digits, reach }).unwrap();
        let agreement = w.accuracy().edge_agreement.unwrap();
        println!("{digits} digits, reach {reach}: agreement {agreement:.1e}");
        assert!(w.domain() >= reach);
        assert!(
            agreement < 10f64.powi(-(digits as i32) - 2),
            "{agreement:e}"
        );
    }
}

/// The two marches' agreement against the error of the values themselves, measured against a
/// 40-digit wave, where `v` and `R` are read: it must neither miss the error (it is the
/// difference of two discretisations, the values' and a finer one) nor exaggerate it (the
/// check's narrower stencils and shorter grid once put it at 5e-28 while the values were good
/// to 5e-37). `cargo test --release -- --ignored agreement_measures` (release build: n = 3/2
/// about 2 minutes; n = 3 is `agreement_measures_the_error_at_n_3`).
fn agreement_measures_the_error(n: f64, reach: f64, reference_digits: usize) {
    let w = PreciseWave::solve(n, &PreciseOptions { digits: 32, reach }).unwrap();
    // Marched a delay further where it may, so that the end of its grid is far from where
    // it is read.
    let reference = PreciseWave::solve(
        n,
        &PreciseOptions {
            digits: reference_digits,
            reach: (reach + 1.0).min(MAX_REACH),
        },
    )
    .unwrap();
    let bits = reference.bits();
    // The largest error, of v or R, and where.
    let mut error = (0.0_f64, "", 0.0);
    // Every 1/64 and off the nodes, on t <= 0 for v and (R(t) = R(-1 - t)) on t >= 0, where
    // R comes from s = -1 - t down to -reach - 1.
    for k in 0..=(64.0 * reach) as i64 {
        let t = Float::from_f64(-(k as f64 + 0.37) / 64.0, bits).max(Float::from_f64(-reach, bits));
        let ln_v = &w.ln_velocity_at(&t).unwrap() - &reference.ln_velocity_at(&t).unwrap();
        let t = -&t;
        let ln_r = &w.ln_compression_at(&t).unwrap() - &reference.ln_compression_at(&t).unwrap();
        for (e, what) in [(ln_v, "v"), (ln_r, "R")] {
            if e.abs().to_f64() > error.0 {
                error = (e.abs().to_f64(), what, t.to_f64());
            }
        }
    }
    let (error, what, at) = error;
    let agreement = w.accuracy().edge_agreement.expect("a far field");
    println!(
        "n = {n}: agreement {agreement:.1e}, error against {reference_digits} digits {error:.1e} ({what} at |t| = {at})"
    );
    assert!(agreement < 1e-30, "{agreement:e}");
    // The error is the far field's, which the agreement must not miss, or the core's where
    // it joins, which is held to digits + 2 digits (1e-34).
    assert!(
        error < (3.0 * agreement).max(1e-34) && agreement < 30.0 * error,
        "agreement {agreement:e}, error {error:e}"
    );
}

#[test]
#[ignore]
fn agreement_measures_the_error_at_n_3_2() {
    // At 32 digits the core holds the values to 34 digits out to about t = 5, so the far
    // field is read only beyond (the reference cannot reach a delay further there).
    agreement_measures_the_error(1.5, MAX_REACH, 40);
}

#[test]
#[ignore]
fn agreement_measures_the_error_at_n_3() {
    // A 40-digit reference is refused: at n = 3 the 40-digit far field's marches agree to
    // 7.3e-38 out to t = 4 (2.2e-37 to t = 5), short of its last digits.
    agreement_measures_the_error(3.0, 3.0, 36);
}

/// Where the far field would need more than its node budget, the refusal comes before the
/// march and says how far it reaches (n = 5 at t = 6 once failed after 14 s with the depth
/// in ln v where the nodes ran out). (Release build: 1 s.)
#[test]
fn the_far_field_beyond_its_budget_says_where_it_ends() {
    let error = PreciseWave::solve(
        5.0,
        &PreciseOptions {
            digits: 8,
            reach: MAX_REACH,
        },
    )
    .unwrap_err();
    match error {
        crate::error::Error::Wave(WaveError::FarFieldTooDeep { max_reach, .. }) => {
            assert!(max_reach > 3.5 && max_reach < MAX_REACH, "{max_reach}");
        }
        other => panic!("{other}"),
    }
}
