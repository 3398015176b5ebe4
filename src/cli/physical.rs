//! `solitary physical`: the solitary wave in a chain of real beads, in SI units, exact and by
//! Nesterenko's compacton side by side.

use std::path::PathBuf;

use clap::{ArgGroup, Args, Subcommand};
use solitary::error::Result;
use solitary::physical::materials;
use solitary::physical::units::{self, Quantity};
use solitary::physical::{self, Amplitude, Beads, Chain, Law, PhysicalError, Request};
use solitary::text::sig;

use super::Outcome;
use super::args::ReportFormat;
use super::output::{emit, print};

#[derive(Args)]
#[command(
    group(ArgGroup::new("size").required(true).args(["diameter", "radius"])),
    group(ArgGroup::new("amplitude").required(true).args(
        ["peak_force", "peak_velocity", "peak_overlap", "wave_speed", "striker_velocity"]
    )),
    subcommand_negates_reqs = true,
    args_conflicts_with_subcommands = true,
    after_help = "Numbers take SI units (4.76mm, 10N, 0.5m/s, 200GPa, 7.8g/cm^3) or are plain SI. \
                  Give one amplitude; Nesterenko's compacton is shown at the same amplitude."
)]
pub struct PhysicalArgs {
    /// Bead material from the table (`solitary physical materials` lists it).
    #[arg(long, value_name = "NAME", conflicts_with_all = ["youngs", "poisson", "density"])]
    pub material: Option<String>,
    /// Young's modulus of the beads (e.g. 200GPa).
    #[arg(long, value_name = "E", value_parser = modulus, allow_hyphen_values = true)]
    pub youngs: Option<f64>,
    /// Poisson's ratio of the beads, in (-1, 0.5).
    #[arg(long, value_name = "NU", allow_hyphen_values = true)]
    pub poisson: Option<f64>,
    /// Density of the beads (e.g. 7800kg/m^3, 7.8g/cm^3, 7800kg/m3).
    #[arg(long, value_name = "RHO", value_parser = density, allow_hyphen_values = true)]
    pub density: Option<f64>,
    /// Bead diameter, which is also the spacing of the touching beads (e.g. 4.76mm).
    #[arg(long, value_name = "LENGTH", value_parser = length, allow_hyphen_values = true)]
    pub diameter: Option<f64>,
    /// Bead radius, instead of the diameter.
    #[arg(long, value_name = "LENGTH", value_parser = length, allow_hyphen_values = true)]
    pub radius: Option<f64>,
    /// Contact law F = K x^N instead of Hertz's: K in N/m^N, plain or with that unit.
    #[arg(
        long,
        value_name = "K",
        requires = "exponent",
        allow_hyphen_values = true
    )]
    pub stiffness: Option<String>,
    /// The exponent N of that contact law, 1.001 to 50.
    #[arg(
        long,
        value_name = "N",
        requires = "stiffness",
        allow_hyphen_values = true
    )]
    pub exponent: Option<f64>,
    /// The largest contact force (e.g. 10N).
    #[arg(long, value_name = "FORCE", value_parser = force, allow_hyphen_values = true)]
    pub peak_force: Option<f64>,
    /// The largest bead velocity (e.g. 0.1m/s).
    #[arg(long, value_name = "SPEED", value_parser = speed, allow_hyphen_values = true)]
    pub peak_velocity: Option<f64>,
    /// The largest overlap of two beads (e.g. 2um).
    #[arg(long, value_name = "LENGTH", value_parser = length, allow_hyphen_values = true)]
    pub peak_overlap: Option<f64>,
    /// The speed of the wave (e.g. 500m/s).
    #[arg(long, value_name = "SPEED", value_parser = speed, allow_hyphen_values = true)]
    pub wave_speed: Option<f64>,
    /// A bead of the same kind striking the end of the chain at this speed: the steady wave it
    /// leaves, from a simulation of the struck chain.
    #[arg(long, value_name = "SPEED", value_parser = speed, allow_hyphen_values = true)]
    pub striker_velocity: Option<f64>,
    /// Significant digits of the constants, 1 to 1000. Up to 15 from the double-precision
    /// wave; beyond, from the exact wave solved again in multiprecision (n from 1.01 to 20),
    /// which takes about 0.6 s at 30 digits and 2 s at 50, growing like D^3 (13 s at 100);
    /// above 50 only with --force.
    #[arg(long, value_name = "D", default_value_t = 6, value_parser = digits)]
    pub digits: usize,
    /// Go past the cost limit on --digits.
    #[arg(long)]
    pub force: bool,
    /// Report format.
    #[arg(long, short, value_enum, default_value_t = ReportFormat::Text)]
    pub format: ReportFormat,
    #[arg(long, short, value_name = "FILE")]
    pub out: Option<PathBuf>,
    #[command(subcommand)]
    pub list: Option<List>,
}

#[derive(Subcommand)]
pub enum List {
    /// Print the table of materials with their sources.
    Materials,
}

/// Digits computed without `--force`.
const DIGITS_WITHOUT_FORCE: usize = 50;

/// Rough time of the constants at `digits` beyond double precision at n = 3/2 on an idle
/// core: measured 0.6 s at 30 digits, 2 s at 50, 13 s at 100.
fn estimated_seconds(digits: usize) -> f64 {
    2.0 * (digits as f64 / 50.0).powi(3)
}

fn digits(s: &str) -> std::result::Result<usize, String> {
    s.trim().parse().map_err(|_| {
        format!(
            "the digits must be a whole number from 1 to {}, got '{s}'",
            physical::MAX_DIGITS
        )
    })
}

fn parse_as(quantity: Quantity) -> impl Fn(&str) -> std::result::Result<f64, String> {
    move |s| units::parse(s, quantity).map_err(|e| e.to_string())
}

fn length(s: &str) -> std::result::Result<f64, String> {
    parse_as(Quantity::Length)(s)
}
fn force(s: &str) -> std::result::Result<f64, String> {
    parse_as(Quantity::Force)(s)
}
fn speed(s: &str) -> std::result::Result<f64, String> {
    parse_as(Quantity::Speed)(s)
}
fn modulus(s: &str) -> std::result::Result<f64, String> {
    parse_as(Quantity::Pressure)(s)
}
fn density(s: &str) -> std::result::Result<f64, String> {
    parse_as(Quantity::Density)(s)
}

pub fn run(a: PhysicalArgs) -> Result<Outcome> {
    if let Some(List::Materials) = a.list {
        print(&materials::table())?;
        return Ok(Outcome::Success);
    }
    if a.digits > DIGITS_WITHOUT_FORCE && a.digits <= physical::MAX_DIGITS && !a.force {
        return Err(PhysicalError::DigitsNeedForce {
            digits: a.digits,
            limit: DIGITS_WITHOUT_FORCE,
            max: physical::MAX_DIGITS,
            seconds: estimated_seconds(a.digits),
        }
        .into());
    }
    let request = request(&a)?;
    let report = physical::compute(&request)?;
    let c = &report.constants;
    if c.decimals.digits < c.digits {
        eprintln!(
            "solitary: constants to {} digits, not {}: the exact wave is {} (two grids agree \
             to {})",
            c.decimals.digits,
            c.digits,
            physical::text::wave_precision(c.precision),
            sig(c.grid_agreement, 1)
        );
    }
    for warning in &report.warnings {
        eprintln!("solitary: note: {warning}");
    }
    let text = match a.format {
        ReportFormat::Json => serde_json::to_string_pretty(&report).expect("finite numbers") + "\n",
        ReportFormat::Text => report.to_string(),
    };
    emit(&text, a.out.as_deref())?;
    Ok(Outcome::Success)
}

fn request(a: &PhysicalArgs) -> Result<Request> {
    let diameter = a
        .diameter
        .or(a.radius.map(|r| 2.0 * r))
        .expect("clap requires one of --diameter, --radius");
    let beads = Beads::resolve(
        a.material.as_deref(),
        a.youngs,
        a.poisson,
        a.density,
        diameter,
    )?;
    let law = match (&a.stiffness, a.exponent) {
        (Some(k), Some(exponent)) => Law::Power {
            stiffness: units::parse(k, Quantity::Stiffness { exponent })?,
            exponent,
        },
        _ => Law::Hertz,
    };
    let amplitude = [
        a.peak_force.map(Amplitude::PeakForce),
        a.peak_velocity.map(Amplitude::PeakVelocity),
        a.peak_overlap.map(Amplitude::PeakOverlap),
        a.wave_speed.map(Amplitude::WaveSpeed),
        a.striker_velocity.map(Amplitude::StrikerVelocity),
    ]
    .into_iter()
    .flatten()
    .next()
    .expect("clap requires exactly one amplitude");
    Ok(Request {
        chain: Chain::new(beads, law)?,
        amplitude,
        digits: a.digits,
    })
}
