//! Times the exact travelling wave: `cargo bench --bench wave`.
//!
//! Each case is solved repeatedly (at least 5 times and for at least half a second) after one
//! warm-up solve; the median and the minimum wall time are printed with the iterations, the
//! grid and the residuals of the last solve. The plain (unaccelerated) iteration is timed
//! too, to show what Anderson mixing buys. A second table lists what the solves found, and a
//! third times the leading edge's march in log space (`Wave::leading_edge`) to a few depths.

use std::time::{Duration, Instant};

use solitary::numeric::wave::{self, Acceleration, Depth, EdgeOptions, Options};

fn main() {
    println!(
        "{:>5} {:>12} {:>10} {:>10} {:>6} {:>6} {:>10} {:>10}",
        "n", "acceleration", "median ms", "min ms", "iters", "N", "fixed-pt", "equation"
    );
    let anderson = Options::default();
    let plain = Options {
        acceleration: Acceleration::Plain,
        ..Options::default()
    };
    let mut waves = Vec::new();
    for (n, options) in [
        (1.5, &anderson),
        (1.01, &anderson),
        (2.0, &anderson),
        (4.0, &anderson),
        (1.5, &plain),
        (1.01, &plain),
    ] {
        match bench(n, options) {
            Ok(wave) if options == &anderson => waves.push(wave),
            Ok(_) => {}
            Err(e) => println!("{n:>5} failed: {e}"),
        }
    }
    println!(
        "\n{:>5} {:>18} {:>18} {:>18} {:>18} {:>18} {:>9} {:>8} {:>7}",
        "n", "peak v", "peak R", "momentum", "kinetic", "potential", "virial", "h", "L"
    );
    for w in &waves {
        let grid = w.discretization().grid;
        println!(
            "{:>5} {:>18.15} {:>18.15} {:>18.15} {:>18.15} {:>18.15} {:>9.1e} {:>8.5} {:>7.2}",
            w.n(),
            w.peak_velocity(),
            w.peak_compression(),
            w.momentum(),
            w.kinetic_energy(),
            w.potential_energy(),
            w.virial().relative_error,
            grid.spacing,
            grid.length,
        );
    }
    println!(
        "\n{:>5} {:>12} {:>10} {:>10} {:>7}",
        "n", "edge to v =", "median ms", "min ms", "nodes"
    );
    for (n, decades) in [(1.5, 300.0), (1.5, 13_000.0), (3.0, 4_300.0)] {
        if let Err(e) = bench_edge(n, decades) {
            println!("{n:>5} failed: {e}");
        }
    }
}

fn bench_edge(n: f64, decades: f64) -> solitary::error::Result<()> {
    let wave = wave::solve(n)?;
    let options = EdgeOptions {
        depth: Depth::LnVelocity(-decades * std::f64::consts::LN_10),
        ..EdgeOptions::default()
    };
    let mut nodes = 0;
    let times = repeatedly(|| {
        nodes = wave.leading_edge(&options)?.t.len();
        Ok(())
    })?;
    println!(
        "{n:>5} {:>12} {:>10.2} {:>10.2} {nodes:>7}",
        format!("1e-{decades}"),
        times[times.len() / 2],
        times[0]
    );
    Ok(())
}

fn bench(n: f64, options: &Options) -> solitary::error::Result<wave::Wave> {
    let mut wave = wave::solve_with(n, options)?;
    let times = repeatedly(|| {
        wave = wave::solve_with(n, options)?;
        Ok(())
    })?;
    let label = match options.acceleration {
        Acceleration::Plain => "plain".to_string(),
        Acceleration::Anderson(depth) => format!("anderson({depth})"),
    };
    println!(
        "{n:>5} {label:>12} {:>10.3} {:>10.3} {:>6} {:>6} {:>10.1e} {:>10.1e}",
        times[times.len() / 2],
        times[0],
        wave.iterations(),
        wave.discretization().grid.points,
        wave.residual().fixed_point,
        wave.residual().equation,
    );
    Ok(wave)
}

/// Wall times in ms of at least 5 runs and half a second of `f`, sorted.
fn repeatedly(
    mut f: impl FnMut() -> solitary::error::Result<()>,
) -> solitary::error::Result<Vec<f64>> {
    let mut times = Vec::new();
    let started = Instant::now();
    while times.len() < 5 || started.elapsed() < Duration::from_millis(500) {
        let t = Instant::now();
        f()?;
        times.push(t.elapsed().as_secs_f64() * 1e3);
    }
    times.sort_by(f64::total_cmp);
    Ok(times)
}
