//! `solitary wave`: the exact travelling wave.

use std::path::PathBuf;

use clap::{Args, ValueEnum};
use solitary::bignum::Rat;
use solitary::bignum::float::Float;
use solitary::numeric::wave::precise::{self, PreciseOptions, PreciseSummary, PreciseWave};
use solitary::numeric::wave::{MAX_N, MIN_N, Summary};

use super::Outcome;
use super::error::{Error, Result};
use super::output::emit;
use super::times::parse_times;

/// Digits computed without `--force`.
const DIGITS_WITHOUT_FORCE: usize = 50;
/// Digits used for `--t` without `--digits`.
const DEFAULT_DIGITS: usize = 16;
/// The most times one run evaluates in multiprecision.
const MAX_TIMES: usize = 10_000;

#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
pub enum WaveFormat {
    /// a summary
    Text,
    /// the summary and the profile
    Json,
    /// the profile: t, v, R, force
    Csv,
}

#[derive(Args)]
pub struct WaveArgs {
    /// Exponent of the force law: from 1.0001 to 50 in double precision, from 1.01 to 20 with
    /// --digits or --t (the multiprecision wave; the decimal given is used exactly).
    #[arg(long, value_parser = parse_exponent)]
    pub n: Exponent,
    /// Significant digits: the wave in multiprecision, with its residual and the agreement of
    /// two grids (and of two marches for the far field). Whole number from 1 to 1000; above
    /// 50 only with --force (the cost grows like D^3).
    #[arg(long, value_parser = parse_digits)]
    pub digits: Option<usize>,
    /// Values at these times (units of the delay between balls): A:B:STEP or t1,t2,...;
    /// v, the compression R(t) = int_t^(t+1) v, the force R^n and ln v, accurate relative to
    /// themselves also where v is far below the range of f64 (16 digits unless --digits).
    /// |t| up to 6, except where the far field would need more than its node budget (from
    /// about n = 3: at 20 digits n = 4 reaches 4.8, n = 20 1.8), which the error then gives;
    /// further where the core serves (near n = 1 the wave is wide: n = 1.02 at 20 digits
    /// to 19.6).
    #[arg(long, value_name = "TIMES", allow_hyphen_values = true)]
    pub t: Option<String>,
    /// Go past the cost limit on --digits.
    #[arg(long)]
    pub force: bool,
    /// Scale to this delay between balls (default 1).
    #[arg(long, conflicts_with = "peak")]
    pub delay: Option<f64>,
    /// Scale to this peak velocity.
    #[arg(long)]
    pub peak: Option<f64>,
    /// Output format.
    #[arg(long, short, value_enum, default_value_t = WaveFormat::Text)]
    pub format: WaveFormat,
    #[arg(long, short, value_name = "FILE")]
    pub out: Option<PathBuf>,
}

/// `--n` as given: its `f64` and the exact decimal.
#[derive(Clone, Debug)]
pub struct Exponent {
    pub value: f64,
    pub exact: Rat,
}

fn parse_exponent(s: &str) -> std::result::Result<Exponent, String> {
    let value: f64 = s
        .trim()
        .parse()
        .map_err(|_| format!("the exponent must be a number, got '{s}'"))?;
    if !(value.is_finite() && (MIN_N..=MAX_N).contains(&value)) {
        return Err(format!(
            "the exponent must be from {MIN_N} to {MAX_N} (the smallest and largest n solved), got {}",
            if value.is_finite() && (1e-4..1e6).contains(&value.abs()) {
                s.trim().to_string()
            } else {
                format!("{value:e}")
            }
        ));
    }
    let exact = decimal_rational(s.trim())
        .ok_or_else(|| format!("the exponent must be a decimal number, got '{s}'"))?;
    Ok(Exponent { value, exact })
}

/// `1.02` as `51/50`, `2e-1` as `1/5`.
fn decimal_rational(s: &str) -> Option<Rat> {
    use solitary::bignum::{Int, One};
    let (mantissa, exponent) = match s.split_once(['e', 'E']) {
        Some((m, e)) => (m, e.parse::<i32>().ok()?),
        None => (s, 0),
    };
    let (whole, fraction) = mantissa.split_once('.').unwrap_or((mantissa, ""));
    let digits: Int = format!("{whole}{fraction}").parse().ok()?;
    let scale = exponent - fraction.len() as i32;
    if scale.unsigned_abs() > 400 {
        return None;
    }
    let ten = Int::from(10).pow(scale.unsigned_abs());
    Some(if scale >= 0 {
        Rat::from_integer(digits * ten)
    } else {
        Rat::new(digits, ten * Int::one())
    })
}

fn parse_digits(s: &str) -> std::result::Result<usize, String> {
    let digits: usize = s.trim().parse().map_err(|_| {
        format!(
            "the digits must be a whole number from 1 to {}, got '{s}'",
            precise::MAX_DIGITS
        )
    })?;
    if !(1..=precise::MAX_DIGITS).contains(&digits) {
        return Err(format!(
            "the digits must be from 1 to {}, got {digits}",
            precise::MAX_DIGITS
        ));
    }
    Ok(digits)
}

/// Rough wall time of the multiprecision core at `digits` (1 s at 32 digits for n = 3/2 on
/// a 2-core machine, growing like the cube of the digits; twice that near n = 1).
fn estimated_seconds(digits: usize) -> f64 {
    2.0 * (digits as f64 / 32.0).powi(3)
}

pub fn run(a: WaveArgs) -> Result<Outcome> {
    if a.digits.is_some() || a.t.is_some() {
        return run_precise(&a);
    }
    let w = solitary::numeric::wave::solve(a.n.value)?;
    let scaled = match (a.delay, a.peak) {
        (Some(d), _) => w.with_delay(d)?,
        (_, Some(p)) => w.with_peak_velocity(p)?,
        _ => w.scaled(1.0)?,
    };
    let summary = Summary::of(&scaled);
    let text = match a.format {
        WaveFormat::Csv => summary.profile.csv(),
        WaveFormat::Json => serde_json::to_string(&summary).expect("finite numbers") + "\n",
        WaveFormat::Text => summary.to_string(),
    };
    emit(&text, a.out.as_deref())?;
    Ok(Outcome::Success)
}

/// The times of `--t` in the working precision (a decimal such as `0.1` is not an `f64`).
fn precise_times(spec: &str, bits: usize) -> Result<Vec<(f64, Float)>> {
    let approximate = parse_times(spec).map_err(Error::Usage)?.0;
    if approximate.len() > MAX_TIMES {
        return Err(Error::Usage(format!(
            "{} times requested; the multiprecision wave evaluates at most {MAX_TIMES}",
            approximate.len()
        )));
    }
    let parse = |s: &str| {
        Float::parse(s.trim(), bits)
            .ok_or_else(|| Error::Usage(format!("'{}' is not a number", s.trim())))
    };
    let exact: Vec<Float> = match spec.split(':').collect::<Vec<_>>()[..] {
        [from, _, step] => {
            let (from, step) = (parse(from)?, parse(step)?);
            (0..approximate.len())
                .map(|i| &from + &(&step * &Float::from_i64(i as i64, bits)))
                .collect()
        }
        _ => spec.split(',').map(parse).collect::<Result<_>>()?,
    };
    Ok(approximate.into_iter().zip(exact).collect())
}

/// Refuses, before any work, what the multiprecision wave does not do.
fn check_precise(a: &WaveArgs, digits: usize) -> Result<()> {
    if digits > DIGITS_WITHOUT_FORCE && !a.force {
        return Err(Error::Usage(format!(
            "--digits {digits} would take about {:.0e} s; the limit without --force is {DIGITS_WITHOUT_FORCE}",
            estimated_seconds(digits)
        )));
    }
    if a.delay.is_some() || a.peak.is_some() || a.format == WaveFormat::Csv {
        return Err(Error::Usage(
            "--digits and --t give the unit-delay wave as text or json (no --delay, --peak or csv)"
                .into(),
        ));
    }
    if !(precise::MIN_N..=precise::MAX_N).contains(&a.n.value) {
        return Err(Error::Usage(format!(
            "the multiprecision wave is solved for n from {} to {}, got {:e}",
            precise::MIN_N,
            precise::MAX_N,
            a.n.value
        )));
    }
    Ok(())
}

fn run_precise(a: &WaveArgs) -> Result<Outcome> {
    let digits = a.digits.unwrap_or(DEFAULT_DIGITS);
    check_precise(a, digits)?;
    let bits = Float::bits_for_digits(digits + 16);
    let times = match &a.t {
        Some(spec) => precise_times(spec, bits)?,
        None => Vec::new(),
    };
    let reach = times.iter().map(|(t, _)| t.abs()).fold(0.0, f64::max);
    let w = PreciseWave::solve_rational(&a.n.exact, &PreciseOptions { digits, reach })?;
    let summary = PreciseSummary::of(&w, &times)?;
    let text = match a.format {
        WaveFormat::Json => serde_json::to_string(&summary).expect("finite numbers") + "\n",
        _ => summary.to_string(),
    };
    emit(&text, a.out.as_deref())?;
    Ok(Outcome::Success)
}
