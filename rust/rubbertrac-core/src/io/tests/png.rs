//! Unit tests of `crate::io::png`: images written by the `png` crate's encoder, decoded back.

use super::*;

/// Encodes `data` (packed rows as PNG stores them) with the `png` crate.
fn encode(
    width: u32,
    height: u32,
    colour: png::ColorType,
    depth: png::BitDepth,
    palette: Option<&[u8]>,
    trns: Option<&[u8]>,
    data: &[u8],
) -> Vec<u8> {
    let mut out = Vec::new();
    {
        let mut enc = png::Encoder::new(&mut out, width, height);
        enc.set_color(colour);
        enc.set_depth(depth);
        enc.set_filter(png::Filter::Paeth);
        if let Some(p) = palette {
            enc.set_palette(p.to_vec());
        }
        if let Some(t) = trns {
            enc.set_trns(t.to_vec());
        }
        let mut w = enc.write_header().unwrap();
        w.write_image_data(data).unwrap();
        w.finish().unwrap();
    }
    out
}

/// A chunk with its length and CRC.
fn chunk(kind: &[u8; 4], body: &[u8]) -> Vec<u8> {
    let mut c = (body.len() as u32).to_be_bytes().to_vec();
    c.extend_from_slice(kind);
    c.extend_from_slice(body);
    c.extend_from_slice(&crc32(&c[4..]).to_be_bytes());
    c
}

fn ihdr(width: u32, height: u32, depth: u8, colour: u8) -> Vec<u8> {
    let mut b = width.to_be_bytes().to_vec();
    b.extend_from_slice(&height.to_be_bytes());
    b.extend_from_slice(&[depth, colour, 0, 0, 0]);
    chunk(b"IHDR", &b)
}

fn reason(r: Result<DecodedImage>) -> String {
    match r {
        Err(Error::InvalidData { name: "png", reason }) => reason,
        other => panic!("expected a png error, got {other:?}"),
    }
}

#[test]
fn crc32_matches_the_check_value() {
    assert_eq!(crc32(b"123456789"), 0xCBF4_3926);
    assert_eq!(crc32(b""), 0);
}

#[test]
fn rgb_and_rgba_of_8_bits_are_returned_as_stored() {
    let rgb: Vec<u8> = (0..5 * 3 * 3).map(|i| (i * 37 % 256) as u8).collect();
    let png = encode(5, 3, png::ColorType::Rgb, png::BitDepth::Eight, None, None, &rgb);
    let img = decode_png(&png, MAX_PNG_PIXELS).unwrap();
    assert_eq!((img.width, img.height, img.channels), (5, 3, 3));
    assert_eq!(img.samples, rgb);
    let rgba: Vec<u8> = (0..4 * 2 * 4).map(|i| (i * 53 % 256) as u8).collect();
    let png = encode(4, 2, png::ColorType::Rgba, png::BitDepth::Eight, None, None, &rgba);
    let img = decode_png(&png, MAX_PNG_PIXELS).unwrap();
    assert_eq!(img.channels, 4);
    assert_eq!(img.samples, rgba);
}

#[test]
fn sixteen_bit_samples_keep_their_high_byte() {
    let values: [u16; 6] = [0, 255, 256, 0x1234, 0xABCD, 0xFFFF];
    let data: Vec<u8> = values.iter().flat_map(|v| v.to_be_bytes()).collect();
    let png = encode(3, 2, png::ColorType::Grayscale, png::BitDepth::Sixteen, None, None, &data);
    let img = decode_png(&png, MAX_PNG_PIXELS).unwrap();
    assert_eq!(img.channels, 1);
    assert_eq!(img.samples, vec![0, 0, 1, 0x12, 0xAB, 0xFF]);
    let png = encode(1, 2, png::ColorType::GrayscaleAlpha, png::BitDepth::Sixteen, None, None, &data[..8]);
    let img = decode_png(&png, MAX_PNG_PIXELS).unwrap();
    assert_eq!((img.channels, img.samples.clone()), (2, vec![0, 0, 1, 0x12]));
}

#[test]
fn grey_below_eight_bits_is_scaled_to_full_range() {
    // one row of 5 pixels at 1, 2 and 4 bits, packed most significant bit first
    let cases: [(png::BitDepth, Vec<u8>, Vec<u8>); 3] = [
        (png::BitDepth::One, vec![0b1011_0000], vec![255, 0, 255, 255, 0]),
        (png::BitDepth::Two, vec![0b0001_1011, 0b1100_0000], vec![0, 85, 170, 255, 255]),
        (png::BitDepth::Four, vec![0x0F, 0x81, 0x50], vec![0, 255, 136, 17, 85]),
    ];
    for (depth, data, want) in cases {
        let png = encode(5, 1, png::ColorType::Grayscale, depth, None, None, &data);
        let img = decode_png(&png, MAX_PNG_PIXELS).unwrap();
        assert_eq!(img.samples, want, "{depth:?}");
    }
}

#[test]
fn palette_images_become_rgb_or_rgba_with_trns() {
    let palette = [10, 20, 30, 40, 50, 60, 70, 80, 90];
    // 2-bit indices 0, 1, 2, 1 in one row
    let data = [0b0001_1001];
    let png = encode(4, 1, png::ColorType::Indexed, png::BitDepth::Two, Some(&palette), None, &data);
    let img = decode_png(&png, MAX_PNG_PIXELS).unwrap();
    assert_eq!(img.channels, 3);
    assert_eq!(img.samples, vec![10, 20, 30, 40, 50, 60, 70, 80, 90, 40, 50, 60]);
    // tRNS shorter than the palette: the entries beyond it are opaque
    let png =
        encode(4, 1, png::ColorType::Indexed, png::BitDepth::Two, Some(&palette), Some(&[0, 128]), &data);
    let img = decode_png(&png, MAX_PNG_PIXELS).unwrap();
    assert_eq!(img.channels, 4);
    assert_eq!(img.samples, vec![10, 20, 30, 0, 40, 50, 60, 128, 70, 80, 90, 255, 40, 50, 60, 128]);
}

#[test]
fn a_trns_key_colour_adds_an_alpha_channel() {
    let data = [1, 2, 3, 4, 5, 6, 1, 2, 3];
    let png = encode(3, 1, png::ColorType::Rgb, png::BitDepth::Eight, None, Some(&[0, 1, 0, 2, 0, 3]), &data);
    let img = decode_png(&png, MAX_PNG_PIXELS).unwrap();
    assert_eq!(img.channels, 4);
    assert_eq!(img.samples, vec![1, 2, 3, 0, 4, 5, 6, 255, 1, 2, 3, 0]);
    // grey at 4 bits: the key is the stored value (3), not the scaled one
    let png = encode(2, 1, png::ColorType::Grayscale, png::BitDepth::Four, None, Some(&[0, 3]), &[0x35]);
    let img = decode_png(&png, MAX_PNG_PIXELS).unwrap();
    assert_eq!(img.samples, vec![51, 0, 85, 255]);
}

#[test]
fn corrupt_files_are_refused_with_the_reason() {
    let good = encode(2, 3, png::ColorType::Grayscale, png::BitDepth::Eight, None, None, &[0; 6]);
    assert_eq!(reason(decode_png(b"GIF89a", 100)), "not a PNG image (bad signature)");
    assert_eq!(reason(decode_png(&good[..40], 100)), "truncated PNG (no IEND chunk)");
    assert_eq!(reason(decode_png(&good[..20], 100)), "truncated PNG (in a b'IHDR' chunk)");
    let mut bad = good.clone();
    let n = bad.len();
    bad[n - 16] ^= 0xFF; // a byte of the IDAT chunk's CRC
    assert_eq!(reason(decode_png(&bad, 100)), "corrupt PNG (CRC mismatch in a IDAT chunk)");

    let sig = SIGNATURE.to_vec();
    let end = chunk(b"IEND", b"");
    let cat = |parts: &[&[u8]]| parts.concat();
    let r = decode_png(&cat(&[&sig, &chunk(b"tEXt", b"a\0b"), &end]), 100);
    assert_eq!(reason(r), "corrupt PNG (first chunk is not IHDR)");
    let r = decode_png(&cat(&[&sig, &ihdr(0, 3, 8, 0), &end]), 100);
    assert_eq!(reason(r), "PNG of zero size");
    let r = decode_png(&cat(&[&sig, &ihdr(2, 3, 16, 3), &end]), 100);
    assert_eq!(reason(r), "invalid PNG colour type 3 with bit depth 16");
    let r = decode_png(&cat(&[&sig, &ihdr(2, 3, 8, 3), &end]), 100);
    assert_eq!(reason(r), "palette PNG without a PLTE chunk");
    let r = decode_png(&cat(&[&sig, &ihdr(2, 3, 8, 0), &chunk(b"QXYZ", b""), &end]), 100);
    assert_eq!(reason(r), "unsupported critical PNG chunk QXYZ");
    let r = decode_png(&cat(&[&sig, &ihdr(2, 3, 8, 3), &chunk(b"PLTE", &[1, 2]), &end]), 100);
    assert_eq!(reason(r), "corrupt PNG (PLTE length not a multiple of 3)");
    let r = decode_png(&cat(&[&sig, &ihdr(2, 3, 8, 0), &end]), 100);
    assert!(reason(r).starts_with("corrupt PNG image data ("));
}

#[test]
fn a_palette_index_beyond_plte_is_refused() {
    let png = encode(2, 1, png::ColorType::Indexed, png::BitDepth::Eight, Some(&[1, 2, 3]), None, &[0, 1]);
    assert_eq!(reason(decode_png(&png, 100)), "palette index beyond the PLTE chunk");
}

#[test]
fn oversized_images_are_refused_before_allocating() {
    // a header claiming (2³¹ − 1)² pixels and no data: refused by the count alone
    let huge = [SIGNATURE.to_vec(), ihdr(0x7FFF_FFFF, 0x7FFF_FFFF, 8, 6), chunk(b"IEND", b"")].concat();
    let r = reason(decode_png(&huge, MAX_PNG_PIXELS));
    assert!(r.contains("more than the 134217728 this reader accepts"), "{r}");
    let png = encode(4, 3, png::ColorType::Rgb, png::BitDepth::Eight, None, None, &[7; 36]);
    assert!(reason(decode_png(&png, 11)).contains("4×3 pixels"));
    assert_eq!(decode_png(&png, 12).unwrap().samples, vec![7; 36]);
}
