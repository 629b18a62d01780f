//! Unit tests of `crate::io::x3p` on archives written here with the `zip` crate (the reader
//! is tested on real files from Python, `tests/test_io.py`).

use std::io::Write;

use super::*;

fn archive(members: &[(&str, &[u8])]) -> Vec<u8> {
    let mut out = Cursor::new(Vec::new());
    {
        let mut w = zip::ZipWriter::new(&mut out);
        for (name, data) in members {
            let o =
                zip::write::SimpleFileOptions::default().compression_method(zip::CompressionMethod::Deflated);
            w.start_file(*name, o).unwrap();
            w.write_all(data).unwrap();
        }
        w.finish().unwrap();
    }
    out.into_inner()
}

fn main_xml(nx: usize, ny: usize, dtype: &str, md5: Option<String>, valid: bool) -> String {
    let sum = md5.map_or(String::new(), |m| format!("<MD5ChecksumPointData>{m}</MD5ChecksumPointData>"));
    let vpl = if valid { "<ValidPointsLink>bindata/valid.bin</ValidPointsLink>" } else { "" };
    format!(
        r#"<?xml version="1.0" encoding="UTF-8"?>
<p:ISO5436_2 xmlns:p="http://www.opengps.eu/2008/ISO5436_2"><Record1><Revision>ISO5436 - 2000</Revision>
<FeatureType>SUR</FeatureType><Axes><CX><AxisType>I</AxisType><DataType>D</DataType><Increment>2e-6</Increment>
</CX><CY><AxisType>I</AxisType><DataType>D</DataType><Increment>3e-6</Increment></CY><CZ><AxisType>A</AxisType>
<DataType>{dtype}</DataType><Increment>1e-7</Increment><Offset>0.5</Offset></CZ></Axes></Record1>
<Record2><Instrument><Manufacturer>Test</Manufacturer></Instrument></Record2>
<Record3><MatrixDimension><SizeX>{nx}</SizeX><SizeY>{ny}</SizeY><SizeZ>1</SizeZ></MatrixDimension>
<DataLink><PointDataLink>bindata/data.bin</PointDataLink>{sum}{vpl}</DataLink></Record3></p:ISO5436_2>"#
    )
}

fn opts() -> X3pOptions {
    X3pOptions { mask: Mask::Auto, mask_shown: "'auto'".into(), dropout_values: vec![] }
}

#[test]
fn integer_data_are_scaled_and_invalid_points_flagged() {
    let data: Vec<u8> = (0..6i16).flat_map(|v| (v * 10).to_le_bytes()).collect();
    let sum: String = Md5::digest(&data).iter().map(|b| format!("{b:02x}")).collect();
    let xml = main_xml(3, 2, "I", Some(sum), true);
    let valid = [0b0011_1011u8]; // point 2 invalid
    let file =
        archive(&[("main.xml", xml.as_bytes()), ("bindata/data.bin", &data), ("bindata/valid.bin", &valid)]);
    let g = read(&file, &opts()).unwrap();
    assert_eq!((g.rows, g.cols, g.dx, g.dy), (2, 3, 2e-6, Some(3e-6)));
    for (k, &z) in g.z.iter().enumerate() {
        if k == 2 {
            assert!(z.is_nan());
        } else {
            assert_eq!(z, (k as f64 * 10.0) * 1e-7 + 0.5);
        }
    }
    let Some(Meta::Map(sums)) = g.metadata.get("checksums") else { panic!() };
    assert_eq!(sums[0], ("bindata/data.bin".to_string(), Meta::Str("ok".into())));
    assert!(g.warnings.is_empty());
    let Some(Meta::Map(header)) = g.metadata.get("header") else { panic!() };
    assert_eq!(header[0], ("Instrument/Manufacturer".to_string(), Meta::Str("Test".into())));
}

#[test]
fn a_checksum_mismatch_is_a_warning_and_a_short_member_an_error() {
    let data: Vec<u8> = (0..6).flat_map(|v: i32| (f64::from(v)).to_le_bytes()).collect();
    let xml = main_xml(3, 2, "D", Some("0".repeat(32)), false);
    let g = read(&archive(&[("main.xml", xml.as_bytes()), ("bindata/data.bin", &data)]), &opts()).unwrap();
    assert!(g.warnings[0].starts_with("MD5 of bindata/data.bin is "), "{:?}", g.warnings);
    let xml = main_xml(4, 2, "D", None, false);
    let e =
        read(&archive(&[("main.xml", xml.as_bytes()), ("bindata/data.bin", &data)]), &opts()).unwrap_err();
    assert_eq!(e, fail("bindata/data.bin holds 48 bytes where main.xml's dimensions and data type need 64"));
}

#[test]
fn not_an_x3p_is_refused_with_the_reason() {
    assert!(matches!(read(b"PK\x03\x04junk", &opts()), Err(Error::InvalidData { .. })));
    let e = read(&archive(&[("a.txt", b"x")]), &opts()).unwrap_err();
    assert_eq!(e, fail("a zip archive without main.xml: not an x3p file"));
    let e = read(&archive(&[("main.xml", b"<a><b></a>")]), &opts()).unwrap_err();
    let Error::InvalidData { reason, .. } = e else { panic!() };
    assert!(reason.starts_with("main.xml is not valid XML"), "{reason}");
}
