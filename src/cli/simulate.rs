//! `solitary simulate`: the chain struck at one end (Sec. III), or any chain described by
//! flags or a chain file.

use std::path::PathBuf;

use clap::{Args, ValueEnum};

use solitary::numeric::chain::{
    self, ChainConfig, ContactLaw, End, MAX_BALLS, Observe, SeriesTimes, Setup, Start, Striker,
};

use super::args::ReportFormat;
use super::error::{Error, Result};
use super::output::emit;
use super::times::{Times, parse_times};
use super::{Context, Outcome};

#[derive(Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum WallArg {
    Left,
    Right,
    Both,
}

#[derive(Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum InitArg {
    /// Ball 1 (and any --striker-mass) struck at the striker velocity, the rest at rest.
    Striker,
    /// The exact travelling wave, crest at ball 20, peak velocity = the striker velocity;
    /// the report holds the chain against it when its crest is due ten balls short of the end.
    Wave,
}

#[derive(Args)]
pub struct SimulateArgs {
    /// Number of balls (at least 2; at most 100000 without --force, which take 7 to 9 s and 25 MB; at most 10000000 even with --force) [default: 100, or as many as --masses gives].
    #[arg(long)]
    pub balls: Option<usize>,
    /// Exponent of the force law [x]^n of every contact, n > 1 [default: 1.5].
    #[arg(long)]
    pub n: Option<f64>,
    /// Initial velocity of ball 1, > 0 (in units of the paper's scaled velocity) [default: 1].
    #[arg(long)]
    pub striker: Option<f64>,
    /// Mass of ball 1, the striker (the other balls have mass 1).
    #[arg(long, value_name = "M")]
    pub striker_mass: Option<f64>,
    /// Masses of all balls, comma-separated (ball 1 first).
    #[arg(long, value_delimiter = ',', value_name = "M1,M2,..")]
    pub masses: Option<Vec<f64>>,
    /// A fixed wall at one or both ends, with the contacts' law.
    #[arg(long, value_enum)]
    pub wall: Option<WallArg>,
    /// Static force pressing the chain together before the impact (needs --wall both).
    #[arg(long, value_name = "F")]
    pub precompression: Option<f64>,
    /// How the chain starts.
    #[arg(long, value_enum, default_value_t = InitArg::Striker)]
    pub init: InitArg,
    /// Initial velocities from a file: one number per ball, whitespace-separated, '#' comments.
    #[arg(long, value_name = "FILE")]
    pub velocities: Option<PathBuf>,
    /// The whole chain from a TOML or JSON file (see examples/chains/README.md); the flags
    /// above are then not allowed.
    #[arg(long, value_name = "FILE")]
    pub chain: Option<PathBuf>,
    /// Stop at this time (needed between two walls), in the paper's scaled time: at most 1e7
    /// units of the motion's own time x/v (1.09 for the paper's striker; between walls the
    /// balls keep colliding, at 100 to 200 steps a unit) without --force, 1e10 with it.
    #[arg(long, value_name = "T")]
    pub until: Option<f64>,
    /// Integration tolerance (relative and absolute), at least 1e-15; default 1e-14 up to
    /// 1000 balls, then 1e-14 * 1000/N down to 1e-15, so that energy is conserved to about 5e-13 up to 10000 balls (5e-12 at 100000).
    #[arg(long)]
    pub tol: Option<f64>,
    /// Go past the limits of 100000 balls and of 1e7 time units.
    #[arg(long)]
    pub force: bool,
    /// Also record every ball's velocity at this time (integrated to it, not interpolated).
    #[arg(long, value_name = "T")]
    pub snapshot: Option<f64>,
    /// Also give this ball's velocity rescaled to unit delay, for s = -6..6 (step 0.05).
    #[arg(long, value_name = "BALL")]
    pub profile_ball: Option<usize>,
    /// Balls to record over time (comma-separated): velocity, positions, contact forces,
    /// with the chain's energy and momentum; written as CSV to --series-out. Read off the
    /// integration's dense output, so accurate to the tolerance: far ahead of the wave, where
    /// values are tiny, --snapshot gives integrated ones.
    #[arg(long, value_delimiter = ',', value_name = "B1,B2,..")]
    pub series: Option<Vec<usize>>,
    /// Times of the series: A:B:STEP or t1,t2,... (default: every 0.5 from 0 to the end of the run).
    #[arg(long, value_name = "TIMES", value_parser = parse_times, allow_hyphen_values = true)]
    pub series_times: Option<Times>,
    /// Where to write the series CSV (default: standard output after the report).
    #[arg(long, value_name = "FILE")]
    pub series_out: Option<PathBuf>,
    /// Report format.
    #[arg(long, short, value_enum, default_value_t = ReportFormat::Text)]
    pub format: ReportFormat,
    /// Write the report here instead of standard output.
    #[arg(long, short, value_name = "FILE")]
    pub out: Option<PathBuf>,
}

/// The step of the series' times when `--series-times` is not given.
const SERIES_STEP: f64 = 0.5;

/// Chain and velocity files are read whole; 64 MiB holds well over a million velocities.
const MAX_INPUT_BYTES: u64 = 64 << 20;

fn bad(message: String) -> Error {
    Error::Usage(message)
}

fn read_velocities(path: &std::path::Path) -> Result<Vec<f64>> {
    let text = solitary::io::read_text(path, MAX_INPUT_BYTES)?;
    let mut v = Vec::new();
    for (i, line) in text.lines().enumerate() {
        let line = line.split('#').next().unwrap_or("");
        for word in line.split_whitespace() {
            if v.len() >= MAX_BALLS * 10 {
                return Err(bad(format!("{}: too many values", path.display())));
            }
            let x: f64 = word.parse().map_err(|_| {
                bad(format!(
                    "{}: line {}: '{word}' is not a number",
                    path.display(),
                    i + 1
                ))
            })?;
            v.push(x);
        }
    }
    Ok(v)
}

/// The setup the flags (or the chain file) describe.
fn setup(a: &SimulateArgs) -> Result<Setup> {
    match &a.chain {
        Some(path) => file_setup(a, path),
        None => flag_setup(a),
    }
}

fn file_setup(a: &SimulateArgs, path: &std::path::Path) -> Result<Setup> {
    let flags = a.balls.is_some()
        || a.n.is_some()
        || a.striker.is_some()
        || a.masses.is_some()
        || a.striker_mass.is_some()
        || a.wall.is_some()
        || a.precompression.is_some()
        || a.velocities.is_some()
        || a.init != InitArg::Striker;
    if flags {
        return Err(bad(
                "--chain describes the whole chain: drop --balls, --n, --striker, --masses, --striker-mass, --wall, --precompression, --velocities and --init".into(),
            ));
    }
    let text = solitary::io::read_text(path, MAX_INPUT_BYTES)?;
    let mut s = chain::file::parse(&text, &path.display().to_string(), a.force)?;
    if let Some(t) = a.tol {
        s.tolerance = t;
    }
    if a.until.is_some() {
        s.end_time = a.until;
    }
    Ok(s)
}

/// Unset, `--balls`, `--n` and `--striker` are the paper's chain's.
impl SimulateArgs {
    fn n(&self) -> f64 {
        self.n.unwrap_or(ChainConfig::default().exponent)
    }

    fn striker(&self) -> f64 {
        self.striker
            .unwrap_or(ChainConfig::default().striker_velocity)
    }
}

fn flag_setup(a: &SimulateArgs) -> Result<Setup> {
    if a.velocities.is_some() && a.init == InitArg::Wave {
        return Err(bad("give --velocities or --init wave, not both".into()));
    }
    let velocities = a.velocities.as_deref().map(read_velocities).transpose()?;
    // The chain is as long as --balls says, or as the masses or velocities given.
    let mut counts = [
        ("--balls", a.balls),
        ("--masses", a.masses.as_ref().map(Vec::len)),
        ("--velocities", velocities.as_ref().map(Vec::len)),
    ]
    .into_iter()
    .filter_map(|(flag, count)| count.map(|c| (flag, c)));
    let balls = match counts.next() {
        None => ChainConfig::default().balls,
        Some((first, balls)) => {
            if let Some((other, count)) = counts.find(|&(_, c)| c != balls) {
                return Err(bad(format!(
                    "{first} gives {balls} balls but {other} gives {count}"
                )));
            }
            balls
        }
    };
    if balls > chain::HARD_MAX_BALLS {
        return Err(chain::ChainError::FarTooManyBalls {
            balls,
            limit: chain::HARD_MAX_BALLS,
        }
        .into());
    }
    if balls > MAX_BALLS && !a.force {
        return Err(chain::ChainError::TooManyBalls {
            balls,
            limit: MAX_BALLS,
        }
        .into());
    }
    // The travelling-wave start takes its peak from --striker too, so a wave moving left or at
    // rest is refused here rather than simulated as an empty run.
    if !(a.striker().is_finite() && a.striker() > 0.0) {
        return Err(bad(format!(
            "--striker must be a positive velocity, got {}",
            a.striker()
        )));
    }
    let law = ContactLaw {
        stiffness: 1.0,
        exponent: a.n(),
    };
    let tolerance = a.tol.unwrap_or_else(|| chain::tolerance_for(balls));
    let mut s = Setup::struck(balls.max(2), law, a.striker(), tolerance);
    s.masses.truncate(balls);
    s.contacts.truncate(balls.saturating_sub(1));
    if let Some(m) = &a.masses {
        s.masses = m.clone();
    }
    if let Some(m) = a.striker_mass {
        s.masses[0] = m;
    }
    if let Some(w) = a.wall {
        if w != WallArg::Right {
            s.left = End::Wall(law);
        }
        if w != WallArg::Left {
            s.right = End::Wall(law);
        }
    }
    s.precompression = a.precompression.unwrap_or(0.0);
    s.end_time = a.until;
    s.start = start(a, velocities, balls);
    Ok(s)
}

fn start(a: &SimulateArgs, velocities: Option<Vec<f64>>, balls: usize) -> Start {
    match velocities {
        Some(v) => Start::Velocities(v),
        None if a.init == InitArg::Wave => Start::Wave {
            crest: 20.min(balls),
            peak: a.striker(),
        },
        None => Start::Strikers(vec![Striker {
            ball: 1,
            velocity: a.striker(),
        }]),
    }
}

pub fn run(a: SimulateArgs, ctx: &Context) -> Result<Outcome> {
    let setup = setup(&a)?;
    let paper = setup
        == ChainConfig {
            balls: setup.balls(),
            exponent: a.n(),
            striker_velocity: a.striker(),
            tolerance: setup.tolerance,
        }
        .setup();
    let mut observe = Observe {
        snapshot_times: a.snapshot.into_iter().collect(),
        ..Observe::default()
    };
    if let Some(balls) = &a.series {
        observe.series_balls = balls.clone();
        observe.positions = true;
        observe.series_times = match &a.series_times {
            Some(times) => SeriesTimes::At(times.0.clone()),
            None => SeriesTimes::Every(SERIES_STEP),
        };
    }
    let profile_config = profile_config(&a, &setup, paper)?;
    let start = std::time::Instant::now();
    let run = chain::simulate_setup(&setup, &observe, a.force, &ctx.progress)?;
    let seconds = start.elapsed().as_secs_f64();
    eprintln!("solitary: simulated in {:.3} s", seconds);
    let profile = match profile_config {
        Some((config, ball, s)) => Some(chain::profile_after(&config, &run, ball, &s)?),
        None => None,
    };
    let report = chain::Report {
        setup: &setup,
        run: &run,
        profile: profile.as_ref(),
        with_setup: a.chain.is_some() || !setup.has_unit_masses_and_free_ends(),
    };
    let text = if a.format == ReportFormat::Json {
        serde_json::to_string(&report).expect("finite numbers") + "\n"
    } else {
        report.to_string()
    };
    emit(&text, a.out.as_deref())?;
    if let Some(series) = &run.series {
        let csv = series.csv();
        match &a.series_out {
            Some(path) => emit(&csv, Some(path))?,
            None => emit(&csv, None)?,
        }
    }
    Ok(Outcome::Success)
}

/// What the unit-delay velocity profile of `--profile-ball` needs (the paper's chain only),
/// checked before the run.
fn profile_config(
    a: &SimulateArgs,
    setup: &Setup,
    paper: bool,
) -> Result<Option<(ChainConfig, usize, Vec<f64>)>> {
    let Some(ball) = a.profile_ball else {
        return Ok(None);
    };
    if !paper {
        return Err(bad(
            "--profile-ball needs the paper's chain (no other flags)".into(),
        ));
    }
    let config = ChainConfig {
        balls: setup.balls(),
        exponent: a.n(),
        striker_velocity: a.striker(),
        tolerance: setup.tolerance,
    };
    let s: Vec<f64> = (0..=240).map(|i| -6.0 + 0.05 * i as f64).collect();
    chain::check_profile(&config, ball, &s)?;
    Ok(Some((config, ball, s)))
}
