//! Unit tests of `crate::tire::general`.

use super::*;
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
