//! Unit tests of `crate::io::text` (the behaviour of `load_scan` on text is tested from
//! Python, `tests/test_io.py`; these pin the pieces).

use std::sync::LazyLock;

use super::*;

fn opts() -> TextOptions {
    TextOptions::default()
}

#[test]
fn a_captif_like_file_reads_its_columns_units_and_spacing() {
    let mut text = String::from("Site: test\n*** Data ***\nData Point No:\tDistance (mm)\tDepth (mm)\n");
    for i in 0..50 {
        let z = if i == 7 { "NaN".to_string() } else { format!("{:.3}", (i as f64 * 0.3).sin()) };
        text.push_str(&format!("{}\t{:.3}\t{z}\n", i + 1, 10.0 + i as f64 * 0.0375));
    }
    let p = read(text.as_bytes(), &opts()).unwrap();
    assert_eq!(p.delimiter.as_deref(), Some("\t"));
    assert_eq!(p.dialect, Some("captif"));
    assert_eq!(p.z_column.as_deref(), Some("Depth (mm)"));
    assert_eq!(p.x_column.as_deref(), Some("Distance (mm)"));
    assert_eq!(p.z_unit, "mm");
    assert_eq!(p.nan_tokens_found, [("NaN".to_string(), 1)]);
    assert_eq!(p.header, [("Site".to_string(), "test".to_string())]);
    assert_eq!(p.n_rows, 50);
    assert!(p.z[7].is_nan());
    assert_eq!(p.z[1], 0.296 / 1000.0); // "0.296" mm, divided as to_metres does
    let Spacing::XColumn(fit) = p.spacing else { panic!("{:?}", p.spacing) };
    // x printed to 0.001 mm: the fitted step scatters by ~7.5e-5 of a step (σ of the rounding
    // over 50 points); 5e-4 is 6σ
    assert!((fit.dx - 0.0375e-3).abs() < 5e-4 * 0.0375e-3, "{}", fit.dx);
    assert!((fit.x0 - 10e-3).abs() < 0.5e-6, "{}", fit.x0); // within half the print resolution
}

#[test]
fn a_bad_field_is_named_with_its_line_and_column() {
    let e = read(b"z (mm)\n1\n2\nx\n", &TextOptions { dx_given: true, ..opts() }).unwrap_err();
    assert_eq!(
        e,
        Error::data("text", "line 4: 'x' in column 'z (mm)' is neither a number nor a dropout token")
    );
    let e = read(b"1 2\n3 4\n5\n", &opts()).unwrap_err();
    assert_eq!(e, Error::data("text", "line 3: 1 field(s) where the data rows have 2: '5'"));
}

#[test]
fn decimal_commas_and_semicolons_are_detected() {
    let p = read(b"x;z\n0,0;1,5\n0,5;2,5\n1,0;3,5\n", &opts()).unwrap();
    assert_eq!(p.delimiter.as_deref(), Some(";"));
    assert!(p.decimal_comma);
    assert_eq!(p.z, [1.5, 2.5, 3.5]);
}

#[test]
fn a_header_spacing_is_read_with_its_unit() {
    let p = read(b"sample_spacing_mm: 0.5\nheight\n1\n2\n3\n", &opts()).unwrap();
    let Spacing::Header(h) = p.spacing else { panic!() };
    assert_eq!((h.dx, h.key.as_str(), h.unit.as_str()), (0.5e-3, "sample_spacing_mm", "mm"));
}

#[test]
fn a_decreasing_x_is_reversed() {
    let p = read(b"x z\n2.0 1\n1.5 2\n1.0 3\n", &opts()).unwrap();
    let Spacing::XColumn(fit) = p.spacing else { panic!() };
    assert!(fit.reversed && (fit.dx - 0.5).abs() < 1e-12 && (fit.x0 - 1.0).abs() < 1e-12);
    assert_eq!(p.z, [3.0, 2.0, 1.0]);
}

#[test]
fn g_format_is_python_g() {
    for (v, p, want) in [
        (0.0375, 6, "0.0375"),
        (1.0, 6, "1"),
        (1e-5, 6, "1e-05"),
        (123456789.0, 6, "1.23457e+08"),
        (0.000123456, 3, "0.000123"),
        (999999.5, 6, "1e+06"),
        (-2.5, 3, "-2.5"),
        (0.0, 6, "0"),
    ] {
        assert_eq!(format_g(v, p), want, "{v} .{p}g");
    }
}

#[test]
fn resolution_is_one_unit_of_the_last_digit() {
    assert_eq!(resolution("0.037"), 10f64.powf(-3.0));
    assert_eq!(resolution("12"), 1.0);
    assert_eq!(resolution("1.5E-3"), 10f64.powf(-4.0));
    assert_eq!(resolution("2,25"), 10f64.powf(-2.0));
}

#[test]
fn a_jittered_x_column_is_refused_with_the_worst_line() {
    let x = [0.0, 1.0, 2.3, 3.0];
    let e = uniform_x(&x, &[0.1; 4], &[5, 6, 7, 8], "mm", 1.0).unwrap_err();
    let Error::InvalidData { reason, .. } = e else { panic!() };
    assert!(reason.starts_with("x column not uniform: step varies from 0.7 to 1.3 mm"), "{reason}");
    assert!(reason.contains("line 7"), "{reason}");
}

#[test]
fn names_are_words_as_python_regexes_have_them() {
    // Python's \w holds ² (a number): "x²" is not the x column, so z, x² read as z = column 0
    assert_eq!(role("x\u{b2}"), None);
    assert_eq!(role("Distance (mm)"), Some(Role::X));
    assert_eq!(role("Data Point No"), Some(Role::Index));
    assert_eq!(role("point #"), None); // "#" then the end: no word boundary in Python
    assert_eq!(role("point #1"), Some(Role::Index));
    assert!(!DATA_MARKER.is_match("*****DATA*****\u{bd}"));
    assert!(DATA_MARKER.is_match("*****DATA*****"));
}

#[test]
fn a_long_uniform_column_fits_its_step_to_the_last_bits() {
    // 6·10⁵ points printed to 4 decimals of a 0.0375 mm step: every printed value is exact
    // to 1e-4 mm, so the least-squares step is 0.0375 mm to within rounding of the sums
    let n = 600_000;
    let x: Vec<f64> =
        (0..n).map(|i| format!("{:.4}", i as f64 * 0.0375).parse::<f64>().unwrap() / 1000.0).collect();
    let q = vec![1e-7; n];
    let lines: Vec<usize> = (1..=n).collect();
    let fit = uniform_x(&x, &q, &lines, "mm", 1e-3).unwrap();
    assert!((fit.dx / 3.75e-5 - 1.0).abs() < 1e-13, "{}", fit.dx);
}

#[test]
fn every_pattern_compiles() {
    LazyLock::force(&DATA_MARKER);
    LazyLock::force(&ROLE_INDEX);
    LazyLock::force(&ROLE_X);
    LazyLock::force(&ROLE_Z);
    LazyLock::force(&SPACING_KEY);
    LazyLock::force(&NUMBER_WITH_UNIT);
    LazyLock::force(&HAS_LETTER);
    LazyLock::force(&WIDE_GAP);
    LazyLock::force(&KEY_VALUE);
    LazyLock::force(&ROLE_PUNCTUATION);
}
