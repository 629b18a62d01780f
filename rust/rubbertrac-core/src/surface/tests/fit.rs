//! Unit tests of `crate::surface::fit` (kept apart from the numerics).

use super::*;

/// The exact optimum for a fixed split (Hudson 1966): fit the sloped points by a line and the
/// flat ones by a constant; the break is their intersection when it falls inside the split.
fn exact_sse_min(x: &[f64], y: &[f64], plateau: Plateau) -> f64 {
    let n = x.len();
    let mut best = f64::INFINITY;
    for split in 0..=n {
        let (sl, fl): (Vec<usize>, Vec<usize>) = match plateau {
            Plateau::AboveBreak => ((0..split).collect(), (split..n).collect()),
            Plateau::BelowBreak => ((split..n).collect(), (0..split).collect()),
        };
        if sl.len() < 2 || fl.is_empty() {
            continue;
        }
        let c = fl.iter().map(|&i| y[i]).sum::<f64>() / fl.len() as f64;
        let m = sl.len() as f64;
        let (mx, my) = (sl.iter().map(|&i| x[i]).sum::<f64>() / m, sl.iter().map(|&i| y[i]).sum::<f64>() / m);
        let sxx: f64 = sl.iter().map(|&i| (x[i] - mx).powi(2)).sum();
        let sxy: f64 = sl.iter().map(|&i| (x[i] - mx) * (y[i] - my)).sum();
        let b = sxy / sxx;
        let xb = mx + (c - my) / b;
        let (lo, hi) = match plateau {
            Plateau::AboveBreak => (x[split - 1], if split < n { x[split] } else { f64::INFINITY }),
            Plateau::BelowBreak => (if split > 0 { x[split - 1] } else { f64::NEG_INFINITY }, x[split]),
        };
        if xb >= lo && xb <= hi {
            let sse: f64 = sl.iter().map(|&i| (y[i] - my - b * (x[i] - mx)).powi(2)).sum::<f64>()
                + fl.iter().map(|&i| (y[i] - c).powi(2)).sum::<f64>();
            best = best.min(sse);
        }
    }
    best
}

fn noisy(x: &[f64], f: impl Fn(f64) -> f64, amp: f64) -> Vec<f64> {
    x.iter()
        .enumerate()
        .map(|(i, &t)| f(t) + amp * ((i as f64 * 12.9898).sin() * 43758.5453).fract())
        .collect()
}

#[test]
fn exact_broken_line_is_recovered() {
    let x: Vec<f64> = (0..40).map(|i| -3.0 + 0.1 * i as f64).collect();
    let y: Vec<f64> = x.iter().map(|&t| 0.7 + 1.3 * (t + 1.234).min(0.0)).collect();
    let w = vec![1.0; x.len()];
    let l = fit_broken_line(&x, &y, &w, Plateau::AboveBreak).unwrap();
    assert!((l.c - 0.7).abs() < 1e-9 && (l.b - 1.3).abs() < 1e-9, "{l:?}");
    assert!((l.x_break + 1.234).abs() < 1e-8, "{l:?}");
    assert_eq!(l.break_at, BreakAt::Interior);
    let y2: Vec<f64> = x.iter().map(|&t| -2.0 - 0.8 * (t + 0.55).max(0.0)).collect();
    let l2 = fit_broken_line(&x, &y2, &w, Plateau::BelowBreak).unwrap();
    assert!((l2.c + 2.0).abs() < 1e-9 && (l2.b + 0.8).abs() < 1e-9 && (l2.x_break + 0.55).abs() < 1e-8);
}

#[test]
fn noisy_fit_reaches_the_exact_optimum() {
    let x: Vec<f64> = (0..60).map(|i| 0.05 * i as f64).collect();
    for (plateau, f) in [
        (Plateau::AboveBreak, Box::new(|t: f64| 1.0 + 0.9 * (t - 2.1).min(0.0)) as Box<dyn Fn(f64) -> f64>),
        (Plateau::BelowBreak, Box::new(|t: f64| 1.0 - 2.4 * (t - 0.7).max(0.0))),
    ] {
        let y = noisy(&x, f, 0.2);
        let w = vec![1.0; x.len()];
        let l = fit_broken_line(&x, &y, &w, plateau).unwrap();
        let sse = l.rms_residual.powi(2) * x.len() as f64;
        let exact = exact_sse_min(&x, &y, plateau);
        assert!(sse <= exact * (1.0 + 1e-9) + 1e-12, "{plateau:?}: {sse} vs {exact}");
        assert!(l.covariance[2][2] > 0.0 && l.covariance[1][1] > 0.0);
    }
}

#[test]
fn breaks_at_the_ends_are_reported() {
    let x: Vec<f64> = (0..20).map(|i| i as f64).collect();
    let w = vec![1.0; x.len()];
    let line: Vec<f64> = x.iter().map(|&t| 0.5 * t).collect();
    assert_eq!(fit_broken_line(&x, &line, &w, Plateau::AboveBreak).unwrap().break_at, BreakAt::HighEnd);
    assert_eq!(fit_broken_line(&x, &line, &w, Plateau::BelowBreak).unwrap().break_at, BreakAt::LowEnd);
    // Pure noise about a constant: the slope is not significant (|b| < 3 σ_b).
    let flat = noisy(&x, |_| 1.0, 1e-3);
    let l = fit_broken_line(&x, &flat, &w, Plateau::AboveBreak).unwrap();
    assert!(
        l.break_at != BreakAt::Interior || l.b.abs() < FIT_MIN_SLOPE_SIGNIFICANCE * l.covariance[1][1].sqrt()
    );
}

#[test]
fn bad_inputs_are_errors() {
    let x = [0.0, 1.0, 2.0, 3.0, 4.0, 5.0];
    let w = [1.0; 6];
    assert!(fit_broken_line(&x[..5], &x[..5], &w[..5], Plateau::AboveBreak).is_err());
    assert!(fit_broken_line(&x, &x[..5], &w, Plateau::AboveBreak).is_err());
    let mut y = x;
    y[2] = f64::NAN;
    assert!(fit_broken_line(&x, &y, &w, Plateau::AboveBreak).is_err());
    assert!(fit_broken_line(&x, &x, &[1.0, 1.0, 0.0, 1.0, 1.0, 1.0], Plateau::AboveBreak).is_err());
    assert!(fit_broken_line(&[1.0; 6], &x, &w, Plateau::AboveBreak).is_err());
    assert!(fit_broken_line(&[5.0, 4.0, 3.0, 2.0, 1.0, 0.0], &x, &w, Plateau::AboveBreak).is_err());
}

/// Exact Eq. 8 at every lag of a profile of n points: D, ξ⊥, ξ∥ recovered to rounding.
#[test]
fn fit_hdc_recovers_exact_eq8() {
    let (d, xp, xl, dx, n) = (2.35, 1.18e-3, 4.2e-3, 4.2e-5, 20_000usize);
    let lag: Vec<f64> = (1..n / 5).map(|k| k as f64 * dx).collect();
    let cz: Vec<f64> =
        lag.iter().map(|&l| if l < xl { xp * xp * (l / xl).powf(6.0 - 2.0 * d) } else { xp * xp }).collect();
    let count: Vec<i64> = (1..n / 5).map(|k| (n - k) as i64).collect();
    let (lo, hi) = default_lag_range(&lag, &count, dx).unwrap();
    assert!((lo - 3.0 * dx).abs() < 1e-15 && (hi - 0.1 * (n - 1) as f64 * dx).abs() < 1e-12, "{lo} {hi}");
    let fit = fit_hdc(&lag, &cz, &count, dx, None).unwrap();
    assert!((fit.d - d).abs() < 1e-8, "{fit:?}");
    assert!((fit.xi_perp / xp - 1.0).abs() < 1e-8 && (fit.xi_par / xl - 1.0).abs() < 1e-6, "{fit:?}");
    assert!(fit.rms_log_residual < 1e-8 && fit.d_err < 1e-6);
}

/// The exact Eq. 9-implied C_z at every lag: D, ξ⊥, ξ∥ recovered to the LM tolerance.
#[test]
fn fit_hdc_eq9_recovers_the_exact_eq9_implied_cz() {
    use crate::surface::synth::{SelfAffineSpectrum, SpectrumModel};
    for (d, xp, xl) in [(2.1, 1e-3, 4.2e-3), (2.35, 1.18e-3, 4.2e-3), (2.5, 1e-3, 4.2e-3), (2.8, 2e-3, 1e-2)]
    {
        let (dx, n) = (xl / 100.0, 20_000usize);
        let spec = SelfAffineSpectrum::new(d, xp, xl, SpectrumModel::Eq9).unwrap();
        let lag: Vec<f64> = (1..n / 5).map(|k| k as f64 * dx).collect();
        let cz: Vec<f64> = lag.iter().map(|&l| spec.hdc(l)).collect();
        let count: Vec<i64> = (1..n / 5).map(|k| (n - k) as i64).collect();
        let fit = fit_hdc_model(&lag, &cz, &count, dx, None, HdcModel::Eq9).unwrap();
        assert!((fit.d - d).abs() < 1e-8, "{fit:?}");
        assert!((fit.xi_perp / xp - 1.0).abs() < 1e-8 && (fit.xi_par / xl - 1.0).abs() < 1e-8, "{fit:?}");
        assert!(fit.rms_log_residual < 1e-9 && fit.d_err < 1e-8, "{fit:?}");
        // The same points as the Eq. 8 fit.
        let e8 = fit_hdc_model(&lag, &cz, &count, dx, None, HdcModel::Eq8).unwrap();
        assert_eq!((e8.range, e8.n_points), (fit.range, fit.n_points));
    }
}

#[test]
fn fit_hdc_eq9_of_a_pure_power_law_has_no_plateau() {
    let lag: Vec<f64> = (1..500).map(|k| k as f64 * 1e-4).collect();
    let count: Vec<i64> = (1..500).map(|k| 1000 - k as i64).collect();
    let power: Vec<f64> = lag.iter().map(|l| l.powf(1.3)).collect();
    let e = fit_hdc_eq9(&lag, &power, &count, 1e-4, None).unwrap_err();
    assert!(e.to_string().contains("no plateau"), "{e}");
}

#[test]
fn fit_psd_recovers_exact_eq9() {
    let (d, xp, xl) = (2.2, 2e-3, 1e-2);
    let k = (3.0 - d) * xp * xp * xl;
    let f: Vec<f64> = (0..5000).map(|m| m as f64 * 2.0).collect();
    let s: Vec<f64> =
        f.iter().map(|&f| if f * xl <= 1.0 { k } else { k * (f * xl).powf(2.0 * d - 7.0) }).collect();
    let fit = fit_psd(&f, &s, None).unwrap();
    // Averaging S over a log bin of width w = ln 10 / 20 raises a power law f^(−β) by about
    // β² w²/24 ≈ 0.4 % (β = 2.6) against the plateau: the break moves by ~0.2 %.
    assert!((fit.d - d).abs() < 1e-3, "{fit:?}");
    assert!((fit.xi_perp / xp - 1.0).abs() < 5e-3 && (fit.xi_par / xl - 1.0).abs() < 5e-3, "{fit:?}");
}

#[test]
fn constant_and_featureless_hdc_are_insufficient() {
    let lag: Vec<f64> = (1..500).map(|k| k as f64 * 1e-4).collect();
    let count: Vec<i64> = (1..500).map(|k| 1000 - k as i64).collect();
    let zero = vec![1e-40; lag.len()];
    let e = fit_hdc(&lag, &zero, &count, 1e-4, None).unwrap_err();
    assert!(matches!(e, Error::InsufficientData { .. }), "{e}");
    let power: Vec<f64> = lag.iter().map(|l| l.powf(1.3)).collect();
    let e = fit_hdc(&lag, &power, &count, 1e-4, None).unwrap_err();
    assert!(e.to_string().contains("no plateau"), "{e}");
    let flat = noisy(&lag, |_| 1e-6, 1e-9);
    let e = fit_hdc(&lag, &flat, &count, 1e-4, None).unwrap_err();
    assert!(matches!(e, Error::InsufficientData { .. }), "{e}");
}

#[test]
fn log_thin_keeps_small_lags_and_thins_large_ones() {
    let x: Vec<f64> = (1..=10_000).map(|k| k as f64).collect();
    let idx = log_thin(&x);
    assert_eq!(&idx[..3], &[0, 1, 2]);
    assert_eq!(*idx.last().unwrap(), x.len() - 1);
    assert!(idx.len() <= 4 * FIT_POINTS_PER_DECADE as usize + 2, "{}", idx.len());
    assert!(idx.windows(2).all(|p| p[1] > p[0]));
}
