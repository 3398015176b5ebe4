//! `solitary physical` as a user runs it: the JSON fields, units on the command line, notes
//! on stderr, and one-line refusals with exit status 2.

use std::process::{Command, Output};

fn solitary(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_solitary"))
        .arg("physical")
        .args(args)
        .output()
        .expect("run solitary")
}

fn stderr(o: &Output) -> String {
    String::from_utf8_lossy(&o.stderr).into_owned()
}

fn json(args: &[&str]) -> serde_json::Value {
    let mut all = args.to_vec();
    all.extend(["--format", "json"]);
    let o = solitary(&all);
    assert!(o.status.success(), "{args:?}: {}", stderr(&o));
    serde_json::from_slice(&o.stdout).expect("one JSON document")
}

#[test]
fn json_has_the_si_fields_for_both_waves() {
    let doc = json(&[
        "--material",
        "steel",
        "--diameter",
        "4.76mm",
        "--peak-force",
        "10N",
    ]);
    for field in [
        "wave_speed",
        "peak_velocity",
        "peak_force",
        "peak_overlap",
        "force_duration_fwhm",
        "width_beads",
        "energy",
        "momentum",
    ] {
        for name in [field.to_string(), format!("nesterenko_{field}")] {
            let value = doc[&name]
                .as_f64()
                .unwrap_or_else(|| panic!("{name} missing"));
            assert!(value > 0.0 && value.is_finite(), "{name} = {value}");
        }
    }
    assert_eq!(doc["peak_force"].as_f64(), Some(10.0));
    assert_eq!(doc["nesterenko_peak_force"].as_f64(), Some(10.0));
    assert_eq!(doc["diameter"].as_f64(), Some(4.76e-3));
    assert_eq!(doc["constants"]["precision"], "double");
}

#[test]
fn units_and_plain_si_give_the_same_wave() {
    let with_units = json(&[
        "--youngs",
        "212GPa",
        "--poisson",
        "0.293",
        "--density",
        "7.85g/cm^3",
        "--radius",
        "2.38mm",
        "--peak-velocity",
        "50mm/s",
    ]);
    let plain = json(&[
        "--material",
        "steel",
        "--diameter",
        "0.00476",
        "--peak-velocity",
        "0.05",
    ]);
    for field in [
        "wave_speed",
        "peak_force",
        "energy",
        "nesterenko_wave_speed",
    ] {
        let (a, b) = (
            with_units[field].as_f64().unwrap(),
            plain[field].as_f64().unwrap(),
        );
        assert!((a / b - 1.0).abs() < 1e-12, "{field}: {a} vs {b}");
    }
}

#[test]
fn text_report_shows_both_waves_and_the_constants() {
    let o = solitary(&[
        "--material",
        "brass",
        "--diameter",
        "1cm",
        "--striker-velocity",
        "1m/s",
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let text = String::from_utf8(o.stdout).unwrap();
    for needle in [
        "exact",
        "Nesterenko",
        "wave speed",
        "struck chain",
        "0.680240 Nesterenko",
    ] {
        assert!(text.contains(needle), "{needle} missing from\n{text}");
    }
}

/// The significant digits of a decimal such as `0.6886...` or `1.2e-7`.
fn significant_digits(s: &str) -> usize {
    s.split('e')
        .next()
        .unwrap()
        .trim_start_matches(['-', '0', '.'])
        .chars()
        .filter(char::is_ascii_digit)
        .count()
}

#[test]
fn many_digits_come_from_the_multiprecision_wave_in_text_and_json() {
    let args = [
        "--material",
        "steel",
        "--diameter",
        "4.76mm",
        "--peak-force",
        "10N",
        "--digits",
        "30",
    ];
    let o = solitary(&args);
    assert!(o.status.success(), "{}", stderr(&o));
    assert!(stderr(&o).is_empty(), "{}", stderr(&o));
    let text = String::from_utf8(o.stdout).unwrap();
    assert!(text.contains("multiprecision"), "{text}");
    let line = text.lines().find(|l| l.contains("C = ")).unwrap();
    let constants: Vec<&str> = line
        .split("C = ")
        .nth(1)
        .unwrap()
        .split(' ')
        .filter(|w| w.starts_with("0."))
        .collect();
    assert_eq!(constants.len(), 2, "{line}");
    let doc = json(&args);
    let c = &doc["constants"];
    assert_eq!(c["precision"], "multiprecision");
    for (shown, field) in constants
        .iter()
        .zip(["hertz_coefficient", "nesterenko_hertz_coefficient"])
    {
        let digits = c["decimals"][field].as_str().unwrap();
        assert_eq!(significant_digits(digits), 30, "{digits}");
        assert_eq!(shown, &digits, "{field}");
        // The same constant as the double-precision field beside it.
        let double = c[field].as_f64().unwrap();
        let value: f64 = digits.parse().unwrap();
        assert!((value / double - 1.0).abs() < 1e-13, "{digits} vs {double}");
    }
    for field in [
        "ratio_at_equal_force",
        "ratio_at_equal_velocity",
        "peak_compression",
    ] {
        let digits = c["decimals"][field].as_str().unwrap();
        assert_eq!(significant_digits(digits), 30, "{field}: {digits}");
    }
}

#[test]
fn digits_past_double_precision_for_an_unsolved_exponent_or_the_cost_limit_are_refused() {
    let base = [
        "--material",
        "steel",
        "--diameter",
        "4mm",
        "--peak-force",
        "1N",
    ];
    let run = |extra: &[&str]| {
        let mut args = base.to_vec();
        args.extend(extra);
        solitary(&args)
    };
    let o = run(&["--digits", "60"]);
    assert_eq!(o.status.code(), Some(2), "{}", stderr(&o));
    assert!(
        stderr(&o).contains("--force") && stderr(&o).contains("50"),
        "{}",
        stderr(&o)
    );
    let o = run(&["--digits", "1001", "--force"]);
    assert_eq!(o.status.code(), Some(2), "{}", stderr(&o));
    assert!(stderr(&o).contains("1000"), "{}", stderr(&o));
    let o = run(&["--digits", "20", "--stiffness", "1e9", "--exponent", "25"]);
    assert_eq!(o.status.code(), Some(2), "{}", stderr(&o));
    assert!(stderr(&o).contains("1.01 to 20"), "{}", stderr(&o));
    for o in [
        run(&["--digits", "60"]),
        run(&["--digits", "20", "--stiffness", "1e9", "--exponent", "25"]),
    ] {
        assert_eq!(stderr(&o).trim_end().lines().count(), 1, "{}", stderr(&o));
        assert!(o.stdout.is_empty());
    }
}

#[test]
fn bad_input_is_one_line_and_exit_2() {
    let cases: &[&[&str]] = &[
        &[
            "--material",
            "steel",
            "--diameter",
            "0",
            "--peak-force",
            "10N",
        ],
        &[
            "--material",
            "steel",
            "--diameter",
            "-4mm",
            "--peak-force",
            "10N",
        ],
        &[
            "--material",
            "steel",
            "--diameter",
            "4mm",
            "--peak-force",
            "-1N",
        ],
        &[
            "--material",
            "steel",
            "--diameter",
            "4mm",
            "--wave-speed",
            "0",
        ],
        &[
            "--youngs",
            "0",
            "--poisson",
            "0.3",
            "--density",
            "7800",
            "--diameter",
            "4mm",
            "--peak-force",
            "1N",
        ],
        &[
            "--youngs",
            "2e11",
            "--poisson",
            "0.5",
            "--density",
            "7800",
            "--diameter",
            "4mm",
            "--peak-force",
            "1N",
        ],
        &[
            "--youngs",
            "2e11",
            "--poisson",
            "-1",
            "--density",
            "7800",
            "--diameter",
            "4mm",
            "--peak-force",
            "1N",
        ],
        &[
            "--youngs",
            "2e11",
            "--poisson",
            "0.7",
            "--density",
            "7800",
            "--diameter",
            "4mm",
            "--peak-force",
            "1N",
        ],
        &[
            "--youngs",
            "2e11",
            "--poisson",
            "0.3",
            "--diameter",
            "4mm",
            "--peak-force",
            "1N",
        ],
        &[
            "--material",
            "steel",
            "--diameter",
            "4mm",
            "--peak-force",
            "1N",
            "--wave-speed",
            "300m/s",
        ],
        &["--material", "steel", "--diameter", "4mm"],
        &[
            "--material",
            "unobtainium",
            "--diameter",
            "4mm",
            "--peak-force",
            "1N",
        ],
        &[
            "--material",
            "steel",
            "--diameter",
            "4furlong",
            "--peak-force",
            "1N",
        ],
        &[
            "--material",
            "steel",
            "--diameter",
            "10N",
            "--peak-force",
            "1N",
        ],
        &[
            "--material",
            "steel",
            "--diameter",
            "4mm",
            "--peak-force",
            "1N",
            "--digits",
            "0",
        ],
        &[
            "--material",
            "steel",
            "--diameter",
            "4mm",
            "--peak-force",
            "1N",
            "--stiffness",
            "1e9",
            "--exponent",
            "1",
        ],
        &[
            "--material",
            "steel",
            "--diameter",
            "4mm",
            "--peak-force",
            "1e300N",
        ],
    ];
    for args in cases {
        let o = solitary(args);
        assert_eq!(o.status.code(), Some(2), "{args:?}: {}", stderr(&o));
        let err = stderr(&o);
        assert_eq!(err.trim_end().lines().count(), 1, "{args:?}: {err}");
        assert!(
            err.starts_with("solitary: ") && !err.contains("panicked"),
            "{err}"
        );
        assert!(o.stdout.is_empty(), "{args:?}");
    }
    let o = solitary(&[
        "--material",
        "unobtainium",
        "--diameter",
        "4mm",
        "--peak-force",
        "1N",
    ]);
    for known in ["steel", "brass", "tungsten carbide", "ptfe", "nylon"] {
        assert!(stderr(&o).contains(known), "{}", stderr(&o));
    }
}

#[test]
fn the_material_table_lists_every_source() {
    let o = solitary(&["materials"]);
    assert!(o.status.success());
    let text = String::from_utf8(o.stdout).unwrap();
    for needle in ["chrome steel", "Callister", "Dowling", "MakeItFrom"] {
        assert!(text.contains(needle), "{needle}");
    }
}
