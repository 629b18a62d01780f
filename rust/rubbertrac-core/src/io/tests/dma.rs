//! Unit tests of `crate::io::dma` (the behaviour of `load_dma` is tested from Python,
//! `tests/test_dma_io.py`; these pin the pieces).

use std::sync::LazyLock;

use super::*;

fn rows(text: &str) -> (Vec<Vec<String>>, bool) {
    read_rows(text.as_bytes(), None).unwrap()
}

#[test]
fn float_repr_is_python_repr() {
    for (v, want) in [
        (1.0, "1.0"),
        (-2.0, "-2.0"),
        (0.1, "0.1"),
        (1e-5, "1e-05"),
        (1e16, "1e+16"),
        (1234567890123456.0, "1234567890123456.0"),
        (1.5e300, "1.5e+300"),
        (f64::NAN, "nan"),
        (f64::NEG_INFINITY, "-inf"),
        (0.0001, "0.0001"),
    ] {
        assert_eq!(float_repr(v), want);
    }
}

#[test]
fn a_names_and_units_table_is_read_in_si() {
    let (r, dc) = rows("f;E';E'';T\nHz;MPa;MPa;K\n1,0;2,5;0,5;293,15\n10,0;3,5;1,25;303,15\n");
    assert!(dc);
    let t = table(&r, dc, &DmaSpec::default()).unwrap();
    assert_eq!(t.frequency, [1.0, 10.0]);
    assert_eq!(t.storage, [2.5e6, 3.5e6]);
    assert_eq!(t.modulus, ModulusKind::Tensile);
    let temp = t.temperature.unwrap();
    assert!((temp[0] - 20.0).abs() < 1e-12 && (temp[1] - 30.0).abs() < 1e-12);
    assert_eq!(t.columns.len(), 4);
}

#[test]
fn quoted_cells_follow_the_csv_rules() {
    let (r, _) = rows("\"f\",\"G'\",\"G, loss\"\nHz,Pa,Pa\n1,2,3\n");
    assert_eq!(r[0], ["f", "G'", "G, loss"]);
}

#[test]
fn refusals_name_the_column_and_row() {
    let (r, dc) = rows("f,E',E''\nHz,MPa,MPa\n1,2,3\n1,-2,3\n");
    let e = table(&r, dc, &DmaSpec::default()).unwrap_err();
    assert_eq!(e, Error::data("dma", "column \"E'\" (storage), data row 2: value -2.0 is not > 0"));
    let (r, dc) = rows("f,freq,E',E''\nHz,Hz,MPa,MPa\n1,1,2,3\n");
    let Error::InvalidData { reason, .. } = table(&r, dc, &DmaSpec::default()).unwrap_err() else { panic!() };
    assert!(reason.starts_with("columns ['f', 'freq'] could each be the frequency"), "{reason}");
    assert!(DmaSpec::new(vec![("speed".into(), ColumnRef::Index(0))], vec![], None).is_err());
    assert!(DmaSpec::new(vec![], vec![], Some("bulk")).is_err());
}

#[test]
fn angular_frequencies_become_hertz() {
    let (r, dc) = rows("omega G' G''\nrad/s kPa kPa\n6.283185307179586 1 2\n");
    let t = table(&r, dc, &DmaSpec::default()).unwrap();
    assert!((t.frequency[0] - 1.0).abs() < 1e-15);
    assert_eq!(t.modulus, ModulusKind::Shear);
}

#[test]
fn a_shiftlist_states_its_reference_as_the_isotherm_of_zero_shift() {
    let cells = |r: &[&str]| r.iter().map(|s| (*s).to_string()).collect::<Vec<_>>();
    let sheet = vec![
        cells(&["Ref. Temp.", "25.0 °C"]),
        cells(&["WLF", "C1: 8.86", "C2: 101.6"]),
        cells(&["50.1", "-1.5"]),
        cells(&["24.97", "0.0"]),
        cells(&["0.2", "2.5"]),
    ];
    let s = shiftlist(&sheet);
    assert_eq!(s.t_ref_nominal, Some(25.0));
    assert_eq!(s.t_ref, Some(24.97));
    assert_eq!(s.wlf_constants, Some((8.86, 101.6)));
    assert_eq!(s.shifts, [(0.2, 2.5), (24.97, 0.0), (50.1, -1.5)]);
}

#[test]
fn a_shift_table_converts_kelvin() {
    let t = shift_table(b"T,log_aT\nK,-\n313.15,-1\n293.15,0\n", None).unwrap();
    assert!((t[0].0 - 20.0).abs() < 1e-12 && t[0].1 == 0.0 && t[1].1 == -1.0);
}

#[test]
fn every_pattern_compiles() {
    LazyLock::force(&DECIMAL_COMMA);
    LazyLock::force(&REF_TEMPERATURE);
    LazyLock::force(&WLF_CONSTANT);
}
