//! Binding of `rubbertrac_core::io`: the text readers of scans and DMA tables, and the PNG
//! decoder of x3p mask images.
//!
//! A reader's refusal ([`Error::InvalidData`]) raises `InvalidDataError` whose message is the
//! reason alone, for the Python reader to prefix with the file (its `ScanFormatError` or
//! `DmaFormatError`); a bad argument raises `InvalidParameterError` as everywhere.

use numpy::{
    IntoPyArray, PyArray1, PyArray2, PyArray3, PyArrayDyn, PyArrayMethods, PyReadonlyArray1,
    PyReadonlyArrayDyn,
};
use pyo3::prelude::*;
use pyo3::types::{PyBool, PyDict, PyList, PyMapping, PyString};
use rubbertrac_core::io::dma::{self, ColumnRef, DmaSpec as CoreSpec};
use rubbertrac_core::io::meta::{Entries, Meta};
use rubbertrac_core::io::text::{self, Column, Columns, Spacing, TextOptions};
use rubbertrac_core::io::x3p::{self, Mask, X3pOptions};
use rubbertrac_core::io::{decode_png as core_decode_png, tokens, units, MAX_PNG_PIXELS};
use rubbertrac_core::Error;

use crate::arrays::{choice, slice1};
use crate::errors::{to_py, InvalidDataError, InvalidParameterError};
use rubbertrac_core::material::units::{
    merge_duplicate_frequencies as merge, to_shear_angular as to_shear, FrequencyUnit, ModulusKind,
};

/// A reader's refusal as `InvalidDataError(reason)`; anything else as usual.
fn reason_only(e: Error) -> PyErr {
    match e {
        Error::InvalidData { reason, .. } => InvalidDataError::new_err(reason),
        e => to_py(e),
    }
}

fn shown(v: &Bound<'_, PyAny>) -> String {
    v.repr().map(|r| r.to_string()).unwrap_or_else(|_| "?".into())
}

/// The image in `data` as a (height, width, channels) uint8 array (see
/// `rubbertrac_core::io::decode_png`); a corrupt or oversized image raises InvalidDataError whose
/// message is the reason alone, for the reader to prefix with the file and member.
#[pyfunction]
fn decode_png<'py>(py: Python<'py>, data: &[u8]) -> PyResult<Bound<'py, PyArray3<u8>>> {
    let img = py.detach(|| core_decode_png(data, MAX_PNG_PIXELS)).map_err(reason_only)?;
    img.samples.into_pyarray(py).reshape([img.height, img.width, img.channels])
}

/// Metres per length unit, or None for a name not understood.
#[pyfunction]
fn length_unit(name: &str) -> Option<f64> {
    units::lookup(name)
}

/// `values` in a length unit of `factor` metres, in metres (see
/// `rubbertrac_core::io::units::to_metres`: a division where 1/factor is an integer).
#[pyfunction]
fn to_metres<'py>(
    py: Python<'py>,
    values: PyReadonlyArrayDyn<'py, f64>,
    factor: f64,
) -> Bound<'py, PyArrayDyn<f64>> {
    let f = units::to_metres(factor);
    values.as_array().mapv(f).into_pyarray(py)
}

/// The constants of the readers: the dropout tokens, the length units, the tolerance of a
/// uniform x column and the height spread above which metres are doubted.
#[pyfunction]
fn reader_constants(py: Python<'_>) -> PyResult<Bound<'_, PyDict>> {
    let d = PyDict::new(py);
    d.set_item("nan_tokens", tokens::NAN_TOKENS.to_vec())?;
    let lengths = PyDict::new(py);
    for (name, f) in units::LENGTH_UNITS {
        lengths.set_item(name, f)?;
    }
    d.set_item("length_units", lengths)?;
    d.set_item("x_uniform_rtol", text::X_UNIFORM_RTOL)?;
    d.set_item("assumed_metres_warn_std", units::ASSUMED_METRES_WARN_STD)?;
    d.set_item("x3ptools_default_background", x3p::X3PTOOLS_DEFAULT_BACKGROUND)?;
    Ok(d)
}

fn column(sel: &Bound<'_, PyAny>) -> PyResult<Column> {
    if !sel.is_instance_of::<PyBool>() {
        if let Ok(i) = sel.extract::<i128>() {
            return Ok(Column::Index(i));
        }
        if let Ok(s) = sel.cast::<PyString>() {
            return Ok(Column::Name(s.to_str()?.to_string()));
        }
    }
    Err(InvalidParameterError::new_err(format!("columns: expected an index or a name, got {}", shown(sel))))
}

/// `columns=` of `load_scan`: a z column (index or name) or an (x, z) pair, x may be None.
fn columns_spec(columns: &Bound<'_, PyAny>) -> PyResult<Columns> {
    let pair_error = || {
        InvalidParameterError::new_err(format!(
            "columns must be a z column or an (x, z) pair, got {}",
            shown(columns)
        ))
    };
    if columns.is_instance_of::<PyString>() || columns.extract::<i128>().is_ok() {
        return Ok(Columns::Z(column(columns)?));
    }
    let items: Vec<Bound<'_, PyAny>> = match columns.try_iter() {
        Ok(it) => it.collect::<PyResult<_>>()?,
        Err(_) => return Err(column(columns).err().unwrap_or_else(pair_error)),
    };
    let [x, z] = &items[..] else { return Err(pair_error()) };
    if z.is_none() {
        return Err(InvalidParameterError::new_err("columns: the z column cannot be None"));
    }
    Ok(Columns::Pair(if x.is_none() { None } else { Some(column(x)?) }, column(z)?))
}

/// A profile read from text by `rubbertrac_core::io::text::read`.
#[pyclass(frozen, get_all, module = "rubbertrac_rs._core")]
pub struct TextProfile {
    /// Heights, metres (NaN at dropouts; ±inf as written).
    z: Py<PyArray1<f64>>,
    /// Spacing, metres: fitted to the x column, else stated by the header, else the caller's
    /// dx= (the header is not read for a spacing when dx= is given).
    dx: f64,
    /// What the file said (the `metadata` of the Scan).
    metadata: Py<PyDict>,
}

/// A reader's metadata tree as Python objects (dicts in order, images as uint8 arrays).
fn meta_to_py<'py>(py: Python<'py>, m: &Meta) -> PyResult<Bound<'py, PyAny>> {
    Ok(match m {
        Meta::None => py.None().into_bound(py),
        Meta::Bool(b) => PyBool::new(py, *b).to_owned().into_any(),
        Meta::Int(i) => i.into_pyobject(py)?.into_any(),
        Meta::Float(v) => v.into_pyobject(py)?.into_any(),
        Meta::Str(s) => PyString::new(py, s).into_any(),
        Meta::List(items) => {
            PyList::new(py, items.iter().map(|i| meta_to_py(py, i)).collect::<PyResult<Vec<_>>>()?)?
                .into_any()
        }
        Meta::Map(entries) => {
            let d = PyDict::new(py);
            for (k, v) in entries {
                d.set_item(k, meta_to_py(py, v)?)?;
            }
            d.into_any()
        }
        Meta::Image { height, width, channels, samples } => {
            let a = samples.clone().into_pyarray(py);
            if *channels == 1 {
                a.reshape([*height, *width])?.into_any()
            } else {
                a.reshape([*height, *width, *channels])?.into_any()
            }
        }
    })
}

fn metadata(py: Python<'_>, e: Entries) -> PyResult<Py<PyDict>> {
    Ok(meta_to_py(py, &Meta::Map(e.0))?.cast_into::<PyDict>()?.unbind())
}

/// The arguments of `load_scan` that text reads: the attributes of its `Options`.
#[derive(FromPyObject)]
struct ScanOptions<'py> {
    skip_rows: usize,
    delimiter: Option<String>,
    nan_tokens: std::collections::HashSet<String>,
    length_unit: Option<String>,
    unit_factor: Option<f64>,
    columns: Bound<'py, PyAny>,
    dropout_values: Vec<f64>,
    dx: Option<f64>,
}

/// A profile from delimited text (the rules of `load_scan`; see
/// `rubbertrac_core::io::text::read`); `options` is `load_scan`'s checked `Options`.
#[pyfunction]
fn read_text(py: Python<'_>, data: &[u8], options: &Bound<'_, PyAny>) -> PyResult<TextProfile> {
    let o: ScanOptions<'_> = options.extract().map_err(|e| {
        pyo3::exceptions::PyTypeError::new_err(format!("options: expected load_scan's Options ({e})"))
    })?;
    let columns = Some(&o.columns).filter(|c| !c.is_none()).map(columns_spec).transpose()?;
    let opts = TextOptions {
        skip_rows: o.skip_rows,
        delimiter: o.delimiter,
        nan_tokens: o.nan_tokens.into_iter().collect(),
        length_unit: o.length_unit.zip(o.unit_factor),
        columns,
        dropout_values: o.dropout_values,
        dx_given: o.dx.is_some(),
    };
    let p = py.detach(|| text::read(data, &opts)).map_err(reason_only)?;
    let metadata = metadata(py, text::metadata(&p))?;
    let dx = match &p.spacing {
        Spacing::XColumn(fit) => fit.dx,
        Spacing::Header(h) => h.dx,
        Spacing::Given => o.dx.unwrap_or(f64::NAN),
    };
    Ok(TextProfile { z: p.z.into_pyarray(py).unbind(), dx, metadata })
}

/// A grid read from an x3p file by `rubbertrac_core::io::x3p::read`.
#[pyclass(frozen, get_all, module = "rubbertrac_rs._core")]
pub struct X3pGrid {
    /// Heights, metres, (SizeY, SizeX); NaN at invalid points.
    z: Py<PyArray2<f64>>,
    /// Spacing along x, metres.
    dx: f64,
    /// Spacing of the rows, metres; None for one row.
    dy: Option<f64>,
    /// What the file said (the `metadata` of the Scan).
    metadata: Py<PyDict>,
    /// Warnings to give, without the file's name.
    warnings: Vec<String>,
}

/// `mask=` of `load_scan` (checked by it: a mode or a collection of strings).
fn mask_mode(mask: &Bound<'_, PyAny>) -> PyResult<Mask> {
    if let Ok(s) = mask.cast::<PyString>() {
        return choice("mask", s.as_any(), &[("auto", 0), ("background", 1), ("ignore", 2)]).map(
            |k| match k {
                0 => Mask::Auto,
                1 => Mask::Background,
                _ => Mask::Ignore,
            },
        );
    }
    let items: Vec<String> = mask.try_iter()?.map(|m| m?.extract::<String>()).collect::<PyResult<_>>()?;
    Ok(Mask::Regions(items))
}

/// A surface or profile from an x3p file (the rules of `load_scan`; see
/// `rubbertrac_core::io::x3p::read`).
#[pyfunction]
fn read_x3p(
    py: Python<'_>,
    data: &[u8],
    mask: &Bound<'_, PyAny>,
    dropout_values: Vec<f64>,
) -> PyResult<X3pGrid> {
    let opts = X3pOptions { mask: mask_mode(mask)?, mask_shown: shown(mask), dropout_values };
    let g = py.detach(|| x3p::read(data, &opts)).map_err(reason_only)?;
    let z = g.z.into_pyarray(py).reshape([g.rows, g.cols])?.unbind();
    Ok(X3pGrid { z, dx: g.dx, dy: g.dy, metadata: metadata(py, g.metadata)?, warnings: g.warnings })
}

/// The caller's word on a DMA table (`columns=`, `units=`, `modulus=` of `load_dma`), checked.
#[pyclass(frozen, module = "rubbertrac_rs._core")]
pub struct DmaSpec(CoreSpec);

fn role_items<T>(
    arg: &str,
    mapping: Option<&Bound<'_, PyAny>>,
    value: impl Fn(&str, &Bound<'_, PyAny>) -> PyResult<T>,
) -> PyResult<Vec<(String, T)>> {
    let Some(mapping) = mapping.filter(|m| !m.is_none()) else { return Ok(Vec::new()) };
    let mapping = mapping.cast::<PyMapping>().map_err(|_| {
        InvalidParameterError::new_err(format!("{arg} must be a mapping of roles, got {}", shown(mapping)))
    })?;
    let mut out = Vec::new();
    for item in mapping.items()?.iter() {
        let (k, v): (Bound<'_, PyAny>, Bound<'_, PyAny>) = item.extract()?;
        if v.is_none() && arg == "units" {
            continue; // no unit given: the units row's
        }
        let role = k.extract::<String>().map_err(|_| {
            InvalidParameterError::new_err(format!(
                "{arg}: a role is a string such as 'storage', got {}",
                shown(&k)
            ))
        })?;
        let v = value(&role, &v)?;
        out.push((role, v));
    }
    Ok(out)
}

#[pymethods]
impl DmaSpec {
    #[new]
    #[pyo3(signature = (columns=None, units=None, modulus=None))]
    fn new(
        columns: Option<Bound<'_, PyAny>>,
        units: Option<Bound<'_, PyAny>>,
        modulus: Option<Bound<'_, PyAny>>,
    ) -> PyResult<Self> {
        let modulus = modulus
            .filter(|m| !m.is_none())
            .map(|m| {
                m.extract::<String>().map_err(|_| {
                    InvalidParameterError::new_err(format!(
                        "modulus must be \"tensile\" or \"shear\", got {}",
                        shown(&m)
                    ))
                })
            })
            .transpose()?;
        let columns = role_items("columns", columns.as_ref(), |role, v| {
            if !v.is_instance_of::<PyBool>() {
                if let Ok(i) = v.extract::<i64>() {
                    return Ok(ColumnRef::Index(i));
                }
                if let Ok(s) = v.extract::<String>() {
                    return Ok(ColumnRef::Name(s));
                }
            }
            Err(InvalidParameterError::new_err(format!(
                "columns[{role:?}] must be a column name or index, got {}",
                shown(v)
            )))
        })?;
        let units = role_items("units", units.as_ref(), |role, v| {
            v.extract::<String>().map_err(|_| {
                InvalidParameterError::new_err(format!(
                    "units[{role:?}] must be a unit name such as 'MPa', got {}",
                    shown(v)
                ))
            })
        })?;
        CoreSpec::new(columns, units, modulus.as_deref()).map(DmaSpec).map_err(to_py)
    }
}

/// A DMA table in SI units (`rubbertrac_core::io::dma::DmaTable`).
#[pyclass(frozen, get_all, module = "rubbertrac_rs._core")]
pub struct DmaTable {
    /// Hz.
    frequency: Py<PyArray1<f64>>,
    /// Pa.
    storage: Py<PyArray1<f64>>,
    /// Pa.
    loss: Py<PyArray1<f64>>,
    /// °C.
    temperature: Option<Py<PyArray1<f64>>>,
    /// Isotherm numbers.
    isotherm: Option<Py<PyArray1<i64>>>,
    /// Fractions.
    strain_amplitude: Option<Py<PyArray1<f64>>>,
    /// "tensile" or "shear".
    modulus: &'static str,
    /// Role → the file's column name.
    columns: Py<PyDict>,
}

fn dma_table_object(py: Python<'_>, t: dma::DmaTable) -> PyResult<DmaTable> {
    let columns = PyDict::new(py);
    for (role, name) in &t.columns {
        columns.set_item(role.name(), name)?;
    }
    let array = |v: Vec<f64>| v.into_pyarray(py).unbind();
    Ok(DmaTable {
        frequency: array(t.frequency),
        storage: array(t.storage),
        loss: array(t.loss),
        temperature: t.temperature.map(array),
        isotherm: t.isotherm.map(|v| v.into_pyarray(py).unbind()),
        strain_amplitude: t.strain_amplitude.map(array),
        modulus: t.modulus.name(),
        columns: columns.unbind(),
    })
}

/// The cells of a sheet as strings: numbers as their `repr` (how the reader tells a number
/// from a name), text as it is.
fn cells(rows: &Bound<'_, PyAny>) -> PyResult<Vec<Vec<String>>> {
    let mut out = Vec::new();
    for row in rows.try_iter()? {
        let mut cells = Vec::new();
        for c in row?.try_iter()? {
            let c = c?;
            let number = if c.is_instance_of::<PyString>() { None } else { c.extract::<f64>().ok() };
            cells.push(match number {
                Some(v) => tokens::float_repr(v),
                None => c.str()?.to_string(),
            });
        }
        out.push(cells);
    }
    Ok(out)
}

/// A DMA table from delimited text (`data`, the file's bytes) or from a sheet's `rows`.
#[pyfunction]
#[pyo3(signature = (spec, *, data=None, delimiter=None, rows=None))]
fn dma_table(
    py: Python<'_>,
    spec: &DmaSpec,
    data: Option<&[u8]>,
    delimiter: Option<&str>,
    rows: Option<Bound<'_, PyAny>>,
) -> PyResult<DmaTable> {
    let t = match (data, rows) {
        (Some(data), None) => py.detach(|| {
            let (rows, dc) = dma::read_rows(data, delimiter)?;
            dma::table(&rows, dc, &spec.0)
        }),
        (None, Some(rows)) => {
            let rows = cells(&rows)?;
            py.detach(|| dma::table(&rows, false, &spec.0))
        }
        _ => return Err(InvalidParameterError::new_err("dma_table: pass data= or rows=, not both")),
    };
    dma_table_object(py, t.map_err(reason_only)?)
}

/// What an EPLEXOR Shiftlist sheet states: a dict with `t_ref`, `t_ref_nominal`,
/// `wlf_constants` (each None if absent) and `shifts`, a (T °C, log10 a_T) array pair sorted
/// by T, or None.
#[pyfunction]
fn shiftlist<'py>(py: Python<'py>, rows: Bound<'py, PyAny>) -> PyResult<Bound<'py, PyDict>> {
    let s = dma::shiftlist(&cells(&rows)?);
    let d = PyDict::new(py);
    d.set_item("t_ref", s.t_ref)?;
    d.set_item("t_ref_nominal", s.t_ref_nominal)?;
    d.set_item("wlf_constants", s.wlf_constants)?;
    let shifts = (!s.shifts.is_empty()).then(|| {
        let (t, a): (Vec<f64>, Vec<f64>) = s.shifts.into_iter().unzip();
        (t.into_pyarray(py), a.into_pyarray(py))
    });
    d.set_item("shifts", shifts)?;
    Ok(d)
}

type ArrayPair<'py> = (Bound<'py, PyArray1<f64>>, Bound<'py, PyArray1<f64>>);

/// Moduli over frequency (`rubbertrac_core::material::units`): ω in rad/s and G′, G″ from
/// [`to_shear_angular`], the data's own units from [`merge_duplicate_frequencies`].
#[pyclass(frozen, get_all, module = "rubbertrac_rs._core")]
pub struct ModuliTable {
    /// Frequencies.
    frequency: Py<PyArray1<f64>>,
    /// Storage moduli, Pa.
    storage: Py<PyArray1<f64>>,
    /// Loss moduli, Pa.
    loss: Py<PyArray1<f64>>,
}

/// (frequency, storage, loss) as slices of one length.
fn moduli<'a>(
    frequency: &'a PyReadonlyArray1<'_, f64>,
    storage: &'a PyReadonlyArray1<'_, f64>,
    loss: &'a PyReadonlyArray1<'_, f64>,
) -> PyResult<(&'a [f64], &'a [f64], &'a [f64])> {
    let (f, s, l) = (slice1("frequency", frequency)?, slice1("storage", storage)?, slice1("loss", loss)?);
    if s.len() != f.len() || l.len() != f.len() {
        return Err(InvalidDataError::new_err("frequency, storage and loss need one value per point"));
    }
    Ok((f, s, l))
}

fn moduli_table(py: Python<'_>, (f, s, l): (Vec<f64>, Vec<f64>, Vec<f64>)) -> ModuliTable {
    let array = |v: Vec<f64>| v.into_pyarray(py).unbind();
    ModuliTable { frequency: array(f), storage: array(s), loss: array(l) }
}

/// Sorted (f, storage, loss) with runs of equal frequencies merged (geometric means).
#[pyfunction]
fn merge_duplicate_frequencies<'py>(
    py: Python<'py>,
    frequency: PyReadonlyArray1<'py, f64>,
    storage: PyReadonlyArray1<'py, f64>,
    loss: PyReadonlyArray1<'py, f64>,
) -> PyResult<ModuliTable> {
    let (f, s, l) = moduli(&frequency, &storage, &loss)?;
    Ok(moduli_table(py, merge(f, s, l)))
}

/// (ω in rad/s, G′, G″) of measured (frequency, storage, loss) in `unit` ("Hz", "rad/s") and
/// of `modulus` kind ("shear", "tensile": E = 3G).
#[pyfunction]
fn to_shear_angular<'py>(
    py: Python<'py>,
    frequency: PyReadonlyArray1<'py, f64>,
    storage: PyReadonlyArray1<'py, f64>,
    loss: PyReadonlyArray1<'py, f64>,
    unit: &Bound<'py, PyAny>,
    modulus: &Bound<'py, PyAny>,
) -> PyResult<ModuliTable> {
    let unit = choice("unit", unit, &FrequencyUnit::NAMES)?;
    let kind = choice("modulus", modulus, &ModulusKind::NAMES)?;
    let (f, s, l) = moduli(&frequency, &storage, &loss)?;
    Ok(moduli_table(py, to_shear(f, s, l, unit, kind)))
}

/// A table of shift factors from delimited text: (T in °C, log10 a_T) arrays sorted by T.
#[pyfunction]
#[pyo3(signature = (data, delimiter=None))]
fn shift_table<'py>(py: Python<'py>, data: &[u8], delimiter: Option<&str>) -> PyResult<ArrayPair<'py>> {
    let rows = py.detach(|| dma::shift_table(data, delimiter)).map_err(reason_only)?;
    let (t, a): (Vec<f64>, Vec<f64>) = rows.into_iter().unzip();
    Ok((t.into_pyarray(py), a.into_pyarray(py)))
}

pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_function(wrap_pyfunction!(decode_png, m)?)?;
    m.add_function(wrap_pyfunction!(length_unit, m)?)?;
    m.add_function(wrap_pyfunction!(to_metres, m)?)?;
    m.add_function(wrap_pyfunction!(reader_constants, m)?)?;
    m.add_function(wrap_pyfunction!(read_text, m)?)?;
    m.add_function(wrap_pyfunction!(read_x3p, m)?)?;
    m.add_class::<X3pGrid>()?;
    m.add_function(wrap_pyfunction!(dma_table, m)?)?;
    m.add_function(wrap_pyfunction!(shiftlist, m)?)?;
    m.add_function(wrap_pyfunction!(shift_table, m)?)?;
    m.add_function(wrap_pyfunction!(to_shear_angular, m)?)?;
    m.add_class::<ModuliTable>()?;
    m.add_function(wrap_pyfunction!(merge_duplicate_frequencies, m)?)?;
    m.add_class::<TextProfile>()?;
    m.add_class::<DmaSpec>()?;
    m.add_class::<DmaTable>()?;
    Ok(())
}
