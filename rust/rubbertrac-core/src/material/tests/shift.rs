//! Unit tests of `crate::material::shift` (kept apart from the numerics).

use super::*;

#[test]
fn wlf_matches_its_closed_form_and_vanishes_at_t_ref() {
    let s = Shift::wlf(8.86, 101.6, 20.0).unwrap();
    assert_eq!(s.log_at("T", 20.0).unwrap(), 0.0);
    let want = -8.86 * 30.0 / (101.6 + 30.0);
    assert!((s.log_at("T", 50.0).unwrap() - want).abs() < 1e-14);
}

#[test]
fn wlf_refuses_temperatures_at_and_below_its_singularity() {
    let s = Shift::wlf(17.44, 51.6, 0.0).unwrap();
    for t in [-51.6, -60.0] {
        let e = s.log_at("T", t).unwrap_err();
        assert!(e.to_string().contains("singularity"), "{e}");
    }
    assert!(s.log_at("T", -51.5).is_ok());
}

#[test]
fn arrhenius_matches_its_closed_form() {
    let s = Shift::arrhenius(100e3, 25.0).unwrap();
    let (t, r) = (80.0 + 273.15, 25.0 + 273.15);
    let want = 100e3 / (GAS_CONSTANT * std::f64::consts::LN_10) * (1.0 / t - 1.0 / r);
    assert!((s.log_at("T", 80.0).unwrap() - want).abs() < 1e-13);
    assert_eq!(s.log_at("T", 25.0).unwrap(), 0.0);
    assert!(s.log_at("T", -300.0).is_err());
}

#[test]
fn change_of_reference_subtracts_log_at_of_the_new_reference() {
    for s in [
        Shift::wlf(8.86, 101.6, 20.0).unwrap(),
        Shift::arrhenius(80e3, 20.0).unwrap(),
        Shift::table(&[60.0, 20.0, 0.0, -20.0], &[-3.0, 0.0, 2.0, 5.0]).unwrap(),
    ] {
        let r = s.with_reference(5.0).unwrap();
        let l0 = s.log_at("T", 5.0).unwrap();
        for t in [-10.0, 0.0, 5.0, 30.0, 55.0] {
            let d = r.log_at("T", t).unwrap() - (s.log_at("T", t).unwrap() - l0);
            assert!(d.abs() < 1e-12, "{s:?} at {t}: {d}");
        }
    }
}

#[test]
fn table_refuses_temperatures_outside_it_and_many_names_the_index() {
    let s = Shift::table(&[0.0, 20.0], &[1.0, 0.0]).unwrap();
    let e = s.log_at_many("T", &[5.0, 25.0]).unwrap_err();
    assert!(e.to_string().contains("outside the shift table") && e.to_string().contains("index 1"), "{e}");
    assert_eq!(s.log_at_many("T", &[0.0, 20.0]).unwrap(), vec![1.0, 0.0]);
}

#[test]
fn admits_agrees_with_check_everywhere() {
    let table = Shift::table(&[-30.0, 0.0, 40.0], &[4.0, 0.0, -3.0]).unwrap();
    let laws = [Shift::wlf(8.86, 101.6, 20.0).unwrap(), Shift::arrhenius(1e5, 20.0).unwrap(), table];
    let temps =
        [f64::NAN, f64::NEG_INFINITY, -300.0, -273.15, -81.6, -81.5, -30.0, 0.0, 40.0, 41.0, f64::INFINITY];
    for s in &laws {
        for &t in &temps {
            assert_eq!(s.admits(t), s.check("T", t).is_ok(), "{s:?} at {t}");
        }
    }
}
