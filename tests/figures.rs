//! The figures module: every figure is written as PNG, SVG and CSV, all or nothing, and the
//! plotted data are the project's own (checked against direct calls to the evaluator, the
//! exact wave, the simulation and the tail analysis).
//!
//! To regenerate the committed figures: `cargo run --release -- figures --out-dir
//! derivations/figures`.

mod support;

use std::path::Path;
use std::process::Command;
use std::sync::Mutex;

use solitary::analysis::tail::tail;
use solitary::analysis::validate::validate;
use solitary::bignum::{Int, Rat, Signed, ToPrimitive, Zero};
use solitary::engine::EngineError;
use solitary::engine::coefficients::{ORDER_LIMIT, Request, compute};
use solitary::engine::param::Parameterization;
use solitary::error::Error;
use solitary::figures::{
    self, CATALOGUE, EXPONENTS, Existing, FigureError, Figures, figure_numbers, info,
};
use solitary::numeric::chain::{ChainConfig, Observe, SeriesTimes, simulate, unit_delay_profile};
use solitary::numeric::eval::Formula;
use solitary::numeric::nesterenko::Nesterenko;
use solitary::numeric::wave::{Depth, EdgeOptions, solve};
use solitary::plot::{Axis, Chart, Color, Curve, PlotError, to_csv};
use solitary::progress::{Progress, Quiet};
use support::{CsvSeries, parse_csv, read_csv};

/// Records the stages it hears of, and asks to stop once `stop_after` of them have begun.
struct Recorder {
    stages: Mutex<Vec<String>>,
    stop_after: usize,
}

impl Recorder {
    fn new(stop_after: usize) -> Recorder {
        Recorder {
            stages: Mutex::new(Vec::new()),
            stop_after,
        }
    }

    fn stages(&self) -> Vec<String> {
        self.stages.lock().unwrap().clone()
    }
}

impl Progress for Recorder {
    fn stage(&self, label: &str, _total: u64) {
        self.stages.lock().unwrap().push(label.to_string());
    }

    fn cancelled(&self) -> bool {
        self.stages.lock().unwrap().len() >= self.stop_after
    }
}

/// The names of the files in `dir`, sorted.
fn files(dir: &Path) -> Vec<String> {
    let mut names: Vec<String> = std::fs::read_dir(dir)
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .collect();
    names.sort();
    names
}

fn png_size(path: &Path) -> (u32, u32) {
    let bytes = std::fs::read(path).unwrap();
    assert!(
        bytes.len() > 20_000,
        "{}: only {} bytes",
        path.display(),
        bytes.len()
    );
    assert_eq!(&bytes[..8], b"\x89PNG\r\n\x1a\n", "{}", path.display());
    assert_eq!(&bytes[12..16], b"IHDR", "{}", path.display());
    let be = |i: usize| u32::from_be_bytes([bytes[i], bytes[i + 1], bytes[i + 2], bytes[i + 3]]);
    (be(16), be(20))
}

fn escape(text: &str) -> String {
    text.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
        .replace('\'', "&apos;")
        .replace('"', "&quot;")
}

/// The series of a CSV whose label is exactly `label`.
fn labelled<'a>(csv: &'a [CsvSeries], label: &str) -> &'a CsvSeries {
    csv.iter()
        .find(|s| s.label == label)
        .unwrap_or_else(|| panic!("no series {label:?} in {:?}", labels(csv)))
}

fn labels(csv: &[CsvSeries]) -> Vec<&str> {
    csv.iter().map(|s| s.label.as_str()).collect()
}

fn close(a: f64, b: f64, relative: f64, what: &str) {
    assert!(
        approx::relative_eq!(a, b, epsilon = 0.0, max_relative = relative),
        "{what}: {a:e} vs {b:e}"
    );
}

fn log10_abs(r: &Rat) -> f64 {
    let log = |x: &Int| {
        let shift = x.bits().saturating_sub(60);
        let top: Int = x.abs() >> shift;
        top.to_f64().unwrap().log10() + shift as f64 * std::f64::consts::LOG10_2
    };
    if r.numer().is_zero() {
        f64::NEG_INFINITY
    } else {
        log(r.numer()) - log(r.denom())
    }
}

#[test]
fn catalogue_and_errors() {
    assert_eq!(figure_numbers(), 1..=12);
    for (i, entry) in CATALOGUE.iter().enumerate() {
        assert_eq!(entry.number, i + 1);
        assert!(entry.stem.starts_with(&format!("fig{:02}_", i + 1)));
        assert!(!entry.description.is_empty());
        assert_eq!(info(i + 1).unwrap(), entry);
    }
    for number in [0, 13] {
        let err = info(number).unwrap_err();
        assert!(
            matches!(err, FigureError::NoSuchFigure { last: 12, .. }),
            "{err}"
        );
        assert_eq!(
            err.to_string(),
            format!("there is no figure {number}; the figures are numbered 1 to 12")
        );
    }
    let f = Figures::new();
    assert!(matches!(
        f.chart(13),
        Err(Error::Figure(FigureError::NoSuchFigure { number: 13, .. }))
    ));
    let dir = tempfile::tempdir().unwrap();
    let pdf = f.write_figure(1, &dir.path().join("fig.pdf"), Existing::Refuse, &Quiet);
    assert!(matches!(
        pdf,
        Err(Error::Plot(PlotError::UnknownFormat { .. }))
    ));
    let zero = f.write_figure(0, &dir.path().join("fig.png"), Existing::Refuse, &Quiet);
    assert!(matches!(
        zero,
        Err(Error::Figure(FigureError::NoSuchFigure { .. }))
    ));
    assert!(files(dir.path()).is_empty());
    let options = |coefficient_order, force| figures::Options {
        coefficient_order,
        force,
        ..figures::Options::default()
    };
    assert!(matches!(
        Figures::with_options(options(3, false)),
        Err(Error::Figure(FigureError::OrderTooLow {
            order: 3,
            min: 12
        }))
    ));
    // Past the engine's limit only with force; refused at once, before any work.
    let high = ORDER_LIMIT + 1;
    assert!(matches!(
        Figures::with_options(options(high, false)),
        Err(Error::Engine(EngineError::OrderTooHigh { order, .. })) if order == high
    ));
    assert!(Figures::with_options(options(high, true)).is_ok());
    assert!(Figures::with_options(options(ORDER_LIMIT, false)).is_ok());
}

#[test]
fn one_figure_with_its_data_beside_it() {
    let dir = tempfile::tempdir().unwrap();
    // Missing parent directories are created.
    let path = dir.path().join("new/sub/crest.svg");
    let csv = dir.path().join("new/sub/crest.csv");
    let f = Figures::new();
    let written = f.write_figure(7, &path, Existing::Refuse, &Quiet).unwrap();
    assert_eq!(written.paths, vec![path.clone(), csv.clone()]);
    let svg = std::fs::read_to_string(&path).unwrap();
    assert!(svg.contains("<svg") && svg.contains("A portion of Fig. 6"));
    let data = read_csv(&csv);
    // Everything Fig. 7 plots lies inside its window.
    for s in &data {
        assert!(
            s.points
                .iter()
                .all(|p| p.0.abs() <= figures::FIG7_T + 1e-12)
        );
    }
    // The data file beside the image is not replaced unless asked, and nothing is written.
    std::fs::write(&csv, "mine").unwrap();
    std::fs::write(&path, "old image").unwrap();
    let err = f
        .write_figure(7, &path, Existing::Refuse, &Quiet)
        .unwrap_err();
    assert!(
        matches!(&err, Error::Figure(FigureError::CompanionExists { path: p, .. }) if *p == csv),
        "{err}"
    );
    let message = err.to_string();
    assert!(
        message.contains("crest.csv") && message.contains("--overwrite"),
        "{message}"
    );
    assert_eq!(std::fs::read_to_string(&csv).unwrap(), "mine");
    assert_eq!(std::fs::read_to_string(&path).unwrap(), "old image");
    f.write_figure(7, &path, Existing::Replace, &Quiet).unwrap();
    assert_eq!(read_csv(&csv), data);
    assert_eq!(
        files(&dir.path().join("new/sub")),
        ["crest.csv", "crest.svg"]
    );
}

/// The `plot` command: exit status 2 and one line naming the data file it will not replace.
#[test]
fn the_plot_command_names_the_file_it_would_replace() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("a/mydata.svg");
    let run = |extra: &[&str]| {
        Command::new(env!("CARGO_BIN_EXE_solitary"))
            .args(["plot", "--figure", "7", "--out"])
            .arg(&out)
            .args(extra)
            .output()
            .unwrap()
    };
    let first = run(&[]);
    assert!(
        first.status.success(),
        "{}",
        String::from_utf8_lossy(&first.stderr)
    );
    let stderr = String::from_utf8_lossy(&first.stderr);
    assert!(
        stderr.contains("mydata.svg and its data ") && stderr.contains("mydata.csv"),
        "{stderr}"
    );
    let again = run(&[]);
    assert_eq!(again.status.code(), Some(2));
    let stderr = String::from_utf8_lossy(&again.stderr);
    let last = stderr.lines().last().unwrap();
    assert!(
        last.starts_with("solitary: ") && last.contains("mydata.csv already exists"),
        "{stderr}"
    );
    assert!(run(&["--overwrite"]).status.success());
    let bad = run(&["--order", "5"]);
    assert_eq!(bad.status.code(), Some(2));
}

#[test]
fn an_interrupted_run_writes_nothing() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("figures");
    std::fs::create_dir(&out).unwrap();
    std::fs::write(out.join("fig01_ball_velocities.png"), "old").unwrap();
    // Stopped once the third figure has begun: two are rendered, nothing may be written.
    let stop = Recorder::new(3);
    let err = Figures::new().write_all(&out, &stop).unwrap_err();
    assert!(matches!(err, Error::Interrupted), "{err}");
    assert_eq!(stop.stages().len(), 3);
    assert_eq!(files(&out), ["fig01_ball_velocities.png"]);
    assert_eq!(
        std::fs::read_to_string(out.join("fig01_ball_velocities.png")).unwrap(),
        "old"
    );
    // An output directory that is a file, or lies below one, is refused before any work.
    for below in ["", "sub"] {
        let early = Recorder::new(usize::MAX);
        let target = out.join("fig01_ball_velocities.png").join(below);
        let err = Figures::new().write_all(&target, &early).unwrap_err();
        assert!(
            err.to_string()
                .ends_with("cannot write into it: it is not a directory"),
            "{err}"
        );
        assert!(early.stages().is_empty());
    }
    // Nor is a new directory created, or anything staged left beside it.
    let fresh = dir.path().join("fresh");
    assert!(Figures::new().write_all(&fresh, &Recorder::new(1)).is_err());
    assert_eq!(files(dir.path()), ["figures"]);
}

#[test]
fn csv_numbers_read_back_exactly() {
    let points: Vec<(f64, f64)> = (0..200)
        .map(|i| {
            let x = f64::from(i) * 0.1 - 7.3;
            (x, (-x * x * 13.7).exp() * 1e-250)
        })
        .chain([
            (f64::NAN, f64::INFINITY),
            (-0.0, 1.0 / 3.0),
            (5e-324, -f64::MAX),
        ])
        .collect();
    let chart = Chart::new("t", Axis::linear("x"), Axis::log10("y"))
        .series(Curve::line(
            "speed, \"magnitude\"",
            points.clone(),
            Color::Blue,
        ))
        .series(Curve::line("empty", vec![], Color::Green))
        .series(Curve::line("", vec![(1.0, 2.0)], Color::Black));
    let back = parse_csv(&to_csv(&chart)).unwrap();
    assert_eq!(back.len(), 2, "a series without points has no rows");
    assert_eq!((back[0].index, back[1].index), (0, 2));
    assert_eq!(back[0].label, "speed, \"magnitude\"");
    assert_eq!(back[0].points.len(), points.len());
    for (a, b) in back[0].points.iter().zip(&points) {
        assert!(a.0.to_bits() == b.0.to_bits() || (a.0.is_nan() && b.0.is_nan()));
        assert_eq!(a.1.to_bits(), b.1.to_bits());
    }
}

#[test]
fn all_figures_are_written_and_hold_the_projects_data() {
    let root = tempfile::tempdir().unwrap();
    let out = root.path().join("figures");
    let f = Figures::new();
    let progress = Recorder::new(usize::MAX);
    let solitary::figures::Written { paths, notes } = f.write_all(&out, &progress).unwrap();
    assert_eq!(paths.len(), 3 * CATALOGUE.len());
    assert_eq!(files(&out).len(), paths.len());
    // A stage per figure, in order.
    let stages = progress.stages();
    let figure_stages: Vec<&String> = stages.iter().filter(|s| s.starts_with("figure ")).collect();
    assert_eq!(figure_stages.len(), CATALOGUE.len());
    for (stage, entry) in figure_stages.iter().zip(&CATALOGUE) {
        assert_eq!(
            **stage,
            format!("figure {} of 12: {}", entry.number, entry.stem)
        );
    }
    for entry in &CATALOGUE {
        let chart = f.chart(entry.number).unwrap();
        let png = out.join(format!("{}.png", entry.stem));
        let svg = out.join(format!("{}.svg", entry.stem));
        let csv = out.join(format!("{}.csv", entry.stem));
        for p in [&png, &svg, &csv] {
            assert!(paths.contains(p), "{} not reported", p.display());
        }
        assert_eq!(png_size(&png), chart.size, "{}", entry.stem);
        let text = std::fs::read_to_string(&svg).unwrap();
        assert!(text.contains("<svg"), "{}", entry.stem);
        assert!(
            text.contains(&chart.title) || text.contains(&escape(&chart.title)),
            "{}: title {:?} missing from the SVG",
            entry.stem,
            chart.title
        );
        assert!(
            !chart.caption.is_empty() && !chart.x.label.is_empty() && !chart.y.label.is_empty()
        );
        let data = read_csv(&csv);
        let with_points = chart.series.iter().filter(|s| !s.points.is_empty()).count();
        assert_eq!(data.len(), with_points, "{}", entry.stem);
        for (s, d) in chart
            .series
            .iter()
            .filter(|s| !s.points.is_empty())
            .zip(&data)
        {
            assert_eq!(s.label, d.label);
            assert_eq!(s.points.len(), d.points.len());
        }
    }
    // The best truncations are reported, one note per exponent.
    assert_eq!(
        notes.iter().filter(|n| n.starts_with("n = ")).count(),
        EXPONENTS.len()
    );
    let read = |n: usize| read_csv(out.join(format!("{}.csv", info(n).unwrap().stem)));
    check_chain_figures(&read);
    check_crest_figures(&read);
    check_divergence_figures(&f, &read);
}

fn check_chain_figures(read: &dyn Fn(usize) -> Vec<CsvSeries>) {
    let config = ChainConfig::default();
    let bare = simulate(&config, &Observe::default()).unwrap();

    // Fig. 1: ball 50 against the simulation's dense output at the same times.
    let fig1 = read(1);
    assert_eq!(fig1.len(), figures::FIG1_BALLS.len());
    let ball50 = labelled(&fig1, "ball 50");
    let times: Vec<f64> = ball50.points.iter().step_by(97).map(|p| p.0).collect();
    let direct = simulate(
        &config,
        &Observe {
            series_balls: vec![50],
            series_times: SeriesTimes::At(times.clone()),
            ..Observe::default()
        },
    )
    .unwrap();
    let series = direct.series.unwrap();
    for (i, &t) in times.iter().enumerate() {
        let plotted = ball50.points.iter().find(|p| p.0 == t).unwrap().1;
        assert!(
            (plotted - series.velocities[0][i]).abs() < 1e-12,
            "ball 50 at t = {t}"
        );
    }
    assert!(
        fig1[0].points[0] == (0.0, 1.0),
        "ball 1 starts at the striker velocity"
    );
    assert!(fig1.iter().all(|s| s.points.last().unwrap().0 >= 119.0));

    // Figs. 2 and 3: the snapshot when ball 75 peaks, integrated exactly to that time.
    let t75 = bare.peak_times[74].unwrap();
    let snap = simulate(
        &config,
        &Observe {
            snapshot_times: vec![t75],
            ..Observe::default()
        },
    )
    .unwrap();
    let v = &snap.snapshots[0].velocities;
    let fig2 = read(2);
    assert_eq!(fig2.len(), 1);
    for &(ball, speed) in &fig2[0].points {
        close(speed, v[ball as usize - 1].abs(), 1e-9, "Fig. 2 speed");
    }
    let smallest = fig2[0]
        .points
        .iter()
        .map(|p| p.1)
        .fold(f64::INFINITY, f64::min);
    assert!(smallest < 1e-250, "Fig. 2 reaches only {smallest:e}");
    assert!(fig2[0].points.iter().any(|p| p.0 == 75.0 && p.1 > 0.5));

    let fig3 = read(3);
    let negative = labelled(&fig3, "v_i < 0 (|v_i| shown)");
    let positive = labelled(&fig3, "v_i > 0");
    for &(ball, speed) in &negative.points {
        assert!(v[ball as usize - 1] < 0.0);
        close(speed, -v[ball as usize - 1], 1e-9, "Fig. 3 rebound");
    }
    for &(ball, speed) in &positive.points {
        assert!(v[ball as usize - 1] > 0.0);
        close(speed, v[ball as usize - 1], 1e-9, "Fig. 3");
    }
    // Balls 1-40 all bounce back, with speeds falling along the chain.
    let rebounds: Vec<f64> = negative
        .points
        .iter()
        .filter(|p| p.0 <= 40.0)
        .map(|p| p.1)
        .collect();
    assert_eq!(rebounds.len(), 40);
    assert!(rebounds.windows(2).all(|w| w[1] < w[0]));

    // Fig. 4: the final velocities of a plain run, by sign.
    let fig4 = read(4);
    let mut seen = 0;
    for (label, sign) in [("v_i < 0 (|v_i| shown)", -1.0), ("v_i > 0", 1.0)] {
        for &(ball, speed) in &labelled(&fig4, label).points {
            let direct = bare.final_velocities[ball as usize - 1];
            close(sign * speed, direct, 1e-9, "Fig. 4 final velocity");
            seen += 1;
        }
    }
    assert_eq!(
        seen,
        bare.final_velocities.iter().filter(|v| **v != 0.0).count()
    );
    let last = labelled(&fig4, "v_i > 0").points.last().copied().unwrap();
    assert_eq!(last.0, 100.0);
    assert!(
        (last.1 - 0.986).abs() < 0.005,
        "ball 100 leaves with {}",
        last.1
    );

    // Fig. 5: the tail analysis itself.
    let t = tail(1.5, Some((config, figures::TAIL_BALL, figures::TAIL_DEPTH))).unwrap();
    let fig5 = read(5);
    let sim = t.simulation.unwrap();
    let plotted = &labelled(&fig5, "simulation, ball 50 rescaled").points;
    assert_eq!(plotted.len(), sim.t.len());
    for (p, (&s, &y)) in plotted.iter().zip(sim.t.iter().zip(&sim.log_log)) {
        assert_eq!(p.0, s);
        close(p.1, y, 1e-12, "Fig. 5 simulated tail");
    }
    // The exact wave's markers are its own samples, thinned to about one per 0.2 in t, and
    // reach down to 1e-300.
    let wave = &labelled(&fig5, "exact travelling wave").points;
    for p in wave {
        let i = t
            .wave
            .t
            .iter()
            .position(|&x| x == p.0)
            .expect("a sample of the exact tail");
        close(p.1, t.wave.log_log[i], 1e-12, "Fig. 5 exact tail");
    }
    assert!(
        wave.len() > 40 && wave[0].0 < -10.5,
        "{} markers from t = {}",
        wave.len(),
        wave[0].0
    );
    let reference = fig5.iter().find(|s| s.label.starts_with("slope")).unwrap();
    let [(t0, y0), (t1, y1)] = reference.points[..] else {
        panic!("the reference line has two points")
    };
    close(
        (y1 - y0) / (t1 - t0),
        -(1.5f64).ln(),
        1e-12,
        "reference slope",
    );
    assert!(sim.t[0] < -10.0, "the tail reaches t = {}", sim.t[0]);
}

fn check_crest_figures(read: &dyn Fn(usize) -> Vec<CsvSeries>) {
    let c = compute(&Request::new(Parameterization::Paper, 2), &Quiet).unwrap();
    let wave = solve(1.5).unwrap();
    let hump = Nesterenko::new(1.5).unwrap();
    let orders = [
        "first order, exp(1/2 − 6τ²)",
        "second order, + ε²V2",
        "third order, + ε⁴V4 (Eq. 17)",
    ];
    for (n, window) in [(6, 3.0), (7, figures::FIG7_T)] {
        let csv = read(n);
        for (k, label) in orders.iter().enumerate() {
            let f = Formula::new(&c, k, 1.5).unwrap();
            let s = labelled(&csv, label);
            assert!(s.points.len() > 100);
            for &(t, v) in &s.points {
                close(v, f.velocity(t), 1e-15, label);
            }
        }
        for &(t, v) in &labelled(&csv, "exact (numerical) solution").points {
            close(v, wave.velocity_at(t), 1e-15, "exact wave");
            assert!(t.abs() <= window + 1e-12);
        }
        for &(t, v) in &labelled(&csv, "Nesterenko, Eq. (10)").points {
            close(v, hump.velocity(t), 1e-15, "Nesterenko");
        }
    }
    // Fig. 6 spans the paper's axes: t from -3 to 3, v up to about 1.65.
    let fig6 = read(6);
    let first = &labelled(&fig6, orders[0]).points;
    assert_eq!((first[0].0, first[first.len() - 1].0), (-3.0, 3.0));
    let top = first.iter().map(|p| p.1).fold(0.0, f64::max);
    approx::assert_abs_diff_eq!(top, 0.5f64.exp(), epsilon = 1e-12);

    // Fig. 8: the exact wave, spectral down to its floor and marched in log space beyond,
    // and the simulation.
    let fig8 = read(8);
    let exact = &labelled(&fig8, "exact (numerical) solution").points;
    let march = wave
        .leading_edge(&EdgeOptions {
            depth: Depth::Time(-figures::FIG8_T - 0.5),
            ..EdgeOptions::default()
        })
        .unwrap();
    for &(t, v) in exact {
        if v >= 1e-13 * wave.peak_velocity() {
            close(v, wave.velocity_at(t), 1e-15, "Fig. 8 exact wave");
        } else {
            close(
                v.ln(),
                march.ln_velocity_at(-t).unwrap(),
                1e-12,
                "Fig. 8 exact edge",
            );
        }
    }
    assert!(
        exact.last().unwrap().1 < 1e-70,
        "the exact curve reaches t = {}",
        figures::FIG8_T
    );
    let sim = &labelled(&fig8, "simulation, ball 50, leading edge v(−t)").points;
    let s = figures::leading_edge_samples();
    let profile = unit_delay_profile(&ChainConfig::default(), figures::EDGE_BALL, &s).unwrap();
    for p in sim {
        let i = s.iter().position(|&x| x == -p.0).unwrap();
        close(p.1, profile.velocity[i], 1e-12, "Fig. 8 simulated edge");
    }
    let deepest = sim.iter().map(|p| p.1).fold(f64::INFINITY, f64::min);
    assert!(deepest < 1e-70, "Fig. 8 reaches only {deepest:e}");
    // Far from the crest, the first order overestimates the true wave by decades.
    let gauss = &labelled(&fig8, orders[0]).points;
    let at = |pts: &[(f64, f64)], t: f64| pts.iter().find(|p| (p.0 - t).abs() < 1e-9).unwrap().1;
    assert!(at(gauss, 6.0) > 1e10 * at(sim, 6.0));
}

fn check_divergence_figures(f: &Figures, read: &dyn Fn(usize) -> Vec<CsvSeries>) {
    let studies = f.truncation().unwrap();
    assert_eq!(studies.len(), EXPONENTS.len());
    let hertz = &studies[0];
    assert_eq!(hertz.n, 1.5);
    let order = f.options().coefficient_order;
    assert_eq!(hertz.rows.len(), order + 1);

    // Against the project's validation table at K = 2 (the same core samples).
    let c2 = compute(&Request::new(Parameterization::Paper, 2), &Quiet).unwrap();
    let table = validate(&c2, 1.5, &[2], None, &Quiet).unwrap();
    close(
        hertz.rows[2].max_error_core,
        table.rows[0].max_error_wave,
        1e-12,
        "max core error at K = 2",
    );

    // Fig. 9: the crest error at n = 3/2 falls, reaches an interior minimum, then grows.
    let fig9 = read(9);
    let crest = &labelled(&fig9, "n = 3/2: error at the crest").points;
    assert_eq!(crest.len(), order + 1);
    let (k_min, e_min) = crest
        .iter()
        .copied()
        .min_by(|a, b| a.1.total_cmp(&b.1))
        .unwrap();
    assert!(
        k_min > 5.0 && k_min < order as f64 - 5.0,
        "minimum at K = {k_min}"
    );
    assert!(crest[0].1 > 1e4 * e_min && crest[order].1 > 1e4 * e_min);
    let best = hertz.best_peak.unwrap();
    assert_eq!((best.order as f64, best.error), (k_min, e_min));
    let core_best = hertz.best_core.unwrap();
    assert!(core_best.order > 2 && core_best.order < order);
    for (p, row) in crest.iter().zip(&hertz.rows) {
        assert_eq!(p.1, row.peak_error);
    }
    let minima = &labelled(&fig9, "measured minimum (best truncation K*)").points;
    assert!(minima.contains(&(k_min, e_min)));
    // Closer to n = 1 the errors fall further before the exact wave's accuracy stops them.
    for s in &studies[1..] {
        let min = s
            .rows
            .iter()
            .map(|r| r.peak_error)
            .fold(f64::INFINITY, f64::min);
        assert!(min < 1e-12, "n = {}: {min:e}", s.n);
    }

    // Fig. 10: the sizes of the exact coefficients.
    let c = compute(&Request::new(Parameterization::Paper, 20), &Quiet).unwrap();
    let fig10 = read(10);
    let at_zero = &labelled(&fig10, "log10 |V_2k(0)|").points;
    assert_eq!(at_zero.len(), order);
    for k in 1..=20 {
        close(
            at_zero[k - 1].1,
            log10_abs(&c.term(k).coeff(0)),
            1e-12,
            "log10 |V_2k(0)|",
        );
    }
    // V_2 = -1/20 + ...
    close(at_zero[0].1, 0.05f64.log10(), 1e-12, "V_2(0)");
    let largest = fig10
        .iter()
        .find(|s| s.label.starts_with("log10 max_j"))
        .unwrap();
    for k in 1..=20 {
        let top = c
            .term(k)
            .coeffs()
            .iter()
            .map(log10_abs)
            .fold(f64::NEG_INFINITY, f64::max);
        close(largest.points[k - 1].1, top, 1e-12, "largest coefficient");
    }
    // Factorial growth: the fitted power of k! is about 1, and the terms at n = 3/2 have an
    // interior minimum.
    let growth = f.growth().unwrap();
    assert!(growth.at_zero.gamma > 0.7 && growth.at_zero.gamma < 1.4);
    assert!(growth.largest.gamma > 0.5);
    let term = &growth.smallest_terms[0];
    assert!(term.computed.is_some_and(|k| k > 5 && k < order));

    // Fig. 11: what is plotted is |v/v_exact - 1| of the library's summations; Borel-Padé
    // beats optimal truncation, which beats Eq. (17), near the crest.
    let fig11 = read(11);
    let rows = f.summation().unwrap();
    let curve = |label: &str| labelled(&fig11, label).points.clone();
    let borel = curve("Borel–Padé");
    for (t, e) in &borel {
        let row = rows.iter().find(|r| r.t == *t).unwrap();
        assert_eq!(*e, row.borel_pade.unwrap().abs());
    }
    let at = |points: &[(f64, f64)], t: f64| points.iter().find(|p| p.0 == t).unwrap().1;
    let (optimal, eq17) = (
        curve("optimal truncation"),
        curve("Eq. (17): series through V4"),
    );
    // At the figures' 50 orders Borel–Padé gains more than two decades on the best truncation
    // at the crest (5e-12 against 4e-9); at 86 orders the numeric tests ask for 1e-12.
    assert!(at(&borel, 0.0) < 1e-2 * at(&optimal, 0.0));
    assert!(at(&optimal, 0.0) < 1e-3 * at(&eq17, 0.0));
    assert!(at(&curve("Nesterenko"), 0.0) > 1e-6);
    // Fig. 12: the nearest singularity is one of the plotted poles of the higher order,
    // off the real axis.
    let fig12 = read(12);
    let plane = f.borel_plane().unwrap();
    let high = format!("poles of [{0}/{0}]", plane.orders[0]);
    let poles = &labelled(&fig12, &high).points;
    assert!(poles.contains(&(plane.nearest.re, plane.nearest.im)));
    assert!(plane.nearest.im.abs() > 0.1 * plane.nearest.modulus);
}
