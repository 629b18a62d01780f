//! The μ–slip curves as the paper prints them, over the sliding ratio α_s (Eqs. 35, 41, 42).
//!
//! * f₁(α_s; γ) = 3γ [α_s − (2 − 1/γ) α_s² + (1 − 2/(3γ)) α_s³] (Eq. 35): μ/μ_0 for n = 0,
//!   where α_s = S_a/S*_aC (Eq. 30).
//! * f₂(α_s; n) (Eq. 41, Eq. 42 for n = 1/3) as published,
//!   `3γ (α_s (1 − α_s)² + 4^(1−n)/(2γ) [B(2 − n, 2 − n) − (1 − α_s)^(2−n)/(2 − n)
//!   ₂F₁(n − 1, 2 − n; 3 − n; 1 − α_s)])`, whose bracket is B(α_s; 2 − n, 2 − n) (DLMF 8.17.8
//!   with the symmetry of B(x; a, a)). Its stick term α_s(1 − α_s)² is the n = 0 form
//!   (r_a = α_s), so for n > 0 it differs from the self-consistent μ(α_s) of
//!   [`crate::tire::brush`]; it is offered by name for the paper's figures 8 and 9.
//!   f₂(·; 0) = f₁, f₂(0; n) = 0, f₂(1; 1/3)/f₂(1; 0) = 1.1088.

use rayon::prelude::*;

use crate::error::{check_positive, Error, Result};
use crate::parallel;
use crate::tire::beta::SymmetricBeta;
use crate::tire::check_exponent;
use crate::tolerances::TIRE_PAR_CHUNK;

fn check_sliding_ratios(alpha_s: &[f64]) -> Result<()> {
    match alpha_s.par_iter().position_first(|s| !(0.0..=1.0).contains(s)) {
        None => Ok(()),
        Some(i) => Err(Error::data(
            "alpha_s",
            format!("value {} at index {i} is not a sliding ratio in [0, 1]", alpha_s[i]),
        )),
    }
}

fn map(alpha_s: &[f64], f: impl Fn(f64) -> f64 + Sync) -> Vec<f64> {
    let mut out = vec![0.0; alpha_s.len()];
    parallel::install(|| {
        out.par_chunks_mut(TIRE_PAR_CHUNK).zip(alpha_s.par_chunks(TIRE_PAR_CHUNK)).for_each(|(o, s)| {
            for (o, &s) in o.iter_mut().zip(s) {
                *o = f(s);
            }
        })
    });
    out
}

/// f₁(α_s; γ) (Eq. 35) at every sliding ratio in [0, 1]; γ = μ_s/μ_0 > 0.
///
/// # Errors
/// [`Error::InvalidData`] naming `alpha_s` for a value outside [0, 1] or NaN;
/// [`Error::InvalidParameter`] for γ not finite and > 0.
pub fn f1(alpha_s: &[f64], gamma: f64) -> Result<Vec<f64>> {
    check_positive("gamma", gamma)?;
    check_sliding_ratios(alpha_s)?;
    let (b, c) = (2.0 - 1.0 / gamma, 1.0 - 2.0 / (3.0 * gamma));
    Ok(map(alpha_s, |s| 3.0 * gamma * s * (1.0 - s * (b - c * s))))
}

/// f₂(α_s; n) as published (Eq. 41) at every sliding ratio in [0, 1]; γ > 0, n in [0, 1).
///
/// # Errors
/// As [`f1`], and [`Error::InvalidParameter`] for n outside [0, 1).
pub fn f2_published(alpha_s: &[f64], gamma: f64, n: f64) -> Result<Vec<f64>> {
    check_positive("gamma", gamma)?;
    check_exponent("n", n)?;
    check_sliding_ratios(alpha_s)?;
    let beta = SymmetricBeta::new(2.0 - n);
    let slide = 1.5 * 4f64.powf(1.0 - n);
    Ok(map(alpha_s, |s| {
        let a = 1.0 - s;
        3.0 * gamma * s * a * a + slide * beta.lower(s, s.ln(), a, (-s).ln_1p())
    }))
}

#[cfg(test)]
#[path = "tests/published.rs"]
mod tests;
