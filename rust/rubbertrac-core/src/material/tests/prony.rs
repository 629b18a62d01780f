//! Unit tests of `crate::material::prony` (kept apart from the numerics).

use super::*;

#[test]
fn one_maxwell_term_matches_its_closed_form_and_limits() {
    let p = Prony::new(1e6, &[2e6], &[1e-3]).unwrap();
    let (gp, gpp) = p.eval(1e3);
    assert!((gp - 2e6).abs() < 1e-6 && (gpp - 1e6).abs() < 1e-6, "{gp} {gpp}");
    assert_eq!(p.eval(0.0), (1e6, 0.0));
    assert_eq!(p.eval(f64::INFINITY), (3e6, 0.0));
}

#[test]
fn bad_terms_are_refused_naming_the_argument() {
    for (g_inf, g, tau, name) in [
        (-1.0, vec![1.0], vec![1.0], "g_inf"),
        (0.0, vec![-1.0], vec![1.0], "g_i"),
        (0.0, vec![1.0], vec![0.0], "tau_i"),
        (0.0, vec![1.0, 2.0], vec![1.0], "tau_i"),
        (0.0, vec![0.0], vec![1.0], "g_i"),
    ] {
        let e = Prony::new(g_inf, &g, &tau).unwrap_err();
        assert!(e.to_string().starts_with(name), "{e}");
    }
}

#[test]
fn block_kernel_matches_the_scalar_terms_across_the_clamp_and_limits() {
    let tau: Vec<f64> = (0..25).map(|i| 10f64.powf(-12.0 + 0.5 * i as f64)).collect();
    let g: Vec<f64> = tau.iter().map(|t| 1e6 * t.powf(-0.2)).collect();
    for g_inf in [0.0, 1e6] {
        let p = Prony::new(g_inf, &g, &tau).unwrap();
        // Ordinary blocks (vector path), partial blocks, and blocks reaching ωτ ≥ the clamp,
        // ω = 0 and ω = ∞ (scalar path).
        let cases: Vec<Vec<f64>> = vec![
            (0..PRONY_BLOCK).map(|j| 10f64.powf(-20.0 + 2.5 * j as f64)).collect(),
            vec![1e-3, 1.0, 1e5],
            vec![1.0, 1e160, 2.0],
            vec![1.0, 1e70, 1e-70, 3.0],
            vec![0.0, 1.0, f64::INFINITY],
            vec![1e-300; PRONY_BLOCK],
        ];
        for w in cases {
            let mut block = [0.0; PRONY_BLOCK];
            block[..w.len()].copy_from_slice(&w);
            let (a, b) = p.eval_block(&block);
            for (j, &wj) in block.iter().enumerate() {
                let (ga, gb) = p.eval(wj);
                let close = |x: f64, y: f64| x == y || (x - y).abs() <= 1e-14 * y.abs();
                assert!(
                    close(a[j], ga) && close(b[j], gb),
                    "ω = {wj}: block {} {}, scalar {ga} {gb}",
                    a[j],
                    b[j]
                );
            }
        }
    }
}

#[test]
fn block_kernel_of_a_purely_elastic_solid_is_constant() {
    let p = Prony::new(2e6, &[], &[]).unwrap();
    let mut w = [1.0; PRONY_BLOCK];
    (w[0], w[2]) = (0.0, f64::INFINITY);
    let (a, b) = p.eval_block(&w);
    assert_eq!((&a[..3], &b[..3]), (&[2e6; 3][..], &[0.0; 3][..]));
}
