use super::*;
use crate::contact::gw::HeightDistribution;
use crate::material::{Prony, Shift, Source};

pub(crate) fn sbr() -> MasterCurve {
    let tau: Vec<f64> = (0..17).map(|i| 10f64.powf(-9.0 + 0.5 * i as f64)).collect();
    let w: f64 = tau.iter().map(|t| t.powf(-0.22)).sum();
    let g: Vec<f64> = tau.iter().map(|t| 2e6 * t.powf(-0.22) / w * 17.0).collect();
    let p = Prony::new(1.2e6, &g, &tau).unwrap();
    MasterCurve::new(Source::Prony(p), 20.0, Some(Shift::wlf(8.86, 101.6, 20.0).unwrap())).unwrap()
}

pub(crate) fn model(dist: &HeightDistribution) -> FrictionModel {
    let tr = TrackParams::new(2.35, 1.18e-3, 4.2e-3, 1.18e-3 / 2f64.sqrt(), 0.85, 0.35e-3).unwrap();
    FrictionModel::new(tr, dist, sbr(), ShearStrength::constant(1e6).unwrap(), ModelOptions::default())
        .unwrap()
}

#[test]
fn map_satisfies_eq13_and_the_area_identity() {
    let dist = HeightDistribution::gaussian();
    let m = model(&dist);
    let p: Vec<f64> = (0..6).map(|i| 10f64.powf(4.0 + 0.5 * i as f64)).collect();
    let n = p.len() * 3;
    let pp: Vec<f64> = (0..n).map(|i| p[i % p.len()]).collect();
    let vv: Vec<f64> = (0..n).map(|i| [0.01, 0.3, 5.0][i / p.len()]).collect();
    let r = m.evaluate(&pp, &vv, &[25.0], None).unwrap();
    let tr = *m.track();
    for i in 0..n {
        assert!(r.solved[i] && !r.confined[i]);
        // Eq. 13 with the exact F_3/2
        let ex = Excitation::new(&tr, &m.curve, vv[i], 25.0).unwrap();
        let s = tr.ln_eq13_factor().exp() * ex.modulus_min * dist.gw(1.5, r.summit_gap[i]);
        assert!((s / pp[i] - 1.0).abs() < 1e-11, "Eq. 13 residual at {i}: {}", s / pp[i] - 1.0);
        // (A_c/A_0)³ (λ_min/ξ∥)^(3D−6) = (0.09/808) F_0³ ((D−2)/(D−1))³ (the constants
        // written out: the readings of Eqs. 15 and 17 are tested, not taken from readings.rs)
        let f0 = dist.gw(0.0, r.gap[i]);
        let lhs = r.contact_area[i].powi(3) * (r.lambda_min[i] / tr.xi_par).powf(3.0 * tr.d - 6.0);
        let rhs = 0.09 / 808.0 * f0.powi(3) * ((tr.d - 2.0) / (tr.d - 1.0)).powi(3);
        assert!((lhs / rhs - 1.0).abs() < 1e-11, "identity at {i}");
        assert!(r.mu[i] > 0.0 && (r.mu[i] - r.mu_hys[i] - r.mu_adh[i]).abs() < 1e-15);
    }
}

#[test]
fn bad_points_are_refused_before_work() {
    let m = model(&HeightDistribution::gaussian());
    for (p, v, t, name) in
        [(0.0, 1.0, 20.0, "pressure"), (1e5, -1.0, 20.0, "velocity"), (1e5, 1.0, f64::NAN, "temperature")]
    {
        let e = m.evaluate(&[p], &[v], &[t], None).unwrap_err();
        assert!(e.to_string().starts_with(name), "{e}");
    }
    let e = m.evaluate(&[1e5], &[1.0], &[-90.0], None).unwrap_err();
    assert!(e.to_string().contains("temperature"), "{e}");
    assert!(m.evaluate(&[1e5, 2e5], &[1.0, 2.0, 3.0], &[20.0], None).is_err());
}

#[test]
fn full_contact_is_unsolved_with_every_number_nan() {
    // GPa pressures on the paper's asphalt: Eq. 17 gives A_c/A_0 ≥ 1, outside the
    // partial-contact model; the map reports the point unsolved (the rule lives here)
    let dist = HeightDistribution::gaussian();
    let m = model(&dist);
    let tr = *m.track();
    let ex = Excitation::new(&tr, &m.curve, 1.0, 20.0).unwrap();
    // the first pressure, in quarter decades from 1 GPa, where the raw chain gives A_c/A_0 ≥ 1
    let p_full = (0..40)
        .map(|k| 1e9 * 10f64.powf(0.25 * k as f64))
        .find(|&p| {
            let c = solve_point(&tr, &m.gap, &m.curve, &ex, p).unwrap();
            c.solved && c.contact_area >= crate::readings::CONTACT_AREA_MAX
        })
        .expect("a full-contact pressure");
    let r = m.evaluate(&[3e5, p_full], &[1.0], &[20.0], None).unwrap();
    assert!(r.solved[0] && r.contact_area[0] < crate::readings::CONTACT_AREA_MAX);
    assert!(!r.solved[1]);
    for col in [&r.mu, &r.mu_hys, &r.mu_adh, &r.gap, &r.lambda_min, &r.contact_area, &r.contact_temperature] {
        assert!(col[1].is_nan());
    }
}

#[test]
fn a_tau_s_table_names_the_velocities_as_given() {
    let e = ShearStrength::table(&[1.0, 0.01], &[1e6, 2e6]).unwrap_err().to_string();
    assert!(e.contains("velocities 1 and 0.01 m/s"), "{e}");
    let t = ShearStrength::table(&[0.01, 30.0], &[1e6, 2e6]).unwrap();
    let e = t.at(100.0).unwrap_err().to_string();
    assert!(e.contains("1.000000e-2") && e.contains("3.000000e1"), "{e}");
}
