//! What the self-affine descriptors D, ξ⊥, ξ∥ of a track say by themselves (docs/model.md §1):
//! Eq. 8's C_z, Eq. 9's spectrum and its topothesy, the C_z implied by Eq. 9, and the rms
//! height of either model. The one home of these relations (the fits and the synthesis use
//! them too).

use crate::error::{check_fractal_dimension, check_positive, Error, Result};
use crate::surface::fit::HdcModel;
use crate::surface::synth::{SelfAffineSpectrum, SpectrumModel};

/// Checks descriptors: 2 < D < 3, ξ⊥ and ξ∥ finite and > 0, and a finite topothesy (as
/// [`SelfAffineSpectrum::new`] checks its level, without building the spectrum).
///
/// # Errors
/// [`Error::InvalidParameter`] naming the first value outside its domain.
pub fn check(d: f64, xi_perp: f64, xi_par: f64) -> Result<()> {
    check_fractal_dimension("D", d)?;
    check_positive("xi_perp", xi_perp)?;
    check_positive("xi_par", xi_par)?;
    let k = topothesy(d, xi_perp, xi_par);
    if !(k.is_finite() && k > 0.0) {
        return Err(Error::parameter(
            "xi_perp, xi_par",
            format!("({xi_perp:e}, {xi_par:e})"),
            "lengths whose spectrum level and corner are finite",
        ));
    }
    Ok(())
}

/// Topothesy k = (3 − D) ξ⊥² ξ∥ (m³): the plateau of Eq. 9's PSD below f_min = 1/ξ∥.
#[inline]
pub fn topothesy(d: f64, xi_perp: f64, xi_par: f64) -> f64 {
    (3.0 - d) * xi_perp * xi_perp * xi_par
}

/// Eq. 9: the one-sided PSD S(f) = k (f ξ∥)^(2D−7) above f_min = 1/ξ∥, k below (m³ at f in
/// cycles/m); NaN propagates.
#[inline]
pub fn eq9_psd(d: f64, xi_perp: f64, xi_par: f64, f: f64) -> f64 {
    let t = f * xi_par;
    let t = if t < 1.0 { 1.0 } else { t }; // not f64::max: NaN must propagate
    topothesy(d, xi_perp, xi_par) * t.powf(2.0 * d - 7.0)
}

/// Eq. 8: C_z(λ) = ξ⊥² (λ/ξ∥)^(6−2D) below ξ∥, ξ⊥² above (m² at λ ≥ 0 in m); NaN propagates.
#[inline]
pub fn eq8_hdc(d: f64, xi_perp: f64, xi_par: f64, lag: f64) -> f64 {
    let t = lag / xi_par;
    let t = if t > 1.0 { 1.0 } else { t }; // not f64::min: NaN must propagate
    xi_perp * xi_perp * t.powf(6.0 - 2.0 * d)
}

/// rms height σ (m) from the C_z plateau 2σ² of `model`: ξ⊥/√2 for Eq. 8 (plateau ξ⊥²);
/// ξ⊥ √(½ + 3 − D) for the C_z implied by Eq. 9, whose plateau ξ⊥² (1 + 2(3 − D)) includes the
/// variance of the spectrum's flat part below 1/ξ∥.
#[inline]
pub fn sigma(d: f64, xi_perp: f64, model: HdcModel) -> f64 {
    match model {
        HdcModel::Eq8 => xi_perp / std::f64::consts::SQRT_2,
        HdcModel::Eq9 => xi_perp * (0.5 + 3.0 - d).sqrt(),
    }
}

/// The first value of `v` below 0 (NaN passes), as an error naming `name`.
fn check_non_negative(name: &'static str, v: &[f64]) -> Result<()> {
    match v.iter().find(|&&x| x < 0.0) {
        Some(x) => Err(Error::parameter(name, x, ">= 0")),
        None => Ok(()),
    }
}

/// C_z (m²) of `model` at the lags (m, ≥ 0; NaN propagates): Eq. 8's broken line, or the C_z
/// implied by Eq. 9's spectrum ([`SelfAffineSpectrum::hdc`]).
///
/// # Errors
/// A descriptor outside its domain (2 < D < 3, lengths finite and > 0); a negative lag.
pub fn hdc(d: f64, xi_perp: f64, xi_par: f64, model: HdcModel, lag: &[f64]) -> Result<Vec<f64>> {
    check(d, xi_perp, xi_par)?;
    check_non_negative("lag", lag)?;
    Ok(match model {
        HdcModel::Eq8 => lag.iter().map(|&l| eq8_hdc(d, xi_perp, xi_par, l)).collect(),
        HdcModel::Eq9 => {
            let spec = SelfAffineSpectrum::new(d, xi_perp, xi_par, SpectrumModel::Eq9)?;
            lag.iter().map(|&l| spec.hdc(l)).collect()
        }
    })
}

/// Eq. 9's PSD (m³) at the frequencies (cycles/m, ≥ 0; NaN propagates).
///
/// # Errors
/// A descriptor outside its domain; a negative frequency.
pub fn psd(d: f64, xi_perp: f64, xi_par: f64, f: &[f64]) -> Result<Vec<f64>> {
    check(d, xi_perp, xi_par)?;
    check_non_negative("f", f)?;
    Ok(f.iter().map(|&x| eq9_psd(d, xi_perp, xi_par, x)).collect())
}

#[cfg(test)]
#[path = "tests/descriptors.rs"]
mod tests;
