//! Length units of scans: the names understood, the unit a column name states, and the
//! scaling of values in a file's unit to metres.

use std::sync::LazyLock;

use regex::Regex;

/// Length units understood in column names, headers and `length_unit=`, in metres
/// (names compared after stripping blanks, case-insensitively).
pub const LENGTH_UNITS: [(&str, f64); 26] = [
    ("m", 1.0),
    ("metre", 1.0),
    ("meter", 1.0),
    ("metres", 1.0),
    ("meters", 1.0),
    ("cm", 1e-2),
    ("mm", 1e-3),
    ("millimetre", 1e-3),
    ("millimeter", 1e-3),
    ("millimetres", 1e-3),
    ("millimeters", 1e-3),
    ("um", 1e-6),
    ("\u{b5}m", 1e-6),  // micro sign
    ("\u{3bc}m", 1e-6), // Greek small letter mu
    ("micron", 1e-6),
    ("microns", 1e-6),
    ("micrometre", 1e-6),
    ("micrometer", 1e-6),
    ("micrometres", 1e-6),
    ("micrometers", 1e-6),
    ("nm", 1e-9),
    ("nanometre", 1e-9),
    ("nanometer", 1e-9),
    ("in", 0.0254),
    ("inch", 0.0254),
    ("inches", 0.0254),
];

/// Heights taken as metres (no unit found or given) with a standard deviation above this
/// are warned about: no road texture is 10 cm rms, so the file is probably in mm or µm.
pub const ASSUMED_METRES_WARN_STD: f64 = 0.1;

/// Metres per `unit`, or None for a name not in [`LENGTH_UNITS`].
pub fn lookup(unit: &str) -> Option<f64> {
    let key = super::tokens::strip(unit).to_lowercase();
    LENGTH_UNITS.iter().find(|(name, _)| *name == key).map(|&(_, f)| f)
}

/// The map of values in a unit of `factor` metres to metres: a division by 1/factor when
/// that is an integer (mm → / 1000, µm → / 1e6), so that a printed 2.5 µm becomes the double
/// nearest to 2.5e-6 m, as if typed in metres; a multiplication otherwise (inches).
pub fn to_metres(factor: f64) -> impl Fn(f64) -> f64 + Copy {
    let inv = 1.0 / factor;
    let r = inv.round();
    let divide = r >= 1.0 && (inv - r).abs() <= 1e-12 * inv;
    move |v| if divide { v / r } else { v * factor }
}

static IN_BRACKETS: LazyLock<Regex> =
    LazyLock::new(|| super::pattern(r"[\(\[\{]\s*([^\)\]\}]*?)\s*[\)\]\}]"));
static AFTER_SLASH: LazyLock<Regex> = LazyLock::new(|| super::pattern(r"/\s*([^\s/]+)\s*$"));
static LIST_SEPARATOR: LazyLock<Regex> = LazyLock::new(|| super::pattern(r"[,;\s]+"));
static WORD_SEPARATOR: LazyLock<Regex> = LazyLock::new(|| super::pattern(r"[\s_]+"));

/// (unit or None, the name without it) of a column name such as `"Depth (mm)"`, `"x [um]"`,
/// `"z/µm"` or `"height_mm"`. An unknown bracketed unit is returned as is; the reader refuses
/// it if the column is used.
pub fn name_unit(name: &str) -> (Option<String>, String) {
    use super::tokens::strip;
    if let Some(c) = IN_BRACKETS.captures_iter(name).last() {
        let whole = c.get(0).expect("group 0");
        let inner = strip(c.get(1).map_or("", |m| m.as_str()));
        let bare = strip(&format!("{}{}", &name[..whole.start()], &name[whole.end()..])).to_string();
        if lookup(inner).is_some() {
            return (Some(inner.to_string()), bare);
        }
        let first = LIST_SEPARATOR.split(inner).next().unwrap_or("");
        if !first.is_empty() && lookup(first).is_some() {
            return (Some(first.to_string()), bare);
        }
        return (Some(inner.to_string()), bare);
    }
    if let Some(c) = AFTER_SLASH.captures(name) {
        let unit = c.get(1).expect("group 1").as_str();
        if lookup(unit).is_some() {
            let at = c.get(0).expect("group 0").start();
            return (Some(unit.to_string()), strip(&name[..at]).to_string());
        }
    }
    let words: Vec<&str> = WORD_SEPARATOR.split(strip(name)).collect();
    let n = words.len();
    if n >= 2 && words[n - 1].to_lowercase() != "in" && lookup(words[n - 1]).is_some() {
        return (Some(words[n - 1].to_string()), words[..n - 1].join(" "));
    }
    if n >= 3 && words[n - 2].to_lowercase() == "in" && lookup(words[n - 1]).is_some() {
        return (Some(words[n - 1].to_string()), words[..n - 2].join(" "));
    }
    (None, strip(name).to_string())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_pattern_compiles() {
        for p in [&IN_BRACKETS, &AFTER_SLASH, &LIST_SEPARATOR, &WORD_SEPARATOR] {
            LazyLock::force(p);
        }
        assert_eq!(name_unit("Depth (mm)"), (Some("mm".to_string()), "Depth".to_string()));
        assert_eq!(name_unit("z/µm").0.as_deref(), Some("µm"));
        assert_eq!(name_unit("height_mm").0.as_deref(), Some("mm"));
        assert_eq!(name_unit("x in um").0.as_deref(), Some("um"));
    }
}
