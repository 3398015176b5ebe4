//! The paper's numbers (Sec. III), the earlier implementation's results, conservation, the
//! steady delay, the scaling symmetry of Sec. II, known two-ball and mirror results, the
//! launched exact wave, and bad input.

use std::sync::OnceLock;

use super::*;
use crate::error::{Error, Kind};
use crate::numeric::wave;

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
fn only_subnormal_forces_are_flushed() {
    // HERTZ_FLUSH is the smallest compression whose force is normal: one below it, the
    // force would be subnormal, and it is zero.
    use super::model::HERTZ_FLUSH;
    let hertz = |x: f64| x * x.sqrt();
    assert!(hertz(HERTZ_FLUSH) >= f64::MIN_POSITIVE);
    assert!(hertz(HERTZ_FLUSH.next_down()) < f64::MIN_POSITIVE);
    assert!(hertz(HERTZ_FLUSH.next_down()) > 0.0);
    // The smallest velocities of Fig. 2 ahead of the crest are far above the normal range
    // and the snapshot reaches down to exact zeros, so nothing normal was lost.
    let v = &default_snapshot().velocities;
    assert!(v[75..86].iter().all(|v| *v > 1e-300), "{:e}", v[85]);
    assert_eq!(v[99], 0.0);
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

/// Gamma by Lanczos (g = 7, 9 terms), accurate to about 1e-15 for positive arguments.
fn gamma(x: f64) -> f64 {
    const G: [f64; 9] = [
        0.999_999_999_999_809_9,
        676.520_368_121_885_1,
        -1_259.139_216_722_402_8,
        771.323_428_777_653_1,
        -176.615_029_162_140_6,
        12.507_343_278_686_905,
        -0.138_571_095_265_720_12,
        9.984_369_578_019_572e-6,
        1.505_632_735_149_311_6e-7,
    ];
    if x < 0.5 {
        return std::f64::consts::PI / ((std::f64::consts::PI * x).sin() * gamma(1.0 - x));
    }
    let x = x - 1.0;
    let mut a = G[0];
    let t = x + 7.5;
    for (i, g) in G.iter().enumerate().skip(1) {
        a += g / (x + i as f64);
    }
    (2.0 * std::f64::consts::PI).sqrt() * t.powf(x + 0.5) * (-t).exp() * a
}

#[test]
fn the_hundred_balls_are_as_before() {
    // The earlier implementation integrated a window of the whole state at every step; the
    // runs must give the same motion.
    let reference: serde_json::Value =
        serde_json::from_str(include_str!("reference_100.json")).unwrap();
    let run = paper_run();
    let energy = reference["energy_error"].as_f64().unwrap();
    assert!(
        (run.energy_error - energy).abs() < 1e-12,
        "{:e} vs {energy:e}",
        run.energy_error
    );
    for (i, (v, r)) in run
        .final_velocities
        .iter()
        .zip(reference["final_velocities"].as_array().unwrap())
        .enumerate()
    {
        let r = r.as_f64().unwrap();
        assert!((v - r).abs() < 1e-12, "ball {}: {v} vs {r}", i + 1);
    }
}

#[test]
fn energy_and_momentum_are_conserved() {
    let run = paper_run();
    assert!(
        run.energy_error.abs() < 1e-13,
        "energy error {:e}",
        run.energy_error
    );
    assert!(
        run.max_energy_drift < 2e-13,
        "drift {:e}",
        run.max_energy_drift
    );
    assert!(
        run.momentum_error.abs() < 1e-13,
        "momentum {:e}",
        run.momentum_error
    );
    assert!(
        run.unspent_energy <= run.tolerance,
        "{:e}",
        run.unspent_energy
    );
    // Only the wave was integrated.
    assert!(run.stats.widest < 30, "{:?}", run.stats);
}

#[test]
fn the_delay_is_the_steady_one() {
    let run = paper_run();
    let delay = run.delay.expect("a steady part");
    // Past the transient (gaps converge by about 0.56 per ball) and short of the far end.
    assert!(delay.first_ball > 35 && delay.last_ball > 90, "{delay:?}");
    assert!(delay.spread < 1e-12 && delay.residual < 5e-13, "{delay:?}");
    assert!(delay.steady);
    // An independent measure: the peak velocity of the simulated wave fixes its delay
    // through the exact wave and the scaling symmetry.
    let peaks: Vec<f64> = run.peak_velocities[delay.first_ball - 1..delay.last_ball]
        .iter()
        .map(|v| v.unwrap())
        .collect();
    let peak = peaks.iter().sum::<f64>() / peaks.len() as f64;
    let exact = wave::solve(1.5).unwrap();
    let b = exact.with_peak_velocity(peak).unwrap().delay();
    assert!(
        (delay.mean / b - 1.0).abs() < 1e-12,
        "{} vs {b}",
        delay.mean
    );
}

#[test]
fn positions_and_forces_follow_the_motion() {
    let config = ChainConfig {
        balls: 12,
        ..ChainConfig::default()
    };
    let times: Vec<f64> = (0..=40).map(|i| 0.5 * i as f64).collect();
    let observe = Observe {
        snapshot_times: times.clone(),
        series_balls: vec![1, 6, 7, 12],
        series_times: SeriesTimes::At(times),
        positions: true,
    };
    let run = simulate_setup(&config.setup(), &observe, false, &crate::progress::Quiet).unwrap();
    let s = run.series.as_ref().unwrap();
    let positions = s.positions.as_ref().unwrap();
    #[allow(clippy::needless_range_loop)]
    for i in 0..s.times.len() {
        // Dense output against the state integrated to each time.
        for (b, &ball) in s.balls.iter().enumerate() {
            let landed = run.snapshots[i].velocities[ball - 1];
            assert!((s.velocities[b][i] - landed).abs() < 1e-12);
        }
        // The contact between balls 6 and 7 from their positions: the force law.
        let x = positions[1][i] - positions[2][i];
        let f = x.max(0.0).powf(1.5);
        assert!(
            (s.forces_ahead[1][i] - f).abs() < 1e-10,
            "t = {}: {f}",
            s.times[i]
        );
        assert!((s.forces_behind[2][i] - s.forces_ahead[1][i]).abs() < 1e-15);
        assert!((s.energy[i] - 0.5).abs() < 1e-13 && (s.momentum[i] - 1.0).abs() < 1e-13);
    }
    // After the end ball 12 flies freely.
    let last = s.times.len() - 1;
    let v = run.final_velocities[11];
    assert!((positions[3][last] - positions[3][last - 1] - 0.5 * v).abs() < 1e-12);
}

/// A grid to the end of a run that stops by itself, sampled as the run goes, is the grid a
/// second run with the length known would sample, value for value; and it grows only within
/// the limit on samples.
#[test]
fn a_grid_to_the_end_is_sampled_in_one_run() {
    let config = ChainConfig {
        balls: 12,
        ..ChainConfig::default()
    };
    let observe = |times| Observe {
        series_balls: vec![1, 6, 12],
        series_times: times,
        positions: true,
        ..Observe::default()
    };
    let setup = config.setup();
    let quiet = &crate::progress::Quiet;
    let grid = simulate_setup(&setup, &observe(SeriesTimes::Every(0.25)), false, quiet).unwrap();
    let steps = (grid.final_time / 0.25).floor() as usize;
    let listed: Vec<f64> = (0..=steps).map(|k| k as f64 * 0.25).collect();
    let known = simulate_setup(&setup, &observe(SeriesTimes::At(listed)), false, quiet).unwrap();
    let (a, b) = (grid.series.unwrap(), known.series.unwrap());
    assert_eq!(a.times.len(), steps + 1);
    assert!(*a.times.last().unwrap() > grid.final_time - 0.25);
    assert_eq!(a.times, b.times);
    assert_eq!(a.velocities, b.velocities);
    assert_eq!(a.positions, b.positions);
    assert_eq!(a.forces_behind, b.forces_behind);
    assert_eq!(a.energy, b.energy);
    assert_eq!(grid.final_velocities, known.final_velocities);

    // With an end time the grid is counted before the run.
    let until = Setup {
        end_time: Some(100.0),
        ..setup.clone()
    };
    let fine = SeriesTimes::Every(100.0 / MAX_SAMPLES as f64);
    let err = simulate_setup(&until, &observe(fine), false, quiet).unwrap_err();
    assert!(
        matches!(err, Error::Chain(ChainError::TooManySamples { count, .. }) if count > MAX_SAMPLES),
        "{err}"
    );
    // Without one it is counted as it grows.
    let mut samples = run::Samples::default();
    for i in 0..4 {
        samples.make_room(i, 3, 12).unwrap();
    }
    assert_eq!(samples.energy.len(), 4);
    let err = samples.make_room(4, 3, 12).unwrap_err();
    assert!(matches!(
        err,
        Error::Chain(ChainError::TooManySamples {
            count: 15,
            limit: 12
        })
    ));
    for step in [0.0, -1.0, f64::NAN, f64::INFINITY] {
        let err = simulate_setup(&setup, &observe(SeriesTimes::Every(step)), false, quiet);
        assert!(matches!(
            err,
            Err(Error::Chain(ChainError::SeriesStep { .. }))
        ));
    }
}

/// Two balls, the second at rest, meeting at unit speed through `k [x]^n`.
fn two_balls(masses: [f64; 2], law: ContactLaw) -> ChainRun {
    let mut setup = Setup::struck(2, law, 1.0, DEFAULT_TOLERANCE);
    setup.masses = masses.to_vec();
    simulate_setup(&setup, &Observe::default(), false, &crate::progress::Quiet).unwrap()
}

#[test]
fn two_ball_collisions_are_hertz_collisions() {
    for n in [1.5, 2.0, 3.0, 1.2] {
        for (m1, m2, k) in [(1.0, 1.0, 1.0), (1.0, 3.0, 2.0), (4.0, 1.0, 0.5)] {
            let law = ContactLaw {
                stiffness: k,
                exponent: n,
            };
            let run = two_balls([m1, m2], law);
            // Elastic: velocities as for any elastic collision, exchanged for equal masses.
            let (v1, v2) = ((m1 - m2) / (m1 + m2), 2.0 * m1 / (m1 + m2));
            let v = &run.final_velocities;
            assert!(
                (v[0] - v1).abs() < 1e-12 && (v[1] - v2).abs() < 1e-12,
                "{v:?}"
            );
            // The contact lasts T = (2 x_max / w) sqrt(pi) G(1 + 1/(n+1)) / G(1/2 + 1/(n+1)),
            // x_max = ((n+1) mu w^2 / (2k))^(1/(n+1)), mu the reduced mass (see the
            // derivation in the module documentation of `setup`).
            let mu = m1 * m2 / (m1 + m2);
            let p = 1.0 / (n + 1.0);
            let x_max = ((n + 1.0) * mu / (2.0 * k)).powf(p);
            let duration =
                2.0 * x_max * std::f64::consts::PI.sqrt() * gamma(1.0 + p) / gamma(0.5 + p);
            assert!(
                (run.final_time / duration - 1.0).abs() < 1e-12,
                "n = {n}, masses {m1}, {m2}: {} vs {duration}",
                run.final_time
            );
        }
    }
}

#[test]
fn a_wall_is_a_mirror() {
    // A wall of stiffness 2^n k is the midpoint of a chain twice as long struck at both
    // ends in mirror image: by symmetry the middle contact's compression is twice the
    // wall's, and its force 2^n times.
    let balls = 30;
    let end = 60.0;
    let mut wall = Setup::struck(balls, ContactLaw::HERTZ, 1.0, DEFAULT_TOLERANCE);
    wall.right = End::Wall(ContactLaw {
        stiffness: 2f64.powf(1.5),
        exponent: 1.5,
    });
    wall.left = End::Free;
    wall.end_time = Some(end);
    let mut mirror = Setup::struck(2 * balls, ContactLaw::HERTZ, 1.0, DEFAULT_TOLERANCE);
    mirror.start = Start::Strikers(vec![
        Striker {
            ball: 1,
            velocity: 1.0,
        },
        Striker {
            ball: 2 * balls,
            velocity: -1.0,
        },
    ]);
    mirror.end_time = Some(end);
    let quiet = &crate::progress::Quiet;
    let a = simulate_setup(&wall, &Observe::default(), false, quiet).unwrap();
    let b = simulate_setup(&mirror, &Observe::default(), false, quiet).unwrap();
    for j in 0..balls {
        let (x, y, z) = (
            a.final_velocities[j],
            b.final_velocities[j],
            b.final_velocities[2 * balls - 1 - j],
        );
        assert!(
            (x - y).abs() < 1e-11 && (y + z).abs() < 1e-11,
            "ball {}: {x} {y} {z}",
            j + 1
        );
    }
    // The wall turned the wave round: it carries the momentum back, and energy held.
    let momentum: f64 = a.final_velocities.iter().sum();
    assert!(momentum < -0.9, "{momentum}");
    assert!(a.energy_error.abs() < 1e-12 && b.energy_error.abs() < 1e-12);
    assert!(b.momentum_error.abs() < 1e-13, "{:e}", b.momentum_error);
}

/// Between walls the balls never stop colliding, at about 100 steps a unit of time: a run
/// to an end time gets a step budget for its duration (it once failed at t = 2512 for 20
/// balls, asked for 5000, on a budget meant only for the wave's crossing).
#[test]
fn a_long_run_between_walls_reaches_its_end_time() {
    let balls = 10;
    let mut s = Setup::struck(balls, ContactLaw::HERTZ, 1.0, DEFAULT_TOLERANCE);
    s.left = End::Wall(ContactLaw::HERTZ);
    s.right = End::Wall(ContactLaw::HERTZ);
    s.end_time = Some(3000.0);
    let run = simulate_setup(&s, &Observe::default(), false, &crate::progress::Quiet).unwrap();
    assert_eq!(run.final_time, 3000.0);
    let attempts = run.stats.steps + run.stats.rejected;
    assert!(attempts > 100_000 + 10_000 * balls, "{attempts}");
    // Thousands of collisions later energy still holds (the error grows with the time).
    assert!(run.energy_error.abs() < 1e-9, "{:e}", run.energy_error);
}

/// At an interface of two contact laws a released contact closes again at its level; it
/// was once released again at once (its force a rounding below the level) and its balls
/// passed through each other: by t = 180 the chain had gained 3% of its energy, unseen by
/// the running count.
#[test]
fn a_contact_closing_at_its_release_level_stays_closed() {
    let soft = ContactLaw::HERTZ;
    let stiff = ContactLaw {
        stiffness: 2.0,
        exponent: 2.5,
    };
    let mut s = Setup::struck(100, soft, 1.0, DEFAULT_TOLERANCE);
    for c in &mut s.contacts[49..] {
        *c = stiff;
    }
    s.end_time = Some(180.0);
    let run = simulate_setup(&s, &Observe::default(), false, &crate::progress::Quiet).unwrap();
    let stats = run.stats;
    assert!(
        stats.unresolved_releases > 0 && stats.contact_closings > 0,
        "{stats:?}"
    );
    assert!(run.energy_error.abs() < 1e-12, "{:e}", run.energy_error);
}

#[test]
fn a_delay_without_a_settled_wave_is_not_steady() {
    let quiet = &crate::progress::Quiet;
    // Still forming: the gaps approach their limit by a factor of about 0.56 per ball.
    let short = Setup::struck(10, ContactLaw::HERTZ, 1.0, DEFAULT_TOLERANCE);
    // No single wave: balls bouncing between walls, each peaking when it happens to.
    let mut walled = Setup::struck(20, ContactLaw::HERTZ, 1.0, DEFAULT_TOLERANCE);
    walled.left = End::Wall(ContactLaw::HERTZ);
    walled.right = End::Wall(ContactLaw::HERTZ);
    walled.end_time = Some(300.0);
    for s in [short, walled] {
        let run = simulate_setup(&s, &Observe::default(), false, quiet).unwrap();
        let delay = run.delay.expect("the middle balls peaked");
        assert!(
            !delay.steady && delay.spread > 1e-3 * delay.mean,
            "{delay:?}"
        );
    }
}

#[test]
fn a_contact_turning_back_within_a_step_is_seen() {
    // Between walls at a loose tolerance, contacts open and close again within one step.
    // The roots were located on the side the contact came from, so that its crossing back
    // made no sign change: balls passed through each other (7 balls, n = 2: the energy grew
    // 7.3 times; 29 balls: 1 340 times).
    for balls in [7, 29] {
        let law = ContactLaw {
            stiffness: 1.0,
            exponent: 2.0,
        };
        let mut s = Setup::struck(balls, law, 1.0, 1e-10);
        s.left = End::Wall(law);
        s.right = End::Wall(law);
        s.end_time = Some(600.0);
        let run = simulate_setup(&s, &Observe::default(), false, &crate::progress::Quiet).unwrap();
        assert!(run.stats.contact_closings > 500, "{:?}", run.stats);
        assert!(run.energy_error.abs() < 1e-7, "{:e}", run.energy_error);
    }
}

#[test]
fn every_configuration_conserves() {
    let quiet = &crate::progress::Quiet;
    let mut dimer = Setup::struck(40, ContactLaw::HERTZ, 1.0, DEFAULT_TOLERANCE);
    for (j, m) in dimer.masses.iter_mut().enumerate() {
        *m = if j % 2 == 0 { 1.0 } else { 0.4 };
    }
    dimer.masses[0] = 3.0;
    let mut mixed = Setup::struck(40, ContactLaw::HERTZ, 2.0, DEFAULT_TOLERANCE);
    for (c, law) in mixed.contacts.iter_mut().enumerate() {
        *law = ContactLaw {
            stiffness: 1.0 + 0.1 * (c % 3) as f64,
            exponent: if c < 20 { 1.5 } else { 2.5 },
        };
    }
    let mut several = Setup::struck(40, ContactLaw::HERTZ, 1.0, DEFAULT_TOLERANCE);
    several.start = Start::Velocities(
        (0..40)
            .map(|j| if j % 13 == 0 { 0.7 } else { 0.0 })
            .collect(),
    );
    for setup in [dimer, mixed, several] {
        let run = simulate_setup(&setup, &Observe::default(), false, quiet).unwrap();
        assert!(run.energy_error.abs() < 1e-12, "{:e}", run.energy_error);
        assert!(run.momentum_error.abs() < 1e-13, "{:e}", run.momentum_error);
    }
}

fn launched(balls: usize) -> (ChainRun, f64, f64) {
    let mut setup = Setup::struck(balls, ContactLaw::HERTZ, 1.0, DEFAULT_TOLERANCE);
    setup.start = Start::Wave {
        crest: 20,
        peak: 1.0,
    };
    let run = simulate_setup(&setup, &Observe::default(), false, &crate::progress::Quiet).unwrap();
    let exact = wave::solve(1.5).unwrap();
    let b = exact.with_peak_velocity(1.0).unwrap().delay();
    (run, b, 1.0)
}

#[test]
fn the_launched_wave_travels_unchanged() {
    let (run, b, peak) = launched(120);
    let delay = run.delay.unwrap();
    assert!((delay.mean / b - 1.0).abs() < 1e-9, "{} vs {b}", delay.mean);
    let v = run.peak_velocities[100].unwrap();
    assert!((v / peak - 1.0).abs() < 1e-9, "{v}");
    assert!(run.energy_error.abs() < 1e-12, "{:e}", run.energy_error);
    // The run's own account: crest due at ball 110, ninety balls after the launch.
    let l = run.launched.unwrap();
    assert_eq!((l.delay, l.peak), (b, peak));
    assert!((l.time - 90.0 * b).abs() < 1e-12 && (l.crest_at - 110.0).abs() < 1e-12);
    assert!(l.shape_change < 1e-11, "{l:?}");
    assert_eq!(l.delay_change, Some(delay.mean / b - 1.0));
    assert!(l.peak_change.unwrap() < 1e-12, "{l:?}");
}

/// The shape change is the chain against the exact wave moved on to the same time: the
/// velocities a snapshot integrates to that time give the run's figure, and the wave moved
/// on by a tenth of a delay too far is a tenth of a delay's change of shape away.
#[test]
fn the_shape_change_is_measured_against_the_wave_moved_on() {
    let (run, b, _) = launched(60);
    let l = run.launched.unwrap();
    // Balls 1 to 19 never peak (the crest starts at ball 20): the delay is fitted to those
    // that do.
    let delay = run.delay.unwrap();
    assert!(delay.first_ball >= 21 && delay.steady, "{delay:?}");
    assert!(l.delay_change.unwrap().abs() < 1e-12, "{l:?}");
    let mut setup = Setup::struck(60, ContactLaw::HERTZ, 1.0, DEFAULT_TOLERANCE);
    setup.start = Start::Wave {
        crest: 20,
        peak: 1.0,
    };
    let observe = Observe {
        snapshot_times: vec![l.time],
        ..Observe::default()
    };
    let quiet = &crate::progress::Quiet;
    let with_snapshot = simulate_setup(&setup, &observe, false, quiet).unwrap();
    let velocities = &with_snapshot.snapshots[0].velocities;
    let launch = wave_start::Launch::new(&setup, 20, 1.0).unwrap();
    let again = launch.compare(l.time, velocities, run.delay, &run.peak_velocities);
    assert_eq!(again.unwrap(), l);
    let late = launch.compare(
        l.time + 0.1 * b,
        velocities,
        run.delay,
        &run.peak_velocities,
    );
    let late = late.unwrap().shape_change;
    assert!(late > 0.05 && late < 0.5, "{late}");
    assert!(l.shape_change < 1e-12, "{l:?}");
    assert!(l.unchanged);
    // A wave far wider than the chain is cut off at its ends, and says so.
    let mut wide = setup.clone();
    wide.contacts = vec![
        ContactLaw {
            stiffness: 1.0,
            exponent: 1.0001,
        };
        59
    ];
    let cut = simulate_setup(&wide, &Observe::default(), false, quiet).unwrap();
    let cut = cut.launched.unwrap();
    assert!(cut.shape_change > 0.1 && !cut.unchanged, "{cut:?}");
    // A struck chain launches nothing.
    assert!(paper_run().launched.is_none());
}

/// `cargo test --release --lib numeric::chain::tests::long -- --ignored` (a few seconds).
#[test]
#[ignore]
fn long_chains_and_a_long_launched_wave() {
    let (run, b, peak) = launched(1100);
    let delay = run.delay.unwrap();
    assert!((delay.mean / b - 1.0).abs() < 1e-9, "{} vs {b}", delay.mean);
    let v = run.peak_velocities[1020].unwrap();
    assert!((v / peak - 1.0).abs() < 1e-9, "{v}");
    let shape = run.launched.unwrap().shape_change;
    assert!(shape < 1e-9, "{shape:e} after 1070 balls");
    let config = ChainConfig {
        balls: 10_000,
        tolerance: tolerance_for(10_000),
        ..ChainConfig::default()
    };
    let long = simulate(&config, &Observe::default()).unwrap();
    assert!(long.energy_error.abs() < 1e-12, "{:e}", long.energy_error);
    let (a, b) = (long.delay.unwrap().mean, paper_run().delay.unwrap().mean);
    assert!((a / b - 1.0).abs() < 1e-12, "delays {a} and {b}");
    assert!(long.stats.widest < 30, "{:?}", long.stats);
    // Behind the wave the balls meet at rounding-level speeds (up to 5 units at 30 000
    // balls); with the tolerance as the resolution two of those meetings were integrated.
    let config = ChainConfig {
        balls: 30_000,
        tolerance: tolerance_for(30_000),
        ..ChainConfig::default()
    };
    let longer = simulate(&config, &Observe::default()).unwrap();
    assert_eq!(longer.stats.contact_closings, 0, "{:?}", longer.stats);
    assert!(longer.stats.instantaneous_collisions > 100_000);
    assert!(
        longer.energy_error.abs() < 3e-12,
        "{:e}",
        longer.energy_error
    );
}

fn bad(result: Result<impl std::fmt::Debug>) -> String {
    match result {
        Err(e) if e.kind() == Kind::BadInput => {
            let message = e.to_string();
            assert!(
                !message.is_empty() && !message.contains('\n'),
                "{message:?}"
            );
            message
        }
        other => panic!("expected bad input, got {other:?}"),
    }
}

#[test]
fn bad_input_is_rejected_with_a_reason() {
    let good = ChainConfig::default();
    let none = Observe::default();
    let configs = [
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
            exponent: f64::NAN,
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
            striker_velocity: 1e-200,
            ..good
        },
        ChainConfig {
            tolerance: 0.0,
            ..good
        },
        ChainConfig {
            tolerance: 1e-20,
            ..good
        },
        ChainConfig {
            tolerance: 1.0,
            ..good
        },
    ];
    for config in configs {
        bad(simulate(&config, &none));
        bad(unit_delay_profile(&config, 2, &[0.0]));
    }
    let tiny = bad(simulate(
        &ChainConfig {
            striker_velocity: 1e-200,
            ..good
        },
        &none,
    ));
    assert!(!tiny.contains("atol") && tiny.contains("e-"), "{tiny}");
    let quiet = &crate::progress::Quiet;
    let base = Setup::struck(10, ContactLaw::HERTZ, 1.0, DEFAULT_TOLERANCE);
    let mut cases = Vec::new();
    let mut s = base.clone();
    s.masses[3] = -1.0;
    cases.push((s, "ball 4"));
    let mut s = base.clone();
    s.contacts.pop();
    cases.push((s, "contacts"));
    let mut s = base.clone();
    s.contacts[4].exponent = 0.9;
    cases.push((s, "contact 5"));
    let mut s = base.clone();
    s.masses[2] = 2.0;
    s.start = Start::Wave {
        crest: 5,
        peak: 1.0,
    };
    cases.push((s, "uniform"));
    let mut s = base.clone();
    s.right = End::Wall(ContactLaw::HERTZ);
    s.left = End::Wall(ContactLaw::HERTZ);
    cases.push((s, "end time"));
    let mut s = base.clone();
    s.start = Start::Velocities(vec![1.0; 9]);
    cases.push((s, "9 initial velocities"));
    // Between walls, an end time beyond MAX_DURATION units of x/v (1.093 here) without
    // force, and beyond HARD_MAX_DURATION with it, is refused before the run.
    let mut walled = base.clone();
    walled.right = End::Wall(ContactLaw::HERTZ);
    walled.left = End::Wall(ContactLaw::HERTZ);
    walled.end_time = Some(1.1 * MAX_DURATION * 1.093);
    cases.push((walled.clone(), "without --force"));
    let mut s = walled.clone();
    s.end_time = Some(1e300);
    cases.push((s, "even with --force"));
    for (setup, what) in cases {
        let message = bad(simulate_setup(&setup, &none, false, quiet));
        assert!(message.contains(what), "{message} (expected {what})");
    }
    // Past the end time the balls between walls are still colliding: nothing is observed.
    walled.end_time = Some(100.0);
    let late = Observe {
        snapshot_times: vec![200.0],
        ..none.clone()
    };
    let message = bad(simulate_setup(&walled, &late, false, quiet));
    assert!(message.contains("after the end time 100"), "{message}");
    walled.end_time = Some(1.1 * HARD_MAX_DURATION * 1.093);
    let message = bad(simulate_setup(&walled, &none, true, quiet));
    assert!(message.contains("even with --force"), "{message}");
    bad(simulate(
        &good,
        &Observe {
            snapshot_times: vec![-1.0],
            ..none.clone()
        },
    ));
    bad(simulate(
        &good,
        &Observe {
            series_balls: vec![101],
            ..none.clone()
        },
    ));
    bad(unit_delay_profile(&good, 1, &[0.0]));
    bad(unit_delay_profile(
        &ChainConfig { balls: 12, ..good },
        6,
        &[-1e6],
    ));
    assert!(matches!(
        simulate(&ChainConfig { balls: 1, ..good }, &none),
        Err(Error::Chain(_))
    ));
}

/// Every example chain file in the repository reads and validates, and a bad file is refused
/// with one line that says where.
#[test]
fn chain_files_read_and_bad_ones_say_where() {
    let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("examples/chains");
    let mut examples = 0;
    for entry in std::fs::read_dir(&dir).unwrap() {
        let path = entry.unwrap().path();
        let name = path.display().to_string();
        if !(name.ends_with(".toml") || name.ends_with(".json")) {
            continue;
        }
        let setup = file::parse(&std::fs::read_to_string(&path).unwrap(), &name, false)
            .unwrap_or_else(|e| panic!("{name}: {e}"));
        setup
            .validate(false)
            .unwrap_or_else(|e| panic!("{name}: {e}"));
        examples += 1;
    }
    assert!(examples >= 7, "{examples} examples");
    for (text, path, says) in [
        (
            "balls = 3\nfoo = 1\n",
            "c.toml",
            "c.toml: line 2: unknown field `foo`",
        ),
        ("balls = 3x\n", "c.toml", "line 1"),
        (
            "{\"balls\": 3, \"foo\": 1}",
            "c.json",
            "unknown field `foo`",
        ),
        (
            "balls = 3\nmasses = [1, 2]\n",
            "c.toml",
            "masses gives 2 balls but balls gives 3",
        ),
        ("masses = [1, -2]\n", "c.toml", "ball 2"),
        ("exponent = 1.0\n", "c.toml", "exponent"),
    ] {
        let message = match file::parse(text, path, false).and_then(|s| s.validate(false)) {
            Err(e) => e.to_string(),
            Ok(()) => panic!("{text:?} was accepted"),
        };
        assert!(
            message.contains(says) && !message.contains('\n'),
            "{text:?}: {message}"
        );
    }
}
