"""ISO 25178-72 ``.x3p`` files: ISO 5436-2 XML (``main.xml``) and binary data in a zip.

Reading goes in steps: open the archive and parse ``main.xml`` (:class:`_Archive`), read the
header records (:func:`_record1`, :func:`_grid_size`), the heights (:func:`_linked_heights`
for ``data.bin`` and its validity bitmap, :func:`_listed_heights` for an XML point list),
scale them (:func:`_scale`), check the checksum of ``main.xml`` (:func:`_record4`) and apply
the mask image (:mod:`._x3p_mask`).
"""

from __future__ import annotations

import hashlib
import xml.etree.ElementTree as ET
import zipfile
import zlib
from dataclasses import dataclass, field
from io import BytesIO
from pathlib import Path
from typing import Any

import numpy as np
from numpy.typing import NDArray

from rubbertrac_rs.io._scan import Options, Scan, agree, apply_dropout_values, fail, finish_z, warn
from rubbertrac_rs.io._x3p_mask import mask_invalid
from rubbertrac_rs.io._xml import child, child_path, flatten, local, text

_X3P_DTYPES: dict[str, str] = {"I": "<i2", "L": "<i4", "F": "<f4", "D": "<f8"}


def _float_field(path: str, el: ET.Element | None, what: str, default: float | None) -> float:
    t = text(el)
    if t is None:
        if default is None:
            raise fail(path, f"main.xml has no {what}")
        return default
    try:
        return float(t)
    except ValueError:
        raise fail(path, f"main.xml: {what} is {t!r}, not a number") from None


def _int_field(path: str, el: ET.Element | None, what: str) -> int:
    t = text(el)
    if t is None:
        raise fail(path, f"main.xml has no {what}")
    try:
        v = int(t)
    except ValueError:
        raise fail(path, f"main.xml: {what} is {t!r}, not an integer") from None
    if v < 1:
        raise fail(path, f"main.xml: {what} is {v}")
    return v


@dataclass
class _Archive:
    """An open x3p archive: its members, ``main.xml`` and the checksums found so far."""

    path: str
    zf: zipfile.ZipFile
    names: list[str]
    main: str
    prefix: str
    checksums: dict[str, str] = field(default_factory=dict)

    @classmethod
    def open(cls, path: str, data: bytes) -> _Archive:
        try:
            zf = zipfile.ZipFile(BytesIO(data))
        except zipfile.BadZipFile as e:
            raise fail(path, f"not a valid zip archive ({e})") from None
        return cls(path, zf, [], "", "")

    def find_main(self) -> None:
        names = self.zf.namelist()
        self.names = [n for n in names if not n.startswith("__MACOSX/") and not n.endswith("/")]
        mains = [n for n in self.names if n.rsplit("/", 1)[-1].lower() == "main.xml"]
        if not mains:
            raise fail(self.path, "a zip archive without main.xml: not an x3p file")
        self.main = min(mains, key=lambda n: (n.count("/"), n))
        self.prefix = self.main[: -len("main.xml")]

    def read(self, member: str, expected: int | None = None) -> bytes:
        """The bytes of ``member``, refused unless ``expected`` long (when given)."""
        info = self.zf.getinfo(member)
        if expected is not None and info.file_size != expected:
            raise fail(
                self.path,
                f"{member} holds {info.file_size} bytes where main.xml's dimensions and "
                f"data type need {expected}",
            )
        try:
            return self.zf.read(member)
        except (zipfile.BadZipFile, zlib.error, OSError) as e:
            raise fail(self.path, f"{member} cannot be extracted ({e})") from None

    def member(self, link: str) -> str | None:
        """The archive member a link of main.xml names (relative to main.xml's folder, or to
        the root; case-insensitively if need be)."""
        link = link.replace("\\", "/").lstrip("/")
        for cand in (self.prefix + link, link):
            if cand in self.names:
                return cand
        low = {n.lower(): n for n in self.names}
        for cand in (self.prefix + link, link):
            if cand.lower() in low:
                return low[cand.lower()]
        return None

    def linked(self, link: str, expected: int | None = None) -> tuple[str, bytes]:
        """(member, bytes) of a link that must be in the archive."""
        member = self.member(link)
        if member is None:
            raise fail(self.path, f"main.xml links {link!r}, which is not in the archive")
        return member, self.read(member, expected)

    def check_md5(self, label: str, blob: bytes, expected: str | None) -> None:
        """Records ``"ok"``, ``"mismatch"`` (with a warning) or ``"absent"`` for ``label``."""
        if not expected:
            self.checksums[label] = "absent"
            return
        got = hashlib.md5(blob).hexdigest()
        if got.lower() == expected.strip().lower()[:32]:
            self.checksums[label] = "ok"
        else:
            self.checksums[label] = "mismatch"
            warn(
                f"{self.path}: MD5 of {label} is {got}, main.xml says {expected}: the file may "
                "be corrupt"
            )


def _records(
    path: str, main: str, xml_bytes: bytes
) -> tuple[ET.Element, ET.Element | None, ET.Element, ET.Element | None]:
    """Record1 to Record4 of main.xml; Record1 and Record3 are required."""
    try:
        root = ET.fromstring(xml_bytes)
    except ET.ParseError as e:
        raise fail(path, f"{main} is not valid XML ({e})") from None
    r1, r2, r3, r4 = (child(root, f"Record{k}") for k in (1, 2, 3, 4))
    if r1 is None or r3 is None:
        raise fail(path, f"{main} has no Record1/Record3: not an ISO 5436-2 x3p document")
    return r1, r2, r3, r4


def _axes(path: str, axes_el: ET.Element | None, feature: str) -> dict[str, Any]:
    """The CX, CY, CZ axis fields (CY may be absent from a profile), and the Origin."""
    axes: dict[str, Any] = {}
    for ax in ("CX", "CY", "CZ"):
        a = child(axes_el, ax)
        if a is None:
            if ax == "CY" and feature == "PRF":
                continue
            raise fail(path, f"main.xml has no Record1/Axes/{ax}")
        axes[ax] = {local(c.tag): (c.text or "").strip() for c in a if not len(c) and c.text}
    origin = text(child(axes_el, "Origin"))
    if origin:
        axes["Origin"] = origin
    for ax in ("CX", "CY"):
        if (
            ax in axes
            and axes[ax].get("AxisType", "I").upper() != "I"
            and not (ax == "CY" and feature == "PRF")
        ):
            raise fail(
                path,
                f"axis {ax} has AxisType {axes[ax].get('AxisType')!r}: only incremental "
                "(I) axes, i.e. a regular grid, are read, not point lists",
            )
    return axes


@dataclass(frozen=True)
class _ZAxis:
    dtype_code: str
    increment: float
    offset: float


def _record1(
    path: str, r1: ET.Element, r2: ET.Element | None, meta: dict[str, Any]
) -> tuple[ET.Element | None, float, _ZAxis]:
    """(the Axes element, dx, the z axis) of Record1; revision, feature type, header (Record2)
    and axes into ``meta``."""
    meta["revision"] = text(child(r1, "Revision"))
    feature = (text(child(r1, "FeatureType")) or "SUR").upper()
    meta["feature_type"] = feature
    meta["header"] = flatten(r2) if r2 is not None else {}
    if feature not in ("SUR", "PRF"):
        raise fail(
            path, f"FeatureType {feature!r}: only surfaces (SUR) and profiles (PRF) are read"
        )
    axes_el = child_path(r1, "Axes")
    meta["axes"] = _axes(path, axes_el, feature)
    dx = abs(_float_field(path, child_path(axes_el, "CX", "Increment"), "CX Increment", None))
    if not dx > 0:
        raise fail(path, "CX Increment is 0")
    cz = child(axes_el, "CZ")
    dtype_code = (text(child(cz, "DataType")) or "").upper()
    cz_inc = _float_field(path, child(cz, "Increment"), "CZ Increment", 1.0)
    cz_off = _float_field(path, child(cz, "Offset"), "CZ Offset", 0.0)
    return axes_el, dx, _ZAxis(dtype_code, cz_inc, cz_off)


def _grid_size(path: str, r3: ET.Element, meta: dict[str, Any]) -> tuple[int, int]:
    """(SizeX, SizeY) of Record3's MatrixDimension; a single layer only."""
    dims = child_path(r3, "MatrixDimension")
    if dims is None:
        if child_path(r3, "ListDimension") is not None:
            raise fail(path, "the points are a list (ListDimension), not a grid")
        raise fail(path, "main.xml has no Record3/MatrixDimension")
    nx = _int_field(path, child(dims, "SizeX"), "SizeX")
    ny = _int_field(path, child(dims, "SizeY"), "SizeY")
    nz = _int_field(path, child(dims, "SizeZ"), "SizeZ")
    meta["size"] = {"SizeX": nx, "SizeY": ny, "SizeZ": nz}
    if nz != 1:
        raise fail(path, f"SizeZ = {nz} layers; only single-layer grids are read")
    return nx, ny


def _linked_heights(
    arc: _Archive, link: ET.Element, dtype_code: str, nx: int, ny: int
) -> tuple[NDArray[Any], NDArray[np.bool_] | None]:
    """(heights as stored, validity or None) from the binary members DataLink names."""
    path, n = arc.path, nx * ny
    if dtype_code not in _X3P_DTYPES:
        raise fail(path, f"CZ DataType {dtype_code or None!r}: expected I, L, F or D")
    dt = np.dtype(_X3P_DTYPES[dtype_code])
    pdl = text(child(link, "PointDataLink"))
    if pdl is None:
        raise fail(path, "Record3/DataLink has no PointDataLink")
    member, blob = arc.linked(pdl, n * dt.itemsize)
    arc.check_md5(member, blob, text(child(link, "MD5ChecksumPointData")))
    raw: NDArray[Any] = np.frombuffer(blob, dtype=dt).reshape(ny, nx)
    vpl = text(child(link, "ValidPointsLink"))
    if vpl is None:
        return raw, None
    vmember, bits = arc.linked(vpl, (n + 7) // 8)
    arc.check_md5(vmember, bits, text(child(link, "MD5ChecksumValidPoints")))
    # bit k of byte b is point 8b + k (least significant bit first), 1 = valid
    valid = (
        np.unpackbits(np.frombuffer(bits, np.uint8), bitorder="little")[:n]
        .astype(bool)
        .reshape(ny, nx)
    )
    return raw, valid


def _listed_heights(path: str, r3: ET.Element, nx: int, ny: int) -> NDArray[np.float64]:
    """The heights of Record3's DataList (``Datum`` elements, NaN where empty)."""
    n = nx * ny
    dl = child_path(r3, "DataList")
    if dl is None:
        raise fail(path, "Record3 has neither DataLink nor DataList: no heights")
    datums = [c for c in dl if local(c.tag) == "Datum"]
    if len(datums) != n:
        raise fail(path, f"DataList has {len(datums)} points, SizeX·SizeY = {n}")
    vals = np.full(n, np.nan)
    for k, d in enumerate(datums):
        t = text(d)
        if t is not None:
            try:
                vals[k] = float(t.rsplit(";", 1)[-1])
            except ValueError:
                raise fail(path, f"DataList point {k}: {t!r} is not a number") from None
    return vals.reshape(ny, nx)


def _scale(
    raw: NDArray[Any], zax: _ZAxis, dtype_code: str, meta: dict[str, Any]
) -> NDArray[np.float64]:
    """Integer data scaled by the CZ Increment and Offset; float data plus the Offset."""
    if dtype_code in ("I", "L"):
        z: NDArray[np.float64] = raw.astype(np.float64) * zax.increment + zax.offset
        return z
    z = raw.astype(np.float64) + zax.offset
    if zax.increment != 1.0:
        meta["cz_increment_ignored"] = zax.increment
    return z


def _record4(arc: _Archive, r4: ET.Element | None, xml_bytes: bytes) -> None:
    """Checks main.xml against the checksum file Record4 names."""
    cfile = text(child(r4, "ChecksumFile"))
    if cfile is None:
        return
    cmember = arc.member(cfile)
    if cmember is None:
        arc.checksums[arc.main] = "absent"
        return
    txt = arc.read(cmember).decode("ascii", "replace").split()
    arc.check_md5(arc.main, xml_bytes, txt[0] if txt else None)


def _mask_member(arc: _Archive, opts: Options) -> str | None:
    """The mask image to read: ``mask.png`` beside main.xml, or its only PNG."""
    if isinstance(opts.mask, str) and opts.mask == "ignore":
        return None
    pngs = [
        m
        for m in arc.names
        if m.lower().endswith(".png") and m.startswith(arc.prefix) and "/." not in m
    ]
    chosen = [m for m in pngs if m.rsplit("/", 1)[-1].lower() == "mask.png"] or (
        pngs if len(pngs) == 1 else []
    )
    if chosen:
        return chosen[0]
    if not isinstance(opts.mask, str) or opts.mask != "auto":
        raise fail(arc.path, f"mask={opts.mask!r} given but the file has no mask image")
    return None


def read_x3p(path: str, data: bytes, opts: Options) -> Scan:
    """A surface (SUR) or profile (PRF) on a regular grid (see :func:`load_scan`)."""
    arc = _Archive.open(path, data)
    if opts.unit_factor is not None and opts.unit_factor != 1.0:
        raise fail(path, f"x3p stores metres; length_unit={opts.length_unit!r} does not apply")
    with arc.zf:
        arc.find_main()
        xml_bytes = arc.read(arc.main)
        r1, r2, r3, r4 = _records(path, arc.main, xml_bytes)
        meta: dict[str, Any] = {"format": "x3p", "member": arc.main}
        axes_el, dx, zax = _record1(path, r1, r2, meta)
        nx, ny = _grid_size(path, r3, meta)
        dtype_code = zax.dtype_code
        link = child_path(r3, "DataLink")
        valid: NDArray[np.bool_] | None = None
        if link is not None:
            raw, valid = _linked_heights(arc, link, dtype_code, nx, ny)
        else:
            raw = _listed_heights(path, r3, nx, ny)
            if dtype_code not in _X3P_DTYPES:
                dtype_code = "D"
        z = _scale(raw, zax, dtype_code, meta)
        apply_dropout_values(z, raw, opts)
        if valid is not None:
            z[~valid] = np.nan
            meta["n_flagged_invalid"] = int((~valid).sum())
        meta["n_nan_in_data"] = int(np.isnan(raw).sum()) if raw.dtype.kind == "f" else 0
        _record4(arc, r4, xml_bytes)
        meta["checksums"] = arc.checksums
        member = _mask_member(arc, opts)
        if member is not None:
            invalid = mask_invalid(path, arc.read(member), member, r3, (ny, nx), opts, meta)
            if invalid is not None:
                z[invalid] = np.nan

    meta["units"] = {"x": "m", "y": "m", "z": "m"}
    z = finish_z(path, z, opts, meta)
    meta["n_invalid"] = int(np.isnan(z).sum())
    dx = agree("dx", opts.dx, dx, path, 1e-6)
    if ny == 1:
        return Scan(z.reshape(nx), dx, None, meta, Path(path))
    dy = abs(_float_field(path, child_path(axes_el, "CY", "Increment"), "CY Increment", None))
    if not dy > 0:
        raise fail(path, "CY Increment is 0")
    dy = agree("dy", opts.dy, dy, path, 1e-6)
    return Scan(z, dx, dy, meta, Path(path))
