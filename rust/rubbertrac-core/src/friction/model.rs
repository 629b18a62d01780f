//! The kinetic friction coefficient μ_k = μ_hys + μ_adh (Eq. 10) over friction maps.
//!
//! [`FrictionModel::evaluate`] takes pressure σ0 (Pa), sliding velocity v (m/s) and
//! temperature T (°C), each of the common length n or of length 1, and returns every
//! intermediate of the chain per point ([`FrictionMap`]). The work is done in four parallel
//! passes:
//!
//! 1. the distinct (v, T) pairs: the shift log10 a_T(T) (checked: a temperature outside the
//!    material's domain is refused before any other work), ω_min, |G*(ω_min)| and τ_s(v);
//! 2. the points: gap (Eq. 13), λ_min (Eq. 15), A_c/A_0 (Eq. 17), <δ> (Eq. 12);
//! 3. the (v, T) pairs shared by at least [`HYSTERESIS_TABLE_MIN_POINTS`] points: the
//!    cumulative panel integrals of K up to their largest ln(ξ∥/λ_min);
//! 4. the points: K from the table plus the last partial panel, μ_hys, μ_adh, μ_k.
//!
//! With frictional heating ([`FrictionModel::with_thermal`], docs/model.md §8) every point has
//! its own contact temperature and the passes are replaced by one: per point, the fixed point
//! T_c = T_bulk + ΔT(μ_k(σ0, v, T_c)) by Brent's method, each evaluation of the chain at a
//! trial T taking K from one [`crate::friction::hysteresis::LossTable`] of the whole call ([`crate::friction::thermal`]).

use rayon::prelude::*;

use crate::contact::coupling::{solve_point, Coupling, Excitation, TrackParams};
use crate::contact::{GapSolver, HeightDistribution};
use crate::error::{Error, Result};
use crate::friction::adhesion::{mu_adh, ShearStrength};
use crate::friction::hysteresis::{mu_hys, Integrand};
use crate::friction::thermal::FlashTemperature;
use crate::material::{MasterCurve, Source};
use crate::readings::{HysteresisPrefactor, SpectrumLength, CONTACT_AREA_MAX};
use crate::tolerances::HYSTERESIS_TABLE_MIN_POINTS;

/// The choices of the chain that are not the track, the compound or τ_s: the calibration
/// constant b of Eq. 12 and the two readings of Eq. 11.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ModelOptions {
    /// Penetration factor b of Eq. 12 (finite, > 0).
    pub b: f64,
    /// c_H of Eq. 11.
    pub prefactor: HysteresisPrefactor,
    /// ℓ of Eq. 11.
    pub spectrum_length: SpectrumLength,
}

impl Default for ModelOptions {
    fn default() -> Self {
        ModelOptions {
            b: crate::readings::DEFAULT_PENETRATION_FACTOR,
            prefactor: HysteresisPrefactor::DEFAULT,
            spectrum_length: SpectrumLength::default(),
        }
    }
}

/// A compound on a track, ready to evaluate friction maps.
#[derive(Debug, Clone)]
pub struct FrictionModel {
    pub(super) track: TrackParams,
    pub(super) gap: GapSolver,
    pub(super) curve: MasterCurve,
    pub(super) tau: ShearStrength,
    pub(super) b: f64,
    pub(super) prefactor: HysteresisPrefactor,
    pub(super) spectrum_length: f64,
    thermal: Option<FlashTemperature>,
}

/// Every field of the chain per point (each of length n).
#[derive(Debug, Clone, Default, PartialEq)]
pub struct FrictionMap {
    /// μ_k = μ_hys + μ_adh (Eq. 10).
    pub mu: Vec<f64>,
    /// μ_hys (Eq. 11).
    pub mu_hys: Vec<f64>,
    /// μ_adh (Eq. 16).
    pub mu_adh: Vec<f64>,
    /// t = d/σ.
    pub gap: Vec<f64>,
    /// t_s.
    pub summit_gap: Vec<f64>,
    /// <δ> (m).
    pub penetration: Vec<f64>,
    /// λ_min (m).
    pub lambda_min: Vec<f64>,
    /// ω_min (rad/s).
    pub omega_min: Vec<f64>,
    /// ω_max (rad/s).
    pub omega_max: Vec<f64>,
    /// A_c/A_0.
    pub contact_area: Vec<f64>,
    /// K of Eq. 11 (Pa m).
    pub hysteresis_integral: Vec<f64>,
    /// τ_s (Pa).
    pub tau_s: Vec<f64>,
    /// No root of Eq. 15 below ξ∥.
    pub confined: Vec<bool>,
    /// The chain has a solution.
    pub solved: Vec<bool>,
    /// The excitation window, reduced to T_ref, leaves a tabulated master curve.
    pub extrapolated: Vec<bool>,
    /// T_c (°C), at which every other field is evaluated: the input temperature without
    /// heating, T_bulk + ΔT with it (docs/model.md §8); NaN where not solved.
    pub contact_temperature: Vec<f64>,
    /// ΔT = T_c − T_bulk (K): 0 without heating; NaN where not solved.
    pub temperature_rise: Vec<f64>,
}

#[derive(Debug, Clone, Copy, Default)]
pub(super) struct Point {
    pub(super) c: Coupling,
    pub(super) penetration: f64,
    pub(super) k: f64,
    pub(super) mu_hys: f64,
    pub(super) mu_adh: f64,
    pub(super) tau: f64,
    pub(super) omega_min: f64,
}

pub(super) fn at(a: &[f64], i: usize) -> f64 {
    a[if a.len() == 1 { 0 } else { i }]
}

impl FrictionModel {
    /// The model of `track` with height distribution `dist` (φ in units of σ, zero mean and unit
    /// variance), compound `curve`, shear strength `tau` and the `options` (b, c_H, ℓ).
    pub fn new(
        track: TrackParams,
        dist: &HeightDistribution,
        curve: MasterCurve,
        tau: ShearStrength,
        options: ModelOptions,
    ) -> Result<Self> {
        let b = options.b;
        if !(b.is_finite() && b > 0.0) {
            return Err(Error::parameter("b", b, "finite and > 0"));
        }
        let ell = options.spectrum_length.length(track.xi_perp, track.xi_par, track.sigma);
        Ok(FrictionModel {
            track,
            gap: GapSolver::new(dist),
            curve,
            tau,
            b,
            prefactor: options.prefactor,
            spectrum_length: ell,
            thermal: None,
        })
    }

    /// The same model with frictional heating (docs/model.md §8): μ_k and every field at the
    /// contact temperature T_c = T_bulk + ΔT, the `temperature` of [`FrictionModel::evaluate`]
    /// being T_bulk.
    pub fn with_thermal(mut self, thermal: FlashTemperature) -> Self {
        self.thermal = Some(thermal);
        self
    }

    /// The heating model, if any.
    pub fn thermal(&self) -> Option<&FlashTemperature> {
        self.thermal.as_ref()
    }

    /// The track.
    pub fn track(&self) -> &TrackParams {
        &self.track
    }

    /// The friction map at the points (σ0_i, v_i, T_i); `tau_points` are τ_s per point (length
    /// n or 1) when the model's shear strength is [`ShearStrength::PerPoint`].
    pub fn evaluate(
        &self,
        pressure: &[f64],
        velocity: &[f64],
        temperature: &[f64],
        tau_points: Option<&[f64]>,
    ) -> Result<FrictionMap> {
        let n = [pressure.len(), velocity.len(), temperature.len()].into_iter().max().unwrap_or(0);
        for (name, a) in [("pressure", pressure), ("velocity", velocity), ("temperature", temperature)] {
            if a.is_empty() {
                return Err(Error::data(name, "empty array"));
            }
            if a.len() != 1 && a.len() != n {
                return Err(Error::data(
                    name,
                    format!("{} values do not broadcast against {n} points", a.len()),
                ));
            }
        }
        if let (ShearStrength::PerPoint, None) = (&self.tau, tau_points) {
            return Err(Error::data("tau_s", "values per point were not given"));
        }
        crate::parallel::install(|| self.evaluate_in_pool(n, pressure, velocity, temperature, tau_points))
    }

    fn evaluate_in_pool(
        &self,
        n: usize,
        pressure: &[f64],
        velocity: &[f64],
        temperature: &[f64],
        tau_points: Option<&[f64]>,
    ) -> Result<FrictionMap> {
        if let Some(i) = pressure.par_iter().position_first(|p| !(p.is_finite() && *p > 0.0)) {
            return Err(Error::data(
                "pressure",
                format!("value {} at index {i}; must be finite and > 0 (Pa)", pressure[i]),
            ));
        }
        if let Some(i) = velocity.par_iter().position_first(|v| !(v.is_finite() && *v > 0.0)) {
            return Err(Error::data(
                "velocity",
                format!("value {} at index {i}; must be finite and > 0 (m/s)", velocity[i]),
            ));
        }
        if let Some(i) = temperature.par_iter().position_first(|v| !v.is_finite()) {
            return Err(Error::data(
                "temperature",
                format!("value {} at index {i}; must be finite (°C)", temperature[i]),
            ));
        }
        if let Some(tp) = tau_points {
            if tp.len() != 1 && tp.len() != n {
                return Err(Error::data("tau_s", format!("{} values for {n} points", tp.len())));
            }
            if let Some(i) = tp.par_iter().position_first(|v| !(v.is_finite() && *v >= 0.0)) {
                return Err(Error::data(
                    "tau_s",
                    format!("value {} at index {i}; must be finite and >= 0 (Pa)", tp[i]),
                ));
            }
        }
        if let Some(th) = &self.thermal {
            return self.evaluate_thermal(th, n, pressure, velocity, temperature, tau_points);
        }
        // (v, T) groups
        let (group_of, keys) = if velocity.len() == 1 && temperature.len() == 1 {
            (vec![0u32; n], vec![(velocity[0], temperature[0])])
        } else {
            let mut idx: Vec<u32> = (0..n as u32).collect();
            let key = |i: u32| (at(velocity, i as usize).to_bits(), at(temperature, i as usize).to_bits());
            idx.par_sort_unstable_by_key(|&i| key(i));
            let mut group_of = vec![0u32; n];
            let mut keys = Vec::new();
            let mut last = None;
            for &i in &idx {
                let k = key(i);
                if last != Some(k) {
                    keys.push((at(velocity, i as usize), at(temperature, i as usize)));
                    last = Some(k);
                }
                group_of[i as usize] = (keys.len() - 1) as u32;
            }
            (group_of, keys)
        };
        // 1. per (v, T)
        let groups: Vec<(Excitation, f64)> = keys
            .par_iter()
            .map(|&(v, t)| {
                let ex = Excitation::new(&self.track, &self.curve, v, t)?;
                let tau = match self.tau {
                    ShearStrength::PerPoint => f64::NAN,
                    _ => self.tau.at(v)?,
                };
                Ok((ex, tau))
            })
            .collect::<Result<_>>()?;
        // 2. per point
        let mut points: Vec<Point> = (0..n)
            .into_par_iter()
            .with_min_len(16)
            .map(|i| {
                let (ex, tau) = groups[group_of[i] as usize];
                let p = at(pressure, i);
                let c = solve_point(&self.track, &self.gap, &self.curve, &ex, p)?;
                let tau = tau_points.map_or(tau, |tp| at(tp, i));
                Ok(Point {
                    c,
                    penetration: self.b * self.track.sigma * c.f1,
                    tau,
                    omega_min: ex.omega_min,
                    ..Default::default()
                })
            })
            .collect::<Result<_>>()?;
        // 3. cumulative K tables of the shared (v, T)
        let mut count = vec![0usize; keys.len()];
        let mut u_max = vec![0.0f64; keys.len()];
        for (i, pt) in points.iter().enumerate() {
            let g = group_of[i] as usize;
            count[g] += 1;
            if pt.c.solved && !pt.c.confined {
                u_max[g] = u_max[g].max((self.track.xi_par / pt.c.lambda_min).ln());
            }
        }
        let tables: Vec<Option<Vec<f64>>> = (0..keys.len())
            .into_par_iter()
            .map(|g| {
                if count[g] < HYSTERESIS_TABLE_MIN_POINTS || u_max[g] <= 0.0 {
                    return Ok(None);
                }
                let integrand = Integrand::new(&self.track, &self.curve, groups[g].0);
                integrand.table(u_max[g]).map(Some)
            })
            .collect::<Result<_>>()?;
        // 4. per point: K, μ
        let c_h = self.prefactor.value();
        points.par_iter_mut().with_min_len(16).enumerate().try_for_each(|(i, pt)| -> Result<()> {
            let g = group_of[i] as usize;
            let p = at(pressure, i);
            if !pt.c.solved {
                pt.k = f64::NAN;
                pt.mu_hys = f64::NAN;
                pt.mu_adh = f64::NAN;
                return Ok(());
            }
            let u = if pt.c.confined { 0.0 } else { (self.track.xi_par / pt.c.lambda_min).ln() };
            let integrand = Integrand::new(&self.track, &self.curve, groups[g].0);
            pt.k = integrand.k(u, tables[g].as_deref())?;
            pt.mu_hys = mu_hys(c_h, pt.penetration, pt.k, p, self.spectrum_length);
            pt.mu_adh = mu_adh(pt.tau, p, pt.c.contact_area);
            Ok(())
        })?;
        self.refuse_extrapolated(&points, |i| at(temperature, i))?;
        points.par_iter_mut().for_each(|pt| {
            unsolve_full_contact(pt);
        });
        let mut m = self.columns(&points);
        m.contact_temperature = (0..n)
            .into_par_iter()
            .map(|i| if points[i].c.solved { at(temperature, i) } else { f64::NAN })
            .collect();
        m.temperature_rise = points.par_iter().map(|p| if p.c.solved { 0.0 } else { f64::NAN }).collect();
        Ok(m)
    }

    /// For a tabulated master curve without extrapolation: the first point whose excitation
    /// window (at its temperature `temp(i)`) leaves the table is refused.
    pub(super) fn refuse_extrapolated(
        &self,
        points: &[Point],
        temp: impl Fn(usize) -> f64 + Sync,
    ) -> Result<()> {
        if let Source::Table(t) = self.curve.source() {
            if !t.extrapolate() {
                if let Some(i) = points.par_iter().position_first(|pt| pt.c.extrapolated) {
                    let (lo, hi) = t.omega_range();
                    let pt = &points[i];
                    let at_t = self.curve.log_shift("temperature", temp(i)).map_or(f64::NAN, |s| s.log_at);
                    let a_t = 10f64.powf(at_t);
                    let top = if pt.c.omega_max.is_finite() { pt.c.omega_max } else { pt.omega_min };
                    return Err(Error::data(
                        "omega",
                        format!(
                            "at point {i} the excitation window ω = {:.4e} … {:.4e} rad/s at T = {} °C, \
                             reduced to T_ref ω a_T = {:.4e} … {:.4e} rad/s (log10 a_T = {at_t:.3}), \
                             reaches outside the measured master curve ({lo:.4e} … {hi:.4e} rad/s at \
                             T_ref); build it with extrapolate=True to continue it (flagged)",
                            pt.omega_min,
                            top,
                            temp(i),
                            pt.omega_min * a_t,
                            top * a_t,
                        ),
                    ));
                }
            }
        }
        Ok(())
    }

    /// The columns of the chain from the points (without the temperature columns).
    pub(super) fn columns(&self, points: &[Point]) -> FrictionMap {
        let mut m = FrictionMap::default();
        let col = |f: &(dyn Fn(&Point) -> f64 + Sync)| -> Vec<f64> { points.par_iter().map(f).collect() };
        m.mu_hys = col(&|p| p.mu_hys);
        m.mu_adh = col(&|p| p.mu_adh);
        m.mu = col(&|p| p.mu_hys + p.mu_adh);
        m.gap = col(&|p| p.c.gap);
        m.summit_gap = col(&|p| p.c.summit_gap);
        m.penetration = col(&|p| p.penetration);
        m.lambda_min = col(&|p| p.c.lambda_min);
        m.omega_min = col(&|p| p.omega_min);
        m.omega_max = col(&|p| p.c.omega_max);
        m.contact_area = col(&|p| p.c.contact_area);
        m.hysteresis_integral = col(&|p| p.k);
        m.tau_s = col(&|p| p.tau);
        m.confined = points.par_iter().map(|p| p.c.confined).collect();
        m.solved = points.par_iter().map(|p| p.c.solved).collect();
        m.extrapolated = points.par_iter().map(|p| p.c.extrapolated).collect();
        m
    }
}

/// Full contact (A_c/A_0 ≥ [`CONTACT_AREA_MAX`], outside the partial-contact Eq. 17): the point
/// becomes unsolved with every number NaN. Returns whether it was.
pub(super) fn unsolve_full_contact(pt: &mut Point) -> bool {
    if !(pt.c.solved && pt.c.contact_area >= CONTACT_AREA_MAX) {
        return false;
    }
    let nan = f64::NAN;
    pt.c.solved = false;
    (pt.c.gap, pt.c.summit_gap, pt.c.lambda_min, pt.c.omega_max, pt.c.contact_area) =
        (nan, nan, nan, nan, nan);
    (pt.penetration, pt.k, pt.mu_hys, pt.mu_adh, pt.tau, pt.omega_min) = (nan, nan, nan, nan, nan, nan);
    true
}

#[cfg(test)]
#[path = "tests/model.rs"]
pub(super) mod tests;
