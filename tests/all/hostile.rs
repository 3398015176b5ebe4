//! The command line against careless and hostile arguments: every case must end within its time
//! limit with the documented exit status, a last stderr line that names the problem, and no panic;
//! output paths that must not change do not.

use std::io::Read;
use std::path::Path;
use std::process::{Command, Stdio};
use std::time::{Duration, Instant};

/// What one run left behind.
struct Run {
    code: Option<i32>,
    stdout: String,
    stderr: String,
}

/// Runs the binary, killing it after `limit` (a hang is a failure, not a wait).
fn run_for(args: &[&str], limit: Duration) -> Run {
    let mut child = Command::new(env!("CARGO_BIN_EXE_solitary"))
        .env("XDG_CACHE_HOME", env!("CARGO_TARGET_TMPDIR"))
        .args(args)
        .stdin(Stdio::null())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .expect("the binary starts");
    let mut out = child.stdout.take().expect("piped");
    let mut err = child.stderr.take().expect("piped");
    // Drained on their own threads, so that a chatty child cannot block on a full pipe.
    let reader = std::thread::spawn(move || {
        let mut s = String::new();
        let _ = out.read_to_string(&mut s);
        s
    });
    let error_reader = std::thread::spawn(move || {
        let mut s = String::new();
        let _ = err.read_to_string(&mut s);
        s
    });
    let start = Instant::now();
    let status = loop {
        if let Some(status) = child.try_wait().expect("wait") {
            break Some(status);
        }
        if start.elapsed() > limit {
            let _ = child.kill();
            let _ = child.wait();
            break None;
        }
        std::thread::sleep(Duration::from_millis(20));
    };
    let stdout = reader.join().unwrap_or_default();
    let stderr = error_reader.join().unwrap_or_default();
    assert!(
        status.is_some(),
        "solitary {} did not finish within {limit:?}",
        args.join(" ")
    );
    Run {
        code: status.and_then(|s| s.code()),
        stdout,
        stderr,
    }
}

/// One hostile command line and the answer it must get.
struct Case {
    args: &'static [&'static str],
    /// The exit status.
    code: i32,
    /// Words the last line on stderr must contain (case-insensitive).
    says: &'static [&'static str],
}

const fn case(args: &'static [&'static str], code: i32, says: &'static [&'static str]) -> Case {
    Case { args, code, says }
}

/// What is wrong with the answer to `c`, if anything.
fn problem(c: &Case, limit: Duration) -> Option<String> {
    let r = run_for(c.args, limit);
    let line = r.stderr.lines().last().unwrap_or("").to_lowercase();
    let what = format!(
        "solitary {}\n  exit {:?}\n  stderr: {}",
        c.args.join(" "),
        r.code,
        r.stderr.trim_end()
    );
    if r.stderr.contains("panicked") {
        return Some(format!("a panic: {what}"));
    }
    if r.code != Some(c.code) {
        return Some(format!("expected exit {}: {what}", c.code));
    }
    if !line.starts_with("solitary: ") {
        return Some(format!("the last line is not ours: {what}"));
    }
    if let Some(word) = c.says.iter().find(|w| !line.contains(&w.to_lowercase())) {
        return Some(format!("'{word}' not said: {what}"));
    }
    if c.code == 2 && !r.stdout.is_empty() {
        return Some(format!("bad input printed results: {what}"));
    }
    None
}

/// Runs every case (each within ten seconds) and reports all that fail at once.
fn check_all(cases: &[Case]) {
    let problems: Vec<String> = cases
        .iter()
        .filter_map(|c| problem(c, Duration::from_secs(10)))
        .collect();
    assert!(problems.is_empty(), "{}", problems.join("\n\n"));
}

#[test]
fn the_exact_side_refuses_bad_input() {
    check_all(&[
        case(&["coeffs", "--order", "-1"], 2, &["non-negative integer"]),
        case(&["coeffs", "--order", "1.5"], 2, &["non-negative integer"]),
        case(&["coeffs", "--order", ""], 2, &["non-negative integer"]),
        case(
            &["coeffs", "--order", "99999999999999999999"],
            2,
            &["order"],
        ),
        case(&["coeffs", "--order", "121"], 2, &["--force", "121"]),
        case(&["coeffs", "--order", "100000"], 2, &["--force"]),
        case(&["coeffs", "--format", "yaml"], 2, &["expected", "json"]),
        case(&["coeffs", "--param", "cubic"], 2, &["expected", "paper"]),
        case(&["latex", "--order", "500"], 2, &["--force"]),
        case(&["param", "--n", "1"], 2, &["greater than 1"]),
        case(&["param", "--n", "NaN"], 2, &["n"]),
        case(&["param", "--n", "-inf"], 2, &["n"]),
        case(&["param", "--n", ""], 2, &["n"]),
    ]);
}

#[test]
fn plain_solitary_prints_the_usage_and_says_what_is_missing() {
    let r = run_for(&[], Duration::from_secs(10));
    assert_eq!(r.code, Some(2));
    assert!(r.stderr.contains("Usage:"), "{}", r.stderr);
    assert!(r.stderr.lines().last().unwrap_or("").contains("missing"));
}

#[test]
fn missing_arguments_are_named() {
    check_all(&[
        case(&["figures"], 2, &["missing", "--out-dir"]),
        case(&["eval"], 2, &["missing", "--n", "--t"]),
        case(&["param"], 2, &["missing", "--n"]),
        case(&["wave"], 2, &["missing", "--n"]),
        case(&["plot"], 2, &["missing", "--figure", "--out"]),
        case(&["frobnicate"], 2, &["frobnicate"]),
    ]);
    let help = run_for(&["help", "--help"], Duration::from_secs(10));
    assert_eq!(help.code, Some(0), "{}", help.stderr);
}

#[test]
fn the_numeric_side_refuses_bad_input_quickly() {
    check_all(&[
        case(
            &["tail", "--n", "1.5", "--depth", "1e308"],
            2,
            &["depth", "1000"],
        ),
        case(&["tail", "--n", "1.5", "--depth", "1e9"], 2, &["depth"]),
        case(&["tail", "--n", "1.5", "--depth", "1e8"], 2, &["depth"]),
        case(&["tail", "--depth", "0"], 2, &["depth"]),
        case(&["tail", "--depth", "NaN"], 2, &["depth"]),
        case(&["tail", "--balls", "2"], 2, &["balls"]),
        case(&["wave", "--n", "1.0000001"], 2, &["1.0001"]),
        case(&["wave", "--n", "1e308"], 2, &["50"]),
        case(&["wave", "--n", "-3"], 2, &["exponent"]),
        case(&["wave", "--n", "1.5", "--digits", "0"], 2, &["digits"]),
        case(&["wave", "--n", "1.5", "--digits", "1.5"], 2, &["digits"]),
        case(
            &["wave", "--n", "1.5", "--digits", "100000"],
            2,
            &["digits"],
        ),
        case(
            &["wave", "--n", "1.5", "--digits", "8", "--t", "7"],
            2,
            &["beyond the wave's domain", "|t| <= 6"],
        ),
        case(
            &["wave", "--n", "1.1", "--digits", "8", "--t", "0,1e300"],
            2,
            &["beyond the wave's domain", "core serves"],
        ),
        case(
            &["eval", "--n", "1.5", "--order", "200", "--t", "0"],
            2,
            &["--force"],
        ),
        case(
            &[
                "eval",
                "--n",
                "1.5",
                "--t",
                "0:4999999:0.1",
                "--compression",
            ],
            2,
            &["limit"],
        ),
        case(&["eval", "--n", "1.5", "--t", "4:0:0.1"], 2, &["reversed"]),
        case(&["eval", "--n", "1.5", "--t", "0:4:0"], 2, &["step"]),
        case(&["eval", "--n", "1.5", "--t", ""], 2, &["empty"]),
        case(&["eval", "--n", "1.5", "--t", "0,inf"], 2, &["finite"]),
        case(&["eval", "--n", "1", "--t", "0"], 2, &["n"]),
        case(
            &["eval", "--n", "1.5", "--t", "0", "--delay", "1e-308"],
            2,
            &["scaling"],
        ),
        case(
            &["eval", "--n", "1.5", "--t", "0", "--delay", "1e308"],
            2,
            &["scaling"],
        ),
        case(
            &["eval", "--n", "1.5", "--t", "0", "--delay", "-1"],
            2,
            &["delay"],
        ),
        case(
            &["eval", "--n", "1.5", "--order", "40", "--t", "3"],
            1,
            &["stood behind"],
        ),
        case(
            &["eval", "--n", "100", "--t", "2,2.25"],
            1,
            &["stood behind"],
        ),
        case(
            &["eval", "--n", "100", "--t", "1", "--compression"],
            1,
            &["stood behind"],
        ),
        case(
            &["validate", "--no-simulation", "--orders", "0..1000"],
            2,
            &["--force"],
        ),
        case(&["validate", "--orders", "4..2"], 2, &["reversed"]),
        case(&["validate", "--orders", "4,4"], 2, &["4"]),
        case(&["validate", "--ns", "1.5,2"], 2, &["--sweep"]),
        case(&["validate", "--ball", "0"], 2, &["ball"]),
        case(&["simulate", "--balls", "1000000"], 2, &["--force"]),
        case(&["simulate", "--balls", "1"], 2, &["balls"]),
        case(
            &["simulate", "--wall", "both", "--until", "1e8"],
            2,
            &["1e7", "--force"],
        ),
        case(
            &["simulate", "--wall", "both", "--until", "1e300", "--force"],
            2,
            &["1e10", "even with --force"],
        ),
        case(
            &["simulate", "--balls", "1000000000000", "--force"],
            2,
            &["even with --force"],
        ),
        case(
            &["simulate", "--striker", "1e-200"],
            2,
            &["velocity", "1e-200"],
        ),
        case(
            &["simulate", "--striker", "1e-100"],
            2,
            &["velocity", "1e-100", "1e-30"],
        ),
        case(&["simulate", "--n", "0.5"], 2, &["exponent"]),
        case(&["simulate", "--tol", "0"], 2, &["tol"]),
        case(
            &[
                "physical",
                "--material",
                "unobtainium",
                "--diameter",
                "1mm",
                "--peak-force",
                "1N",
            ],
            2,
            &["known"],
        ),
        case(
            &[
                "physical",
                "--material",
                "steel",
                "--diameter",
                "-1mm",
                "--peak-force",
                "1N",
            ],
            2,
            &["diameter"],
        ),
        case(
            &[
                "physical",
                "--material",
                "steel",
                "--diameter",
                "1furlong",
                "--peak-force",
                "1N",
            ],
            2,
            &["unit"],
        ),
        case(
            &[
                "physical",
                "--youngs",
                "200GPa",
                "--poisson",
                "0.7",
                "--density",
                "7800",
                "--diameter",
                "1mm",
                "--peak-force",
                "1N",
            ],
            2,
            &["poisson"],
        ),
        case(
            &["plot", "--figure", "13", "--out", "x.png"],
            2,
            &["figure"],
        ),
        case(&["plot", "--figure", "1", "--out", "x.gif"], 2, &["png"]),
        case(&["figures", "--out-dir", "/dev/null/x"], 2, &["/dev/null"]),
    ]);
}

/// A scratch directory, removed when the guard goes out of scope.
/// What `simulate` is asked for beside the run is checked before the run: its only line on
/// stderr is the refusal (not "simulated in" first; the profile once ran 100 000 balls
/// before saying the ball was out of range).
#[test]
fn simulate_refuses_its_extras_before_the_run() {
    let cases: [&[&str]; 3] = [
        &["simulate", "--balls", "100000", "--profile-ball", "100000"],
        &[
            "simulate",
            "--balls",
            "10",
            "--wall",
            "both",
            "--until",
            "100",
            "--snapshot",
            "200",
        ],
        &[
            "simulate",
            "--balls",
            "10",
            "--until",
            "5",
            "--series",
            "1",
            "--series-times",
            "0,6",
        ],
    ];
    for args in cases {
        let r = run_for(args, Duration::from_secs(10));
        assert_eq!(r.code, Some(2), "{args:?}: {}", r.stderr);
        assert_eq!(r.stderr.lines().count(), 1, "{args:?}: {}", r.stderr);
        assert!(r.stdout.is_empty(), "{args:?}");
    }
}

fn scratch() -> tempfile::TempDir {
    tempfile::Builder::new()
        .prefix("solitary-hostile-")
        .tempdir()
        .expect("a scratch directory")
}

#[test]
fn an_output_path_is_written_never_replaced_by_something_else() {
    use std::os::unix::fs::{FileTypeExt, PermissionsExt};
    let guard = scratch();
    let dir = guard.path();
    let out = |p: &Path| -> Run {
        run_for(
            &["coeffs", "--order", "1", "--out", p.to_str().unwrap()],
            Duration::from_secs(10),
        )
    };
    // A FIFO is written through, and stays a FIFO.
    let fifo = dir.join("fifo");
    assert!(
        Command::new("mkfifo")
            .arg(&fifo)
            .status()
            .unwrap()
            .success()
    );
    let reader = {
        let fifo = fifo.clone();
        std::thread::spawn(move || std::fs::read_to_string(fifo).unwrap())
    };
    assert_eq!(out(&fifo).code, Some(0));
    assert!(reader.join().unwrap().contains("W0 = 1/2 - 6*tau^2"));
    assert!(
        std::fs::symlink_metadata(&fifo)
            .unwrap()
            .file_type()
            .is_fifo()
    );
    // A symbolic link is followed: the target is written, the link stays.
    std::fs::write(dir.join("target.txt"), "old").unwrap();
    std::os::unix::fs::symlink("target.txt", dir.join("link.txt")).unwrap();
    assert_eq!(out(&dir.join("link.txt")).code, Some(0));
    assert!(
        std::fs::symlink_metadata(dir.join("link.txt"))
            .unwrap()
            .file_type()
            .is_symlink()
    );
    assert!(
        std::fs::read_to_string(dir.join("target.txt"))
            .unwrap()
            .contains("W0")
    );
    // An existing file keeps its mode.
    let private = dir.join("private.txt");
    std::fs::write(&private, "old").unwrap();
    std::fs::set_permissions(&private, std::fs::Permissions::from_mode(0o600)).unwrap();
    assert_eq!(out(&private).code, Some(0));
    assert_eq!(
        std::fs::metadata(&private).unwrap().permissions().mode() & 0o777,
        0o600
    );
    // A directory is refused and left alone; a file cannot become a directory.
    let r = out(dir);
    assert_eq!(r.code, Some(2), "{}", r.stderr);
    let r = out(&private.join("below"));
    assert_eq!(r.code, Some(2), "{}", r.stderr);
    assert!(std::fs::read_to_string(&private).unwrap().contains("W0"));
    // Nothing temporary is left behind.
    let names: Vec<String> = std::fs::read_dir(dir)
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .collect();
    assert!(names.iter().all(|n| !n.ends_with(".tmp")), "{names:?}");
}

#[test]
fn a_plot_does_not_overwrite_the_data_beside_it() {
    let guard = scratch();
    let csv = guard.path().join("mydata.csv");
    std::fs::write(&csv, "keep").unwrap();
    let svg = guard.path().join("mydata.svg");
    let r = run_for(
        &["plot", "--figure", "6", "--out", svg.to_str().unwrap()],
        Duration::from_secs(20),
    );
    assert_eq!(r.code, Some(2), "{}", r.stderr);
    assert!(r.stderr.contains("mydata.csv") && r.stderr.contains("--overwrite"));
    assert_eq!(std::fs::read_to_string(&csv).unwrap(), "keep");
    assert!(!svg.exists());
}

#[test]
fn an_input_file_too_large_is_refused_before_it_is_read() {
    let dir = scratch();
    let big = dir.path().join("velocities.txt");
    // Sparse: 100 MiB of zero bytes that take no room on disk.
    std::fs::File::create(&big)
        .unwrap()
        .set_len(100 << 20)
        .unwrap();
    let path = big.to_str().unwrap();
    for flag in ["--velocities", "--chain"] {
        let r = run_for(&["simulate", flag, path], Duration::from_secs(10));
        assert_eq!(r.code, Some(2), "{flag}: {}", r.stderr);
        assert!(r.stderr.contains("longer than"), "{flag}: {}", r.stderr);
        assert_eq!(r.stderr.trim_end().lines().count(), 1, "{}", r.stderr);
    }
}

#[test]
fn a_closed_pipe_ends_the_run_quietly() {
    let mut child = Command::new(env!("CARGO_BIN_EXE_solitary"))
        .env("XDG_CACHE_HOME", env!("CARGO_TARGET_TMPDIR"))
        .args(["coeffs", "--order", "40"])
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    let mut first = [0u8; 10];
    child.stdout.take().unwrap().read_exact(&mut first).unwrap();
    // The reader goes away after ten bytes, as `head -c 10` does.
    let out = child.wait_with_output().unwrap();
    assert_eq!(out.status.code(), Some(0));
    // On a loaded machine the run may pass the one-second mark and print stage lines; what
    // must not appear is a complaint about the pipe.
    let err = String::from_utf8_lossy(&out.stderr).to_lowercase();
    assert!(!err.contains("pipe") && !err.contains("error"), "{err}");
}
