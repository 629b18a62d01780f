use super::*;
use crate::material::{Prony, Source};

#[test]
fn eqs_2_to_6_on_one_maxwell_term_match_the_closed_form() {
    // one Maxwell term at ωτ = 1: G′ = g∞ + g/2 = 2e6, G″ = g/2 = 1e6 Pa, so |G*|² = 5e12 and
    // J″ = G″/|G*|² = 2e-7 1/Pa; Eq. 5 with σ0 = 0.3 MPa, μ_C = 0.8, h = 1 cm, L = 10 cm
    let p = Prony::new(1e6, &[2e6], &[1.0]).unwrap();
    let c = MasterCurve::new(Source::Prony(p), 20.0, None).unwrap();
    let r = tread_deformation(&c, &[0.8], &[3e5], &[0.01], &[0.1], &[1.0], &[20.0]).unwrap();
    assert!((r.loss_compliance[0] / 2e-7 - 1.0).abs() < 1e-14);
    assert!((r.strain_amplitude[0] / (0.8 * 3e5 / 5e12f64.sqrt()) - 1.0).abs() < 1e-14);
    let mu_d = PI * 3e5 * 0.01 * 0.8 * 0.8 * 2e-7 / 0.1;
    assert!((r.mu_d[0] / mu_d - 1.0).abs() < 1e-14 && (r.mu[0] - 0.8 - r.mu_d[0]).abs() < 1e-16);
    assert!(!r.extrapolated[0]);
}

#[test]
fn bad_points_are_refused_by_name() {
    let p = Prony::new(1e6, &[2e6], &[1.0]).unwrap();
    let c = MasterCurve::new(Source::Prony(p), 20.0, None).unwrap();
    let e = tread_deformation(&c, &[-1.0], &[3e5], &[0.01], &[0.1], &[1.0], &[20.0]).unwrap_err();
    assert!(e.to_string().starts_with("mu_c"), "{e}");
    let e = tread_deformation(&c, &[1.0], &[3e5, 1.0], &[0.01], &[0.1, 1.0, 2.0], &[1.0], &[20.0]);
    assert!(e.is_err());
}
