//! Unit tests of `crate::surface::descriptors`.

use super::*;

#[test]
fn eq8_and_eq9_meet_their_plateaus_and_limits() {
    let (d, xp, xl) = (2.3, 1e-3, 4e-3);
    assert_eq!(eq8_hdc(d, xp, xl, xl), xp * xp);
    assert_eq!(eq8_hdc(d, xp, xl, 10.0 * xl), xp * xp);
    assert!((eq8_hdc(d, xp, xl, xl / 10.0) / (xp * xp * 0.1f64.powf(6.0 - 2.0 * d)) - 1.0).abs() < 1e-15);
    let k = topothesy(d, xp, xl);
    assert_eq!(eq9_psd(d, xp, xl, 0.0), k);
    assert!((eq9_psd(d, xp, xl, 10.0 / xl) / (k * 10f64.powf(2.0 * d - 7.0)) - 1.0).abs() < 1e-15);
    // the Eq. 9-implied C_z tends to its plateau 2σ² with σ of the Eq. 9 model
    let far = hdc(d, xp, xl, HdcModel::Eq9, &[1e6 * xl]).unwrap()[0];
    assert!((far / (2.0 * sigma(d, xp, HdcModel::Eq9).powi(2)) - 1.0).abs() < 1e-3, "{far}");
    assert!((sigma(d, xp, HdcModel::Eq8) * std::f64::consts::SQRT_2 / xp - 1.0).abs() < 1e-15);
    assert!(hdc(3.0, xp, xl, HdcModel::Eq8, &[1e-3]).is_err());
    assert!(check(d, 1e200, 1e200).is_err() && psd(d, 1e300, xl, &[1.0]).is_err());
    assert!(eq8_hdc(d, xp, xl, f64::NAN).is_nan() && eq9_psd(d, xp, xl, f64::NAN).is_nan());
}
