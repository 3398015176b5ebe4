//! The binary as a user runs it: outputs, exit codes, one-line errors, atomic files.

use std::process::{Command, Output};

fn solitary(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_solitary"))
        .env("XDG_CACHE_HOME", env!("CARGO_TARGET_TMPDIR"))
        .args(args)
        .output()
        .expect("run solitary")
}

/// A scratch directory, removed when the guard goes out of scope.
fn scratch(name: &str) -> tempfile::TempDir {
    tempfile::Builder::new()
        .prefix(&format!("solitary-cli-{name}-"))
        .tempdir()
        .unwrap()
}

fn stderr(o: &Output) -> String {
    String::from_utf8_lossy(&o.stderr).into_owned()
}

#[test]
fn bad_input_is_one_line_on_stderr_with_exit_2() {
    let cases: &[&[&str]] = &[
        &["coeffs", "--order", "abc"],
        &["coeffs", "--order", "-3"],
        &["coeffs", "--order", "2.5"],
        &["coeffs", "--format", "xml"],
        &["coeffs", "--param", "cubic"],
        &["coeffs", "--order", "100000"],
        &["latex", "--order", "x"],
        &["verify", "--param", "nope"],
        &["no-such-command"],
    ];
    for args in cases {
        let o = solitary(args);
        assert_eq!(o.status.code(), Some(2), "{args:?}");
        let err = stderr(&o);
        assert_eq!(err.trim_end().lines().count(), 1, "{args:?}: {err}");
        assert!(err.starts_with("solitary: "), "{args:?}: {err}");
        assert!(
            !err.contains("panicked") && !err.contains("RUST_BACKTRACE"),
            "{err}"
        );
        assert!(o.stdout.is_empty(), "{args:?}");
    }
}

#[test]
fn a_huge_order_states_its_cost() {
    let o = solitary(&["coeffs", "--order", "400"]);
    assert_eq!(o.status.code(), Some(2));
    assert!(stderr(&o).contains("--force"), "{}", stderr(&o));
}

#[test]
fn unwritable_output_leaves_nothing_behind() {
    let guard = scratch("unwritable");
    let dir = guard.path();
    // A parent that is a regular file cannot become a directory.
    std::fs::write(dir.join("plain-file"), b"keep").unwrap();
    let target = dir.join("plain-file").join("v.json");
    let o = solitary(&[
        "coeffs",
        "--order",
        "3",
        "--format",
        "json",
        "--out",
        target.to_str().unwrap(),
    ]);
    assert_eq!(o.status.code(), Some(2));
    assert_eq!(std::fs::read(dir.join("plain-file")).unwrap(), b"keep");
    // Missing directories are created.
    let nested = dir.join("missing-dir").join("v.json");
    let o = solitary(&["coeffs", "--order", "1", "--out", nested.to_str().unwrap()]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    assert!(nested.exists());
    // A failed write over an existing file keeps the old contents (the target is a directory).
    let as_dir = dir.join("occupied");
    std::fs::create_dir(&as_dir).unwrap();
    let o = solitary(&["coeffs", "--out", as_dir.to_str().unwrap()]);
    assert_eq!(o.status.code(), Some(2));
    assert!(
        std::fs::read_dir(dir).unwrap().all(|e| !e
            .unwrap()
            .file_name()
            .to_string_lossy()
            .ends_with(".tmp"))
    );
}

#[test]
fn json_goes_to_stdout_and_to_a_file_identically() {
    let guard = scratch("json");
    let dir = guard.path();
    let file = dir.join("c.json");
    let to_stdout = solitary(&["coeffs", "--order", "4", "--format", "json"]);
    assert!(to_stdout.status.success());
    let to_file = solitary(&[
        "coeffs",
        "--order",
        "4",
        "--format",
        "json",
        "--out",
        file.to_str().unwrap(),
    ]);
    assert!(to_file.status.success() && to_file.stdout.is_empty());
    assert_eq!(std::fs::read(&file).unwrap(), to_stdout.stdout);
    let v: serde_json::Value = serde_json::from_slice(&to_stdout.stdout).unwrap();
    assert_eq!(v["V"][3]["coefficients"][10], "-1536/48125");
}

#[test]
fn check_paper_passes() {
    let o = solitary(&["check-paper"]);
    assert!(o.status.success(), "{}", stderr(&o));
    let out = String::from_utf8_lossy(&o.stdout);
    assert!(out.contains("every printed value matches"));
    assert!(!out.contains(" NO"));
}

#[test]
fn verify_passes_both_checks() {
    let o = solitary(&["verify", "--order", "3", "--format", "json"]);
    assert!(o.status.success(), "{}", stderr(&o));
    let v: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    assert_eq!(v["passed"], true);
    assert_eq!(v["exact"]["first_nonzero"], 11);
    for check in v["numeric"].as_array().unwrap() {
        let slope = check["fitted_slope"].as_f64().unwrap();
        let expected = check["expected_slope"].as_f64().unwrap();
        assert!((slope - expected).abs() < 0.1, "{check}");
    }
}

#[test]
fn every_format_prints_v2() {
    for (format, needle) in [
        ("text", "V2 = -1/20 + 12/5*tau^2 - 12/5*tau^4"),
        (
            "sympy",
            "V2 = -Rational(1, 20) + Rational(12, 5)*tau**2 - Rational(12, 5)*tau**4",
        ),
        ("mathematica", "V2 = -1/20 + 12/5 tau^2 - 12/5 tau^4;"),
        ("symbolica", "e^2*(-1/20+12/5*tau^2-12/5*tau^4)"),
        (
            "latex",
            r"V_{2} &= -\frac{1}{20} + \frac{12}{5}\tau^{2} - \frac{12}{5}\tau^{4}",
        ),
    ] {
        let o = solitary(&["coeffs", "--order", "2", "--format", format]);
        assert!(o.status.success());
        let out = String::from_utf8_lossy(&o.stdout);
        assert!(out.contains(needle), "{format}: {out}");
    }
}

#[test]
fn the_latex_document_compiles_with_pdflatex() {
    let guard = scratch("latex");
    let dir = guard.path();
    let tex = dir.join("series.tex");
    let o = solitary(&["latex", "--order", "30", "--out", tex.to_str().unwrap()]);
    assert!(o.status.success(), "{}", stderr(&o));
    let run = Command::new("pdflatex")
        .args(["-interaction=nonstopmode", "-halt-on-error", "series.tex"])
        .current_dir(dir)
        .output()
        .expect("pdflatex must be installed (Debian: texlive-latex-base); .ci/run installs it");
    let log = std::fs::read_to_string(dir.join("series.log")).unwrap_or_default();
    assert!(run.status.success(), "pdflatex failed:\n{log}");
    assert!(std::fs::metadata(dir.join("series.pdf")).unwrap().len() > 10_000);
    assert!(
        !log.contains("Overfull \\hbox"),
        "overfull lines in the document"
    );
}

/// The rows of the generated `align*`: `(name, right-hand side, whether the next row continues
/// the same term)`, the name `None` on a continuation row.
fn align_rows(doc: &str) -> Vec<(Option<String>, String, bool)> {
    let start = doc.find("\\begin{align*}\n").expect("an align*") + "\\begin{align*}\n".len();
    let end = start + doc[start..].find("\n\\end{align*}").expect("its end");
    doc[start..end]
        .lines()
        .map(|line| {
            let (row, continues) = match line.rfind(" \\\\") {
                Some(i) => (&line[..i], line[i..].starts_with(" \\\\*")),
                None => (line, false),
            };
            let (name, right) = row.split_once('&').expect("one & per row");
            let name = (!name.is_empty()).then(|| name.trim().to_string());
            (name, right.to_string(), continues)
        })
        .collect()
}

/// The first term of a continuation row `\quad - a + b ...`, with its sign: `- a`.
fn first_term(right: &str) -> &str {
    let rest = right.strip_prefix("\\quad ").expect("a continuation row");
    let end = [" + ", " - "]
        .iter()
        .filter_map(|s| rest[2..].find(s))
        .min()
        .map_or(rest.len(), |i| i + 2);
    &rest[..end]
}

/// TeX itself measures the rows the printer broke: each fits beside the column of names, and
/// none could have taken the first term of the row after it (the lines are filled).
#[test]
fn latex_rows_are_filled_as_tex_measures_them() {
    let guard = scratch("latex-widths");
    let dir = guard.path();
    let tex = dir.join("series.tex");
    let o = solitary(&["latex", "--order", "16", "--out", tex.to_str().unwrap()]);
    assert!(o.status.success(), "{}", stderr(&o));
    let doc = std::fs::read_to_string(&tex).unwrap();
    let rows = align_rows(&doc);
    // Every name, in the align* or in a breakable paragraph.
    let names: Vec<&str> = doc
        .lines()
        .filter_map(|l| {
            let l = l.strip_prefix('$').unwrap_or(l);
            let i = l.find(" &= ").or_else(|| l.find(" = "))?;
            let name = &l[..i];
            (name.starts_with("V_{") || name.starts_with("W_{")).then_some(name)
        })
        .collect();
    assert!(names.len() >= 17 && names.len() > rows.iter().filter(|r| r.0.is_some()).count());
    let mut probes: Vec<String> = vec![String::new()];
    probes.extend(names.iter().map(|n| n.to_string()));
    for (i, (_, right, continues)) in rows.iter().enumerate() {
        probes.push(right.clone());
        if *continues {
            probes.push(format!("{right} {}", first_term(&rows[i + 1].1)));
        }
    }
    let preamble = &doc[..doc.find("\\begin{document}").unwrap()];
    let mut measure =
        format!("{preamble}\\begin{{document}}\n\\typeout{{width \\number\\textwidth}}\n");
    for p in &probes[1..] {
        measure += &format!(
            "\\setbox0\\hbox{{$\\displaystyle{{}}{p}$}}\\typeout{{width \\number\\wd0}}\n"
        );
    }
    measure += "\\end{document}\n";
    std::fs::write(dir.join("measure.tex"), measure).unwrap();
    let run = Command::new("pdflatex")
        .args(["-interaction=nonstopmode", "-halt-on-error", "measure.tex"])
        .current_dir(dir)
        .output()
        .expect("pdflatex must be installed (Debian: texlive-latex-base); .ci/run installs it");
    assert!(
        run.status.success(),
        "{}",
        String::from_utf8_lossy(&run.stdout)
    );
    let widths: Vec<i64> = String::from_utf8_lossy(&run.stdout)
        .lines()
        .filter_map(|l| l.strip_prefix("width ")?.parse().ok())
        .collect();
    assert_eq!(widths.len(), probes.len());
    let text_width = widths[0];
    let column = *widths[1..=names.len()].iter().max().unwrap();
    let mut w = widths[names.len() + 1..].iter();
    let mut lines_per_term = vec![0];
    for (i, (_, right, continues)) in rows.iter().enumerate() {
        let width = *w.next().unwrap();
        assert!(column + width <= text_width, "row {i} too wide: {right}");
        *lines_per_term.last_mut().unwrap() += 1;
        if *continues {
            let longer = *w.next().unwrap();
            assert!(
                column + longer > text_width,
                "row {i} could take the first term of the next: {right}"
            );
        } else {
            lines_per_term.push(0);
        }
    }
    lines_per_term.pop();
    assert!(
        lines_per_term[0] == 1 && lines_per_term.len() >= 10,
        "{lines_per_term:?}"
    );
    // A page may break only between terms: `\\*` ends every row that the next continues.
    for pair in rows.windows(2) {
        assert_eq!(pair[0].2, pair[1].0.is_none(), "{:?}", pair[1]);
    }
}

/// The JSON's `n` and `striker_velocity` are the chain's (a chain file's, not the flags'
/// defaults), and the ball count follows whatever gives it, or is refused where two disagree.
#[test]
fn simulate_reports_the_chain_it_ran() {
    let dir = scratch("chain");
    let file = dir.path().join("c.toml");
    std::fs::write(
        &file,
        "balls = 5\nexponent = 2.0\nstrikers = [{ ball = 1, velocity = 3.0 }]\n",
    )
    .unwrap();
    let path = file.to_str().unwrap();
    let o = solitary(&["simulate", "--chain", path, "--format", "json"]);
    assert!(o.status.success(), "{}", stderr(&o));
    let s: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    assert_eq!((s["balls"].as_u64(), s["n"].as_f64()), (Some(5), Some(2.0)));
    assert_eq!(s["striker_velocity"].as_f64(), Some(3.0));
    let o = solitary(&["simulate", "--chain", path, "--n", "3"]);
    assert_eq!(o.status.code(), Some(2));
    assert!(stderr(&o).contains("drop --balls, --n"), "{}", stderr(&o));

    let velocities = dir.path().join("v.txt");
    std::fs::write(&velocities, "1 0 0 0 -1\n").unwrap();
    let v = velocities.to_str().unwrap();
    let o = solitary(&["simulate", "--velocities", v, "--format", "json"]);
    assert!(o.status.success(), "{}", stderr(&o));
    let s: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    assert_eq!(s["balls"].as_u64(), Some(5));
    assert!(s["striker_velocity"].is_null());
    for (args, says) in [
        (
            &["--velocities", v, "--balls", "6"][..],
            "--balls gives 6 balls but --velocities gives 5",
        ),
        (
            &["--balls", "10", "--masses", "1,2"],
            "--balls gives 10 balls but --masses gives 2",
        ),
        (&["--velocities", v, "--init", "wave"], "not both"),
    ] {
        let o = solitary(&[&["simulate"][..], args].concat());
        assert_eq!(o.status.code(), Some(2), "{args:?}");
        assert!(stderr(&o).contains(says), "{args:?}: {}", stderr(&o));
    }
}

/// Without `--series-times` the series runs every 0.5 from 0 to the end of the run, which is
/// known only when the run ends.
#[test]
fn a_series_runs_to_the_end_of_the_run() {
    let dir = scratch("series");
    let csv = dir.path().join("s.csv");
    let path = csv.to_str().unwrap();
    let args = [
        "simulate", "--balls", "12", "--series", "1,12", "--format", "json",
    ];
    let o = solitary(&[&args[..], &["--series-out", path]].concat());
    assert!(o.status.success(), "{}", stderr(&o));
    let report: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    let end = report["final_time"].as_f64().unwrap();
    let text = std::fs::read_to_string(&csv).unwrap();
    let times: Vec<f64> = text
        .lines()
        .skip(1)
        .map(|l| l.split(',').next().unwrap().parse().unwrap())
        .collect();
    assert_eq!(times.len(), (end / 0.5).floor() as usize + 1, "{end}");
    assert!(times.iter().enumerate().all(|(k, &t)| t == 0.5 * k as f64));
    // The same times asked for explicitly give the same file.
    let last = format!("0:{}:0.5", times.last().unwrap());
    let again = dir.path().join("again.csv");
    let o = solitary(
        &[
            &args[..],
            &[
                "--series-times",
                &last,
                "--series-out",
                again.to_str().unwrap(),
            ],
        ]
        .concat(),
    );
    assert!(o.status.success(), "{}", stderr(&o));
    assert_eq!(std::fs::read_to_string(&again).unwrap(), text);
}

#[test]
fn numeric_commands_give_the_documented_json_fields() {
    let o = solitary(&["wave", "--n", "1.5", "--format", "json"]);
    assert!(o.status.success(), "{}", stderr(&o));
    let w: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    for key in [
        "n",
        "peak_velocity",
        "peak_compression",
        "momentum",
        "kinetic_energy",
        "potential_energy",
        "residual",
    ] {
        assert!(w[key].is_number(), "wave.{key}");
    }
    assert!(w["residual"].as_f64().unwrap() < 1e-13);
    assert_eq!(
        w["profile"]["t"].as_array().unwrap().len(),
        w["profile"]["v"].as_array().unwrap().len()
    );

    // The multiprecision wave says where its values reach; near n = 1 the core serves past
    // the far field's |t| = 6.
    let o = solitary(&[
        "wave", "--n", "1.1", "--digits", "16", "--t", "9", "--format", "json",
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let w: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    assert!(w["domain"].as_f64().unwrap() >= 9.0, "{}", w["domain"]);
    assert!(w["accuracy"]["edge_agreement"].is_null());
    let v9: f64 = w["at"]["v"][0].as_str().unwrap().parse().unwrap();
    assert!(v9 > 0.0 && v9 < 1e-5, "{v9}");

    let o = solitary(&[
        "simulate", "--balls", "30", "--n", "1.5", "--format", "json",
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let s: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    assert_eq!(s["final_velocities"].as_array().unwrap().len(), 30);
    assert_eq!(s["peak_times"].as_array().unwrap().len(), 30);
    assert!(s["energy_error"].as_f64().unwrap().abs() < 1e-11);
    assert!(s["delay"].as_f64().unwrap() > 0.0);

    let o = solitary(&[
        "eval", "--n", "1.5", "--order", "2", "--t", "0,1", "--format", "json",
    ]);
    let e: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    let v0 = e["v"][0].as_f64().unwrap();
    let e2: f64 = 0.2;
    let expected = (0.5 - e2 / 20.0 - 211.0 / 2100.0 * e2 * e2).exp();
    approx::assert_abs_diff_eq!(v0, expected, epsilon = 1e-15);
}

#[test]
fn numeric_bad_input_is_refused_cleanly() {
    let cases: &[&[&str]] = &[
        &["eval", "--n", "1", "--t", "0"],
        &["eval", "--n", "0.5", "--t", "0"],
        &["eval", "--n", "nan", "--t", "0"],
        &["eval", "--n", "1.5", "--t", "2:1:0.1"],
        &["eval", "--n", "1.5", "--t", "0:1:0"],
        &["eval", "--n", "1.5", "--t", "0:1:-0.5"],
        &["eval", "--n", "1.5", "--t", ""],
        &["eval", "--n", "1.5", "--t", "0", "--delay", "-2"],
        &["wave", "--n", "1"],
        &["wave", "--n", "inf"],
        &["simulate", "--balls", "1"],
        &["simulate", "--n", "0.9"],
        &["simulate", "--tol", "0"],
        &["simulate", "--tol", "1.5"],
        &["simulate", "--striker", "-1"],
        &["validate", "--orders", "3..1"],
        &["validate", "--n", "1"],
        &["tail", "--n", "-2"],
    ];
    for args in cases {
        let o = solitary(args);
        assert_eq!(o.status.code(), Some(2), "{args:?}: {}", stderr(&o));
        let err = stderr(&o);
        assert_eq!(err.trim_end().lines().count(), 1, "{args:?}: {err}");
        assert!(!err.contains("panicked"), "{args:?}: {err}");
        assert!(o.stdout.is_empty(), "{args:?}");
    }
    // A truncation whose exponent turns upward: a clear error, not inf in the output.
    let o = solitary(&["eval", "--n", "1.5", "--order", "3", "--t", "0:200:50"]);
    assert_eq!(o.status.code(), Some(1));
    assert!(
        stderr(&o).contains("positive leading coefficient"),
        "{}",
        stderr(&o)
    );
}

#[test]
fn validate_sweep_passes() {
    let o = solitary(&[
        "validate", "--n", "1.5", "--orders", "0..4", "--sweep", "--format", "json",
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let v: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    assert_eq!(v["passed"], true);
    assert_eq!(v["sweep"]["rows"].as_array().unwrap().len(), 5);
}

#[test]
fn every_kind_of_start_is_reported_in_json() {
    for args in [
        &[
            "simulate",
            "--balls",
            "20",
            "--striker-mass",
            "2",
            "--format",
            "json",
        ][..],
        &["simulate", "--balls", "20", "--format", "json"],
    ] {
        let o = solitary(args);
        assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
        let doc: serde_json::Value = serde_json::from_slice(&o.stdout).expect("JSON");
        assert!(doc["final_velocities"].is_array());
    }
}

#[test]
fn the_coefficients_are_the_same_on_any_number_of_threads() {
    // At order 16 the largest products are far past the size split across threads.
    let run = |threads: &str| {
        let o = solitary(&[
            "coeffs",
            "--order",
            "16",
            "--format",
            "json",
            "--threads",
            threads,
        ]);
        assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
        o.stdout
    };
    let one = run("1");
    assert!(one.starts_with(b"{"), "{}", String::from_utf8_lossy(&one));
    assert_eq!(one, run("2"));
}

#[test]
fn the_thread_count_comes_from_the_environment_unless_given() {
    let with_env = |value: &str, args: &[&str]| {
        Command::new(env!("CARGO_BIN_EXE_solitary"))
            .args(args)
            .env("SOLITARY_THREADS", value)
            .output()
            .expect("run solitary")
    };
    let plain = solitary(&["coeffs", "--order", "4", "--threads", "2"]);
    let from_env = with_env("1", &["coeffs", "--order", "4"]);
    assert_eq!(from_env.status.code(), Some(0), "{}", stderr(&from_env));
    assert_eq!(from_env.stdout, plain.stdout);
    // The flag wins over the environment.
    let flag = with_env("0", &["coeffs", "--order", "4", "--threads", "1"]);
    assert_eq!(flag.status.code(), Some(0), "{}", stderr(&flag));
    let refused = [
        with_env("0", &["coeffs", "--order", "4"]),
        with_env("lots", &["verify", "--order", "2"]),
        solitary(&["coeffs", "--threads", "0"]),
        solitary(&["eval", "--n", "1.5", "--t", "0", "--threads", "1025"]),
        solitary(&["check-paper", "--threads", "-1"]),
    ];
    for o in &refused {
        assert_eq!(o.status.code(), Some(2), "{}", stderr(o));
        let err = stderr(o);
        assert_eq!(err.trim_end().lines().count(), 1, "{err}");
        assert!(err.contains("thread count"), "{err}");
        assert!(o.stdout.is_empty());
    }
}

#[test]
fn every_command_that_computes_coefficients_takes_threads() {
    for command in [
        "coeffs",
        "verify",
        "check-paper",
        "latex",
        "eval",
        "validate",
        "borel",
        "figures",
        "plot",
    ] {
        let o = solitary(&[command, "--help"]);
        assert_eq!(o.status.code(), Some(0), "{command}");
        let help = String::from_utf8_lossy(&o.stdout);
        assert!(
            help.contains("--threads <N>") && help.contains("SOLITARY_THREADS"),
            "{command}: {help}"
        );
    }
}

#[test]
fn a_long_verify_is_refused_with_the_cost_of_the_whole_command() {
    let started = std::time::Instant::now();
    let o = solitary(&["verify", "--order", "40"]);
    assert!(started.elapsed().as_secs_f64() < 10.0);
    assert_eq!(o.status.code(), Some(2), "{}", stderr(&o));
    let err = stderr(&o);
    assert_eq!(err.trim_end().lines().count(), 1, "{err}");
    assert!(err.contains("--force") && err.contains("about"), "{err}");
    // The estimate covers the extended-precision residual: minutes, not the coefficients'
    // fraction of a second.
    assert!(err.contains(" min"), "{err}");
}

fn stdout(o: &Output) -> String {
    String::from_utf8_lossy(&o.stdout).into_owned()
}

#[test]
fn computed_coefficients_are_cached_read_back_and_repaired() {
    use solitary::bignum::rat;
    use solitary::cache::{Lookup, cache_path, load, store};
    use solitary::engine::coefficients::{Request, compute};
    use solitary::engine::param::Parameterization;
    use solitary::progress::Quiet;

    let dir = scratch("cache");
    let cache = dir.path().join("cache");
    let cache_arg = cache.to_str().unwrap();
    let eval = |extra: &[&str]| {
        let mut args = vec!["eval", "--n", "1.5", "--t", "0,1", "--cache-dir", cache_arg];
        args.extend_from_slice(extra);
        solitary(&args)
    };
    let optimal = ["--sum", "optimal", "--order", "20"];
    let file = cache_path(&cache, Parameterization::Paper);
    assert!(!file.exists());
    let first = eval(&optimal);
    assert!(first.status.success(), "{}", stderr(&first));
    assert!(matches!(
        load(&cache, Parameterization::Paper, 20),
        Lookup::Hit(_)
    ));
    // Whether the second run really reads the file is shown below by a doctored cache.
    let again = eval(&optimal);
    assert_eq!(stdout(&again), stdout(&first));

    // The same numbers from a file of `coeffs --format json`, and from no cache at all.
    let json = dir.path().join("c.json");
    let o = solitary(&[
        "coeffs",
        "--order",
        "20",
        "--format",
        "json",
        "-o",
        json.to_str().unwrap(),
    ]);
    assert!(o.status.success());
    let from_file = solitary(&[
        "eval",
        "--n",
        "1.5",
        "--t",
        "0,1",
        "--sum",
        "optimal",
        "--order",
        "20",
        "--coefficients",
        json.to_str().unwrap(),
    ]);
    assert_eq!(stdout(&from_file), stdout(&first));

    // What the cache holds is what is used: a cache with V4 doubled (and a matching hash)
    // changes the truncation after V4, so the second run did read it.
    let c = compute(&Request::new(Parameterization::Paper, 20), &Quiet).unwrap();
    let plain = eval(&["--order", "2"]);
    let doubled = c.term(2).scale(&rat(2, 1));
    assert_ne!(&doubled, c.term(2));
    store(&cache, &c.clone().with_term(2, doubled)).unwrap();
    let altered = eval(&["--order", "2"]);
    assert_ne!(stdout(&altered), stdout(&plain));

    // A damaged cache file is noted, recomputed and rewritten.
    std::fs::write(&file, "{\"fnv1a64\": \"0\"").unwrap();
    let repaired = eval(&["--order", "2"]);
    assert!(repaired.status.success());
    assert!(
        stderr(&repaired).contains("recomputing"),
        "{}",
        stderr(&repaired)
    );
    assert_eq!(stdout(&repaired), stdout(&plain));
    assert!(matches!(
        load(&cache, Parameterization::Paper, 2),
        Lookup::Hit(_)
    ));

    // A cache that cannot be written is a note, not an error.
    let blocked = dir.path().join("not-a-dir");
    std::fs::write(&blocked, "").unwrap();
    let o = solitary(&[
        "eval",
        "--n",
        "1.5",
        "--t",
        "0",
        "--cache-dir",
        blocked.to_str().unwrap(),
    ]);
    assert!(o.status.success());
    assert!(stderr(&o).contains("not cached"), "{}", stderr(&o));
}

#[test]
fn a_coefficient_file_that_does_not_fit_is_refused_naming_it() {
    let dir = scratch("coefficients");
    let json = dir.path().join("c.json");
    let name = json.to_str().unwrap();
    let o = solitary(&["coeffs", "--order", "16", "--format", "json", "-o", name]);
    assert!(o.status.success());
    let garbage = dir.path().join("garbage.json");
    std::fs::write(&garbage, "[1, 2]").unwrap();
    for (args, why) in [
        (
            vec!["--param", "linear", "--coefficients", name],
            "parameterisation",
        ),
        (vec!["--order", "17", "--coefficients", name], "V34"),
        (vec!["--coefficients", garbage.to_str().unwrap()], "JSON"),
        (vec!["--coefficients", "/nonexistent/c.json"], "cannot read"),
    ] {
        let mut all = vec!["eval", "--n", "1.5", "--t", "0", "--sum", "borel-pade"];
        if !args.contains(&"--order") {
            all.extend(["--order", "16"]);
        }
        all.extend(args);
        let o = solitary(&all);
        let err = stderr(&o);
        assert_eq!(o.status.code(), Some(2), "{all:?}: {err}");
        assert_eq!(err.lines().count(), 1, "{err}");
        assert!(err.contains(why) && err.contains(".json"), "{err}");
    }
    let o = solitary(&[
        "borel",
        "--n",
        "1.5",
        "--order",
        "20",
        "--coefficients",
        name,
    ]);
    assert_eq!(o.status.code(), Some(2));
    assert!(stderr(&o).contains("V40"), "{}", stderr(&o));
}

/// A sum whose own estimate says no digit holds is refused (exit 1, named on stderr), and the
/// CSV keeps the columns of its method even when every row is refused.
#[test]
fn a_sum_without_a_digit_is_refused_and_the_columns_stay() {
    let o = solitary(&[
        "eval",
        "--n",
        "5",
        "--t",
        "3",
        "--order",
        "16",
        "--sum",
        "borel-pade",
    ]);
    assert_eq!(o.status.code(), Some(1), "{}", stderr(&o));
    assert_eq!(
        String::from_utf8_lossy(&o.stdout),
        "t,v,error_estimate,pade_L,pade_M\n"
    );
    assert!(stderr(&o).contains("not one digit holds"), "{}", stderr(&o));
}
