//! Unit tests of `crate::surface::summits` (kept apart from the numerics).

use super::*;

#[test]
fn summits_of_a_known_profile() {
    // Two rows of 7 with window 3: windows [0,3), [3,6); the last sample is dropped.
    let nan = f64::NAN;
    let z = [0.0, 2.0, 1.0, 5.0, nan, 3.0, 100.0, 1.0, nan, nan, -1.0, 0.0, 4.0, -100.0];
    let p = Profiles::new("z", &z, 2, 7).unwrap();
    let s = summits(p, 1.0, 3.0).unwrap();
    let mean = z.iter().filter(|v| v.is_finite()).sum::<f64>() / 11.0;
    // Row 1, window 0 has 1 finite of 3 (< 50 %): skipped.
    let want = [2.0 - mean, 5.0 - mean, 4.0 - mean];
    assert_eq!(s.heights.len(), 3);
    for (a, b) in s.heights.iter().zip(want) {
        assert!((a - b).abs() < 1e-12);
    }
    assert_eq!((s.windows, s.skipped, s.window), (4, 1, 3));
}

#[test]
fn bad_windows_are_errors() {
    let z: Vec<f64> = (0..10).map(|i| (i as f64).sin()).collect();
    let p = Profiles::single("z", &z).unwrap();
    assert!(summits(p, 1.0, 1.4).is_err());
    assert!(summits(p, 1.0, 11.0).is_err());
    assert!(summits(p, 0.0, 2.0).is_err());
    assert!(summits(p, 1.0, 6.0).is_err(), "one window only");
    assert!(summits(p, 1.0, 5.0).is_ok());
}

#[test]
fn a_track_window_that_does_not_fit_is_the_data_s_or_the_caller_s_fault() {
    assert_eq!(track_window(1e-4, 5e-3, 1000, false), Ok(50));
    assert!(matches!(track_window(1e-4, 1.0, 1000, false), Err(Error::InsufficientData { .. })));
    assert!(matches!(track_window(1e-4, 1.0, 1000, true), Err(Error::InsufficientData { .. })));
    assert!(matches!(track_window(1e-4, 1e-4, 1000, false), Err(Error::InsufficientData { .. })));
    assert!(matches!(track_window(1e-4, 1e-4, 1000, true), Err(Error::InvalidParameter { .. })));
    assert!(matches!(track_window(1e-4, 0.0, 1000, true), Err(Error::InvalidParameter { .. })));
}
