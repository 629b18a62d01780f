"""Readers of dynamic-mechanical (DMA) data: delimited text and EPLEXOR ``.xls`` exports.

Three layouts are read:

* **names row + units row** (the layout of the pyvisco examples and of many instrument
  exports): the first row names the columns (``f, E_stor, E_loss, T, Set``), the second
  gives their units (``Hz, MPa, MPa, C, -``);
* **plain delimited text** with the columns and units stated by the caller
  (``columns={"frequency": "freq", ...}, units={"frequency": "Hz", ...}``), with or without
  a header row;
* **NETZSCH/GABO EPLEXOR** ``.xls`` exports (sheet ``"Exported Data"``: names row, units
  row; sheet ``"Shiftlist"`` of a master curve: reference temperature, WLF constants and
  the shift factors), read with the ``xlrd`` package if it is installed
  (``pip install xlrd``; it is in the ``xls`` and ``test`` extras).

Everything is converted to SI on reading: frequencies to Hz, moduli to Pa, temperatures to
°C, strain amplitudes to fractions. Errors are :class:`DmaFormatError` (an
``InvalidDataError``) naming the file, the column and the problem.
"""

from __future__ import annotations

from collections.abc import Iterator, Mapping
from contextlib import contextmanager
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np
from numpy.typing import NDArray

from rubbertrac_rs import _core
from rubbertrac_rs._core import InvalidDataError, InvalidParameterError
from rubbertrac_rs._readings import ModulusKind
from rubbertrac_rs.material._master import MasterCurve
from rubbertrac_rs.material._shift import ShiftTable

__all__ = ["DmaData", "DmaFormatError", "load_dma", "load_shift_factors"]


class DmaFormatError(InvalidDataError):
    """A DMA file that cannot be read as asked: the message names the file, the column and
    the problem. A subclass of :class:`InvalidDataError` (hence of ``ValueError``)."""


@dataclass(frozen=True, eq=False)
class DmaData:
    """DMA measurements read by :func:`load_dma`, in SI units.

    Attributes
    ----------
    frequency : ndarray of float64
        Frequency f in Hz (ordinary, not angular; for a master curve, the reduced frequency
        at its reference temperature).
    storage, loss : ndarray of float64
        Storage and loss moduli in Pa, as in the file: tensile (E′, E″) or shear (G′, G″),
        see ``modulus``.
    temperature : ndarray of float64 or None
        Temperature of each point in °C (raw isotherms), if the file has the column.
    isotherm : ndarray of int64 or None
        Isotherm (segment) number of each point, if the file has such a column.
    strain_amplitude : ndarray of float64 or None
        Dynamic strain amplitude of each point as a fraction (0.01 = 1 %), if recorded.
    modulus : str
        ``"tensile"`` or ``"shear"``: from the column names (E…: tensile, G…: shear) or the
        ``modulus=`` argument of :func:`load_dma`.
    path : pathlib.Path or None
        The file read.
    t_ref : float or None
        Reference temperature in °C of a master curve in the file (an EPLEXOR
        ``Shiftlist``): the measured temperature of the isotherm whose shift is 0 (e.g.
        24.97 °C), so that its shift factors give a_T(T_ref) = 1 exactly; else None.
    t_ref_nominal : float or None
        The reference temperature as the file states it (e.g. "25.0 °C"), else None.
    shift_factors : ShiftTable or None
        The shift factors stated in the file (EPLEXOR ``Shiftlist``), else None.
    wlf_constants : (float, float) or None
        (C1, C2 in K) of the WLF law stated in the file, for information.
    columns : dict
        The file's column name used for each role.
    """

    frequency: NDArray[np.float64]
    storage: NDArray[np.float64]
    loss: NDArray[np.float64]
    temperature: NDArray[np.float64] | None
    isotherm: NDArray[np.int64] | None
    strain_amplitude: NDArray[np.float64] | None
    modulus: ModulusKind
    path: Path | None
    t_ref: float | None = None
    t_ref_nominal: float | None = None
    shift_factors: ShiftTable | None = None
    wlf_constants: tuple[float, float] | None = None
    columns: dict[str, str] = field(default_factory=dict)

    def __len__(self) -> int:
        return int(self.frequency.size)

    def master_curve(
        self,
        *,
        t_ref: float | None = None,
        shift: Any = None,
        extrapolate: bool = False,
        duplicates: str = "merge",
    ) -> MasterCurve:
        """The data as a tabulated master curve (:meth:`MasterCurve.from_table`).

        For data that are already a master curve (frequencies reduced to ``t_ref``). Rows
        are sorted by frequency; frequencies equal to within a relative 1e-9 (two
        overlapping isotherm segments of an exported master curve, as in the pyvisco
        example) are merged into one point with the geometric means of their moduli
        (``duplicates="merge"``), or refused (``"error"``).

        Parameters
        ----------
        t_ref : float, optional
            Reference temperature in °C; default the file's (EPLEXOR ``Shiftlist``). Required
            when the file states none.
        shift : optional
            As in :meth:`MasterCurve.from_table`; default the file's shift factors, if any.
        extrapolate : bool
            As in :meth:`MasterCurve.from_table`.
        duplicates : {"merge", "error"}

        Raises
        ------
        InvalidParameterError
            No ``t_ref`` given or in the file; unknown ``duplicates``.
        InvalidDataError
            As :meth:`MasterCurve.from_table` (e.g. moduli ≤ 0).
        """
        if duplicates not in ("merge", "error"):
            raise InvalidParameterError(
                f'duplicates must be "merge" or "error", got {duplicates!r}'
            )
        tr = self.t_ref if t_ref is None else t_ref
        if tr is None:
            raise InvalidParameterError(
                f"t_ref: {self.path or 'the data'} states no reference temperature; pass t_ref="
            )
        order = np.argsort(self.frequency, kind="stable")
        f, sp, lo = self.frequency[order], self.storage[order], self.loss[order]
        if duplicates == "merge" and f.size > 1:
            m = _core.merge_duplicate_frequencies(f, sp, lo)  # geometric means of each run
            f, sp, lo = m.frequency, m.storage, m.loss
        if shift is None:
            shift = self.shift_factors
        return MasterCurve.from_table(
            f,
            sp,
            lo,
            t_ref=tr,
            unit="Hz",
            modulus=self.modulus,
            shift=shift,
            extrapolate=extrapolate,
        )


@contextmanager
def _reading(path: Path) -> Iterator[None]:
    """The core's refusal of a file's content as a :class:`DmaFormatError` naming the file."""
    try:
        yield
    except DmaFormatError:
        raise
    except InvalidDataError as e:
        raise DmaFormatError(f"{path}: {e}") from None


def _read_xls(path: Path, sheet: str | None) -> tuple[list[list[Any]], dict[str, Any]]:
    try:
        import xlrd
    except ImportError:
        raise DmaFormatError(
            f"{path}: reading .xls needs the xlrd package (pip install xlrd, or the "
            "rubbertrac_rs[xls] extra)"
        ) from None
    try:
        book = xlrd.open_workbook(str(path))
    except Exception as e:  # xlrd raises its own XLRDError and others on corrupt files
        raise DmaFormatError(f"{path}: not a readable .xls workbook ({e})") from None
    names = book.sheet_names()
    want = sheet or ("Exported Data" if "Exported Data" in names else names[0])
    if want not in names:
        raise DmaFormatError(f"{path}: no sheet {want!r}; the workbook has {names}")
    sh = book.sheet_by_name(want)
    rows = [[sh.cell_value(r, c) for c in range(sh.ncols)] for r in range(sh.nrows)]
    meta: dict[str, Any] = {}
    if "Shiftlist" in names:
        sl = book.sheet_by_name("Shiftlist")
        meta = _core.shiftlist(
            [[sl.cell_value(r, c) for c in range(sl.ncols)] for r in range(sl.nrows)]
        )
    return rows, meta


def load_dma(
    path: str | Path,
    *,
    columns: Mapping[str, str | int] | None = None,
    units: Mapping[str, str] | None = None,
    modulus: str | None = None,
    delimiter: str | None = None,
    sheet: str | None = None,
) -> DmaData:
    """Reads DMA measurements (raw isotherms or a master curve) from a text or ``.xls`` file.

    Parameters
    ----------
    path : str or Path
        A delimited text file (``.csv``, ``.txt``, ``.dat``; comma, semicolon, tab or
        whitespace, a decimal comma with ``;``/tab), or an EPLEXOR ``.xls`` export.
    columns : mapping, optional
        The column for each role, by header name or 0-based index: ``"frequency"``,
        ``"storage"``, ``"loss"`` (required), ``"temperature"``, ``"isotherm"``,
        ``"strain_amplitude"`` (optional). Default: recognised from the header
        (``f``/``freq``/``omega``, ``E_stor``/``E'``/``G'``..., ``E_loss``/``E''``/``G''``...,
        ``T``/``Temp``, ``Set``, ``Strain dyn``). With integer columns and no header row,
        every row is data.
    units : mapping, optional
        The unit of each role (``"Hz"``, ``"rad/s"``; ``"Pa"``, ``"kPa"``, ``"MPa"``,
        ``"GPa"``; ``"C"``, ``"K"``; ``"%"``, ``"-"``), overriding the file's units row;
        required for a role whose column has no unit in the file.
    modulus : {"tensile", "shear"}, optional
        The kind of the moduli; default from the column names (E…: tensile, G…: shear).
    delimiter : str, optional
        Field delimiter of a text file; default detected.
    sheet : str, optional
        Sheet of an ``.xls`` workbook; default ``"Exported Data"`` (else the first).

    Returns
    -------
    DmaData
        Frequencies in Hz, moduli in Pa, temperatures in °C; ``.master_curve()`` makes a
        tabulated :class:`MasterCurve`.

    Raises
    ------
    DmaFormatError
        The file is missing or unreadable; a required column is absent or ambiguous; a unit
        is unknown, of the wrong kind or missing; a cell is not a number; the modulus kind
        cannot be told. The message names the file and the column.
    InvalidParameterError
        Unknown role in ``columns``/``units``; ``modulus`` not "tensile" or "shear".

    Examples
    --------
    >>> import rubbertrac_rs as rt
    >>> d = rt.load_dma(rt.example_path("pyvisco-master"))
    >>> d.modulus, len(d) > 100
    ('tensile', True)
    >>> curve = d.master_curve(t_ref=-5.0)
    """
    p = Path(path)
    spec = _core.DmaSpec(columns, units, modulus)
    if not p.is_file():
        raise DmaFormatError(f"{p}: no such file")
    meta: dict[str, Any] = {}
    with _reading(p):
        if p.suffix.lower() in (".xls", ".xlsx"):
            if p.suffix.lower() == ".xlsx":
                raise DmaFormatError(f"{p}: .xlsx is not read; export as .csv or .xls")
            rows, meta = _read_xls(p, sheet)
            t = _core.dma_table(spec, rows=rows)
        else:
            t = _core.dma_table(spec, data=p.read_bytes(), delimiter=delimiter)
    shifts = meta.get("shifts")
    return DmaData(
        frequency=t.frequency,
        storage=t.storage,
        loss=t.loss,
        temperature=t.temperature,
        isotherm=t.isotherm,
        strain_amplitude=t.strain_amplitude,
        modulus=t.modulus,
        path=p,
        t_ref=meta.get("t_ref"),
        t_ref_nominal=meta.get("t_ref_nominal"),
        shift_factors=None if shifts is None else ShiftTable(*shifts),
        wlf_constants=meta.get("wlf_constants"),
        columns=t.columns,
    )


def load_shift_factors(path: str | Path, *, delimiter: str | None = None) -> ShiftTable:
    """Reads a table of shift factors (columns ``T`` and ``log_aT``, a units row ``C, -``
    optional; K is converted to °C) as a :class:`ShiftTable`, sorted by temperature.

    Raises
    ------
    DmaFormatError
        Missing file or columns, non-numeric, empty (a dropout token) or non-finite cells, an
        unknown temperature unit; the message names the file, the column and the data row.
    InvalidDataError
        Repeated temperatures, temperatures below absolute zero (as :class:`ShiftTable`).
    """
    p = Path(path)
    if not p.is_file():
        raise DmaFormatError(f"{p}: no such file")
    with _reading(p):
        t, log_at = _core.shift_table(p.read_bytes(), delimiter)
    return ShiftTable(t, log_at)
