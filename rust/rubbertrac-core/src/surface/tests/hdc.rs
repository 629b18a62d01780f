//! Unit tests of `crate::surface::hdc` (kept apart from the numerics).

use super::*;

fn brute(z: &[f64], rows: usize, cols: usize, k: usize) -> (f64, u64) {
    let (mut s, mut c) = (0.0, 0u64);
    for r in 0..rows {
        let row = &z[r * cols..(r + 1) * cols];
        for i in 0..cols.saturating_sub(k) {
            let d = row[i + k] - row[i];
            if d.is_finite() {
                s += d * d;
                c += 1;
            }
        }
    }
    (s, c)
}

fn sample(rows: usize, cols: usize, drop_every: usize) -> Vec<f64> {
    (0..rows * cols)
        .map(|i| {
            if drop_every > 0 && (i * 7919) % drop_every == 0 {
                f64::NAN
            } else {
                ((i as f64) * 0.37).sin() * 1e-3 + ((i * i) % 13) as f64 * 1e-5
            }
        })
        .collect()
}

#[test]
fn fft_and_direct_match_bruteforce_with_dropouts() {
    for &(rows, cols, drop) in &[(1, 50, 0), (1, 97, 5), (3, 64, 4), (4, 33, 0), (2, 200, 3)] {
        let z = sample(rows, cols, drop);
        let p = Profiles::new("z", &z, rows, cols).unwrap();
        let all = height_difference_correlation(p, cols - 1).unwrap();
        let lags: Vec<usize> = (1..cols).step_by(3).collect();
        let direct = parallel::install(|| direct_sums(&p, &lags));
        for (j, &k) in all.lags.to_vec().iter().enumerate() {
            let (s, c) = brute(&z, rows, cols, k);
            assert_eq!(all.count[j] as u64, c, "count rows={rows} cols={cols} k={k}");
            if c > 0 {
                let want = s / c as f64;
                assert!((all.cz[j] - want).abs() <= 1e-9 * want.max(1e-12), "k={k}: {} vs {want}", all.cz[j]);
            }
        }
        for (j, &k) in lags.iter().enumerate() {
            let (s, c) = brute(&z, rows, cols, k);
            assert_eq!(direct.1[j], c as f64);
            assert!((direct.0[j] - s).abs() <= 1e-12 * s.max(1e-300));
        }
    }
}

fn assert_close(a: &(Vec<f64>, Vec<i64>), b: &(Vec<f64>, Vec<i64>), what: &str) {
    assert_eq!(a.1, b.1, "{what}: counts");
    let top = b.0.iter().fold(0.0f64, |m, v| m.max(v.abs()));
    for (k, (x, y)) in a.0.iter().zip(&b.0).enumerate() {
        assert!((x - y).abs() <= 1e-12 * top, "{what}: lag {}: {x} vs {y}", k + 1);
    }
}

#[test]
fn parallel_long_path_matches_realfft_path_and_bruteforce() {
    // Small profiles forced onto the parallel path (threshold 0): with and without dropouts,
    // even and odd padded lengths, partial lag ranges, nearly all NaN.
    for &(cols, drop, k_max) in
        &[(50, 0, 49), (97, 5, 96), (200, 3, 120), (1001, 7, 1000), (1001, 0, 17), (64, 2, 63)]
    {
        let z = sample(1, cols, drop);
        let p = Profiles::new("z", &z, 1, cols).unwrap();
        let par = parallel::install(|| fft_sums_with(&p, k_max, 0));
        let seq = parallel::install(|| fft_sums_with(&p, k_max, usize::MAX));
        assert_close(&par, &seq, &format!("cols={cols} drop={drop}"));
        let top = (1..cols).map(|k| brute(&z, 1, cols, k).0).fold(0.0, f64::max);
        for k in 1..=k_max {
            let (s, c) = brute(&z, 1, cols, k);
            assert_eq!(par.1[k - 1], c as i64, "cols={cols} k={k}");
            assert!((par.0[k - 1] - s).abs() <= 1e-12 * top.max(s), "cols={cols} k={k}");
        }
    }
    let mut z = vec![f64::NAN; 300];
    z[7] = 1.0;
    let p = Profiles::single("z", &z).unwrap();
    assert_eq!(parallel::install(|| fft_sums_with(&p, 10, 0)), (vec![0.0; 10], vec![0; 10]));
}

#[test]
fn hdc_of_long_profile_with_dropouts_matches_bruteforce() {
    // Above LONG_FFT_MIN_LEN: the public call takes the parallel transform.
    let cols = LONG_FFT_MIN_LEN / 2 + 1234;
    let z = sample(1, cols, 20);
    let p = Profiles::single("z", &z).unwrap();
    let all = height_difference_correlation(p, cols - 1).unwrap();
    let seq = parallel::install(|| fft_sums_with(&p, cols - 1, usize::MAX));
    let par = parallel::install(|| fft_sums(&p, cols - 1));
    assert_close(&par, &seq, "long profile");
    for k in [1, 2, 3, 100, 4321, cols / 2, cols - 2, cols - 1] {
        let (s, c) = brute(&z, 1, cols, k);
        assert_eq!(all.count[k - 1] as u64, c, "k={k}");
        if c == 0 {
            assert!(all.cz[k - 1].is_nan());
            continue;
        }
        let want = s / c as f64;
        assert!((all.cz[k - 1] - want).abs() <= 1e-9 * want, "k={k}: {} vs {want}", all.cz[k - 1]);
    }
}

#[test]
fn bad_input_is_an_error() {
    let nan = [f64::NAN; 10];
    assert!(height_difference_correlation(Profiles::single("z", &nan).unwrap(), 3).is_err());
    let z = [1.0, 2.0, 3.0];
    let p = Profiles::single("z", &z).unwrap();
    assert!(height_difference_correlation(p, 3).is_err());
    assert!(height_difference_correlation(p, 0).is_err());
    assert!(height_difference_correlation_at(p, &[2, 1]).is_err());
    assert!(height_difference_correlation_at(p, &[]).is_err());
    assert!(Profiles::single("z", &[1.0, f64::INFINITY]).is_err());
    assert!(Profiles::new("z", &z, 2, 2).is_err());
}

#[test]
fn sparse_counts_equal_brute_force_pair_counts() {
    for (n, step) in [(2usize, 1usize), (10, 3), (97, 7), (200, 2), (64, 1)] {
        let drops: Vec<usize> = (0..n).filter(|i| (i * 7919) % (step + 3) == 0).collect();
        let k_top = n - 1;
        let got = sparse_counts(n, k_top, &drops);
        for k in 1..=k_top {
            let want = (0..n - k).filter(|&i| !drops.contains(&i) && !drops.contains(&(i + k))).count();
            assert_eq!(got[k - 1], want as f64, "n={n} k={k}");
        }
    }
}
