//! Adhesion friction (Eq. 16): μ_adh = (τ_s/σ0)(A_c/A_0), with the interfacial shear strength
//! τ_s (Pa) a constant, a table over the sliding velocity, or values per point (a callable of
//! v sampled by the Python layer).

use crate::error::{Error, Result};
use crate::material::Pchip;

/// τ_s(v) in Pa.
#[derive(Debug, Clone)]
pub enum ShearStrength {
    /// The same τ_s ≥ 0 at every velocity.
    Constant(f64),
    /// A table: log10 τ_s interpolated over log10 v by monotone PCHIP, refused outside it.
    Table(Pchip),
    /// Given per point by the caller.
    PerPoint,
}

impl ShearStrength {
    /// A constant τ_s (finite, ≥ 0).
    pub fn constant(tau: f64) -> Result<Self> {
        if tau.is_finite() && tau >= 0.0 {
            Ok(Self::Constant(tau))
        } else {
            Err(Error::parameter("tau_s", tau, "finite and >= 0 (Pa)"))
        }
    }

    /// A table of τ_s (Pa, finite and > 0) at velocities v (m/s, finite, > 0, strictly
    /// increasing, at least 2).
    pub fn table(velocity: &[f64], tau: &[f64]) -> Result<Self> {
        if velocity.len() != tau.len() {
            return Err(Error::data(
                "tau_s",
                format!("{} velocities but {} values", velocity.len(), tau.len()),
            ));
        }
        if let Some(i) = velocity.iter().position(|v| !(v.is_finite() && *v > 0.0)) {
            return Err(Error::data(
                "tau_s",
                format!("velocity {} at index {i}; must be finite and > 0", velocity[i]),
            ));
        }
        if let Some(i) = tau.iter().position(|v| !(v.is_finite() && *v > 0.0)) {
            return Err(Error::data(
                "tau_s",
                format!("value {} at index {i}; must be finite and > 0 (Pa)", tau[i]),
            ));
        }
        // in the user's velocities, not their logarithms the table is built on
        if let Some(i) = velocity.windows(2).position(|w| w[1] <= w[0]) {
            return Err(Error::data(
                "tau_s",
                format!(
                    "velocities {} and {} m/s at indices {i}, {}; they must be strictly increasing",
                    velocity[i],
                    velocity[i + 1],
                    i + 1
                ),
            ));
        }
        let x: Vec<f64> = velocity.iter().map(|v| v.log10()).collect();
        let y: Vec<f64> = tau.iter().map(|v| v.log10()).collect();
        Pchip::new("tau_s velocity", x, "tau_s", y).map(Self::Table)
    }

    /// τ_s at velocity v (m/s).
    pub fn at(&self, velocity: f64) -> Result<f64> {
        match self {
            Self::Constant(t) => Ok(*t),
            Self::Table(p) => {
                let u = velocity.log10();
                if !p.contains(u) {
                    let (a, b) = p.range();
                    return Err(Error::data(
                        "velocity",
                        format!(
                            "v = {velocity} m/s lies outside the tau_s table ({:.6e} … {:.6e} m/s)",
                            10f64.powf(a),
                            10f64.powf(b)
                        ),
                    ));
                }
                Ok(10f64.powf(p.eval(u)))
            }
            Self::PerPoint => Err(Error::data("tau_s", "values per point were not given")),
        }
    }
}

/// μ_adh = (τ_s/σ0)(A_c/A_0) (Eq. 16).
#[inline]
pub fn mu_adh(tau_s: f64, pressure: f64, contact_area: f64) -> f64 {
    tau_s / pressure * contact_area
}
