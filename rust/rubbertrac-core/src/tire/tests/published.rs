//! Unit tests of `crate::tire::published`.

use super::*;

#[test]
fn f2_at_n_zero_is_f1_and_vanishes_at_zero() {
    let s: Vec<f64> = (0..=100).map(|i| i as f64 / 100.0).collect();
    for &g in &[0.7, 1.0, 1.8] {
        let a = f1(&s, g).unwrap();
        let b = f2_published(&s, g, 0.0).unwrap();
        for (x, y) in a.iter().zip(&b) {
            assert!((x - y).abs() < 2e-15);
        }
        for &n in &[0.1, 0.5, 0.9] {
            assert_eq!(f2_published(&[0.0], g, n).unwrap()[0], 0.0);
        }
    }
    let r = f2_published(&[1.0], 1.0, 1.0 / 3.0).unwrap()[0] / f2_published(&[1.0], 1.0, 0.0).unwrap()[0];
    assert!((r - 1.1088).abs() < 5e-5);
}

#[test]
fn refuses_bad_arguments() {
    assert!(f1(&[0.5, 1.5], 1.0).is_err());
    assert!(f1(&[0.5], 0.0).is_err());
    assert!(f2_published(&[0.5], 1.0, 1.0).is_err());
    assert!(f2_published(&[f64::NAN], 1.0, 0.2).is_err());
}
