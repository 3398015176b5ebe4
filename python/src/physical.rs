//! `physical`: the wave in a chain of real beads, in SI units, as `solitary physical
//! --format json` reports it.

use pyo3::exceptions::PyTypeError;
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyString};
use solitary::bignum::Int;
use solitary::physical::units::{self, Quantity};
use solitary::physical::{Amplitude, Beads, Chain, Law, Request, compute};

use crate::args;
use crate::errors::{self, input_error, warn_accuracy};
use crate::json::to_python;

/// A quantity as a number in SI units or a string with its unit (`"4.76mm"`, `"200GPa"`).
fn quantity(
    py: Python<'_>,
    what: &str,
    value: Option<&Bound<'_, PyAny>>,
    q: Quantity,
) -> PyResult<Option<f64>> {
    let Some(value) = value else {
        return Ok(None);
    };
    if let Ok(text) = value.cast::<PyString>() {
        let text = text.to_cow()?;
        return units::parse(&text, q)
            .map(Some)
            .map_err(|e| errors::to_py(py, &e.into()));
    }
    value.extract::<f64>().map(Some).map_err(|_| {
        PyTypeError::new_err(format!(
            "{what} must be a number in SI units or a string with a unit"
        ))
    })
}

/// The solitary wave in a chain of real beads, in SI units: the exact wave and Nesterenko's
/// compacton side by side, as ``solitary physical`` (same keyword arguments; quantities as
/// numbers in SI units or strings with units, ``"4.76mm"``, ``"10N"``, ``"200GPa"``,
/// ``"7.8g/cm^3"``).
///
/// Parameters
/// ----------
/// material : str, optional
///     Bead material from the table (not with ``youngs``, ``poisson``, ``density``).
/// youngs, poisson, density : optional
///     Young's modulus, Poisson's ratio and density of the beads instead.
/// diameter, radius : optional
///     The bead size (exactly one).
/// stiffness, exponent : optional
///     A contact law ``F = k x^N`` instead of Hertz's (both; k in N/m^N).
/// peak_force, peak_velocity, peak_overlap, wave_speed, striker_velocity : optional
///     The amplitude (exactly one); ``striker_velocity`` simulates a bead of the same kind
///     striking the chain.
/// digits : int
///     Significant digits of the constants (1 to 1000): up to about 15 from the
///     double-precision wave, beyond from the multiprecision wave (about 0.6 s at 30 digits,
///     2 s at 50, growing like the cube of the digits; n from 1.01 to 20).
/// force : bool
///     Allow more than 50 digits.
///
/// Returns
/// -------
/// dict
///     The fields of ``solitary physical --format json`` (SI units).
///
/// Warns
/// -----
/// solitary.AccuracyWarning
///     For each of the report's ``warnings`` (where the model is stretched), and when fewer
///     digits than asked can be stood behind.
/// Digits computed without ``force``, as on the command line.
const DIGITS_WITHOUT_FORCE: usize = 50;

#[pyfunction]
#[pyo3(signature = (*, material = None, youngs = None, poisson = None, density = None, diameter = None, radius = None, stiffness = None, exponent = None, peak_force = None, peak_velocity = None, peak_overlap = None, wave_speed = None, striker_velocity = None, digits = Int::from(6), force = false),
    text_signature = "(*, material=None, youngs=None, poisson=None, density=None, diameter=None, radius=None, stiffness=None, exponent=None, peak_force=None, peak_velocity=None, peak_overlap=None, wave_speed=None, striker_velocity=None, digits=6, force=False)")]
#[allow(clippy::too_many_arguments)]
pub fn physical<'py>(
    py: Python<'py>,
    material: Option<&str>,
    youngs: Option<Bound<'py, PyAny>>,
    poisson: Option<f64>,
    density: Option<Bound<'py, PyAny>>,
    diameter: Option<Bound<'py, PyAny>>,
    radius: Option<Bound<'py, PyAny>>,
    stiffness: Option<Bound<'py, PyAny>>,
    exponent: Option<f64>,
    peak_force: Option<Bound<'py, PyAny>>,
    peak_velocity: Option<Bound<'py, PyAny>>,
    peak_overlap: Option<Bound<'py, PyAny>>,
    wave_speed: Option<Bound<'py, PyAny>>,
    striker_velocity: Option<Bound<'py, PyAny>>,
    digits: Int,
    force: bool,
) -> PyResult<Bound<'py, PyDict>> {
    let lib = |e: solitary::error::Error| errors::to_py(py, &e);
    let diameter = match (
        quantity(py, "diameter", diameter.as_ref(), Quantity::Length)?,
        quantity(py, "radius", radius.as_ref(), Quantity::Length)?,
    ) {
        (Some(d), None) => d,
        (None, Some(r)) => 2.0 * r,
        _ => {
            return Err(input_error(
                py,
                "give the diameter or the radius (one of them)",
            ));
        }
    };
    let beads = Beads::resolve(
        material,
        quantity(py, "youngs", youngs.as_ref(), Quantity::Pressure)?,
        poisson,
        quantity(py, "density", density.as_ref(), Quantity::Density)?,
        diameter,
    )
    .map_err(|e| lib(e.into()))?;
    let law = match (stiffness.as_ref(), exponent) {
        (Some(k), Some(exponent)) => Law::Power {
            stiffness: quantity(py, "stiffness", Some(k), Quantity::Stiffness { exponent })?
                .unwrap_or_default(),
            exponent,
        },
        (None, None) => Law::Hertz,
        _ => return Err(input_error(py, "give stiffness and exponent together")),
    };
    let amplitudes = [
        quantity(py, "peak_force", peak_force.as_ref(), Quantity::Force)?.map(Amplitude::PeakForce),
        quantity(py, "peak_velocity", peak_velocity.as_ref(), Quantity::Speed)?
            .map(Amplitude::PeakVelocity),
        quantity(py, "peak_overlap", peak_overlap.as_ref(), Quantity::Length)?
            .map(Amplitude::PeakOverlap),
        quantity(py, "wave_speed", wave_speed.as_ref(), Quantity::Speed)?.map(Amplitude::WaveSpeed),
        quantity(
            py,
            "striker_velocity",
            striker_velocity.as_ref(),
            Quantity::Speed,
        )?
        .map(Amplitude::StrikerVelocity),
    ];
    let mut given = amplitudes.into_iter().flatten();
    let (Some(amplitude), None) = (given.next(), given.next()) else {
        return Err(input_error(
            py,
            "give one amplitude: peak_force, peak_velocity, peak_overlap, wave_speed or striker_velocity",
        ));
    };
    let digits = args::count(py, "the digits", &digits)?;
    if digits > DIGITS_WITHOUT_FORCE && digits <= solitary::physical::MAX_DIGITS && !force {
        return Err(input_error(
            py,
            format!(
                "more than {DIGITS_WITHOUT_FORCE} digits only with force=True (the cost grows like the cube of the digits)"
            ),
        ));
    }
    let request = Request {
        chain: Chain::new(beads, law).map_err(|e| lib(e.into()))?,
        amplitude,
        digits,
    };
    let report = py.detach(|| compute(&request)).map_err(lib)?;
    let shown = report
        .constants
        .digits
        .min(report.constants.digits_available);
    if shown < report.constants.digits {
        warn_accuracy(
            py,
            &format!(
                "constants to {shown} digits, not {}: no more can be stood behind",
                report.constants.digits
            ),
        )?;
    }
    for warning in &report.warnings {
        warn_accuracy(py, warning)?;
    }
    Ok(to_python(py, &report)?.cast_into::<PyDict>()?)
}
