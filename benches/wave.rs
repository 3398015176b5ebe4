//! Times the exact travelling wave: `cargo bench --bench wave`.
//!
//! Each case is solved repeatedly (at least 5 times and for at least half a second) after one
//! warm-up solve; the median and the minimum wall time are printed with the iterations, the
//! grid and the residuals of the last solve. The plain (unaccelerated) iteration is timed
//! too, to show what Anderson mixing buys. A second table lists what the solves found.

use std::time::{Duration, Instant};

use solitary::numeric::wave::{self, Acceleration, Options};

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
}

fn bench(n: f64, options: &Options) -> solitary::error::Result<wave::Wave> {
    let mut wave = wave::solve_with(n, options)?;
    let mut times = Vec::new();
    let started = Instant::now();
    while times.len() < 5 || started.elapsed() < Duration::from_millis(500) {
        let t = Instant::now();
        wave = wave::solve_with(n, options)?;
        times.push(t.elapsed().as_secs_f64() * 1e3);
    }
    times.sort_by(f64::total_cmp);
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
