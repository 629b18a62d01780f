//! The tokenizer shared by the readers of delimited text (road profiles and DMA tables).
//!
//! One home for what both readers decide about a field: how a file's bytes become text (UTF-8,
//! with or without a byte-order mark, else Latin-1 as old Windows instruments write µ), which
//! tokens mean "no value" ([`NAN_TOKENS`]), and what is a number. The rules are Python's, so
//! that a file reads the same as with the standard library: a number is what `float()` reads
//! (with a decimal comma where the reader found one), lines end where `str.splitlines` ends
//! them, blanks are what `str.strip` and `str.split` take for blank, and messages quote a token
//! as `repr` does.

use std::borrow::Cow;
use std::collections::HashSet;
use std::sync::LazyLock;

use regex::Regex;

/// Tokens read as a dropout (NaN), compared case-insensitively after stripping blanks. The
/// CAPTIF profilometer files write `NaN`; the others are what spreadsheets, loggers and
/// profilometer software write for a missing value.
pub const NAN_TOKENS: [&str; 22] = [
    "", "nan", "+nan", "-nan", "na", "n/a", "#n/a", "nd", "null", "none", "missing", "invalid", "dropout",
    "?", "-", "--", "---", "*", "**", "***", "****", "*****",
];

/// The text of a file: UTF-8 (a byte-order mark dropped), else Latin-1 (µ as 0xB5 in old
/// Windows files).
pub fn decode(data: &[u8]) -> Cow<'_, str> {
    let body = data.strip_prefix(b"\xef\xbb\xbf").unwrap_or(data);
    match std::str::from_utf8(body) {
        Ok(s) => Cow::Borrowed(s),
        Err(_) => Cow::Owned(data.iter().map(|&b| char::from(b)).collect()),
    }
}

/// A blank as Python's `str.isspace` has it: Unicode's White_Space and the information
/// separators U+001C–U+001F.
pub fn is_blank(c: char) -> bool {
    c.is_whitespace() || ('\u{1c}'..='\u{1f}').contains(&c)
}

/// `s.strip()`.
pub fn strip(s: &str) -> &str {
    // ASCII blanks byte by byte (the common case); a non-ASCII end falls back to chars
    let ascii_blank = |c: &u8| matches!(c, b' ' | b'\t'..=b'\r' | 0x1c..=0x1f);
    let b = s.as_bytes();
    let i = b.iter().position(|c| !ascii_blank(c)).unwrap_or(b.len());
    let j = b.iter().rposition(|c| !ascii_blank(c)).map_or(i, |j| j + 1);
    let t = &s[i..j];
    let ends = [t.as_bytes().first(), t.as_bytes().last()];
    if ends.iter().any(|c| c.is_some_and(|&c| c >= 0x80)) {
        t.trim_matches(is_blank)
    } else {
        t
    }
}

/// `s.split()`: the runs of non-blank characters.
pub fn split_blank(s: &str) -> impl Iterator<Item = &str> {
    s.split(is_blank).filter(|f| !f.is_empty())
}

/// `text.splitlines()`: lines end at `\n`, `\r`, `\r\n`, `\v`, `\f`, U+001C–U+001E, U+0085,
/// U+2028 and U+2029, which are not part of the lines.
pub fn split_lines(text: &str) -> Vec<&str> {
    // byte by byte: the ends are ASCII bytes or start with the lead bytes 0xC2 (U+0085) and
    // 0xE2 (U+2028, U+2029), which no continuation byte equals
    let b = text.as_bytes();
    let mut lines = Vec::new();
    let (mut start, mut i) = (0, 0);
    while i < b.len() {
        let width = match b[i] {
            b'\n' | 0x0b | 0x0c | 0x1c..=0x1e => 1,
            b'\r' if b.get(i + 1) == Some(&b'\n') => 2,
            b'\r' => 1,
            0xc2 if b.get(i + 1) == Some(&0x85) => 2,
            0xe2 if b.get(i + 1) == Some(&0x80) && matches!(b.get(i + 2), Some(0xa8 | 0xa9)) => 3,
            _ => 0,
        };
        if width == 0 {
            i += 1;
        } else {
            lines.push(&text[start..i]);
            i += width;
            start = i;
        }
    }
    if start < b.len() {
        lines.push(&text[start..]);
    }
    lines
}

/// The number Python's `float()` reads from a stripped token, or None.
///
/// Rust's `f64` grammar is Python's for ASCII (signs, `inf`/`infinity`/`nan` in any case,
/// `1.`, `.5`, exponents; both round correctly); Python also allows one `_` between two
/// digits (PEP 515), removed here before parsing, and reads any script's decimal digits
/// (`"١٫٥"` is not a number, `"١.٥"` is 1.5).
pub fn parse_float(tok: &str) -> Option<f64> {
    if !tok.is_ascii() {
        let ascii: String = tok.chars().map(|c| ascii_digit(c).unwrap_or(c)).collect();
        return if ascii.is_ascii() { parse_float(&ascii) } else { None };
    }
    if !tok.contains('_') {
        return tok.parse().ok();
    }
    let b = tok.as_bytes();
    let digit = |k: usize| b.get(k).is_some_and(u8::is_ascii_digit);
    let grouped = (0..b.len()).all(|k| b[k] != b'_' || (k > 0 && digit(k - 1) && digit(k + 1)));
    if grouped {
        tok.replace('_', "").parse().ok()
    } else {
        None
    }
}

static DECIMAL_DIGIT: LazyLock<Regex> = LazyLock::new(|| super::pattern(r"^\p{Nd}$"));
static NOT_PRINTABLE: LazyLock<Regex> = LazyLock::new(|| super::pattern(r"^[\p{C}\p{Z}]$"));

fn is_char(re: &Regex, c: char) -> bool {
    re.is_match(c.encode_utf8(&mut [0; 4]))
}

/// The ASCII digit of a decimal digit of any script (general category Nd), as Python's
/// `float` and `int` read it. Unicode lays out every script's digits as ten consecutive code
/// points 0–9 (a stability policy), runs of several scripts' digits adjoining, so a digit's
/// value is its distance from the start of its run, modulo 10.
fn ascii_digit(c: char) -> Option<char> {
    if c.is_ascii() || !is_char(&DECIMAL_DIGIT, c) {
        return None;
    }
    let mut start = u32::from(c);
    while let Some(p) = start.checked_sub(1).and_then(char::from_u32).filter(|&p| is_char(&DECIMAL_DIGIT, p))
    {
        start = u32::from(p);
    }
    char::from_digit((u32::from(c) - start) % 10, 10)
}

/// What a field is.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Kind {
    /// A number (`float()` reads it).
    Number,
    /// A dropout token.
    Dropout,
    /// Anything else.
    Other,
}

/// The dropout tokens of a reader: [`NAN_TOKENS`] and the caller's own, lower case.
#[derive(Debug, Clone)]
pub struct NanSet {
    set: HashSet<String>,
    /// The longest token, in characters: longer fields need no lookup.
    longest: usize,
    /// The tokens that are not spellings of NaN but that `float()` reads (with a decimal
    /// comma or without), such as a caller's `"-9999"`: without them a field that parses is
    /// a number unless it reads NaN.
    numeric: bool,
}

impl NanSet {
    /// [`NAN_TOKENS`] and `extra` (stripped, lower case).
    pub fn new<S: AsRef<str>>(extra: &[S]) -> Self {
        let set: HashSet<String> = NAN_TOKENS
            .iter()
            .map(|t| (*t).to_string())
            .chain(extra.iter().map(|t| strip(t.as_ref()).to_lowercase()))
            .collect();
        let longest = set.iter().map(|t| t.chars().count()).max().unwrap_or(0);
        let numeric = set.iter().any(|t| {
            let number = |s: &str| parse_float(s).is_some_and(|v| !v.is_nan());
            number(t) || number(&t.replace(',', "."))
        });
        NanSet { set, longest, numeric }
    }

    /// Whether `tok` (stripped) is a dropout token, case-insensitively.
    pub fn contains(&self, tok: &str) -> bool {
        // lower-casing never shortens a string in characters
        if tok.len() > self.longest && tok.chars().count() > self.longest {
            return false;
        }
        if tok.is_ascii() && tok.len() <= 64 {
            let mut buf = [0u8; 64];
            let low = &mut buf[..tok.len()];
            low.copy_from_slice(tok.as_bytes());
            low.make_ascii_lowercase();
            return std::str::from_utf8(low).is_ok_and(|s| self.set.contains(s));
        }
        self.set.contains(&tok.to_lowercase())
    }

    /// The value of a field: `Some((value, is a dropout token))`, NaN for a dropout token;
    /// None for a field that is neither a number nor a dropout token.
    pub fn value(&self, tok: &str, decimal_comma: bool) -> Option<(f64, bool)> {
        let parsed = if decimal_comma && tok.contains(',') {
            parse_float(&tok.replace(',', "."))
        } else {
            parse_float(tok)
        };
        match parsed {
            // only a NaN spelling or a caller's numeric token can be a dropout that parses
            Some(v) if !self.numeric && !v.is_nan() => Some((v, false)),
            Some(v) => Some(if self.contains(tok) { (f64::NAN, true) } else { (v, false) }),
            None => self.contains(tok).then_some((f64::NAN, true)),
        }
    }

    /// What `tok` (stripped) is.
    pub fn classify(&self, tok: &str, decimal_comma: bool) -> Kind {
        match self.value(tok, decimal_comma) {
            Some((_, true)) => Kind::Dropout,
            Some((_, false)) => Kind::Number,
            None => Kind::Other,
        }
    }
}

/// A field that is neither a number nor a dropout token: its index in its column.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct BadToken(pub usize);

/// The values of a column of stripped fields, NaN for a dropout token, and which fields were
/// dropout tokens; the index of the first field that is neither.
pub fn to_floats(
    tokens: &[&str],
    nan: &NanSet,
    decimal_comma: bool,
) -> Result<(Vec<f64>, Vec<bool>), BadToken> {
    let mut values = Vec::with_capacity(tokens.len());
    let mut dropout = Vec::with_capacity(tokens.len());
    for (k, tok) in tokens.iter().enumerate() {
        let (v, d) = nan.value(tok, decimal_comma).ok_or(BadToken(k))?;
        values.push(v);
        dropout.push(d);
    }
    Ok((values, dropout))
}

/// Python's `repr` of a string, for quoting a field or a line in a message.
pub fn repr(s: &str) -> String {
    let quote = if s.contains('\'') && !s.contains('"') { '"' } else { '\'' };
    let mut out = String::with_capacity(s.len() + 2);
    out.push(quote);
    for c in s.chars() {
        match c {
            '\\' => out.push_str("\\\\"),
            '\t' => out.push_str("\\t"),
            '\n' => out.push_str("\\n"),
            '\r' => out.push_str("\\r"),
            c if c == quote => {
                out.push('\\');
                out.push(c);
            }
            // Python escapes what str.isprintable refuses: categories C and Z but the space
            c if c != ' ' && (c.is_control() || !c.is_ascii() && is_char(&NOT_PRINTABLE, c)) => {
                let code = u32::from(c);
                out.push_str(&match code {
                    0..=0xff => format!("\\x{code:02x}"),
                    0x100..=0xffff => format!("\\u{code:04x}"),
                    _ => format!("\\U{code:08x}"),
                });
            }
            c => out.push(c),
        }
    }
    out.push(quote);
    out
}

/// Python's `str` of a non-finite float.
fn non_finite(v: f64) -> &'static str {
    if v.is_nan() {
        "nan"
    } else if v > 0.0 {
        "inf"
    } else {
        "-inf"
    }
}

/// Scientific notation as Python writes it: `1.5e+08`, `1e-05`.
fn scientific(mantissa: &str, exp: i32) -> String {
    format!("{mantissa}e{}{:02}", if exp < 0 { '-' } else { '+' }, exp.abs())
}

/// Python's `repr` of a float (`1.0`, `1e-05`, `nan`, `-inf`), for values in messages.
pub fn float_repr(v: f64) -> String {
    if !v.is_finite() {
        return non_finite(v).into();
    }
    let sci = format!("{v:e}"); // the shortest digits that read back, as Python's repr
    let (mantissa, exp) = sci.split_once('e').expect("exponent");
    let exp: i32 = exp.parse().expect("exponent digits");
    if (-4..16).contains(&exp) {
        let s = format!("{v}");
        if s.contains('.') {
            s
        } else {
            format!("{s}.0")
        }
    } else {
        scientific(mantissa, exp)
    }
}

/// Python's `format(v, ".{precision}g")`.
pub fn format_g(v: f64, precision: usize) -> String {
    if !v.is_finite() {
        return non_finite(v).into();
    }
    let p = precision.max(1);
    let sci = format!("{:.*e}", p - 1, v);
    let (mantissa, exp) = sci.split_once('e').expect("exponent");
    let exp: i32 = exp.parse().expect("exponent digits");
    let trim = |s: &str| {
        if s.contains('.') {
            s.trim_end_matches('0').trim_end_matches('.').to_string()
        } else {
            s.to_string()
        }
    };
    if exp < -4 || exp >= i32::try_from(p).unwrap_or(i32::MAX) {
        scientific(&trim(mantissa), exp)
    } else {
        let decimals = usize::try_from(i32::try_from(p).unwrap_or(0) - 1 - exp).unwrap_or(0);
        trim(&format!("{v:.decimals$}"))
    }
}

/// The first `n` characters of `s` (Python's `s[:n]`).
pub fn head(s: &str, n: usize) -> &str {
    s.char_indices().nth(n).map_or(s, |(i, _)| &s[..i])
}

#[cfg(test)]
#[path = "tests/tokens.rs"]
mod tests;
