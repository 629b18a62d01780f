//! Eq. 9: the broken-line fit of a power spectrum, and its frequency range.

#[cfg(doc)]
use super::fit_hdc;
use super::{
    check_abscissa, check_ordinate, check_range, check_self_affine, check_slope_significant, fit_broken_line,
    in_range, BreakAt, Plateau, SelfAffineFit,
};
use crate::error::{Error, Result};
#[cfg(doc)]
use crate::surface::synth::{SelfAffineSpectrum, SpectrumModel};
use crate::tolerances::{
    FIT_HDC_FIRST_LAG_SAMPLES, FIT_MIN_SEGMENT_POINTS, FIT_POINTS_PER_DECADE, FIT_PSD_MIN_BIN_VALUES,
};

/// The default frequency range of [`fit_psd`]: every f > 0 up to 2/[`FIT_HDC_FIRST_LAG_SAMPLES`]
/// of the highest frequency, i.e. wavelengths ≥ 3·dx when the highest frequency is the Nyquist
/// frequency 1/(2 dx) — the same rule as the first lag of the C_z fit.
///
/// # Errors
/// No positive frequency.
pub fn default_frequency_range(f: &[f64]) -> Result<(f64, f64)> {
    let lo = f.iter().copied().filter(|v| v.is_finite() && *v > 0.0).fold(f64::INFINITY, f64::min);
    let hi = f.iter().copied().filter(|v| v.is_finite()).fold(0.0, f64::max);
    if !lo.is_finite() || hi <= 0.0 {
        return Err(Error::insufficient("f", "no positive frequency"));
    }
    Ok((lo, hi * 2.0 / FIT_HDC_FIRST_LAG_SAMPLES))
}

/// Fit of Eq. 9 to a one-sided power spectrum: D, ξ⊥, ξ∥ with standard errors (the cross-check
/// of [`fit_hdc`]).
///
/// `f` (cycles/m, increasing; f = 0 allowed and ignored) and `s` (m³, one-sided, Σ S Δf =
/// variance). The values with f in `f_range` (default [`default_frequency_range`]), f > 0 and
/// S > 0 finite are averaged in log-spaced bins of [`FIT_POINTS_PER_DECADE`] per decade (bins
/// with fewer than [`FIT_PSD_MIN_BIN_VALUES`] values are merged with the next), each bin giving
/// x = mean ln f, y = ln(mean S) and the weight w = number of values in the bin (the inverse
/// variance of the log of a mean of n independent spectral estimates is ∝ n). The broken line
/// with the plateau below the break gives b = 2D − 7, c = ln k, x_b = ln f_min:
/// D = (b + 7)/2, ξ∥ = 1/f_min, ξ⊥ = sqrt(k / ((3 − D) ξ∥)).
///
/// # Errors
/// As [`fit_hdc`], in terms of frequencies.
pub fn fit_psd(f: &[f64], s: &[f64], f_range: Option<(f64, f64)>) -> Result<SelfAffineFit> {
    if f.len() != s.len() || f.is_empty() {
        return Err(Error::data("psd", format!("f and psd have lengths {} and {}", f.len(), s.len())));
    }
    check_abscissa("f", f, true)?;
    check_ordinate("psd", s)?;
    let range = match f_range {
        Some(r) => check_range("f_range", r)?,
        None => default_frequency_range(f)?,
    };
    let (lo, hi) = range;
    let sel: Vec<usize> = (0..f.len())
        .filter(|&i| f[i] > 0.0 && s[i].is_finite() && s[i] > 0.0 && in_range(f[i], range))
        .collect();
    if sel.is_empty() {
        return Err(Error::insufficient(
            "psd",
            format!("no positive finite S in the frequency range {lo:.4e}..{hi:.4e} 1/m"),
        ));
    }
    // Log-spaced bins, merged up to FIT_PSD_MIN_BIN_VALUES values each.
    let step = std::f64::consts::LN_10 / FIT_POINTS_PER_DECADE;
    let l0 = f[sel[0]].ln();
    let bin_of = |i: usize| ((f[i].ln() - l0) / step).floor() as i64;
    let mut groups: Vec<Vec<usize>> = Vec::new();
    let mut cur: Vec<usize> = Vec::new();
    for &i in &sel {
        if let Some(&prev) = cur.last() {
            if bin_of(i) != bin_of(prev) && cur.len() >= FIT_PSD_MIN_BIN_VALUES {
                groups.push(std::mem::take(&mut cur));
            }
        }
        cur.push(i);
    }
    if !cur.is_empty() {
        match groups.last_mut() {
            Some(last) if cur.len() < FIT_PSD_MIN_BIN_VALUES => last.extend(cur),
            _ => groups.push(cur),
        }
    }
    let min_points = 2 * FIT_MIN_SEGMENT_POINTS;
    if groups.len() < min_points {
        return Err(Error::insufficient(
            "psd",
            format!(
                "only {} frequency bins in {lo:.4e}..{hi:.4e} 1/m; the Eq. 9 fit needs at least {min_points}",
                groups.len()
            ),
        ));
    }
    let (mut x, mut y, mut w) = (Vec::new(), Vec::new(), Vec::new());
    for g in &groups {
        let m = g.len() as f64;
        x.push(g.iter().map(|&i| f[i].ln()).sum::<f64>() / m);
        y.push((g.iter().map(|&i| s[i]).sum::<f64>() / m).ln());
        w.push(m);
    }
    let line = fit_broken_line(&x, &y, &w, Plateau::BelowBreak)?;
    let (f_lo, f_hi) = (f[sel[0]], f[sel[sel.len() - 1]]);
    let where_ = format!(
        "the fitted frequencies {f_lo:.4e}..{f_hi:.4e} 1/m (wavelengths {:.4e}..{:.4e} m)",
        1.0 / f_hi,
        1.0 / f_lo
    );
    match line.break_at {
        BreakAt::LowEnd => {
            return Err(Error::insufficient(
                "psd",
                format!(
                    "the PSD shows no plateau within {where_} (best break at {:.4e} 1/m, fewer than \
                     {FIT_MIN_SEGMENT_POINTS} bins below it): ξ∥ and ξ⊥ are not determined; include lower \
                     frequencies (a longer profile)",
                    line.x_break.exp()
                ),
            ))
        }
        BreakAt::HighEnd => {
            return Err(Error::insufficient(
                "psd",
                format!(
                    "the PSD shows no power-law part within {where_} (best break at {:.4e} 1/m, fewer than \
                     {FIT_MIN_SEGMENT_POINTS} bins above it): D is not determined; include higher frequencies",
                    line.x_break.exp()
                ),
            ))
        }
        BreakAt::Interior => {}
    }
    check_slope_significant(&line, "psd", &where_)?;
    let d = (line.b + 7.0) / 2.0;
    check_self_affine("psd", d, line.b, "2D − 7", &where_)?;
    let cov = &line.covariance;
    let xi_par = (-line.x_break).exp();
    let k = line.c.exp();
    let xi_perp = (k / ((3.0 - d) * xi_par)).sqrt();
    // ln ξ⊥ = ½ [c − ln(3 − D) + x_b], 3 − D = −(1 + b)/2: gradient in (c, b, x_b).
    let g = [0.5, 1.0 / (4.0 * (3.0 - d)), 0.5];
    let var_ln_perp: f64 =
        (0..3).flat_map(|r| (0..3).map(move |c| (r, c))).map(|(r, c)| g[r] * cov[r][c] * g[c]).sum();
    Ok(SelfAffineFit {
        d,
        xi_perp,
        xi_par,
        d_err: cov[1][1].sqrt() / 2.0,
        xi_perp_err: xi_perp * var_ln_perp.max(0.0).sqrt(),
        xi_par_err: xi_par * cov[2][2].sqrt(),
        range: (1.0 / f_hi, 1.0 / f_lo),
        n_points: line.n_points,
        rms_log_residual: line.rms_residual,
    })
}
