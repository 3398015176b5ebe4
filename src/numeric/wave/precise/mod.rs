//! The exact wave to any number of digits, accurate relative to itself at every `t`.
//!
//! The double-precision [`Wave`] is good to about `1e-16` of its peak, so ahead of the crest
//! its values are round-off, and even at the crest it cannot check a series that is good to
//! 30 or 90 digits. [`PreciseWave`] computes the same wave in [`Float`] arithmetic:
//!
//! * **The core** solves `r = Lambda * r^n` on the periodic grid (see the [parent
//!   module](super)) in the working precision, by Newton steps with the double-precision
//!   Jacobian from the double-precision wave ([`newton`]), on a grid chosen for the digits
//!   asked: the spacing from the width of the spectrum of `r^n` (it decays exponentially in
//!   the wavenumber, so the resolved wavenumber grows in proportion to the digits), the
//!   domain from the double-precision leading edge (where `v` falls below the accuracy
//!   asked). The solver then checks both as the double-precision one does (the top third
//!   of the spectrum, `r` one delay inside the domain's edges) and enlarges the grid until
//!   they hold. The wave is solved on two grids, the second with 25% more nodes per delay
//!   and a 15% longer domain, and the reported values come from the second: their largest
//!   difference is [`Accuracy::grid_agreement`].
//! * **The far field** continues the core outward with the leading-edge march of
//!   [`super::edge`] (the same code) in the working precision: from where `v` is 1% of its
//!   peak, `ln v` and `ln R` as log-sum-exp integrals, so relative accuracy survives however
//!   small `v` gets. A second march with half the steps gives
//!   [`Accuracy::edge_agreement`]; the march against the core where both hold,
//!   [`Accuracy::overlap`].
//! * **Values** at any `t`: `v(t)` from the core where `v` is at least
//!   [`JOIN`] of its peak, or further out as long as the core's error leaves `digits + 2`
//!   digits relative, from the far field beyond (by symmetry, `v(t) = v(-|t|)` and
//!   `R(t) = R(-1 - t)`, so only the leading edge is marched); likewise `R`, `R^n` and `ln v`.
//!
//! ```
//! use solitary::numeric::wave::{self, precise::{PreciseOptions, PreciseWave}};
//!
//! // 32 digits at n = 3/2 in the core (values out to |t| = 1).
//! let w = PreciseWave::solve(1.5, &PreciseOptions { digits: 32, reach: 1.0 })?;
//! assert!(w.accuracy().equation < 1e-34 && w.accuracy().grid_agreement < 1e-34);
//! // The double-precision wave agrees to its own accuracy.
//! let v1 = w.velocity(1.0)?.to_f64();
//! assert!((v1 - wave::solve(1.5)?.velocity_at(1.0)).abs() < 1e-14);
//! # Ok::<(), solitary::error::Error>(())
//! ```
//!
//! Far from the crest (`reach: 4.0`, where `v(4) = 1.2207568e-10` at `n = 3/2`) the values come
//! from the far-field march, which takes minutes at 32 digits.
//!
//! # Accuracy
//!
//! The core is solved to a discretisation error of `10^-(digits + 8)` of the peak in a
//! working precision of `digits + 16` digits; where `v` is [`JOIN`] of its peak that leaves
//! `digits + 5` digits relative. The march amplifies the relative error of its start data
//! (1% of the peak: `digits + 6` digits) by about `ln v / ln v(start)`: a factor of 30 at
//! `1e-100`, 3000 at `1e-10000`. Every bound is measured, not assumed: the residuals of both
//! equations in the working precision, the two grids, the two marches and their overlap.
//!
//! # Range and cost
//!
//! `n` from [`MIN_N`] to [`MAX_N`], digits from 1 to [`MAX_DIGITS`]; the far field as deep
//! as the march converges within its node budget. At `n = 3/2`, 32 digits take about 0.3 s
//! for the core; see `cargo bench --bench wave`.

mod cosine;
mod far;
mod newton;
mod summary;
#[cfg(test)]
mod tests;

use serde::Serialize;

use super::WaveError;
use super::{Depth, EdgeOptions, Grid, Wave, grid};
use crate::bignum::float::Float;
use crate::bignum::{Rat, ToPrimitive};
use crate::error::Result;
use cosine::{Cosine, even_at};
use far::FarField;
pub use summary::{PreciseSummary, Values};

/// The smallest exponent solved: the core's grid widens like `1/sqrt(n - 1)` and a Newton
/// step gains fewer digits as `n` nears 1 (24 digits take 4 s at `n = 1.01`, 8 s at 1.005).
/// Down here the core reaches past `|t| = MAX_REACH`, so the far field is never marched.
pub const MIN_N: f64 = 1.01;
/// The largest exponent solved (the spectrum of `r^n` widens like `n`).
pub const MAX_N: f64 = 20.0;
/// The most significant digits computed.
pub const MAX_DIGITS: usize = 1000;
/// The largest `|t|` the far field is marched to; the core may serve further out (near
/// `n = 1` the wave is wide: at `n = 1.02` and 20 digits, to `|t| = 19.6`). The march's cost
/// grows with its nodes, about 64 per delay near the crest and one per unit of `ln v` far
/// out (`n = 3/2` to `|t| = 4` takes 40 s at 32 digits). From about `n = 3` the node budget
/// ends it sooner ([`WaveError::FarFieldTooDeep`] says where).
pub const MAX_REACH: f64 = 6.0;
/// Values come from the core where `v` (or `R`) is at least this fraction of its peak (or
/// a smaller one where the core's accuracy allows), from the far field below.
pub const JOIN: f64 = 1e-3;

/// Digits of discretisation accuracy beyond those asked, and of working precision beyond
/// those.
const DISCRETISATION_GUARD: usize = 8;
const ARITHMETIC_GUARD: usize = 8;
/// Grid enlargements allowed before giving up.
const MAX_REGRIDS: usize = 6;

/// What to compute.
#[derive(Clone, Debug, PartialEq)]
pub struct PreciseOptions {
    /// Significant digits, 1 to [`MAX_DIGITS`].
    pub digits: usize,
    /// The largest `|t|` at which values will be asked for; the far field is marched as far
    /// as that needs (0: the core only).
    pub reach: f64,
}

/// How well the computed wave holds, every figure relative to the peak of what it measures
/// unless said otherwise.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct Accuracy {
    /// `max |r - Lambda * r^n| / max r` in the working precision.
    pub fixed_point: f64,
    /// `max |v' - R(t)^n + R(t-1)^n| / max R^n`, the advance-delay equation, in the working
    /// precision (`v'` from `v`'s Fourier series, `R` recomputed from `v`).
    pub equation: f64,
    /// `max |v_1 - v_2| / v(0)` over the nodes of the first grid, between the two grids.
    pub grid_agreement: f64,
    /// Newton steps on the two grids.
    pub newton_steps: usize,
    /// The far field, if marched: the largest relative difference of `v` and of `R`
    /// (`|ln v_1 - ln v_2|`) between the march and one with half the steps, over the nodes
    /// where each is read (`v` out to the domain, `R` a delay further).
    pub edge_agreement: Option<f64>,
    /// The far field against the core, relative, where `v` is at least `1e-6` of its peak.
    pub overlap: Option<f64>,
}

/// The wave for one `n` in multiprecision; see the [module docs](self).
#[derive(Clone, Debug)]
pub struct PreciseWave {
    n: f64,
    /// `n` in the working precision (the exact value asked, which `n` may round).
    n_exact: Float,
    digits: usize,
    bits: usize,
    cosine: Cosine,
    /// Cosine coefficients of `v` and of the centred compression `r`.
    velocity: Vec<Float>,
    compression: Vec<Float>,
    peak_velocity: Float,
    peak_compression: Float,
    momentum: Float,
    kinetic_energy: Float,
    potential_energy: Float,
    accuracy: Accuracy,
    grids: [Grid; 2],
    /// Where `v` and `R` fall to the join level of their peaks (`< 0`; see `join_level`).
    join_velocity: f64,
    join_compression: f64,
    far: Option<FarField>,
}

/// The core on one grid.
struct Core {
    grid: Grid,
    cosine: Cosine,
    r: Vec<Float>,
    force: Vec<Float>,
    fixed_point: f64,
    steps: usize,
}

impl PreciseWave {
    /// The wave for exponent `n` (exactly this binary number) to `options.digits` digits,
    /// with the far field out to `options.reach`.
    pub fn solve(n: f64, options: &PreciseOptions) -> Result<PreciseWave> {
        let exact = Rat::from_float(n).ok_or(WaveError::ExponentOutOfRange {
            n,
            min: MIN_N,
            max: MAX_N,
        })?;
        PreciseWave::solve_rational(&exact, options)
    }

    /// The wave for the rational exponent `n`: a decimal such as `1.02` is not an `f64`, and
    /// at 32 digits near `n = 1` the difference shows (`v` depends on `n` through
    /// `1/(n - 1)`).
    pub fn solve_rational(exact: &Rat, options: &PreciseOptions) -> Result<PreciseWave> {
        let n = exact.to_f64().unwrap_or(f64::NAN);
        validate(n, options)?;
        let digits = options.digits;
        let target_digits = digits + DISCRETISATION_GUARD;
        let bits = Float::bits_for_digits(target_digits + ARITHMETIC_GUARD);
        let n_exact = Float::from_rat(exact, bits);
        let double = super::solve(n)?;
        let target = 10f64.powi(-(target_digits as i32));
        let half_length = half_length_for(&double, target_digits);
        let m = per_half_delay_for(n, target_digits);
        let first = solve_core(&double, &n_exact, Grid::new(n, m, half_length)?, target)?;
        let finer = Grid::new(
            n,
            (first.grid.per_half_delay * 5).div_ceil(4),
            1.15 * first.grid.length / 2.0,
        )?;
        let second = solve_core(&double, &n_exact, finer, target)?;
        let mut wave = finish(&n_exact, digits, &first, second)?;
        if options.reach > MAX_REACH && options.reach > wave.domain() {
            return Err(WaveError::BeyondReach {
                n,
                digits,
                reach: options.reach,
                core: wave.domain(),
                max_reach: MAX_REACH,
            }
            .into());
        }
        if options.reach > wave.domain() {
            let far = far::march(&wave, &double, options.reach)?;
            // The march carries 6 digits more than asked; one that is off by more than 10
            // units in the last digit asked has gone wrong, and its values are refused rather
            // than printed (at n = 3/2, 40 digits, past t = 4.7, the march agreed to 3.5e-40).
            let short = 10f64.powi(1 - digits as i32);
            if !(far.agreement <= short && far.overlap <= short) {
                return Err(WaveError::FarFieldInaccurate {
                    n,
                    digits,
                    agreement: far.agreement,
                    overlap: far.overlap,
                    core: wave.domain(),
                }
                .into());
            }
            wave.accuracy.edge_agreement = Some(far.agreement);
            wave.accuracy.overlap = Some(far.overlap);
            wave.far = Some(far);
        }
        Ok(wave)
    }

    pub fn n(&self) -> f64 {
        self.n
    }

    /// The significant digits asked for.
    pub fn digits(&self) -> usize {
        self.digits
    }

    /// The working precision in bits.
    pub fn bits(&self) -> usize {
        self.bits
    }

    pub fn accuracy(&self) -> Accuracy {
        self.accuracy
    }

    /// The two grids: the check grid, and the one the values come from.
    pub fn grids(&self) -> [Grid; 2] {
        self.grids
    }

    /// `v(0)`.
    pub fn peak_velocity(&self) -> &Float {
        &self.peak_velocity
    }

    /// `max R = R(-1/2)`.
    pub fn peak_compression(&self) -> &Float {
        &self.peak_compression
    }

    /// `int v dt`.
    pub fn momentum(&self) -> &Float {
        &self.momentum
    }

    /// `int v^2/2 dt`.
    pub fn kinetic_energy(&self) -> &Float {
        &self.kinetic_energy
    }

    /// `int R^(n+1)/(n+1) dt`; the virial identity makes it `2/(n+1)` of the kinetic energy.
    pub fn potential_energy(&self) -> &Float {
        &self.potential_energy
    }

    /// The largest `|t|` at which every value is available: the core's, or the far field's
    /// end where it was marched.
    pub fn domain(&self) -> f64 {
        match &self.far {
            Some(far) => -far.end - 1.0,
            None => (-self.join_velocity).min(-self.join_compression - 1.0),
        }
    }

    /// `v(t)`, relative accuracy about `10^-digits` at any `t` in the domain.
    ///
    /// Fails with [`WaveError::OutsideDomain`] outside [`PreciseWave::domain`].
    pub fn velocity(&self, t: f64) -> Result<Float> {
        self.velocity_at(&Float::from_f64(t, self.bits))
    }

    /// `v(t)` from the core's series wherever the second grid reaches, past the join too:
    /// there its error is absolute, about [`Accuracy::grid_agreement`] of the peak, which is
    /// what a maximum error over the core needs. `None` beyond the grid.
    pub fn core_velocity(&self, t: f64) -> Option<Float> {
        (t.abs() <= self.grids[1].length / 2.0).then(|| {
            self.cosine()
                .evaluate(&self.velocity, &Float::from_f64(-t.abs(), self.bits))
        })
    }

    /// `ln v(t)`, also where `v` is below the range of `f64`.
    pub fn ln_velocity(&self, t: f64) -> Result<Float> {
        self.ln_velocity_at(&Float::from_f64(t, self.bits))
    }

    /// `R(t) = int_t^(t+1) v`.
    pub fn compression(&self, t: f64) -> Result<Float> {
        self.compression_at(&Float::from_f64(t, self.bits))
    }

    /// `R(t)^n`, the contact force.
    pub fn force(&self, t: f64) -> Result<Float> {
        self.force_at(&Float::from_f64(t, self.bits))
    }

    /// [`PreciseWave::velocity`] at a time given in the working precision (a decimal time
    /// such as `0.1` is not an `f64`, and at 32 digits the difference shows).
    pub fn velocity_at(&self, t: &Float) -> Result<Float> {
        let s = -t.abs();
        if s.to_f64() >= self.join_velocity {
            Ok(self.cosine().evaluate(&self.velocity, &s))
        } else {
            Ok(self.far(t)?.ln_velocity(&s)?.exp())
        }
    }

    pub fn ln_velocity_at(&self, t: &Float) -> Result<Float> {
        let s = -t.abs();
        if s.to_f64() >= self.join_velocity {
            Ok(self.cosine().evaluate(&self.velocity, &s).ln())
        } else {
            self.far(t)?.ln_velocity(&s)
        }
    }

    pub fn compression_at(&self, t: &Float) -> Result<Float> {
        Ok(self.ln_compression_at(t)?.exp())
    }

    pub fn force_at(&self, t: &Float) -> Result<Float> {
        Ok((&self.ln_compression_at(t)? * &self.n_exact).exp())
    }

    /// `ln R(t)`.
    pub fn ln_compression_at(&self, t: &Float) -> Result<Float> {
        // R(t) = R(-1 - t): fold onto s <= -1/2.
        let half = Float::from_f64(0.5, self.bits);
        let s = -&(&(t + &half).abs() + &half);
        if s.to_f64() >= self.join_compression {
            Ok(self
                .cosine()
                .evaluate(&self.compression, &(&s + &half))
                .ln())
        } else {
            self.far(t)?.ln_compression(&s)
        }
    }

    fn cosine(&self) -> &Cosine {
        &self.cosine
    }

    fn far(&self, t: &Float) -> Result<&FarField> {
        self.far.as_ref().ok_or_else(|| {
            let to = self.domain();
            WaveError::OutsideDomain {
                t: t.to_f64(),
                from: -to,
                to,
            }
            .into()
        })
    }
}

fn validate(n: f64, options: &PreciseOptions) -> Result<()> {
    if !(n.is_finite() && (MIN_N..=MAX_N).contains(&n)) {
        return Err(WaveError::ExponentOutOfRange {
            n,
            min: MIN_N,
            max: MAX_N,
        }
        .into());
    }
    if !(1..=MAX_DIGITS).contains(&options.digits) {
        return Err(WaveError::DigitsOutOfRange {
            digits: options.digits,
            max: MAX_DIGITS,
        }
        .into());
    }
    if !(options.reach.is_finite() && options.reach >= 0.0) {
        return Err(WaveError::OutOfRange {
            name: "reach",
            value: options.reach,
            range: "a finite number from 0 up",
        }
        .into());
    }
    Ok(())
}

/// The half-length of the domain: where the double-precision leading edge reaches
/// `10^-digits` of the peak, plus 1.5 delays (as the double-precision solver's Gaussian
/// bound); that bound itself if the edge cannot be marched.
fn half_length_for(double: &Wave, digits: usize) -> f64 {
    let decades = digits as f64 + 2.0;
    let e2 = grid::e_squared(double.n());
    let gaussian = (decades * std::f64::consts::LN_10 / (6.0 * e2)).sqrt() + 1.5;
    let options = EdgeOptions {
        depth: Depth::LnVelocity(double.peak_velocity().ln() - decades * std::f64::consts::LN_10),
        ..EdgeOptions::default()
    };
    match double.leading_edge(&options) {
        Ok(edge) => (1.5 - edge.end).min(gaussian),
        Err(_) => gaussian,
    }
}

/// Nodes per half delay: the double-precision rule's resolved wavenumber (for `1e-16`)
/// scaled to `10^-digits` (the spectrum decays at least exponentially).
fn per_half_delay_for(n: f64, digits: usize) -> usize {
    let e = grid::e_squared(n).sqrt();
    let resolved = (30.0 * e).max(37.0 * n.ln()).max(14.0 * n - 5.0) * digits as f64 / 16.0;
    (1.65 * resolved / (2.0 * std::f64::consts::PI))
        .ceil()
        .max(2.0) as usize
}

/// Solves on `grid`, enlarging the domain or refining the spacing until the wave fits and is
/// resolved to `target`.
fn solve_core(double: &Wave, n_exact: &Float, mut grid: Grid, target: f64) -> Result<Core> {
    let n = double.n();
    let bits = n_exact.bits();
    for _ in 0..=MAX_REGRIDS {
        let cosine = Cosine::new(&grid, bits);
        let guess: Vec<f64> = (0..cosine.half_len())
            .map(|j| double.compression_at(grid.time(j) - 0.5))
            .collect();
        let refined = newton::refine(&grid, &cosine, n_exact, &guess, target * 1e-2)?;
        let (_, force) = newton::hat_of_power(&cosine, &refined.r, n_exact);
        let domain_tail = edge_of_domain(&grid, &refined.r);
        let spectral_tail = spectral_tail(&cosine, &force);
        if domain_tail > target {
            grid = Grid::new(n, grid.per_half_delay, 0.6 * grid.length)?;
        } else if spectral_tail > target {
            grid = Grid::new(n, (grid.per_half_delay * 4).div_ceil(3), grid.length / 2.0)?;
        } else {
            return Ok(Core {
                grid,
                cosine,
                r: refined.r,
                force,
                fixed_point: refined.residual,
                steps: refined.steps,
            });
        }
    }
    Err(WaveError::NotResolved {
        n,
        regrids: MAX_REGRIDS,
        domain_tail: f64::NAN,
        spectral_tail: f64::NAN,
        points: grid.points,
    }
    .into())
}

/// `max |r|` over the last delay inside the domain's edges, relative to `r(0)`.
fn edge_of_domain(grid: &Grid, r: &[Float]) -> f64 {
    let delay = 2 * grid.per_half_delay;
    let from = r.len().saturating_sub(delay + 1);
    r[from..]
        .iter()
        .map(|x| x.to_f64().abs())
        .fold(0.0, f64::max)
        / r[0].to_f64()
}

/// The largest coefficient of `r^n` in the top third of the wavenumbers, relative to
/// `max r^n`.
fn spectral_tail(cosine: &Cosine, force: &[Float]) -> f64 {
    let a = cosine.coefficients(force);
    let top = 2 * a.len() / 3;
    a[top..]
        .iter()
        .map(|c| c.to_f64().abs())
        .fold(0.0, f64::max)
        / force[0].to_f64()
}

/// Everything the wave reports, from the two solved grids.
fn finish(n_exact: &Float, digits: usize, first: &Core, second: Core) -> Result<PreciseWave> {
    let bits = n_exact.bits();
    let n = n_exact.to_f64();
    let cosine = &second.cosine;
    let points = second.grid.points;
    let m = second.grid.per_half_delay as i64;
    let force_series = cosine.coefficients(&second.force);
    let velocity: Vec<Float> = force_series
        .iter()
        .zip(&cosine.box_symbol)
        .map(|(a, s)| a * s)
        .collect();
    let compression = cosine.coefficients(&second.r);
    let v = cosine.synthesize(&velocity);

    // The advance-delay equation with R recomputed from v, as the double-precision solver.
    let from_velocity: Vec<Float> = cosine.synthesize(
        &velocity
            .iter()
            .zip(&cosine.box_symbol)
            .map(|(a, s)| a * s)
            .collect::<Vec<_>>(),
    );
    let n_big = n_exact;
    let contact: Vec<Float> = from_velocity
        .iter()
        .map(|x| {
            if x.is_negative() || x.is_zero() {
                Float::zero(bits)
            } else {
                x.powf(n_big)
            }
        })
        .collect();
    let acceleration = cosine.derivative(&velocity);
    let peak_force = contact[0].to_f64();
    let equation = (0..acceleration.len() as i64)
        .map(|j| {
            let ahead = even_at(&contact, points, j + m);
            let behind = even_at(&contact, points, j - m);
            (&(&acceleration[j as usize] - ahead) + behind)
                .to_f64()
                .abs()
        })
        .fold(0.0, f64::max)
        / peak_force;

    // Integrals over the period by the trapezoidal rule (spectrally accurate).
    let h = &Float::from_i64(1, bits) / &Float::from_i64(2 * m, bits);
    let integral = |values: &[Float], f: &dyn Fn(&Float) -> Float| -> Float {
        let last = values.len() - 1;
        let mut inner = Float::zero(bits);
        for x in &values[1..last] {
            inner = inner + f(x);
        }
        &h * &(&(&f(&values[0]) + &f(&values[last])) + &inner.mul_pow2(1))
    };
    let momentum = integral(&v, &|x| x.clone());
    let kinetic_energy = integral(&v, &|x| (x * x).mul_pow2(-1));
    let n1 = n_exact + &Float::from_i64(1, bits);
    let potential_energy = integral(&second.r, &|x| {
        if x.is_negative() || x.is_zero() {
            Float::zero(bits)
        } else {
            &x.powf(&n1) / &n1
        }
    });

    // The two grids: the second's series at the first's nodes.
    let peak = v[0].to_f64();
    let first_v = first.cosine.synthesize(
        &first
            .cosine
            .coefficients(&first.force)
            .iter()
            .zip(&first.cosine.box_symbol)
            .map(|(a, s)| a * s)
            .collect::<Vec<_>>(),
    );
    let grid_agreement = first_v
        .iter()
        .enumerate()
        .map(|(j, x)| {
            (x - &cosine.evaluate(&velocity, &first.cosine.time(j)))
                .to_f64()
                .abs()
        })
        .fold(0.0, f64::max)
        / peak;
    let join = join_level(grid_agreement.max(second.fixed_point).max(equation), digits);
    let join_velocity = crossing(
        &|t| {
            cosine
                .evaluate(&velocity, &Float::from_f64(t, bits))
                .to_f64()
        },
        join * peak,
        -second.grid.length / 2.0,
    )?;
    let join_compression = crossing(
        &|t| {
            cosine
                .evaluate(&compression, &Float::from_f64(t + 0.5, bits))
                .to_f64()
        },
        join * second.r[0].to_f64(),
        -second.grid.length / 2.0 + 0.5,
    )?;
    Ok(PreciseWave {
        n,
        n_exact: n_exact.clone(),
        digits,
        bits,
        cosine: second.cosine,
        peak_velocity: v[0].clone(),
        peak_compression: second.r[0].clone(),
        velocity,
        compression,
        momentum,
        kinetic_energy,
        potential_energy,
        accuracy: Accuracy {
            fixed_point: second.fixed_point,
            equation,
            grid_agreement,
            newton_steps: first.steps + second.steps,
            edge_agreement: None,
            overlap: None,
        },
        grids: [first.grid, second.grid],
        join_velocity,
        join_compression,
        far: None,
    })
}

/// The fraction of the peak down to which the core gives the values: [`JOIN`], or deeper,
/// as long as the core's error (absolute: the largest of the two grids' agreement and the
/// residuals) leaves `digits + 2` digits relative. The fixed point's residual is the bound
/// for `R`: at `n = 3/2`, 32 digits, it is 1.4e-54 against the grids' 4.2e-60, and `R(5.5)`
/// (8e-26) taken from the core with the grids' figure was off by 1.3e-30. Near `n = 1` the
/// wave is wide and the march from 1% of the peak is at its weakest (at `n = 1.1`, 20
/// digits, it agreed with the core to 1e-6 at `t = 5`, where `v` is 8e-4 of the peak and
/// the core is good to 20 digits).
fn join_level(core_error: f64, digits: usize) -> f64 {
    let deepest = core_error.max(f64::MIN_POSITIVE) * 10f64.powi(digits as i32 + 2);
    JOIN.min(deepest)
}

/// The `t` in `[from, 0]` where the increasing `f` rises through `level`, by bisection to
/// `1e-6` (a join needs no more).
fn crossing(f: &dyn Fn(f64) -> f64, level: f64, from: f64) -> Result<f64> {
    let (mut lo, mut hi) = (from, -0.5);
    if !(f(lo) < level && f(hi) > level) {
        return Err(WaveError::BadValue {
            what: "the multiprecision wave (not rising through the join level)",
            t: from,
            value: f(from),
        }
        .into());
    }
    while hi - lo > 1e-6 {
        let mid = 0.5 * (lo + hi);
        if f(mid) < level {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    Ok(hi)
}
