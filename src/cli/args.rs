//! The command line: the subcommands, and the argument pieces several of them share. Each
//! subcommand's own arguments live beside its code (`coeffs.rs`, `eval.rs`, ...); values are
//! parsed straight into validated library types.

use std::num::NonZeroUsize;

use clap::{Args, Parser, Subcommand, ValueEnum};
use solitary::engine::coefficients::ORDER_LIMIT;
use solitary::engine::param::Parameterization;

use super::{
    borel, check_paper, coeffs, eval, figures, latex, param, physical, simulate, tail, validate,
    verify, wave,
};

#[derive(Parser)]
#[command(
    name = "solitary",
    version,
    about = "Exact asymptotic series, and numerics to hold them against, for the solitary wave in a chain of Hertzian spheres",
    disable_help_subcommand = true,
    arg_required_else_help = true,
    after_help = "Exit status: 0 success, 1 a check failed or a computation could not stand behind its result, 2 bad input (including an unreadable or unwritable file)."
)]
pub struct Cli {
    #[command(subcommand)]
    pub command: Command,
}

#[derive(Subcommand)]
pub enum Command {
    /// Print W0 and V2..V2K exactly.
    Coeffs(coeffs::CoeffsArgs),
    /// Check the coefficients independently: an exact re-expansion and an extended-precision residual.
    Verify(verify::VerifyArgs),
    /// Compare with every value the paper prints about the series; exit 1 on any mismatch.
    CheckPaper(check_paper::CheckPaperArgs),
    /// Write a standalone LaTeX document with the series.
    Latex(latex::LatexArgs),
    /// The small parameter e that gives a force exponent n, for each parameterisation.
    Param(param::ParamArgs),
    /// Evaluate the truncated asymptotic velocity v(t) (and optionally R(t), R(t)^n).
    Eval(eval::EvalArgs),
    /// Compute the exact travelling wave from the advance-delay equation (no asymptotics).
    Wave(wave::WaveArgs),
    /// Simulate a chain: the paper's, struck at one end (Sec. III), or one of other masses, contacts, walls and starts.
    Simulate(simulate::SimulateArgs),
    /// Tabulate the truncated series and Nesterenko's approximation against the exact wave and the simulation.
    Validate(validate::ValidateArgs),
    /// The leading edge of the wave: ln(-ln(C2 v)) against the predicted slope -ln n (Sec. IV).
    Tail(tail::TailArgs),
    /// The large-order behaviour of the series: coefficient growth, Borel singularities, the error of optimal truncation.
    Borel(borel::BorelArgs),
    /// The solitary wave in a chain of real beads, in SI units: exact and by Nesterenko's compacton.
    Physical(physical::PhysicalArgs),
    /// Write every figure (PNG, SVG and the plotted data as CSV) into a directory.
    Figures(figures::FiguresArgs),
    /// Write one figure (PNG or SVG by extension, with its CSV beside it).
    Plot(figures::PlotArgs),
    /// Print the help of solitary or of one of its commands.
    Help(HelpArgs),
}

#[derive(Args)]
pub struct HelpArgs {
    /// The command to describe.
    pub command: Option<String>,
}

/// How `n` depends on `e`.
#[derive(Clone, Copy, Debug, ValueEnum)]
pub enum ParamArg {
    /// n = (1+e^2)/(1-e^2), the paper's choice
    Paper,
    /// n = 1+e^2
    Linear,
    /// n = exp(e^2)
    Exp,
}

impl From<ParamArg> for Parameterization {
    fn from(p: ParamArg) -> Parameterization {
        match p {
            ParamArg::Paper => Parameterization::Paper,
            ParamArg::Linear => Parameterization::Linear,
            ParamArg::Exp => Parameterization::Exp,
        }
    }
}

/// Reports for people or for programs.
#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
pub enum ReportFormat {
    /// aligned text
    Text,
    /// one JSON document
    Json,
}

/// The coefficients to compute: `--order`, `--param`, `--force`.
#[derive(Args)]
pub struct SeriesArgs {
    /// Highest correction: compute V2, V4, ..., V2K (at most 120 without --force).
    #[arg(long, short = 'k', value_name = "K", default_value_t = 8, value_parser = order_value, allow_negative_numbers = true)]
    pub order: usize,
    /// How n depends on e.
    #[arg(long, value_enum, default_value_t = ParamArg::Paper)]
    pub param: ParamArg,
    /// Go past a cost limit (here: orders above 120); the refusal states the expected cost.
    #[arg(long)]
    pub force: bool,
    #[command(flatten)]
    pub threads: ThreadsArg,
}

impl SeriesArgs {
    pub fn request(&self) -> solitary::engine::coefficients::Request {
        self.threads
            .apply(solitary::engine::coefficients::Request::new(
                self.param.into(),
                self.order,
            ))
            .force(self.force)
    }
}

/// More threads than this is a typing error rather than a machine.
pub const MAX_THREADS: usize = 1024;

/// `--threads`, for every command that computes coefficients.
#[derive(Args)]
pub struct ThreadsArg {
    /// Threads for the exact polynomial products of the coefficients, 1 to 1024 (default:
    /// SOLITARY_THREADS if set, else one per core). The coefficients are the same for any
    /// count; only the time changes.
    #[arg(long, value_name = "N", env = "SOLITARY_THREADS", value_parser = threads_value)]
    pub threads: Option<NonZeroUsize>,
}

impl ThreadsArg {
    /// `request` on the threads asked for (it keeps its own default otherwise).
    pub fn apply(
        &self,
        request: solitary::engine::coefficients::Request,
    ) -> solitary::engine::coefficients::Request {
        match self.threads {
            Some(n) => request.threads(n),
            None => request,
        }
    }
}

/// A thread count from 1 to [`MAX_THREADS`].
fn threads_value(s: &str) -> Result<NonZeroUsize, String> {
    s.trim()
        .parse::<usize>()
        .ok()
        .filter(|n| (1..=MAX_THREADS).contains(n))
        .and_then(NonZeroUsize::new)
        .ok_or_else(|| {
            format!("the thread count (--threads or SOLITARY_THREADS) must be an integer from 1 to {MAX_THREADS}, got '{s}'")
        })
}

/// A truncation or coefficient order: a non-negative integer.
pub fn order_value(s: &str) -> Result<usize, String> {
    s.trim().parse().map_err(|_| {
        format!("the order must be a non-negative integer (at most {ORDER_LIMIT} without --force), got '{s}'")
    })
}
