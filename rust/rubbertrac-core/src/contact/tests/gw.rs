use super::*;
use std::f64::consts::PI;

#[test]
fn gaussian_f32_matches_the_values_of_model_md() {
    for (t, want) in [(0.0, 0.43002), (1.0, 0.075668), (2.0, 0.0066482)] {
        let got = gauss_gw(1.5, t);
        assert!((got / want - 1.0).abs() < 1e-4, "F_3/2({t}) = {got}, docs/model.md {want}");
    }
    // F_3/2(0) = E|Z|^(3/2)/2 = 2^(3/4) Γ(5/4)/(2√π), Γ(5/4) = 0.906_402_477_055_477
    let exact = 2f64.powf(0.75) * 0.906_402_477_055_477 / (2.0 * PI.sqrt());
    assert!((gauss_gw(1.5, 0.0) / exact - 1.0).abs() < 1e-13);
}

#[test]
fn gaussian_quadrature_agrees_with_the_closed_forms_of_f0_and_f1() {
    for &t in &[-20.0, -3.0, -0.5, 0.0, 0.7, 1.0, 2.0, 5.0, 12.0, 30.0, 36.0] {
        // F_1 in closed form up to t = 1 only
        let mut cases = vec![(0.0, gauss_f0(t))];
        if t <= 1.0 {
            cases.push((1.0, normal_pdf(t) - t * gauss_f0(t)));
        }
        for (n, exact) in cases {
            let q = gauss_ln_gw(n + 1e-300, t).exp();
            assert!((q / exact - 1.0).abs() < 1e-11, "n = {n}, t = {t}: {q} vs {exact}");
        }
    }
}

#[test]
fn gaussian_derivative_identity_dfn_dt_is_minus_n_fn_minus_1() {
    for &t in &[-4.0, -1.0, 0.0, 1.3, 4.0, 9.0] {
        let h = 1e-5;
        let d = (gauss_gw(1.5, t + h) - gauss_gw(1.5, t - h)) / (2.0 * h);
        let want = -1.5 * gauss_gw(0.5, t);
        assert!((d / want - 1.0).abs() < 1e-8, "t = {t}: {d} vs {want}");
    }
}

#[test]
fn empirical_tree_matches_the_direct_sum() {
    let mut state = 12345u64;
    let mut rnd = || {
        state = state.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
        (state >> 11) as f64 / (1u64 << 53) as f64
    };
    let samples: Vec<f64> = (0..20_000).map(|_| (rnd() - 0.5) * 3.0 + rnd().powi(3)).collect();
    let d = HeightDistribution::empirical(&samples, true).unwrap();
    let Shape::Empirical(e) = d.shape() else { unreachable!() };
    for &n in &[0.0, 0.5, 1.0, 1.5, 2.0, 3.7, 12.5] {
        for &t in &[-5.0, -1.2, -0.3, 0.0, 0.4, 1.1, 1.9, 2.5] {
            let (a, b) = (d.gw(n, t), e.gw_direct(n, t));
            assert!((a - b).abs() <= 1e-13 * b.abs() + 1e-300, "n = {n}, t = {t}: {a} vs {b}");
        }
    }
}

#[test]
fn histogram_of_one_bin_is_uniform() {
    // uniform on [0, 1]: F_n(t) = (1 − t)^(n+1)/(n + 1) for 0 ≤ t ≤ 1
    let d = HeightDistribution::histogram(&[0.0, 1.0], &[3.0], false).unwrap();
    for &(n, t) in &[(0.0, 0.2), (1.5, 0.3), (1.0, -1.0)] {
        let want = if t < 0.0 {
            (1.0f64 - t).powf(n + 1.0) / (n + 1.0) - (-t).powf(n + 1.0) / (n + 1.0)
        } else {
            (1.0f64 - t).powf(n + 1.0) / (n + 1.0)
        };
        assert!((d.gw(n, t) / want - 1.0).abs() < 1e-14, "{n} {t}");
    }
}

#[test]
fn affine_image_scales_the_gap_and_the_value() {
    let d = HeightDistribution::gaussian().affine(0.8, 0.5).unwrap();
    let t = 1.7;
    let want = 0.8f64.powf(1.5) * gauss_gw(1.5, (t - 0.5) / 0.8);
    assert!((d.gw(1.5, t) / want - 1.0).abs() < 1e-14);
}

#[test]
fn gaussian_taylor_tables_agree_with_the_quadrature() {
    for k in 0..398 {
        let t = -11.9 + k as f64 * 0.1303;
        for n in [0.5, 1.0, 1.5] {
            let a = gauss_ln_tabulated(n, t).unwrap();
            let b = gauss_ln_gw(n, t);
            assert!((a - b).abs() < 1e-13 + 1e-15 * b.abs(), "n = {n}, t = {t}: {a} vs {b}");
        }
    }
    assert!(gauss_ln_tabulated(1.5, 41.0).is_none());
}
