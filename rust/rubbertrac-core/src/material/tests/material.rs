//! Unit tests of `crate::material` (kept apart from the numerics).

use super::*;

fn prony_curve() -> MasterCurve {
    let p = Prony::new(1e6, &[1e8, 1e7], &[1e-6, 1e-3]).unwrap();
    MasterCurve::new(Source::Prony(p), 20.0, Some(Shift::wlf(8.86, 101.6, 20.0).unwrap())).unwrap()
}

#[test]
fn evaluation_is_the_curve_at_the_reduced_frequency() {
    let c = prony_curve();
    let la = Shift::wlf(8.86, 101.6, 20.0).unwrap().log_at("T", 0.0).unwrap();
    let at_ref =
        c.evaluate(&[10f64.powf(la) * 5.0], &[20.0], &[Quantity::Storage, Quantity::Loss], false).unwrap();
    let shifted = c.evaluate(&[5.0], &[0.0], &[Quantity::Storage, Quantity::Loss], false).unwrap();
    for q in 0..2 {
        let (a, b) = (at_ref.values[q][0], shifted.values[q][0]);
        assert!((a - b).abs() <= 1e-12 * a, "{a} {b}");
    }
}

#[test]
fn derived_quantities_follow_from_storage_and_loss() {
    let c = prony_curve();
    let w: Vec<f64> = (0..50).map(|i| 10f64.powf(-3.0 + 0.2 * i as f64)).collect();
    let q =
        [Quantity::Storage, Quantity::Loss, Quantity::Modulus, Quantity::TanDelta, Quantity::LossCompliance];
    let e = c.evaluate(&w, &[10.0], &q, true).unwrap();
    assert_eq!(e.extrapolated, vec![false; 50]);
    for i in 0..50 {
        let (gp, gpp) = (e.values[0][i], e.values[1][i]);
        let m2 = gp * gp + gpp * gpp;
        assert!((e.values[2][i] - m2.sqrt()).abs() <= 1e-14 * m2.sqrt());
        assert!((e.values[3][i] - gpp / gp).abs() <= 1e-14 * gpp / gp);
        assert!((e.values[4][i] - gpp / m2).abs() <= 1e-14 * gpp / m2);
    }
}

#[test]
fn bad_points_are_refused_before_any_work() {
    let c = prony_curve();
    let e = c.evaluate(&[1.0, -1.0], &[20.0], &[Quantity::Loss], false).unwrap_err();
    assert!(e.to_string().starts_with("omega: value -1 at index 1"), "{e}");
    let e = c.evaluate(&[1.0], &[20.0, f64::NAN], &[Quantity::Loss], false).unwrap_err();
    assert!(e.to_string().starts_with("T:"), "{e}");
    let e = c.evaluate(&[1.0], &[-90.0], &[Quantity::Loss], false).unwrap_err();
    assert!(e.to_string().contains("singularity"), "{e}");
    assert!(c.evaluate(&[1.0, 2.0], &[1.0, 2.0, 3.0], &[Quantity::Loss], false).is_err());
}

#[test]
fn a_table_refuses_or_flags_reduced_frequencies_outside_it() {
    let t = TableCurve::new(&[1.0, 10.0, 100.0], &[1e6, 2e6, 4e6], &[1e5, 2e5, 3e5], false).unwrap();
    let c = MasterCurve::new(Source::Table(t), 20.0, None).unwrap();
    let e = c.evaluate(&[0.5], &[20.0], &[Quantity::Storage], false).unwrap_err();
    assert!(e.to_string().contains("extrapolate"), "{e}");
    let e = c.evaluate(&[5.0], &[25.0], &[Quantity::Storage], false).unwrap_err();
    assert!(e.to_string().contains("no shift function"), "{e}");
    let t = TableCurve::new(&[1.0, 10.0, 100.0], &[1e6, 2e6, 4e6], &[1e5, 2e5, 3e5], true).unwrap();
    let c = MasterCurve::new(Source::Table(t), 20.0, None).unwrap();
    let e = c.evaluate(&[0.5, 10.0, 1e3], &[20.0], &[Quantity::Storage], true).unwrap();
    assert_eq!(e.extrapolated, vec![true, false, true]);
    assert_eq!(e.values[0][1], 2e6);
}

#[test]
fn a_shift_must_be_referred_to_the_curve_temperature() {
    let p = Prony::new(1e6, &[1e7], &[1e-3]).unwrap();
    let s = Shift::wlf(8.86, 101.6, 0.0).unwrap();
    assert!(MasterCurve::new(Source::Prony(p.clone()), 20.0, Some(s)).is_err());
    let table = Shift::table(&[0.0, 20.0, 40.0], &[2.0, 0.5, -1.0]).unwrap();
    assert!(MasterCurve::new(Source::Prony(p), 20.0, Some(table)).is_err());
}

#[test]
fn scale_multiplies_storage_and_loss_everywhere_and_is_checked() {
    let p = Prony::new(1e6, &[1e8, 5e7], &[1e-6, 1e-3]).unwrap();
    let m = MasterCurve::new(Source::Prony(p), 20.0, Some(Shift::wlf(8.86, 101.6, 20.0).unwrap())).unwrap();
    let s = m.with_scale(0.6, 1.3).unwrap();
    assert_eq!(s.scale(), (0.6, 1.3));
    let omega: Vec<f64> = (0..40).map(|i| 10f64.powf(-3.0 + 0.3 * i as f64)).collect();
    let q = [Quantity::Storage, Quantity::Loss];
    let a = m.evaluate(&omega, &[0.0], &q, false).unwrap();
    let b = s.evaluate(&omega, &[0.0], &q, false).unwrap();
    let la = s.log_shift("T", 0.0).unwrap();
    for (i, &w) in omega.iter().enumerate() {
        assert!((b.values[0][i] - 0.6 * a.values[0][i]).abs() <= 1e-15 * a.values[0][i]);
        assert!((b.values[1][i] - 1.3 * a.values[1][i]).abs() <= 1e-15 * a.values[1][i]);
        let (gp, gpp, _) = s.moduli_reduced(w, la);
        // the scalar path against the block kernel (pairs of terms share a division): ≤ 4 ulp
        assert!((gp - b.values[0][i]).abs() <= 1e-15 * gp && (gpp - b.values[1][i]).abs() <= 1e-15 * gpp);
    }
    assert!(m.with_scale(0.0, 1.0).is_err() && m.with_scale(1.0, f64::NAN).is_err());
}
