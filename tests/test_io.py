"""Tests of rubbertrac_rs.io: load_scan, Scan, save_scan, ScanFormatError.

Every expectation is computed here from the file by a simple independent reading (plain
``str.split``, ``zipfile`` + ``np.frombuffer``, Pillow for PNG where installed, a reference
PNG encoder written for clarity), never copied from the loader.
"""

from __future__ import annotations

import gzip
import hashlib
import math
import pickle
import re
import struct
import tempfile
import warnings
import zipfile
import zlib
from decimal import Decimal
from pathlib import Path

import numpy as np
import pytest
import rubbertrac_rs as rt
from hypothesis import given
from hypothesis import strategies as st
from rubbertrac_rs import InvalidDataError, InvalidParameterError, Scan, ScanFormatError
from rubbertrac_rs.io import X_UNIFORM_RTOL, _decode_png, _PNGError

CAPTIF = ["20211011_aylesbury_dec_station_0.dat", "20211011_aylesbury_dec_station_1.dat"]


# ------------------------------------------------------------------------------------------
# Independent readers
# ------------------------------------------------------------------------------------------


def simple_captif(path: Path) -> tuple[list[str], np.ndarray, np.ndarray, dict[str, str]]:
    """Names, distance (mm), depth (m) and header of a CAPTIF file, read plainly."""
    lines = path.read_text().splitlines()
    k = next(i for i, ln in enumerate(lines) if ln.startswith("*****DATA*****"))
    header = {}
    for ln in lines[:k]:
        key, value = ln.split("\t")[:2]
        header[key] = value
    names = lines[k + 1].split("\t")
    rows = [ln.split("\t") for ln in lines[k + 2 :] if ln.strip()]
    dist = np.array([float(r[1]) for r in rows])
    # metres straight from the printed decimal: "-3.015" → float("-3.015e-3")
    depth_m = np.array([float(r[2] + "e-3") if r[2] != "NaN" else np.nan for r in rows])
    return names, dist, depth_m, header


def simple_x3p(path: Path) -> tuple[dict[str, str], np.ndarray, dict[str, bytes]]:
    """Fields of main.xml found by regular expressions, the raw grid, and the members."""
    with zipfile.ZipFile(path) as zf:
        members = {n: zf.read(n) for n in zf.namelist() if not n.endswith("/")}
    main = next(n for n in members if n.endswith("main.xml") and "__MACOSX" not in n)
    xml = members[main].decode()
    fields = {}
    for tag in ("SizeX", "SizeY"):
        fields[tag] = re.search(rf"<{tag}>(\d+)</{tag}>", xml).group(1)
    axes = {}
    for ax in ("CX", "CY", "CZ"):
        block = re.search(rf"<{ax}>(.*?)</{ax}>", xml, re.S).group(1)
        axes[ax + "Increment"] = re.search(r"<Increment>([^<]*)</Increment>", block).group(1)
        axes[ax + "DataType"] = re.search(r"<DataType>([^<]*)</DataType>", block).group(1)
    fields.update(axes)
    folder = main[: -len("main.xml")]
    dtype = {"D": "<f8", "F": "<f4", "L": "<i4", "I": "<i2"}[fields["CZDataType"]]
    raw = np.frombuffer(members[folder + "bindata/data.bin"], dtype=dtype)
    grid = raw.reshape(int(fields["SizeY"]), int(fields["SizeX"])).astype(np.float64)
    return fields, grid, members


# ------------------------------------------------------------------------------------------
# Reference PNG encoder (clarity over speed) and x3p writer for synthetic files
# ------------------------------------------------------------------------------------------

ADAM7 = [(0, 0, 8, 8), (4, 0, 8, 8), (0, 4, 4, 8), (2, 0, 4, 4), (0, 2, 2, 4), (1, 0, 2, 2)]
ADAM7 += [(0, 1, 1, 2)]
CHANNELS = {0: 1, 2: 3, 3: 1, 4: 2, 6: 4}
DEPTHS = {0: [1, 2, 4, 8, 16], 2: [8, 16], 3: [1, 2, 4, 8], 4: [8, 16], 6: [8, 16]}


def chunk(kind: bytes, body: bytes) -> bytes:
    return struct.pack(">I", len(body)) + kind + body + struct.pack(">I", zlib.crc32(kind + body))


def pack_row(samples: np.ndarray, depth: int) -> list[int]:
    """One row of samples (pixels × channels) as PNG bytes."""
    flat = [int(v) for v in samples.reshape(-1)]
    if depth == 8:
        return flat
    if depth == 16:
        return [b for v in flat for b in (v >> 8, v & 0xFF)]
    bits = "".join(format(v, f"0{depth}b") for v in flat)
    bits += "0" * (-len(bits) % 8)
    return [int(bits[i : i + 8], 2) for i in range(0, len(bits), 8)]


def filter_row(kind: int, row: list[int], prev: list[int], bpp: int) -> list[int]:
    out = []
    for i, x in enumerate(row):
        a = row[i - bpp] if i >= bpp else 0
        b = prev[i]
        c = prev[i - bpp] if i >= bpp else 0
        if kind == 0:
            pred = 0
        elif kind == 1:
            pred = a
        elif kind == 2:
            pred = b
        elif kind == 3:
            pred = (a + b) // 2
        else:
            p = a + b - c
            pa, pb, pc = abs(p - a), abs(p - b), abs(p - c)
            pred = a if pa <= pb and pa <= pc else (b if pb <= pc else c)
        out.append((x - pred) % 256)
    return out


def encode_png(
    samples: np.ndarray,
    colour: int,
    depth: int,
    *,
    filters: list[int] | None = None,
    interlace: bool = False,
    palette: np.ndarray | None = None,
    trns: bytes | None = None,
) -> bytes:
    h, w, ch = samples.shape
    bpp = max(1, ch * depth // 8)
    passes = ADAM7 if interlace else [(0, 0, 1, 1)]
    raw = bytearray()
    k = 0
    for x0, y0, sx, sy in passes:
        sub = samples[y0::sy, x0::sx]
        if sub.shape[0] == 0 or sub.shape[1] == 0:
            continue
        prev = [0] * len(pack_row(sub[0], depth))
        for r in range(sub.shape[0]):
            row = pack_row(sub[r], depth)
            kind = filters[k % len(filters)] if filters else 0
            k += 1
            raw.append(kind)
            raw.extend(filter_row(kind, row, prev, bpp))
            prev = row
    out = b"\x89PNG\r\n\x1a\n"
    out += chunk(b"IHDR", struct.pack(">IIBBBBB", w, h, depth, colour, 0, 0, int(interlace)))
    if palette is not None:
        out += chunk(b"PLTE", palette.astype(np.uint8).tobytes())
    if trns is not None:
        out += chunk(b"tRNS", trns)
    out += chunk(b"tEXt", b"Comment\x00ancillary chunks are skipped")
    data = zlib.compress(bytes(raw))
    out += chunk(b"IDAT", data[: len(data) // 2]) + chunk(b"IDAT", data[len(data) // 2 :])
    return out + chunk(b"IEND", b"")


def x3p_xml(
    *,
    nx: int,
    ny: int,
    dtype: str,
    dx: float,
    dy: float,
    inc: float = 1.0,
    off: float = 0.0,
    feature: str = "SUR",
    data_md5: str | None = None,
    valid_link: str | None = None,
    valid_md5: str | None = None,
    extra_r3: str = "",
    datalist: list[str] | None = None,
) -> str:
    if datalist is None:
        link = "<DataLink><PointDataLink>bindata/data.bin</PointDataLink>"
        if data_md5:
            link += f"<MD5ChecksumPointData>{data_md5}</MD5ChecksumPointData>"
        if valid_link:
            link += f"<ValidPointsLink>{valid_link}</ValidPointsLink>"
        if valid_md5:
            link += f"<MD5ChecksumValidPoints>{valid_md5}</MD5ChecksumValidPoints>"
        link += "</DataLink>"
    else:
        link = "<DataList>" + "".join(f"<Datum>{d}</Datum>" for d in datalist) + "</DataList>"
    return (
        '<?xml version="1.0" encoding="UTF-8"?>\n'
        '<p:ISO5436_2 xmlns:p="http://www.opengps.eu/2008/ISO5436_2">'
        f"<Record1><Revision>ISO5436 - 2000</Revision><FeatureType>{feature}</FeatureType>"
        "<Axes>"
        f"<CX><AxisType>I</AxisType><DataType>D</DataType><Increment>{dx!r}</Increment>"
        "<Offset>0</Offset></CX>"
        f"<CY><AxisType>I</AxisType><DataType>D</DataType><Increment>{dy!r}</Increment>"
        "<Offset>0</Offset></CY>"
        f"<CZ><AxisType>A</AxisType><DataType>{dtype}</DataType><Increment>{inc!r}</Increment>"
        f"<Offset>{off!r}</Offset></CZ>"
        "</Axes></Record1>"
        "<Record2><Date>2024-01-01T00:00:00</Date><Creator>test</Creator>"
        "<Instrument><Manufacturer>Acme</Manufacturer><Model>M</Model></Instrument></Record2>"
        f"<Record3><MatrixDimension><SizeX>{nx}</SizeX><SizeY>{ny}</SizeY><SizeZ>1</SizeZ>"
        f"</MatrixDimension>{link}{extra_r3}</Record3>"
        "<Record4><ChecksumFile>md5checksum.hex</ChecksumFile></Record4>"
        "</p:ISO5436_2>"
    )


def write_zip(path: Path, members: dict[str, bytes]) -> Path:
    with zipfile.ZipFile(path, "w", zipfile.ZIP_DEFLATED) as zf:
        for name, blob in members.items():
            zf.writestr(name, blob)
    return path


def md5(b: bytes) -> str:
    return hashlib.md5(b).hexdigest()


# ------------------------------------------------------------------------------------------
# The real files
# ------------------------------------------------------------------------------------------


@pytest.mark.parametrize("name", CAPTIF)
def test_captif_profiles_match_a_plain_reading(data_dir: Path, name: str) -> None:
    path = data_dir / "captif" / name
    names, dist, depth, header = simple_captif(path)
    s = rt.load_scan(path)

    assert s.is_profile and s.shape == (depth.size,)
    assert 50_000 < depth.size < 52_000
    np.testing.assert_array_equal(np.isnan(s.z), np.isnan(depth))  # NaN where the file says
    np.testing.assert_allclose(s.z, depth, rtol=1e-15, atol=0)
    slope_mm = np.polyfit(np.arange(dist.size), dist, 1)[0]
    assert s.dx == pytest.approx(slope_mm * 1e-3, rel=1e-9)
    assert s.dx == pytest.approx(0.0375e-3, rel=2e-3)
    assert 0.08 <= s.dropout_fraction <= 0.11
    assert s.dropout_fraction == pytest.approx(np.isnan(depth).mean(), abs=0)
    assert s.length == pytest.approx(depth.size * s.dx)
    finite = s.z[np.isfinite(s.z)]
    assert 1e-4 < float(np.std(finite)) < 1e-2  # mm-scale texture, in metres
    assert float(np.nanstd(depth)) == pytest.approx(float(np.std(finite)), rel=1e-12)
    assert float(np.max(np.abs(finite))) < 0.06  # the 47.5 mm plates, not 47.5 m

    assert s.metadata["format"] == "text" and s.metadata["dialect"] == "captif"
    assert s.metadata["header"] == header
    assert s.metadata["columns"] == names
    assert s.metadata["x_column"] == names[1] and s.metadata["z_column"] == names[2]
    assert s.metadata["units"] == {"x": "mm", "z": "mm"}
    assert s.metadata["nan_tokens_found"] == {"NaN": path.read_text().count("NaN")}
    assert s.metadata["x0"] == pytest.approx(0.0, abs=1e-9)
    assert s.source == path
    assert name in repr(s) and "dropouts" in repr(s)


@pytest.mark.parametrize("name", CAPTIF)
def test_captif_depth_read_as_height_with_plates_up(data_dir: Path, name: str) -> None:
    """The raised reference plates (> 30 mm, captif-slp's PLATE_THRESHOLD) lie at both ends."""
    s = rt.load_scan(data_dir / "captif" / name)
    high = np.flatnonzero(s.z > 30e-3)
    n = s.z.size
    assert high.size > 0
    assert high.min() < 0.05 * n and high.max() > 0.95 * n
    assert not np.any(s.z[int(0.05 * n) : int(0.95 * n)] > 30e-3)
    assert "positive up" in s.metadata["z_sign"]
    flipped = rt.load_scan(data_dir / "captif" / name, flip_z=True)
    np.testing.assert_array_equal(flipped.z, -s.z)


def test_x3p_pyramid_matches_plain_reading(data_dir: Path) -> None:
    path = data_dir / "x3p" / "pyramid.x3p"
    fields, grid, _ = simple_x3p(path)
    s = rt.load_scan(path)
    assert s.shape == (int(fields["SizeY"]), int(fields["SizeX"]))
    np.testing.assert_array_equal(s.z, grid)
    assert s.dx == float(fields["CXIncrement"]) and s.dy == float(fields["CYIncrement"])
    assert s.metadata["checksums"] == {"bindata/data.bin": "ok", "main.xml": "ok"}
    assert s.n_dropouts == 0


def test_x3p_sample_land_grid_spacing_and_invalid_points(data_dir: Path) -> None:
    path = data_dir / "x3p" / "sample-land.x3p"
    fields, grid, _ = simple_x3p(path)
    s = rt.load_scan(path)
    assert (int(fields["SizeX"]), int(fields["SizeY"])) == (918, 256)
    assert s.shape == (256, 918)  # rows are profiles along x
    assert s.dx == float(fields["CXIncrement"]) == 2.58e-6
    assert s.dy == float(fields["CYIncrement"])
    np.testing.assert_array_equal(s.z, grid)  # NaN where the data are NaN
    assert s.dropout_fraction == pytest.approx(np.isnan(grid).mean(), abs=0)
    assert 0.10 < s.dropout_fraction < 0.12
    assert s.metadata["member"] == "sample-land/main.xml"
    assert set(s.metadata["checksums"].values()) == {"ok"}
    m = s.metadata["mask"]
    assert m["background"] == "#cd7f32" and m["annotations"]["#629d4b"] == "right groove"
    assert m["rgb"].shape == (256, 918, 3) and m["n_masked"] == 0
    assert sum(m["fractions"].values()) == pytest.approx(1.0)


def pillow_rgb(blob: bytes) -> np.ndarray:
    image_mod = pytest.importorskip("PIL.Image")
    with image_mod.open(BytesIO_(blob)) as im:
        return np.asarray(im.convert("RGB"))


def BytesIO_(b: bytes):  # noqa: N802 - tiny alias keeps the import local to the tests that use it
    from io import BytesIO

    return BytesIO(b)


def test_x3p_mask_image_decoded_like_pillow(data_dir: Path) -> None:
    _, _, members = simple_x3p(data_dir / "x3p" / "sample-land.x3p")
    expected = pillow_rgb(members["sample-land/bindata/mask.png"])
    s = rt.load_scan(data_dir / "x3p" / "sample-land.x3p")
    np.testing.assert_array_equal(s.metadata["mask"]["rgb"], expected)


def test_x3p_mask_background_invalidates_annotated_regions(data_dir: Path) -> None:
    path = data_dir / "x3p" / "sample-land.x3p"
    _, grid, members = simple_x3p(path)
    rgb = pillow_rgb(members["sample-land/bindata/mask.png"])
    annotated = np.any(rgb != np.array([0xCD, 0x7F, 0x32]), axis=2)
    s = rt.load_scan(path, mask="background")
    np.testing.assert_array_equal(np.isnan(s.z), np.isnan(grid) | annotated)
    assert s.metadata["mask"]["n_masked"] == int(annotated.sum())
    # only by label: the right groove
    g = rt.load_scan(path, mask=["Right Groove"])
    groove = np.all(rgb == np.array([0x62, 0x9D, 0x4B]), axis=2)
    np.testing.assert_array_equal(np.isnan(g.z), np.isnan(grid) | groove)
    # the right groove is on the right: high x
    assert np.flatnonzero(groove.any(axis=0)).min() > 0.8 * rgb.shape[1]
    ignored = rt.load_scan(path, mask="ignore")
    assert "mask" not in ignored.metadata


def test_x3p_unknown_mask_label_is_refused(data_dir: Path) -> None:
    path = data_dir / "x3p" / "sample-land.x3p"
    with pytest.raises(ScanFormatError, match=r"sample-land\.x3p.*no annotation 'grooves'"):
        rt.load_scan(path, mask=["grooves"])
    with pytest.raises(InvalidParameterError):
        rt.load_scan(path, mask="everything")


# ------------------------------------------------------------------------------------------
# Synthetic x3p
# ------------------------------------------------------------------------------------------


def test_x3p_integer_heights_scaled_with_validity_bits(tmp_path: Path) -> None:
    rng = np.random.default_rng(1)
    ny, nx = 7, 13
    raw = rng.integers(-3000, 3000, size=(ny, nx)).astype("<i2")
    valid = rng.random((ny, nx)) > 0.2
    bits = np.packbits(valid.reshape(-1), bitorder="little").tobytes()
    data = raw.tobytes()
    xml = x3p_xml(
        nx=nx,
        ny=ny,
        dtype="I",
        dx=1.5e-6,
        dy=3e-6,
        inc=2e-8,
        off=1e-5,
        data_md5=md5(data),
        valid_link="bindata/valid.bin",
        valid_md5=md5(bits),
    ).encode()
    path = write_zip(
        tmp_path / "int.x3p",
        {
            "scan/main.xml": xml,
            "scan/bindata/data.bin": data,
            "scan/bindata/valid.bin": bits,
            "scan/md5checksum.hex": f"{md5(xml)} *main.xml\n".encode(),
        },
    )
    s = rt.load_scan(path)
    expected = np.where(valid, raw.astype(float) * 2e-8 + 1e-5, np.nan)
    np.testing.assert_allclose(s.z, expected, rtol=1e-15)
    np.testing.assert_array_equal(np.isnan(s.z), ~valid)
    assert (s.dx, s.dy) == (1.5e-6, 3e-6)
    assert set(s.metadata["checksums"].values()) == {"ok"}
    assert s.metadata["n_flagged_invalid"] == int((~valid).sum())
    assert s.metadata["header"]["Instrument/Manufacturer"] == "Acme"


def test_x3p_checksum_mismatch_warns_and_is_recorded(tmp_path: Path) -> None:
    z = np.linspace(0, 1e-5, 12).reshape(3, 4)
    data = z.astype("<f8").tobytes()
    xml = x3p_xml(nx=4, ny=3, dtype="D", dx=1e-6, dy=1e-6, data_md5="0" * 32).encode()
    path = write_zip(tmp_path / "bad_md5.x3p", {"main.xml": xml, "bindata/data.bin": data})
    with pytest.warns(UserWarning, match=r"bad_md5\.x3p.*MD5 of bindata/data\.bin"):
        s = rt.load_scan(path)
    assert s.metadata["checksums"]["bindata/data.bin"] == "mismatch"
    assert s.metadata["checksums"]["main.xml"] == "absent"
    np.testing.assert_array_equal(s.z, z)


def test_x3p_binary_mask_marks_black_pixels_invalid(tmp_path: Path) -> None:
    rng = np.random.default_rng(2)
    ny, nx = 9, 21
    z = rng.normal(0, 1e-6, (ny, nx)).astype("<f4")
    keep = rng.random((ny, nx)) > 0.3
    png = encode_png(keep[..., None].astype(np.uint8), 0, 1, filters=[0, 1, 2, 3, 4])
    xml = x3p_xml(nx=nx, ny=ny, dtype="F", dx=1e-6, dy=2e-6).encode()
    path = write_zip(
        tmp_path / "binmask.x3p",
        {"main.xml": xml, "bindata/data.bin": z.tobytes(), "bindata/mask.png": png},
    )
    s = rt.load_scan(path)
    np.testing.assert_array_equal(np.isnan(s.z), ~keep)
    np.testing.assert_array_equal(s.z[keep], z.astype(np.float64)[keep])
    assert s.metadata["mask"]["n_masked"] == int((~keep).sum())
    assert rt.load_scan(path, mask="ignore").n_dropouts == 0


def test_x3p_profile_and_data_list(tmp_path: Path) -> None:
    vals = [1e-6, 2e-6, None, 4e-6, 5e-6]
    datums = ["" if v is None else f"0;0;{v!r}" for v in vals]
    xml = x3p_xml(nx=5, ny=1, dtype="D", dx=2e-6, dy=1.0, feature="PRF", datalist=datums)
    path = write_zip(tmp_path / "prf.x3p", {"main.xml": xml.encode()})
    s = rt.load_scan(path)
    assert s.is_profile and s.dy is None and s.dx == 2e-6
    np.testing.assert_array_equal(s.z, [np.nan if v is None else v for v in vals])


def test_x3p_refusals_name_the_file_and_reason(tmp_path: Path) -> None:
    data = np.zeros(6, "<f8").tobytes()
    xml = x3p_xml(nx=3, ny=3, dtype="D", dx=1e-6, dy=1e-6).encode()
    p = write_zip(tmp_path / "short.x3p", {"main.xml": xml, "bindata/data.bin": data})
    with pytest.raises(ScanFormatError, match=r"short\.x3p: .*48 bytes .* need 72"):
        rt.load_scan(p)
    xml = x3p_xml(nx=2, ny=3, dtype="Q", dx=1e-6, dy=1e-6).encode()
    p = write_zip(tmp_path / "dtype.x3p", {"main.xml": xml, "bindata/data.bin": data})
    with pytest.raises(ScanFormatError, match=r"dtype\.x3p: CZ DataType 'Q'"):
        rt.load_scan(p)
    p = write_zip(tmp_path / "nobin.x3p", {"main.xml": xml.replace(b">Q<", b">D<")})
    with pytest.raises(ScanFormatError, match=r"nobin\.x3p: main\.xml links 'bindata/data\.bin'"):
        rt.load_scan(p)
    p = write_zip(tmp_path / "broken.x3p", {"main.xml": b"<ISO5436_2><Record1>"})
    with pytest.raises(ScanFormatError, match=r"broken\.x3p: main\.xml is not valid XML"):
        rt.load_scan(p)
    with pytest.raises(ScanFormatError, match=r"x3p stores metres"):
        rt.load_scan(tmp_path / "short.x3p", length_unit="mm")


# ------------------------------------------------------------------------------------------
# PNG decoder
# ------------------------------------------------------------------------------------------


def expected_pixels(
    samples: np.ndarray, colour: int, depth: int, palette: np.ndarray | None, trns: bytes | None
) -> np.ndarray:
    """What the decoder promises: palette expanded, grey scaled to 8 bits, 16 → high byte."""
    if colour == 3:
        assert palette is not None
        out = palette[samples[..., 0]]
        if trns is not None:
            alpha = np.full(len(palette), 255)
            t = np.frombuffer(trns, np.uint8)
            alpha[: t.size] = t
            out = np.concatenate([out, alpha[samples[..., 0]][..., None]], axis=2)
        return out.astype(np.uint8)
    if depth == 16:
        return (samples >> 8).astype(np.uint8)
    scale = 255 // (2**depth - 1)
    return (samples * scale).astype(np.uint8)


@given(
    seed=st.integers(0, 2**32 - 1),
    colour=st.sampled_from([0, 2, 3, 4, 6]),
    depth_index=st.integers(0, 4),
    width=st.integers(1, 19),
    height=st.integers(1, 11),
    interlace=st.booleans(),
    filters=st.lists(st.integers(0, 4), min_size=1, max_size=6),
    with_trns=st.booleans(),
)
def test_png_decoder_inverts_reference_encoder(
    seed: int,
    colour: int,
    depth_index: int,
    width: int,
    height: int,
    interlace: bool,
    filters: list[int],
    with_trns: bool,
) -> None:
    rng = np.random.default_rng(seed)
    depth = DEPTHS[colour][depth_index % len(DEPTHS[colour])]
    ch = CHANNELS[colour]
    palette = trns = None
    if colour == 3:
        n_pal = int(rng.integers(1, 2**depth + 1))
        palette = rng.integers(0, 256, (n_pal, 3), dtype=np.uint8)
        samples = rng.integers(0, n_pal, (height, width, 1))
        if with_trns:
            trns = rng.integers(0, 256, int(rng.integers(1, n_pal + 1)), dtype=np.uint8).tobytes()
    else:
        samples = rng.integers(0, 2**depth, (height, width, ch))
    png = encode_png(
        samples, colour, depth, filters=filters, interlace=interlace, palette=palette, trns=trns
    )
    got = _decode_png(png)
    np.testing.assert_array_equal(got, expected_pixels(samples, colour, depth, palette, trns))


@pytest.mark.parametrize("mode", ["1", "L", "LA", "RGB", "RGBA", "P", "I;16"])
def test_png_decoder_matches_pillow(mode: str) -> None:
    image_mod = pytest.importorskip("PIL.Image")
    rng = np.random.default_rng(3)
    h, w = 37, 53
    if mode == "1":
        im = image_mod.fromarray(rng.random((h, w)) > 0.5)
    elif mode == "I;16":
        im = image_mod.fromarray(rng.integers(0, 2**16, (h, w)).astype("<u2"))
    elif mode == "P":
        im = image_mod.fromarray(rng.integers(0, 256, (h, w, 3), dtype=np.uint8)).quantize(50)
    else:
        shape = {"L": (h, w), "LA": (h, w, 2), "RGB": (h, w, 3), "RGBA": (h, w, 4)}[mode]
        im = image_mod.fromarray(rng.integers(0, 256, shape, dtype=np.uint8))
        assert im.mode == mode
    buf = BytesIO_(b"")
    im.save(buf, format="PNG")
    got = _decode_png(buf.getvalue())
    if mode == "1":
        want = np.asarray(im.convert("L"))[..., None]
    elif mode == "I;16":
        want = (np.asarray(im).astype(np.uint16) >> 8).astype(np.uint8)[..., None]
    elif mode == "P":
        want = np.asarray(im.convert("RGB"))
    elif mode == "L":
        want = np.asarray(im)[..., None]
    else:
        want = np.asarray(im)
    np.testing.assert_array_equal(got, want)


def test_png_decoder_refuses_corrupt_data() -> None:
    png = bytearray(encode_png(np.zeros((2, 3, 1), np.uint8), 0, 8))
    png[-20] ^= 0xFF  # inside the last IDAT chunk: CRC no longer matches
    with pytest.raises(_PNGError, match="CRC"):
        _decode_png(bytes(png))
    with pytest.raises(_PNGError, match="signature"):
        _decode_png(b"GIF89a")
    with pytest.raises(_PNGError, match="truncated"):
        _decode_png(encode_png(np.zeros((2, 3, 1), np.uint8), 0, 8)[:40])


# ------------------------------------------------------------------------------------------
# Delimited text
# ------------------------------------------------------------------------------------------

UNIT_EXPONENT = {"m": 0, "mm": -3, "um": -6, "µm": -6, "μm": -6, "nm": -9, "cm": -2}
UNITS = {u: 10.0**e for u, e in UNIT_EXPONENT.items()}
NAME_STYLES = ["{} ({})", "{} [{}]", "{}/{}", "{}_{}", "{}[{}]"]


@given(
    seed=st.integers(0, 2**32 - 1),
    n=st.integers(2, 200),
    delimiter=st.sampled_from([",", ";", "\t", " "]),
    unit=st.sampled_from(sorted(UNITS)),
    style=st.sampled_from(NAME_STYLES),
    token=st.sampled_from(["NaN", "nan", "", "-", "NA", "***", "n/a", "null", "--"]),
    with_x=st.booleans(),
    with_names=st.booleans(),
    header_lines=st.integers(0, 3),
)
def test_text_round_trip(
    seed: int,
    n: int,
    delimiter: str,
    unit: str,
    style: str,
    token: str,
    with_x: bool,
    with_names: bool,
    header_lines: int,
) -> None:
    rng = np.random.default_rng(seed)
    f = UNITS[unit]
    z = rng.normal(0, 1e-3, n)
    z[rng.random(n) < 0.1] = np.nan
    z[int(rng.integers(n))] = 1e-4  # at least one height
    dx = float(10 ** rng.uniform(-6, -3))
    if delimiter == " " and " " in style:
        style = "{}[{}]"
    if token == "" and (delimiter == " " or not with_x):
        token = "NaN"  # an empty field needs a delimiter around it
    decimals = max(0, math.ceil(-math.log10(0.02 * dx / f)))
    x_tokens = [f"{i * dx / f:.{decimals}f}" for i in range(n)]
    z_tokens = [token if np.isnan(v) else f"{v / f:.12g}" for v in z]

    lines = [f"Title: scan {k}" for k in range(header_lines)]
    if with_names:
        names = [style.format("x", unit), style.format("z", unit)]
        lines.append(delimiter.join(names if with_x else names[1:]))
    for xt, zt in zip(x_tokens, z_tokens, strict=True):
        lines.append(f"{xt}{delimiter}{zt}" if with_x else zt)
    kwargs: dict = {} if with_names else {"length_unit": unit}
    if not with_x:
        kwargs["dx"] = dx
    with tempfile.TemporaryDirectory() as d:
        path = Path(d) / "scan.txt"
        path.write_text("\n".join(lines) + "\n", encoding="utf-8")
        s = rt.load_scan(path, **kwargs)

    # metres straight from the printed decimal: "1.5" µm → float("1.5e-6")
    e = UNIT_EXPONENT[unit]
    expected = np.array([np.nan if t == token else float(Decimal(t).scaleb(e)) for t in z_tokens])
    np.testing.assert_array_equal(np.isnan(s.z), np.isnan(expected))
    np.testing.assert_allclose(s.z, expected, rtol=1e-15, atol=0)
    np.testing.assert_allclose(s.z, z, rtol=1e-11, atol=0)
    if with_x:
        x_printed = np.array([float(t) for t in x_tokens]) * f
        slope = np.polyfit(np.arange(n), x_printed, 1)[0] if n > 2 else x_printed[1]
        assert s.dx == pytest.approx(slope, rel=1e-9)
        assert s.dx == pytest.approx(dx, rel=0.02)
    else:
        assert s.dx == dx
    assert s.metadata["units"]["z"] == unit
    if header_lines:
        assert s.metadata["header"]["Title"] == f"scan {header_lines - 1}"
    if np.isnan(z).any():
        assert s.metadata["nan_tokens_found"] == {token: int(np.isnan(z).sum())}


def test_text_captif_like_rounding_accepted_and_dx_from_fit(tmp_path: Path) -> None:
    i = np.arange(5000)
    x = [f"{v:.3f}" for v in i * 0.0375]  # steps print as 0.037 and 0.038
    z = np.sin(i / 50.0)
    path = tmp_path / "rounded.csv"
    path.write_text(
        "x (mm),z (mm)\n" + "".join(f"{a},{float(b)!r}\n" for a, b in zip(x, z, strict=True))
    )
    s = rt.load_scan(path)
    assert s.dx == pytest.approx(0.0375e-3, rel=1e-5)
    # half the print resolution, plus the bias of round-half-even on the many exact ties
    assert s.metadata["x_max_deviation"] <= 0.5e-6 + X_UNIFORM_RTOL * 0.0375e-3


def test_text_non_uniform_x_is_refused_with_the_steps(tmp_path: Path) -> None:
    x = np.arange(100) * 0.5
    x[60:] += 0.5  # one point missing: a double step
    path = tmp_path / "gap.csv"
    path.write_text("x [mm];z [mm]\n" + "".join(f"{a:.2f};{a * 0.1:.3f}\n" for a in x))
    with pytest.raises(ScanFormatError) as e:
        rt.load_scan(path)
    msg = str(e.value)
    assert msg.startswith(str(path))
    assert "x column not uniform: step varies from 0.5 to 1 mm" in msg
    assert e.value.path == str(path) and e.value.reason in msg
    # a jitter of 2 % of a step, printed at a fine resolution, is refused too
    x = np.arange(100) * 0.5 + np.where(np.arange(100) == 30, 0.01, 0.0)
    path.write_text("x [mm];z [mm]\n" + "".join(f"{a:.4f};1\n" for a in x))
    with pytest.raises(ScanFormatError, match=r"line 32 is 0\.009\d* mm off the fitted grid"):
        rt.load_scan(path)
    # ... and accepted at 0.5 % of a step
    x = np.arange(100) * 0.5 + np.where(np.arange(100) == 30, 0.0025, 0.0)
    path.write_text("x [mm];z [mm]\n" + "".join(f"{a:.4f};1\n" for a in x))
    assert rt.load_scan(path).dx == pytest.approx(0.5e-3, rel=X_UNIFORM_RTOL)


def test_text_decreasing_x_is_reversed(tmp_path: Path) -> None:
    path = tmp_path / "down.txt"
    path.write_text("".join(f"{10 - k * 0.25:.2f} {k}\n" for k in range(9)), encoding="utf-8")
    s = rt.load_scan(path, length_unit="mm")
    np.testing.assert_array_equal(s.z, np.arange(9)[::-1] * 1e-3)
    assert s.dx == pytest.approx(0.25e-3) and s.metadata["x_reversed"]
    assert s.metadata["x0"] == pytest.approx(8e-3)


@pytest.mark.parametrize(
    ("token", "delimiter"),
    [("", ","), ("NaN", "\t"), ("nan", " "), ("-", ";"), ("NA", ","), ("***", "\t")]
    + [("N/A", ","), ("null", ";"), ("*", " "), ("--", ","), ("-nan", "\t")],
)
def test_text_dropout_tokens(tmp_path: Path, token: str, delimiter: str) -> None:
    vals = ["1.5", token, "2.5", token, "-3.5"]
    path = tmp_path / "tokens.dat"
    path.write_text("".join(f"{k * 0.1:.1f}{delimiter}{v}\n" for k, v in enumerate(vals)))
    s = rt.load_scan(path, length_unit="um")
    np.testing.assert_array_equal(s.z, [1.5e-6, np.nan, 2.5e-6, np.nan, -3.5e-6])
    assert s.metadata["nan_tokens_found"] == {token: 2}


def test_text_extra_tokens_and_sentinels(tmp_path: Path) -> None:
    path = tmp_path / "sentinel.txt"
    path.write_text("height (mm)\n1\nBAD\n-9999\n4\n")
    s = rt.load_scan(path, dx=1e-4, nan_tokens=["bad"], dropout_values=[-9999])
    np.testing.assert_array_equal(s.z, [1e-3, np.nan, np.nan, 4e-3])
    with pytest.raises(ScanFormatError, match=r"line 3: 'BAD' breaks the rows of numbers"):
        rt.load_scan(path, dx=1e-4)
    path.write_text("height (mm)\n1\n2\nBAD\n4\n")
    with pytest.raises(ScanFormatError, match=r"line 4: 'BAD' in column 'height \(mm\)'"):
        rt.load_scan(path, dx=1e-4)


def test_text_decimal_comma_with_semicolons(tmp_path: Path) -> None:
    path = tmp_path / "de.csv"
    path.write_text("Weg [mm];Höhe [µm]\n0,0;1,25\n0,5;-2,5\n1,0;NaN\n1,5;3\n", encoding="utf-8")
    s = rt.load_scan(path, columns=(0, 1))
    np.testing.assert_array_equal(s.z, [1.25e-6, -2.5e-6, np.nan, 3e-6])
    assert s.dx == pytest.approx(0.5e-3) and s.metadata["decimal"] == ","
    assert s.metadata["units"] == {"x": "mm", "z": "µm"}


def test_text_latin1_micro_sign(tmp_path: Path) -> None:
    path = tmp_path / "old.txt"
    path.write_bytes("x [mm]\tz [\u00b5m]\n0\t1\n0.1\t2\n0.2\t3\n".encode("latin-1"))
    s = rt.load_scan(path)
    np.testing.assert_allclose(s.z, [1e-6, 2e-6, 3e-6])
    assert s.dx == pytest.approx(1e-4)


def test_text_spacing_from_header(tmp_path: Path) -> None:
    path = tmp_path / "erpug.txt"
    path.write_text("profile_name: test\nsample_spacing_mm: 0.5\n1.0\n2.0\nNaN\n4.0\n")
    s = rt.load_scan(path, length_unit="mm")
    assert s.dx == pytest.approx(0.5e-3) and s.metadata["dx_from_header"] == "sample_spacing_mm"
    np.testing.assert_array_equal(s.z, [1e-3, 2e-3, np.nan, 4e-3])
    assert rt.load_scan(path, length_unit="mm", dx=2e-4).dx == 2e-4


def test_text_columns_by_name_and_three_columns(tmp_path: Path) -> None:
    path = tmp_path / "three.csv"
    path.write_text("a,b,c\n" + "".join(f"{k},{k * 0.1:.1f},{k * k}\n" for k in range(5)))
    with pytest.raises(ScanFormatError, match=r"three\.csv: 3 columns .*columns=\(x, z\)"):
        rt.load_scan(path, length_unit="mm")
    s = rt.load_scan(path, columns=("b", "c"), length_unit="mm")
    np.testing.assert_allclose(s.z, np.arange(5) ** 2 * 1e-3, rtol=1e-15)
    assert s.dx == pytest.approx(1e-4)
    s = rt.load_scan(path, columns=2, dx=1e-3, length_unit="mm")
    np.testing.assert_allclose(s.z, np.arange(5) ** 2 * 1e-3, rtol=1e-15)
    with pytest.raises(ScanFormatError, match="no column named 'q'"):
        rt.load_scan(path, columns=("b", "q"))


def test_text_index_column_then_heights_needs_dx(tmp_path: Path) -> None:
    path = tmp_path / "indexed.txt"
    path.write_text("Point No\tHeight (um)\n1\t5\n2\t6\n3\t7\n")
    with pytest.raises(ScanFormatError, match=r"indexed\.txt: heights only .* pass dx="):
        rt.load_scan(path)
    s = rt.load_scan(path, dx=1e-5)
    np.testing.assert_allclose(s.z, [5e-6, 6e-6, 7e-6])


def test_text_units_unknown_or_conflicting_are_refused(tmp_path: Path) -> None:
    path = tmp_path / "units.csv"
    path.write_text("x (furlong),z (mm)\n0,1\n1,2\n2,3\n")
    with pytest.raises(ScanFormatError, match=r"units\.csv: unknown length unit 'furlong'"):
        rt.load_scan(path)
    path.write_text("x (mm),z (mm)\n0,1\n1,2\n2,3\n")
    with pytest.raises(
        ScanFormatError, match=r"length_unit='um' but column '. \(mm\)' states 'mm'"
    ):
        rt.load_scan(path, length_unit="um")
    with pytest.raises(ScanFormatError, match=r"units\.csv: unknown length unit 'furlong'"):
        rt.load_scan(path, length_unit="furlong")


def test_text_rows_of_the_wrong_width_name_the_line(tmp_path: Path) -> None:
    path = tmp_path / "ragged.csv"
    path.write_text("x,z\n0,1\n1,2\n2,3,4\n3,4\n")
    with pytest.raises(ScanFormatError, match=r"ragged\.csv: line 4: 3 field\(s\)"):
        rt.load_scan(path, length_unit="mm")
    path.write_text("x,z\n0,1\n1,2\n2,oops\n")
    with pytest.raises(ScanFormatError, match=r"line 4: 'oops'"):
        rt.load_scan(path, length_unit="mm")


def test_text_metres_assumed_warns_when_implausible(tmp_path: Path) -> None:
    path = tmp_path / "mm_really.txt"
    path.write_text("\n".join(str(v) for v in [1.2, -3.4, 2.2, 0.5]) + "\n")
    with pytest.warns(UserWarning, match="length_unit"):
        s = rt.load_scan(path, dx=1e-4)
    assert s.metadata["units"]["z"] == "m (assumed)"
    path.write_text("\n".join(str(v) for v in [1.2e-3, -3.4e-3, 2.2e-3]) + "\n")
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        rt.load_scan(path, dx=1e-4)


def test_text_gzipped(tmp_path: Path) -> None:
    path = tmp_path / "scan.csv.gz"
    path.write_bytes(gzip.compress(b"x [um],z [um]\n0,1\n2,NaN\n4,3\n"))
    s = rt.load_scan(path)
    np.testing.assert_array_equal(s.z, [1e-6, np.nan, 3e-6])
    assert s.dx == pytest.approx(2e-6)


# ------------------------------------------------------------------------------------------
# .npy / .npz and save_scan
# ------------------------------------------------------------------------------------------


@given(
    seed=st.integers(0, 2**32 - 1),
    shape=st.sampled_from([(5,), (40,), (3, 7), (1, 9)]),
    with_dy=st.booleans(),
)
def test_npz_round_trip(seed: int, shape: tuple[int, ...], with_dy: bool) -> None:
    rng = np.random.default_rng(seed)
    z = rng.normal(0, 1e-4, shape)
    z.reshape(-1)[rng.random(z.size) < 0.2] = np.nan
    z.reshape(-1)[0] = 1e-5
    dy = 2e-5 if with_dy and len(shape) == 2 else None
    s = Scan(z, 1e-5, dy, {"note": "x", "header": {"k": "v"}, "n": np.int64(3)})
    with tempfile.TemporaryDirectory() as d:
        written = rt.save_scan(s, Path(d) / "scan")
        assert written.name == "scan.npz"
        back = rt.load_scan(written)
        with np.load(written) as raw:  # the file holds what it says
            np.testing.assert_array_equal(raw["z"], z)
            assert float(raw["dx"]) == 1e-5 and str(raw["unit"]) == "m"
    np.testing.assert_array_equal(back.z, z)
    assert (back.dx, back.dy) == (1e-5, dy)
    assert back.metadata["note"] == "x" and back.metadata["header"] == {"k": "v"}
    assert back.metadata["n"] == 3 and back.metadata["format"] == "npz"


def test_npz_with_unit_and_npy(tmp_path: Path) -> None:
    z = np.array([[1.0, 2.0, np.nan], [4.0, 5.0, 6.0]])
    p = tmp_path / "mm.npz"
    np.savez(p, z=z, dx=0.5, dy=1.0, unit="mm")
    s = rt.load_scan(p)
    np.testing.assert_allclose(s.z, z * 1e-3, rtol=1e-15)
    assert (s.dx, s.dy) == (0.5e-3, 1e-3)
    with pytest.raises(ScanFormatError, match="length_unit='um' but the file's 'unit' is 'mm'"):
        rt.load_scan(p, length_unit="um")
    q = tmp_path / "plain.npy"
    np.save(q, z)
    with pytest.raises(ScanFormatError, match=r"plain\.npy: an \.npy file holds no spacing"):
        rt.load_scan(q)
    s = rt.load_scan(q, dx=1e-5, dy=2e-5, length_unit="um")
    np.testing.assert_allclose(s.z, z * 1e-6, rtol=1e-15)
    assert (s.dx, s.dy, s.metadata["format"]) == (1e-5, 2e-5, "npy")


def test_save_scan_of_a_real_x3p_drops_the_mask_image(data_dir: Path, tmp_path: Path) -> None:
    s = rt.load_scan(data_dir / "x3p" / "sample-land.x3p")
    back = rt.load_scan(rt.save_scan(s, tmp_path / "land.npz"))
    np.testing.assert_array_equal(back.z, s.z)
    assert back.metadata["saved_format"] == "x3p"
    assert back.metadata["header"] == s.metadata["header"]
    assert "rgb" not in back.metadata["mask"]
    assert back.metadata["mask"]["annotations"] == s.metadata["mask"]["annotations"]


# ------------------------------------------------------------------------------------------
# Bad files
# ------------------------------------------------------------------------------------------


def _zip_without_main(p: Path) -> None:
    write_zip(p, {"readme.txt": b"hello", "bindata/data.bin": b"\x00" * 8})


BAD_FILES = {
    "empty.txt": (lambda p: p.write_bytes(b""), "empty file"),
    "garbage.bin": (
        lambda p: p.write_bytes(np.random.default_rng(0).bytes(4096)),
        "binary file",
    ),
    "nozip.x3p": (_zip_without_main, "without main.xml: not an x3p"),
    "words.txt": (lambda p: p.write_text("hello\nworld\n"), "no rows of numbers"),
    "blank.csv": (lambda p: p.write_text("\n  \n"), "no rows of numbers"),
    "fake.npy": (lambda p: p.write_text("1\n2\n"), "not a scan: the name says .npy"),
    "alldrop.csv": (lambda p: p.write_text("x,z\n0,NaN\n1,NaN\n"), "all 2 heights are dropouts"),
    "noz.npz": (lambda p: np.savez(p, height=np.ones(3), dx=1.0), "without a 'z' array"),
    "obj.npy": (
        lambda p: np.save(p, np.array([{"a": 1}], dtype=object), allow_pickle=True),
        "not a readable .npy",
    ),
    "cube.npy": (lambda p: np.save(p, np.zeros((2, 2, 2))), "shape (2, 2, 2)"),
}


@pytest.mark.parametrize("name", sorted(BAD_FILES))
def test_bad_files_raise_scan_format_error_naming_the_file(tmp_path: Path, name: str) -> None:
    make, reason = BAD_FILES[name]
    path = tmp_path / name
    make(path)
    with pytest.raises(ScanFormatError) as e:
        if name == "alldrop.csv":
            rt.load_scan(path, length_unit="mm")
        else:
            rt.load_scan(path, dx=1e-5)
    assert str(e.value).startswith(f"{path}: ")
    assert reason in str(e.value)
    assert isinstance(e.value, InvalidDataError) and isinstance(e.value, ValueError)


def test_missing_file_keeps_file_not_found(tmp_path: Path) -> None:
    with pytest.raises(FileNotFoundError):
        rt.load_scan(tmp_path / "nope.csv")


def test_scan_format_error_pickles() -> None:
    e = ScanFormatError("a/b.csv", "no rows of numbers found")
    back = pickle.loads(pickle.dumps(e))
    assert str(back) == "a/b.csv: no rows of numbers found"
    assert (back.path, back.reason) == ("a/b.csv", "no rows of numbers found")


def test_bad_arguments_are_parameter_errors(tmp_path: Path) -> None:
    path = tmp_path / "ok.txt"
    path.write_text("1\n2\n3\n")
    for kwargs in ({"dx": 0.0}, {"dx": -1e-3}, {"format": "tiff"}, {"skip_rows": -1}):
        with pytest.raises(InvalidParameterError):
            rt.load_scan(path, **kwargs)
    s = rt.load_scan(path, dx=1e-3, format="csv", skip_rows=1, length_unit="mm")
    np.testing.assert_array_equal(s.z, [2e-3, 3e-3])
    assert s.metadata["header_lines"] == ["1"]


# ------------------------------------------------------------------------------------------
# Scan itself
# ------------------------------------------------------------------------------------------


def test_scan_properties_and_immutability() -> None:
    z = np.array([[0.0, 1e-4, np.nan, 2e-4], [np.nan, np.nan, 1e-4, 0.0]])
    s = Scan(z, 1e-4, 5e-4, {"format": "demo"})
    assert s.shape == (2, 4) and s.n_profiles == 2 and not s.is_profile
    assert s.n_dropouts == 3 and s.dropout_fraction == 3 / 8
    assert s.length == pytest.approx(4e-4) and s.width == pytest.approx(1e-3)
    np.testing.assert_allclose(s.x, [0, 1e-4, 2e-4, 3e-4])
    np.testing.assert_array_equal(s.valid, np.isfinite(z))
    z[0, 0] = 1.0  # the scan holds its own copy
    assert s.z[0, 0] == 0.0
    with pytest.raises(ValueError):
        s.z[0, 0] = 1.0
    with pytest.raises(AttributeError):
        s.dx = 2.0  # type: ignore[misc]
    text = repr(s)
    assert "2 rows × 4 points" in text and "37.50 % dropouts" in text and "100 µm" in text


def test_scan_refuses_bad_inputs() -> None:
    with pytest.raises(InvalidDataError, match="infinite"):
        Scan(np.array([0.0, np.inf]), 1e-4)
    with pytest.raises(InvalidDataError):
        Scan(np.full(3, np.nan), 1e-4)
    with pytest.raises(InvalidParameterError):
        Scan(np.zeros(3), 0.0)
    with pytest.raises(InvalidParameterError, match="dy must be None"):
        Scan(np.zeros(3), 1e-4, 1e-4)
    with pytest.raises(InvalidDataError):
        Scan(np.zeros((2, 2, 2)), 1e-4)
