//! Unit tests of `crate::material::isotherms` (kept apart from the numerics).

use super::*;

fn options() -> IsothermOptions {
    IsothermOptions {
        vertical: Vertical::None,
        shift_on: Criterion::Both,
        temperature_tolerance: 1.0,
        min_overlap: 0.5,
        merge_decades: 0.1,
    }
}

/// Isotherms cut from a Prony series under a WLF shift: the shifts must come back.
#[test]
fn shifts_of_a_thermorheologically_simple_material_are_recovered() {
    let p = Prony::new(1e6, &[3e8, 1e8, 3e7, 1e7, 3e6], &[1e-6, 1e-4, 1e-2, 1e0, 1e2]).unwrap();
    let law = Shift::wlf(8.0, 120.0, 0.0).unwrap();
    let (mut w, mut a, mut b, mut t) = (vec![], vec![], vec![], vec![]);
    for k in 0..6 {
        let temp = -20.0 + 8.0 * k as f64;
        let la = law.log_at("T", temp).unwrap();
        for j in 0..13 {
            let omega = 10f64.powf(-1.0 + 0.25 * j as f64);
            let (gp, gpp) = p.eval(omega * 10f64.powf(la));
            w.push(omega);
            a.push(gp);
            b.push(gpp);
            t.push(temp);
        }
    }
    let r = shift_isotherms(&w, &a, &b, &t, 0.0, &options(), None).unwrap();
    assert_eq!(r.temperature.len(), 6);
    for (temp, la) in r.temperature.iter().zip(&r.log_at) {
        let want = law.log_at("T", *temp).unwrap();
        assert!((la - want).abs() < 0.02, "T = {temp}: {la} against {want}");
    }
    assert!(r.omega.windows(2).all(|p| p[1] > p[0]));
}

#[test]
fn a_single_isotherm_and_a_t_ref_outside_are_refused() {
    let w = [1.0, 2.0, 4.0, 1.0, 2.0, 4.0];
    let g = [1e6; 6];
    let one = [20.0; 6];
    let e = shift_isotherms(&w, &g, &g, &one, 20.0, &options(), None).unwrap_err();
    assert!(matches!(e, Error::InsufficientData { name: "temperature", .. }), "{e}");
    let two = [20.0, 20.0, 20.0, 30.0, 30.0, 30.0];
    let e = shift_isotherms(&w, &g, &g, &two, 40.0, &options(), None).unwrap_err();
    assert!(e.to_string().starts_with("t_ref"), "{e}");
}
