//! `wave(n, digits=D)`: the multiprecision wave, its values as `decimal.Decimal`.
//!
//! Every number that leaves here in high precision is built by `Decimal` from the library's
//! own decimal string (`Float::to_decimal`), never through a float.

use pyo3::prelude::*;
use pyo3::sync::PyOnceLock;
use pyo3::types::{PyFloat, PyInt, PyList, PyString, PyType};
use solitary::bignum::float::Float;
use solitary::bignum::{Int, Rat};
use solitary::numeric::wave::precise::{MAX_DIGITS, PreciseOptions, PreciseWave as Exact};

use crate::args;
use crate::errors::{self, input_error};
use crate::json;

/// Digits computed without `force=True` (as `solitary wave --digits`).
pub const DIGITS_WITHOUT_FORCE: usize = 50;
/// The most times one call of `at` evaluates (as `solitary wave --t`).
pub const MAX_TIMES: usize = 10_000;
/// The longest decimal accepted for a time or an exponent, and its largest power of ten:
/// beyond them parsing alone could take unbounded time and memory.
const MAX_TEXT: usize = 1100;
const MAX_DECIMAL_EXPONENT: i64 = 400;
/// The most bits in the numerator or denominator of a `Fraction` given as a time or `n`.
const MAX_FRACTION_BITS: u64 = 4000;
/// Times evaluated between checks for Ctrl-C.
const BLOCK: usize = 16;

static DECIMAL: PyOnceLock<Py<PyType>> = PyOnceLock::new();
static FRACTION: PyOnceLock<Py<PyType>> = PyOnceLock::new();

fn decimal<'py>(py: Python<'py>, text: &str) -> PyResult<Bound<'py, PyAny>> {
    DECIMAL.import(py, "decimal", "Decimal")?.call1((text,))
}

/// Rough wall time of the multiprecision core at `digits` (as the command line estimates it).
fn estimated_seconds(digits: usize) -> f64 {
    2.0 * (digits as f64 / 32.0).powi(3)
}

/// `digits`, checked against the limits before any work.
pub fn digits(py: Python<'_>, value: &Int, force: bool) -> PyResult<usize> {
    let d = args::count(py, "digits", value)?;
    if !(1..=MAX_DIGITS).contains(&d) {
        return Err(input_error(
            py,
            format!("digits must be from 1 to {MAX_DIGITS}, got {value}"),
        ));
    }
    if d > DIGITS_WITHOUT_FORCE && !force {
        return Err(input_error(
            py,
            format!(
                "digits={d} would take about {:.0e} s; the limit without force=True is {DIGITS_WITHOUT_FORCE}",
                estimated_seconds(d)
            ),
        ));
    }
    Ok(d)
}

/// A decimal string within [`MAX_TEXT`] characters and powers of ten up to
/// [`MAX_DECIMAL_EXPONENT`], and its `f64`.
fn bounded_decimal(py: Python<'_>, what: &str, text: &str) -> PyResult<f64> {
    let text = text.trim();
    let bad = || {
        input_error(
            py,
            format!("{what} must be a finite decimal number, got '{text}'"),
        )
    };
    if text.len() > MAX_TEXT {
        return Err(input_error(
            py,
            format!("{what} has more than {MAX_TEXT} characters"),
        ));
    }
    if let Some((_, exponent)) = text.split_once(['e', 'E']) {
        let e: i64 = exponent.parse().map_err(|_| bad())?;
        if e.abs() > MAX_DECIMAL_EXPONENT {
            return Err(input_error(
                py,
                format!("{what} has a power of ten beyond 1e±{MAX_DECIMAL_EXPONENT}: '{text}'"),
            ));
        }
    }
    match text.parse::<f64>() {
        Ok(x) if x.is_finite() => Ok(x),
        _ => Err(bad()),
    }
}

/// A `Fraction` as a rational of bounded size.
fn bounded_fraction(py: Python<'_>, what: &str, x: &Bound<'_, PyAny>) -> PyResult<Rat> {
    let r: Rat = x.extract()?;
    if r.numer().bits() > MAX_FRACTION_BITS || r.denom().bits() > MAX_FRACTION_BITS {
        return Err(input_error(
            py,
            format!("{what} is a Fraction of more than {MAX_FRACTION_BITS} bits"),
        ));
    }
    Ok(r)
}

/// How a number was given: exactly as a decimal or a fraction, or as a binary float.
enum Given {
    Text(String),
    Fraction(Rat),
    Binary(f64),
}

fn given(py: Python<'_>, what: &str, x: &Bound<'_, PyAny>) -> PyResult<Given> {
    let fraction = FRACTION.import(py, "fractions", "Fraction")?;
    let is_decimal = x.is_instance(DECIMAL.import(py, "decimal", "Decimal")?)?;
    if x.is_instance_of::<PyString>() || is_decimal {
        let text = x.str()?.to_string();
        bounded_decimal(py, what, &text)?;
        Ok(Given::Text(text.trim().to_string()))
    } else if x.is_instance(fraction)? {
        Ok(Given::Fraction(bounded_fraction(py, what, x)?))
    } else {
        let value: f64 = x.extract()?;
        if !value.is_finite() {
            return Err(input_error(
                py,
                format!("{what} must be finite, got {value}"),
            ));
        }
        Ok(Given::Binary(value))
    }
}

/// `n` exactly as given: a decimal string or `Decimal` (`"1.02"` is 51/50, not the nearest
/// double), a `Fraction`, or a float's binary value.
pub fn exponent(py: Python<'_>, n: &Bound<'_, PyAny>) -> PyResult<Rat> {
    match given(py, "n", n)? {
        Given::Text(text) => {
            let fraction = FRACTION.import(py, "fractions", "Fraction")?;
            fraction.call1((text,))?.extract()
        }
        Given::Fraction(r) => Ok(r),
        Given::Binary(x) => {
            Rat::from_float(x).ok_or_else(|| input_error(py, format!("n must be finite, got {x}")))
        }
    }
}

/// A time in the working precision (a decimal such as `"0.1"` is not a double).
fn time(py: Python<'_>, t: &Bound<'_, PyAny>, bits: usize) -> PyResult<Float> {
    Ok(match given(py, "a time", t)? {
        Given::Text(text) => Float::parse(&text, bits)
            .ok_or_else(|| input_error(py, format!("'{text}' is not a number")))?,
        Given::Fraction(r) => Float::from_rat(&r, bits),
        Given::Binary(x) => Float::from_f64(x, bits),
    })
}

/// The solitary wave to ``digits`` significant digits: returned by
/// ``solitary.wave(n, digits=D)``.
///
/// The summary quantities are :class:`decimal.Decimal` with ``digits`` significant digits;
/// ``accuracy`` holds the measured residuals and the agreement of two grids (and, with a
/// far field, of two marches), all relative to the peak of what they measure. ``at(t)``
/// gives the values at any times within ``domain``.
#[pyclass(module = "solitary", name = "PreciseWave", frozen)]
pub struct PreciseWave {
    wave: Exact,
}

#[pymethods]
impl PreciseWave {
    /// The force exponent (the nearest float to the exact value solved for).
    #[getter]
    fn n(&self) -> f64 {
        self.wave.n()
    }

    /// The significant digits asked for.
    #[getter]
    fn digits(&self) -> usize {
        self.wave.digits()
    }

    /// The working precision, in bits.
    #[getter]
    fn bits(&self) -> usize {
        self.wave.bits()
    }

    /// The largest ``|t|`` at which ``at`` has values (the core's, or the far field's end
    /// when ``reach`` asked for one).
    #[getter]
    fn domain(&self) -> f64 {
        self.wave.domain()
    }

    /// The delay between balls (1: the multiprecision wave is not rescaled).
    #[getter]
    fn delay(&self) -> f64 {
        1.0
    }

    /// v(0), the largest velocity.
    #[getter]
    fn peak_velocity<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        self.decimal(py, self.wave.peak_velocity())
    }

    /// The largest compression, R(-1/2).
    #[getter]
    fn peak_compression<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        self.decimal(py, self.wave.peak_compression())
    }

    /// The integral of v dt.
    #[getter]
    fn momentum<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        self.decimal(py, self.wave.momentum())
    }

    /// The integral of v^2/2 dt.
    #[getter]
    fn kinetic_energy<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        self.decimal(py, self.wave.kinetic_energy())
    }

    /// The integral of R^(n+1)/(n+1) dt.
    #[getter]
    fn potential_energy<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        self.decimal(py, self.wave.potential_energy())
    }

    /// The larger of ``accuracy["fixed_point"]`` and ``accuracy["equation"]`` (a float).
    #[getter]
    fn residual(&self) -> f64 {
        let a = self.wave.accuracy();
        a.fixed_point.max(a.equation)
    }

    /// ``{"fixed_point", "equation", "grid_agreement", "newton_steps", "edge_agreement",
    /// "overlap"}`` as in ``solitary wave --digits D --format json`` (the last two None
    /// without a far field).
    #[getter]
    fn accuracy<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        json::to_python(py, &self.wave.accuracy())
    }

    /// The two grids solved on (``points``, ``per_half_delay``, ``spacing``, ``length``):
    /// the check grid, and the one the values come from.
    #[getter]
    fn grids<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        json::to_python(py, &self.wave.grids())
    }

    /// The wave at the times ``t``: a number (float, int, ``Decimal``, ``Fraction`` or a
    /// decimal string such as ``"0.1"``, taken exactly) or a sequence of them, at most 10000,
    /// each within ``domain``.
    ///
    /// Returns a :class:`PreciseSample` whose ``t``, ``v``, ``compression``, ``force`` and
    /// ``ln_v`` are lists of :class:`decimal.Decimal` (single Decimals for a single time),
    /// each with ``digits`` significant digits, relative accuracy about ``10^-digits`` at
    /// every time (``ln_v`` also where ``v`` is far below the range of floats).
    fn at(&self, py: Python<'_>, t: &Bound<'_, PyAny>) -> PyResult<PreciseSample> {
        let bits = self.wave.bits();
        let scalar = t.is_instance_of::<PyString>()
            || t.is_instance_of::<PyFloat>()
            || t.is_instance_of::<PyInt>()
            || t.is_instance(DECIMAL.import(py, "decimal", "Decimal")?)?
            || t.is_instance(FRACTION.import(py, "fractions", "Fraction")?)?
            || t.getattr_opt("ndim")?
                .is_some_and(|d| d.extract::<usize>().ok() == Some(0));
        let mut times = Vec::new();
        if scalar {
            times.push(time(py, t, bits)?);
        } else {
            for item in t.try_iter()? {
                if times.len() == MAX_TIMES {
                    return Err(input_error(
                        py,
                        format!(
                            "the multiprecision wave evaluates at most {MAX_TIMES} times per call"
                        ),
                    ));
                }
                times.push(time(py, &item?, bits)?);
            }
        }
        let digits = self.wave.digits();
        let mut rows: Vec<[String; 5]> = Vec::with_capacity(times.len());
        for block in times.chunks(BLOCK) {
            py.check_signals()?;
            let part = py
                .detach(|| {
                    block
                        .iter()
                        .map(|t| -> solitary::error::Result<[String; 5]> {
                            let w = &self.wave;
                            let ln_v = w.ln_velocity_at(t)?;
                            let ln_r = w.ln_compression_at(t)?;
                            Ok([
                                t.to_decimal(digits),
                                ln_v.exp().to_decimal(digits),
                                ln_r.exp().to_decimal(digits),
                                w.force_at(t)?.to_decimal(digits),
                                ln_v.to_decimal(digits),
                            ])
                        })
                        .collect::<solitary::error::Result<Vec<_>>>()
                })
                .map_err(|e| errors::to_py(py, &e))?;
            rows.extend(part);
        }
        let column = |i: usize| -> PyResult<Py<PyAny>> {
            if scalar {
                return Ok(decimal(py, &rows[0][i])?.unbind());
            }
            let list = PyList::empty(py);
            for row in &rows {
                list.append(decimal(py, &row[i])?)?;
            }
            Ok(list.into_any().unbind())
        };
        Ok(PreciseSample {
            t: column(0)?,
            v: column(1)?,
            compression: column(2)?,
            force: column(3)?,
            ln_v: column(4)?,
        })
    }

    fn __repr__(&self) -> String {
        format!(
            "PreciseWave(n={:?}, digits={}, peak_velocity={}, residual={:.1e})",
            self.wave.n(),
            self.wave.digits(),
            self.wave.peak_velocity().to_decimal(self.wave.digits()),
            self.residual()
        )
    }
}

impl PreciseWave {
    fn decimal<'py>(&self, py: Python<'py>, x: &Float) -> PyResult<Bound<'py, PyAny>> {
        decimal(py, &x.to_decimal(self.wave.digits()))
    }
}

/// The multiprecision wave at given times: ``t``, ``v``, ``compression`` (R(t)), ``force``
/// (R(t)^n) and ``ln_v``, as lists of :class:`decimal.Decimal` (single Decimals for a
/// single time).
#[pyclass(module = "solitary", name = "PreciseSample", frozen, get_all)]
pub struct PreciseSample {
    t: Py<PyAny>,
    v: Py<PyAny>,
    compression: Py<PyAny>,
    force: Py<PyAny>,
    ln_v: Py<PyAny>,
}

#[pymethods]
impl PreciseSample {
    fn __repr__(&self, py: Python<'_>) -> PyResult<String> {
        Ok(format!(
            "PreciseSample(t={}, v={}, compression={}, force={}, ln_v={})",
            self.t.bind(py).repr()?,
            self.v.bind(py).repr()?,
            self.compression.bind(py).repr()?,
            self.force.bind(py).repr()?,
            self.ln_v.bind(py).repr()?
        ))
    }
}

/// The multiprecision wave for the exact exponent `n`, solved with the interpreter released.
pub fn solve(py: Python<'_>, n: &Rat, digits: usize, reach: f64) -> PyResult<PreciseWave> {
    if !(reach.is_finite() && reach >= 0.0) {
        return Err(input_error(
            py,
            format!("reach must be a finite number from 0 up, got {reach}"),
        ));
    }
    let options = PreciseOptions { digits, reach };
    let wave = py
        .detach(|| Exact::solve_rational(n, &options))
        .map_err(|e| errors::to_py(py, &e))?;
    Ok(PreciseWave { wave })
}
