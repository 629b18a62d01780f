//! Decoding of the images that come with road scans: the PNG mask of an x3p file (x3ptools
//! writes its annotations, ISO 25178-72 writers their invalid points, as `bindata/mask.png`).
//!
//! [`decode_png`] walks the chunks itself — signature, framing, CRC-32 of every chunk, the
//! header fields — so that a corrupt file is refused with a reason a user can act on, and the
//! pixel count is bounded before anything is allocated; the `png` crate (image-rs) then inflates,
//! unfilters and de-interlaces the image data, untransformed, and the samples are expanded here
//! to 8-bit channels (PNG specification, ISO/IEC 15948).

use std::io::Cursor;

use crate::error::{Error, Result};

/// Largest number of pixels [`decode_png`] is asked to decode by the Python layer: 2²⁷
/// (a 11 585² image), 512 MiB of 8-bit RGBA; an x3p grid of as many points is 1 GiB of
/// doubles, beyond any mask a profilometer writes.
pub const MAX_PNG_PIXELS: usize = 1 << 27;

/// A decoded image: `samples` holds `height × width × channels` bytes, row-major, channels
/// fastest.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct DecodedImage {
    /// Pixels per row.
    pub width: usize,
    /// Rows.
    pub height: usize,
    /// 1 grey, 2 grey + alpha, 3 RGB, 4 RGBA.
    pub channels: usize,
    /// The 8-bit samples.
    pub samples: Vec<u8>,
}

const SIGNATURE: &[u8; 8] = b"\x89PNG\r\n\x1a\n";

/// The fields of IHDR.
#[derive(Debug, Clone, Copy)]
struct Header {
    width: u32,
    height: u32,
    depth: u8,
    colour: u8,
    compression: u8,
    filter: u8,
    interlace: u8,
}

/// What the chunk walk keeps: the header and the last PLTE and tRNS chunks.
struct Chunks<'a> {
    header: Header,
    palette: Option<&'a [u8]>,
    transparency: Option<&'a [u8]>,
}

fn corrupt(reason: impl Into<String>) -> Error {
    Error::data("png", reason)
}

/// Decodes a PNG image to 8-bit samples, refusing images of more than `max_pixels` pixels
/// before allocating them.
///
/// Every standard image is read: colour types 0 (grey), 2 (RGB), 3 (palette), 4 (grey + alpha)
/// and 6 (RGBA), bit depths 1, 2, 4, 8 and 16, Adam7 interlacing. Channels returned: 1 grey,
/// 2 grey + alpha, 3 RGB, 4 RGBA; a palette image becomes RGB, or RGBA with a tRNS chunk
/// (entries beyond it opaque); a tRNS key colour of a grey or RGB image adds an alpha channel
/// (0 at the key, 255 elsewhere). 16-bit samples keep their high byte; grey below 8 bits is
/// scaled to 0–255 (×255, ×85, ×17), as viewers show it. Ancillary chunks are skipped.
///
/// # Errors
/// [`Error::InvalidData`] (name `"png"`) with the reason: a bad signature, a truncated file or
/// chunk, a CRC mismatch, a first chunk that is not IHDR, an IHDR or PLTE of the wrong length,
/// an unknown critical chunk, a zero size, an invalid colour type and bit depth, an unknown
/// compression, filter or interlace method, a palette image without PLTE, more than
/// `max_pixels` pixels, corrupt image data, or a palette index beyond the PLTE chunk.
pub fn decode_png(bytes: &[u8], max_pixels: usize) -> Result<DecodedImage> {
    let chunks = walk_chunks(bytes)?;
    let h = chunks.header;
    check_header(&h, chunks.palette.is_some())?;
    let (width, height) = (h.width as usize, h.height as usize);
    if width.checked_mul(height).is_none_or(|n| n > max_pixels) {
        return Err(corrupt(format!(
            "PNG of {width}×{height} pixels, more than the {max_pixels} this reader accepts"
        )));
    }
    let raw = inflate(bytes, width, height, max_pixels)?;
    expand(&raw, &chunks)
}

/// Python's `repr` of a short byte string (`b'IDAT'`, `b'\x00\x01ab'`), for chunk types in
/// messages.
fn bytes_repr(b: &[u8]) -> String {
    let quote = if b.contains(&b'\'') && !b.contains(&b'"') { '"' } else { '\'' };
    let mut s = format!("b{quote}");
    for &c in b {
        match c {
            b'\t' => s.push_str("\\t"),
            b'\n' => s.push_str("\\n"),
            b'\r' => s.push_str("\\r"),
            b'\\' => s.push_str("\\\\"),
            _ if c as char == quote => {
                s.push('\\');
                s.push(quote);
            }
            0x20..=0x7e => s.push(c as char),
            _ => s.push_str(&format!("\\x{c:02x}")),
        }
    }
    s.push(quote);
    s
}

/// A chunk type as Latin-1 text.
fn latin1(b: &[u8]) -> String {
    b.iter().map(|&c| c as char).collect()
}

fn be_u32(b: &[u8]) -> u32 {
    b.iter().take(4).fold(0, |acc, &c| (acc << 8) | u32::from(c))
}

/// Walks the chunks from the signature to IEND, checking framing and CRCs.
fn walk_chunks(data: &[u8]) -> Result<Chunks<'_>> {
    if !data.starts_with(SIGNATURE) {
        return Err(corrupt("not a PNG image (bad signature)"));
    }
    let mut pos = SIGNATURE.len();
    let mut header: Option<Header> = None;
    let mut palette = None;
    let mut transparency = None;
    loop {
        let Some(head) = data.get(pos..pos.saturating_add(8)) else {
            return Err(corrupt("truncated PNG (no IEND chunk)"));
        };
        let length = be_u32(&head[..4]) as usize;
        let kind = &head[4..8];
        let start = pos + 8;
        let end = start.saturating_add(length);
        let (Some(body), Some(crc)) = (data.get(start..end), data.get(end..end.saturating_add(4))) else {
            return Err(corrupt(format!("truncated PNG (in a {} chunk)", bytes_repr(kind))));
        };
        if crc32(&data[pos + 4..end]) != be_u32(crc) {
            return Err(corrupt(format!("corrupt PNG (CRC mismatch in a {} chunk)", latin1(kind))));
        }
        pos = end + 4;
        if header.is_none() && kind != b"IHDR" {
            return Err(corrupt("corrupt PNG (first chunk is not IHDR)"));
        }
        match kind {
            b"IHDR" => {
                if length != 13 {
                    return Err(corrupt("corrupt PNG (IHDR of wrong length)"));
                }
                header = Some(Header {
                    width: be_u32(&body[0..4]),
                    height: be_u32(&body[4..8]),
                    depth: body[8],
                    colour: body[9],
                    compression: body[10],
                    filter: body[11],
                    interlace: body[12],
                });
            }
            b"PLTE" => {
                if length % 3 != 0 || length == 0 {
                    return Err(corrupt("corrupt PNG (PLTE length not a multiple of 3)"));
                }
                palette = Some(body);
            }
            b"tRNS" => transparency = Some(body),
            b"IDAT" => {}
            b"IEND" => break,
            _ if kind[0] & 0x20 == 0 => {
                return Err(corrupt(format!("unsupported critical PNG chunk {}", latin1(kind))));
            }
            _ => {}
        }
    }
    let header = header.ok_or_else(|| corrupt("corrupt PNG (first chunk is not IHDR)"))?;
    Ok(Chunks { header, palette, transparency })
}

/// Samples per pixel of a colour type, if it is one.
fn samples_per_pixel(colour: u8) -> Option<usize> {
    match colour {
        0 | 3 => Some(1),
        2 => Some(3),
        4 => Some(2),
        6 => Some(4),
        _ => None,
    }
}

fn check_header(h: &Header, has_palette: bool) -> Result<()> {
    if h.width == 0 || h.height == 0 {
        return Err(corrupt("PNG of zero size"));
    }
    let depths: &[u8] = match h.colour {
        0 => &[1, 2, 4, 8, 16],
        3 => &[1, 2, 4, 8],
        2 | 4 | 6 => &[8, 16],
        _ => &[],
    };
    if !depths.contains(&h.depth) {
        return Err(corrupt(format!("invalid PNG colour type {} with bit depth {}", h.colour, h.depth)));
    }
    if h.compression != 0 || h.filter != 0 || h.interlace > 1 {
        return Err(corrupt("unsupported PNG compression, filter or interlace method"));
    }
    if h.colour == 3 && !has_palette {
        return Err(corrupt("palette PNG without a PLTE chunk"));
    }
    Ok(())
}

/// The image data, inflated, unfiltered and de-interlaced by the `png` crate but otherwise as
/// stored: rows of packed samples (16-bit big-endian, palette indices), each row whole bytes.
fn inflate(bytes: &[u8], width: usize, height: usize, max_pixels: usize) -> Result<Vec<u8>> {
    let data_error = |e: png::DecodingError| match e {
        png::DecodingError::IoError(ref io) if io.kind() == std::io::ErrorKind::UnexpectedEof => {
            corrupt("truncated PNG image data")
        }
        png::DecodingError::Format(ref f) if f.to_string().contains("not have enough data") => {
            corrupt("truncated PNG image data")
        }
        e => corrupt(format!("corrupt PNG image data ({e})")),
    };
    let mut options = png::DecodeOptions::default();
    options.set_ignore_adler32(false);
    options.set_ignore_text_chunk(true);
    options.set_ignore_iccp_chunk(true);
    let mut decoder = png::Decoder::new_with_options(Cursor::new(bytes), options);
    decoder.set_transformations(png::Transformations::IDENTITY);
    // the crate's own buffers (a few rows) stay far below a frame; the frame is checked above
    decoder.set_limits(png::Limits { bytes: max_pixels.saturating_mul(8).max(1 << 26) });
    let mut reader = decoder.read_info().map_err(data_error)?;
    let size = reader
        .output_buffer_size()
        .ok_or_else(|| corrupt(format!("PNG of {width}×{height} pixels, too large to address")))?;
    let mut buf = vec![0u8; size];
    reader.next_frame(&mut buf).map_err(data_error)?;
    Ok(buf)
}

/// Reads the samples of row `row` (packed at `depth` bits, most significant bit first) into
/// `out` as integers.
fn unpack_row(row: &[u8], depth: u8, out: &mut [u16]) {
    match depth {
        8 => out.iter_mut().zip(row).for_each(|(o, &b)| *o = u16::from(b)),
        16 => {
            out.iter_mut().zip(row.chunks_exact(2)).for_each(|(o, p)| *o = u16::from_be_bytes([p[0], p[1]]))
        }
        _ => {
            let per_byte = 8 / depth as usize;
            let mask = (1u16 << depth) - 1;
            for (i, o) in out.iter_mut().enumerate() {
                let shift = 8 - depth as usize * (i % per_byte + 1);
                *o = (u16::from(row[i / per_byte]) >> shift) & mask;
            }
        }
    }
}

/// Stored samples → 8-bit channels: palette and tRNS applied, 16 bits to the high byte, grey
/// below 8 bits scaled to 0–255.
fn expand(raw: &[u8], chunks: &Chunks<'_>) -> Result<DecodedImage> {
    let h = chunks.header;
    let (width, height) = (h.width as usize, h.height as usize);
    let spp = samples_per_pixel(h.colour).unwrap_or(1);
    let stride = (width * spp * h.depth as usize).div_ceil(8);
    if raw.len() < stride * height {
        return Err(corrupt("truncated PNG image data"));
    }
    let palette: &[u8] = if h.colour == 3 { chunks.palette.unwrap_or_default() } else { &[] };
    let n_palette = palette.len() / 3;
    let key = key_colour(&h, spp, chunks.transparency)?;
    let channels = match h.colour {
        3 => 3 + usize::from(chunks.transparency.is_some()),
        _ => spp + usize::from(key.is_some()),
    };
    let alpha_of = |i: usize| chunks.transparency.and_then(|t| t.get(i).copied()).unwrap_or(255);
    let scale: u16 = match h.depth {
        d if d < 8 => 255 / ((1 << d) - 1),
        _ => 1,
    };
    let mut samples = Vec::with_capacity(width * height * channels);
    let mut values = vec![0u16; width * spp];
    for row in raw.chunks_exact(stride).take(height) {
        unpack_row(row, h.depth, &mut values);
        for px in values.chunks_exact(spp) {
            if h.colour == 3 {
                let i = px[0] as usize;
                if i >= n_palette {
                    return Err(corrupt("palette index beyond the PLTE chunk"));
                }
                samples.extend_from_slice(&palette[3 * i..3 * i + 3]);
                if channels == 4 {
                    samples.push(alpha_of(i));
                }
                continue;
            }
            for &v in px {
                samples.push(if h.depth == 16 { (v >> 8) as u8 } else { (v * scale) as u8 });
            }
            if let Some(k) = &key {
                samples.push(if px == k.as_slice() { 0 } else { 255 });
            }
        }
    }
    Ok(DecodedImage { width, height, channels, samples })
}

/// The tRNS key colour of a grey or RGB image (16-bit values, one per sample), if the chunk
/// holds one for every sample; None for other colour types.
fn key_colour(h: &Header, spp: usize, transparency: Option<&[u8]>) -> Result<Option<Vec<u16>>> {
    let Some(t) = transparency.filter(|_| h.colour == 0 || h.colour == 2) else {
        return Ok(None);
    };
    if t.len() % 2 != 0 {
        return Err(corrupt("corrupt PNG (tRNS chunk of odd length)"));
    }
    if t.len() < 2 * spp {
        return Ok(None);
    }
    Ok(Some(t.chunks_exact(2).take(spp).map(|p| u16::from_be_bytes([p[0], p[1]])).collect()))
}

/// The CRC-32 of PNG chunks (ISO 3309, polynomial 0xEDB88320 reflected), table-driven.
fn crc32(bytes: &[u8]) -> u32 {
    const TABLE: [u32; 256] = {
        let mut table = [0u32; 256];
        let mut n = 0;
        while n < 256 {
            let mut c = n as u32;
            let mut k = 0;
            while k < 8 {
                c = if c & 1 != 0 { 0xEDB8_8320 ^ (c >> 1) } else { c >> 1 };
                k += 1;
            }
            table[n] = c;
            n += 1;
        }
        table
    };
    !bytes.iter().fold(!0u32, |c, &b| TABLE[((c ^ u32::from(b)) & 0xFF) as usize] ^ (c >> 8))
}

#[cfg(test)]
#[path = "tests/png.rs"]
mod tests;
