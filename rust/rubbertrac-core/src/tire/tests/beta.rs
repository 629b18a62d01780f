//! Unit tests of `crate::tire::beta`.

use super::*;

#[test]
fn matches_the_closed_form_for_a_equal_two() {
    // B(x; 2, 2) = x²/2 − x³/3, B(2, 2) = 1/6
    let b = SymmetricBeta::new(2.0);
    assert!((b.complete() - 1.0 / 6.0).abs() < 1e-16);
    for i in 0..=1000 {
        let x = i as f64 / 1000.0;
        let exact = x * x * (3.0 - 2.0 * x);
        // Clenshaw's sum of 26 terms rounds to a few ulps (measured ≤ 7 near t = ±1).
        assert!((b.regularized(x) - exact).abs() <= 4e-15 * exact, "{x}");
    }
}

#[test]
fn matches_the_closed_form_for_a_three_halves() {
    // ∫₀ˣ √(t(1 − t)) dt = ((2x − 1)√(x(1 − x)) + asin(√x))/4 − … with B(3/2, 3/2) = π/8
    let b = SymmetricBeta::new(1.5);
    assert!((b.complete() - std::f64::consts::PI / 8.0).abs() < 1e-16);
    for i in 1..1000 {
        let x = i as f64 / 1000.0;
        let exact = ((2.0 * x - 1.0) * (x * (1.0 - x)).sqrt() / 4.0 + x.sqrt().asin() / 4.0)
            / (std::f64::consts::PI / 8.0);
        // absolute: the closed form itself cancels at small x
        assert!((b.regularized(x) - exact).abs() < 4e-15, "{x}: {} vs {exact}", b.regularized(x));
    }
}

#[test]
fn complete_beta_matches_gamma_functions() {
    for &a in &[1.0, 1.01, 1.2, 1.5, 5.0 / 3.0, 1.8, 1.99, 2.0] {
        let b = SymmetricBeta::new(a);
        let g = libm::tgamma(a) * libm::tgamma(a) / libm::tgamma(2.0 * a);
        assert!((b.complete() / g - 1.0).abs() < 1e-14, "a = {a}: {} vs {g}", b.complete());
    }
}

#[test]
fn small_arguments_keep_relative_accuracy() {
    // B(x; a, a) → x^a/a as x → 0
    let b = SymmetricBeta::new(1.8);
    let x: f64 = 1e-150;
    let v = b.lower(x, x.ln(), 1.0, 0.0);
    let lead = (1.8 * x.ln()).exp() / 1.8;
    assert!((v / lead - 1.0).abs() < 4e-15);
}
