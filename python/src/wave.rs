//! `wave`: the exact travelling wave as a Python object.

use pyo3::prelude::*;
use pyo3::types::PyDict;
use solitary::bignum::Int;
use solitary::numeric::wave::{Scaled, Wave as Exact, solve};

use crate::args::{self, Times};
use crate::arrays::{par_map, shaped, vector};
use crate::errors::{self, computation_error, input_error};
use crate::precise;

/// The solitary wave for one force exponent, from the advance-delay equation (no
/// asymptotics): returned by :func:`solitary.wave`.
///
/// Scalars are floats; ``t``, ``v``, ``compression`` and ``force`` are float64 arrays on the
/// solver's grid (a new array at each access). ``at(t)`` interpolates at any times.
#[pyclass(module = "solitary", name = "Wave", frozen)]
pub struct Wave {
    wave: Exact,
    /// The time scale: the delay between balls is `1 / alpha`.
    alpha: f64,
}

impl Wave {
    fn scaled(&self, py: Python<'_>) -> PyResult<Scaled<'_>> {
        self.wave
            .scaled(self.alpha)
            .map_err(|e| errors::to_py(py, &e))
    }

    /// The compression at the profile's times: the solver's grid values, scaled as
    /// [`Scaled`] scales them (`alpha^(2/(n-1))`), without interpolating.
    fn grid_compression(&self) -> Vec<f64> {
        let n = self.wave.n();
        let factor = (2.0 / (n - 1.0) * self.alpha.ln()).exp();
        self.wave.compression().iter().map(|r| factor * r).collect()
    }
}

#[pymethods]
impl Wave {
    /// The force exponent n.
    #[getter]
    fn n(&self) -> f64 {
        self.wave.n()
    }

    /// The delay between successive balls.
    #[getter]
    fn delay(&self) -> f64 {
        1.0 / self.alpha
    }

    /// v(0), the largest velocity.
    #[getter]
    fn peak_velocity(&self, py: Python<'_>) -> PyResult<f64> {
        Ok(self.scaled(py)?.peak_velocity())
    }

    /// The largest compression R = u(t + delay) - u(t), at t = -delay/2.
    #[getter]
    fn peak_compression(&self, py: Python<'_>) -> PyResult<f64> {
        Ok(self.scaled(py)?.peak_compression())
    }

    /// The integral of v dt.
    #[getter]
    fn momentum(&self, py: Python<'_>) -> PyResult<f64> {
        Ok(self.scaled(py)?.momentum())
    }

    /// The integral of v^2/2 dt.
    #[getter]
    fn kinetic_energy(&self, py: Python<'_>) -> PyResult<f64> {
        Ok(self.scaled(py)?.kinetic_energy())
    }

    /// The integral of R^(n+1)/(n+1) dt.
    #[getter]
    fn potential_energy(&self, py: Python<'_>) -> PyResult<f64> {
        Ok(self.scaled(py)?.potential_energy())
    }

    /// The larger of the two residuals in ``residuals``.
    #[getter]
    fn residual(&self) -> f64 {
        self.wave.residual().largest()
    }

    /// ``{"fixed_point": max|r - hat * r^n| / max r, "equation": max|v' - R(t)^n + R(t-1)^n| / max R^n}``.
    #[getter]
    fn residuals<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        let r = self.wave.residual();
        let d = PyDict::new(py);
        d.set_item("fixed_point", r.fixed_point)?;
        d.set_item("equation", r.equation)?;
        Ok(d)
    }

    /// ``{"potential_over_kinetic", "expected" (2/(n+1)), "relative_error"}``: the virial identity.
    #[getter]
    fn virial<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        let v = self.wave.virial();
        let d = PyDict::new(py);
        d.set_item("potential_over_kinetic", v.ratio)?;
        d.set_item("expected", v.expected)?;
        d.set_item("relative_error", v.relative_error)?;
        Ok(d)
    }

    /// Petviashvili iterations, over all grids.
    #[getter]
    fn iterations(&self) -> usize {
        self.wave.iterations()
    }

    /// ``{"points", "spacing", "length"}`` of the unit-delay grid.
    #[getter]
    fn grid<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        let g = self.wave.discretization().grid;
        let d = PyDict::new(py);
        d.set_item("points", g.points)?;
        d.set_item("spacing", g.spacing)?;
        d.set_item("length", g.length)?;
        Ok(d)
    }

    /// The times of the profile (the grid, symmetric about the crest at t = 0).
    #[getter]
    fn t<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        Ok(vector(py, self.scaled(py)?.profile().t))
    }

    /// The velocity at the times ``t``.
    #[getter]
    fn v<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        Ok(vector(py, self.scaled(py)?.profile().v))
    }

    /// The compression R(t) = u(t + delay) - u(t) at the times ``t``.
    #[getter]
    fn compression<'py>(&self, py: Python<'py>) -> Bound<'py, PyAny> {
        vector(py, self.grid_compression())
    }

    /// The contact force R(t)^n at the times ``t``.
    #[getter]
    fn force<'py>(&self, py: Python<'py>) -> Bound<'py, PyAny> {
        let n = self.wave.n();
        let force = self
            .grid_compression()
            .iter()
            .map(|r| r.max(0.0).powf(n))
            .collect();
        vector(py, force)
    }

    /// The wave at the times ``t`` (array_like, any shape, finite), by trigonometric
    /// interpolation (absolute error about 1e-16 of the peak; 0 outside the domain).
    ///
    /// Returns a :class:`Sample` with ``t``, ``v``, ``compression`` and ``force`` as float64
    /// arrays of the shape of ``t``.
    fn at<'py>(&self, py: Python<'py>, t: Times<'py>) -> PyResult<Sample> {
        let (shape, times) = args::finite_times(py, &t)?;
        let s = self.scaled(py)?;
        let (v, (r, f)): (Vec<f64>, (Vec<f64>, Vec<f64>)) = py.detach(|| {
            par_map(&times, |t| {
                let r = s.compression_at(t);
                (s.velocity_at(t), (r, r.max(0.0).powf(self.wave.n())))
            })
            .into_iter()
            .unzip()
        });
        let array = |values: Vec<f64>| shaped(py, &shape, values).map(Bound::unbind);
        Ok(Sample {
            t: array(times.into_owned())?,
            v: array(v)?,
            compression: array(r)?,
            force: array(f)?,
        })
    }

    fn __repr__(&self, py: Python<'_>) -> PyResult<String> {
        Ok(format!(
            "Wave(n={:?}, delay={:?}, peak_velocity={:?}, residual={:.1e})",
            self.n(),
            self.delay(),
            self.peak_velocity(py)?,
            self.residual()
        ))
    }
}

/// The wave at given times: ``t``, ``v``, ``compression`` (R(t)) and ``force`` (R(t)^n), as
/// float64 arrays of the shape of the times asked for (floats for a scalar time).
#[pyclass(module = "solitary", name = "Sample", frozen, get_all)]
pub struct Sample {
    t: Py<PyAny>,
    v: Py<PyAny>,
    compression: Py<PyAny>,
    force: Py<PyAny>,
}

#[pymethods]
impl Sample {
    fn __repr__(&self, py: Python<'_>) -> PyResult<String> {
        Ok(format!(
            "Sample(t={}, v={}, compression={}, force={})",
            self.t.bind(py).repr()?,
            self.v.bind(py).repr()?,
            self.compression.bind(py).repr()?,
            self.force.bind(py).repr()?
        ))
    }
}

/// The exact solitary wave: the travelling-wave solution of the chain's advance-delay equation
/// ``u''(t) = [u(t+1)-u(t)]^n - [u(t)-u(t-1)]^n``, solved spectrally (no asymptotics).
///
/// Parameters
/// ----------
/// n : float
///     The force exponent, n > 1 (the default tolerance is met for n from 1.001 to 50). With
///     ``digits``: from 1.01 to 20, taken exactly as given (a ``Decimal``, a ``Fraction`` or
///     a decimal string such as ``"1.02"``, 51/50, as ``solitary wave --n 1.02`` reads it;
///     a float is its binary value).
/// delay : float, optional
///     Scale to this delay between balls (default 1), by the scaling symmetry of Sec. II
///     (not with ``digits``).
/// peak : float, optional
///     Scale to this peak velocity instead (not with ``delay`` or ``digits``).
/// digits : int, optional
///     Solve in multiprecision to this many significant digits (as ``solitary wave
///     --digits``): from 1 to 50, up to 1000 with ``force=True`` (the cost grows like the
///     cube of the digits: about a second at 32, some hours at 500).
/// reach : float
///     With ``digits``: the largest ``|t|`` at which ``at`` will be asked for values.
///     Default 0, the core alone (``|t|`` up to where its own error leaves the digits asked:
///     ``PreciseWave.domain`` says where); beyond it the far field is marched, to
///     ``|t| = 6`` at most, which takes about 21 s at 20 digits for ``|t| = 6`` at
///     n = 3/2. Near n = 1 the core serves further (n = 1.02, 20 digits: to 19.6);
///     a reach beyond both is refused.
/// force : bool
///     Allow ``digits`` above 50.
///
/// Returns
/// -------
/// Wave or PreciseWave
///     A :class:`Wave` with ``peak_velocity``, ``peak_compression``, ``momentum``,
///     ``kinetic_energy``, ``potential_energy``, ``residual`` (floats), ``t``, ``v``,
///     ``compression``, ``force`` (arrays on the grid) and ``at(t)``; with ``digits`` a
///     :class:`PreciseWave`, whose summary values and ``at(t)`` are ``decimal.Decimal``.
///
/// Raises
/// ------
/// ValueError
///     For n out of range or not finite, a bad delay or peak, digits or reach out of
///     range, or a scaling beyond floating point.
/// solitary.ComputationError
///     If the iteration does not converge or the wave cannot be resolved.
///
/// The multiprecision solve releases the GIL but cannot be interrupted (Ctrl-C takes effect
/// when it returns).
#[pyfunction]
#[pyo3(signature = (n, *, delay = None, peak = None, digits = None, reach = 0.0, force = false))]
pub fn wave<'py>(
    py: Python<'py>,
    n: &Bound<'py, PyAny>,
    delay: Option<f64>,
    peak: Option<f64>,
    digits: Option<Int>,
    reach: f64,
    force: bool,
) -> PyResult<Bound<'py, PyAny>> {
    if delay.is_some() && peak.is_some() {
        return Err(input_error(py, "give delay or peak, not both"));
    }
    if let Some(digits) = digits {
        if delay.is_some() || peak.is_some() {
            return Err(input_error(
                py,
                "the multiprecision wave (digits) is the unit-delay wave: no delay or peak",
            ));
        }
        let digits = precise::digits(py, &digits, force)?;
        let n = precise::exponent(py, n)?;
        return Ok(Bound::new(py, precise::solve(py, &n, digits, reach)?)?.into_any());
    }
    let n: f64 = n.extract()?;
    let lib = |e: solitary::error::Error| errors::to_py(py, &e);
    let exact = py.detach(|| solve(n)).map_err(lib)?;
    if !finite(&exact) {
        return Err(computation_error(
            py,
            format!(
                "the wave for n = {n} came out with non-finite values; the solver cannot stand behind it"
            ),
        ));
    }
    let alpha = match (delay, peak) {
        (Some(d), _) => exact.with_delay(d).map_err(lib)?.alpha(),
        (_, Some(p)) => exact.with_peak_velocity(p).map_err(lib)?.alpha(),
        _ => 1.0,
    };
    Ok(Bound::new(py, Wave { wave: exact, alpha })?.into_any())
}

/// Every reported number finite: the library's solver can converge on NaN for very large `n`
/// (its residual maximum skips NaN), which must not reach the caller as a wave.
fn finite(w: &Exact) -> bool {
    let r = w.residual();
    [
        w.peak_velocity(),
        w.peak_compression(),
        w.momentum(),
        w.kinetic_energy(),
        w.potential_energy(),
        r.fixed_point,
        r.equation,
    ]
    .iter()
    .chain(&w.profile().v)
    .chain(w.compression())
    .all(|x| x.is_finite())
}
