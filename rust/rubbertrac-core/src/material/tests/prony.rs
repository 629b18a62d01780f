//! Unit tests of `crate::material::prony` (kept apart from the numerics).

use super::*;

#[test]
fn one_maxwell_term_matches_its_closed_form_and_limits() {
    let p = Prony::new(1e6, &[2e6], &[1e-3]).unwrap();
    let (gp, gpp) = p.eval(1e3);
    assert!((gp - 2e6).abs() < 1e-6 && (gpp - 1e6).abs() < 1e-6, "{gp} {gpp}");
    assert_eq!(p.eval(0.0), (1e6, 0.0));
    assert_eq!(p.eval(f64::INFINITY), (3e6, 0.0));
}

#[test]
fn bad_terms_are_refused_naming_the_argument() {
    for (g_inf, g, tau, name) in [
        (-1.0, vec![1.0], vec![1.0], "g_inf"),
        (0.0, vec![-1.0], vec![1.0], "g_i"),
        (0.0, vec![1.0], vec![0.0], "tau_i"),
        (0.0, vec![1.0, 2.0], vec![1.0], "tau_i"),
        (0.0, vec![0.0], vec![1.0], "g_i"),
    ] {
        let e = Prony::new(g_inf, &g, &tau).unwrap_err();
        assert!(e.to_string().starts_with(name), "{e}");
    }
}
