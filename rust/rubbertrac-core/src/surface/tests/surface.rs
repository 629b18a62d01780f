//! Unit tests of `crate::surface` (kept apart from the numerics).

use super::*;

#[test]
fn smooth_length_is_smooth_and_minimal() {
    fn is_smooth(mut m: usize) -> bool {
        for p in [2, 3, 5, 7] {
            while m % p == 0 {
                m /= p;
            }
        }
        m == 1
    }
    for n in 1..3000 {
        let l = smooth_length(n);
        assert!(l >= n && is_smooth(l), "n={n} l={l}");
        assert!((n..l).all(|m| !is_smooth(m)), "n={n} l={l} not minimal");
    }
    assert_eq!(smooth_length(19_999_999), 20_000_000);
}
