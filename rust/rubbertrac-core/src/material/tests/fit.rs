//! Unit tests of `crate::material::fit` (kept apart from the numerics).

use super::*;

#[test]
fn nnls_solves_an_unconstrained_problem_exactly_and_clips_a_negative_one() {
    // Full-rank square system with a positive solution: NNLS is plain least squares.
    let a = DMatrix::from_row_slice(3, 3, &[2.0, 1.0, 0.0, 1.0, 3.0, 1.0, 0.0, 1.0, 4.0]);
    let x = DVector::from_vec(vec![1.0, 2.0, 0.5]);
    let s = nnls(&a, &(&a * &x)).unwrap();
    for (got, want) in s.x.iter().zip(x.iter()) {
        assert!((got - want).abs() < 1e-12, "{got} {want}");
    }
    assert!(s.residual_norm < 1e-12);
    // b = −column 0: the best x ≥ 0 is 0 in that direction; KKT: w = Aᵀ(b − Ax) ≤ 0 where x = 0.
    let b = DVector::from_vec(vec![-2.0, -1.0, 0.0]);
    let s = nnls(&a, &b).unwrap();
    let xs = DVector::from_vec(s.x.clone());
    let w = a.tr_mul(&(&b - &a * &xs));
    for j in 0..3 {
        assert!(s.x[j] >= 0.0);
        if s.x[j] == 0.0 {
            assert!(w[j] <= 1e-12, "{w}");
        } else {
            assert!(w[j].abs() <= 1e-12, "{w}");
        }
    }
}

#[test]
fn nnls_refuses_bad_shapes_and_values() {
    let a = DMatrix::from_row_slice(2, 2, &[1.0, 0.0, 0.0, 1.0]);
    assert!(nnls(&a, &DVector::from_vec(vec![1.0])).unwrap_err().to_string().starts_with("b"));
    let bad = DMatrix::from_row_slice(2, 2, &[1.0, f64::NAN, 0.0, 1.0]);
    assert!(nnls(&bad, &DVector::from_vec(vec![1.0, 1.0])).unwrap_err().to_string().starts_with("A"));
}

#[test]
fn prony_fit_recovers_terms_on_its_grid() {
    // τ on the grid of 1 per decade over ω = 1e-3 … 1e3: 1e-3 … 1e3 s.
    let omega: Vec<f64> = (0..61).map(|k| 10f64.powf(-3.0 + 0.1 * k as f64)).collect();
    let p = Prony::new(1e6, &[1e8, 3e7, 1e7], &[1e-2, 1e0, 1e2]).unwrap();
    let (gp, gpp): (Vec<f64>, Vec<f64>) = omega.iter().map(|&w| p.eval(w)).unzip();
    let f = fit_prony(&omega, &gp, &gpp, 1.0, 1.0).unwrap();
    assert!(f.rms_storage < 1e-9 && f.rms_loss < 1e-9, "{f:?}");
    assert!((f.prony.g_inf() - 1e6).abs() < 1e-3, "{}", f.prony.g_inf());
    assert_eq!(f.prony.g().len(), 3, "{:?}", f.prony.g());
}

#[test]
fn wlf_fit_recovers_its_constants() {
    let law = Shift::wlf(8.86, 101.6, 20.0).unwrap();
    let t: Vec<f64> = (0..12).map(|k| -20.0 + 10.0 * k as f64).collect();
    let y: Vec<f64> = t.iter().map(|&v| law.log_at("T", v).unwrap()).collect();
    let f = fit_wlf(&t, &y, 20.0).unwrap();
    let Shift::Wlf { c1, c2, .. } = f.shift else { panic!("{:?}", f.shift) };
    assert!((c1 - 8.86).abs() < 1e-6 && (c2 - 101.6).abs() < 1e-4, "{c1} {c2}");
    assert!(f.rms < 1e-9);
}

#[test]
fn arrhenius_fit_recovers_its_energy_and_refuses_rising_shifts() {
    let law = Shift::arrhenius(1.2e5, 0.0).unwrap();
    let t = [-40.0, -20.0, 0.0, 20.0, 40.0];
    let y: Vec<f64> = t.iter().map(|&v| law.log_at("T", v).unwrap()).collect();
    let f = fit_arrhenius(&t, &y, 0.0).unwrap();
    let Shift::Arrhenius { activation_energy, .. } = f.shift else { panic!() };
    assert!((activation_energy / 1.2e5 - 1.0).abs() < 1e-12);
    let neg: Vec<f64> = y.iter().map(|v| -v).collect();
    assert!(matches!(fit_arrhenius(&t, &neg, 0.0), Err(Error::NoConvergence { .. })));
}
