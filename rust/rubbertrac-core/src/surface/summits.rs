//! Summit distribution on the largest roughness scale (docs/model.md §1 **\[reading\]**).
//!
//! The summits are the maxima of z over consecutive, non-overlapping windows of `w` samples
//! along each row, `w = round(window / dx)` (the window is ξ∥ in the model). With the mean plane
//! z̄ (the mean of all finite heights of the profile or scan) and σ their rms about it,
//!
//! ```text
//! h_j = max_{i ∈ window j, z_i finite} z_i − z̄          (summit heights from the mean plane)
//! s   = std(h) / σ,     z_0 = mean(h)                   (std with ddof = 0)
//! φ_s(z) = φ((z − z_0)/s) / s                            (the affine image of φ)
//! ```
//!
//! Rules, each a decision recorded here:
//! * the windows start at the first sample of each row; the incomplete window at the end of a
//!   row (fewer than `w` samples) is dropped, so every summit is the maximum over the same
//!   length;
//! * NaN (dropouts) are ignored inside a window, but a window with fewer than
//!   [`SUMMIT_MIN_FINITE_FRACTION`] × w finite samples yields no summit (its maximum would be
//!   biased low); such windows are counted in [`Summits::skipped`].

use rayon::prelude::*;

use super::distribution::moments_in_pool;
use super::Profiles;
use crate::error::{check_positive, Error, Result};
use crate::parallel;
use crate::tolerances::{CONSTANT_PROFILE_RTOL, SUMMIT_MIN_FINITE_FRACTION};

/// Summits of a profile or scan and the affine parameters of φ_s.
#[derive(Debug, Clone, PartialEq)]
pub struct Summits {
    /// Summit heights h_j from the mean plane, row after row, window after window.
    pub heights: Vec<f64>,
    /// The mean plane z̄ (mean of all finite heights), in the unit of the heights.
    pub mean_plane: f64,
    /// rms σ of the finite heights about the mean plane (ddof = 0).
    pub sigma: f64,
    /// Affine scale s = std(h) / σ (dimensionless).
    pub scale: f64,
    /// Affine shift z_0 = mean(h), in the unit of the heights.
    pub shift: f64,
    /// Window length w in samples.
    pub window: usize,
    /// Complete windows examined (all rows).
    pub windows: usize,
    /// Complete windows that yielded no summit (too few finite samples).
    pub skipped: usize,
}

/// The window length in samples, `round(window / dx)`, checked against the profile length.
///
/// # Errors
/// [`Error::InvalidParameter`] — `dx` or `window` not finite and > 0; fewer than 2 samples;
/// more samples than a profile has.
pub fn window_samples(dx: f64, window: f64, cols: usize) -> Result<usize> {
    let dx = check_positive("dx", dx)?;
    let window = check_positive("window", window)?;
    let w = (window / dx).round();
    if w < 2.0 {
        return Err(Error::parameter("window", window, "at least 2 samples (>= 1.5 dx after rounding)"));
    }
    if w > cols as f64 {
        return Err(Error::parameter(
            "window",
            format!("{window} ({w} samples)"),
            "at most the profile length (cols · dx)",
        ));
    }
    Ok(w as usize)
}

/// The summit window of a track in samples, `round(window / dx)`, for profiles of `cols`
/// points: `given` when the caller chose it (`summit_window=`), else it is the data's ξ∥ and a
/// window that does not fit is a shortcoming of the data, not of an argument.
///
/// # Errors
/// `dx` (or a given window) not finite and > 0; [`Error::InsufficientData`] for a window
/// longer than a profile, or a window of the data shorter than 2 samples;
/// [`Error::InvalidParameter`] for a given window shorter than 2 samples.
pub fn track_window(dx: f64, window: f64, cols: usize, given: bool) -> Result<usize> {
    use crate::io::tokens::format_g;
    let dx = check_positive("dx", dx)?;
    if given {
        check_positive("summit_window", window)?;
    }
    let w = (window / dx).round();
    if w > cols as f64 {
        return Err(Error::insufficient(
            "z",
            format!(
                "the summit window ξ∥ = {} m is longer than a profile ({cols} points, {} m); measure a \
                 longer profile or pass summit_window",
                format_g(window, 6),
                format_g(cols as f64 * dx, 6)
            ),
        ));
    }
    if w < 2.0 || w.is_nan() {
        if given {
            return Err(Error::parameter(
                "summit_window",
                format!("{} m (dx = {} m)", format_g(window, 6), format_g(dx, 6)),
                "at least 2 samples long",
            ));
        }
        return Err(Error::insufficient(
            "z",
            format!(
                "the summit window ξ∥ = {} m is shorter than 2 samples (dx = {} m); pass summit_window",
                format_g(window, 6),
                format_g(dx, 6)
            ),
        ));
    }
    Ok(w as usize)
}

/// Maximum of the finite values of one window, or `None` when fewer than the required fraction
/// of its samples are finite.
fn window_max(c: &[f64]) -> Option<f64> {
    let (mut m, mut n) = (f64::NEG_INFINITY, 0usize);
    for &v in c {
        if v.is_finite() {
            n += 1;
            if v > m {
                m = v;
            }
        }
    }
    (n as f64 >= SUMMIT_MIN_FINITE_FRACTION * c.len() as f64 && n > 0).then_some(m)
}

/// Summits over windows of `window` (same unit as `dx`) and their affine parameters s, z_0.
///
/// # Errors
/// * [`Error::InvalidParameter`] — see [`window_samples`].
/// * [`Error::InvalidData`] — every height NaN.
/// * [`Error::InsufficientData`] — a constant profile (σ = 0); fewer than 2 summits; all
///   summits equal (s = 0).
pub fn summits(z: Profiles, dx: f64, window: f64) -> Result<Summits> {
    let w = window_samples(dx, window, z.cols())?;
    parallel::install(|| {
        let m = moments_in_pool(z.as_slice())?;
        let rows: Vec<&[f64]> = z.iter_rows().collect();
        let per_row: Vec<(Vec<f64>, usize)> = rows
            .par_iter()
            .map(|row| {
                let maxima: Vec<Option<f64>> = row.par_chunks_exact(w).map(window_max).collect();
                let skipped = maxima.iter().filter(|v| v.is_none()).count();
                (maxima.into_iter().flatten().map(|v| v - m.mean).collect(), skipped)
            })
            .collect();
        let windows = z.rows() * (z.cols() / w);
        let skipped = per_row.iter().map(|r| r.1).sum();
        let heights: Vec<f64> = per_row.into_iter().flat_map(|r| r.0).collect();
        if heights.len() < 2 {
            return Err(Error::insufficient(
                "z",
                format!(
                    "{} summit(s) from {windows} windows of {w} samples ({skipped} with fewer than \
                     {:.0} % finite samples); at least 2 are needed",
                    heights.len(),
                    100.0 * SUMMIT_MIN_FINITE_FRACTION
                ),
            ));
        }
        let n = heights.len() as f64;
        let shift = heights.iter().sum::<f64>() / n;
        let var = heights.iter().map(|h| (h - shift) * (h - shift)).sum::<f64>() / n;
        let sd = var.sqrt();
        let top = heights.iter().fold(0.0f64, |a, h| a.max(h.abs()));
        if sd <= CONSTANT_PROFILE_RTOL * top || sd == 0.0 {
            return Err(Error::insufficient(
                "z",
                format!("all {} summits have the same height {shift:e}; s would be 0", heights.len()),
            ));
        }
        Ok(Summits {
            heights,
            mean_plane: m.mean,
            sigma: m.sigma,
            scale: sd / m.sigma,
            shift,
            window: w,
            windows,
            skipped,
        })
    })
}

#[cfg(test)]
#[path = "tests/summits.rs"]
mod tests;
