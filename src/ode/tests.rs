//! The tableau's order conditions, the measured orders of the step and of the dense output,
//! step-size control, failures, and events.

use super::tableau::{A, A_EXTRA, B, B3, C, C_EXTRA, E5, STAGES};
use super::*;
use crate::error::Error;

/// The coefficients are quoted to 30 digits; sums of a dozen terms up to ~50 in size carry a
/// few ulps of rounding.
const EXACT: f64 = 2e-14;

fn a(i: usize, j: usize) -> f64 {
    A[i].get(j).copied().unwrap_or(0.0)
}

/// `sum_i w_i phi_i` for a weight vector and per-stage values.
fn weigh(w: &[f64; STAGES], phi: impl Fn(usize) -> f64) -> f64 {
    (0..STAGES).map(|i| w[i] * phi(i)).sum()
}

/// `sum_j a_ij phi_j`.
fn apply_a(i: usize, phi: &impl Fn(usize) -> f64) -> f64 {
    (0..i).map(|j| a(i, j) * phi(j)).sum()
}

#[test]
fn nodes_are_row_sums() {
    for (i, row) in A.iter().enumerate() {
        let sum: f64 = row.iter().sum();
        assert!((sum - C[i]).abs() < EXACT, "row {i}: {sum} vs {}", C[i]);
    }
    for (e, row) in A_EXTRA.iter().enumerate() {
        let sum: f64 = row.iter().sum();
        assert!((sum - C_EXTRA[e]).abs() < EXACT, "extra row {e}: {sum}");
    }
}

#[test]
fn weights_integrate_polynomials_to_degree_seven() {
    for k in 0..8 {
        let q = weigh(&B, |i| C[i].powi(k));
        let exact = 1.0 / (k as f64 + 1.0);
        assert!((q - exact).abs() < EXACT, "sum b c^{k} = {q}, want {exact}");
    }
    // Degree 8 is beyond an 8th-order quadrature: the condition must fail, or the test
    // above would prove nothing about the data.
    assert!((weigh(&B, |i| C[i].powi(8)) - 1.0 / 9.0).abs() > 1e-6);
}

#[test]
fn tree_conditions_up_to_order_eight() {
    // sum_i b_i c_i^p (sum_j a_ij c_j^q) = 1 / ((q+1)(p+q+2)) for trees of order p+q+2 <= 8.
    for q in 0..7 {
        for p in 0..(7 - q) {
            let lhs = weigh(&B, |i| C[i].powi(p) * apply_a(i, &|j| C[j].powi(q)));
            let exact = 1.0 / ((q + 1) * (p + q + 2)) as f64;
            assert!(
                (lhs - exact).abs() < EXACT,
                "p = {p}, q = {q}: {lhs} vs {exact}"
            );
        }
    }
    // The tall trees sum_i b_i a_ij a_jk c_k^q = 1/((q+1)(q+2)(q+3)), and two trees of
    // orders 5 with nested sums.
    for q in 0..5 {
        let inner = |j: usize| apply_a(j, &|k| C[k].powi(q));
        let lhs = weigh(&B, |i| apply_a(i, &inner));
        let q = q as f64;
        let exact = 1.0 / ((q + 1.0) * (q + 2.0) * (q + 3.0));
        assert!(
            (lhs - exact).abs() < EXACT,
            "tall tree q = {q}: {lhs} vs {exact}"
        );
    }
    let lhs = weigh(&B, |i| apply_a(i, &|j| C[j] * apply_a(j, &|k| C[k])));
    assert!((lhs - 1.0 / 40.0).abs() < EXACT, "b a (c a c) = {lhs}");
    let lhs = weigh(&B, |i| {
        apply_a(i, &|j| apply_a(j, &|k| apply_a(k, &|l| C[l])))
    });
    assert!((lhs - 1.0 / 120.0).abs() < EXACT, "b a a a c = {lhs}");
}

#[test]
fn embedded_solutions_have_orders_five_and_three() {
    let mut b5 = [0.0; STAGES];
    for i in 0..STAGES {
        b5[i] = B[i] - E5[i];
    }
    for k in 0..5 {
        let exact = 1.0 / (k as f64 + 1.0);
        assert!(
            (weigh(&b5, |i| C[i].powi(k)) - exact).abs() < EXACT,
            "5th order, c^{k}"
        );
    }
    assert!((weigh(&b5, |i| apply_a(i, &|j| C[j])) - 1.0 / 6.0).abs() < EXACT);
    assert!((weigh(&b5, |i| apply_a(i, &|j| C[j].powi(3))) - 1.0 / 20.0).abs() < EXACT);
    for k in 0..3 {
        let exact = 1.0 / (k as f64 + 1.0);
        assert!(
            (weigh(&B3, |i| C[i].powi(k)) - exact).abs() < EXACT,
            "3rd order, c^{k}"
        );
    }
}

/// `y1' = y1 cos t`, `y2' = -2 t y2^2`: `y = (exp(sin t), 1/(1+t^2))`. Non-autonomous and
/// nonlinear, so that every node and weight takes part.
fn smooth(t: f64, y: &[f64], dy: &mut [f64]) {
    dy[0] = y[0] * t.cos();
    dy[1] = -2.0 * t * y[1] * y[1];
}

fn smooth_exact(t: f64) -> [f64; 2] {
    [t.sin().exp(), 1.0 / (1.0 + t * t)]
}

/// Options that accept every step: with a huge tolerance the controller always wants to
/// grow, so `max_step` fixes the step.
fn fixed(h: f64) -> Options {
    Options {
        rtol: 1e300,
        atol: 1e300,
        initial_step: Some(h),
        max_step: h,
        max_steps: 1_000_000,
    }
}

const T_END: f64 = 6.0;

/// Max error at `T_END` with `n` equal steps, and the max error of the dense output at the
/// midpoints of all steps.
fn fixed_step_errors(n: usize) -> (f64, f64) {
    let h = T_END / n as f64;
    let mut sys = smooth;
    let mut solver = Dop853::new(&mut sys, 0.0, &smooth_exact(0.0), fixed(h)).unwrap();
    let mut dense_error: f64 = 0.0;
    let mut steps = 0;
    loop {
        let done = solver.advance(&mut sys, T_END).unwrap() == Advance::Reached;
        steps += 1;
        let dense = solver.dense(&mut sys);
        let mid = 0.5 * (dense.start() + dense.end());
        for (i, exact) in smooth_exact(mid).iter().enumerate() {
            dense_error = dense_error.max((dense.component(i, mid) - exact).abs());
        }
        if done {
            break;
        }
    }
    assert_eq!(steps, n);
    let exact = smooth_exact(T_END);
    let end_error = (0..2)
        .map(|i| (solver.state()[i] - exact[i]).abs())
        .fold(0.0, f64::max);
    (end_error, dense_error)
}

#[test]
fn measured_order_is_eight() {
    let errors: Vec<(f64, f64)> = [12, 24, 48].iter().map(|&n| fixed_step_errors(n)).collect();
    for pair in errors.windows(2) {
        let slope = (pair[0].0 / pair[1].0).log2();
        assert!(
            (7.5..9.0).contains(&slope),
            "step order {slope} from {pair:?}"
        );
        // The interpolant has order 7 locally (error h^8 per step), so it converges like the
        // step itself, no slower than order 7.
        let slope = (pair[0].1 / pair[1].1).log2();
        assert!(slope > 6.8, "dense order {slope} from {pair:?}");
    }
    assert!(errors[2].0 < 1e-10 && errors[2].1 < 1e-10, "{errors:?}");
}

#[test]
fn dense_output_matches_the_step_ends() {
    let mut sys = smooth;
    let mut solver = Dop853::new(&mut sys, 0.0, &smooth_exact(0.0), fixed(0.5)).unwrap();
    let start = solver.state().to_vec();
    solver.advance(&mut sys, T_END).unwrap();
    let end = solver.state().to_vec();
    let dense = solver.dense(&mut sys);
    assert_eq!((dense.start(), dense.end()), (0.0, 0.5));
    for i in 0..2 {
        assert_eq!(dense.component(i, 0.0), start[i]);
        assert!((dense.component(i, 0.5) - end[i]).abs() <= 2.0 * f64::EPSILON * end[i].abs());
    }
}

#[test]
fn adaptive_run_is_accurate_between_steps_too() {
    let mut sys = smooth;
    let options = Options {
        rtol: 1e-11,
        atol: 1e-11,
        ..Options::default()
    };
    let mut solver = Dop853::new(&mut sys, 0.0, &smooth_exact(0.0), options).unwrap();
    let error = |y: &dyn Fn(usize) -> f64, t: f64| {
        let exact = smooth_exact(t);
        (0..2).map(|i| (y(i) - exact[i]).abs()).fold(0.0, f64::max)
    };
    let (mut at_ends, mut between): (f64, f64) = (0.0, 0.0);
    loop {
        let done = solver.advance(&mut sys, 20.0).unwrap() == Advance::Reached;
        let state = solver.state().to_vec();
        at_ends = at_ends.max(error(&|i| state[i], solver.t()));
        let dense = solver.dense(&mut sys);
        for q in 1..8 {
            let t = dense.start() + (dense.end() - dense.start()) * q as f64 / 8.0;
            between = between.max(error(&|i| dense.component(i, t), t));
        }
        if done {
            break;
        }
    }
    assert_eq!(solver.t(), 20.0);
    let stats = solver.stats();
    // The global error is what the tolerance buys over 20 time units; the interpolant must
    // not add to it noticeably.
    assert!(at_ends < 2e-8, "error at step ends {at_ends}");
    assert!(
        between < 1.5 * at_ends + 1e-12,
        "dense error {between} vs {at_ends} at step ends"
    );
    assert!(stats.steps > 20 && stats.steps < 400, "{stats:?}");
}

/// A caller may ask to land a rounding past the current time (the chain does, at a closing
/// it predicted there); that used to fail as a step below the smallest one.
#[test]
fn a_landing_closer_than_the_smallest_step_is_taken() {
    let mut sys = smooth;
    let options = Options {
        rtol: 1e-12,
        atol: 1e-12,
        ..Options::default()
    };
    let mut solver = Dop853::new(&mut sys, 0.0, &smooth_exact(0.0), options).unwrap();
    while solver.advance(&mut sys, 5.0).unwrap() != Advance::Reached {}
    let before = solver.state().to_vec();
    let t_end = 5.0 + 8.0 * f64::EPSILON * 5.0;
    assert_eq!(solver.advance(&mut sys, t_end).unwrap(), Advance::Reached);
    assert_eq!(solver.t(), t_end);
    let exact = smooth_exact(t_end);
    for i in 0..2 {
        let error = (solver.state()[i] - exact[i]).abs();
        assert!(error < 1e-10, "component {i}: {error}");
        // The sliver's dense output joins its ends.
        let dense = solver.dense(&mut sys);
        assert_eq!(dense.component(i, 5.0), before[i]);
        assert_eq!(dense.component(i, t_end), solver.state()[i]);
    }
    // And the integration goes on from there.
    assert!(solver.advance(&mut sys, 6.0).is_ok());
}

#[test]
fn blow_up_is_a_numeric_error() {
    // y' = y^2, y(0) = 1 leaves every bound at t = 1.
    let mut sys = |_t: f64, y: &[f64], dy: &mut [f64]| dy[0] = y[0] * y[0];
    let mut solver = Dop853::new(&mut sys, 0.0, &[1.0], Options::default()).unwrap();
    let err = loop {
        match solver.advance(&mut sys, 2.0) {
            Ok(Advance::Reached) => panic!("integrated through a singularity"),
            Ok(_) => {}
            Err(e) => break e,
        }
    };
    let Error::Ode(OdeError::StepSizeTooSmall { t }) = err else {
        panic!("{err:?}")
    };
    assert!((t - 1.0).abs() < 1e-9, "{t}");
    // Rounding lets it creep up to the pole, not past it in any real sense.
    assert!(
        (solver.t() - 1.0).abs() < 1e-9 && solver.state()[0].is_finite(),
        "{}",
        solver.t()
    );
}

#[test]
fn step_limit_is_a_numeric_error() {
    let mut sys = smooth;
    let options = Options {
        max_steps: 5,
        ..Options::default()
    };
    let mut solver = Dop853::new(&mut sys, 0.0, &smooth_exact(0.0), options).unwrap();
    let err = loop {
        if let Err(e) = solver.advance(&mut sys, 100.0) {
            break e;
        }
    };
    assert!(
        matches!(
            &err,
            Error::Ode(OdeError::TooManySteps { max_steps: 5, .. })
        ),
        "{err:?}"
    );
}

#[test]
fn bad_arguments_are_rejected() {
    let mut sys = smooth;
    let y0 = smooth_exact(0.0);
    let bad = [
        Options {
            rtol: 0.0,
            ..Options::default()
        },
        Options {
            atol: f64::NAN,
            ..Options::default()
        },
        Options {
            initial_step: Some(-1.0),
            ..Options::default()
        },
        Options {
            max_step: 0.0,
            ..Options::default()
        },
        Options {
            max_steps: 0,
            ..Options::default()
        },
    ];
    for options in bad {
        assert!(
            matches!(Dop853::new(&mut sys, 0.0, &y0, options), Err(Error::Ode(_))),
            "{options:?}"
        );
    }
    assert!(matches!(
        Dop853::new(&mut sys, 0.0, &[], Options::default()),
        Err(Error::Ode(_))
    ));
    assert!(matches!(
        Dop853::new(&mut sys, f64::NAN, &y0, Options::default()),
        Err(Error::Ode(_))
    ));
    assert!(matches!(
        Dop853::new(&mut sys, 0.0, &[1.0, f64::INFINITY], Options::default()),
        Err(Error::Ode(_))
    ));
    let mut solver = Dop853::new(&mut sys, 1.0, &y0, Options::default()).unwrap();
    assert!(matches!(solver.advance(&mut sys, 0.5), Err(Error::Ode(_))));
    assert!(matches!(
        solver.advance(&mut sys, f64::NAN),
        Err(Error::Ode(_))
    ));
    let mut nan = |_t: f64, _y: &[f64], dy: &mut [f64]| dy[0] = f64::NAN;
    assert!(matches!(
        Dop853::new(&mut nan, 0.0, &[1.0], Options::default()),
        Err(Error::Ode(_))
    ));
}

/// `y = (cos t, -sin t)` with an event on `y0` watched in a chosen direction.
struct Oscillator {
    direction: Direction,
}

impl System for Oscillator {
    fn rhs(&mut self, _t: f64, y: &[f64], dy: &mut [f64]) {
        dy[0] = y[1];
        dy[1] = -y[0];
    }
    fn event_count(&self) -> usize {
        1
    }
    fn event_kind(&self, _k: usize) -> EventKind {
        EventKind {
            direction: self.direction,
            terminal: false,
        }
    }
    fn event_value<V: StateView + ?Sized>(&self, _k: usize, _t: f64, y: &V) -> f64 {
        y.component(0)
    }
}

fn oscillator_events(direction: Direction) -> Vec<f64> {
    let mut sys = Oscillator { direction };
    let options = Options {
        rtol: 1e-13,
        atol: 1e-13,
        ..Options::default()
    };
    let mut solver = Dop853::new(&mut sys, 0.0, &[1.0, 0.0], options).unwrap();
    let mut times = Vec::new();
    loop {
        let outcome = solver
            .advance(&mut sys, 4.0 * std::f64::consts::PI)
            .unwrap();
        times.extend(solver.events().iter().map(|hit| hit.t));
        if outcome == Advance::Reached {
            return times;
        }
    }
}

#[test]
fn events_are_located_in_their_direction() {
    let quarter = std::f64::consts::FRAC_PI_2;
    let check = |times: Vec<f64>, expected: &[f64]| {
        assert_eq!(times.len(), expected.len(), "{times:?}");
        for (t, e) in times.iter().zip(expected) {
            assert!((t - e).abs() < 1e-12, "{t} vs {e}");
        }
    };
    check(
        oscillator_events(Direction::Falling),
        &[quarter, 5.0 * quarter],
    );
    check(
        oscillator_events(Direction::Rising),
        &[3.0 * quarter, 7.0 * quarter],
    );
    check(
        oscillator_events(Direction::Either),
        &[quarter, 3.0 * quarter, 5.0 * quarter, 7.0 * quarter],
    );
}

/// `y' = rate`, with a terminal event when `y` crosses `level` in the given direction.
struct Ramp {
    rate: f64,
    level: f64,
    direction: Direction,
}

impl System for Ramp {
    fn rhs(&mut self, _t: f64, _y: &[f64], dy: &mut [f64]) {
        dy[0] = self.rate;
    }
    fn event_count(&self) -> usize {
        1
    }
    fn event_kind(&self, _k: usize) -> EventKind {
        EventKind {
            direction: self.direction,
            terminal: true,
        }
    }
    fn event_value<V: StateView + ?Sized>(&self, _k: usize, _t: f64, y: &V) -> f64 {
        y.component(0) - self.level
    }
}

#[test]
fn terminal_events_restart_with_a_new_right_hand_side() {
    let mut sys = Ramp {
        rate: 1.0,
        level: 1.0,
        direction: Direction::Rising,
    };
    let mut solver = Dop853::new(&mut sys, 0.0, &[0.0], Options::default()).unwrap();
    while solver.advance(&mut sys, 10.0).unwrap() != Advance::Stopped {}
    assert!((solver.t() - 1.0).abs() < 1e-15, "{}", solver.t());
    assert!((solver.state()[0] - 1.0).abs() < 1e-15);
    // The step was cut at the event: its dense output ends there.
    assert_eq!(solver.dense(&mut sys).end(), solver.t());
    // Turn round; the same function, now watched falling at a new level.
    sys.rate = -2.0;
    sys.level = -1.0;
    sys.direction = Direction::Falling;
    solver.system_changed(&mut sys).unwrap();
    while solver.advance(&mut sys, 10.0).unwrap() != Advance::Stopped {}
    assert!((solver.t() - 2.0).abs() < 1e-14, "{}", solver.t());
    assert_eq!(solver.events().len(), 1);
    // Carry on through without the change: the function just fired and must not fire again.
    assert_eq!(solver.advance(&mut sys, 2.5).unwrap(), Advance::Reached);
    assert!((solver.state()[0] + 2.0).abs() < 1e-14);
}

#[test]
fn a_function_starting_at_zero_does_not_fire() {
    let mut sys = Ramp {
        rate: -1.0,
        level: 0.0,
        direction: Direction::Either,
    };
    let mut solver = Dop853::new(&mut sys, 0.0, &[0.0], Options::default()).unwrap();
    loop {
        let outcome = solver.advance(&mut sys, 1.0).unwrap();
        assert!(solver.events().is_empty());
        if outcome == Advance::Reached {
            break;
        }
    }
}

#[test]
fn a_step_taken_back_and_a_state_replaced() {
    let mut osc = |_t: f64, y: &[f64], dy: &mut [f64]| {
        dy[0] = y[1];
        dy[1] = -y[0];
    };
    let options = Options {
        rtol: 1e-12,
        atol: 1e-12,
        ..Options::default()
    };
    let mut solver = Dop853::new(&mut osc, 0.0, &[1.0, 0.0], options).unwrap();
    solver.advance(&mut osc, 10.0).unwrap();
    let (t1, y1) = (solver.t(), solver.state().to_vec());
    solver.advance(&mut osc, 10.0).unwrap();
    solver.retreat().unwrap();
    assert_eq!((solver.t(), solver.state()), (t1, &y1[..]));
    assert!(solver.retreat().is_err(), "only one step can be taken back");
    // Swap in a larger system at the current time: y'' = -y and z' = 1.
    let mut bigger = |_t: f64, y: &[f64], dy: &mut [f64]| {
        dy[0] = y[1];
        dy[1] = -y[0];
        dy[2] = 1.0;
    };
    solver
        .replace_state(&mut bigger, &[y1[0], y1[1], 0.0])
        .unwrap();
    while solver.advance(&mut bigger, 3.0).unwrap() != Advance::Reached {}
    let y = solver.state();
    assert!(
        (y[0] - 3f64.cos()).abs() < 1e-10 && (y[2] - (3.0 - t1)).abs() < 1e-13,
        "{y:?}"
    );
}

/// `y' = (t - t0)^1.5` from `t0` on, and nothing before: the right-hand side of a Hertz
/// contact that closes at `t0`.
struct Closing {
    at: Option<f64>,
}

impl System for Closing {
    fn rhs(&mut self, t: f64, _y: &[f64], dy: &mut [f64]) {
        dy[0] = self.at.map_or(0.0, |t0| (t - t0).max(0.0).powf(1.5));
    }
}

#[test]
fn a_step_from_a_closing_measures_its_order() {
    let mut sys = Closing { at: None };
    let mut solver = Dop853::new(&mut sys, 0.0, &[0.0], Options::default()).unwrap();
    while solver.advance(&mut sys, 1.0).unwrap() != Advance::Reached {}
    sys.at = Some(1.0);
    solver.system_changed(&mut sys).unwrap();
    let before = solver.stats().rejected;
    solver.advance(&mut sys, 3.0).unwrap();
    // The step kept from the quiet part is far too long for an error of order h^2.5: two
    // rejections measure that order and the third try is taken (shrinking by the 8th root,
    // at most 3 times per try, took nine).
    let rejected = solver.stats().rejected - before;
    assert!(rejected <= 3, "{rejected} rejections");
    while solver.advance(&mut sys, 3.0).unwrap() != Advance::Reached {}
    let exact = 2f64.powf(2.5) / 2.5;
    assert!(
        (solver.state()[0] / exact - 1.0).abs() < 1e-9,
        "{}",
        solver.state()[0]
    );
}
