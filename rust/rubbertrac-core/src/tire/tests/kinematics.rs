//! Unit tests of `crate::tire::kinematics`.

use super::*;

#[test]
fn eq1_recovers_the_slip() {
    // S = v_s/v_x + (d/L)/(1 + d/L) (1 − v/v_x) with v = S v_x
    let slips = [0.05, 0.1, 0.5, 1.0];
    let out = slip_shares(&slips, &[20.0], &[0.05]).unwrap();
    for (i, &s) in slips.iter().enumerate() {
        let r = 0.05 / 1.05;
        let back = out.sliding_velocity[i] / 20.0 + r * (1.0 - out.slip_velocity[i] / 20.0);
        assert!((back - s).abs() < 1e-15);
        assert!((out.deformation_velocity[i] + out.sliding_velocity[i] - out.slip_velocity[i]).abs() < 1e-14);
    }
    let low = slip_shares(&[0.01], &[20.0], &[0.05]).unwrap();
    assert!(low.deformation_only[0]);
}

#[test]
fn slip_from_speeds_and_refusals() {
    assert_eq!(slip_from_speeds(&[20.0, 15.0], &[15.0]).unwrap(), vec![0.25, 0.0]);
    assert!(slip_from_speeds(&[20.0], &[25.0]).is_err());
    assert!(slip_from_speeds(&[0.0], &[0.0]).is_err());
    assert!(slip_from_speeds(&[20.0, 1.0, 2.0], &[1.0, 2.0]).is_err());
}
