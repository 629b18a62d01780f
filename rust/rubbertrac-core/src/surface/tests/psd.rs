//! Unit tests of `crate::surface::psd` (kept apart from the numerics).

use super::*;

#[test]
fn boxcar_periodogram_obeys_parseval() {
    let z: Vec<f64> = (0..1001).map(|i| ((i * i) % 17) as f64 * 0.1 + (i as f64 * 0.3).sin()).collect();
    let p = Profiles::single("z", &z).unwrap();
    let s = periodogram(p, 0.5, Window::Boxcar, Detrend::Mean, DropoutPolicy::default()).unwrap();
    let df = s.freq[1];
    let var = {
        let m = z.iter().sum::<f64>() / z.len() as f64;
        z.iter().map(|v| (v - m) * (v - m)).sum::<f64>() / z.len() as f64
    };
    let total: f64 = s.psd.iter().sum::<f64>() * df;
    assert!((total - var).abs() < 1e-12 * var, "{total} vs {var}");
}

#[test]
fn short_gaps_are_bridged_long_gaps_refused() {
    let mut z: Vec<f64> = (0..200).map(|i| (i as f64 * 0.2).sin()).collect();
    z[50] = f64::NAN;
    z[51] = f64::NAN;
    let pol = DropoutPolicy { max_gap: 2, max_bridged_fraction: 0.5 };
    let s = periodogram(Profiles::single("z", &z).unwrap(), 1.0, Window::Hann, Detrend::Mean, pol).unwrap();
    assert_eq!(s.bridged, 2);
    z[52] = f64::NAN;
    let e = periodogram(Profiles::single("z", &z).unwrap(), 1.0, Window::Hann, Detrend::Mean, pol);
    assert!(matches!(e, Err(Error::InsufficientData { .. })));
    let w = welch(Profiles::single("z", &z).unwrap(), 1.0, 40, 20, Window::Hann, Detrend::Mean, pol).unwrap();
    assert!(w.skipped > 0 && w.segments > 0);
}
