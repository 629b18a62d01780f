//! Unit tests of `crate::tire` (BrushTire) and `crate::tire::brush`.

use super::brush::*;
use super::*;

fn tire(n: f64, mu0: f64, mu_s: f64) -> BrushTire {
    BrushTire::new(4000.0, 0.15, 0.2, 3e7, mu0, mu_s, n).unwrap()
}

/// The breakaway residual r_a (4α)^n − (1 − α)^(1−n), relative.
fn residual(n: f64, ln_ra: f64, b: &Breakaway) -> f64 {
    let lhs = ln_ra + n * (4.0f64.ln() + b.ln_adhesion);
    let rhs = (1.0 - n) * b.ln_sliding;
    (lhs - rhs).abs() / ln_ra.abs().max(1.0)
}

#[test]
fn newton_root_satisfies_the_breakaway_condition_over_300_decades() {
    for &n in &[1e-3, 0.05, 0.2, 0.5, 0.8, 0.999] {
        for k in -300..=300 {
            let ln_ra = k as f64 * std::f64::consts::LN_10;
            let b = breakaway_newton(n, ln_ra).unwrap();
            assert!(b.adhesion >= 0.0 && b.adhesion <= 1.0);
            assert!((b.adhesion + b.sliding - 1.0).abs() < 1e-15);
            if b.adhesion > 1e-300 && b.sliding > 1e-300 {
                assert!(residual(n, ln_ra, &b) < 1e-14, "n {n} ln_ra {ln_ra}: {b:?}");
            }
        }
    }
}

#[test]
fn hertz_closed_form_equals_the_root() {
    for k in -60..=60 {
        let ln_ra = k as f64 * 0.25;
        let a = breakaway_hertz(ln_ra);
        let b = breakaway_newton(N_HERTZ, ln_ra).unwrap();
        assert!((a.adhesion - b.adhesion).abs() <= 4e-16 * (1.0 + a.ln_adhesion.abs()) * a.adhesion);
        // Newton's u = ln α_s is good to a few ulps of u, i.e. α_s to ~ε|ln α_s| relative.
        assert!((a.sliding - b.sliding).abs() <= 4e-16 * (1.0 + a.ln_sliding.abs()) * a.sliding);
    }
}

#[test]
fn amontons_is_the_limit_of_small_n() {
    for k in -40..0 {
        let ln_ra = k as f64 * 0.1;
        let a = breakaway_amontons(ln_ra);
        let b = breakaway_newton(1e-9, ln_ra).unwrap();
        assert!((a.sliding - b.sliding).abs() < 1e-8, "{ln_ra}: {a:?} {b:?}");
    }
}

#[test]
fn n_zero_is_eq35_and_peaks_at_eqs_38_to_40() {
    let t = tire(0.0, 1.0, 1.8);
    let g = t.gamma();
    let sac = t.critical_adhesional_slip();
    for i in 0..=200 {
        let s_alpha = i as f64 / 200.0;
        let sa = s_alpha * sac;
        let slip = sa / (1.0 + sa);
        let c = t.curve(&[slip]).unwrap();
        let f1 = 3.0
            * g
            * (s_alpha - (2.0 - 1.0 / g) * s_alpha.powi(2) + (1.0 - 2.0 / (3.0 * g)) * s_alpha.powi(3));
        assert!((c.mu[0] - f1).abs() < 1e-13, "{s_alpha}: {} vs {f1}", c.mu[0]);
    }
    let p = t.peak();
    let smax = g / (3.0 * g - 2.0);
    assert!((p.sliding_ratio - smax).abs() < 1e-15);
    assert!((p.mu - (4.0 * g - 3.0) / (3.0 - 2.0 / g).powi(2)).abs() < 1e-14);
    assert!((p.slip - sac * smax / (1.0 + sac * smax)).abs() < 1e-15);
    assert!(p.interior && p.critical_slip == Some(t.critical_slip()));
}

#[test]
fn locked_wheel_ratio_is_1_1088_for_hertz() {
    let r = tire(N_HERTZ, 1.0, 1.0).force_law().locked() / tire(0.0, 1.0, 1.0).force_law().locked();
    assert!((r - 1.1088).abs() < 5e-5, "{r}");
}

#[test]
fn curve_refuses_slips_outside_unit_interval() {
    let t = tire(0.2, 1.0, 1.2);
    for bad in [-1e-300, 1.0 + 1e-15, f64::NAN] {
        assert!(matches!(t.curve(&[0.1, bad]), Err(Error::InvalidData { name: "slip", .. })));
    }
}

#[test]
fn constructor_refuses_out_of_domain_parameters() {
    assert!(BrushTire::new(4000.0, 0.15, 0.2, 3e7, 1.0, 1.0, 1.0).is_err());
    assert!(BrushTire::new(4000.0, 0.15, 0.2, 3e7, 1.0, 1.0, -0.1).is_err());
    assert!(BrushTire::new(0.0, 0.15, 0.2, 3e7, 1.0, 1.0, 0.1).is_err());
    assert!(BrushTire::new(4000.0, 0.15, 0.2, f64::INFINITY, 1.0, 1.0, 0.1).is_err());
    assert!(BrushTire::new(1e-300, 0.15, 0.2, 1e300, 1.0, 1.0, 0.1).is_err()); // S*_aC underflows
}

#[test]
fn peak_is_the_maximum_of_a_dense_curve() {
    for &(n, g) in &[(0.2, 1.5), (0.5, 2.0), (N_HERTZ, 1.3), (0.1, 1.2)] {
        let t = tire(n, 1.0, g);
        let p = t.peak();
        let slips: Vec<f64> = (0..=20000).map(|i| i as f64 / 20000.0).collect();
        let c = t.curve(&slips).unwrap();
        let best = c.mu.iter().copied().fold(f64::MIN, f64::max);
        assert!(p.mu >= best - 1e-14 && p.mu - best < 1e-6, "n {n} γ {g}: {} vs {best}", p.mu);
        let (_, m) = t.at(p.slip, 1.0 / t.critical_adhesional_slip()).unwrap();
        assert!((m - p.mu).abs() < 1e-13);
    }
}

#[test]
fn tabulated_start_gives_the_reference_root() {
    for &n in &[1e-6, 0.01, 0.2, 0.5, 0.77, 0.99, 0.999_999] {
        let solver = BreakawaySolver::new(n).unwrap();
        for k in 0..20_000 {
            let ln_ra = -60.0 + k as f64 * 0.006;
            let a = solver.solve(ln_ra).unwrap();
            let b = breakaway_newton(n, ln_ra).unwrap();
            for (x, y, l) in [(a.adhesion, b.adhesion, b.ln_adhesion), (a.sliding, b.sliding, b.ln_sliding)] {
                assert!((x - y).abs() <= 4e-16 * (2.0 + l.abs()) * y, "n {n} ln r_a {ln_ra}: {a:?} vs {b:?}");
            }
        }
    }
}

#[test]
fn extreme_exponents_give_the_limits_and_blocks_equal_single_points() {
    // n → 0: the Amontons split; n → 1 and subnormal n stay finite, shares in [0, 1]
    for &n in &[5e-324, f64::MIN_POSITIVE, 1e-300, 1e-12, 0.2, 0.5, 1.0 - 1e-12, 1.0 - f64::EPSILON] {
        let solver = BreakawaySolver::new(n).unwrap();
        for k in -40..=40 {
            let ln_ra = k as f64 * 0.5;
            let b = solver.solve(ln_ra).unwrap();
            assert!(
                (0.0..=1.0).contains(&b.adhesion) && (0.0..=1.0).contains(&b.sliding),
                "{n} {ln_ra}: {b:?}"
            );
            if n < 1e-11 {
                let a = breakaway_amontons(ln_ra);
                assert!((a.sliding - b.sliding).abs() < 1e-9, "{n} {ln_ra}: {a:?} {b:?}");
            }
        }
        let t = BrushTire::new(4000.0, 0.15, 0.2, 3e7, 1.0, 1.2, n).unwrap();
        // 16 slips: the blocked path (8 at a time) and the scalar one
        let slips: Vec<f64> = (0..16).map(|i| i as f64 / 15.0).collect();
        let c = t.curve(&slips).unwrap();
        for (i, &s) in slips.iter().enumerate() {
            let (b, m) = t.at(s, 1.0 / t.critical_adhesional_slip()).unwrap();
            assert_eq!((b.adhesion, m), (c.adhesion_ratio[i], c.mu[i]), "n {n} S {s}");
        }
        assert!(c.mu.iter().all(|m| m.is_finite() && *m >= 0.0), "{n}: {:?}", c.mu);
    }
}
