//! The clap definitions. Values are parsed straight into the library's types.

use std::path::PathBuf;

use clap::{Args, Parser, Subcommand};
use solitary::export::Format;
use solitary::param::Parameterization;

#[derive(Parser)]
#[command(name = "solitary", version, about = "Exact asymptotic series, and numerics to hold them against, for the solitary wave in a chain of Hertzian spheres")]
pub struct Cli {
    #[command(subcommand)]
    pub command: Command,
}

#[derive(Subcommand)]
pub enum Command {
    /// Print W0 and V2..V2K exactly.
    Coeffs(CoeffsArgs),
    /// Check the coefficients independently: an exact re-expansion and an extended-precision residual.
    Verify(VerifyArgs),
    /// Compare with every value the paper prints about the series; exit 1 on any mismatch.
    CheckPaper(CheckPaperArgs),
    /// Write a standalone LaTeX document with the series.
    Latex(LatexArgs),
}

#[derive(Args)]
pub struct SeriesArgs {
    /// Highest correction: compute V2, V4, ..., V2K.
    #[arg(long, short = 'k', value_name = "K", default_value_t = 8)]
    pub order: usize,
    /// How n depends on e: paper = (1+e^2)/(1-e^2), linear = 1+e^2, exp = exp(e^2).
    #[arg(long, default_value = "paper", value_parser = parse_param)]
    pub param: Parameterization,
    /// Allow orders above the built-in limit (the expected cost is stated otherwise).
    #[arg(long)]
    pub force: bool,
}

#[derive(Args)]
pub struct CoeffsArgs {
    #[command(flatten)]
    pub series: SeriesArgs,
    /// text, latex, json, sympy, mathematica or symbolica.
    #[arg(long, short, default_value = "text", value_parser = parse_format)]
    pub format: Format,
    /// Write to this file (atomically) instead of stdout.
    #[arg(long, short, value_name = "FILE")]
    pub out: Option<PathBuf>,
}

#[derive(Args)]
pub struct VerifyArgs {
    #[command(flatten)]
    pub series: SeriesArgs,
    /// Print the report as JSON.
    #[arg(long)]
    pub json: bool,
}

#[derive(Args)]
pub struct CheckPaperArgs {
    /// Print the tables as JSON.
    #[arg(long)]
    pub json: bool,
}

#[derive(Args)]
pub struct LatexArgs {
    #[command(flatten)]
    pub series: SeriesArgs,
    /// Write the document to this file (atomically) instead of stdout.
    #[arg(long, short, value_name = "FILE.tex")]
    pub out: Option<PathBuf>,
}

fn parse_param(s: &str) -> Result<Parameterization, String> {
    s.parse().map_err(|e: solitary::error::Error| e.to_string())
}

fn parse_format(s: &str) -> Result<Format, String> {
    s.parse().map_err(|e: solitary::error::Error| e.to_string())
}
