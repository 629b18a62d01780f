//! Unit tests of `crate::fft` (kept apart from the numerics).

use super::*;
use realfft::RealFftPlanner;

fn signal(l: usize) -> Vec<f64> {
    (0..l).map(|i| ((i as f64) * 0.731).sin() + ((i * i) % 17) as f64 * 0.1 - 0.3).collect()
}

fn reference(x: &[f64]) -> Vec<C64> {
    let mut planner = RealFftPlanner::<f64>::new();
    let r2c = planner.plan_fft_forward(x.len());
    let mut input = x.to_vec();
    let mut out = r2c.make_output_vec();
    r2c.process(&mut input, &mut out).unwrap();
    out
}

fn relative_error(plan: &LongRealFft, buf: &[C64], want: &[C64]) -> f64 {
    let (mut num, mut den) = (0.0, 0.0);
    for (k, w) in want.iter().enumerate() {
        num += (plan.bin(buf, k) - w).norm_sqr();
        den += w.norm_sqr();
    }
    (num / den).sqrt()
}

#[test]
fn roots_are_accurate() {
    for &l in &[2usize, 6, 10, 1000, 2 * 3 * 5 * 7 * 11, 20_000_000] {
        let roots = Roots::new(l);
        for m in (0..l).step_by((l / 997).max(1)) {
            let exact = C64::from_polar(1.0, -2.0 * std::f64::consts::PI * (m as f64) / (l as f64));
            assert!((roots.get(m) - exact).norm() < 2e-15, "l={l} m={m}");
        }
    }
}

#[test]
fn factors_are_balanced_with_a_cache_friendly_stride() {
    assert_eq!(split(10_000_000), (3200, 3125));
    assert_eq!(split(1 << 20), (1024, 1024));
    assert_eq!(split(97), (1, 97));
    for n in [2usize, 12, 1000, 3 * 5 * 7 * 64, 1 << 21, 2 * 3 * 5 * 7 * 11 * 13] {
        let (n1, n2) = split(n);
        assert_eq!(n1 * n2, n);
        assert!(n1 <= 16 * n2 && n2 <= 16 * n1, "n={n}: {n1} × {n2}");
    }
}

#[test]
fn position_is_a_bijection() {
    for &l in &[2usize, 4, 12, 210, 2 * 3125 * 3200 / 100, 2 * 97, 2 * 64 * 27] {
        let plan = LongRealFft::new(l).unwrap();
        let n = plan.complex_len();
        let mut seen = vec![false; n];
        for k in 0..n {
            let p = plan.position(k);
            assert!(!seen[p], "l={l}: position {p} twice");
            seen[p] = true;
        }
    }
}

#[test]
fn matches_realfft_for_many_sizes() {
    // Powers of two, odd factors (3·5·7), n1 ≠ n2, 7-smooth mixtures, primes and tiny sizes.
    let sizes = [
        2usize,
        4,
        6,
        8,
        10,
        14,
        2 * 3 * 5 * 7,
        2 * 9 * 25 * 49,
        2 * 1024,
        2 * 2048,
        2 * 3 * 1024,
        2 * 5 * 5 * 7 * 7 * 3,
        2 * 97,
        2 * 1009,
        2 * 64 * 27,
        2 * 3125 * 32,
        2 * 7 * 7 * 7 * 5 * 3,
        2 * 2 * 3 * 3 * 5 * 7 * 7 * 11,
        2 * 125_000,
    ];
    for &l in &sizes {
        let plan = LongRealFft::new(l).unwrap();
        let x = signal(l);
        let mut buf = plan.make_buffer();
        plan.fill(&mut buf, &x, |v| v).unwrap();
        plan.process(&mut buf).unwrap();
        let err = relative_error(&plan, &buf, &reference(&x));
        assert!(err < 1e-13, "l={l} factors={:?} err={err:e}", plan.factors());
    }
}

#[test]
fn process_real_equals_fill_then_process() {
    for &l in &[2usize, 6, 2 * 105, 2 * 97, 2 * 64 * 27, 2 * 3125 * 32] {
        let plan = LongRealFft::new(l).unwrap();
        let x = signal((l / 2 + 3).min(l)); // zero padded to L
        let mut want = plan.make_buffer();
        plan.fill(&mut want, &x, |v| v * v - 1.0).unwrap();
        plan.process(&mut want).unwrap();
        let mut got = vec![C64::new(f64::NAN, 1.0); plan.complex_len()];
        plan.process_real(&x, |v| v * v - 1.0, &mut got).unwrap();
        assert_eq!(got, want, "l={l}");
        // With a pointwise step fused into the last pass; position 0 is left alone.
        let mut other: Vec<C64> = (0..plan.complex_len()).map(|j| C64::new(j as f64, 1.0)).collect();
        let mut got = plan.make_buffer();
        plan.process_real_then(
            &x,
            |v| v * v - 1.0,
            &mut got,
            &mut other,
            |a, o| {
                let t = *a;
                *a *= *o;
                *o = t;
            },
        )
        .unwrap();
        assert_eq!(got[0], want[0]);
        assert_eq!(other[0], C64::new(0.0, 1.0));
        for p in 1..plan.complex_len() {
            assert_eq!(other[p], want[p], "l={l} p={p}");
            assert_eq!(got[p], want[p] * C64::new(p as f64, 1.0), "l={l} p={p}");
        }
    }
}

#[test]
fn fill_pads_with_zeros() {
    let plan = LongRealFft::new(2 * 3 * 7 * 9000).unwrap();
    for &len in &[0usize, 1, 5, 2 * MIN_CHUNK + 1, 3 * 7 * 9000 + 3] {
        let x = signal(len);
        let mut buf = vec![C64::new(7.0, 7.0); plan.complex_len()];
        plan.fill(&mut buf, &x, |v| 2.0 * v).unwrap();
        for (j, c) in buf.iter().enumerate() {
            let at = |i: usize| if i < len { 2.0 * x[i] } else { 0.0 };
            assert_eq!(*c, C64::new(at(2 * j), at(2 * j + 1)), "len={len} j={j}");
        }
    }
    let mut buf = plan.make_buffer();
    assert!(plan.fill(&mut buf, &signal(plan.len() + 1), |v| v).is_err());
}

#[test]
fn even_extension_matches_naive_construction() {
    for &l in &[2usize, 4, 6, 2 * 105, 2 * 1024 * 3, 2 * 3125 * 32, 2 * 97, 2 * 50_000] {
        let plan = LongRealFft::new(l).unwrap();
        let n = plan.complex_len();
        // A spectrum in the permuted layout: R_k = k + 0.5 (as re), −k (as im), R_n = −1.
        let mut spec = plan.make_buffer();
        for k in 0..n {
            spec[plan.position(k)] = C64::new(k as f64 + 0.5, -(k as f64));
        }
        let mut out = vec![C64::new(f64::NAN, f64::NAN); n];
        plan.even_extension(&spec, |c| c.re, -1.0, &mut out).unwrap();
        let r = |k: usize| if k == n { -1.0 } else { k as f64 + 0.5 };
        let e: Vec<f64> = (0..l).map(|i| if i <= n { r(i) } else { r(l - i) }).collect();
        for j in 0..n {
            assert_eq!(out[j], C64::new(e[2 * j], e[2 * j + 1]), "l={l} j={j}");
        }
        // Its transform is L × the inverse DFT of R: real and even.
        plan.even_extension(&spec, |c| 1.0 - c.im, 0.5, &mut out).unwrap();
        plan.process(&mut out).unwrap();
        let r2 = |k: usize| if k == n { 0.5 } else { k as f64 + 1.0 };
        let x: Vec<f64> = (0..l).map(|i| if i <= n { r2(i) } else { r2(l - i) }).collect();
        let want = reference(&x);
        assert!(relative_error(&plan, &out, &want) < 1e-13, "l={l}");
    }
}

#[test]
fn extract_reads_natural_bins() {
    for &l in &[4usize, 2 * 105, 2 * 3125 * 32, 2 * 97, 2 * 50_000] {
        let plan = LongRealFft::new(l).unwrap();
        let n = plan.complex_len();
        let mut buf = plan.make_buffer();
        for k in 0..n {
            buf[plan.position(k)] = C64::new(k as f64, 0.0);
        }
        for &(first, count) in &[(1usize, n - 1), (1, (n - 1) / 2), (n / 2, n - n / 2 - 1), (n - 1, 1)] {
            let mut out = vec![f64::NAN; count];
            plan.extract(&buf, first, &mut out, |c| c.re * 2.0).unwrap();
            for (i, &v) in out.iter().enumerate() {
                assert_eq!(v, 2.0 * (first + i) as f64, "l={l} first={first}");
            }
        }
        assert!(plan.extract(&buf, 0, &mut [0.0; 1], |c| c.re).is_err());
        assert!(plan.extract(&buf, 1, &mut vec![0.0; n], |c| c.re).is_err());
    }
}

#[test]
fn bad_lengths_are_errors() {
    assert!(LongRealFft::new(0).is_err());
    assert!(LongRealFft::new(7).is_err());
    let plan = LongRealFft::new(8).unwrap();
    assert!(plan.process(&mut [C64::default(); 3]).is_err());
}
