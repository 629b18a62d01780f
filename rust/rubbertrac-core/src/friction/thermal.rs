//! Frictional heating (docs/model.md §8, beyond the paper): the flash temperature of a sliding
//! contact and the contact temperature T_c = T_bulk + ΔT(μ_k(σ0, v, T_c)).
//!
//! **Heat source.** Friction dissipates q = μ_k σ0 v (W/m² of nominal area) on a contact of
//! length ℓ_c in the sliding direction; the rubber crosses it in t_c = ℓ_c/v.
//!
//! **One body (Jaeger 1942; the all-Péclet form of Tian & Kennedy 1994).** A uniform flux q_i
//! on a circular spot of diameter ℓ_c (radius a = ℓ_c/2) moving at v over a half-space of
//! conductivity k_i and volumetric heat capacity ρc_i raises its surface, at the hottest point
//! (the trailing edge of the centre line), by ΔT = q_i/h_i with the *conductance*
//!
//! ```text
//! h_i = (2 k_i/ℓ_c) √(1 + (π/4) Pe_i),   Pe_i = v a/(2 κ_i) = v ℓ_c/(4 κ_i),   κ_i = k_i/ρc_i.
//! ```
//!
//! Both limits are exact: Pe → 0 gives the stationary uniform disc, ΔT = q a/k (Carslaw &
//! Jaeger 1959, §10.5); Pe → ∞ gives the half-space heated for t_c, ΔT = 2 q √t_c/(√π e),
//! e = √(k ρc) the effusivity. h² is the sum of the squares of the two limits' conductances,
//! which is the interpolation of Tian & Kennedy (1994), ΔT_max = 2 q a/(k √(π (1.273 + Pe)))
//! (1.273 = 4/π), and of the same family as Greenwood's (1991) interpolation formula.
//!
//! **Two bodies (Blok's partition).** Rubber and road meet at one interface temperature: the
//! heat divides as q_rubber : q_road = h_rubber : h_road, so
//!
//! ```text
//! ΔT = q/(h_rubber + h_road)   →   2 q √t_c/(√π (e_rubber + e_road))   at high Péclet number.
//! ```
//!
//! Both surfaces are taken to see the source move at v (a contact that travels over both, as
//! the macro-asperity contacts of a sliding tread do). The reported ΔT is the **maximum**
//! (trailing-edge) rise; at high Péclet number the mean over a band source is 2/3 of it.
//!
//! **\[reading\] The one scale** (docs/model.md §8, in [`crate::readings`]): ℓ_c
//! ([`ContactLength`], default ξ∥) and the area that carries q ([`HeatArea`], default the
//! nominal one; `Real`: q/(A_c/A_0) on spots of size ℓ_c).

use std::f64::consts::PI;

use rayon::prelude::*;

use crate::contact::coupling::{solve_point, Excitation};
use crate::error::{Error, Result};
use crate::friction::adhesion::mu_adh;
use crate::friction::hysteresis::{mu_hys, Integrand, LossTable};
use crate::friction::model::{at, unsolve_full_contact, FrictionMap, FrictionModel, Point};
use crate::numerics::brent_root;
use crate::readings::{ContactLength, HeatArea};
use crate::tolerances::{
    CONTACT_LAMBDA_FLOOR_RATIO, THERMAL_BRACKET_EXPANSIONS, THERMAL_MAX_ITER, THERMAL_MAX_RISE,
    THERMAL_TABLE_STEP,
};

/// Default conductivity of tread rubber, W/(m K): filled SBR/NR tread compounds measure
/// 0.2–0.3 (e.g. Mark, *Physical Properties of Polymers Handbook*, 2007, ch. 9; Persson 2006
/// takes 0.25).
pub const DEFAULT_RUBBER_CONDUCTIVITY: f64 = 0.25;
/// Default volumetric heat capacity of tread rubber, J/(m³ K): ρ ≈ 1.15·10³ kg/m³ times
/// c ≈ 1.65·10³ J/(kg K) for a carbon-black filled tread compound.
pub const DEFAULT_RUBBER_HEAT_CAPACITY: f64 = 1.9e6;
/// Default effusivity of the road, W s^½/(m² K): asphalt concrete and its stone aggregate
/// span 1500–2000 (k ≈ 1.2–2 W/(m K), ρc ≈ 2·10⁶ J/(m³ K)).
pub const DEFAULT_ROAD_EFFUSIVITY: f64 = 1800.0;
/// Default volumetric heat capacity of the road, J/(m³ K): ρ ≈ 2.3·10³ kg/m³ times
/// c ≈ 0.87·10³ J/(kg K) for asphalt concrete. With the default effusivity it gives the road's
/// conductivity, k = e²/ρc = 1.62 W/(m K), which only the low-Péclet limit needs.
pub const DEFAULT_ROAD_HEAT_CAPACITY: f64 = 2.0e6;

/// The defaults as (name, value) for the Python layer.
pub fn defaults() -> Vec<(&'static str, f64)> {
    vec![
        ("rubber_conductivity", DEFAULT_RUBBER_CONDUCTIVITY),
        ("rubber_heat_capacity", DEFAULT_RUBBER_HEAT_CAPACITY),
        ("road_effusivity", DEFAULT_ROAD_EFFUSIVITY),
        ("road_heat_capacity", DEFAULT_ROAD_HEAT_CAPACITY),
        ("tolerance", crate::tolerances::THERMAL_DEFAULT_TOLERANCE),
    ]
}

/// The thermal properties of one body: conductivity k (W/(m K)) and volumetric heat capacity
/// ρc (J/(m³ K)).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Body {
    /// k, W/(m K).
    pub conductivity: f64,
    /// ρc, J/(m³ K).
    pub heat_capacity: f64,
}

impl Body {
    /// Checked: both finite and > 0; `names` are the arguments as the user typed them.
    pub fn new(names: (&'static str, &'static str), conductivity: f64, heat_capacity: f64) -> Result<Self> {
        crate::error::check_positive(names.0, conductivity)?;
        crate::error::check_positive(names.1, heat_capacity)?;
        Ok(Body { conductivity, heat_capacity })
    }

    /// The body with effusivity e = √(k ρc) (W s^½/(m² K)) and heat capacity ρc: k = e²/ρc.
    pub fn from_effusivity(
        names: (&'static str, &'static str),
        effusivity: f64,
        heat_capacity: f64,
    ) -> Result<Self> {
        crate::error::check_positive(names.0, effusivity)?;
        crate::error::check_positive(names.1, heat_capacity)?;
        let k = effusivity * effusivity / heat_capacity;
        Self::new(names, k, heat_capacity)
    }

    /// e = √(k ρc), W s^½/(m² K).
    pub fn effusivity(&self) -> f64 {
        (self.conductivity * self.heat_capacity).sqrt()
    }

    /// κ = k/ρc, m²/s.
    pub fn diffusivity(&self) -> f64 {
        self.conductivity / self.heat_capacity
    }

    /// h = (2k/ℓ_c) √(1 + (π/4) v ℓ_c/(4κ)) in W/(m² K): the surface rise is q/h (module docs).
    #[inline]
    pub fn conductance(&self, velocity: f64, length: f64) -> f64 {
        let pe = velocity * length / (4.0 * self.diffusivity());
        2.0 * self.conductivity / length * (1.0 + 0.25 * PI * pe).sqrt()
    }
}

/// The flash-temperature model: rubber, road, the one-scale reading and the solver tolerance.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FlashTemperature {
    /// The tread rubber.
    pub rubber: Body,
    /// The road.
    pub road: Body,
    /// ℓ_c **\[reading\]**.
    pub contact_length: ContactLength,
    /// The area that carries q **\[reading\]**.
    pub heat_area: HeatArea,
    /// Tolerance of the contact temperature, K: the fixed point is solved until its bracket is
    /// this narrow or its residual is below it (finite, > 0).
    pub tolerance: f64,
}

impl FlashTemperature {
    /// Checked: the tolerance finite and > 0 (the bodies are checked by [`Body::new`]); the real
    /// contact area as the heated area needs the size of the real spots as the contact length
    /// (not ξ∥: its flux q/(A_c/A_0) held for the time ξ∥/v of a macro-asperity would overstate
    /// ΔT by orders of magnitude).
    pub fn new(
        rubber: Body,
        road: Body,
        contact_length: ContactLength,
        heat_area: HeatArea,
        tolerance: f64,
    ) -> Result<Self> {
        crate::error::check_positive("tolerance", tolerance)?;
        if heat_area == HeatArea::Real && contact_length == ContactLength::XiPar {
            return Err(Error::parameter(
                "heat_area",
                "'real' with contact_length='xi_par' (the macro-asperity scale, which goes with \
                 heat_area='nominal')",
                "'nominal', or 'real' with the size of the real contact spots as contact_length \
                 ('lambda_min' or a length in metres)",
            ));
        }
        Ok(FlashTemperature { rubber, road, contact_length, heat_area, tolerance })
    }

    /// The maximum surface temperature rise ΔT (K) under a flux q (W/m²) on a contact of length
    /// ℓ_c (m) sliding at v (m/s): q/(h_rubber + h_road).
    #[inline]
    pub fn rise(&self, flux: f64, velocity: f64, length: f64) -> f64 {
        flux / (self.rubber.conductance(velocity, length) + self.road.conductance(velocity, length))
    }

    /// The share of the heat that enters the rubber, h_rubber/(h_rubber + h_road) (the road takes
    /// the rest): e_rubber/(e_rubber + e_road) at high Péclet number, k_rubber/(k_rubber + k_road)
    /// at low.
    #[inline]
    pub fn rubber_share(&self, velocity: f64, length: f64) -> f64 {
        let (a, b) = (self.rubber.conductance(velocity, length), self.road.conductance(velocity, length));
        a / (a + b)
    }

    /// ΔT (K) at a point of the chain: μ_k, σ0 (Pa), v (m/s), ξ∥ (m), λ_min (m) and A_c/A_0,
    /// with ℓ_c and the heated area of the reading.
    #[inline]
    pub fn rise_at(
        &self,
        mu: f64,
        pressure: f64,
        velocity: f64,
        xi_par: f64,
        lambda_min: f64,
        area: f64,
    ) -> f64 {
        let q = mu * pressure * velocity;
        let l = self.contact_length.length(xi_par, lambda_min);
        let flux = match self.heat_area {
            HeatArea::Nominal => q,
            HeatArea::Real => q / area,
        };
        self.rise(flux, velocity, l)
    }
}

/// Refuses ΔT inputs that are not finite and > 0 (velocity, length) or finite and ≥ 0 (flux),
/// naming the array and the index.
pub fn check_rise_inputs(flux: &[f64], velocity: &[f64], length: &[f64]) -> Result<()> {
    if let Some(i) = flux.iter().position(|v| !(v.is_finite() && *v >= 0.0)) {
        return Err(Error::data(
            "flux",
            format!("value {} at index {i}; must be finite and >= 0 (W/m²)", flux[i]),
        ));
    }
    for (name, a) in [("velocity", velocity), ("contact_length", length)] {
        if let Some(i) = a.iter().position(|v| !(v.is_finite() && *v > 0.0)) {
            return Err(Error::data(name, format!("value {} at index {i}; must be finite and > 0", a[i])));
        }
    }
    Ok(())
}

/// The chain at one trial temperature: the point and its ΔT.
#[derive(Debug, Clone, Copy, Default)]
struct State {
    pt: Point,
    rise: f64,
}

/// The distinct states a fixed-point solve evaluated, to return the chain at the root without
/// evaluating it again.
struct Seen {
    t: [f64; 8],
    s: [State; 8],
    n: usize,
}

impl Seen {
    fn push(&mut self, t: f64, s: State) {
        let k = self.n % 8;
        self.t[k] = t;
        self.s[k] = s;
        self.n += 1;
    }

    fn get(&self, t: f64) -> Option<State> {
        (0..self.n.min(8)).find(|&k| self.t[k].to_bits() == t.to_bits()).map(|k| self.s[k])
    }
}

impl FrictionModel {
    /// The chain at (σ0, v, T) with K from `table` (direct quadrature outside it) and ΔT of the
    /// resulting μ_k. A T outside the material's domain is an error (InvalidData "temperature").
    fn chain_at(
        &self,
        th: &FlashTemperature,
        table: &LossTable,
        p: f64,
        v: f64,
        t: f64,
        tau: f64,
    ) -> Result<State> {
        let ex = Excitation::new(&self.track, &self.curve, v, t)?;
        let c = solve_point(&self.track, &self.gap, &self.curve, &ex, p)?;
        let mut pt = Point {
            c,
            penetration: self.b * self.track.sigma * c.f1,
            tau,
            omega_min: ex.omega_min,
            ..Default::default()
        };
        if !c.solved {
            (pt.k, pt.mu_hys, pt.mu_adh) = (f64::NAN, f64::NAN, f64::NAN);
            return Ok(State { pt, rise: f64::NAN });
        }
        let u = if c.confined { 0.0 } else { (self.track.xi_par / c.lambda_min).ln() };
        pt.k = match table.k(&self.curve, &ex, u) {
            Some(k) => k,
            None => Integrand::new(&self.track, &self.curve, ex).k(u, None)?,
        };
        pt.mu_hys = mu_hys(self.prefactor.value(), pt.penetration, pt.k, p, self.spectrum_length);
        pt.mu_adh = mu_adh(tau, p, c.contact_area);
        let rise = th.rise_at(pt.mu_hys + pt.mu_adh, p, v, self.track.xi_par, c.lambda_min, c.contact_area);
        Ok(State { pt, rise })
    }

    /// The contact temperature of point `i` (σ0 = `p`, v, T_bulk = `tb`): the root of
    /// g(T) = T − T_bulk − ΔT(μ_k(T)) by Brent's method on [T_bulk, T_bulk + 2^j ΔT(T_bulk)]
    /// (g(T_bulk) = −ΔT ≤ 0; the upper end doubles until g ≥ 0). Returns the chain at T_c,
    /// T_c and ΔT; (unsolved chain, NaN, NaN) where the chain has no solution at T_bulk.
    #[allow(clippy::too_many_arguments)]
    fn contact_point(
        &self,
        th: &FlashTemperature,
        table: &LossTable,
        i: usize,
        p: f64,
        v: f64,
        tb: f64,
        tau: f64,
    ) -> Result<(Point, f64, f64)> {
        let fail = |why: String| Error::NoConvergence {
            method: "contact temperature T_c = T_bulk + ΔT(μ_k(T_c)) (docs/model.md §8)",
            reason: format!(
                "at point {i} (σ0 = {p} Pa, v = {v} m/s, T_bulk = {tb} °C): {why}. The flash \
                 temperature grows as μ_k σ0 √(v ℓ_c): check the units of σ0 (Pa) and v (m/s); a \
                 compound valid to higher temperatures, a shorter contact length \
                 (FlashTemperature(contact_length=...)), the nominal heat area, or a lower \
                 pressure or speed keep T_c inside its range"
            ),
        };
        let s0 = self.chain_at(th, table, p, v, tb, tau)?;
        if !s0.pt.c.solved {
            return Ok((s0.pt, f64::NAN, f64::NAN));
        }
        if s0.rise == 0.0 {
            return Ok((s0.pt, tb, 0.0));
        }
        if s0.rise.is_nan() || s0.rise < 0.0 {
            return Err(fail(format!("ΔT = {} K at T_bulk", s0.rise)));
        }
        let mut seen = Seen { t: [0.0; 8], s: [State::default(); 8], n: 0 };
        seen.push(tb, s0);
        let at_hot = |t: f64, seen: &mut Seen| -> Result<f64> {
            let s = self.chain_at(th, table, p, v, t, tau).map_err(|e| {
                fail(format!("T_c would reach {t} °C, where the material is not defined: {e}"))
            })?;
            if !s.pt.c.solved {
                return Err(fail(format!("the contact chain has no solution at T = {t} °C")));
            }
            seen.push(t, s);
            Ok(t - tb - s.rise)
        };
        let (mut lo, mut g_lo) = (tb, -s0.rise);
        let mut step = s0.rise;
        let mut bracket = None;
        for _ in 0..THERMAL_BRACKET_EXPANSIONS {
            let capped = step >= THERMAL_MAX_RISE;
            let mut hi = tb + step.min(THERMAL_MAX_RISE);
            let edge = self.curve.log_shift("temperature", hi).is_err();
            if edge {
                // the trial end lies beyond the material's temperatures: take the hottest
                // admissible one; the root must lie below it
                hi = self.admissible_top(lo, hi);
            }
            let g_hi = at_hot(hi, &mut seen)?;
            if edge && g_hi < 0.0 {
                return Err(fail(format!(
                    "T_c would exceed {hi} °C, the hottest temperature the material admits \
                     (T − T_bulk − ΔT = {g_hi} K there)"
                )));
            }
            if capped && g_hi < 0.0 {
                return Err(fail(format!(
                    "ΔT would exceed {THERMAL_MAX_RISE} K (T − T_bulk − ΔT = {g_hi} K at {hi} °C)"
                )));
            }
            if g_hi >= 0.0 {
                bracket = Some((hi, g_hi));
                break;
            }
            (lo, g_lo) = (hi, g_hi);
            step *= 2.0;
        }
        let Some((hi, g_hi)) = bracket else {
            return Err(fail(format!("no bracket after {THERMAL_BRACKET_EXPANSIONS} doublings")));
        };
        let mut err = None;
        let root = brent_root(
            |t| match at_hot(t, &mut seen) {
                Ok(g) => g,
                Err(e) => {
                    err = Some(e);
                    f64::NAN
                }
            },
            (lo, g_lo),
            (hi, g_hi),
            th.tolerance,
            th.tolerance,
            THERMAL_MAX_ITER,
        );
        let tc = match root {
            Ok((t, _)) => t,
            Err(e) => return Err(err.unwrap_or_else(|| fail(e.to_string()))),
        };
        let s = match seen.get(tc) {
            Some(s) => s,
            None => self.chain_at(th, table, p, v, tc, tau)?,
        };
        Ok((s.pt, tc, s.rise))
    }

    /// The hottest temperature in [`lo`, `hi`) the material admits (`lo` admitted, `hi` not),
    /// by bisection to rounding.
    fn admissible_top(&self, lo: f64, hi: f64) -> f64 {
        let (mut a, mut b) = (lo, hi);
        for _ in 0..200 {
            let m = 0.5 * (a + b);
            if m <= a || m >= b {
                break;
            }
            if self.curve.log_shift("temperature", m).is_ok() {
                a = m;
            } else {
                b = m;
            }
        }
        a
    }

    /// The range of w = ln(ω a_T) the fixed points of the call can need: ω_min of every velocity
    /// at every temperature from the coldest bulk temperature to [`THERMAL_MAX_RISE`] above the
    /// hottest (or the hottest admissible below it), up to the widest window, 12 decades
    /// ([`CONTACT_LAMBDA_FLOOR_RATIO`]).
    fn loss_table_range(&self, velocity: &[f64], temperature: &[f64]) -> (f64, f64) {
        let minmax =
            |a: &[f64]| a.iter().fold((f64::INFINITY, f64::NEG_INFINITY), |(l, h), &x| (l.min(x), h.max(x)));
        let (v_lo, v_hi) = minmax(velocity);
        let (t_lo, t_hi) = minmax(temperature);
        let mut probes = vec![t_lo, t_hi];
        let mut rise = THERMAL_MAX_RISE;
        for _ in 0..12 {
            let t = t_hi + rise;
            if self.curve.log_shift("temperature", t).is_ok() {
                probes.push(t);
                break;
            }
            rise *= 0.5;
        }
        if let Some((_, hi)) = self.curve.temperature_range() {
            if hi > t_hi {
                probes.push(hi);
            }
        }
        let (mut la_lo, mut la_hi) = (f64::INFINITY, f64::NEG_INFINITY);
        for t in probes {
            if let Ok(s) = self.curve.log_shift("temperature", t) {
                la_lo = la_lo.min(s.log_at);
                la_hi = la_hi.max(s.log_at);
            }
        }
        let ln10 = std::f64::consts::LN_10;
        let w_lo = self.track.omega_min(v_lo).ln() + la_lo * ln10 - THERMAL_TABLE_STEP;
        let w_hi = self.track.omega_min(v_hi).ln() + la_hi * ln10 - CONTACT_LAMBDA_FLOOR_RATIO.ln()
            + THERMAL_TABLE_STEP;
        (w_lo, w_hi)
    }

    /// The map with frictional heating: per point, the contact temperature and the chain there
    /// (inputs validated by the caller).
    pub(super) fn evaluate_thermal(
        &self,
        th: &FlashTemperature,
        n: usize,
        pressure: &[f64],
        velocity: &[f64],
        temperature: &[f64],
        tau_points: Option<&[f64]>,
    ) -> Result<FrictionMap> {
        // the bulk temperatures first, as the isothermal path refuses them
        if let Some(i) =
            temperature.par_iter().position_first(|&t| self.curve.log_shift("temperature", t).is_err())
        {
            return Err(self.curve.log_shift("temperature", temperature[i]).err().unwrap_or_else(|| {
                Error::data("temperature", format!("value {} at index {i}", temperature[i]))
            }));
        }
        let (w_lo, w_hi) = self.loss_table_range(velocity, temperature);
        let table = LossTable::new(&self.track, &self.curve, w_lo, w_hi)?;
        let solved: Vec<(Point, f64, f64)> = (0..n)
            .into_par_iter()
            .with_min_len(4)
            .map(|i| {
                let (p, v, tb) = (at(pressure, i), at(velocity, i), at(temperature, i));
                let tau = match (tau_points, &self.tau) {
                    (Some(tp), _) => at(tp, i),
                    (None, t) => t.at(v)?,
                };
                self.contact_point(th, &table, i, p, v, tb, tau)
            })
            .collect::<Result<_>>()?;
        let mut points: Vec<Point> = solved.par_iter().map(|s| s.0).collect();
        self.refuse_extrapolated(&points, |i| solved[i].1)?;
        let full: Vec<bool> = points.par_iter_mut().map(unsolve_full_contact).collect();
        let mut m = self.columns(&points);
        let nan_if = |i: usize, x: f64| if full[i] { f64::NAN } else { x };
        m.contact_temperature = (0..n).into_par_iter().map(|i| nan_if(i, solved[i].1)).collect();
        m.temperature_rise = (0..n).into_par_iter().map(|i| nan_if(i, solved[i].2)).collect();
        Ok(m)
    }
}

#[cfg(test)]
#[path = "tests/thermal.rs"]
mod tests;
