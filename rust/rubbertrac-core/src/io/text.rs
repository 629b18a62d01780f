//! A road profile from delimited text: one column of heights, or an x and a z column, with
//! whatever header the instrument wrote (the CAPTIF stationary-laser-profilometer files are
//! one case).
//!
//! Reading goes in steps: decode the bytes, choose the delimiter and the decimal mark
//! ([`delimiter`], [`decimal_comma`]), find where the rows of numbers begin ([`data_start`])
//! and split the data block into columns of fields, name the columns and pick x and z
//! ([`column_names`], [`pick_columns`]), convert them, and derive the spacing from a uniform x
//! column ([`uniform_x`]) or from the header ([`spacing_from_header`]). Every refusal is an
//! [`Error::InvalidData`] whose reason is the message a user reads after the file's name.

use std::sync::LazyLock;

use regex::Regex;

use super::meta::{Entries, Meta};
use super::tokens::{self, format_g, head, repr, split_blank, strip, Kind, NanSet};
use super::units::{self, name_unit, to_metres};
use crate::error::{Error, Result};

/// Allowed deviation of an x column from a uniform grid, as a fraction of the step, on top of
/// half the print resolution of each printed value. Half the last printed digit is the largest
/// rounding error of a correctly printed uniform grid (CAPTIF: 3 decimals in mm at 0.0375 mm
/// steps, so deviations up to 0.0005 mm = 1.3 % of a step are rounding alone); 1 % of a step is
/// sampling jitter that shifts a lag k·dx by less than 1 %/k, below anything C_z or a PSD can
/// resolve. The least-squares fit adds about resolution/√N, far below both.
pub const X_UNIFORM_RTOL: f64 = 0.01;

/// Lines starting with one of these (after blanks) are comments.
pub const COMMENT_PREFIXES: [&str; 3] = ["#", "%", "//"];

fn fail(reason: impl Into<String>) -> Error {
    Error::data("text", reason)
}

use super::pattern as regex;

// Python's \w for text is a letter, a number or `_` ([\p{L}\p{N}_]; Rust's \w has marks but not
// the numbers ² or ½): the patterns below spell it out, and \b as a boundary against it (the
// patterns are only tested for a match, so the boundary may consume a character).
static DATA_MARKER: LazyLock<Regex> =
    LazyLock::new(|| regex(r"(?i)^[^\p{L}\p{N}]*(begin\s+|start\s+)?data[^\p{L}\p{N}]*$"));
static ROLE_INDEX: LazyLock<Regex> = LazyLock::new(|| {
    regex(
        r"(?i)^(#|n|no|nr|num|number|index|idx|i|count|sample|point|pt)$|(?:^|[^\p{L}\p{N}_])(point|pt|sample|data point)\s*(?:(no|nr|num|number|index)(?:$|[^\p{L}\p{N}_])|#[\p{L}\p{N}_])|(?:^|[^\p{L}\p{N}_])index(?:$|[^\p{L}\p{N}_])",
    )
});
static ROLE_X: LazyLock<Regex> = LazyLock::new(|| {
    regex(
        r"(?i)(?:^|[^\p{L}\p{N}_])(x|distance|dist|position|pos|length|displacement|location|abscissa|s)(?:$|[^\p{L}\p{N}_])",
    )
});
static ROLE_Z: LazyLock<Regex> = LazyLock::new(|| {
    regex(
        r"(?i)(?:^|[^\p{L}\p{N}_])(z|h|height|heights|depth|elevation|profile|texture|level|amplitude|relief|topography|value|ordinate)(?:$|[^\p{L}\p{N}_])",
    )
});
static SPACING_KEY: LazyLock<Regex> = LazyLock::new(|| {
    regex(
        r"(?i)^(dx|x[ _-]?(step|spacing|increment|interval|resolution)|sampl(e|ing)[ _-]?(spacing|interval|distance|step|period)|(point|data|sample)[ _-]?spacing|spacing|step[ _-]?size)($|[\s_\-(\[/:])",
    )
});
static NUMBER_WITH_UNIT: LazyLock<Regex> =
    LazyLock::new(|| regex(r"^\s*([+-]?(?:\d+\.?\d*|\.\d+)(?:[eE][+-]?\d+)?)\s*(\S*)\s*$"));
static HAS_LETTER: LazyLock<Regex> = LazyLock::new(|| regex(r"[\p{L}\p{Nl}\p{No}]")); // Python's [^\W\d_]
static WIDE_GAP: LazyLock<Regex> = LazyLock::new(|| regex(r"\t|\s{2,}"));
static KEY_VALUE: LazyLock<Regex> = LazyLock::new(|| regex(r"^([^:=]+?)\s*[:=]\s*(.*)$"));
static ROLE_PUNCTUATION: LazyLock<Regex> = LazyLock::new(|| regex(r"[_\-.:]+"));

/// `None` is whitespace.
type Delim<'a> = Option<&'a str>;

/// The fields of a line, stripped; `None` splits at runs of blanks.
pub fn split<'a>(line: &'a str, delim: Delim<'_>) -> Vec<&'a str> {
    fields(line, delim).collect()
}

/// [`split`] as an iterator (a one-character delimiter split as a character).
fn fields<'a>(line: &'a str, delim: Delim<'_>) -> Box<dyn Iterator<Item = &'a str> + 'a> {
    match delim {
        None => Box::new(split_blank(line)),
        Some(d) if d.len() == 1 => Box::new(line.split(char::from(d.as_bytes()[0])).map(strip)),
        Some(d) => Box::new(line.split(d).map(strip).collect::<Vec<_>>().into_iter()),
    }
}

fn is_comment(line: &str) -> bool {
    COMMENT_PREFIXES.iter().any(|p| line.starts_with(p))
}

/// Strips blanks around a line, but not a tab delimiter (a trailing empty field).
fn clean<'a>(line: &'a str, delim: Delim<'_>) -> &'a str {
    if delim == Some("\t") {
        line.trim_matches([' ', '\r', '\n', '\u{0c}', '\u{0b}'])
    } else {
        strip(line)
    }
}

fn entry(line: &str) -> bool {
    let s = strip(line);
    !s.is_empty() && !is_comment(s)
}

fn kinds(fields: &[&str], nan: &NanSet, dc: bool) -> Option<bool> {
    // Some(any number) when every field is a number or a dropout token
    let mut any = false;
    for f in fields {
        match nan.classify(f, dc) {
            Kind::Other => return None,
            Kind::Number => any = true,
            Kind::Dropout => {}
        }
    }
    Some(any)
}

/// Numbers or dropout tokens only (a row of dropouts continues a data block).
fn data_row(fields: &[&str], nan: &NanSet, dc: bool) -> bool {
    kinds(fields, nan, dc).is_some()
}

/// Numbers and dropout tokens, at least one number.
fn numeric_row(fields: &[&str], nan: &NanSet, dc: bool) -> bool {
    kinds(fields, nan, dc) == Some(true)
}

/// Tab, `;` or `,` (in that order) if it splits some sampled lines into two or more numbers
/// and dropout tokens, and at least half as many as whitespace splitting finds rows of
/// numbers (so that a date "2021,10,11" in the header of a one-column file does not decide);
/// else None (whitespace).
fn detect_delimiter(lines: &[&str], nan: &NanSet) -> Delim<'static> {
    let tail = &lines[lines.len().saturating_sub(200)..];
    let mut sample: Vec<&str> = tail.iter().copied().filter(|l| entry(l)).collect();
    if sample.len() > 50 {
        let mid = sample.len() / 2;
        sample = sample[mid - 25..mid + 25].to_vec();
    }
    let n_any = sample.iter().filter(|l| data_row(&split(l, None), nan, false)).count();
    for d in ["\t", ";", ","] {
        let n_data = sample
            .iter()
            .filter(|l| {
                let f = split(clean(l, Some(d)), Some(d));
                f.len() >= 2 && (data_row(&f, nan, false) || (d != "," && data_row(&f, nan, true)))
            })
            .count();
        if n_data > 0 && n_data as f64 >= 0.5 * n_any as f64 {
            return Some(d);
        }
    }
    None
}

/// The delimiter given, detected if None; None for whitespace.
pub fn delimiter<'a>(body: &[&str], given: Option<&'a str>, nan: &NanSet) -> Delim<'a> {
    match given {
        None => detect_delimiter(body, nan),
        Some(g) if strip(g).is_empty() || g.to_lowercase() == "whitespace" => None,
        Some(g) => Some(g),
    }
}

/// Only when ',' is not the delimiter and more of the last lines are rows of numbers with
/// commas as decimal marks than with points.
pub fn decimal_comma(body: &[&str], delim: Delim<'_>, nan: &NanSet) -> bool {
    if delim == Some(",") {
        return false;
    }
    let tail = &body[body.len().saturating_sub(100)..];
    let (mut with_point, mut with_comma) = (0usize, 0usize);
    for l in tail.iter().filter(|l| entry(l)).map(|l| strip(l)) {
        let f = split(l, delim);
        with_point += usize::from(numeric_row(&f, nan, false));
        with_comma += usize::from(l.contains(',') && numeric_row(&f, nan, true));
    }
    with_comma > with_point
}

/// (first line of the data block, its number of fields). The block starts at the first row
/// of numbers (dropout tokens allowed, not every field empty) followed by such a row of the
/// same width, or at a lone last row; everything before it is header. A header line that is
/// a full-width row of numbers means the rows were broken by a bad line, not that the header
/// ended: that is refused rather than rows dropped.
pub fn data_start(
    body: &[&str],
    delim: Delim<'_>,
    nan: &NanSet,
    dc: bool,
    skip: usize,
) -> Result<(usize, usize)> {
    // lazily: the entries up to the start (and one beyond) are all the search reads
    let mut it =
        body.iter().enumerate().filter(|(_, l)| entry(l)).map(|(i, l)| (i, clean(l, delim))).peekable();
    let can_start = |f: &[&str]| data_row(f, nan, dc) && f.iter().any(|s| !s.is_empty());
    let mut entries: Vec<(usize, &str)> = Vec::new();
    let mut start = None;
    while let Some(cur) = it.next() {
        entries.push(cur);
        let f = split(cur.1, delim);
        if can_start(&f) {
            let starts = match it.peek() {
                None => true,
                Some(&(_, next)) => {
                    let f2 = split(next, delim);
                    f2.len() == f.len() && data_row(&f2, nan, dc)
                }
            };
            if starts {
                start = Some(entries.len() - 1);
                break;
            }
        }
    }
    let k0 = start.ok_or_else(|| fail("no rows of numbers found (not a scan)"))?;
    let n_fields = split(entries[k0].1, delim).len();
    for (k, &(i, line)) in entries[..k0].iter().enumerate() {
        let f = split(line, delim);
        if f.len() == n_fields && numeric_row(&f, nan, dc) {
            let (bad_i, bad_line) = entries[k + 1];
            return Err(fail(format!(
                "line {}: {} breaks the rows of numbers that begin at line {} (if the lines \
                 before it are a header, pass skip_rows=)",
                bad_i + 1 + skip,
                repr(head(bad_line, 80)),
                i + 1 + skip
            )));
        }
    }
    Ok((entries[k0].0, n_fields))
}

/// The data rows as columns of stripped fields (`columns[c][row]`), and the file's line
/// number of each row; every row `n_fields` wide.
fn data_block<'a>(
    body: &[&'a str],
    first: usize,
    delim: Delim<'_>,
    n_fields: usize,
    skip: usize,
) -> Result<(Vec<Vec<&'a str>>, Vec<usize>)> {
    let mut columns: Vec<Vec<&str>> = vec![Vec::with_capacity(body.len() - first); n_fields];
    let mut linenos = Vec::with_capacity(body.len() - first);
    for (k, line) in body[first..].iter().enumerate() {
        if !entry(line) {
            continue;
        }
        let line = clean(line, delim);
        let lineno = first + k + 1 + skip;
        let mut n = 0;
        for f in fields(line, delim) {
            if n < n_fields {
                columns[n].push(f);
            }
            n += 1;
        }
        if n != n_fields {
            return Err(fail(format!(
                "line {lineno}: {n} field(s) where the data rows have {n_fields}: {}",
                repr(head(line, 80))
            )));
        }
        linenos.push(lineno);
    }
    Ok((columns, linenos))
}

/// (names of the kept columns or None, the number of header lines above the names): the
/// names are the header line just before the data, if it splits into as many fields and has
/// letters.
pub fn column_names(
    header: &[&str],
    delim: Delim<'_>,
    n_fields: usize,
    keep: &[usize],
) -> (Option<Vec<String>>, usize) {
    let Some(idx) = header.iter().rposition(|l| !strip(l).is_empty()) else {
        return (None, header.len());
    };
    let mut cand = strip(header[idx]);
    if is_comment(cand) {
        cand = strip(cand.trim_start_matches(['#', '%', '/']));
    }
    let mut nf: Vec<&str> = split(cand, delim);
    if delim.is_none() && nf.len() != n_fields {
        // whitespace-delimited names may hold spaces: "Depth (mm)", or "x (mm)  z (mm)"
        if n_fields == 1 && !cand.contains([':', '=']) {
            nf = vec![cand];
        } else if n_fields > 1 && WIDE_GAP.split(cand).count() == n_fields {
            nf = WIDE_GAP.split(cand).collect();
        }
    }
    while nf.len() > keep.len() && nf.last().is_some_and(|s| s.is_empty()) {
        nf.pop();
    }
    if nf.len() == n_fields {
        nf = keep.iter().map(|&c| nf[c]).collect();
    }
    let has_letters = nf.iter().any(|f| HAS_LETTER.is_match(f));
    if nf.len() == keep.len() && has_letters && !DATA_MARKER.is_match(cand) {
        return (Some(nf.iter().map(|s| (*s).to_string()).collect()), idx);
    }
    (None, header.len())
}

/// A column's role from its name.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Role {
    Index,
    X,
    Z,
}

fn role(name: &str) -> Option<Role> {
    let (_, bare) = name_unit(name);
    let replaced = ROLE_PUNCTUATION.replace_all(&bare, " ");
    let norm = strip(&replaced);
    if norm.is_empty() {
        None
    } else if ROLE_INDEX.is_match(norm) {
        Some(Role::Index)
    } else if ROLE_Z.is_match(norm) {
        Some(Role::Z)
    } else if ROLE_X.is_match(norm) {
        Some(Role::X)
    } else {
        None
    }
}

/// A column chosen by its 0-based index (negative from the end) or by its name.
#[derive(Debug, Clone, PartialEq)]
pub enum Column {
    /// Index, negative from the end.
    Index(i128),
    /// Name, with or without its unit, case-insensitively.
    Name(String),
}

/// Which columns hold x and z, as `columns=` gives them.
#[derive(Debug, Clone, PartialEq)]
pub enum Columns {
    /// z alone (the spacing from `dx=` or the header).
    Z(Column),
    /// x (or None) and z.
    Pair(Option<Column>, Column),
}

fn names_repr(names: &[String]) -> String {
    let items: Vec<String> = names.iter().map(|n| repr(n)).collect();
    format!("[{}]", items.join(", "))
}

fn column_index(sel: &Column, names: Option<&[String]>, n: usize) -> Result<usize> {
    match sel {
        Column::Index(i) => {
            let n_i = i128::try_from(n).unwrap_or(i128::MAX);
            if !(-n_i..n_i).contains(i) {
                return Err(fail(format!("columns: index {i} out of range for {n} column(s)")));
            }
            Ok(usize::try_from(i.rem_euclid(n_i)).expect("in range"))
        }
        Column::Name(s) => {
            let Some(names) = names else {
                return Err(fail(format!("columns: no column names in the file to match {}", repr(s))));
            };
            let want = strip(s).to_lowercase();
            names
                .iter()
                .position(|nm| strip(nm).to_lowercase() == want || name_unit(nm).1.to_lowercase() == want)
                .ok_or_else(|| {
                    fail(format!("columns: no column named {} (columns: {})", repr(s), names_repr(names)))
                })
        }
    }
}

/// (x column or None, z column) among `n`: as `columns` gives them, else by the number of
/// columns and their names (one column is z; two are x, z unless the first is named like a
/// point number or the names say z, x; with more, the names decide).
pub fn pick_columns(
    columns: Option<&Columns>,
    names: Option<&[String]>,
    n: usize,
) -> Result<(Option<usize>, usize)> {
    match columns {
        Some(Columns::Z(z)) => return Ok((None, column_index(z, names, n)?)),
        Some(Columns::Pair(x, z)) => {
            let xi = x.as_ref().map(|x| column_index(x, names, n)).transpose()?;
            let zi = column_index(z, names, n)?;
            if xi == Some(zi) {
                return Err(Error::parameter(
                    "columns",
                    format!("({zi}, {zi})"),
                    "two different columns (x, z)",
                ));
            }
            return Ok((xi, zi));
        }
        None => {}
    }
    if n == 1 {
        return Ok((None, 0));
    }
    let roles: Vec<Option<Role>> = match names {
        Some(names) => names.iter().map(|nm| role(nm)).collect(),
        None => vec![None; n],
    };
    if n == 2 {
        if roles[0] == Some(Role::Index) && roles[1] != Some(Role::Index) {
            return Ok((None, 1));
        }
        if roles == [Some(Role::Z), Some(Role::X)] {
            return Ok((Some(1), 0));
        }
        return Ok((Some(0), 1));
    }
    let first = |r: Role| roles.iter().position(|&x| x == Some(r));
    if let Some(zi) = first(Role::Z) {
        return Ok((first(Role::X), zi));
    }
    let shown = names.map_or(" without names".to_string(), |nm| format!(" named {}", names_repr(nm)));
    Err(fail(format!("{n} columns{shown} and no way to tell which holds z (and x); pass columns=(x, z)")))
}

/// (key → value of the `key: value` or `key<delimiter>value` lines, the other lines), in
/// the order of the file (a repeated key keeps its last value, in its first place).
pub fn header_pairs(header: &[&str], delim: Delim<'_>) -> (Vec<(String, String)>, Vec<String>) {
    let mut pairs: Vec<(String, String)> = Vec::new();
    let mut other = Vec::new();
    let mut put = |k: String, v: String| match pairs.iter_mut().find(|(key, _)| *key == k) {
        Some(p) => p.1 = v,
        None => pairs.push((k, v)),
    };
    for line in header {
        let mut s = strip(line);
        if is_comment(s) {
            s = strip(s.trim_start_matches(['#', '%', '/']));
        }
        if s.is_empty() || DATA_MARKER.is_match(s) {
            continue;
        }
        let mut fields: Vec<&str> = match delim {
            Some(d) => s.split(d).map(strip).collect(),
            None => Vec::new(),
        };
        while fields.last().is_some_and(|f| f.is_empty()) {
            fields.pop();
        }
        if fields.len() >= 2 && !fields[0].is_empty() {
            put(
                strip(fields[0].trim_end_matches(':')).to_string(),
                strip(&fields[1..].join(" ")).to_string(),
            );
        } else if let Some(c) = KEY_VALUE.captures(s) {
            put(strip(&c[1]).to_string(), strip(&c[2]).to_string());
        } else {
            other.push(s.to_string());
        }
    }
    (pairs, other)
}

/// A spacing stated in the header: in metres, the key and the unit of the line.
#[derive(Debug, Clone, PartialEq)]
pub struct HeaderSpacing {
    /// The spacing, metres.
    pub dx: f64,
    /// The header key (`"sample_spacing_mm"`).
    pub key: String,
    /// The unit it was stated in (or the assumed one).
    pub unit: String,
}

/// The spacing of a header line such as `sample_spacing_mm: 0.5` (a value with a unit, a
/// unit in the key, else `length_unit`, else metres).
pub fn spacing_from_header(
    pairs: &[(String, String)],
    length_unit: Option<(&str, f64)>,
) -> Result<Option<HeaderSpacing>> {
    for (key, value) in pairs {
        if !SPACING_KEY.is_match(strip(key)) {
            continue;
        }
        let Some(c) = NUMBER_WITH_UNIT.captures(value) else { continue };
        let Some(v) = tokens::parse_float(&c[1]) else { continue };
        let stated = Some(c[2].to_string()).filter(|u| !u.is_empty()).or_else(|| name_unit(key).0);
        let (f, unit) = match stated.filter(|u| !u.is_empty()) {
            Some(u) => (
                units::lookup(&u).ok_or_else(|| {
                    fail(format!("unknown length unit {} in header line {}", repr(&u), repr(key)))
                })?,
                u,
            ),
            None => assumed_unit(length_unit),
        };
        let dx = to_metres(f)(v);
        if dx > 0.0 && dx.is_finite() {
            return Ok(Some(HeaderSpacing { dx, key: key.clone(), unit }));
        }
    }
    Ok(None)
}

/// One unit of the last printed digit of a number token (`"0.037"` → 0.001; `"1.5e-3"` →
/// 1e-4), as `10.0 ** k` in Python.
pub fn resolution(tok: &str) -> f64 {
    10f64.powf(resolution_power(tok) as f64)
}

/// The k of [`resolution`]'s `10.0 ** k`.
fn resolution_power(tok: &str) -> i64 {
    let t = strip(tok);
    let (mantissa, exp) = match t.find(['e', 'E']) {
        Some(k) => (&t[..k], t[k + 1..].replace('_', "").parse::<i64>().unwrap_or(0)),
        None => (t, 0),
    };
    let decimals = mantissa.find(['.', ',']).map_or(0, |p| mantissa[p + 1..].chars().count());
    exp.saturating_sub(i64::try_from(decimals).unwrap_or(i64::MAX))
}

/// [`resolution`] of every token of a column, with the powers of ten computed once (a column
/// has a few distinct print resolutions).
fn resolutions(tokens: &[&str]) -> Vec<f64> {
    const K: i64 = 32;
    let table: Vec<f64> = (-K..=K).map(|k| 10f64.powf(k as f64)).collect();
    let lookup = |k: i64| usize::try_from(k + K).ok().and_then(|i| table.get(i).copied());
    tokens
        .iter()
        .map(|t| resolution_power(t))
        .map(|k| lookup(k).unwrap_or_else(|| 10f64.powf(k as f64)))
        .collect()
}

/// A least-squares uniform grid of an x column: its step, origin and largest deviation,
/// metres, and whether x decreases (the step is then the absolute slope and the origin the
/// last point).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct UniformX {
    /// Step, metres, > 0.
    pub dx: f64,
    /// Position of the first point of the profile in the file's x, metres.
    pub x0: f64,
    /// Largest deviation of a point from the fitted grid, metres.
    pub max_deviation: f64,
    /// x decreases along the file.
    pub reversed: bool,
}

/// Fits x_i ≈ x_0 + i·dx by least squares and checks that every point lies within half its
/// print resolution `q` plus [`X_UNIFORM_RTOL`] of a step from the line. `x`, `q` in metres;
/// `unit` and `factor` (metres per unit) shape the message; `linenos` name the worst line.
pub fn uniform_x(x: &[f64], q: &[f64], linenos: &[usize], unit: &str, factor: f64) -> Result<UniformX> {
    let n = x.len();
    if n < 2 {
        return Err(fail("a single row of numbers; a profile needs at least 2 points"));
    }
    let im = (n - 1) as f64 / 2.0;
    let xm = compensated_sum(x.iter().copied()) / n as f64;
    let sxy = compensated_sum(x.iter().enumerate().map(|(i, &xi)| (i as f64 - im) * (xi - xm)));
    let sxx = compensated_sum((0..n).map(|i| (i as f64 - im) * (i as f64 - im)));
    let slope = sxy / sxx;
    let dev: Vec<f64> = (0..n).map(|i| (x[i] - (xm + slope * (i as f64 - im))).abs()).collect();
    let excess: Vec<f64> = (0..n).map(|i| dev[i] - (0.5 * q[i] + X_UNIFORM_RTOL * slope.abs())).collect();
    // the first of the worst points, as numpy's argmax
    let worst = (1..n).fold(0, |w, i| if excess[i] > excess[w] { i } else { w });
    if slope == 0.0 || excess[worst] > 0.0 {
        let steps = x.windows(2).map(|w| w[1] - w[0]);
        let lo = steps.clone().fold(f64::INFINITY, f64::min);
        let hi = steps.clone().fold(f64::NEG_INFINITY, f64::max);
        let mut sorted: Vec<f64> = steps.collect();
        sorted.sort_by(f64::total_cmp);
        let m = sorted.len();
        let median = if m % 2 == 1 { sorted[m / 2] } else { 0.5 * (sorted[m / 2 - 1] + sorted[m / 2]) };
        let u = unit.replace(" (assumed)", "");
        let s = 1.0 / factor;
        return Err(fail(format!(
            "x column not uniform: step varies from {} to {} {u} (median {}); line {} is {} {u} \
             off the fitted grid, more than half its print resolution plus {} % of a step",
            format_g(lo * s, 6),
            format_g(hi * s, 6),
            format_g(median * s, 6),
            linenos[worst],
            format_g(dev[worst] * s, 3),
            format_g(100.0 * X_UNIFORM_RTOL, 6),
        )));
    }
    let max_deviation = dev.iter().copied().fold(0.0, f64::max);
    let x0 = xm - slope * im;
    Ok(if slope < 0.0 {
        UniformX { dx: -slope, x0: x0 + slope * (n - 1) as f64, max_deviation, reversed: true }
    } else {
        UniformX { dx: slope, x0, max_deviation, reversed: false }
    })
}

/// Σ x by Neumaier's compensated summation: the sums of the fit of a long x column without
/// the O(n·ε) drift of a running sum (Σ(i − ī)² of 10⁶ points passes 2⁵³).
fn compensated_sum(x: impl Iterator<Item = f64>) -> f64 {
    let (mut sum, mut c) = (0.0f64, 0.0f64);
    for v in x {
        let t = sum + v;
        c += if sum.abs() >= v.abs() { (sum - t) + v } else { (v - t) + sum };
        sum = t;
    }
    sum + c
}

/// What [`read`] takes besides the file: the arguments of `load_scan` that text reads.
#[derive(Debug, Clone, Default)]
pub struct TextOptions {
    /// Lines to pass over before looking for the header and data.
    pub skip_rows: usize,
    /// The field delimiter; None to detect; blank or `"whitespace"` for runs of blanks.
    pub delimiter: Option<String>,
    /// Dropout tokens besides [`tokens::NAN_TOKENS`].
    pub nan_tokens: Vec<String>,
    /// `length_unit=` (as given, stripped) and its metres per unit.
    pub length_unit: Option<(String, f64)>,
    /// Which columns hold x and z.
    pub columns: Option<Columns>,
    /// Stored values meaning "no measurement", compared before scaling.
    pub dropout_values: Vec<f64>,
    /// `dx=` was given (a header spacing is then not looked for).
    pub dx_given: bool,
}

/// Where the spacing of a profile came from.
#[derive(Debug, Clone, PartialEq)]
pub enum Spacing {
    /// Fitted to the x column.
    XColumn(UniformX),
    /// A header line.
    Header(HeaderSpacing),
    /// Neither: the caller's `dx=`.
    Given,
}

/// A profile read from text, with what the file said.
#[derive(Debug, Clone, PartialEq)]
pub struct TextProfile {
    /// Heights, metres, in the file's order (reversed with a decreasing x); NaN at dropout
    /// tokens and dropout values; ±inf as written.
    pub z: Vec<f64>,
    /// The spacing.
    pub spacing: Spacing,
    /// Key/value lines of the header, in order.
    pub header: Vec<(String, String)>,
    /// The other header lines.
    pub header_lines: Vec<String>,
    /// `"captif"` for the CAPTIF profilometer's layout.
    pub dialect: Option<&'static str>,
    /// The delimiter; None for whitespace.
    pub delimiter: Option<String>,
    /// Decimal commas were read.
    pub decimal_comma: bool,
    /// The names of the kept columns.
    pub columns: Option<Vec<String>>,
    /// Data rows.
    pub n_rows: usize,
    /// Dropout token → count in the z column, in the order of first appearance.
    pub nan_tokens_found: Vec<(String, usize)>,
    /// Name of the z column.
    pub z_column: Option<String>,
    /// Unit of the heights (`"mm"`; `"m (assumed)"` when neither the file nor the caller
    /// gave one).
    pub z_unit: String,
    /// Name of the x column, if it has one.
    pub x_column: Option<String>,
    /// Unit of the x column.
    pub x_unit: Option<String>,
}

/// (metres per unit, unit name) where the file states no unit: `length_unit=`, else metres
/// (assumed).
fn assumed_unit(length_unit: Option<(&str, f64)>) -> (f64, String) {
    length_unit.map_or((1.0, "m (assumed)".to_string()), |(u, f)| (f, u.to_string()))
}

fn column_unit(name: Option<&str>, length_unit: Option<(&str, f64)>) -> Result<(f64, String)> {
    if let Some(name) = name {
        if let (Some(stated), _) = name_unit(name) {
            let f = units::lookup(&stated).ok_or_else(|| {
                fail(format!("unknown length unit {} in column {}", repr(&stated), repr(name)))
            })?;
            if let Some((given, g)) = length_unit {
                if g != f {
                    return Err(fail(format!(
                        "length_unit={} but column {} states {}",
                        repr(given),
                        repr(name),
                        repr(&stated)
                    )));
                }
            }
            return Ok((f, stated));
        }
    }
    Ok(assumed_unit(length_unit))
}

/// Whether the file is binary: a NUL byte, or more than 1 % control characters (other than
/// tab, line feed, form feed and carriage return) in its first 64 KiB.
pub fn is_binary(data: &[u8]) -> bool {
    let head = &data[..data.len().min(65536)];
    let control = head.iter().filter(|&&b| b < 32 && ![9, 10, 12, 13].contains(&b)).count();
    head.contains(&0) || control as f64 > 0.01 * head.len() as f64
}

/// Reads a profile from delimited text (the rules of `load_scan`: a header of any lines,
/// rows of numbers with dropout tokens, one column of heights or x and z).
///
/// # Errors
/// [`Error::InvalidData`] with the reason (`"no rows of numbers found (not a scan)"`,
/// `"line 12: 'abc' in column 'Depth (mm)' is neither a number nor a dropout token"`,
/// `"x column not uniform: ..."`, ...); [`Error::InvalidParameter`] for `columns` naming one
/// column as x and z.
pub fn read(data: &[u8], opts: &TextOptions) -> Result<TextProfile> {
    if is_binary(data) {
        return Err(fail("not a scan: a binary file (not .npy, .npz, .x3p or text)"));
    }
    let text = tokens::decode(data);
    let lines = tokens::split_lines(&text);
    let skip = opts.skip_rows.min(lines.len());
    let (skipped, body) = lines.split_at(skip);
    if !body.iter().any(|l| !strip(l).is_empty()) {
        return Err(fail("no rows of numbers found (the file is blank)"));
    }
    let nan = NanSet::new(&opts.nan_tokens);
    let delim = delimiter(body, opts.delimiter.as_deref(), &nan);
    let dc = decimal_comma(body, delim, &nan);
    let skip = opts.skip_rows;
    let (first, n_fields) = data_start(body, delim, &nan, dc, skip)?;
    let header: Vec<&str> = skipped.iter().chain(&body[..first]).copied().collect();
    let (block, linenos) = data_block(body, first, delim, n_fields, skip)?;
    // drop columns that are empty on every row (a trailing delimiter)
    let keep: Vec<usize> = (0..n_fields).filter(|&c| block[c].iter().any(|f| !f.is_empty())).collect();
    if keep.is_empty() {
        return Err(fail("no rows of numbers found (every field is empty)"));
    }
    let (names, n_pair_lines) = column_names(&header, delim, n_fields, &keep);
    let columns: Vec<&Vec<&str>> = keep.iter().map(|&c| &block[c]).collect();
    let (header_kv, header_lines) = header_pairs(&header[..n_pair_lines], delim);
    let (xi, zi) = pick_columns(opts.columns.as_ref(), names.as_deref(), keep.len())?;
    let name = |c: usize| names.as_ref().map(|n| n[c].as_str());
    let convert = |c: usize| {
        tokens::to_floats(columns[c], &nan, dc).map_err(|tokens::BadToken(k)| {
            let label = name(c).map_or_else(|| c.to_string(), str::to_string);
            fail(format!(
                "line {}: {} in column {} is neither a number nor a dropout token",
                linenos[k],
                repr(columns[c][k]),
                repr(&label)
            ))
        })
    };
    for c in (0..keep.len()).filter(|&c| Some(c) != xi && c != zi) {
        convert(c)?; // every row must be a row of numbers
    }
    let (zraw, znan) = convert(zi)?;
    let mut nan_tokens_found: Vec<(String, usize)> = Vec::new();
    for (tok, _) in columns[zi].iter().zip(&znan).filter(|(_, &d)| d) {
        match nan_tokens_found.iter_mut().find(|(t, _)| t == tok) {
            Some(e) => e.1 += 1,
            None => nan_tokens_found.push(((*tok).to_string(), 1)),
        }
    }
    let length_unit = opts.length_unit.as_ref().map(|(u, f)| (u.as_str(), *f));
    let (zf, z_unit) = column_unit(name(zi), length_unit)?;
    let scale = to_metres(zf);
    let mut z: Vec<f64> =
        zraw.iter().map(|&v| if opts.dropout_values.contains(&v) { f64::NAN } else { scale(v) }).collect();
    let captif = header.iter().any(|l| DATA_MARKER.is_match(strip(l)) && l.contains('*'));
    let dialect = (captif
        && names.as_ref().is_some_and(|n| n.iter().any(|s| s.to_lowercase().contains("depth"))))
    .then_some("captif");
    let (spacing, x_unit) = match xi {
        Some(xi) => {
            let (xraw, xnan) = convert(xi)?;
            if let Some(k) = xnan.iter().position(|&d| d) {
                return Err(fail(format!(
                    "x column has {} missing value(s), the first at line {}: every row needs its x",
                    xnan.iter().filter(|&&d| d).count(),
                    linenos[k]
                )));
            }
            if let Some(k) = xraw.iter().position(|v| !v.is_finite()) {
                return Err(fail(format!(
                    "line {}: x is {}, not a finite number",
                    linenos[k],
                    repr(columns[xi][k])
                )));
            }
            let (xf, unit) = column_unit(name(xi), length_unit)?;
            let s = to_metres(xf);
            let x: Vec<f64> = xraw.iter().map(|&v| s(v)).collect();
            let q: Vec<f64> = resolutions(columns[xi]).into_iter().map(s).collect();
            let fit = uniform_x(&x, &q, &linenos, &unit, xf)?;
            if fit.reversed {
                z.reverse();
            }
            (Spacing::XColumn(fit), Some(unit))
        }
        None if opts.dx_given => (Spacing::Given, None),
        None => match spacing_from_header(&header_kv, length_unit)? {
            Some(h) => (Spacing::Header(h), None),
            None => {
                let what = name(zi).map_or("one column".to_string(), |n| format!("column {}", repr(n)));
                return Err(fail(format!(
                    "heights only ({what}) and no spacing in the file: pass dx= (metres)"
                )));
            }
        },
    };
    Ok(TextProfile {
        z,
        spacing,
        header: header_kv,
        header_lines,
        dialect,
        delimiter: delim.map(str::to_string),
        decimal_comma: dc,
        x_column: xi.and_then(|c| name(c).map(str::to_string)),
        z_column: name(zi).map(str::to_string),
        columns: names.clone(),
        n_rows: linenos.len(),
        nan_tokens_found,
        z_unit,
        x_unit,
    })
}

/// What the file said, as the `metadata` of a `Scan` (`format`, `header`, `header_lines`,
/// `dialect`, `delimiter`, `decimal`, `columns`, `n_rows`, `nan_tokens_found`, `z_column`,
/// `z_sign`, `x_column`, `x_reversed`, `x0`, `x_max_deviation`, `dx_from_header`, `units`,
/// `z_points`).
pub fn metadata(p: &TextProfile) -> Entries {
    let pairs = |kv: &[(String, String)]| {
        Meta::Map(kv.iter().map(|(k, v)| (k.clone(), Meta::from(v.as_str()))).collect())
    };
    let mut m = Entries::default();
    m.set("format", "text");
    m.set("header", pairs(&p.header));
    if !p.header_lines.is_empty() {
        m.set("header_lines", p.header_lines.clone());
    }
    if let Some(d) = p.dialect {
        m.set("dialect", d);
    }
    m.set("delimiter", p.delimiter.as_deref().unwrap_or("whitespace"));
    if p.decimal_comma {
        m.set("decimal", ",");
    }
    m.set("columns", p.columns.clone());
    m.set("n_rows", p.n_rows);
    m.set(
        "nan_tokens_found",
        Meta::Map(p.nan_tokens_found.iter().map(|(t, n)| (t.clone(), Meta::from(*n))).collect()),
    );
    if let Some(z) = &p.z_column {
        m.set("z_column", z.as_str());
        if z.to_lowercase().contains("depth") {
            m.set(
                "z_sign",
                if p.dialect == Some("captif") {
                    "kept as in the file: the 'Depth' column is a height, positive up (CAPTIF's own \
                     reader, captif-slp, reads it as relative_height_mm; its reference plates read > 30 mm)"
                } else {
                    "kept as in the file ('depth' column); pass flip_z=True if it grows downward"
                },
            );
        }
    }
    let mut units = Entries::default();
    units.set("z", p.z_unit.as_str());
    match &p.spacing {
        Spacing::XColumn(fit) => {
            units.set("x", p.x_unit.clone());
            if let Some(x) = &p.x_column {
                m.set("x_column", x.as_str());
            }
            if fit.reversed {
                m.set("x_reversed", true);
            }
            m.set("x0", fit.x0);
            m.set("x_max_deviation", fit.max_deviation);
        }
        Spacing::Header(h) => {
            m.set("dx_from_header", h.key.as_str());
            units.set("dx", h.unit.as_str());
        }
        Spacing::Given => {}
    }
    m.set("units", units);
    m.set("z_points", p.z.len());
    m
}

#[cfg(test)]
#[path = "tests/text.rs"]
mod tests;
