//! Unit tests of `crate::material::units`.

use super::*;

#[test]
fn hertz_and_tensile_moduli_become_angular_frequency_and_shear() {
    let (w, g1, g2) =
        to_shear_angular(&[1.0, 10.0], &[3e6, 6e6], &[3e5, 9e5], FrequencyUnit::Hertz, ModulusKind::Tensile);
    assert_eq!(w, [2.0 * PI, 20.0 * PI]);
    assert_eq!((g1, g2), (vec![1e6, 2e6], vec![1e5, 3e5]));
    let (w, g1, _) =
        to_shear_angular(&[5.0], &[2.0], &[1.0], FrequencyUnit::RadPerSecond, ModulusKind::Shear);
    assert_eq!((w, g1), (vec![5.0], vec![2.0]));
}

#[test]
fn runs_of_equal_frequencies_merge_to_geometric_means() {
    let f = [1.0, 2.0, 2.0 * (1.0 + 1e-10), 3.0];
    let (m, s, l) = merge_duplicate_frequencies(&f, &[1.0, 4.0, 9.0, 5.0], &[1.0, 2.0, -1.0, 3.0]);
    assert_eq!(m, [1.0, 2.0, 3.0]);
    assert!((s[1] - 6.0).abs() < 1e-14 && s[0] == 1.0 && s[2] == 5.0);
    assert_eq!(l[1], -1.0); // a run holding a modulus <= 0 is left for the table to refuse
}
