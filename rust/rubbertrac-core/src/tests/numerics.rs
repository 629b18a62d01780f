use super::*;

#[test]
fn gauss_kronrod_integrates_smooth_and_kinked_functions_to_tolerance() {
    let q = integrate(|x: f64| x.exp(), 0.0, 3.0, 1e-13, 0.0);
    assert!(q.converged && (q.value / (3f64.exp() - 1.0) - 1.0).abs() < 1e-14, "{q:?}");
    // a kink at 0.3: |x − 0.3| on [0, 1] = (0.09 + 0.49)/2
    let q = integrate(|x: f64| (x - 0.3).abs(), 0.0, 1.0, 1e-12, 0.0);
    assert!(q.converged && (q.value / 0.29 - 1.0).abs() < 1e-12, "{q:?}");
    // x^1.5 on [0, 1]: algebraic endpoint singularity of the second derivative
    let q = integrate(|x: f64| x * x.sqrt(), 0.0, 1.0, 1e-12, 0.0);
    assert!(q.converged && (q.value / 0.4 - 1.0).abs() < 1e-12, "{q:?}");
}

#[test]
fn brent_finds_roots_to_tolerance_and_refuses_a_non_bracket() {
    let f = |x: f64| x * x * x - 2.0;
    let (x, fx) = brent_root(f, (0.0, f(0.0)), (2.0, f(2.0)), 1e-15, 0.0, 100).unwrap();
    assert!((x - 2f64.cbrt()).abs() < 1e-14 && fx.abs() < 1e-13);
    assert!(brent_root(f, (2.0, f(2.0)), (3.0, f(3.0)), 1e-15, 0.0, 100).is_err());
}
