//! Unit tests of `crate::surface::synth` (kept apart from the numerics).

use super::*;

#[test]
fn gamma_matches_known_values() {
    let cases = [(0.5, PI.sqrt()), (1.0, 1.0), (2.0, 1.0), (3.0, 2.0), (1.5, PI.sqrt() / 2.0), (5.0, 24.0)];
    for (x, g) in cases {
        assert!((gamma(x) / g - 1.0).abs() < 1e-13, "Γ({x}) = {} vs {g}", gamma(x));
    }
    // Γ(x + 1) = x Γ(x) across (1, 3).
    for i in 1..40 {
        let x = 1.0 + i as f64 * 0.05;
        assert!((gamma(x + 1.0) / (x * gamma(x)) - 1.0).abs() < 1e-13);
    }
}

#[test]
fn c_beta_at_two_is_half_pi() {
    assert!((cz_power_law_integral(2.0).unwrap() - PI / 2.0).abs() < 1e-14);
    assert!(cz_power_law_integral(3.0).is_err() && cz_power_law_integral(1.0).is_err());
}

#[test]
fn gauss_legendre_16_is_exact_to_degree_31() {
    let (x, w) = gauss_legendre_16();
    assert!((w.iter().sum::<f64>() - 2.0).abs() < 1e-14);
    for p in 0..32 {
        let q: f64 = x.iter().zip(w).map(|(x, w)| w * x.powi(p)).sum();
        let exact = if p % 2 == 1 { 0.0 } else { 2.0 / (p as f64 + 1.0) };
        assert!((q - exact).abs() < 1e-14, "x^{p}: {q} vs {exact}");
    }
}

#[test]
fn tail_integral_methods_agree_and_have_the_limits() {
    for beta in [1.01, 1.3, 2.0, 2.6, 2.99] {
        let t = TailIntegral::new(beta).unwrap();
        // Both representations where both are accurate.
        for a in [0.75, 1.0, 2.0, 4.0, 6.0] {
            let (s, c) = (t.series(a), t.contour(a));
            assert!((s / c - 1.0).abs() < 5e-11, "β={beta} a={a}: {s} vs {c}");
        }
        // a → 0: c_β a^(β−1) − a²/(2(3 − β)); a → ∞: 1/(β − 1) + sin a/a + O(a⁻²).
        let a: f64 = 1e-6;
        let small = t.c_beta * a.powf(beta - 1.0) - a * a / (2.0 * (3.0 - beta));
        assert!((t.eval(a) / small - 1.0).abs() < 1e-12);
        let a: f64 = 1e6;
        let large = 1.0 / (beta - 1.0) + a.sin() / a;
        assert!((t.eval(a) - large).abs() < 4.0 / (a * a), "{} vs {large}", t.eval(a));
        assert_eq!(t.eval(f64::INFINITY), 1.0 / (beta - 1.0));
        assert!(t.eval(f64::NAN).is_nan());
    }
    assert!(tail_integral(3.0, 1.0, TailMethod::Auto).is_err());
    assert!(tail_integral(2.0, -1.0, TailMethod::Auto).is_err());
}

#[test]
fn eq9_hdc_has_the_plateau_and_small_lag_limits() {
    let (d, xp, xl) = (2.35, 1.18e-3, 4.2e-3);
    let s = SelfAffineSpectrum::new(d, xp, xl, SpectrumModel::Eq9).unwrap();
    let plateau = xp * xp * (1.0 + 2.0 * (3.0 - d));
    assert!((s.hdc(f64::INFINITY) / plateau - 1.0).abs() < 1e-14);
    assert!((s.hdc(1e4 * xl) / plateau - 1.0).abs() < 1e-6);
    let beta = 7.0 - 2.0 * d;
    let lam = 1e-7 * xl;
    let power = 2.0
        * (3.0 - d)
        * xp
        * xp
        * cz_power_law_integral(beta).unwrap()
        * (2.0 * PI * lam / xl).powf(beta - 1.0);
    assert!((s.hdc(lam) / power - 1.0).abs() < 1e-4);
    assert_eq!(s.hdc(0.0), 0.0);
    assert_eq!(s.hdc(-xl), s.hdc(xl));
    // The Eq8 spectrum's C_z has Eq. 8's plateau ξ⊥².
    let e8 = SelfAffineSpectrum::new(d, xp, xl, SpectrumModel::Eq8).unwrap();
    assert!((e8.hdc(f64::INFINITY) / (xp * xp) - 1.0).abs() < 1e-12);
}

#[test]
fn eq8_spectrum_has_the_variance_of_eq8() {
    // Variance A f_c β/(β − 1) = ξ⊥²/2, and the corner ≈ 0.18/ξ∥ at D = 2.35.
    let s = SelfAffineSpectrum::new(2.35, 1.18e-3, 4.2e-3, SpectrumModel::Eq8).unwrap();
    let beta = 7.0 - 2.0 * 2.35;
    let var = s.level() * s.corner() * beta / (beta - 1.0);
    assert!((var / (1.18e-3f64.powi(2) / 2.0) - 1.0).abs() < 1e-12);
    assert!((s.corner() * 4.2e-3 - 0.18).abs() < 0.005, "{}", s.corner() * 4.2e-3);
    let k = SelfAffineSpectrum::new(2.35, 1.18e-3, 4.2e-3, SpectrumModel::Eq9).unwrap();
    assert!((k.level() - 0.65 * 1.18e-3f64.powi(2) * 4.2e-3).abs() < 1e-20);
}

#[test]
fn synthesis_matches_a_direct_inverse_dft() {
    // Same coefficients through a naive DFT: the realfft convention is x_j = Σ X_m e^{+2πimj/n}.
    for n in [16usize, 17] {
        let spec = SelfAffineSpectrum::new(2.3, 1e-3, 1e-2, SpectrumModel::Eq9).unwrap();
        let z = synthesize(&spec, n, 1e-3, 1, 7).unwrap();
        let df = 1.0 / (n as f64 * 1e-3);
        let s = spec.discrete_psd(n, 1e-3).unwrap();
        let mut rng = Xoshiro256PlusPlus::seed_from_u64(7);
        let mut x = vec![Complex::new(0.0, 0.0); n / 2 + 1];
        for (m, xm) in x.iter_mut().enumerate().skip(1) {
            if n % 2 == 0 && m == n / 2 {
                *xm = Complex::new((s[m] * df).sqrt() * rng.sample::<f64, _>(StandardNormal), 0.0);
            } else {
                let a = (s[m] * df / 4.0).sqrt();
                let re: f64 = rng.sample(StandardNormal);
                let im: f64 = rng.sample(StandardNormal);
                *xm = Complex::new(a * re, a * im);
            }
        }
        for (j, &zj) in z.iter().enumerate() {
            let mut v = 0.0;
            for (m, xm) in x.iter().enumerate() {
                let ph = 2.0 * PI * (m * j) as f64 / n as f64;
                let term = xm * Complex::new(ph.cos(), ph.sin());
                let mult = if m == 0 || (n % 2 == 0 && m == n / 2) { 1.0 } else { 2.0 };
                v += mult * term.re;
            }
            assert!((v - zj).abs() < 1e-12 * s[1].sqrt().max(1e-30), "n={n} j={j}: {v} vs {zj}");
        }
    }
}

#[test]
fn rows_are_independent_of_threads_and_row0_is_the_single_profile() {
    let spec = SelfAffineSpectrum::new(2.4, 1e-3, 4e-3, SpectrumModel::Eq8).unwrap();
    let a = synthesize(&spec, 1000, 4e-5, 5, 42).unwrap();
    let one = synthesize(&spec, 1000, 4e-5, 1, 42).unwrap();
    assert_eq!(&a[..1000], &one[..]);
    let b = rayon::ThreadPoolBuilder::new()
        .num_threads(1)
        .build()
        .unwrap()
        .install(|| synthesize(&spec, 1000, 4e-5, 5, 42).unwrap());
    assert_eq!(a, b);
    assert_ne!(&a[..1000], &a[1000..2000]);
    let mean = a.iter().sum::<f64>() / a.len() as f64;
    assert!(mean.abs() < 1e-15);
}

#[test]
fn bad_parameters_are_errors() {
    let m = SpectrumModel::Eq8;
    assert!(SelfAffineSpectrum::new(3.0, 1.0, 1.0, m).is_err());
    assert!(SelfAffineSpectrum::new(2.5, 0.0, 1.0, m).is_err());
    assert!(SelfAffineSpectrum::new(2.5, 1.0, f64::NAN, m).is_err());
    let s = SelfAffineSpectrum::new(2.5, 1.0, 1.0, m).unwrap();
    assert!(synthesize(&s, 1, 1.0, 1, 0).is_err());
    assert!(synthesize(&s, 10, 0.0, 1, 0).is_err());
    assert!(synthesize(&s, 10, 1.0, 0, 0).is_err());
    assert!(synthesize(&s, usize::MAX, 1.0, 2, 0).is_err());
}

#[test]
fn sizes_beyond_the_limit_are_refused_before_allocating() {
    assert_eq!(SYNTH_MAX_SAMPLES, 2_147_483_648, "update SYNTH_MAX_SAMPLES_TEXT and messages");
    let s = SelfAffineSpectrum::new(2.3, 1e-3, 4e-3, SpectrumModel::Eq8).unwrap();
    let name = |e: Error| match e {
        Error::InvalidParameter { name, .. } => name,
        other => panic!("{other}"),
    };
    for (n, rows, arg) in [
        (1usize << 50, 1usize, "n"),
        (1 << 20, 1 << 30, "rows"),
        (100, 1 << 50, "rows"),
        (1 << 40, 2, "rows"),
    ] {
        assert_eq!(name(synthesize(&s, n, 1e-4, rows, 0).unwrap_err()), arg, "n={n} rows={rows}");
    }
    assert_eq!(name(s.discrete_psd(1 << 50, 1e-4).unwrap_err()), "n");
    assert!(s.discrete_psd(SYNTH_MAX_SAMPLES + 1, 1e-4).unwrap_err().to_string().contains("2^31"));
}

#[test]
fn forced_series_is_refused_beyond_its_range() {
    assert_eq!(IBETA_SERIES_FORCED_MAX_A, 20.0, "update the message of tail_integral");
    let a = IBETA_SERIES_FORCED_MAX_A;
    for beta in [1.01, 2.0, 2.99] {
        let t = TailIntegral::new(beta).unwrap();
        let (s, c) = (tail_integral(beta, a, TailMethod::Series).unwrap(), t.contour(a));
        assert!((s / c - 1.0).abs() < 5e-9, "β={beta}: {s} vs {c}");
    }
    for a in [a * 1.01, 1e3, f64::INFINITY] {
        let e = tail_integral(2.0, a, TailMethod::Series).unwrap_err();
        assert!(matches!(e, Error::InvalidParameter { name: "a", .. }), "{e}");
        assert!(tail_integral(2.0, a, TailMethod::Auto).unwrap().is_finite());
    }
}
