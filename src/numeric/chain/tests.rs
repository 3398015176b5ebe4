//! The paper's numbers (Sec. III), conservation, the steadiness of the wave, the scaling
//! symmetry of Sec. II, and bad input.

use std::sync::OnceLock;

use super::model::Chain;
use super::run::{Plan, run};
use super::*;

/// The paper's run at the default tolerance, shared by the tests that read it.
fn paper_run() -> &'static ChainRun {
    static RUN: OnceLock<ChainRun> = OnceLock::new();
    RUN.get_or_init(|| {
        simulate(&ChainConfig::default(), &Observe::default()).expect("the paper's run")
    })
}

/// The paper's run (at `tolerance`) with a snapshot when ball 75, three quarters down the
/// chain, is at its peak. Ahead of the crest the velocities change by orders of magnitude
/// within a fraction of a delay, so the phase of the snapshot matters.
fn three_quarters_snapshot(tolerance: f64) -> Snapshot {
    let time = paper_run().peak_times[74].expect("ball 75 peaks");
    let config = ChainConfig {
        tolerance,
        ..ChainConfig::default()
    };
    let observe = Observe {
        snapshot_times: vec![time],
        ..Observe::default()
    };
    let mut run = simulate(&config, &observe).expect("the paper's run with a snapshot");
    run.snapshots.remove(0)
}

fn default_snapshot() -> &'static Snapshot {
    static SNAPSHOT: OnceLock<Snapshot> = OnceLock::new();
    SNAPSHOT.get_or_init(|| three_quarters_snapshot(DEFAULT_TOLERANCE))
}

fn close(value: f64, expected: f64, tolerance: f64) -> bool {
    (value - expected).abs() <= tolerance
}

#[test]
fn rebound_and_exit_velocities_match_the_paper() {
    let v = &paper_run().final_velocities;
    assert!(close(v[0], -0.071, 5e-4), "ball 1 rebounds at {}", v[0]);
    assert!(close(v[1], -0.030, 5e-4), "ball 2 rebounds at {}", v[1]);
    assert!(close(v[99], 0.986, 1e-3), "ball 100 leaves at {}", v[99]);
    assert!(close(v[98], 0.149, 1e-3), "ball 99 leaves at {}", v[98]);
    // Rebounds shrink roughly geometrically along the chain (Fig. 3).
    for i in 0..30 {
        assert!(
            v[i] < v[i + 1] && v[i + 1] < 0.0,
            "ball {}: {} then {}",
            i + 1,
            v[i],
            v[i + 1]
        );
    }
}

#[test]
fn energy_and_momentum_are_conserved() {
    let run = paper_run();
    // The paper reports 1e-10 at its tolerance of 1e-11; ours is 1e-14.
    assert!(
        run.energy_error.abs() < 1e-13,
        "energy error {:e}",
        run.energy_error
    );
    assert!(
        run.max_energy_drift < 2e-13,
        "energy drift {:e}",
        run.max_energy_drift
    );
    assert!(
        run.momentum_error.abs() < 1e-13,
        "momentum error {:e}",
        run.momentum_error
    );
    assert!(
        run.unspent_energy <= run.config.tolerance,
        "{:e}",
        run.unspent_energy
    );
}

#[test]
fn the_wave_is_localized_as_in_fig_two() {
    let snapshot = default_snapshot();
    assert_eq!(snapshot.crest, 75);
    let v = &snapshot.velocities;
    let ratio = |ahead: usize| v[74 + ahead] / v[74];
    // "3 balls away from the crest of the wave, the velocity is about 1e-5 times smaller".
    assert!((1e-6..1e-4).contains(&ratio(3)), "3 ahead: {:e}", ratio(3));
    // "about 11 balls ahead of the crest ... smaller by a factor of almost 1e-300".
    assert!(
        (1e-300..1e-288).contains(&ratio(11)),
        "11 ahead: {:e}",
        ratio(11)
    );
    // Past that, double precision has nothing left: the tail underflows to exactly zero.
    assert_eq!(v[74 + 12], 0.0);
    // Ahead of the crest every velocity is positive and falls off ever faster (Appendix A:
    // each is accumulated from increments of one sign, never cancelled to garbage).
    for i in 75..85 {
        let (before, after) = (v[i] / v[i - 1], v[i + 1] / v[i]);
        assert!(
            v[i + 1] > 0.0 && after < before,
            "balls {}..{}: {:e}, {:e}",
            i,
            i + 2,
            before,
            after
        );
    }
}

#[test]
fn tiny_velocities_keep_their_relative_accuracy() {
    // The same snapshot at a 10 times looser tolerance. Far ahead of the crest the values
    // agree to several digits although they are down to 1e-294 of the crest; the last few
    // change by orders of magnitude within a step, and keep one or two.
    let (a, b) = (
        &default_snapshot().velocities,
        &three_quarters_snapshot(1e-13).velocities,
    );
    for ahead in 1..12 {
        let i = 74 + ahead;
        let relative = (a[i] / b[i] - 1.0).abs();
        let allowed = if ahead <= 8 { 1e-4 } else { 5e-2 };
        assert!(
            relative < allowed,
            "{ahead} ahead: {:e} vs {:e}",
            a[i],
            b[i]
        );
    }
}

#[test]
fn the_delay_is_constant_along_the_chain() {
    let run = paper_run();
    let delay = run.delay.expect("a steady part");
    assert_eq!((delay.first_ball, delay.last_ball), (26, 76));
    assert!(delay.spread < 1e-7 * delay.mean, "{delay:?}");
    assert!(close(delay.mean, 1.19, 0.01), "{delay:?}");
    // Beyond the measured range too: from ball 20 to ball 90 every gap is the same.
    let peaks: Vec<f64> = run.peak_times[19..90]
        .iter()
        .map(|t| t.expect("a peak"))
        .collect();
    for (i, pair) in peaks.windows(2).enumerate() {
        let gap = pair[1] - pair[0];
        assert!(
            (gap / delay.mean - 1.0).abs() < 1e-6,
            "between balls {} and {}: {gap}",
            i + 20,
            i + 21
        );
    }
    assert_eq!(run.peak_times[0], None);
    assert_eq!(run.peak_times[99], None);
}

#[test]
fn scaling_symmetry_of_section_two() {
    // For n = 3/2, a striker 2^5 times faster gives the same motion twice as fast.
    let slow = ChainConfig {
        balls: 40,
        ..ChainConfig::default()
    };
    let fast = ChainConfig {
        striker_velocity: 32.0,
        ..slow
    };
    let (slow, fast) = (
        simulate(&slow, &Observe::default()).unwrap(),
        simulate(&fast, &Observe::default()).unwrap(),
    );
    let (a, b) = (slow.delay.unwrap().mean, fast.delay.unwrap().mean);
    assert!((b / a - 0.5).abs() < 1e-10, "delays {a} and {b}");
    for (u, w) in slow.final_velocities.iter().zip(&fast.final_velocities) {
        assert!((w / 32.0 - u).abs() < 1e-12, "{u} and {w}");
    }
    // And for n = 2 the factor is 2^((n+1)/(n-1)) = 8 (this also runs the general power).
    let slow = ChainConfig {
        balls: 30,
        exponent: 2.0,
        ..ChainConfig::default()
    };
    let fast = ChainConfig {
        striker_velocity: 8.0,
        ..slow
    };
    let (slow, fast) = (
        simulate(&slow, &Observe::default()).unwrap(),
        simulate(&fast, &Observe::default()).unwrap(),
    );
    let (a, b) = (slow.delay.unwrap().mean, fast.delay.unwrap().mean);
    assert!((b / a - 0.5).abs() < 1e-10, "n = 2 delays {a} and {b}");
    assert!(
        slow.energy_error.abs() < 1e-12 && slow.momentum_error.abs() < 1e-13,
        "{:e}",
        slow.energy_error
    );
}

#[test]
fn the_window_changes_nothing() {
    let config = ChainConfig {
        balls: 30,
        ..ChainConfig::default()
    };
    let plan = Plan {
        landings: &[20.0],
        series_balls: &[],
        series_times: &[],
    };
    let windowed = run(Chain::new(30, 1.5), &config, &plan).unwrap();
    let full = run(Chain::new(30, 1.5).without_window(), &config, &plan).unwrap();
    for (a, b) in windowed.final_velocities.iter().zip(&full.final_velocities) {
        assert!((a - b).abs() < 1e-14, "{a} vs {b}");
    }
    for (a, b) in windowed.peaks.iter().zip(&full.peaks) {
        let (a, b) = (a.map(|p| p.0), b.map(|p| p.0));
        assert!(a.zip(b).is_none_or(|(a, b)| (a - b).abs() < 1e-12) && a.is_some() == b.is_some());
    }
    // Down to the smallest values ahead of the wave.
    let (a, b) = (&windowed.landed[0], &full.landed[0]);
    for i in 0..30 {
        assert!(
            a[i] == b[i] || (a[i] / b[i] - 1.0).abs() < 1e-12,
            "ball {}: {:e} vs {:e}",
            i + 1,
            a[i],
            b[i]
        );
    }
    assert!(windowed.stats.rhs_evaluations == full.stats.rhs_evaluations);
}

#[test]
fn the_hertz_shortcut_is_the_general_power() {
    let config = ChainConfig {
        balls: 20,
        ..ChainConfig::default()
    };
    let plan = Plan {
        landings: &[],
        series_balls: &[],
        series_times: &[],
    };
    let fast = run(Chain::new(20, 1.5), &config, &plan).unwrap();
    let general = run(Chain::new(20, 1.5).without_shortcut(), &config, &plan).unwrap();
    // Different roundings take different steps: the runs agree to the integration error.
    for (a, b) in fast.final_velocities.iter().zip(&general.final_velocities) {
        assert!((a - b).abs() < 1e-11, "{a} vs {b}");
    }
}

#[test]
fn the_unit_delay_wave_peaks_where_the_asymptotics_say() {
    let config = ChainConfig {
        balls: 40,
        ..ChainConfig::default()
    };
    let s = [-1.0, -0.5, 0.0, 0.5, 1.0];
    let profile = unit_delay_profile(&config, 20, &s).unwrap();
    assert_eq!(profile.velocity_exponent, 5.0);
    let v = &profile.velocity;
    // Eq. (17) at its crest, exp(1/2 + e^2 V2(0) + e^4 V4(0)) with e^2 = 1/5, which the
    // paper finds "nearly indistinguishable from the numerical solution".
    let e2: f64 = 0.2;
    let asymptotic = (0.5 - e2 / 20.0 - e2 * e2 * 211.0 / 2100.0).exp();
    assert!(
        (v[2] / asymptotic - 1.0).abs() < 5e-3,
        "crest {} vs {asymptotic}",
        v[2]
    );
    // A symmetric hump, lower on both sides.
    assert!(
        v[1] < v[2] && v[3] < v[2] && v[0] < v[1] && v[4] < v[3],
        "{v:?}"
    );
    assert!(
        (v[1] / v[3] - 1.0).abs() < 1e-3 && (v[0] / v[4] - 1.0).abs() < 1e-2,
        "{v:?}"
    );
}

#[test]
fn series_follow_the_integrated_solution() {
    let config = ChainConfig {
        balls: 12,
        ..ChainConfig::default()
    };
    let times = vec![0.0, 3.3, 7.0, 500.0];
    let observe = Observe {
        snapshot_times: times.clone(),
        series_balls: vec![1, 6, 12],
        series_times: times,
    };
    let run = simulate(&config, &observe).unwrap();
    let series = run.series.as_ref().unwrap();
    assert_eq!(series.velocities[0][0], 1.0);
    for (b, &ball) in series.balls.iter().enumerate() {
        for (i, snapshot) in run.snapshots.iter().enumerate() {
            let (dense, landed) = (series.velocities[b][i], snapshot.velocities[ball - 1]);
            assert!(
                (dense - landed).abs() < 1e-12,
                "ball {ball} at {}: {dense} vs {landed}",
                snapshot.time
            );
        }
    }
    // Long after the end everything flies at its final velocity.
    assert_eq!(run.snapshots[3].velocities, run.final_velocities);
}

#[test]
fn two_balls_exchange_their_velocities() {
    let run = simulate(
        &ChainConfig {
            balls: 2,
            ..ChainConfig::default()
        },
        &Observe::default(),
    )
    .unwrap();
    assert!(
        close(run.final_velocities[0], 0.0, 1e-12) && close(run.final_velocities[1], 1.0, 1e-12),
        "{:?}",
        run.final_velocities
    );
    assert_eq!(run.peak_times, vec![None, None]);
    assert!(run.delay.is_none());
}

fn invalid(result: Result<impl std::fmt::Debug>) -> String {
    match result {
        Err(Error::InvalidInput(message)) => {
            assert!(
                !message.is_empty() && !message.contains('\n'),
                "{message:?}"
            );
            message
        }
        other => panic!("expected an input error, got {other:?}"),
    }
}

#[test]
fn bad_input_is_rejected_with_a_reason() {
    let good = ChainConfig::default();
    let none = Observe::default();
    let bad_configs = [
        ChainConfig { balls: 0, ..good },
        ChainConfig { balls: 1, ..good },
        ChainConfig {
            balls: MAX_BALLS + 1,
            ..good
        },
        ChainConfig {
            exponent: 1.0,
            ..good
        },
        ChainConfig {
            exponent: 0.5,
            ..good
        },
        ChainConfig {
            exponent: f64::NAN,
            ..good
        },
        ChainConfig {
            exponent: f64::INFINITY,
            ..good
        },
        ChainConfig {
            striker_velocity: 0.0,
            ..good
        },
        ChainConfig {
            striker_velocity: -1.0,
            ..good
        },
        ChainConfig {
            striker_velocity: f64::NAN,
            ..good
        },
        ChainConfig {
            tolerance: 0.0,
            ..good
        },
        ChainConfig {
            tolerance: 1.0,
            ..good
        },
        ChainConfig {
            tolerance: 1.5,
            ..good
        },
        ChainConfig {
            tolerance: f64::NAN,
            ..good
        },
        ChainConfig {
            tolerance: 1e-20,
            ..good
        },
    ];
    for config in bad_configs {
        invalid(simulate(&config, &none));
        invalid(unit_delay_profile(&config, 2, &[0.0]));
    }
    assert!(
        invalid(simulate(&ChainConfig { balls: 1, ..good }, &none)).contains("at least 2 balls")
    );
    let small = ChainConfig { balls: 5, ..good };
    let bad_observations = [
        Observe {
            snapshot_times: vec![-1.0],
            ..Observe::default()
        },
        Observe {
            snapshot_times: vec![f64::NAN],
            ..Observe::default()
        },
        Observe {
            series_times: vec![f64::INFINITY],
            series_balls: vec![1],
            ..Observe::default()
        },
        Observe {
            series_balls: vec![0],
            ..Observe::default()
        },
        Observe {
            series_balls: vec![6],
            ..Observe::default()
        },
    ];
    for observe in bad_observations {
        invalid(simulate(&small, &observe));
    }
    invalid(unit_delay_profile(&small, 1, &[0.0]));
    invalid(unit_delay_profile(&small, 5, &[0.0]));
    invalid(unit_delay_profile(&small, 2, &[f64::NAN]));
    invalid(unit_delay_profile(
        &ChainConfig { balls: 12, ..good },
        6,
        &[-1e6],
    ));
}

/// A few seconds in a debug build:
/// `cargo test --lib numeric::chain::tests::long_and_extreme_chains -- --ignored`.
#[test]
#[ignore]
fn long_and_extreme_chains() {
    // A thousand balls carry the same solitary wave as a hundred.
    let long = simulate(
        &ChainConfig {
            balls: 1000,
            ..ChainConfig::default()
        },
        &Observe::default(),
    )
    .unwrap();
    let (a, b) = (long.delay.unwrap().mean, paper_run().delay.unwrap().mean);
    assert!((a / b - 1.0).abs() < 1e-9, "delays {a} and {b}");
    assert!((long.final_velocities[999] - paper_run().final_velocities[99]).abs() < 1e-12);
    assert!(long.energy_error.abs() < 1e-12, "{:e}", long.energy_error);
    // Strikers far from unit speed keep the accuracy: the tolerance follows their scale.
    for v0 in [1e-6, 1e6] {
        let config = ChainConfig {
            balls: 50,
            striker_velocity: v0,
            ..ChainConfig::default()
        };
        let run = simulate(&config, &Observe::default()).unwrap();
        assert!(
            run.energy_error.abs() < 1e-13,
            "striker {v0}: {:e}",
            run.energy_error
        );
        assert!((run.final_velocities[49] / v0 - long.final_velocities[999]).abs() < 1e-12);
    }
}
