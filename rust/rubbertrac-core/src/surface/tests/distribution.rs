//! Unit tests of `crate::surface::distribution` (kept apart from the numerics).

use super::*;

fn naive(z: &[f64]) -> (f64, f64, f64, f64) {
    let v: Vec<f64> = z.iter().copied().filter(|v| v.is_finite()).collect();
    let n = v.len() as f64;
    let m = v.iter().sum::<f64>() / n;
    let mk = |k: i32| v.iter().map(|x| (x - m).powi(k)).sum::<f64>() / n;
    let (m2, m3, m4) = (mk(2), mk(3), mk(4));
    (m, m2.sqrt(), m3 / m2.powf(1.5), m4 / (m2 * m2))
}

#[test]
fn moments_match_naive_with_offset_and_dropouts() {
    let z: Vec<f64> = (0..100_001)
        .map(|i| if i % 17 == 3 { f64::NAN } else { 1e3 + ((i as f64) * 0.731).sin().powi(3) * 1e-3 })
        .collect();
    let m = moments(Profiles::single("z", &z).unwrap()).unwrap();
    let (mean, s, sk, ku) = naive(&z);
    assert!((m.mean - mean).abs() < 1e-12 * mean);
    assert!((m.sigma - s).abs() < 1e-7 * s, "{} {s}", m.sigma);
    assert!((m.skewness - sk).abs() < 1e-6, "{} {sk}", m.skewness);
    assert!((m.kurtosis - ku).abs() < 1e-6);
    assert_eq!(m.count, z.iter().filter(|v| v.is_finite()).count());
}

#[test]
fn constant_and_nan_profiles_are_errors() {
    let c = [0.1; 50];
    assert!(matches!(moments(Profiles::single("z", &c).unwrap()), Err(Error::InsufficientData { .. })));
    let nan = [f64::NAN; 5];
    assert!(matches!(moments(Profiles::single("z", &nan).unwrap()), Err(Error::InvalidData { .. })));
    let one = [f64::NAN, 1.0];
    assert!(matches!(moments(Profiles::single("z", &one).unwrap()), Err(Error::InsufficientData { .. })));
}

#[test]
fn huge_and_tiny_heights_have_exact_moments() {
    // (±1e90)⁴ overflows, (±1e-90)⁴ underflows: the moments are homogeneous in z. Beyond
    // MAX_ABS_HEIGHT `Profiles` refuses the heights; the kernel itself is exact up to f64::MAX.
    let check = |a: f64, m: Moments| {
        assert_eq!((m.mean, m.skewness), (0.0, 0.0), "a = {a:e}");
        assert!((m.sigma / a - 1.0).abs() < 1e-15 && (m.kurtosis - 1.0).abs() < 1e-15, "{a:e}: {m:?}");
    };
    for a in [1e100, 1e90, 1e-90, 5e-324] {
        let z: Vec<f64> = [a, -a].repeat(8);
        check(a, moments(Profiles::single("z", &z).unwrap()).unwrap());
    }
    for a in [1e200, f64::MAX] {
        let z: Vec<f64> = [a, -a].repeat(8);
        check(a, parallel::install(|| moments_in_pool(&z)).unwrap());
    }
    let mut z: Vec<f64> = [1e200, -1e200].repeat(8);
    z.push(1e200);
    let m = parallel::install(|| moments_in_pool(&z)).unwrap();
    let scaled: Vec<f64> = z.iter().map(|v| v / 1e200).collect();
    let (mean, s, sk, ku) = naive(&scaled);
    assert!((m.mean / (mean * 1e200) - 1.0).abs() < 1e-14);
    assert!((m.sigma / (s * 1e200) - 1.0).abs() < 1e-14);
    assert!((m.skewness - sk).abs() < 1e-14 && (m.kurtosis - ku).abs() < 1e-14);
}

#[test]
fn histogram_density_integrates_to_one_and_counts_all() {
    let z: Vec<f64> = (0..10_000).map(|i| ((i * 7919) % 1000) as f64 / 1000.0).collect();
    let h = histogram(Profiles::single("z", &z).unwrap(), 7, None).unwrap();
    assert_eq!(h.counts.iter().sum::<u64>(), 10_000);
    let integral: f64 = h.density.iter().zip(h.edges.windows(2)).map(|(d, e)| d * (e[1] - e[0])).sum();
    assert!((integral - 1.0).abs() < 1e-12);
    let h = histogram(Profiles::single("z", &z).unwrap(), 4, Some((0.25, 0.5))).unwrap();
    assert_eq!(h.counts.iter().sum::<u64>() as usize + h.outside, 10_000);
    assert!(histogram(Profiles::single("z", &z).unwrap(), 0, None).is_err());
    assert!(histogram(Profiles::single("z", &z).unwrap(), 3, Some((1.0, 1.0))).is_err());
    assert!(histogram(Profiles::single("z", &z).unwrap(), 3, Some((5.0, 6.0))).is_err());
}
