//! Tread deformation friction (Eqs. 2–6 of the paper, docs/model.md §5): the hysteresis of
//! the tread blocks deformed by the contact friction μ_C,
//!
//! ```text
//! μ_D = π G″ γ_0² A_0 h/(F_N l) = π σ0 h μ_C² J″/L,   γ_0 = μ_C σ0/|G*|,   J″ = G″/|G*|²,
//! μ = μ_C + μ_D = μ_C (1 + π σ0 h μ_C J″/L)
//! ```
//!
//! with σ0 = F_N/A_0 and l = L + d ≈ L (slip S ≪ 1). The moduli are the linear ones of the
//! master curve at (ω, T) (the paper's stress dependence of G″ is not modelled). The paper's
//! example, σ0 = 0.3 MPa, J″ = 3e-7 1/Pa, μ_C = 1, L = 10 h, gives μ = 1.0283 μ_C.

use std::f64::consts::PI;

use rayon::prelude::*;

use crate::error::{Error, Result};
use crate::material::{MasterCurve, Quantity};

/// μ_D, μ and their intermediates per point (each of the broadcast length).
#[derive(Debug, Clone, Default, PartialEq)]
pub struct TreadMap {
    /// μ_D (Eqs. 3–6).
    pub mu_d: Vec<f64>,
    /// μ = μ_C + μ_D (Eq. 2).
    pub mu: Vec<f64>,
    /// γ_0 = μ_C σ0/|G*| (Eq. 4).
    pub strain_amplitude: Vec<f64>,
    /// J″ = G″/|G*|² (Eq. 6), 1/Pa.
    pub loss_compliance: Vec<f64>,
    /// (ω, T) reduced to T_ref lay outside a tabulated master curve built with extrapolation.
    pub extrapolated: Vec<bool>,
}

fn at(a: &[f64], i: usize) -> f64 {
    a[if a.len() == 1 { 0 } else { i }]
}

/// Eqs. 2–6 at broadcast points: `mu_c` (≥ 0), `pressure` σ0 (Pa), `tread_height` h (m),
/// `footprint_length` L (m), `omega` (rad/s) and `temperature` (°C), each of the common
/// length n or of length 1, every value checked (finite; μ_C ≥ 0, the others > 0) before any
/// work; the master curve refuses ω or T outside its domain.
pub fn tread_deformation(
    curve: &MasterCurve,
    mu_c: &[f64],
    pressure: &[f64],
    tread_height: &[f64],
    footprint_length: &[f64],
    omega: &[f64],
    temperature: &[f64],
) -> Result<TreadMap> {
    let named = [
        ("mu_c", mu_c),
        ("pressure", pressure),
        ("tread_height", tread_height),
        ("footprint_length", footprint_length),
        ("omega", omega),
        ("T", temperature),
    ];
    let n = named.iter().map(|(_, a)| a.len()).max().unwrap_or(0);
    for (name, a) in named {
        if a.is_empty() {
            return Err(Error::data(name, "empty array"));
        }
        if a.len() != 1 && a.len() != n {
            return Err(Error::data(name, format!("{} values do not broadcast against {n} points", a.len())));
        }
    }
    for (name, a, zero_ok) in [
        ("mu_c", mu_c, true),
        ("pressure", pressure, false),
        ("tread_height", tread_height, false),
        ("footprint_length", footprint_length, false),
    ] {
        let ok = |v: &f64| v.is_finite() && (*v > 0.0 || (zero_ok && *v == 0.0));
        if let Some(i) = a.par_iter().position_first(|v| !ok(v)) {
            let want = if zero_ok { ">= 0" } else { "> 0" };
            return Err(Error::data(name, format!("value {} at index {i} must be finite and {want}", a[i])));
        }
    }
    let e = curve.evaluate(omega, temperature, &[Quantity::Modulus, Quantity::LossCompliance], true)?;
    let (modulus, j2) = (&e.values[0], &e.values[1]);
    let point = |i: usize| {
        let (mc, p) = (at(mu_c, i), at(pressure, i));
        let j = at(j2, i);
        let mu_d = PI * p * at(tread_height, i) * mc * mc * j / at(footprint_length, i);
        (mu_d, mc + mu_d, mc * p / at(modulus, i), j)
    };
    let rows: Vec<(f64, f64, f64, f64)> =
        crate::parallel::install(|| (0..n).into_par_iter().with_min_len(4096).map(point).collect());
    Ok(TreadMap {
        mu_d: rows.iter().map(|r| r.0).collect(),
        mu: rows.iter().map(|r| r.1).collect(),
        strain_amplitude: rows.iter().map(|r| r.2).collect(),
        loss_compliance: rows.iter().map(|r| r.3).collect(),
        extrapolated: (0..n).map(|i| e.extrapolated[if e.extrapolated.len() == 1 { 0 } else { i }]).collect(),
    })
}

#[cfg(test)]
#[path = "tests/tread.rs"]
mod tests;
