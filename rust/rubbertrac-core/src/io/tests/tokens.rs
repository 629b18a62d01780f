//! Unit tests of `crate::io::tokens`: Python's rules, checked against what CPython gives for
//! the same input (the expected values are CPython 3.11's).

use std::sync::LazyLock;

use super::*;

#[test]
fn lines_end_where_python_splitlines_ends_them() {
    // "a\r\nb\rc\nd\x0be\x0cf\x1cg\u{85}h\u{2028}i\n".splitlines() in CPython
    let text = "a\r\nb\rc\nd\u{0b}e\u{0c}f\u{1c}g\u{85}h\u{2028}i\n";
    assert_eq!(split_lines(text), ["a", "b", "c", "d", "e", "f", "g", "h", "i"]);
    assert_eq!(split_lines("x\n\ny"), ["x", "", "y"]);
    assert_eq!(split_lines(""), Vec::<&str>::new());
    assert_eq!(split_lines("\n"), [""]);
}

#[test]
fn floats_read_as_python_float_reads_them() {
    for (tok, want) in [
        ("1", Some(1.0)),
        ("-1.5e-3", Some(-1.5e-3)),
        (".5", Some(0.5)),
        ("5.", Some(5.0)),
        ("+inf", Some(f64::INFINITY)),
        ("-Infinity", Some(f64::NEG_INFINITY)),
        ("1_000.2_5", Some(1000.25)),
        ("1e1_0", Some(1e10)),
        ("1__0", None),
        ("_1", None),
        ("1_", None),
        ("1._5", None),
        ("e5", None),
        ("1e", None),
        ("0x10", None),
        ("", None),
        ("1,5", None),
    ] {
        assert_eq!(parse_float(tok), want, "{tok:?}");
    }
    assert!(parse_float("NaN").is_some_and(f64::is_nan));
    assert!(parse_float("-nan").is_some_and(f64::is_nan));
    // correctly rounded, as CPython: the double nearest to 0.1 and to 2^-1074
    assert_eq!(parse_float("0.1"), Some(0.1));
    assert_eq!(parse_float("5e-324"), Some(f64::from_bits(1)));
}

#[test]
fn dropout_tokens_are_case_insensitive_and_caller_tokens_win_over_numbers() {
    let nan = NanSet::new(&["  -9999 ", "Ünknown"]);
    assert_eq!(nan.value("NaN", false).map(|v| v.1), Some(true));
    assert_eq!(nan.value("N/A", false).map(|v| v.1), Some(true));
    assert_eq!(nan.value("", false).map(|v| v.1), Some(true));
    assert_eq!(nan.value("-9999", false).map(|v| v.1), Some(true));
    assert_eq!(nan.value("ünknown", false).map(|v| v.1), Some(true));
    assert_eq!(nan.value("-9998", false), Some((-9998.0, false)));
    assert_eq!(nan.value("1,25", true), Some((1.25, false)));
    assert_eq!(nan.value("1,25", false), None);
    assert_eq!(nan.classify("abc", false), Kind::Other);
    assert_eq!(nan.classify("***", false), Kind::Dropout);
    let plain = NanSet::new::<&str>(&[]);
    assert_eq!(plain.value("-9999", false), Some((-9999.0, false)));
    assert_eq!(to_floats(&["1", "x", "2"], &plain, false), Err(BadToken(1)));
    let (v, d) = to_floats(&["1", "nan", "-"], &plain, false).unwrap();
    assert_eq!(v[0], 1.0);
    assert!(v[1].is_nan() && v[2].is_nan());
    assert_eq!(d, [false, true, true]);
}

#[test]
fn blanks_are_python_blanks() {
    assert_eq!(strip("\u{1f} a\u{a0}\u{3000}"), "a");
    assert_eq!(split_blank(" a\u{1c}b\tc  ").collect::<Vec<_>>(), ["a", "b", "c"]);
}

#[test]
fn repr_quotes_as_python() {
    assert_eq!(repr("abc"), "'abc'");
    assert_eq!(repr("E'"), "\"E'\"");
    assert_eq!(repr("a'\""), "'a\\'\"'");
    assert_eq!(repr("a\tb\\"), "'a\\tb\\\\'");
    assert_eq!(repr("\u{0}µ\u{a0}"), "'\\x00µ\\xa0'");
    assert_eq!(head("µµµ", 2), "µµ");
    assert_eq!(head("ab", 5), "ab");
}

#[test]
fn bytes_decode_as_utf8_else_latin1() {
    assert_eq!(decode(b"\xef\xbb\xbfz (\xc2\xb5m)"), "z (µm)");
    assert_eq!(decode(b"z (\xb5m)"), "z (µm)");
}

#[test]
fn decimal_digits_of_any_script_are_read_as_python_reads_them() {
    // float("١.٥"), float("３"), float("𝟗") in CPython: 1.5, 3.0, 9.0
    assert_eq!(parse_float("\u{661}.\u{665}"), Some(1.5));
    assert_eq!(parse_float("\u{ff13}"), Some(3.0));
    assert_eq!(parse_float("\u{1d7d7}"), Some(9.0)); // MATHEMATICAL BOLD DIGIT NINE, 2nd run of 5
    assert_eq!(parse_float("\u{b2}"), None); // ² is a number but not a decimal digit
    assert_eq!(parse_float("1\u{a0}"), None);
}

#[test]
fn repr_escapes_what_python_does_not_print() {
    assert_eq!(repr("\u{feff}3"), "'\\ufeff3'");
    assert_eq!(repr("a\u{2060}\u{e000}"), "'a\\u2060\\ue000'");
    assert_eq!(repr("\u{10ffff}"), "'\\U0010ffff'");
    assert_eq!(repr("x²½µ"), "'x²½µ'");
}

#[test]
fn every_pattern_compiles() {
    LazyLock::force(&DECIMAL_DIGIT);
    LazyLock::force(&NOT_PRINTABLE);
}
