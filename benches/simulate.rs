//! Wall time of the paper's run: 100 Hertzian balls struck at unit speed, integrated until
//! the wave has left the chain. `cargo bench --bench simulate`.

use std::time::{Duration, Instant};

use solitary::numeric::chain::{ChainConfig, ChainRun, DEFAULT_TOLERANCE, Observe, simulate};

const REPEATS: usize = 30;

fn milliseconds(d: Duration) -> f64 {
    d.as_secs_f64() * 1e3
}

fn median(mut values: Vec<f64>) -> f64 {
    values.sort_by(f64::total_cmp);
    values[values.len() / 2]
}

fn bench(label: &str, config: &ChainConfig) -> Result<(), solitary::error::Error> {
    let mut wall = Vec::with_capacity(REPEATS);
    let mut last: Option<ChainRun> = None;
    for _ in 0..REPEATS {
        let start = Instant::now();
        let run = simulate(config, &Observe::default())?;
        wall.push(milliseconds(start.elapsed()));
        last = Some(run);
    }
    let run = last.expect("at least one repeat");
    let min = wall.iter().copied().fold(f64::INFINITY, f64::min);
    println!("{label}: tolerance {:e}", config.tolerance);
    println!(
        "  wall time  median {:.2} ms, min {:.2} ms over {REPEATS} runs",
        median(wall),
        min
    );
    let s = run.stats;
    println!(
        "  steps {} (+{} rejected), {} right-hand sides, {} events, final time {:.3}",
        s.steps, s.rejected, s.rhs_evaluations, s.events, run.final_time
    );
    println!(
        "  energy error {:.2e}, largest drift {:.2e}",
        run.energy_error, run.max_energy_drift
    );
    Ok(())
}

fn main() -> Result<(), solitary::error::Error> {
    bench("default", &ChainConfig::default())?;
    // The loosest tolerance that still conserves energy to better than 1e-12.
    let loose = ChainConfig {
        tolerance: 10.0 * DEFAULT_TOLERANCE,
        ..ChainConfig::default()
    };
    bench("loose", &loose)
}
