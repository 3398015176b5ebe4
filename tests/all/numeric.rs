//! The series against independent numerics, and the numerics against each other.

use solitary::analysis::reference::max_error;
use solitary::analysis::tail::{local_slopes, tail};
use solitary::analysis::validate::{SWEEP_E, sweep, validate};
use solitary::engine::coefficients::{Request, compute};
use solitary::engine::param::Parameterization;
use solitary::numeric::chain::ChainConfig;
use solitary::numeric::eval::{Formula, PreciseTruncations};
use solitary::numeric::nesterenko::Nesterenko;
use solitary::numeric::wave::solve;
use solitary::progress::Quiet;

#[test]
fn each_order_improves_on_the_last_at_three_halves_and_beats_nesterenko() {
    let c = compute(&Request::new(Parameterization::Paper, 4), &Quiet).unwrap();
    let v = validate(
        &c,
        1.5,
        &[0, 1, 2, 3, 4],
        Some((ChainConfig::default(), 50)),
        &Quiet,
    )
    .unwrap();
    let errors: Vec<f64> = v.rows.iter().map(|r| r.max_error_wave).collect();
    for k in 1..5 {
        assert!(errors[k] < errors[k - 1], "K = {k}: {errors:?}");
    }
    // The paper's third order solution (K = 2) is "nearly indistinguishable" at the crest.
    assert!(errors[2] < 1e-3 && errors[4] < 1e-4, "{errors:?}");
    let nesterenko = v.rows.last().unwrap();
    assert_eq!(nesterenko.label, "Nesterenko");
    assert!(nesterenko.max_error_wave > 100.0 * errors[2]);
    // Two independent numerical solutions: the exact wave and ball 50 of the simulated chain.
    // With the steady delay they agree to round-off of the simulation (1.3e-13).
    let agreement = v.wave_vs_simulation.unwrap();
    assert!(agreement < 1e-12, "exact wave vs simulation: {agreement:e}");
    assert!(
        v.rows[3].turns_upward_at.is_some(),
        "V6's leading coefficient is positive"
    );
    assert!(v.rows[4].turns_upward_at.is_none());
}

#[test]
fn near_one_the_errors_hold_against_the_series_summed_far_beyond() {
    // At n = 1.02 the terms fall by about e^2 = 1/101 per order: the series summed to K = 30
    // in exact rationals (rounded once, to 256 bits) is good to about 1e-30, far below the
    // errors of V0..V8 and V0..V16. An independent reference: no wave is solved.
    let c = compute(&Request::new(Parameterization::Paper, 30), &Quiet).unwrap();
    let n = 1.02;
    let v = validate(&c, n, &[4, 8], None, &Quiet).unwrap();
    let series = PreciseTruncations::new(&c, 30, n, 256, v.core_t).unwrap();
    let times: Vec<f64> = (0..=600).map(|i| v.core_t * i as f64 / 600.0).collect();
    for (row, k) in v.rows.iter().zip([4, 8]) {
        let error = |t: f64| {
            let w = series.exponents(t);
            (&w[k].exp() - &w[30].exp()).to_f64()
        };
        let sampled: Vec<f64> = times.iter().map(|&t| error(t)).collect();
        let (_, expected) = max_error(&error, &times, &sampled);
        let off = (row.max_error_wave - expected) / expected;
        assert!(
            row.resolved && off.abs() < 1e-3,
            "K = {k}: {:e} against {expected:e}",
            row.max_error_wave
        );
        let at_two = error(2.0) / series.exponents(2.0)[30].exp().to_f64();
        let off = (row.relative_error_wave[1] - at_two) / at_two;
        assert!(
            off.abs() < 1e-3,
            "K = {k}, t = 2: {:e} against {at_two:e}",
            row.relative_error_wave[1]
        );
    }
    // Below anything the double-precision wave could measure (3.7e-19).
    assert!(
        v.rows[1].max_error_wave < 1e-17,
        "{:e}",
        v.rows[1].max_error_wave
    );
}

#[test]
fn far_from_the_crest_relative_errors_are_true_ones() {
    // At n = 2, t = 4 the wave is 2.247939652759939e-26 (the 20-digit far field of `solitary
    // wave --n 2 --digits 20 --t 4`); the double-precision spectral wave there is round-off,
    // and the relative error of every truncation used to read -1.
    let c = compute(&Request::new(Parameterization::Paper, 2), &Quiet).unwrap();
    let v = validate(&c, 2.0, &[0], None, &Quiet).unwrap();
    // V0 = exp(1/2 - 6 e^2 t^2) with e^2 = 1/3.
    let exact = 2.247939652759939e-26;
    let expected = ((0.5f64 - 32.0).exp() - exact) / exact;
    let got = v.rows[0].relative_error_wave[3];
    assert!(
        ((got - expected) / expected).abs() < 1e-10,
        "{got:e} against {expected:e}"
    );
}

#[test]
fn truncation_errors_shrink_like_e_to_the_2k_plus_2() {
    let c = compute(&Request::new(Parameterization::Paper, 4), &Quiet).unwrap();
    let ns: Vec<f64> = SWEEP_E
        .iter()
        .map(|&e| Parameterization::Paper.n_of_e(e))
        .collect();
    let s = sweep(&c, &ns, &[0, 1, 2, 3, 4], &Quiet).unwrap();
    for r in &s.rows {
        assert!(
            (r.fitted_slope - r.expected_slope as f64).abs() < 0.15,
            "K = {}: slope {}",
            r.order,
            r.fitted_slope
        );
    }
    assert!(s.passed());
}

#[test]
fn the_other_parameterisations_describe_the_same_wave() {
    // Different e, different coefficients, the same function of t: at n = 1.02 all three
    // series through V8 agree with the exact wave to about e^10 (e = 0.1 to 0.14 here).
    let wave = solve(1.02).unwrap();
    for param in Parameterization::ALL {
        let c = compute(&Request::new(param, 4), &Quiet).unwrap();
        let f = Formula::new(&c, 4, 1.02).unwrap();
        for t in [0.0, 2.0, 5.0, 9.0] {
            let rel = (f.velocity(t) - wave.velocity_at(t)) / wave.velocity_at(t);
            assert!(rel.abs() < 1e-8, "{param} at t = {t}: {rel:e}");
        }
    }
}

#[test]
fn nesterenko_reduces_to_the_paper_at_three_halves() {
    let a = Nesterenko::new(1.5).unwrap();
    for t in [0.0, 0.5, 1.7, 2.4] {
        let expected = 25.0 / 16.0 * (2.0 * t / 10f64.sqrt()).cos().powi(4);
        approx::assert_abs_diff_eq!(a.velocity(t), expected, epsilon = 1e-14);
    }
    assert_eq!(
        a.velocity(10f64.sqrt() * std::f64::consts::PI / 4.0 + 1e-9),
        0.0
    );
}

#[test]
fn the_leading_edge_approaches_the_predicted_slope_in_both_solutions() {
    let t = tail(1.5, Some((ChainConfig::default(), 50, 12.0))).unwrap();
    let sim = t.simulation.as_ref().unwrap();
    for curve in [&t.wave, sim] {
        assert!(
            curve.smallest_velocity < 1e-290,
            "{}: {:e}",
            curve.source,
            curve.smallest_velocity
        );
        // Sec. IV: the slope tends to -ln n slowly; near v = 1e-300 it is within 6% of it.
        assert!(
            (curve.fitted_slope - t.predicted_slope).abs() < 0.06 * t.predicted_slope.abs(),
            "{}",
            curve.fitted_slope
        );
        assert!(
            curve.fitted_slope < t.predicted_slope,
            "approached from below"
        );
    }
    // Appendix A: ahead of the wave the simulation keeps relative accuracy, though fewer
    // digits the further out (against the exact edge, accurate to ~1e-12 there).
    let by_level = |level: f64| {
        t.simulation_vs_exact
            .iter()
            .find(|c| c.level == level)
            .unwrap()
            .relative_difference
            .abs()
    };
    assert!(by_level(1e-50) < 1e-4);
    assert!(by_level(1e-100) < 1e-3);
    assert!(by_level(1e-300) < 0.3);
    assert!(by_level(1e-50) < by_level(1e-300));
    // Far below the floating-point range the local slope closes in on -ln n, monotonically,
    // its gap shrinking roughly like 1 / ln|ln v|'s slow correction.
    let gaps: Vec<f64> = t.deep.iter().map(|d| d.slope - t.predicted_slope).collect();
    assert_eq!(gaps.len(), 4);
    assert!(gaps.windows(2).all(|w| w[1].abs() < w[0].abs()), "{gaps:?}");
    assert!(gaps.iter().all(|g| *g < 0.0), "{gaps:?}");
    assert!(gaps[3].abs() < 1e-3, "{gaps:?}");
}

#[test]
fn the_far_edge_slope_is_minus_ln_n_at_other_exponents() {
    for n in [1.1, 3.0] {
        let deep = local_slopes(n, &[-1e3, -1e4]).unwrap();
        assert!(deep[0].ln_v <= -1e3 && deep[0].ln_v > -1e3 - 10.0);
        let gap = (deep[1].slope + f64::ln(n)) / f64::ln(n);
        assert!(gap < 0.0 && gap.abs() < 0.015, "n = {n}: {gap}");
    }
}

fn run(args: &[&str]) -> (Option<i32>, String, String) {
    let o = std::process::Command::new(env!("CARGO_BIN_EXE_solitary"))
        .env("XDG_CACHE_HOME", env!("CARGO_TARGET_TMPDIR"))
        .args(args)
        .output()
        .unwrap();
    (
        o.status.code(),
        String::from_utf8_lossy(&o.stdout).into_owned(),
        String::from_utf8_lossy(&o.stderr).into_owned(),
    )
}

#[test]
fn eval_prints_the_good_rows_and_names_the_truncations_past_their_best() {
    let (code, out, err) = run(&["eval", "--n", "3", "--t", "0:6:1"]);
    assert_eq!(code, Some(1), "{err}");
    // The rule by a second route: each term as the difference of two truncated exponents.
    let c = compute(&Request::new(Parameterization::Paper, 4), &Quiet).unwrap();
    let w: Vec<Formula> = (0..=4).map(|k| Formula::new(&c, k, 3.0).unwrap()).collect();
    let mut good = Vec::new();
    for t in 0..=6 {
        let t = f64::from(t);
        let term = |k: usize| (w[k].unit_exponent(t) - w[k - 1].unit_exponent(t)).abs();
        let smallest = (1..4).map(term).fold(f64::INFINITY, f64::min);
        if term(4) <= smallest * (1.0 + 1e-9) {
            good.push(t);
        } else {
            let best = (1..4).min_by(|&a, &b| term(a).total_cmp(&term(b))).unwrap();
            assert!(
                err.contains(&format!("t = {t}: ")) && err.contains(&format!("K* = {best}")),
                "t = {t}: {err}"
            );
        }
    }
    let rows: Vec<f64> = out
        .lines()
        .skip(1)
        .map(|l| l.split(',').next().unwrap().parse().unwrap())
        .collect();
    assert_eq!(rows, good, "{out}");
    assert!(!good.is_empty());
    assert!(
        err.lines()
            .last()
            .unwrap()
            .contains("no value that can be stood behind")
    );
}

#[test]
fn eval_never_prints_values_beyond_the_double_range() {
    let (code, out, err) = run(&["eval", "--n", "1.5", "--t", "0", "--delay", "1e-308"]);
    assert_eq!(code, Some(2));
    assert!(
        out.is_empty() && err.contains("scaling to delay 1.00e-308"),
        "{err}"
    );
    let (code, out, err) = run(&["eval", "--n", "1.5", "--t", "0,1", "--delay", "1e308"]);
    assert_eq!(code, Some(2));
    assert!(out.is_empty() && err.contains("1e-1540"), "{err}");
    // Far out in the tail the Gaussian underflows: the row is named, not printed as 0.
    let (code, out, err) = run(&["eval", "--n", "1.5", "--order", "0", "--t", "0,90"]);
    assert_eq!(code, Some(1));
    assert_eq!(out.lines().count(), 2, "{out}");
    assert!(
        err.contains("t = 90: v (about 1e-") && err.contains("underflows"),
        "{err}"
    );
    let (code, out, err) = run(&[
        "eval",
        "--n",
        "100",
        "--order",
        "1",
        "--t",
        "1",
        "--compression",
        "--allow-divergent",
    ]);
    assert_eq!(code, Some(1), "{out}");
    assert!(
        !out.contains("inf") && err.contains("flows the double range"),
        "{err}"
    );
}

#[test]
fn tail_and_validate_refuse_impossible_samples_at_once() {
    for (args, expected) in [
        (&["tail", "--depth", "1e308"][..], "between 2 and 1000"),
        (&["tail", "--depth", "1e9"], "between 2 and 1000"),
        (&["tail", "--depth", "0"], "got 0"),
        (&["tail", "--balls", "2"], "needs at least 15 balls"),
        (
            &["validate", "--ball", "2", "--orders", "0"],
            "between 9 and 99",
        ),
        (&["validate", "--orders", "4,4"], "listed twice"),
        (&["validate", "--ns", "1.5,2"], "--sweep"),
        (
            &["validate", "--orders", "0..1000", "--no-simulation"],
            "limit without --force",
        ),
    ] {
        let start = std::time::Instant::now();
        let (code, out, err) = run(args);
        assert_eq!(code, Some(2), "{args:?}: {err}");
        assert!(
            out.is_empty() && err.trim_end().lines().count() == 1,
            "{args:?}: {err}"
        );
        assert!(err.contains(expected), "{args:?}: {err}");
        assert!(start.elapsed().as_secs_f64() < 5.0, "{args:?}");
    }
}

#[test]
fn a_failed_sweep_says_so_on_stderr() {
    let (code, out, err) = run(&[
        "validate",
        "--sweep",
        "--ns",
        "1.5,2,3",
        "--orders",
        "0..2",
        "--no-simulation",
    ]);
    assert_eq!(code, Some(1));
    assert!(out.contains("sweep: FAILED"));
    assert!(
        err.lines().last().unwrap().contains("sweep failed") && err.contains("expected e^"),
        "{err}"
    );
}

#[test]
fn the_tail_flags_a_simulated_slope_that_has_not_converged() {
    let t = tail(1.1, Some((ChainConfig::default(), 50, 12.0))).unwrap();
    assert_eq!(t.simulation_converged, Some(false));
    // The exact edge reaches 1e-300 about 32 delays ahead at n = 1.1.
    assert!(
        t.depth_needed > 25.0 && t.depth_needed < 45.0,
        "{}",
        t.depth_needed
    );
    let at_depth = tail(1.1, Some((ChainConfig::default(), 50, t.depth_needed))).unwrap();
    assert_eq!(at_depth.simulation_converged, Some(true));
    let gap = at_depth.simulation.unwrap().fitted_slope - at_depth.wave.fitted_slope;
    assert!(gap.abs() < 0.1 * t.predicted_slope.abs(), "{gap}");
}

/// The validation table of the summations (issue 10) against the exact wave, and the targets:
/// at n = 3/2 with 86 orders Borel–Padé within 1e-12 for |t| <= 0.5 and 1e-9 for |t| <= 3,
/// and at n = 2 three times better than optimal truncation at the crest. With `--nocapture`
/// it prints the table of README and `derivations/summation.md`.
#[test]
fn borel_pade_beats_every_truncation_against_the_exact_wave() {
    use solitary::analysis::summation::{TABLE_EXPONENTS, TABLE_TIMES, table};
    let c = compute(&Request::new(Parameterization::Paper, 86), &Quiet).unwrap();
    let rows = table(&c, &Quiet).unwrap();
    assert_eq!(rows.len(), TABLE_EXPONENTS.len() * TABLE_TIMES.len());
    let e = |x: Option<f64>| x.map_or("refused".to_string(), |x| format!("{x:+.1e}"));
    let b = |x: Option<f64>| x.map_or(String::new(), |x| format!(" ({x:.1e})"));
    for r in &rows {
        println!(
            "| {} | {} | {} | {}{} | {}{} | {:+.1e} |",
            r.n,
            r.t,
            e(r.eq17),
            e(r.optimal),
            b(r.optimal_estimate),
            e(r.borel_pade),
            b(r.borel_pade_estimate),
            r.nesterenko
        );
    }
    let at = |n: f64, t: f64| rows.iter().find(|r| r.n == n && r.t == t).unwrap();
    for t in [0.0, 0.5] {
        let r = at(1.5, t);
        assert!(r.borel_pade.unwrap().abs() <= 1e-12, "{r:?}");
    }
    for t in [1.0, 1.5, 2.0, 3.0] {
        let r = at(1.5, t);
        assert!(r.borel_pade.unwrap().abs() <= 1e-9, "{r:?}");
        // Better than the best truncation, and far better than Eq. (17) and Nesterenko.
        assert!(
            r.borel_pade.unwrap().abs() < r.optimal.unwrap().abs(),
            "{r:?}"
        );
    }
    let crest = at(2.0, 0.0);
    assert!(
        3.0 * crest.borel_pade.unwrap().abs() <= crest.optimal.unwrap().abs(),
        "{crest:?}"
    );
    for r in &rows {
        if let (Some(b), Some(e17)) = (r.borel_pade, r.eq17)
            && r.t <= 3.0
        {
            assert!(b.abs() < e17.abs() && b.abs() < r.nesterenko.abs(), "{r:?}");
        }
    }
    // Far out at n = 5 the sums fail (at t = 2.75 Borel-Padé once gave v = 1e44): every
    // point is refused or is a value of the wave, below its crest, with an estimate below 1.
    use solitary::numeric::sum::{Evaluator, Method};
    let crest = solve(5.0).unwrap().peak_velocity();
    for method in [Method::Optimal, Method::BorelPade] {
        let e = Evaluator::new(&c, method, 86, 5.0).unwrap();
        for i in 0..=12 {
            let t = 2.0 + 0.25 * i as f64;
            if let Ok(p) = e.point(t, false, false) {
                assert!(p.v < crest && p.error_estimate.unwrap() < 1.0, "{t}: {p:?}");
            }
        }
    }
}
