//! The rows, columns and units of a DMA table: delimited text split into rows, the roles of
//! the columns recognised from a names row, a units row told from data, every value converted
//! to SI (Hz, Pa, °C, strain as a fraction) and checked with the data row it came from.
//!
//! Three layouts are read: a names row and a units row (`f, E_stor, E_loss, T, Set` over
//! `Hz, MPa, MPa, C, -`), plain rows with the columns and units given by the caller (with or
//! without a names row), and the cells of an EPLEXOR `.xls` sheet (read by the Python layer;
//! its numbers arrive as Python's `repr`). The EPLEXOR `Shiftlist` sheet is read by
//! [`shiftlist`], a table of shift factors by [`shift_table`]. Every refusal is an
//! [`Error::InvalidData`] whose reason is the message after the file's name.

use std::sync::LazyLock;

use regex::Regex;

use super::tokens::{self, float_repr, repr, strip, NanSet};
use crate::error::{Error, Result};
use crate::material::shift::ZERO_CELSIUS_IN_KELVIN;
pub use crate::material::units::ModulusKind;

fn fail(reason: impl Into<String>) -> Error {
    Error::data("dma", reason)
}

/// A role a column of a DMA table plays.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Role {
    /// Frequency (Hz or rad/s).
    Frequency,
    /// Storage modulus.
    Storage,
    /// Loss modulus.
    Loss,
    /// Temperature of the point.
    Temperature,
    /// Isotherm (segment) number.
    Isotherm,
    /// Dynamic strain amplitude.
    StrainAmplitude,
}

/// The roles, in the order they are looked for, with the header names (lower case, no blanks,
/// primes as `'`) recognised for each. The first letter of a modulus name (E or G) gives its
/// kind.
pub const ROLES: [(Role, &str, &[&str]); 6] = [
    (Role::Frequency, "frequency", &["f", "freq", "frequency", "omega", "w", "ω", "angularfrequency"]),
    (
        Role::Storage,
        "storage",
        &["e_stor", "estor", "e'", "e_storage", "storage", "g_stor", "gstor", "g'", "g_storage", "e1", "g1"],
    ),
    (
        Role::Loss,
        "loss",
        &["e_loss", "eloss", "e''", "e\"", "loss", "g_loss", "gloss", "g''", "g\"", "e2", "g2"],
    ),
    (Role::Temperature, "temperature", &["t", "temp", "temperature"]),
    (Role::Isotherm, "isotherm", &["set", "isotherm", "segment"]),
    (
        Role::StrainAmplitude,
        "strain_amplitude",
        &["straindyn", "strain_dyn", "strainamplitude", "strain_amplitude"],
    ),
];

impl Role {
    /// The role of a name (`"storage"`), as `columns=` and `units=` spell it.
    pub fn from_name(name: &str) -> Option<Role> {
        ROLES.iter().find(|r| r.1 == name).map(|r| r.0)
    }

    /// The role's name.
    pub fn name(self) -> &'static str {
        ROLES.iter().find(|r| r.0 == self).map_or("", |r| r.1)
    }

    fn headers(self) -> &'static [&'static str] {
        ROLES.iter().find(|r| r.0 == self).map_or(&[], |r| r.2)
    }

    fn quantities(self) -> &'static [Quantity] {
        match self {
            Role::Frequency => &[Quantity::Frequency, Quantity::Angular],
            Role::Storage | Role::Loss => &[Quantity::Modulus],
            Role::Temperature => &[Quantity::Temperature],
            Role::Isotherm => &[Quantity::Dimensionless],
            Role::StrainAmplitude => &[Quantity::Fraction, Quantity::Dimensionless],
        }
    }
}

/// What a unit measures.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Quantity {
    Frequency,
    Angular,
    Modulus,
    Temperature,
    Fraction,
    Dimensionless,
}

impl Quantity {
    fn name(self) -> &'static str {
        match self {
            Quantity::Frequency => "frequency",
            Quantity::Angular => "angular",
            Quantity::Modulus => "modulus",
            Quantity::Temperature => "temperature",
            Quantity::Fraction => "fraction",
            Quantity::Dimensionless => "dimensionless",
        }
    }
}

/// Unit names (lower case, no blanks) → (quantity, factor, offset): SI = factor·x + offset.
const UNITS: [(&str, Quantity, f64, f64); 17] = [
    ("hz", Quantity::Frequency, 1.0, 0.0),
    ("1/s", Quantity::Frequency, 1.0, 0.0),
    ("khz", Quantity::Frequency, 1e3, 0.0),
    ("rad/s", Quantity::Angular, 1.0, 0.0),
    ("pa", Quantity::Modulus, 1.0, 0.0),
    ("kpa", Quantity::Modulus, 1e3, 0.0),
    ("mpa", Quantity::Modulus, 1e6, 0.0),
    ("gpa", Quantity::Modulus, 1e9, 0.0),
    ("n/mm2", Quantity::Modulus, 1e6, 0.0),
    ("n/mm^2", Quantity::Modulus, 1e6, 0.0),
    ("c", Quantity::Temperature, 1.0, 0.0),
    ("°c", Quantity::Temperature, 1.0, 0.0),
    ("degc", Quantity::Temperature, 1.0, 0.0),
    ("k", Quantity::Temperature, 1.0, -ZERO_CELSIUS_IN_KELVIN),
    ("%", Quantity::Fraction, 1e-2, 0.0),
    ("-", Quantity::Dimensionless, 1.0, 0.0),
    ("", Quantity::Dimensionless, 1.0, 0.0),
];

/// A header name or unit compared: lower case, no blanks, primes as `'`.
fn norm(name: &str) -> String {
    let s: String = strip(name)
        .to_lowercase()
        .replace('′', "'")
        .replace('″', "''")
        .replace('’', "'")
        .chars()
        .filter(|&c| !tokens::is_blank(c))
        .collect();
    s.replace("stat.", "stat").replace("dyn.", "dyn")
}

/// A cell that reads as a number (a comma read as a decimal mark): how a names or units row
/// is told from a data row.
fn is_number(cell: &str) -> bool {
    let s = strip(cell);
    tokens::parse_float(&s.replace(',', ".")).is_some()
}

static DECIMAL_COMMA: LazyLock<Regex> = LazyLock::new(|| super::pattern(r"^\s*-?\d+,\d+([eE][-+]?\d+)?\s*$"));

/// The rows of a DMA text file (blank lines and `#` comments dropped, cells stripped) and
/// whether its numbers have decimal commas. The delimiter is `delimiter`, else `;`, tab or
/// `,` if on each of the first five lines (in that order), else runs of blanks; quoted cells
/// follow the CSV rules (Python's `csv` module, as Excel writes). Decimal commas are read
/// only with `;` or tab, when one of the first 50 rows holds a cell such as `1,25`.
///
/// # Errors
/// [`Error::InvalidData`] for a file without data; [`Error::InvalidParameter`] for a
/// `delimiter` that is not one ASCII character.
pub fn read_rows(data: &[u8], delimiter: Option<&str>) -> Result<(Vec<Vec<String>>, bool)> {
    let mut text = tokens::decode(data);
    let delim = match delimiter {
        Some(d) if d.len() == 1 => Some(d.as_bytes()[0]),
        Some(d) if d.chars().count() == 1 => {
            // the CSV reader splits at a byte: a non-ASCII delimiter becomes a control
            // character the text does not hold
            let free = |b: &u8| !text.as_bytes().contains(b) && ![9, 10, 11, 12, 13].contains(b);
            let b = (1u8..32).rev().find(free).ok_or_else(|| {
                fail(format!("a delimiter {} in a file that holds every control character", repr(d)))
            })?;
            text = text.replace(d, &char::from(b).to_string()).into();
            Some(b)
        }
        Some(d) => return Err(Error::parameter("delimiter", repr(d), "one character (or None to detect)")),
        None => None,
    };
    let lines: Vec<&str> = tokens::split_lines(&text)
        .into_iter()
        .filter(|l| !strip(l).is_empty() && !l.trim_start_matches(tokens::is_blank).starts_with('#'))
        .collect();
    if lines.is_empty() {
        return Err(fail("no data (empty file)"));
    }
    let delim = delim.or_else(|| {
        [b';', b'\t', b','].into_iter().find(|&d| lines.iter().take(5).all(|l| l.as_bytes().contains(&d)))
    });
    let rows: Vec<Vec<String>> = match delim {
        None => lines.iter().map(|l| tokens::split_blank(l).map(str::to_string).collect()).collect(),
        Some(d) => {
            let joined = lines.join("\n");
            let mut reader = csv::ReaderBuilder::new()
                .delimiter(d)
                .has_headers(false)
                .flexible(true)
                .from_reader(joined.as_bytes());
            let mut rows = Vec::with_capacity(lines.len());
            for record in reader.records() {
                let record = record.map_err(|e| fail(format!("not readable as CSV: {e}")))?;
                rows.push(record.iter().map(|c| strip(c).to_string()).collect());
            }
            rows
        }
    };
    let decimal_comma = matches!(delim, Some(b';' | b'\t'))
        && rows.iter().take(50).flatten().any(|c| DECIMAL_COMMA.is_match(c));
    Ok((rows, decimal_comma))
}

/// A column chosen by the caller: its index or its header name.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum ColumnRef {
    /// 0-based index.
    Index(i64),
    /// Header name (compared as written, or normalised).
    Name(String),
}

/// What the caller says about a DMA table: columns and units of roles, the modulus kind.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct DmaSpec {
    /// The column of each role given.
    pub columns: Vec<(Role, ColumnRef)>,
    /// The unit of each role given (overriding the units row).
    pub units: Vec<(Role, String)>,
    /// The kind of the moduli, if given.
    pub modulus: Option<ModulusKind>,
}

impl DmaSpec {
    /// A spec from role names and a modulus name, checked.
    ///
    /// # Errors
    /// [`Error::InvalidParameter`] for an unknown role or modulus kind.
    pub fn new(
        columns: Vec<(String, ColumnRef)>,
        units: Vec<(String, String)>,
        modulus: Option<&str>,
    ) -> Result<Self> {
        const ROLE_NAMES: &str = "some of frequency, storage, loss, temperature, isotherm, strain_amplitude";
        let role = |arg: &'static str, name: &str| {
            Role::from_name(name)
                .ok_or_else(|| Error::parameter(arg, format!("the role {}", repr(name)), ROLE_NAMES))
        };
        let modulus = match modulus {
            None => None,
            Some("tensile") => Some(ModulusKind::Tensile),
            Some("shear") => Some(ModulusKind::Shear),
            Some(m) => return Err(Error::parameter("modulus", repr(m), "\"tensile\" or \"shear\"")),
        };
        Ok(DmaSpec {
            columns: columns
                .into_iter()
                .map(|(r, c)| Ok((role("columns", &r)?, c)))
                .collect::<Result<_>>()?,
            units: units.into_iter().map(|(r, u)| Ok((role("units", &r)?, u))).collect::<Result<_>>()?,
            modulus,
        })
    }
}

/// A DMA table in SI units.
#[derive(Debug, Clone, PartialEq)]
pub struct DmaTable {
    /// Frequencies, Hz.
    pub frequency: Vec<f64>,
    /// Storage moduli, Pa.
    pub storage: Vec<f64>,
    /// Loss moduli, Pa.
    pub loss: Vec<f64>,
    /// Temperatures, °C.
    pub temperature: Option<Vec<f64>>,
    /// Isotherm numbers.
    pub isotherm: Option<Vec<i64>>,
    /// Strain amplitudes, fractions.
    pub strain_amplitude: Option<Vec<f64>>,
    /// The kind of the moduli.
    pub modulus: ModulusKind,
    /// The header name of the column of each role found, in the order of [`ROLES`].
    pub columns: Vec<(Role, String)>,
}

fn unit_of(role: Role, column: &str, unit: &str) -> Result<(Quantity, f64, f64)> {
    let u = norm(unit);
    let u = u.trim_matches(['[', ']', '(', ')']);
    let Some(&(_, q, factor, offset)) = UNITS.iter().find(|e| e.0 == u) else {
        let mut known: Vec<&str> = UNITS.iter().map(|e| e.0).filter(|k| !k.is_empty()).collect();
        known.sort_unstable();
        return Err(fail(format!(
            "column {} ({}): unknown unit {}; known: {}",
            repr(column),
            role.name(),
            repr(unit),
            known.join(", ")
        )));
    };
    if !role.quantities().contains(&q) {
        return Err(fail(format!(
            "column {} ({}): unit {} is a {} unit, not one of {}",
            repr(column),
            role.name(),
            repr(unit),
            q.name(),
            role.name()
        )));
    }
    Ok((q, factor, offset))
}

/// The cells of a column as numbers (a dropout token NaN, refused by [`check_column`]).
fn to_floats(column: &str, cells: &[&str], decimal_comma: bool) -> Result<Vec<f64>> {
    static NAN: LazyLock<NanSet> = LazyLock::new(|| NanSet::new::<&str>(&[]));
    let stripped: Vec<&str> = cells.iter().map(|c| strip(c)).collect();
    tokens::to_floats(&stripped, &NAN, decimal_comma).map(|(v, _)| v).map_err(|tokens::BadToken(k)| {
        fail(format!("column {}, data row {}: {} is not a number", repr(column), k + 1, repr(cells[k])))
    })
}

/// Refuses, naming the column and the data row, a value that is empty, not finite, or
/// outside its role's domain (frequencies and moduli > 0, amplitudes ≥ 0).
fn check_column(role: &str, column: &str, v: &[f64]) -> Result<()> {
    let first = |bad: &dyn Fn(f64) -> bool| v.iter().position(|&x| bad(x));
    let mut found = first(&|x| !x.is_finite()).map(|i| (i, "empty or not finite"));
    if found.is_none() && matches!(role, "frequency" | "storage" | "loss") {
        found = first(&|x| x <= 0.0).map(|i| (i, "not > 0"));
    }
    if found.is_none() && role == "strain_amplitude" {
        found = first(&|x| x < 0.0).map(|i| (i, "negative"));
    }
    match found {
        Some((i, what)) => Err(fail(format!(
            "column {} ({role}), data row {}: value {} is {what}",
            repr(column),
            i + 1,
            float_repr(v[i])
        ))),
        None => Ok(()),
    }
}

/// The columns and units of `rows` (text rows, or an `.xls` sheet's cells as strings) read as
/// a DMA table in SI units.
///
/// The first row names the columns and a second row that is not all numbers gives their
/// units; with every column given by index and a first row of numbers, every row is data.
/// Roles not given are recognised from the names ([`ROLES`]); frequency, storage and loss are
/// required. rad/s is converted to Hz, K to °C, % to a fraction.
///
/// # Errors
/// [`Error::InvalidData`]: no data rows; a required column absent, or two columns that could
/// each play a role; a column given that is not there; a unit unknown, of the wrong kind or
/// missing; a cell that is not a number, empty, not finite or outside its role's domain; a row
/// too short; isotherm numbers that are not whole; a modulus kind the names do not tell.
pub fn table(rows: &[Vec<String>], decimal_comma: bool, spec: &DmaSpec) -> Result<DmaTable> {
    let rows: Vec<&Vec<String>> = rows.iter().filter(|r| r.iter().any(|c| !strip(c).is_empty())).collect();
    if rows.is_empty() {
        return Err(fail("no data"));
    }
    let numbers = |r: &[String]| r.iter().filter(|c| !strip(c).is_empty()).all(|c| is_number(c));
    let headerless = !spec.columns.is_empty()
        && spec.columns.iter().all(|(_, c)| matches!(c, ColumnRef::Index(_)))
        && numbers(rows[0]);
    let (header, unit_row, data): (Vec<String>, Option<Vec<String>>, &[&Vec<String>]) = if headerless {
        ((0..rows[0].len()).map(|i| format!("column {i}")).collect(), None, &rows[..])
    } else {
        let header = rows[0].iter().map(|c| strip(c).to_string()).collect();
        let unit_row = rows
            .get(1)
            .filter(|r| !r.is_empty() && !numbers(r))
            .map(|r| r.iter().map(|c| strip(c).to_string()).collect());
        let skip = if unit_row.is_some() { 2 } else { 1 };
        (header, unit_row, rows.get(skip..).unwrap_or(&[]))
    };
    if data.is_empty() {
        return Err(fail("a header but no data rows"));
    }
    let names_repr = || format!("[{}]", header.iter().map(|h| repr(h)).collect::<Vec<_>>().join(", "));
    let normed: Vec<String> = header.iter().map(|h| norm(h)).collect();
    let mut index: Vec<(Role, usize)> = Vec::new();
    for &(role, name, _) in &ROLES {
        if let Some((_, c)) = spec.columns.iter().find(|(r, _)| *r == role) {
            let i = match c {
                ColumnRef::Index(i) => {
                    usize::try_from(*i).ok().filter(|&i| i < header.len()).ok_or_else(|| {
                        fail(format!("columns[{}] = {i} is outside the {} columns", repr(name), header.len()))
                    })?
                }
                ColumnRef::Name(c) => {
                    header.iter().position(|h| h == c || norm(h) == norm(c)).ok_or_else(|| {
                        fail(format!("no column {} ({name}); the columns are {}", repr(c), names_repr()))
                    })?
                }
            };
            index.push((role, i));
            continue;
        }
        let hits: Vec<usize> =
            (0..normed.len()).filter(|&i| role.headers().contains(&normed[i].as_str())).collect();
        if hits.len() > 1 {
            let names: Vec<String> = hits.iter().map(|&i| repr(&header[i])).collect();
            return Err(fail(format!(
                "columns [{}] could each be the {name}; pass columns={{{}: ...}}",
                names.join(", "),
                repr(name)
            )));
        }
        if let Some(&i) = hits.first() {
            index.push((role, i));
        }
    }
    for role in [Role::Frequency, Role::Storage, Role::Loss] {
        if !index.iter().any(|(r, _)| *r == role) {
            return Err(fail(format!(
                "no {} column among {}; pass columns={{{}: ...}}",
                role.name(),
                names_repr(),
                repr(role.name())
            )));
        }
    }
    let width = index.iter().map(|&(_, i)| i).max().map_or(0, |m| m + 1);
    if let Some(k) = data.iter().position(|r| r.len() < width) {
        return Err(fail(format!(
            "data row {} has {} fields, fewer than the {width} the columns need",
            k + 1,
            data[k].len()
        )));
    }
    let mut values: Vec<(Role, Vec<f64>)> = Vec::new();
    for &(role, i) in &index {
        let name = &header[i];
        let unit = spec
            .units
            .iter()
            .find(|(r, _)| *r == role)
            .map(|(_, u)| u.clone())
            .or_else(|| unit_row.as_ref().and_then(|u| u.get(i).cloned()));
        let needs_unit = matches!(role, Role::Frequency | Role::Storage | Role::Loss | Role::Temperature);
        let unit = match unit {
            Some(u) if !(u.is_empty() && needs_unit) => u,
            _ => {
                return Err(fail(format!(
                    "column {} ({}) has no unit; pass units={{{}: ...}}",
                    repr(name),
                    role.name(),
                    repr(role.name())
                )))
            }
        };
        let (q, factor, offset) = unit_of(role, name, &unit)?;
        let cells: Vec<&str> = data.iter().map(|r| r[i].as_str()).collect();
        let raw = to_floats(name, &cells, decimal_comma)?;
        check_column(role.name(), name, &raw)?;
        let angular = if q == Quantity::Angular { 2.0 * std::f64::consts::PI } else { 1.0 };
        let si: Vec<f64> = raw.iter().map(|&x| (x * factor + offset) / angular).collect();
        if let Some(k) = si.iter().position(|v| !v.is_finite()) {
            return Err(fail(format!(
                "column {} ({}), data row {}: value {} {} is beyond the range of a double in SI units",
                repr(name),
                role.name(),
                k + 1,
                float_repr(raw[k]),
                unit
            )));
        }
        values.push((role, si));
    }
    let column = |role: Role| index.iter().find(|(r, _)| *r == role).map(|&(_, i)| &header[i]);
    let modulus = match spec.modulus {
        Some(m) => m,
        None => {
            let (s, l) = (column(Role::Storage).expect("required"), column(Role::Loss).expect("required"));
            match (norm(s).chars().next(), norm(l).chars().next()) {
                (Some('e'), Some('e')) => ModulusKind::Tensile,
                (Some('g'), Some('g')) => ModulusKind::Shear,
                _ => {
                    return Err(fail(format!(
                        "columns {}, {} do not tell tensile (E) from shear (G); pass \
                         modulus=\"tensile\" or \"shear\"",
                        repr(s),
                        repr(l)
                    )))
                }
            }
        }
    };
    let mut take = |role: Role| values.iter().position(|(r, _)| *r == role).map(|k| values.swap_remove(k).1);
    let isotherm = match take(Role::Isotherm) {
        Some(v) if v.iter().any(|x| *x != x.round() || x.abs() >= 9.2e18) => {
            return Err(fail(format!(
                "column {} (isotherm) must hold whole numbers",
                repr(column(Role::Isotherm).expect("found"))
            )))
        }
        Some(v) => Some(v.iter().map(|&x| x as i64).collect()),
        None => None,
    };
    Ok(DmaTable {
        frequency: take(Role::Frequency).expect("required"),
        storage: take(Role::Storage).expect("required"),
        loss: take(Role::Loss).expect("required"),
        temperature: take(Role::Temperature),
        isotherm,
        strain_amplitude: take(Role::StrainAmplitude),
        modulus,
        columns: index.iter().map(|&(r, i)| (r, header[i].clone())).collect(),
    })
}

/// What an EPLEXOR `Shiftlist` sheet states.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct ShiftList {
    /// The reference temperature, °C: the measured temperature of the isotherm whose shift is
    /// 0 (24.97 °C for a nominal 25.0 °C, so that a_T(T_ref) = 1 exactly), else the nominal.
    pub t_ref: Option<f64>,
    /// The reference temperature as stated, °C.
    pub t_ref_nominal: Option<f64>,
    /// (C1, C2 in K) of the WLF law stated.
    pub wlf_constants: Option<(f64, f64)>,
    /// (T in °C, log10 a_T) of the isotherms, sorted by temperature.
    pub shifts: Vec<(f64, f64)>,
}

static REF_TEMPERATURE: LazyLock<Regex> =
    LazyLock::new(|| super::pattern(r"(-?\d+(?:\.\d+)?)\s*°?\s*([CK])?"));
static WLF_CONSTANT: LazyLock<Regex> = LazyLock::new(|| super::pattern(r":\s*(-?\d+(?:\.\d+)?)"));

/// The reference temperature, WLF constants and shift factors of an EPLEXOR `Shiftlist`
/// sheet's cells (strings; numbers as Python's `repr`).
pub fn shiftlist(rows: &[Vec<String>]) -> ShiftList {
    fn cell(r: &[String], k: usize) -> &str {
        r.get(k).map_or("", String::as_str)
    }
    let mut out = ShiftList::default();
    let number = |s: &str| tokens::parse_float(&strip(s).replace(',', "."));
    for row in rows {
        let head = strip(cell(row, 0)).to_lowercase();
        if head.starts_with("ref") {
            if let Some(c) = REF_TEMPERATURE.captures(cell(row, 1)) {
                if let Some(t) = tokens::parse_float(&c[1]) {
                    let kelvin = c.get(2).is_some_and(|m| m.as_str() == "K");
                    out.t_ref_nominal = Some(t - if kelvin { ZERO_CELSIUS_IN_KELVIN } else { 0.0 });
                }
            }
        } else if head == "wlf" {
            let c: Vec<Option<f64>> = (1..3)
                .map(|k| WLF_CONSTANT.captures(cell(row, k)).and_then(|c| tokens::parse_float(&c[1])))
                .collect();
            if let [Some(c1), Some(c2)] = c[..] {
                out.wlf_constants = Some((c1, c2));
            }
        } else if let (Some(t), Some(s)) =
            (number(cell(row, 0)), (row.len() > 1).then(|| number(cell(row, 1))).flatten())
        {
            out.shifts.push((t, s));
        }
    }
    out.shifts.sort_by(|a, b| a.0.total_cmp(&b.0));
    let zeros: Vec<f64> = out.shifts.iter().filter(|s| s.1 == 0.0).map(|s| s.0).collect();
    out.t_ref = if zeros.len() == 1 { Some(zeros[0]) } else { out.t_ref_nominal };
    out
}

/// A table of shift factors (columns `T` and `log_aT`, a units row `C, -` optional, K read
/// as °C) from delimited text: (T in °C, log10 a_T), sorted by temperature.
///
/// # Errors
/// [`Error::InvalidData`]: no such columns, cells that are not numbers, empty or not finite,
/// an unknown temperature unit; as [`read_rows`].
pub fn shift_table(data: &[u8], delimiter: Option<&str>) -> Result<Vec<(f64, f64)>> {
    let (rows, decimal_comma) = read_rows(data, delimiter)?;
    let header: Vec<String> = rows[0].iter().map(|c| norm(c)).collect();
    let find = |names: &[&str]| header.iter().position(|h| names.contains(&h.as_str()));
    let (Some(it), Some(il)) =
        (find(&["t", "temp", "temperature"]), find(&["log_at", "logat", "log10at", "shift"]))
    else {
        let names: Vec<String> = rows[0].iter().map(|c| repr(c)).collect();
        return Err(fail(format!("expected columns T and log_aT, found [{}]", names.join(", "))));
    };
    let width = it.max(il) + 1;
    let unit_row = rows.get(1).filter(|r| r.len() > it && !is_number(&r[it]));
    let data = &rows[if unit_row.is_some() { 2 } else { 1 }..];
    if let Some(k) = data.iter().position(|r| r.len() < width) {
        return Err(fail(format!(
            "data row {} has {} fields, fewer than the {width} the columns need",
            k + 1,
            data[k].len()
        )));
    }
    let offset = match unit_row {
        Some(u) => unit_of(Role::Temperature, &rows[0][it], &u[it])?.2,
        None => 0.0,
    };
    let column = |i: usize| data.iter().map(|r| r[i].as_str()).collect::<Vec<_>>();
    let t = to_floats(&rows[0][it], &column(it), decimal_comma)?;
    let la = to_floats(&rows[0][il], &column(il), decimal_comma)?;
    check_column("temperature", &rows[0][it], &t)?;
    check_column("shift factor", &rows[0][il], &la)?;
    let mut out: Vec<(f64, f64)> = t.iter().map(|&t| t + offset).zip(la).collect();
    out.sort_by(|a, b| a.0.total_cmp(&b.0));
    Ok(out)
}

#[cfg(test)]
#[path = "tests/dma.rs"]
mod tests;
