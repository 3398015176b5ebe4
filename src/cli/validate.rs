//! `solitary validate`: the series against the exact wave and the simulation.

use clap::Args;
use solitary::analysis::truncation_label;
use solitary::analysis::validate::{self, Sweep};
use solitary::engine::coefficients::{ORDER_LIMIT, Request};
use solitary::engine::param::Parameterization;
use solitary::error::Result;
use solitary::numeric::chain::tolerance_for;

use super::args::{ParamArg, ReportFormat, ThreadsArg};
use super::coeffs::coefficients;
use super::output::print;
use super::{Context, Outcome};

/// Orders in a range are counted before they are listed; far above any order that can be
/// computed.
const MAX_LISTED_ORDER: usize = 100_000;

#[derive(Args)]
#[command(
    after_help = "Errors are measured over the core |tau| <= 3 (|t| <= 3/e, t in units of \
    the delay between balls, t = 0 at the crest) and as relative errors at t = 0, 2, 3, 4; \
    velocities in units in which the force between balls is [overlap]^n. Exit status 1 if \
    the sweep finds a slope off 2K+2 by more than 0.25."
)]
pub struct ValidateArgs {
    /// Exponent of the force law, n > 1.
    #[arg(long, default_value_t = 1.5)]
    pub n: f64,
    /// Truncations K to compare (after V2K): a range A..B (inclusive) or a list, each at most
    /// 120 without --force.
    #[arg(long, default_value = "0..4", value_parser = parse_orders)]
    pub orders: Orders,
    /// How n depends on the small parameter e of the series.
    #[arg(long, value_enum, default_value_t = ParamArg::Paper)]
    pub param: ParamArg,
    /// Go past a cost limit (here: orders above 120).
    #[arg(long)]
    pub force: bool,
    #[command(flatten)]
    pub threads: ThreadsArg,
    /// Also fit the convergence rate over several n near 1; exit 1 unless each slope is 2K+2.
    #[arg(long)]
    pub sweep: bool,
    /// The exponents n for --sweep, comma-separated, at least two (default: the n of
    /// e = 0.1, 0.12, 0.14, 0.17, 0.2).
    #[arg(long, value_delimiter = ',', requires = "sweep")]
    pub ns: Option<Vec<f64>>,
    /// Skip the chain simulation (compare with the exact wave only).
    #[arg(long)]
    pub no_simulation: bool,
    /// Balls in the simulated chain (default: 100, or near n = 1 enough for the launched wave
    /// to be steady, about 66/(n-1)).
    #[arg(long, requires = "ball")]
    pub balls: Option<usize>,
    /// The simulated ball whose rescaled velocity is compared; its crest must come late
    /// enough after the impact for the whole core, i.e. ball > 3/e + 2 (ball 9 to 99 of 100
    /// at n = 3/2). Default: 50 of 100, or near n = 1 one core width before the far end.
    #[arg(long)]
    pub ball: Option<usize>,
    /// Report format.
    #[arg(long, short, value_enum, default_value_t = ReportFormat::Text)]
    pub format: ReportFormat,
}

/// Truncation orders from `A..B` or `a,b,c`, each once, in the order given.
#[derive(Clone, Debug, PartialEq)]
pub struct Orders(pub Vec<usize>);

pub fn parse_orders(s: &str) -> std::result::Result<Orders, String> {
    let bad = || format!("'{s}' is not a range A..B or a list of orders (non-negative integers)");
    let order = |x: &str| x.trim().parse::<usize>().map_err(|_| bad());
    let list: Vec<usize> = if let Some((a, b)) = s.split_once("..") {
        let (a, b) = (order(a)?, order(b)?);
        if b < a {
            return Err(format!("the range {a}..{b} is reversed"));
        }
        if b > MAX_LISTED_ORDER {
            return Err(format!(
                "order {b} is far beyond what can be computed (the limit without --force is {ORDER_LIMIT})"
            ));
        }
        (a..=b).collect()
    } else {
        s.split(',')
            .map(order)
            .collect::<std::result::Result<_, _>>()?
    };
    let mut seen = std::collections::HashSet::new();
    if let Some(twice) = list.iter().find(|k| !seen.insert(**k)) {
        return Err(format!("order {twice} is listed twice"));
    }
    Ok(Orders(list))
}

pub fn run(a: ValidateArgs, ctx: &Context) -> Result<Outcome> {
    let orders = a.orders.0.clone();
    let top = *orders.iter().max().expect("non-empty");
    let param: Parameterization = a.param.into();
    let c = coefficients(
        &a.threads.apply(Request::new(param, top)).force(a.force),
        ctx,
    )?;
    let chain = if a.no_simulation {
        None
    } else {
        let (mut config, ball) = validate::default_chain(&c, a.n)?;
        if let Some(balls) = a.balls {
            config.balls = balls;
            config.tolerance = tolerance_for(balls);
        }
        Some((config, a.ball.unwrap_or(ball)))
    };
    let table = validate::validate(&c, a.n, &orders, chain, &ctx.progress)?;
    let sweep = if a.sweep {
        let ns =
            a.ns.clone()
                .unwrap_or_else(|| validate::SWEEP_E.iter().map(|&e| param.n_of_e(e)).collect());
        Some(validate::sweep(&c, &ns, &orders, &ctx.progress)?)
    } else {
        None
    };
    ctx.progress.clear();
    let report = validate::Report::new(table, sweep);
    let text = if a.format == ReportFormat::Json {
        // Through a `Value`, whose keys are sorted: the layout of earlier versions.
        let value = serde_json::to_value(&report).expect("finite");
        serde_json::to_string_pretty(&value).expect("finite") + "\n"
    } else {
        report.to_string()
    };
    print(&text)?;
    if let Some(sw) = report.sweep.as_ref().filter(|s| !s.passed()) {
        report_failed_sweep(sw);
    }
    Ok(if report.passed {
        Outcome::Success
    } else {
        Outcome::CheckFailed
    })
}

/// One stderr line per slope off its expected value, the last naming the verdict.
fn report_failed_sweep(sw: &Sweep) {
    for r in sw.rows.iter().filter(|r| !r.passed) {
        eprintln!(
            "solitary: sweep: truncated after {} the error falls like e^{:.3}, expected e^{} (tolerance {})",
            truncation_label(r.order),
            r.fitted_slope,
            r.expected_slope,
            sw.tolerance
        );
    }
    eprintln!("solitary: sweep failed: the truncation errors do not shrink like e^(2K+2)");
}

#[cfg(test)]
mod tests {
    use super::*;
    use proptest::prelude::*;

    #[test]
    fn ranges_lists_and_their_mistakes() {
        assert_eq!(parse_orders("0..4").unwrap().0, vec![0, 1, 2, 3, 4]);
        assert_eq!(parse_orders("3, 1,7").unwrap().0, vec![3, 1, 7]);
        for bad in [
            "",
            "4..2",
            "1,,2",
            "-1",
            "a..3",
            "4,4",
            "0..1000000000000",
            "1.5",
        ] {
            assert!(parse_orders(bad).is_err(), "{bad}");
        }
    }

    proptest! {
        #[test]
        fn a_range_lists_each_order_once(a in 0usize..500, len in 0usize..500) {
            let b = a + len;
            let orders = parse_orders(&format!("{a}..{b}")).unwrap().0;
            prop_assert_eq!(orders, (a..=b).collect::<Vec<_>>());
        }

        #[test]
        fn a_list_without_repeats_comes_back_as_given(set in prop::collection::hash_set(0usize..10_000, 1..40)) {
            let list: Vec<usize> = set.into_iter().collect();
            let spec = list.iter().map(|k| format!(" {k}")).collect::<Vec<_>>().join(",");
            prop_assert_eq!(parse_orders(&spec).unwrap().0, list);
        }

        #[test]
        fn a_repeat_is_refused(list in prop::collection::vec(0usize..50, 2..20)) {
            let spec = list.iter().map(|k| k.to_string()).collect::<Vec<_>>().join(",");
            let unique = list.iter().collect::<std::collections::HashSet<_>>().len() == list.len();
            prop_assert_eq!(parse_orders(&spec).is_ok(), unique);
        }

        #[test]
        fn any_string_is_answered_without_panicking(spec in ".{0,30}") {
            let _ = parse_orders(&spec);
        }
    }
}
