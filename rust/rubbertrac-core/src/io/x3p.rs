//! ISO 25178-72 `.x3p` files: ISO 5436-2 XML (`main.xml`) and binary data in a zip.
//!
//! Reading goes in steps: open the archive and find `main.xml`, read the header
//! records (Record1's axes, Record3's grid size), the heights (`data.bin` and its validity
//! bitmap, or an XML point list), scale them, check the MD5 sums of `main.xml` (Record4) and
//! of the binary members, and apply the mask image (x3ptools annotations or a validity mask,
//! [`Mask`]). The zip is read by the `zip` crate (stored and deflated members; any other
//! method or an encrypted member is refused), the XML by `roxmltree` (entity expansion
//! bounded), the sums by `md-5`.

use std::collections::BTreeMap;
use std::io::{Cursor, Read};

use md5::{Digest, Md5};
use roxmltree::{Document, Node};

use super::meta::{Entries, Meta};
use super::tokens::{self, repr, strip};
use super::{decode_png, MAX_PNG_PIXELS};
use crate::error::{Error, Result};

/// Mask colour of unannotated pixels in x3ptools when main.xml names none.
pub const X3PTOOLS_DEFAULT_BACKGROUND: &str = "#cd7f32";

fn fail(reason: impl Into<String>) -> Error {
    Error::data("x3p", reason)
}

/// What the mask image of a scan does (`mask=` of `load_scan`).
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum Mask {
    /// An x3ptools annotation mask is only recorded; any other marks its black or fully
    /// transparent pixels invalid.
    Auto,
    /// Every pixel not of the mask's background colour is invalid.
    Background,
    /// The image is not read.
    Ignore,
    /// The regions of these annotation labels or `#rrggbb` colours are invalid.
    Regions(Vec<String>),
}

/// What [`read`] takes besides the file.
#[derive(Debug, Clone, PartialEq)]
pub struct X3pOptions {
    /// What the mask image does.
    pub mask: Mask,
    /// `repr` of the caller's `mask=`, for the message when there is no mask image.
    pub mask_shown: String,
    /// Stored values meaning "no measurement", compared before scaling.
    pub dropout_values: Vec<f64>,
}

/// A grid read from an x3p file.
#[derive(Debug, Clone, PartialEq)]
pub struct X3pGrid {
    /// Heights, metres, `rows × cols` row-major (x fastest); NaN at invalid points.
    pub z: Vec<f64>,
    /// Rows (SizeY).
    pub rows: usize,
    /// Points per row (SizeX).
    pub cols: usize,
    /// Spacing along x, metres.
    pub dx: f64,
    /// Spacing of the rows, metres; None for one row.
    pub dy: Option<f64>,
    /// What the file said (`format`, `member`, `revision`, `feature_type`, `header`, `axes`,
    /// `size`, `checksums`, `mask`, ...).
    pub metadata: Entries,
    /// Warnings for the caller to give (checksum mismatches, a mask of the wrong size).
    pub warnings: Vec<String>,
}

/// The local name of an element (writers differ in namespaces).
fn child<'a, 'i>(el: Option<Node<'a, 'i>>, name: &str) -> Option<Node<'a, 'i>> {
    el?.children().find(|c| c.is_element() && c.tag_name().name() == name)
}

fn child_path<'a, 'i>(el: Option<Node<'a, 'i>>, names: &[&str]) -> Option<Node<'a, 'i>> {
    names.iter().fold(el, |e, n| child(e, n))
}

/// The stripped text of an element; None for no element or no text.
fn text<'a>(el: Option<Node<'a, '_>>) -> Option<&'a str> {
    el.and_then(|e| e.text()).map(strip).filter(|t| !t.is_empty())
}

fn elements<'a, 'i>(el: Node<'a, 'i>) -> impl Iterator<Item = Node<'a, 'i>> {
    el.children().filter(Node::is_element)
}

/// `"A/B/C"` → text of every leaf under `el`.
fn flatten(el: Node<'_, '_>, prefix: &str, out: &mut Entries) {
    for c in elements(el) {
        let key = format!("{prefix}{}", c.tag_name().name());
        if elements(c).next().is_some() {
            flatten(c, &format!("{key}/"), out);
        } else {
            out.set(&key, strip(c.text().unwrap_or("")));
        }
    }
}

fn float_field(el: Option<Node<'_, '_>>, what: &str, default: Option<f64>) -> Result<f64> {
    match (text(el), default) {
        (None, Some(d)) => Ok(d),
        (None, None) => Err(fail(format!("main.xml has no {what}"))),
        (Some(t), _) => tokens::parse_float(t)
            .ok_or_else(|| fail(format!("main.xml: {what} is {}, not a number", repr(t)))),
    }
}

fn int_field(el: Option<Node<'_, '_>>, what: &str) -> Result<usize> {
    let t = text(el).ok_or_else(|| fail(format!("main.xml has no {what}")))?;
    let v: i64 = t
        .replace('_', "")
        .parse()
        .map_err(|_| fail(format!("main.xml: {what} is {}, not an integer", repr(t))))?;
    usize::try_from(v).ok().filter(|&v| v >= 1).ok_or_else(|| fail(format!("main.xml: {what} is {v}")))
}

/// An open x3p archive: its members, `main.xml` and the checksums found so far.
struct Archive<'d> {
    zip: zip::ZipArchive<Cursor<&'d [u8]>>,
    names: Vec<String>,
    main: String,
    prefix: String,
    checksums: Entries,
    warnings: Vec<String>,
}

impl<'d> Archive<'d> {
    fn open(data: &'d [u8]) -> Result<Self> {
        let zip = zip::ZipArchive::new(Cursor::new(data))
            .map_err(|e| fail(format!("not a valid zip archive ({e})")))?;
        let names: Vec<String> = (0..zip.len())
            .filter_map(|i| zip.name_for_index(i).and_then(|n| n.ok()).map(|n| n.to_string()))
            .filter(|n| !n.starts_with("__MACOSX/") && !n.ends_with('/'))
            .collect();
        let is_main = |n: &&String| n.rsplit('/').next().is_some_and(|b| b.to_lowercase() == "main.xml");
        let main = names
            .iter()
            .filter(is_main)
            .min_by_key(|n| (n.matches('/').count(), (*n).clone()))
            .cloned()
            .ok_or_else(|| fail("a zip archive without main.xml: not an x3p file"))?;
        let prefix = main[..main.len() - "main.xml".len()].to_string();
        Ok(Archive { zip, names, main, prefix, checksums: Entries::default(), warnings: Vec::new() })
    }

    /// The bytes of `member`, refused unless `expected` long (when given).
    fn read(&mut self, member: &str, expected: Option<usize>) -> Result<Vec<u8>> {
        let mut f =
            self.zip.by_name(member).map_err(|e| fail(format!("{member} cannot be extracted ({e})")))?;
        let size = f.size();
        if let Some(n) = expected {
            if u64::try_from(n).ok() != Some(size) {
                return Err(fail(format!(
                    "{member} holds {size} bytes where main.xml's dimensions and data type need {n}"
                )));
            }
        }
        if size > super::MAX_MEMBER_BYTES {
            return Err(fail(format!(
                "{member} holds {size} bytes, more than the {} this reader extracts",
                super::MAX_MEMBER_BYTES
            )));
        }
        // grown as the member inflates: a size the directory claims is not allocated up front
        let mut out = Vec::with_capacity(usize::try_from(size.min(1 << 26)).unwrap_or(0));
        f.by_ref()
            .take(size)
            .read_to_end(&mut out)
            .map_err(|e| fail(format!("{member} cannot be extracted ({e})")))?;
        Ok(out)
    }

    /// The member a link of main.xml names (relative to main.xml's folder, or to the root;
    /// case-insensitively if need be).
    fn member(&self, link: &str) -> Option<String> {
        let link = link.replace('\\', "/");
        let link = link.trim_start_matches('/');
        let cands = [format!("{}{link}", self.prefix), link.to_string()];
        cands.iter().find(|c| self.names.contains(c)).cloned().or_else(|| {
            cands.iter().find_map(|c| {
                let low = c.to_lowercase();
                // the last of the names of that lower case, as a dict of them keeps it
                self.names.iter().rev().find(|n| n.to_lowercase() == low).cloned()
            })
        })
    }

    /// (member, bytes) of a link that must be in the archive.
    fn linked(&mut self, link: &str, expected: Option<usize>) -> Result<(String, Vec<u8>)> {
        let member = self
            .member(link)
            .ok_or_else(|| fail(format!("main.xml links {}, which is not in the archive", repr(link))))?;
        let blob = self.read(&member, expected)?;
        Ok((member, blob))
    }

    /// Records `"ok"`, `"mismatch"` (with a warning) or `"absent"` for `label`.
    fn check_md5(&mut self, label: &str, blob: &[u8], expected: Option<&str>) {
        let Some(expected) = expected.filter(|e| !e.is_empty()) else {
            self.checksums.set(label, "absent");
            return;
        };
        let got: String = Md5::digest(blob).iter().map(|b| format!("{b:02x}")).collect();
        let want: String = strip(expected).to_lowercase().chars().take(32).collect();
        if got == want {
            self.checksums.set(label, "ok");
        } else {
            self.checksums.set(label, "mismatch");
            self.warnings
                .push(format!("MD5 of {label} is {got}, main.xml says {expected}: the file may be corrupt"));
        }
    }
}

/// The CX, CY, CZ axis fields (CY may be absent from a profile), and the Origin.
fn axes(axes_el: Option<Node<'_, '_>>, feature: &str) -> Result<Entries> {
    let mut out = Entries::default();
    for ax in ["CX", "CY", "CZ"] {
        let Some(a) = child(axes_el, ax) else {
            if ax == "CY" && feature == "PRF" {
                continue;
            }
            return Err(fail(format!("main.xml has no Record1/Axes/{ax}")));
        };
        let mut fields = Entries::default();
        for c in elements(a).filter(|c| elements(*c).next().is_none()) {
            if let Some(t) = c.text().filter(|t| !t.is_empty()) {
                fields.set(c.tag_name().name(), strip(t));
            }
        }
        out.set(ax, fields);
    }
    if let Some(origin) = text(child(axes_el, "Origin")) {
        out.set("Origin", origin);
    }
    for ax in ["CX", "CY"] {
        let Some(Meta::Map(fields)) = out.get(ax) else { continue };
        let kind = fields.iter().find(|(k, _)| k == "AxisType").and_then(|(_, v)| match v {
            Meta::Str(s) => Some(s.clone()),
            _ => None,
        });
        if kind.as_deref().unwrap_or("I").to_uppercase() != "I" && !(ax == "CY" && feature == "PRF") {
            return Err(fail(format!(
                "axis {ax} has AxisType {}: only incremental (I) axes, i.e. a regular grid, are \
                 read, not point lists",
                kind.map_or("None".to_string(), |k| repr(&k))
            )));
        }
    }
    Ok(out)
}

/// The data types of the CZ axis: code → (bytes, integer?).
fn data_type(code: &str) -> Option<(usize, bool)> {
    match code {
        "I" => Some((2, true)),
        "L" => Some((4, true)),
        "F" => Some((4, false)),
        "D" => Some((8, false)),
        _ => None,
    }
}

/// Little-endian values of a data type, as f64.
fn decode_values(blob: &[u8], code: &str) -> Vec<f64> {
    let width = data_type(code).map_or(8, |t| t.0);
    blob.chunks_exact(width)
        .map(|b| match code {
            "I" => f64::from(i16::from_le_bytes([b[0], b[1]])),
            "L" => f64::from(i32::from_le_bytes([b[0], b[1], b[2], b[3]])),
            "F" => f64::from(f32::from_le_bytes([b[0], b[1], b[2], b[3]])),
            _ => f64::from_le_bytes(b.try_into().expect("8 bytes")),
        })
        .collect()
}

/// Colour → label of main.xml's `Mask/Annotations` (the first label of a colour).
fn annotations(mask_el: Option<Node<'_, '_>>) -> Vec<(String, String)> {
    let mut out: Vec<(String, String)> = Vec::new();
    for a in child(mask_el, "Annotations").into_iter().flat_map(elements) {
        let colour = strip(a.attribute("color").unwrap_or("")).to_lowercase();
        let label = strip(a.text().unwrap_or("")).to_string();
        if !colour.is_empty() && !label.is_empty() && !out.iter().any(|(c, _)| *c == colour) {
            out.push((colour, label));
        }
    }
    out
}

fn is_colour(s: &str) -> bool {
    s.len() == 7
        && s.starts_with('#')
        && s[1..].bytes().all(|b| b.is_ascii_digit() || (b'a'..=b'f').contains(&b))
}

fn colour_code(s: &str) -> u32 {
    u32::from_str_radix(&s[1..], 16).unwrap_or(u32::MAX)
}

/// Decodes the mask image, records it in `meta["mask"]` and returns the invalid points (None
/// when the mask only annotates).
fn mask_invalid(
    png: &[u8],
    member: &str,
    r3: Node<'_, '_>,
    (ny, nx): (usize, usize),
    opts: &X3pOptions,
    meta: &mut Entries,
    warnings: &mut Vec<String>,
) -> Result<Option<Vec<bool>>> {
    let img = decode_png(png, MAX_PNG_PIXELS).map_err(|e| match e {
        Error::InvalidData { reason, .. } => fail(format!("{member}: {reason}")),
        e => e,
    })?;
    let (h, w, c) = (img.height, img.width, img.channels);
    if (h, w) != (ny, nx) {
        warnings.push(format!("mask {member} is {w}×{h} pixels, the grid is {nx}×{ny}; the mask is ignored"));
        let mut m = Entries::default();
        m.set("file", member);
        m.set("ignored", format!("size {w}×{h} does not match the grid"));
        meta.set("mask", m);
        return Ok(None);
    }
    let n = h * w;
    let px = |k: usize| &img.samples[k * c..(k + 1) * c];
    let rgb: Vec<u8> =
        (0..n).flat_map(|k| if c >= 3 { [px(k)[0], px(k)[1], px(k)[2]] } else { [px(k)[0]; 3] }).collect();
    let alpha: Option<Vec<u8>> = matches!(c, 2 | 4).then(|| (0..n).map(|k| px(k)[c - 1]).collect());
    let packed: Vec<u32> = rgb
        .chunks_exact(3)
        .map(|p| (u32::from(p[0]) << 16) | (u32::from(p[1]) << 8) | u32::from(p[2]))
        .collect();
    let mut counts: BTreeMap<u32, usize> = BTreeMap::new();
    for &p in &packed {
        *counts.entry(p).or_default() += 1;
    }
    let mut fractions = Entries::default();
    for (&code, &count) in &counts {
        fractions.set(&format!("#{code:06x}"), count as f64 / n as f64);
    }
    let transparent = |k: usize| alpha.as_ref().is_some_and(|a| a[k] == 0);
    let mask_el = child(Some(r3), "Mask");
    let background = text(child(mask_el, "Background")).map(str::to_lowercase);
    let ann = annotations(mask_el);
    let of_colours = |colours: &[String]| {
        let want: Vec<u32> = colours.iter().map(|c| colour_code(c)).collect();
        packed.iter().map(|p| want.contains(p)).collect::<Vec<bool>>()
    };
    let (invalid, invalid_colours): (Option<Vec<bool>>, Vec<String>) = match &opts.mask {
        Mask::Auto if mask_el.is_some() || counts.len() > 2 => (None, Vec::new()),
        Mask::Auto => {
            let invalid: Vec<bool> = (0..n).map(|k| packed[k] == 0 || transparent(k)).collect();
            let black = packed.contains(&0);
            (Some(invalid), if black { vec!["#000000".to_string()] } else { Vec::new() })
        }
        Mask::Background => {
            let bg = background.clone().unwrap_or_else(|| X3PTOOLS_DEFAULT_BACKGROUND.to_string());
            if !is_colour(&bg) {
                return Err(fail(format!("mask background {} is not a #rrggbb colour", repr(&bg))));
            }
            let is_bg = of_colours(std::slice::from_ref(&bg));
            let invalid = (0..n).map(|k| !is_bg[k] && !transparent(k)).collect();
            let others = fractions.0.iter().map(|(k, _)| k.clone()).filter(|k| *k != bg).collect();
            (Some(invalid), others)
        }
        Mask::Regions(items) => {
            let mut colours = Vec::new();
            for item in items {
                let s = strip(item).to_lowercase();
                if is_colour(&s) {
                    colours.push(s);
                } else if let Some((c, _)) = ann.iter().rev().find(|(_, l)| l.to_lowercase() == s) {
                    // the last colour of a label, as Python's dict of them kept it
                    colours.push(c.clone());
                } else {
                    let mut labels: Vec<&str> = ann.iter().map(|(_, l)| l.as_str()).collect();
                    labels.sort_unstable();
                    labels.dedup();
                    let shown: Vec<String> = labels.iter().map(|l| repr(l)).collect();
                    return Err(fail(format!(
                        "mask: no annotation {} in main.xml (annotations: [{}]); give labels or \
                         '#rrggbb' colours",
                        repr(item),
                        shown.join(", ")
                    )));
                }
            }
            (Some(of_colours(&colours)), colours)
        }
        Mask::Ignore => unreachable!("an ignored mask is not read"),
    };
    let mut m = Entries::default();
    m.set("file", member);
    m.set("rgb", Meta::Image { height: h, width: w, channels: 3, samples: rgb });
    m.set(
        "alpha",
        alpha.map_or(Meta::None, |a| Meta::Image { height: h, width: w, channels: 1, samples: a }),
    );
    m.set("background", background);
    m.set("annotations", Meta::Map(ann.into_iter().map(|(c, l)| (c, Meta::Str(l))).collect()));
    m.set("fractions", fractions);
    m.set("invalid_colours", invalid_colours);
    m.set("n_masked", invalid.as_ref().map_or(0, |v| v.iter().filter(|&&b| b).count()));
    meta.set("mask", m);
    Ok(invalid)
}

/// The mask image to read: `mask.png` beside main.xml, or its only PNG.
fn mask_member(arc: &Archive<'_>, opts: &X3pOptions) -> Result<Option<String>> {
    if opts.mask == Mask::Ignore {
        return Ok(None);
    }
    let pngs: Vec<&String> = arc
        .names
        .iter()
        .filter(|m| m.to_lowercase().ends_with(".png") && m.starts_with(&arc.prefix) && !m.contains("/."))
        .collect();
    let named = pngs.iter().find(|m| m.rsplit('/').next().is_some_and(|b| b.to_lowercase() == "mask.png"));
    match named.or(if pngs.len() == 1 { pngs.first() } else { None }) {
        Some(m) => Ok(Some((*m).clone())),
        None if opts.mask != Mask::Auto => {
            Err(fail(format!("mask={} given but the file has no mask image", opts.mask_shown)))
        }
        None => Ok(None),
    }
}

/// Most elements, text and attribute nodes a `main.xml` may have (entities expanded): far
/// above a DataList of 10⁶ points, far below what exhausts memory.
const MAX_XML_NODES: u32 = 50_000_000;

/// The text of `main.xml`: UTF-8 (a byte-order mark dropped), or Latin-1 when its declaration
/// says so.
fn xml_text(bytes: &[u8]) -> std::borrow::Cow<'_, str> {
    let head = String::from_utf8_lossy(&bytes[..bytes.len().min(200)]).to_lowercase();
    let declared = head.split("encoding=").nth(1).map(|r| r.trim_start_matches(['"', '\'']));
    if declared
        .is_some_and(|e| e.starts_with("iso-8859-1") || e.starts_with("latin-1") || e.starts_with("latin1"))
    {
        return std::borrow::Cow::Owned(bytes.iter().map(|&b| char::from(b)).collect());
    }
    let body = bytes.strip_prefix(b"\xef\xbb\xbf").unwrap_or(bytes);
    String::from_utf8_lossy(body)
}

/// Reads a surface (SUR) or profile (PRF) on a regular grid from an x3p file (the rules of
/// `load_scan`).
///
/// # Errors
/// [`Error::InvalidData`] with the reason: not a zip or no `main.xml`, invalid XML, a feature
/// type, axis type, data type or layer count that is not read, a missing field, members of
/// the wrong size or missing, a corrupt mask image or a mask region not in `main.xml`.
pub fn read(data: &[u8], opts: &X3pOptions) -> Result<X3pGrid> {
    let mut arc = Archive::open(data)?;
    let main = arc.main.clone();
    let xml_bytes = arc.read(&main, None)?;
    let xml = xml_text(&xml_bytes);
    let options =
        roxmltree::ParsingOptions { allow_dtd: true, nodes_limit: MAX_XML_NODES, ..Default::default() };
    let doc = Document::parse_with_options(&xml, options)
        .map_err(|e| fail(format!("{main} is not valid XML ({e})")))?;
    let root = Some(doc.root_element());
    let (r1, r2, r3, r4) =
        (child(root, "Record1"), child(root, "Record2"), child(root, "Record3"), child(root, "Record4"));
    let (Some(r1), Some(r3)) = (r1, r3) else {
        return Err(fail(format!("{main} has no Record1/Record3: not an ISO 5436-2 x3p document")));
    };
    let mut meta = Entries::default();
    meta.set("format", "x3p");
    meta.set("member", main.as_str());
    meta.set("revision", text(child(Some(r1), "Revision")));
    let feature = text(child(Some(r1), "FeatureType")).unwrap_or("SUR").to_uppercase();
    meta.set("feature_type", feature.as_str());
    let mut header = Entries::default();
    if let Some(r2) = r2 {
        flatten(r2, "", &mut header);
    }
    meta.set("header", header);
    if feature != "SUR" && feature != "PRF" {
        return Err(fail(format!(
            "FeatureType {}: only surfaces (SUR) and profiles (PRF) are read",
            repr(&feature)
        )));
    }
    let axes_el = child(Some(r1), "Axes");
    meta.set("axes", axes(axes_el, &feature)?);
    let dx = float_field(child_path(axes_el, &["CX", "Increment"]), "CX Increment", None)?.abs();
    if dx.is_nan() || dx <= 0.0 {
        return Err(fail("CX Increment is 0"));
    }
    let cz = child(axes_el, "CZ");
    let mut code = text(child(cz, "DataType")).unwrap_or("").to_uppercase();
    let cz_inc = float_field(child(cz, "Increment"), "CZ Increment", Some(1.0))?;
    let cz_off = float_field(child(cz, "Offset"), "CZ Offset", Some(0.0))?;

    let Some(dims) = child(Some(r3), "MatrixDimension") else {
        if child(Some(r3), "ListDimension").is_some() {
            return Err(fail("the points are a list (ListDimension), not a grid"));
        }
        return Err(fail("main.xml has no Record3/MatrixDimension"));
    };
    let nx = int_field(child(Some(dims), "SizeX"), "SizeX")?;
    let ny = int_field(child(Some(dims), "SizeY"), "SizeY")?;
    let nz = int_field(child(Some(dims), "SizeZ"), "SizeZ")?;
    let mut size = Entries::default();
    size.set("SizeX", nx);
    size.set("SizeY", ny);
    size.set("SizeZ", nz);
    meta.set("size", size);
    if nz != 1 {
        return Err(fail(format!("SizeZ = {nz} layers; only single-layer grids are read")));
    }
    let n = nx.checked_mul(ny).ok_or_else(|| fail(format!("SizeX·SizeY = {nx}·{ny} points overflow")))?;

    let mut valid: Option<Vec<bool>> = None;
    let raw: Vec<f64> = match child(Some(r3), "DataLink") {
        Some(link) => {
            let (width, _) = data_type(&code).ok_or_else(|| {
                let shown = if code.is_empty() { "None".to_string() } else { repr(&code) };
                fail(format!("CZ DataType {shown}: expected I, L, F or D"))
            })?;
            let pdl = text(child(Some(link), "PointDataLink"))
                .ok_or_else(|| fail("Record3/DataLink has no PointDataLink"))?;
            let bytes = n
                .checked_mul(width)
                .ok_or_else(|| fail(format!("SizeX·SizeY = {n} points of {width} bytes overflow")))?;
            let (member, blob) = arc.linked(pdl, Some(bytes))?;
            arc.check_md5(&member, &blob, text(child(Some(link), "MD5ChecksumPointData")));
            if let Some(vpl) = text(child(Some(link), "ValidPointsLink")) {
                let (vmember, bits) = arc.linked(vpl, Some(n.div_ceil(8)))?;
                arc.check_md5(&vmember, &bits, text(child(Some(link), "MD5ChecksumValidPoints")));
                // bit k of byte b is point 8b + k (least significant bit first), 1 = valid
                valid = Some((0..n).map(|k| bits[k / 8] >> (k % 8) & 1 == 1).collect());
            }
            decode_values(&blob, &code)
        }
        None => {
            let dl = child(Some(r3), "DataList")
                .ok_or_else(|| fail("Record3 has neither DataLink nor DataList: no heights"))?;
            let datums: Vec<Node<'_, '_>> = elements(dl).filter(|c| c.tag_name().name() == "Datum").collect();
            if datums.len() != n {
                return Err(fail(format!("DataList has {} points, SizeX·SizeY = {n}", datums.len())));
            }
            if data_type(&code).is_none() {
                code = "D".to_string();
            }
            let value = |(k, d): (usize, &Node<'_, '_>)| match text(Some(*d)) {
                None => Ok(f64::NAN),
                Some(t) => tokens::parse_float(strip(t.rsplit(';').next().unwrap_or(t)))
                    .ok_or_else(|| fail(format!("DataList point {k}: {} is not a number", repr(t)))),
            };
            datums.iter().enumerate().map(value).collect::<Result<_>>()?
        }
    };
    let integer = data_type(&code).is_some_and(|t| t.1);
    let mut z: Vec<f64> = raw
        .iter()
        .map(|&r| {
            if opts.dropout_values.contains(&r) {
                f64::NAN
            } else if integer {
                r * cz_inc + cz_off
            } else {
                r + cz_off
            }
        })
        .collect();
    if !integer && cz_inc != 1.0 {
        meta.set("cz_increment_ignored", cz_inc);
    }
    if let Some(v) = &valid {
        z.iter_mut().zip(v).filter(|(_, &ok)| !ok).for_each(|(z, _)| *z = f64::NAN);
        meta.set("n_flagged_invalid", v.iter().filter(|&&ok| !ok).count());
    }
    meta.set("n_nan_in_data", raw.iter().filter(|r| r.is_nan()).count()); // none in integer data
    if let Some(cfile) = text(child(r4, "ChecksumFile")) {
        match arc.member(cfile) {
            None => arc.checksums.set(&main, "absent"),
            Some(cm) => {
                let sums = arc.read(&cm, None)?;
                let txt: String =
                    sums.iter().map(|&b| if b.is_ascii() { char::from(b) } else { '\u{fffd}' }).collect();
                let first = tokens::split_blank(&txt).next().map(str::to_string);
                arc.check_md5(&main, &xml_bytes, first.as_deref());
            }
        }
    }
    meta.set("checksums", arc.checksums.clone());
    let mut warnings = std::mem::take(&mut arc.warnings);
    if let Some(member) = mask_member(&arc, opts)? {
        let png = arc.read(&member, None)?;
        if let Some(invalid) = mask_invalid(&png, &member, r3, (ny, nx), opts, &mut meta, &mut warnings)? {
            z.iter_mut().zip(&invalid).filter(|(_, &bad)| bad).for_each(|(z, _)| *z = f64::NAN);
        }
    }
    let mut units = Entries::default();
    for ax in ["x", "y", "z"] {
        units.set(ax, "m");
    }
    meta.set("units", units);
    let dy = if ny == 1 {
        None
    } else {
        let dy = float_field(child_path(axes_el, &["CY", "Increment"]), "CY Increment", None)?.abs();
        if dy.is_nan() || dy <= 0.0 {
            return Err(fail("CY Increment is 0"));
        }
        Some(dy)
    };
    Ok(X3pGrid { z, rows: ny, cols: nx, dx, dy, metadata: meta, warnings })
}

#[cfg(test)]
#[path = "tests/x3p.rs"]
mod tests;
