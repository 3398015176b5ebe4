//! Figs. 1–5: the simulated chain of Sec. III and the tail of Sec. IV.

use super::FigureError;
use crate::analysis::tail::{C2, Tail, tail};
use crate::error::Result;
use crate::numeric::chain::{ChainConfig, ChainRun, Observe, SeriesTimes, Snapshot, simulate};
use crate::numeric::linspace;
use crate::plot::{Annotation, Axis, Chart, Color, Curve, Legend, Marker};
use crate::text::sig;

/// The balls whose velocities Fig. 1 shows, as in the paper.
pub const FIG1_BALLS: [usize; 9] = [1, 2, 3, 50, 51, 52, 98, 99, 100];
/// Fig. 1 is sampled every this much time.
const FIG1_STEP: f64 = 0.05;
/// Fig. 1's time axis ends here (the last ball leaves at about 119.2).
const FIG1_END: f64 = 120.0;
/// The ball whose profile Fig. 5 shows, as in the paper.
pub const TAIL_BALL: usize = 50;
/// Fig. 5 reaches this far ahead of the crest (unit delay); beyond about 11.2 the simulated
/// velocity is below `1e-300` and `tail` leaves it out.
pub const TAIL_DEPTH: f64 = 12.0;

/// The chain of the paper and what Figs. 1–4 need from it.
pub struct ChainData {
    pub config: ChainConfig,
    /// The run with Fig. 1's series recorded (reading the dense output does not change the
    /// integration, so its final velocities are those of a bare run).
    pub run: ChainRun,
    /// All velocities when `snapshot_ball` is at its velocity maximum (Figs. 2 and 3).
    pub snapshot: Snapshot,
    pub snapshot_ball: usize,
}

/// Two runs of the paper's chain: one for the series, final velocities and peak times, and
/// one that stops exactly when ball `3N/4` peaks, for the snapshot.
pub fn simulate_chain() -> Result<ChainData> {
    let config = ChainConfig::default();
    let steps = (FIG1_END / FIG1_STEP).round() as usize;
    let observe = Observe {
        snapshot_times: Vec::new(),
        series_balls: FIG1_BALLS.to_vec(),
        series_times: SeriesTimes::At(linspace(0.0, FIG1_END, steps + 1)),
        ..Observe::default()
    };
    let run = simulate(&config, &observe)?;
    let snapshot_ball = 3 * config.balls / 4;
    let time = run.peak_times[snapshot_ball - 1].ok_or(FigureError::NoPeak {
        ball: snapshot_ball,
    })?;
    let second = simulate(
        &config,
        &Observe {
            snapshot_times: vec![time],
            ..Observe::default()
        },
    )?;
    let snapshot = second
        .snapshots
        .into_iter()
        .next()
        .ok_or(FigureError::Missing {
            what: "snapshot of the chain",
        })?;
    Ok(ChainData {
        config,
        run,
        snapshot,
        snapshot_ball,
    })
}

/// The tail of Fig. 5: the exact wave and ball 50 of the paper's chain.
pub fn compute_tail() -> Result<Tail> {
    tail(1.5, Some((ChainConfig::default(), TAIL_BALL, TAIL_DEPTH)))
}

fn chain_caption(config: &ChainConfig) -> String {
    format!(
        "Simulated chain, Eqs. (3)–(4): N = {} balls, n = {}, ball 1 struck at velocity {}, all \
         others at rest, touching and unstressed; DOP853 with tolerance {:e}.",
        config.balls,
        crate::text::fraction(config.exponent),
        config.striker_velocity,
        config.tolerance
    )
}

/// Colour by position within each group of three balls, so that each group reads the same.
fn group_color(i: usize) -> Color {
    [Color::Blue, Color::Vermillion, Color::Green][i % 3]
}

pub fn fig1(d: &ChainData) -> Result<Chart> {
    let series = d.run.series.as_ref().ok_or(FigureError::Missing {
        what: "velocity series of the chain",
    })?;
    let mut chart = Chart::new(
        "Velocities of balls as functions of time",
        Axis::linear("time t (nondimensional)"),
        Axis::linear("velocity v_i (nondimensional)").range(-0.1, 1.05),
    )
    .legend(Legend::Hidden);
    for (i, (&ball, v)) in series.balls.iter().zip(&series.velocities).enumerate() {
        let points = series
            .times
            .iter()
            .copied()
            .zip(v.iter().copied())
            .collect();
        chart = chart.series(Curve::line(format!("ball {ball}"), points, group_color(i)));
    }
    // Each group of three is labelled above its crests.
    for group in series.balls.chunks(3) {
        let (first, last) = (group[0], group[group.len() - 1]);
        let peak = |b: usize| d.run.peak_velocities.get(b - 1).copied().flatten();
        let time = |b: usize| d.run.peak_times.get(b - 1).copied().flatten();
        let top = group.iter().filter_map(|&b| peak(b)).fold(0.0, f64::max);
        // Text starts at the point; the last group's label goes to the left of its crests.
        let (x, y) = match (time(first), first) {
            (_, 1) => (5.5, 0.55),
            (Some(t), _) if last == d.config.balls => (t - 13.0, top + 0.06),
            (Some(t), _) => (t - 4.0, top + 0.06),
            (None, _) => continue,
        };
        chart = chart.annotation(Annotation::new(x, y, format!("balls {first}–{last}")));
    }
    let v = &d.run.final_velocities;
    let last = v.len();
    let caption = format!(
        "{}\nBlue, vermillion, green: the first, second and third ball of each group. Final \
         velocities: ball 1 {}, ball 2 {}, ball 3 {}; ball {} {}, ball {} {}, ball {} {}; all \
         contacts open from t = {}. Sampled every {FIG1_STEP}.",
        chain_caption(&d.config),
        sig(v[0], 3),
        sig(v[1], 3),
        sig(v[2], 3),
        last - 2,
        sig(v[last - 3], 3),
        last - 1,
        sig(v[last - 2], 3),
        last,
        sig(v[last - 1], 3),
        sig(d.run.final_time, 4),
    );
    Ok(chart.caption(caption))
}

/// Velocities below the smallest normal double have lost their relative precision.
fn shown(v: f64) -> bool {
    v.abs() >= f64::MIN_POSITIVE
}

pub fn fig2(d: &ChainData) -> Result<Chart> {
    let s = &d.snapshot;
    let points: Vec<(f64, f64)> = s
        .velocities
        .iter()
        .enumerate()
        .filter(|(_, v)| shown(**v))
        .map(|(i, v)| ((i + 1) as f64, v.abs()))
        .collect();
    let last_shown = points.last().map_or(0, |p| p.0 as usize);
    let smallest = points.last().map_or(f64::NAN, |p| p.1);
    let caption = format!(
        "{}\nSnapshot at t = {} (ball {} at its velocity maximum: the crest is three quarters \
         down the chain). {} balls ahead of the crest, at ball {last_shown}, |v| = {}; the balls \
         beyond have |v| below the smallest normal double (2.2e-308) and are not shown.",
        chain_caption(&d.config),
        sig(s.time, 5),
        d.snapshot_ball,
        last_shown.saturating_sub(s.crest),
        sig(smallest, 2),
    );
    Ok(Chart::new(
        "Snapshot of velocity magnitudes",
        Axis::linear("ball number i"),
        Axis::log10("|v_i| (nondimensional)"),
    )
    .legend(Legend::LowerLeft)
    .series(Curve::markers("|v_i|", points, Marker::Circle, Color::Blue))
    .caption(caption))
}

/// `|v|` of balls `1..=last` split by sign: (negative, positive).
type Split = (Vec<(f64, f64)>, Vec<(f64, f64)>);

fn split_by_sign(v: &[f64], last: usize) -> Split {
    let mut negative = Vec::new();
    let mut positive = Vec::new();
    for (i, &x) in v.iter().enumerate().take(last) {
        let point = ((i + 1) as f64, x.abs());
        if x < 0.0 {
            negative.push(point);
        } else if x > 0.0 {
            positive.push(point);
        }
    }
    (negative, positive)
}

/// The first ball (1-based) from which the rebound velocities no longer fall steadily: the
/// magnitudes have reached the integration error and the signs turn irregular.
fn noise_onset(v: &[f64]) -> usize {
    v.iter().position(|&x| x >= 0.0).map_or(v.len(), |i| i + 1)
}

fn sign_series(chart: Chart, (negative, positive): Split) -> Chart {
    chart
        .series(Curve::markers(
            "v_i < 0 (|v_i| shown)",
            negative,
            Marker::Star,
            Color::Vermillion,
        ))
        .series(Curve::markers(
            "v_i > 0",
            positive,
            Marker::Circle,
            Color::Blue,
        ))
}

/// The median `|v|` of the balls from `onset` (1-based) on: the level of the integration
/// error behind the wave.
fn noise_level(v: &[f64], onset: usize) -> f64 {
    let mut tail: Vec<f64> = v.iter().skip(onset - 1).map(|x| x.abs()).collect();
    if tail.is_empty() {
        return f64::NAN;
    }
    tail.sort_by(f64::total_cmp);
    tail[tail.len() / 2]
}

/// Balls behind the crest and this many ahead of it are shown in Fig. 3.
const FIG3_AHEAD: usize = 5;

pub fn fig3(d: &ChainData) -> Result<Chart> {
    let s = &d.snapshot;
    let last = (s.crest + FIG3_AHEAD).min(s.velocities.len());
    let onset = noise_onset(&s.velocities);
    let crest_v = s.velocities[s.crest - 1];
    let ahead3 = s.velocities.get(s.crest + 2).copied().unwrap_or(f64::NAN);
    let noise = noise_level(&s.velocities[..s.crest.saturating_sub(FIG3_AHEAD)], onset);
    let caption = format!(
        "{}\nSnapshot at t = {} as in Fig. 2, balls 1–{last}. Balls 1 to {} have bounced back \
         (v_i < 0) with speeds falling exponentially along the chain, down to the integration \
         error (|v_i| ~ {}) from ball {onset} on, where the signs turn irregular. Crest at \
         ball {} (v = {}); 3 balls ahead v is {} times smaller.",
        chain_caption(&d.config),
        sig(s.time, 5),
        onset - 1,
        sig(noise, 1),
        s.crest,
        sig(crest_v, 4),
        sig(ahead3 / crest_v, 2),
    );
    let chart = Chart::new(
        "Enlarged view of a portion of Fig. 2: behind the wave",
        Axis::linear("ball number i"),
        Axis::log10("|v_i| (nondimensional)"),
    )
    .legend(Legend::LowerLeft);
    Ok(sign_series(chart, split_by_sign(&s.velocities, last)).caption(caption))
}

pub fn fig4(d: &ChainData) -> Result<Chart> {
    let v = &d.run.final_velocities;
    let n = v.len();
    let onset = noise_onset(v);
    let caption = format!(
        "{}\nVelocities once no balls are in contact (t ≥ {}). Ball {n} leaves with {}, ball {} \
         with {}, ball {} with {}; balls 1 to {} keep the rebound velocities of Fig. 3 \
         (ball 1: {}), and from ball {onset} on they are at the integration error. Kinetic \
         energy conserved to {}.",
        chain_caption(&d.config),
        sig(d.run.final_time, 4),
        sig(v[n - 1], 4),
        n - 1,
        sig(v[n - 2], 3),
        n - 2,
        sig(v[n - 3], 3),
        onset - 1,
        sig(v[0], 3),
        sig(d.run.energy_error.abs(), 1),
    );
    let chart = Chart::new(
        "Final velocities when balls are no more in contact",
        Axis::linear("ball number i"),
        Axis::log10("|v_i| (nondimensional)"),
    )
    .legend(Legend::Best);
    Ok(sign_series(chart, split_by_sign(v, n)).caption(caption))
}

/// `delay` is the measured delay of the simulated wave, for the caption.
pub fn fig5(t: &Tail, delay: f64) -> Result<Chart> {
    let sim = t.simulation.as_ref().ok_or(FigureError::Missing {
        what: "simulated tail",
    })?;
    let sim_points: Vec<(f64, f64)> = sim
        .t
        .iter()
        .copied()
        .zip(sim.log_log.iter().copied())
        .collect();
    // Markers about every 0.2 in t: the march's grid is finer (and uneven) than a plot needs.
    let mut wave_points: Vec<(f64, f64)> = Vec::new();
    for (&x, &y) in t.wave.t.iter().zip(&t.wave.log_log) {
        if wave_points.last().is_none_or(|&(last, _)| x >= last + 0.2) {
            wave_points.push((x, y));
        }
    }
    // The reference line of the predicted slope, through the far end of the simulated curve.
    let (t0, y0) = sim_points[0];
    let t1 = sim_points[sim_points.len() - 1].0;
    let reference = vec![(t0, y0), (t1, y0 + t.predicted_slope * (t1 - t0))];
    let caption = format!(
        "v(t): velocity of ball {TAIL_BALL} of the simulated chain (N = {}, n = {}, \
         tolerance {:e}), rescaled to unit delay (measured delay b = {}, t = 0 at its \
         maximum), sampled exactly ahead of the crest down to |v| = {}; C2 = {C2}. Exact \
         wave: the spectral solution continued by the leading-edge march in log space, down \
         to 1e-300. Fitted slopes of the simulated curve over {} ≤ t ≤ {}: {} (exact wave: {}); \
         predicted −ln n = {}.",
        ChainConfig::default().balls,
        crate::text::fraction(t.n),
        ChainConfig::default().tolerance,
        sig(delay, 6),
        sig(sim.smallest_velocity, 2),
        sig(sim.fit_range.0, 3),
        sig(sim.fit_range.1, 3),
        sig(sim.fitted_slope, 4),
        sig(t.wave.fitted_slope, 4),
        sig(t.predicted_slope, 4),
    );
    Ok(Chart::new(
        "Far from the crest: numerical solution and asymptotic prediction",
        Axis::linear("time t, unit delay (nondimensional)"),
        Axis::linear("ln(−ln(C2 v(t)))"),
    )
    .legend(Legend::UpperRight)
    .series(Curve::line(
        format!("simulation, ball {TAIL_BALL} rescaled"),
        sim_points,
        Color::Blue,
    ))
    .series(Curve::markers(
        "exact travelling wave",
        wave_points,
        Marker::Cross,
        Color::Vermillion,
    ))
    .series(Curve::dashed(
        format!(
            "slope −ln({}) = {}",
            crate::text::fraction(t.n),
            sig(t.predicted_slope, 4)
        ),
        reference,
        Color::Black,
    ))
    .caption(caption))
}
