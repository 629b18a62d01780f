//! Hysteresis friction (Eq. 11 as docs/model.md §4 reduces it):
//!
//! ```text
//! μ_hys = c_H <δ> K / (σ0 ℓ²),   K = ∫_{1/ξ∥}^{1/λ_min} f S(f) G″(2π v f, T) df,
//! ```
//!
//! with the Eq. 9 spectrum S(f) = k (f/f_min)^(2D−7), k = (3 − D) ξ⊥² ξ∥, f_min = 1/ξ∥. In
//! u = ln(f/f_min) the integral is K = (3 − D)(ξ⊥²/ξ∥) ∫_0^U e^((2D−5)u) G″(ω_min e^u) du with
//! U = ln(ξ∥/λ_min): integrated in panels of [`HYSTERESIS_PANEL`] (a quarter decade), each by
//! adaptive Gauss–Kronrod to [`HYSTERESIS_RTOL`] (the integrand is positive, so the sum meets
//! the same relative tolerance). Kinks of a tabulated master curve are found by the adaptive
//! bisection. c_H and ℓ are **[readings]** ([`crate::readings::HysteresisPrefactor`],
//! [`crate::readings::SpectrumLength`]; default c_H = π, ℓ = ξ⊥).

use crate::contact::coupling::{Excitation, TrackParams};
use crate::error::{Error, Result};
use crate::material::MasterCurve;
use crate::numerics::integrate;
use crate::tolerances::{HYSTERESIS_PANEL, HYSTERESIS_RTOL};

/// The integrand of K in u and its prefactor (3 − D) ξ⊥²/ξ∥, for one excitation.
pub struct Integrand<'a> {
    curve: &'a MasterCurve,
    ex: Excitation,
    exponent: f64,
    prefactor: f64,
}

impl<'a> Integrand<'a> {
    /// The integrand at velocity/temperature state `ex`.
    pub fn new(track: &TrackParams, curve: &'a MasterCurve, ex: Excitation) -> Self {
        Integrand {
            curve,
            ex,
            exponent: 2.0 * track.d - 5.0,
            prefactor: (3.0 - track.d) * track.xi_perp * track.xi_perp / track.xi_par,
        }
    }

    #[inline]
    fn value(&self, u: f64) -> f64 {
        let (_, gpp, _) = self.curve.moduli_reduced(self.ex.omega_min * u.exp(), self.ex.shift);
        (self.exponent * u).exp() * gpp
    }

    /// ∫_a^b of the integrand in u, without the prefactor.
    pub fn panel(&self, a: f64, b: f64) -> Result<f64> {
        let q = integrate(|u| self.value(u), a, b, HYSTERESIS_RTOL, 0.0);
        if !q.converged {
            return Err(Error::NoConvergence {
                method: "hysteresis integral (Eq. 11)",
                reason: format!("panel [{a}, {b}] in ln(f/f_min): estimate {} ± {}", q.value, q.error),
            });
        }
        Ok(q.value)
    }

    /// Cumulative panel integrals: c[j] = ∫_0^(j Δ), j = 0..=ceil(U/Δ).
    pub fn table(&self, u_max: f64) -> Result<Vec<f64>> {
        let m = (u_max / HYSTERESIS_PANEL).ceil().max(0.0) as usize;
        let mut c = Vec::with_capacity(m + 1);
        c.push(0.0);
        let mut s = 0.0;
        for j in 0..m {
            s += self.panel(j as f64 * HYSTERESIS_PANEL, (j + 1) as f64 * HYSTERESIS_PANEL)?;
            c.push(s);
        }
        Ok(c)
    }

    /// K (Pa m) up to U = ln(ξ∥/λ_min), from a cumulative table (if it reaches U) or panel by panel.
    pub fn k(&self, u: f64, table: Option<&[f64]>) -> Result<f64> {
        if u <= 0.0 {
            return Ok(0.0);
        }
        let j = (u / HYSTERESIS_PANEL).floor() as usize;
        let base = match table {
            Some(c) if j < c.len() => c[j],
            _ => {
                let mut s = 0.0;
                for i in 0..j {
                    s += self.panel(i as f64 * HYSTERESIS_PANEL, (i + 1) as f64 * HYSTERESIS_PANEL)?;
                }
                s
            }
        };
        let a = j as f64 * HYSTERESIS_PANEL;
        let rest = if u > a { self.panel(a, u)? } else { 0.0 };
        Ok(self.prefactor * (base + rest))
    }
}

/// μ_hys = c_H <δ> K/(σ0 ℓ²), ℓ the spectrum length (m).
#[inline]
pub fn mu_hys(c_h: f64, penetration: f64, k: f64, pressure: f64, length: f64) -> f64 {
    c_h * penetration * k / (pressure * length * length)
}
