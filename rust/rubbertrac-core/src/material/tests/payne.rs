//! Unit tests of `crate::material::payne`.

use super::*;

/// The absolute Kraus form as printed by Ulmer (1996), written independently of the module.
fn absolute(g: f64, gc: f64, m: f64, g0: f64, ginf: f64, linf: f64, lmax: f64) -> (f64, f64) {
    let x = g / gc;
    let s = ginf + (g0 - ginf) / (1.0 + x.powf(2.0 * m));
    let l = linf + 2.0 * (lmax - linf) * x.powf(m) / (1.0 + x.powf(2.0 * m));
    (s, l)
}

#[test]
fn relative_form_equals_the_absolute_form_and_peaks_at_gamma_c() {
    let k = Kraus::new(0.02, 0.4, 2.0, 0.6, 0.0).unwrap();
    for g in [0.0, 1e-4, 0.005, 0.02, 0.1, 0.7] {
        let (s, l) = absolute(g, 0.02, 0.6, 10.0, 4.0, 1.0, 2.0);
        assert!((k.storage_relative(g) - s / 10.0).abs() < 1e-15);
        assert!((k.loss_relative(g) - l).abs() < 1e-15);
    }
    assert!((k.loss_relative(0.02) - 2.0).abs() < 1e-15);
    assert_eq!(k.storage_relative(0.0), 1.0);
}

#[test]
fn factors_are_ratios_to_the_reference_and_stay_finite_at_huge_amplitudes() {
    let k = Kraus::new(0.02, 0.4, 2.0, 0.5, 0.001).unwrap();
    assert!((k.storage_factor(0.001) - 1.0).abs() < 1e-15);
    let want = k.storage_relative(0.05) / k.storage_relative(0.001);
    assert!((k.storage_factor(0.05) - want).abs() < 1e-15);
    // x^(2m) overflows at 1e307: the limits r and 1 are returned, never NaN
    assert!((k.storage_relative(1e307) - 0.4).abs() < 1e-15);
    assert!((k.loss_relative(1e307) - 1.0).abs() < 1e-12);
    assert!(k.loss_factor(1e307).is_finite());
}

#[test]
fn parameters_outside_their_domain_are_refused_by_name() {
    for (args, name) in [
        ((0.0, 0.4, 2.0, 0.5, 0.0), "gamma_c"),
        ((0.02, 0.0, 2.0, 0.5, 0.0), "storage_ratio"),
        ((0.02, 1.01, 2.0, 0.5, 0.0), "storage_ratio"),
        ((0.02, 0.4, 0.5, 0.5, 0.0), "loss_peak_ratio"),
        ((0.02, 0.4, 2.0, -0.5, 0.0), "m"),
        ((0.02, 0.4, 2.0, 5.5, 0.0), "m"),
        ((0.02, 0.4, 2.0, 0.5, f64::NAN), "reference_amplitude"),
    ] {
        let e = Kraus::new(args.0, args.1, args.2, args.3, args.4).unwrap_err();
        assert!(e.to_string().starts_with(name), "{e}");
    }
}

#[test]
fn fit_recovers_a_noise_free_sweep() {
    let g: Vec<f64> = (0..30).map(|i| 10f64.powf(-4.0 + 3.7 * i as f64 / 29.0)).collect();
    let (sp, lo): (Vec<f64>, Vec<f64>) =
        g.iter().map(|&a| absolute(a, 0.02, 0.55, 9e6, 2.5e6, 0.6e6, 1.8e6)).unzip();
    let f = fit_kraus(&g, &sp, &lo, None).unwrap();
    assert!((f.model.gamma_c / 0.02 - 1.0).abs() < 1e-6, "{f:?}");
    assert!((f.model.m / 0.55 - 1.0).abs() < 1e-6);
    assert!((f.storage_small / 9e6 - 1.0).abs() < 1e-6 && (f.loss_max / 1.8e6 - 1.0).abs() < 1e-6);
    assert!(f.storage_rms < 1e-7 && f.loss_rms < 1e-7);
    assert_eq!((f.n, f.model.reference_amplitude), (30, g[0]));
}

#[test]
fn fit_refuses_bad_sweeps() {
    let g: Vec<f64> = (0..8).map(|i| 10f64.powf(-4.0 + i as f64 / 2.0)).collect();
    let one = vec![1.0; 8];
    assert!(fit_kraus(&g, &one[..7], &one, None).unwrap_err().to_string().contains("lengths"));
    assert!(fit_kraus(&g, &[f64::NAN; 8], &one, None).unwrap_err().to_string().starts_with("storage"));
    let few = [1e-3, 1e-3, 2e-3, 3e-3, 4e-3, 4e-3];
    assert!(fit_kraus(&few, &one[..6], &one[..6], None).unwrap_err().to_string().contains("distinct"));
    let rising: Vec<f64> = g.iter().map(|a| 1.0 + a).collect();
    assert!(fit_kraus(&g, &rising, &one, None).unwrap_err().to_string().contains("Kraus shape"));
}

#[test]
fn fit_is_independent_of_the_unit_of_the_moduli() {
    let g: Vec<f64> = (0..10).map(|i| 10f64.powf(-3.0 + i as f64 / 3.0)).collect();
    let k = Kraus::new(0.05, 0.5, 1.5, 0.5, 0.0).unwrap();
    let base = fit_kraus(
        &g,
        &g.iter().map(|&a| k.storage_relative(a)).collect::<Vec<_>>(),
        &g.iter().map(|&a| k.loss_relative(a)).collect::<Vec<_>>(),
        None,
    )
    .unwrap();
    for (ss, ls) in [(1e200, 1e200), (1e-200, 1e-200), (1e300, 1e-300), (1e6, 1.0)] {
        let sp: Vec<f64> = g.iter().map(|&a| ss * k.storage_relative(a)).collect();
        let lo: Vec<f64> = g.iter().map(|&a| ls * k.loss_relative(a)).collect();
        let f = fit_kraus(&g, &sp, &lo, None).unwrap();
        assert!((f.model.gamma_c / base.model.gamma_c - 1.0).abs() < 1e-12, "{ss:e}: {f:?}");
        assert!((f.storage_small / (ss * base.storage_small) - 1.0).abs() < 1e-12);
        assert!((f.loss_max / (ls * base.loss_max) - 1.0).abs() < 1e-12);
    }
}
