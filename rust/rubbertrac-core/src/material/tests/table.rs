//! Unit tests of `crate::material::table` (kept apart from the numerics).

use super::*;

#[test]
fn pchip_passes_through_the_nodes_exactly() {
    let x = vec![0.0, 0.3, 1.0, 2.5, 3.0];
    let y = vec![1.0, 2.0, 2.0, -1.0, 4.0];
    let p = Pchip::new("x", x.clone(), "y", y.clone()).unwrap();
    for (a, b) in x.iter().zip(&y) {
        assert_eq!(p.eval(*a), *b);
    }
}

#[test]
fn pchip_does_not_overshoot_monotone_data() {
    let x = vec![0.0, 1.0, 1.1, 4.0, 4.2, 9.0];
    let y = vec![0.0, 0.0, 5.0, 5.1, 9.0, 9.0];
    let p = Pchip::new("x", x, "y", y).unwrap();
    let mut prev = f64::NEG_INFINITY;
    for i in 0..=9000 {
        let v = p.eval(i as f64 * 1e-3);
        assert!(v >= prev - 1e-12 && (-1e-12..=9.0 + 1e-12).contains(&v), "{i}: {v}");
        prev = v;
    }
}

#[test]
fn pchip_slopes_match_scipy_for_a_known_case() {
    // scipy.interpolate.PchipInterpolator([0, 1, 3, 4], [0, 1, 2, 5]).derivative()(x)
    let p = Pchip::new("x", vec![0.0, 1.0, 3.0, 4.0], "y", vec![0.0, 1.0, 2.0, 5.0]).unwrap();
    let want =
        [1.166_666_666_666_666_7, 0.692_307_692_307_692_3, 0.931_034_482_758_620_8, 3.833_333_333_333_333];
    for (d, w) in p.slopes().iter().zip(want) {
        assert!((d - w).abs() < 1e-12, "{d} vs {w}");
    }
}

#[test]
fn two_nodes_give_the_straight_line_and_linear_ends_continue_it() {
    let p = Pchip::new("x", vec![0.0, 2.0], "y", vec![1.0, 5.0]).unwrap();
    assert!((p.eval(0.5) - 2.0).abs() < 1e-15);
    let (v, out) = p.eval_linear_ends(3.0);
    assert!(out && (v - 7.0).abs() < 1e-15);
}

#[test]
fn bad_nodes_are_refused_naming_the_argument() {
    let e = Pchip::new("x", vec![0.0, 1.0, 1.0], "y", vec![0.0; 3]).unwrap_err();
    assert!(e.to_string().starts_with("x: duplicate"), "{e}");
    assert!(Pchip::new("x", vec![0.0], "y", vec![0.0]).is_err());
    assert!(Pchip::new("x", vec![0.0, 1.0], "y", vec![0.0, f64::NAN]).is_err());
}

#[test]
fn table_curve_accepts_decreasing_frequencies_and_refuses_others() {
    let w = [1.0, 10.0, 100.0];
    let (gp, gpp) = ([1e6, 2e6, 5e6], [1e5, 3e5, 2e5]);
    let a = TableCurve::new(&w, &gp, &gpp, false).unwrap();
    let rev = |v: &[f64]| v.iter().rev().copied().collect::<Vec<_>>();
    let b = TableCurve::new(&rev(&w), &rev(&gp), &rev(&gpp), false).unwrap();
    assert_eq!(a, b);
    assert_eq!(a.eval_log(1.0), (2e6, 3e5, false));
    for bad in [[1.0, 10.0, 10.0], [1.0, 100.0, 10.0]] {
        let e = TableCurve::new(&bad, &gp, &gpp, false).unwrap_err();
        assert!(e.to_string().starts_with("frequency:"), "{e}");
    }
    let e = TableCurve::new(&w, &[1e6, -1.0, 1e6], &gpp, false).unwrap_err();
    assert!(e.to_string().starts_with("storage:"), "{e}");
}
