//! Unit tests of `crate::surface::preprocess` (kept apart from the numerics).

use super::*;

fn lcg(seed: &mut u64) -> f64 {
    *seed = seed.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
    ((*seed >> 11) as f64) / (1u64 << 53) as f64
}

fn brute_median(v: &[f64]) -> f64 {
    let mut s = v.to_vec();
    s.sort_by(f64::total_cmp);
    let n = s.len();
    if n % 2 == 1 {
        s[n / 2]
    } else {
        (s[n / 2 - 1] + s[n / 2]) / 2.0
    }
}

#[test]
fn sliding_median_and_mad_match_bruteforce() {
    let mut seed = 7;
    for &(n, w) in &[(50usize, 3usize), (200, 7), (300, 8), (97, 97), (1000, 41)] {
        // Quantised values so that ties occur.
        let v: Vec<f64> = (0..n).map(|_| (lcg(&mut seed) * 20.0).floor()).collect();
        let mut win = SortedWindow::new(&v[..w]);
        for s0 in 0..=n - w {
            if s0 > 0 {
                win.replace(v[s0 - 1], v[s0 + w - 1]);
            }
            let slice = &v[s0..s0 + w];
            let med = brute_median(slice);
            let dev: Vec<f64> = slice.iter().map(|x| (x - med).abs()).collect();
            let (m, mad) = median_mad(&win.s);
            assert_eq!(m, med, "n={n} w={w} s0={s0}");
            assert_eq!(mad, brute_median(&dev), "n={n} w={w} s0={s0}");
        }
    }
}

#[test]
fn despike_removes_isolated_and_clustered_spikes_only() {
    let mut seed = 1;
    let n = 5000;
    let mut z: Vec<f64> = (0..n).map(|i| (i as f64 * 0.05).sin() + 0.1 * (lcg(&mut seed) - 0.5)).collect();
    let spikes = [100usize, 101, 102, 2000, 3999, 4999];
    for &i in &spikes {
        z[i] += 40.0;
    }
    z[1999] = f64::NAN; // a spike adjacent to a dropout
    let d = despike(Profiles::single("z", &z).unwrap(), &DespikeOptions::default()).unwrap();
    let found: Vec<usize> = (0..n).filter(|&i| d.mask[i]).collect();
    assert_eq!(found, spikes);
    assert_eq!(d.removed, spikes.len());
    assert!(d.z[1999].is_nan() && d.z[100].is_nan() && !d.z[0].is_nan());
}

#[test]
fn detrend_removes_a_polynomial_exactly() {
    let n = 1001;
    let base: Vec<f64> = (0..n).map(|i| ((i * 7919) % 101) as f64 * 1e-3).collect();
    let with: Vec<f64> = base
        .iter()
        .enumerate()
        .map(|(i, &b)| {
            let x = i as f64;
            if i % 13 == 0 {
                f64::NAN
            } else {
                b + 5.0 - 0.3 * x + 2e-4 * x * x - 1e-7 * x * x * x
            }
        })
        .collect();
    let base_nan: Vec<f64> =
        base.iter().enumerate().map(|(i, &b)| if i % 13 == 0 { f64::NAN } else { b }).collect();
    let a = detrend(Profiles::single("z", &with).unwrap(), Trend::Polynomial(3)).unwrap();
    let b = detrend(Profiles::single("z", &base_nan).unwrap(), Trend::Polynomial(3)).unwrap();
    for (x, y) in a.iter().zip(&b) {
        assert!(x.is_nan() == y.is_nan());
        if x.is_finite() {
            assert!((x - y).abs() < 1e-9, "{x} {y}");
        }
    }
}

#[test]
fn bad_options_are_errors() {
    let z = [1.0, 2.0, 4.0, 3.0];
    let p = Profiles::single("z", &z).unwrap();
    assert!(detrend(p, Trend::Polynomial(4)).is_err());
    assert!(detrend(p, Trend::Plane).is_err());
    let bad = DespikeOptions { window: 4, ..Default::default() };
    assert!(despike(p, &bad).is_err());
    let bad = DespikeOptions { floor: 1.5, ..Default::default() };
    assert!(despike(p, &bad).is_err());
    // A plane of a one-column scan is a shape problem of z, not a degree it never had.
    let col = [0.0; 5];
    let e = detrend(Profiles::new("z", &col, 5, 1).unwrap(), Trend::Plane).unwrap_err();
    assert!(matches!(e, Error::InvalidData { name: "z", .. }), "{e}");
    let nan = [f64::NAN, 1.0, f64::NAN, f64::NAN];
    assert!(detrend(Profiles::single("z", &nan).unwrap(), Trend::Polynomial(1)).is_err());
}
