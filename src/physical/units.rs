//! Numbers with SI units: `4.76mm`, `10 N`, `0.5m/s`, `200GPa`, `7.8 g/cm^3`, `1.2e10 N/m^1.5`,
//! or a plain number in SI base units.
//!
//! A unit is a product of symbols, each optionally raised to a power (`m^3`, `m^1.5`, `m³`, or
//! digits right after the symbol as engineers write it, `kg/m3`) and
//! divided by with `/` (`kg/m^3`, `N/m^1.5`); `*`, `·` or a space multiply (`N s`). The symbols
//! are `m`, `g`, `s`, `N`, `Pa`, `J`, each with an optional SI prefix (`f p n u µ m c k M G T`).
//! Symbols are case-sensitive, as in SI (`mPa` is a millipascal, `MPa` a megapascal).

use super::PhysicalError;

/// What a number measures, which fixes the units it may carry.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Quantity {
    Length,
    Mass,
    Time,
    Speed,
    Force,
    Pressure,
    Density,
    Energy,
    Momentum,
    /// The constant `k` of a contact force `k x^exponent`, in N/m^exponent.
    Stiffness {
        exponent: f64,
    },
}

/// Exponents of kilogram, metre and second.
type Dimension = [f64; 3];

impl Quantity {
    /// The quantity with its article, for messages: `a length`.
    pub fn name(self) -> &'static str {
        match self {
            Quantity::Length => "a length",
            Quantity::Mass => "a mass",
            Quantity::Time => "a time",
            Quantity::Speed => "a speed",
            Quantity::Force => "a force",
            Quantity::Pressure => "a modulus",
            Quantity::Density => "a density",
            Quantity::Energy => "an energy",
            Quantity::Momentum => "a momentum",
            Quantity::Stiffness { .. } => "a contact stiffness",
        }
    }

    fn dimension(self) -> Dimension {
        match self {
            Quantity::Length => [0.0, 1.0, 0.0],
            Quantity::Mass => [1.0, 0.0, 0.0],
            Quantity::Time => [0.0, 0.0, 1.0],
            Quantity::Speed => [0.0, 1.0, -1.0],
            Quantity::Force => [1.0, 1.0, -2.0],
            Quantity::Pressure => [1.0, -1.0, -2.0],
            Quantity::Density => [1.0, -3.0, 0.0],
            Quantity::Energy => [1.0, 2.0, -2.0],
            Quantity::Momentum => [1.0, 1.0, -1.0],
            Quantity::Stiffness { exponent } => [1.0, 1.0 - exponent, -2.0],
        }
    }

    /// The unit printed for this quantity (before any prefix).
    pub fn unit(self) -> String {
        match self {
            Quantity::Length => "m".into(),
            Quantity::Mass => "g".into(),
            Quantity::Time => "s".into(),
            Quantity::Speed => "m/s".into(),
            Quantity::Force => "N".into(),
            Quantity::Pressure => "Pa".into(),
            Quantity::Density => "kg/m^3".into(),
            Quantity::Energy => "J".into(),
            Quantity::Momentum => "N s".into(),
            Quantity::Stiffness { exponent } => format!("N/m^{exponent}"),
        }
    }

    fn examples(self) -> String {
        match self {
            Quantity::Length => "m, mm, um, ...".into(),
            Quantity::Mass => "kg, g, mg, ...".into(),
            Quantity::Time => "s, ms, us, ...".into(),
            Quantity::Speed => "m/s, mm/s, km/s".into(),
            Quantity::Force => "N, mN, kN, ...".into(),
            Quantity::Pressure => "Pa, MPa, GPa, ...".into(),
            Quantity::Density => "kg/m^3, g/cm^3".into(),
            Quantity::Energy => "J, mJ, uJ, ...".into(),
            Quantity::Momentum => "N s, kg m/s".into(),
            Quantity::Stiffness { .. } => self.unit(),
        }
    }

    /// Whether printing puts an SI prefix in front of [`Quantity::unit`] (speeds read best in
    /// m/s, densities in kg/m^3).
    fn prefixed(self) -> bool {
        !matches!(
            self,
            Quantity::Speed | Quantity::Density | Quantity::Stiffness { .. }
        )
    }
}

/// `text` as a value of `quantity` in SI base units (kg, m, s).
pub fn parse(text: &str, quantity: Quantity) -> Result<f64, PhysicalError> {
    let trimmed = text.trim();
    let (number, length) = leading_number(trimmed).ok_or_else(|| PhysicalError::NotANumber {
        text: text.to_string(),
    })?;
    let unit = trimmed[length..].trim();
    if unit.is_empty() {
        return Ok(number);
    }
    let (decade, dimension) = parse_unit(unit).ok_or_else(|| PhysicalError::UnknownUnit {
        text: text.to_string(),
        unit: unit.to_string(),
        quantity: quantity.name(),
        expected: quantity.examples(),
    })?;
    let wanted = quantity.dimension();
    if dimension
        .iter()
        .zip(wanted)
        .any(|(a, b)| (a - b).abs() > 1e-9)
    {
        return Err(PhysicalError::WrongUnit {
            text: text.to_string(),
            quantity: quantity.name(),
            expected: quantity.examples(),
        });
    }
    Ok(scaled(&trimmed[..length], number, decade))
}

/// `number` (written `text`) times `10^decade`. An integer `decade` is added to the decimal
/// exponent and the result read from the text, so that `4.76mm` is the double nearest
/// 0.00476, as `0.00476` is.
fn scaled(text: &str, number: f64, decade: f64) -> f64 {
    if decade.fract() == 0.0 && decade.abs() < 1000.0 {
        let (mantissa, exponent) = match text.find(['e', 'E']) {
            Some(i) => (&text[..i], text[i + 1..].parse::<i64>().unwrap_or(0)),
            None => (text, 0),
        };
        if let Ok(x) = format!("{mantissa}e{}", exponent + decade as i64).parse() {
            return x;
        }
    }
    number * 10f64.powf(decade)
}

/// `value` (SI) to `digits` significant digits (trailing zeros dropped) and its unit, with an
/// SI prefix where the quantity takes one: `4.76 mm`, `21.3 µs`, `569.8 m/s`.
pub fn format(value: f64, quantity: Quantity, digits: usize) -> String {
    let digits = digits.max(1);
    let unit = quantity.unit();
    // Masses are printed in grams, so that the prefix is the usual one (mg, not µkg).
    let value = if quantity == Quantity::Mass {
        value * 1e3
    } else {
        value
    };
    if value == 0.0 || !value.is_finite() {
        return format!("{value} {unit}");
    }
    if !quantity.prefixed() {
        return format!("{} {unit}", trim(&significant(value, digits)));
    }
    let mut power = (value.abs().log10() / 3.0).floor() as i32 * 3;
    if !(MIN_PREFIX..=MAX_PREFIX).contains(&power) {
        return format!("{} {unit}", trim(&format!("{value:.*e}", digits - 1)));
    }
    loop {
        let mantissa = value / 10f64.powi(power);
        let text = fixed(mantissa, digits);
        // Rounding can carry 999.96 up to 1000.0: move to the next prefix then.
        if text.trim_start_matches('-').starts_with("1000") && power < MAX_PREFIX {
            power += 3;
            continue;
        }
        return format!("{} {}{unit}", trim(&text), prefix_symbol(power));
    }
}

/// `text` without the trailing zeros of its fraction (`10.00` to `10`, `1.20e9` to `1.2e9`).
fn trim(text: &str) -> String {
    let (mantissa, exponent) = text.split_at(text.find('e').unwrap_or(text.len()));
    let mantissa = if mantissa.contains('.') {
        mantissa.trim_end_matches('0').trim_end_matches('.')
    } else {
        mantissa
    };
    format!("{mantissa}{exponent}")
}

const MIN_PREFIX: i32 = -15;
const MAX_PREFIX: i32 = 12;

/// `x` in `[1, 1000)` (in magnitude) to `digits` significant digits, in plain decimals.
fn fixed(x: f64, digits: usize) -> String {
    let before = (x.abs().log10().floor() as i32 + 1).max(1) as usize;
    let decimals = digits.saturating_sub(before);
    format!("{x:.decimals$}")
}

/// `x` to `digits` significant digits, plain for moderate magnitudes, else scientific.
fn significant(x: f64, digits: usize) -> String {
    let exponent = x.abs().log10().floor() as i32;
    if (-3..6).contains(&exponent) {
        let decimals = (digits as i32 - 1 - exponent).max(0) as usize;
        format!("{x:.decimals$}")
    } else {
        format!("{x:.*e}", digits - 1)
    }
}

fn prefix_symbol(power: i32) -> &'static str {
    PREFIXES
        .iter()
        .find(|(_, p)| *p == power)
        .map_or("", |(s, _)| s)
}

/// SI prefixes; the first of each power is the one printed.
const PREFIXES: &[(&str, i32)] = &[
    ("f", -15),
    ("p", -12),
    ("n", -9),
    ("µ", -6),
    ("u", -6),
    ("μ", -6),
    ("m", -3),
    ("c", -2),
    ("", 0),
    ("k", 3),
    ("M", 6),
    ("G", 9),
    ("T", 12),
];

/// Unit symbols: the power of ten to SI base units, and the dimension.
const SYMBOLS: &[(&str, i32, Dimension)] = &[
    ("m", 0, [0.0, 1.0, 0.0]),
    ("g", -3, [1.0, 0.0, 0.0]),
    ("s", 0, [0.0, 0.0, 1.0]),
    ("N", 0, [1.0, 1.0, -2.0]),
    ("Pa", 0, [1.0, -1.0, -2.0]),
    ("J", 0, [1.0, 2.0, -2.0]),
];

/// The decimal number at the start of `s` and its length in bytes.
fn leading_number(s: &str) -> Option<(f64, usize)> {
    let b = s.as_bytes();
    let digits = |mut i: usize| {
        while i < b.len() && b[i].is_ascii_digit() {
            i += 1;
        }
        i
    };
    let mut i = usize::from(matches!(b.first(), Some(b'+' | b'-')));
    let start = i;
    i = digits(i);
    let whole = i > start;
    let mut fraction = false;
    if b.get(i) == Some(&b'.') {
        let after = digits(i + 1);
        fraction = after > i + 1;
        i = after;
    }
    if !whole && !fraction {
        return None;
    }
    if matches!(b.get(i), Some(b'e' | b'E')) {
        let mut j = i + 1;
        if matches!(b.get(j), Some(b'+' | b'-')) {
            j += 1;
        }
        if b.get(j).is_some_and(u8::is_ascii_digit) {
            i = digits(j);
        }
    }
    let value = s[..i].parse().ok()?;
    Some((value, i))
}

/// The power of ten to SI base units and the dimension of a unit expression.
fn parse_unit(unit: &str) -> Option<(f64, Dimension)> {
    let mut decade = 0.0;
    let mut dimension = [0.0; 3];
    let mut rest = unit;
    let mut divide = false;
    let mut symbols = 0;
    loop {
        rest = rest.trim_start();
        let Some(c) = rest.chars().next() else { break };
        if c == '/' || c == '*' || c == '·' {
            if c == '/' {
                if divide {
                    return None;
                }
                divide = true;
            }
            rest = &rest[c.len_utf8()..];
            continue;
        }
        let end = rest
            .char_indices()
            .find(|(_, c)| !c.is_alphabetic())
            .map_or(rest.len(), |(i, _)| i);
        if end == 0 {
            return None;
        }
        let (symbol_decade, dim) = symbol(&rest[..end])?;
        rest = &rest[end..];
        let (mut power, after) = power(rest)?;
        rest = after;
        if divide {
            power = -power;
            divide = false;
        }
        decade += f64::from(symbol_decade) * power;
        for (d, s) in dimension.iter_mut().zip(dim) {
            *d += s * power;
        }
        symbols += 1;
    }
    (symbols > 0 && !divide).then_some((decade, dimension))
}

/// A symbol with an optional prefix (`mm`, `GPa`, `kg`): its power of ten and dimension.
fn symbol(s: &str) -> Option<(i32, Dimension)> {
    let base = |s: &str| {
        SYMBOLS
            .iter()
            .find(|(b, _, _)| *b == s)
            .map(|&(_, f, d)| (f, d))
    };
    if let Some(found) = base(s) {
        return Some(found);
    }
    let first = s.chars().next()?;
    let (prefix, rest) = s.split_at(first.len_utf8());
    let (_, power) = PREFIXES
        .iter()
        .find(|(p, _)| *p == prefix && !p.is_empty())?;
    base(rest).map(|(p, d)| (p + power, d))
}

/// An optional power after a symbol (`^3`, `^-1`, `^1.5`, `²`, `³`, or unsigned digits
/// right after it, `3` in `m3`), 1 if none.
fn power(s: &str) -> Option<(f64, &str)> {
    if s.starts_with(|c: char| c.is_ascii_digit()) {
        let (value, length) = leading_number(s)?;
        return Some((value, &s[length..]));
    }
    if let Some(rest) = s.strip_prefix('^') {
        let (value, length) = leading_number(rest)?;
        return Some((value, &rest[length..]));
    }
    if let Some(rest) = s.strip_prefix('²') {
        return Some((2.0, rest));
    }
    if let Some(rest) = s.strip_prefix('³') {
        return Some((3.0, rest));
    }
    Some((1.0, s))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn close(a: f64, b: f64) -> bool {
        (a - b).abs() <= 1e-15 * b.abs()
    }

    #[test]
    fn parses_the_issues_examples_and_plain_si() {
        let cases = [
            ("4.76mm", Quantity::Length, 4.76e-3),
            ("4.76 mm", Quantity::Length, 4.76e-3),
            ("10N", Quantity::Force, 10.0),
            ("0.5m/s", Quantity::Speed, 0.5),
            ("200GPa", Quantity::Pressure, 200e9),
            ("7.8 g/cm^3", Quantity::Density, 7800.0),
            ("7800", Quantity::Density, 7800.0),
            ("7800 kg/m³", Quantity::Density, 7800.0),
            ("7800kg/m3", Quantity::Density, 7800.0),
            ("7.8 g/cm3", Quantity::Density, 7800.0),
            (
                "1.2e10 N/m1.5",
                Quantity::Stiffness { exponent: 1.5 },
                1.2e10,
            ),
            ("25 µm", Quantity::Length, 25e-6),
            ("25um", Quantity::Length, 25e-6),
            ("3 ms", Quantity::Time, 3e-3),
            (
                "1.2e10 N/m^1.5",
                Quantity::Stiffness { exponent: 1.5 },
                1.2e10,
            ),
            (
                "1.2e4 N/mm^1.5",
                Quantity::Stiffness { exponent: 1.5 },
                1.2e4 * 1e3f64.powf(1.5),
            ),
            ("2 kg m/s", Quantity::Momentum, 2.0),
            ("2 N*s", Quantity::Momentum, 2.0),
            ("-4mm", Quantity::Length, -4e-3),
            (".5 mN", Quantity::Force, 5e-4),
            ("1e-3", Quantity::Length, 1e-3),
        ];
        // Decimal prefixes are exact: the same double as the plain decimal.
        assert_eq!(parse("4.76mm", Quantity::Length).unwrap(), 0.00476);
        assert_eq!(parse("1.2e4 um", Quantity::Length).unwrap(), 0.012);
        for (text, q, want) in cases {
            let got = parse(text, q).unwrap_or_else(|e| panic!("{text}: {e}"));
            assert!(close(got, want), "{text}: {got} vs {want}");
        }
    }

    #[test]
    fn refuses_unknown_units_wrong_dimensions_and_non_numbers() {
        for text in ["4 furlong", "4 gpa", "4 mm/", "4 m//s", "4 m^", "4 Nm2"] {
            assert!(
                matches!(
                    parse(text, Quantity::Length),
                    Err(PhysicalError::UnknownUnit { .. })
                ),
                "{text}"
            );
        }
        for (text, q) in [
            ("10N", Quantity::Length),
            ("1 N/m^1.5", Quantity::Stiffness { exponent: 2.0 }),
        ] {
            assert!(
                matches!(parse(text, q), Err(PhysicalError::WrongUnit { .. })),
                "{text}"
            );
        }
        for text in ["", "mm", "abc", "inf", "nan", ".", "-"] {
            assert!(
                matches!(
                    parse(text, Quantity::Length),
                    Err(PhysicalError::NotANumber { .. })
                ),
                "{text}"
            );
        }
    }

    #[test]
    fn printing_chooses_a_prefix_and_parses_back() {
        assert_eq!(format(4.76e-3, Quantity::Length, 3), "4.76 mm");
        assert_eq!(format(569.83, Quantity::Speed, 4), "569.8 m/s");
        assert_eq!(format(2.13e-5, Quantity::Time, 3), "21.3 µs");
        assert_eq!(format(4.4e-4, Quantity::Mass, 2), "440 mg");
        assert_eq!(format(0.99996, Quantity::Force, 4), "1 N");
        assert_eq!(format(999.96e-6, Quantity::Force, 4), "1 mN");
        assert_eq!(format(10.0, Quantity::Force, 5), "10 N");
        assert_eq!(format(7850.0, Quantity::Density, 4), "7850 kg/m^3");
        assert_eq!(
            format(1.2e10, Quantity::Stiffness { exponent: 1.5 }, 5),
            "1.2e10 N/m^1.5"
        );
        let quantities = [
            Quantity::Length,
            Quantity::Time,
            Quantity::Speed,
            Quantity::Force,
            Quantity::Pressure,
            Quantity::Energy,
            Quantity::Momentum,
            Quantity::Mass,
            Quantity::Density,
        ];
        let mut x = 1.234567e-14;
        while x < 1e14 {
            for q in quantities {
                let text = format(x, q, 6);
                let back = parse(&text, q).unwrap_or_else(|e| panic!("{text}: {e}"));
                assert!((back / x - 1.0).abs() < 1e-5, "{x} -> {text} -> {back}");
            }
            x *= 7.3;
        }
    }
}
