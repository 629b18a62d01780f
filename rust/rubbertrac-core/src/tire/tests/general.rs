//! Unit tests of `crate::tire::general`.

use super::*;
use crate::readings::TIRE_STATIC_MAX_EXPONENT;
use crate::tire::BrushTire;

/// ln p nodes from 1e-6 p_m to p_m and the power law μ(p) = μ (p/p_m)^(−n) on them.
fn power_table(pm: f64, mu: f64, n: f64) -> (Vec<f64>, Vec<f64>) {
    let lp: Vec<f64> =
        (0..=120).map(|i| pm.ln() + (i as f64 / 20.0 - 6.0) * std::f64::consts::LN_10).collect();
    let lm = lp.iter().map(|l| mu.ln() - n * (l - pm.ln())).collect();
    (lp, lm)
}

#[test]
fn power_law_table_reproduces_the_power_law_model() {
    let g = Geometry::new(4000.0, 0.15, 0.2, 3e7).unwrap();
    let pm = g.peak_pressure();
    for &(n, mu0, mu_s) in &[(0.0, 1.0, 1.8), (0.2, 0.9, 1.1), (1.0 / 3.0, 1.0, 1.0), (0.6, 1.2, 1.5)] {
        let t = BrushTire::new(4000.0, 0.15, 0.2, 3e7, mu0, mu_s, n).unwrap();
        let (lp, lk) = power_table(pm, mu0, n);
        let (_, ls) = power_table(pm, mu_s, n);
        let slips: Vec<f64> =
            [0.0, 1e-6, 1e-3, 0.01, 0.05, 0.1, 0.13, 0.3, 0.7, 0.99, 0.999999, 1.0].to_vec();
        let a = curve_tabulated(&g, &lp, &lk, &ls, 1, &slips).unwrap();
        let b = t.curve(&slips).unwrap();
        for (i, s) in slips.iter().enumerate() {
            assert!(
                (a.mu[i] - b.mu[i]).abs() < 1e-10 * b.mu[i].max(1e-3),
                "n {n} S {}: {} vs {}",
                slips[i],
                a.mu[i],
                b.mu[i]
            );
            assert!(
                (a.adhesion_ratio[i] - b.adhesion_ratio[i]).abs() < 1e-9 * b.adhesion_ratio[i].max(1e-12),
                "n {n} S {s}: α_a {} vs {}",
                a.adhesion_ratio[i],
                b.adhesion_ratio[i]
            );
        }
    }
}

#[test]
fn refuses_a_table_that_does_not_reach_the_peak_pressure() {
    let g = Geometry::new(4000.0, 0.15, 0.2, 3e7).unwrap();
    let (lp, lm) = power_table(0.5 * g.peak_pressure(), 1.0, 0.2);
    assert!(matches!(
        curve_tabulated(&g, &lp, &lm, &lm, 1, &[0.1]),
        Err(Error::InvalidData { name: "pressure", .. })
    ));
}

#[test]
fn static_law_of_a_power_law_is_the_papers_static_law() {
    let pm = 1e5;
    for n in [0.0, 0.2, 0.6, 0.9] {
        let (lp, lk) = power_table(pm, 0.9, n);
        let ls = static_law(&lp, &lk, 1.2, StaticLaw::LoadExponent).unwrap();
        for (l, s) in lp.iter().zip(&ls) {
            let want = 1.2f64.ln() - n * (l - pm.ln());
            assert!((s - want).abs() < 1e-12, "n = {n}: {s} vs {want}");
        }
    }
    // a law rising with pressure (n < 0) gets n_s = 0; a steep one is bounded to 0.9
    for (n, ns) in [(-0.3, 0.0), (0.95, TIRE_STATIC_MAX_EXPONENT)] {
        let (lp, lk) = power_table(pm, 0.9, n);
        let ls = static_law(&lp, &lk, 1.2, StaticLaw::LoadExponent).unwrap();
        assert!((ls[0] - (1.2f64.ln() - ns * (lp[0] - pm.ln()))).abs() < 1e-12);
    }
    // "scaled": the kinetic shape through mu_s at p_m
    let (lp, lk) = power_table(pm, 0.9, -0.3);
    let ls = static_law(&lp, &lk, 1.2, StaticLaw::Scaled).unwrap();
    assert!(ls.iter().zip(&lk).all(|(s, k)| (s - (1.2f64.ln() + k - 0.9f64.ln())).abs() < 1e-12));
    // a table starting above p_m/10 takes its secant over its own nodes
    let lp2 = [pm.ln() - 1.0, pm.ln()];
    let ls2 = static_law(&lp2, &[0.5, 0.0], 1.0, StaticLaw::LoadExponent).unwrap();
    assert!((ls2[0] - 0.5).abs() < 1e-15);
}

#[test]
fn a_law_steeper_than_p_to_the_minus_one_at_its_low_end_is_refused() {
    let (lp, lk) = power_table(1e5, 1.0, 1.0);
    assert!(check_end_slope(&lp, &lk).unwrap_err().to_string().contains("exponent"));
    let (lp, lk) = power_table(1e5, 1.0, 0.99);
    assert!(check_end_slope(&lp, &lk).is_ok());
}

#[test]
fn numerical_peak_of_the_power_law_model_is_its_closed_form() {
    for &(n, mu_s) in &[(0.0, 1.3), (0.2, 1.17), (0.5, 1.6)] {
        let t = BrushTire::new(4000.0, 0.15, 0.2, 3e7, 1.0, mu_s, n).unwrap();
        let exact = t.peak();
        let p = peak_numerical(|s| t.curve(s).map(|c| (c.mu, c.adhesion_ratio, c.sliding_ratio)), 401, 1e-10)
            .unwrap();
        assert!((p.mu - exact.mu).abs() < 1e-9 * exact.mu, "n = {n}: {} vs {}", p.mu, exact.mu);
        assert!((p.slip - exact.slip).abs() < 1e-5 && p.interior == exact.interior);
    }
    let flat = |s: &[f64]| Ok((vec![1.0; s.len()], vec![0.0; s.len()], vec![1.0; s.len()]));
    assert!(peak_numerical(flat, 4, 1e-10).is_err() && peak_numerical(flat, 100, 0.5).is_err());
    let short = |_: &[f64]| Ok((vec![1.0], vec![0.0], vec![1.0]));
    assert!(peak_numerical(short, 100, 1e-10).is_err());
}
