//! The contact chain at one point (Eqs. 12, 13, 15, 17 as docs/model.md §3 reads them).
//!
//! Given a track, the summit gap t_s from Eq. 13 ([`crate::contact::gap`]) and the compound's
//! |G*| at the sliding velocity v and temperature T:
//!
//! * t = s t_s + z_0/σ ([`crate::readings::gap_from_summit_gap`]);
//! * penetration <δ> = b σ F_1(t) (Eq. 12);
//! * λ_min from Eq. 15 **[reading: no lost constant, 0.09]**, with x = ln(λ/ξ∥) ≤ 0:
//!   h(x) = (3D − 6) x − ln(C Q) − ln(|G*(ω_min e^(−x))|/|G*(ω_min)|) = 0,
//!   C = 0.09 σ_s^(3/2) (ξ⊥/ξ∥)(2D − 4)/(2D − 2), Q = F_0(t)/F^s_{3/2}(t_s).
//!   h(0) = −ln(C Q): for C Q ≥ 1 no root lies below ξ∥ and the contact is **confined** to the
//!   largest scale (λ_min = ξ∥, an empty excitation window: flagged). Otherwise h is
//!   increasing wherever |G*| increases with ω (dh/dx = 3D − 6 + d ln|G*|/d ln ω), so the root
//!   lies in [ln(C Q)/(3D − 6), 0] and is unique; if |G*| falls somewhere the bracket is widened
//!   downwards in half decades to λ_floor = max([`CONTACT_LAMBDA_FLOOR_RATIO`] ξ∥,
//!   [`MIN_COUPLING_LENGTH`]) (no root above it: the point is unsolved; the first sign
//!   change found from ξ∥ down brackets the root). Brent's method in x.
//! * A_c/A_0 from Eq. 17 **[reading: no lost constant, 808]**.

use std::f64::consts::PI;

use crate::contact::gap::GapSolver;
use crate::error::{check_fractal_dimension, check_positive, Error, Result};
use crate::material::{MasterCurve, ShiftAt, Source};
use crate::numerics::brent_root;
use crate::readings::{
    gap_from_summit_gap, sigma_s, EQ13_PREFACTOR, EQ15_PREFACTOR, EQ17_DENOMINATOR, MIN_COUPLING_LENGTH,
};
use crate::tolerances::{
    CONTACT_BRACKET_STEP, CONTACT_FTOL, CONTACT_LAMBDA_FLOOR_RATIO, CONTACT_MAX_ITER, CONTACT_XTOL,
};

/// The track as the contact chain sees it (docs/model.md §3): lengths in metres.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TrackParams {
    /// Fractal dimension D in (2, 3).
    pub d: f64,
    /// ξ⊥ (m).
    pub xi_perp: f64,
    /// ξ∥ (m).
    pub xi_par: f64,
    /// rms height σ (m).
    pub sigma: f64,
    /// Summit scale s.
    pub summit_scale: f64,
    /// Summit shift z_0 (m).
    pub summit_shift: f64,
}

impl TrackParams {
    /// Checked: 2 < D < 3, ξ⊥, ξ∥, σ, s finite and > 0, z_0 finite.
    pub fn new(
        d: f64,
        xi_perp: f64,
        xi_par: f64,
        sigma: f64,
        summit_scale: f64,
        summit_shift: f64,
    ) -> Result<Self> {
        check_fractal_dimension("track.D", d)?;
        check_positive("track.xi_perp", xi_perp)?;
        check_positive("track.xi_par", xi_par)?;
        check_positive("track.sigma", sigma)?;
        check_positive("track.summit_scale", summit_scale)?;
        if !summit_shift.is_finite() {
            return Err(Error::parameter("track.summit_shift", summit_shift, "finite"));
        }
        Ok(TrackParams { d, xi_perp, xi_par, sigma, summit_scale, summit_shift })
    }

    /// σ_s = s σ/ξ⊥ (dimensionless) **\[reading\]**.
    pub fn sigma_s(&self) -> f64 {
        sigma_s(self.summit_scale, self.sigma, self.xi_perp)
    }

    /// ω_min = 2π v/ξ∥ (rad/s).
    pub fn omega_min(&self, velocity: f64) -> f64 {
        2.0 * PI * velocity / self.xi_par
    }

    /// ln of the factor of Eq. 13: σ0 = A |G*(ω_min)| F^s_{3/2}(t_s), A = 0.53 (ξ⊥/ξ∥) σ_s^(3/2).
    pub fn ln_eq13_factor(&self) -> f64 {
        (EQ13_PREFACTOR * self.xi_perp / self.xi_par).ln() + 1.5 * self.sigma_s().ln()
    }

    /// ln C of Eq. 15: C = 0.09 σ_s^(3/2) (ξ⊥/ξ∥)(2D − 4)/(2D − 2).
    pub fn ln_eq15_factor(&self) -> f64 {
        (EQ15_PREFACTOR * self.xi_perp / self.xi_par * (2.0 * self.d - 4.0) / (2.0 * self.d - 2.0)).ln()
            + 1.5 * self.sigma_s().ln()
    }
}

/// The solution of the contact chain at one point.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Coupling {
    /// Normalised gap t = d/σ of φ.
    pub gap: f64,
    /// Summit gap t_s of φ_s in its own normalisation.
    pub summit_gap: f64,
    /// F_0(t).
    pub f0: f64,
    /// F_1(t).
    pub f1: f64,
    /// F^s_{3/2}(t_s).
    pub f32: f64,
    /// λ_min (m); ξ∥ when confined.
    pub lambda_min: f64,
    /// ω_max = 2π v/λ_min (rad/s).
    pub omega_max: f64,
    /// |G*(ω_max)| (Pa).
    pub modulus_max: f64,
    /// A_c/A_0 (Eq. 17).
    pub contact_area: f64,
    /// No root of Eq. 15 below ξ∥.
    pub confined: bool,
    /// The chain has a solution (false: no root of Eq. 15 above λ_floor, or F_0(t) = 0;
    /// then λ_min, ω_max and A_c/A_0 are NaN).
    pub solved: bool,
    /// The excitation window [ω_min, ω_max], reduced to T_ref, leaves a tabulated master curve.
    pub extrapolated: bool,
}

/// The per-(v, T) state of the compound that every pressure shares.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Excitation {
    /// log10 a_T(T).
    pub log_at: f64,
    /// The whole shift at T (log10 a_T and the vertical factor b_T), for the moduli.
    pub shift: ShiftAt,
    /// ω_min = 2π v/ξ∥ (rad/s).
    pub omega_min: f64,
    /// |G*(ω_min)| (Pa).
    pub modulus_min: f64,
    /// ω_min lay outside a tabulated master curve.
    pub extrapolated: bool,
}

impl Excitation {
    /// The state at velocity v (m/s) and temperature T (°C): checks T against the shift.
    pub fn new(track: &TrackParams, curve: &MasterCurve, velocity: f64, temperature: f64) -> Result<Self> {
        let shift = curve.log_shift("temperature", temperature)?;
        let log_at = shift.log_at;
        let omega_min = track.omega_min(velocity);
        let (gp, gpp, out) = curve.moduli_reduced(omega_min, shift);
        Ok(Excitation { log_at, shift, omega_min, modulus_min: gp.hypot(gpp), extrapolated: out })
    }
}

/// The contact chain (Eqs. 13, 15, 17) at pressure σ0 (Pa) for the excitation `ex`.
pub fn solve_point(
    track: &TrackParams,
    gap: &GapSolver,
    curve: &MasterCurve,
    ex: &Excitation,
    pressure: f64,
) -> Result<Coupling> {
    let dist = gap.distribution();
    // Eq. 13: ln F^s_{3/2}(t_s) = ln σ0 − ln A − ln |G*(ω_min)|
    let ln_y = pressure.ln() - track.ln_eq13_factor() - ex.modulus_min.ln();
    let (t_s, ln_f32) = gap.solve_ln(ln_y)?;
    let t = gap_from_summit_gap(t_s, track.summit_scale, track.summit_shift, track.sigma);
    let f0 = dist.gw(0.0, t);
    let f1 = dist.gw(1.0, t);
    let f32 = ln_f32.exp();
    let mut c = Coupling {
        gap: t,
        summit_gap: t_s,
        f0,
        f1,
        f32,
        extrapolated: ex.extrapolated,
        ..Default::default()
    };
    let nan = f64::NAN;
    if f0 <= 0.0 {
        (c.lambda_min, c.omega_max, c.modulus_max, c.contact_area) = (nan, nan, nan, nan);
        c.extrapolated = window_outside_table(curve, ex, nan);
        return Ok(c);
    }
    let e = 3.0 * track.d - 6.0;
    let ln_cq = track.ln_eq15_factor() + f0.ln() - ln_f32;
    let ln_g1 = ex.modulus_min.ln();
    let ln_modulus = |x: f64| {
        let (gp, gpp, _) = curve.moduli_reduced(ex.omega_min * (-x).exp(), ex.shift);
        gp.hypot(gpp).ln()
    };
    let x = if ln_cq >= 0.0 {
        c.confined = true;
        0.0
    } else {
        let mut h = |x: f64| e * x - ln_cq - (ln_modulus(x) - ln_g1);
        // the floor of λ_min: 12 decades below ξ∥, and never below the smallest length at
        // which continuum viscoelasticity means anything (a reading, readings.rs)
        let floor = CONTACT_LAMBDA_FLOOR_RATIO.ln().max((MIN_COUPLING_LENGTH / track.xi_par).ln());
        if floor >= 0.0 {
            (c.lambda_min, c.omega_max, c.modulus_max, c.contact_area) = (nan, nan, nan, nan);
            c.extrapolated = window_outside_table(curve, ex, nan);
            return Ok(c);
        }
        let h0 = -ln_cq;
        let mut hi = 0.0;
        let mut fhi = h0;
        let mut lo = (ln_cq / e).max(floor);
        let mut flo = h(lo);
        while flo > 0.0 {
            if lo <= floor {
                break;
            }
            hi = lo;
            fhi = flo;
            lo = (lo - CONTACT_BRACKET_STEP).max(floor);
            flo = h(lo);
        }
        if flo > 0.0 {
            (c.lambda_min, c.omega_max, c.modulus_max, c.contact_area) = (nan, nan, nan, nan);
            c.extrapolated = window_outside_table(curve, ex, nan);
            return Ok(c);
        }
        brent_root(&mut h, (lo, flo), (hi, fhi), CONTACT_XTOL, CONTACT_FTOL, CONTACT_MAX_ITER)?.0
    };
    let ln_g2 = ln_modulus(x);
    c.solved = true;
    c.lambda_min = track.xi_par * x.exp();
    c.omega_max = ex.omega_min * (-x).exp();
    c.modulus_max = ln_g2.exp();
    // Eq. 17
    let (d2, d4) = (2.0 * track.d - 2.0, 2.0 * track.d - 4.0);
    let ln_a3 = 2.0 * d4.ln() + track.xi_par.ln() + 2.0 * f0.ln() + ln_f32 + ln_g1
        - EQ17_DENOMINATOR.ln()
        - 1.5 * track.sigma_s().ln()
        - 2.0 * d2.ln()
        - track.xi_perp.ln()
        - ln_g2;
    c.contact_area = (ln_a3 / 3.0).exp();
    c.extrapolated = window_outside_table(curve, ex, c.omega_max);
    Ok(c)
}

/// Whether the excitation window [ω_min, ω_max] (`omega_max` NaN: ω_min alone), reduced to
/// T_ref, leaves a tabulated master curve (probes of the root searches outside the window do
/// not count).
pub fn window_outside_table(curve: &MasterCurve, ex: &Excitation, omega_max: f64) -> bool {
    match curve.source() {
        Source::Table(t) => {
            let (lo, hi) = t.log_omega_range();
            let a = ex.omega_min.log10() + ex.log_at;
            let b = if omega_max.is_finite() { omega_max.log10() + ex.log_at } else { a };
            a < lo || b > hi
        }
        _ => false,
    }
}
