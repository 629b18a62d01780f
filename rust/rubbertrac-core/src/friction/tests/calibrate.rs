//! Unit tests of `crate::friction::calibrate`: exact data of known constants are fitted back.

use super::*;

fn points() -> (Vec<f64>, Vec<f64>, Vec<f64>) {
    // H and A of 12 points, not proportional; v from 1e-3 to 1 m/s
    let h: Vec<f64> = (0..12).map(|i| 0.2 + 0.05 * (i as f64).sin().abs()).collect();
    let a: Vec<f64> = (0..12).map(|i| 1e-7 * (1.0 + i as f64)).collect();
    let v: Vec<f64> = (0..12).map(|i| 10f64.powf(-3.0 + 3.0 * i as f64 / 11.0)).collect();
    (h, a, v)
}

#[test]
fn a_constant_tau_s_and_b_are_recovered_from_exact_data() {
    let (h, a, _) = points();
    let mu: Vec<f64> = h.iter().zip(&a).map(|(h, a)| 1.7 * h + 2.5e6 * a).collect();
    let c = calibrate(&h, &a, &mu, None, None).unwrap();
    assert!((c.b - 1.7).abs() < 1e-10 && (c.tau_s[0] - 2.5e6).abs() < 1e-3, "{c:?}");
    assert!(c.rms < 1e-12 && !c.at_bound);
    // absolute errors: the covariance is (XᵀWX)⁻¹, independent of the residuals
    let c = calibrate(&h, &a, &mu, Some(&[0.01; 12]), None).unwrap();
    assert!(c.covariance[0] > 0.0 && c.covariance[3] > 0.0);
}

#[test]
fn a_negative_tau_s_is_held_at_zero_and_b_refitted() {
    let (h, a, _) = points();
    let mu: Vec<f64> = h.iter().zip(&a).map(|(h, a)| 1.2 * h - 3e5 * a).collect();
    let c = calibrate(&h, &a, &mu, None, None).unwrap();
    assert!(c.at_bound && c.tau_s == [0.0]);
    let b = mu.iter().zip(&h).map(|(m, h)| m * h).sum::<f64>() / h.iter().map(|h| h * h).sum::<f64>();
    assert!((c.b - b).abs() < 1e-12 * b);
}

#[test]
fn a_law_of_tau_s_is_recovered_at_its_nodes() {
    let (h, a, v) = points();
    let nodes = [1e-3, 3e-2, 1.0];
    let taus = [1e6, 3e6, 2e6];
    let basis = hat_basis(&v, &nodes);
    let mu: Vec<f64> = (0..12)
        .map(|i| 0.9 * h[i] + a[i] * (0..3).map(|k| taus[k] * basis[i * 3 + k]).sum::<f64>())
        .collect();
    let c = calibrate(&h, &a, &mu, None, Some((&nodes, &v))).unwrap();
    assert!((c.b - 0.9).abs() < 1e-8, "{c:?}");
    for (t, want) in c.tau_s.iter().zip(taus) {
        assert!((t - want).abs() < 1e-6 * want, "{t} {want}");
    }
}

#[test]
fn proportional_terms_and_bad_input_are_refused() {
    let (h, _, _) = points();
    let a: Vec<f64> = h.iter().map(|h| h * 1e-7).collect();
    assert!(matches!(calibrate(&h, &a, &h, None, None), Err(Error::InsufficientData { .. })));
    assert!(matches!(calibrate(&h[..2], &a[..2], &h[..2], None, None), Err(Error::InsufficientData { .. })));
    let neg: Vec<f64> = h.iter().map(|h| -h).collect();
    let (h2, a2, _) = points();
    assert!(matches!(calibrate(&h2, &a2, &neg, None, None), Err(Error::InvalidParameter { .. })));
    assert!(matches!(calibrate(&h2, &a2, &h2, Some(&[0.0; 12]), None), Err(Error::InvalidData { .. })));
}

#[test]
fn an_exact_power_law_gives_its_load_exponent() {
    let p: Vec<f64> = (0..8).map(|i| 1e5 * 1.5f64.powi(i)).collect();
    let pm = p[7];
    let mu: Vec<f64> = p.iter().map(|&p| 0.8 * (p / pm).powf(-0.15)).collect();
    let f = load_exponent(&p, &mu, pm).unwrap();
    assert!((f.mu_0 - 0.8).abs() < 1e-12 && (f.n - 0.15).abs() < 1e-12, "{f:?}");
    assert!(f.rms_log_residual < 1e-13 && f.n_stderr < 1e-10);
    assert!(load_exponent(&p[..2], &mu[..2], pm).is_err());
    let mut zero = mu.clone();
    zero[3] = 0.0;
    assert!(load_exponent(&p, &zero, pm).is_err());
}
