"""glemu.pixels against Mesa 22.3: the same glTexImage2D / glTexSubImage2D inputs stored by
Mesa (tests/probes_pixels.py) and by glemu.pixels, compared by what glGetTexImage packs,
the *_SIZE queries, the errors and what the 8-bit sampler reads. Mesa is asked live: the
reference values come from it, never from glemu."""

from __future__ import annotations

import numpy as np
import pytest

from glemu.api import image_data as client
from glemu.core import enums as E
from glemu.pixels import formats, teximage

FLOAT, UBYTE = E.GL_FLOAT, E.GL_UNSIGNED_BYTE
SENTINEL = 0xA5
_STORE_NAMES = ("ALIGNMENT", "ROW_LENGTH", "SKIP_ROWS", "SKIP_PIXELS", "SWAP_BYTES")
TIGHT = (1, 0, 0, 0, 0)


def store(prefix: str, values: tuple) -> dict[int, int]:
    return {getattr(E, f"GL_{prefix}_{n}"): v for n, v in zip(_STORE_NAMES, values, strict=True)}


def random_data(rng, fmt: int, kind: int, width: int, height: int, extra: int = 0) -> bytes:
    """Enough bytes for the image (``extra`` more), floats in [-0.1, 1.1] for GL_FLOAT."""
    count = width * height * formats.bytes_per_pixel(fmt, kind) + extra
    if kind == FLOAT:
        return rng.uniform(-0.1, 1.1, -(-count // 4)).astype(np.float32).tobytes()
    return rng.integers(0, 256, count, dtype=np.uint8).tobytes()


def glemu_results(cases: list) -> list:
    """What glemu.pixels gives for tex_images' cases, in its result shape."""
    results = []
    for internal, width, height, border, fmt, kind, data, unpack, subs, reads in cases:
        base = formats.internal_base(internal)
        w, h, _, values = teximage.strip_border(width, height, 1, border, store("UNPACK", unpack))
        raw = np.frombuffer(data, np.uint8)
        level = teximage.store_image(internal, base, w, h, fmt, kind, raw, values)
        errors = [E.GL_NO_ERROR]
        for x, y, sw, sh, sub_fmt, sub_kind, sub_data, sub_unpack in subs:
            sub = np.frombuffer(sub_data, np.uint8)
            sub_store = store("UNPACK", sub_unpack)
            teximage.store_subimage(level, x, y, sw, sh, sub_fmt, sub_kind, sub, sub_store)
            errors.append(E.GL_NO_ERROR)
        packed = []
        for read_fmt, read_kind, pack, size in reads:
            target = np.full(size, SENTINEL, np.uint8)
            teximage.get_image(level, read_fmt, read_kind, target, store("PACK", pack))
            packed.append((E.GL_NO_ERROR, target.tobytes()))
        results.append([errors, [w, h, internal, 0, *level.sizes()], packed])
    return results


def assert_same(cases: list, ours: list, theirs: list) -> None:
    names = {v: k for k, v in vars(E).items() if k.startswith("GL_") and isinstance(v, int)}
    bad = []
    for case, mine, mesa in zip(cases, ours, theirs, strict=True):
        if mine != mesa:
            internal, *_, fmt, kind = case[:6]
            detail = "state" if mine[1] != mesa[1] else "errors" if mine[0] != mesa[0] else "bytes"
            bad.append(f"{names.get(internal, internal)} {names[fmt]} {names[kind]}: {detail}")
    assert not bad, f"{len(bad)} of {len(cases)} differ:\n" + "\n".join(bad[:40])


PAIRS = [
    (E.GL_RGBA, UBYTE),
    (E.GL_RGB, UBYTE),
    (E.GL_BGRA, UBYTE),
    (E.GL_LUMINANCE, UBYTE),
    (E.GL_LUMINANCE_ALPHA, UBYTE),
    (E.GL_ALPHA, UBYTE),
    (E.GL_RED, UBYTE),
    (E.GL_RGBA, FLOAT),
    (E.GL_RGB, FLOAT),
    (E.GL_LUMINANCE_ALPHA, FLOAT),
    (E.GL_RGBA, E.GL_BYTE),
    (E.GL_RGBA, E.GL_SHORT),
    (E.GL_RGBA, E.GL_UNSIGNED_SHORT),
    (E.GL_LUMINANCE, E.GL_UNSIGNED_SHORT),
    (E.GL_ALPHA, E.GL_UNSIGNED_SHORT),
    (E.GL_LUMINANCE_ALPHA, E.GL_UNSIGNED_SHORT),
    (E.GL_RGBA, E.GL_UNSIGNED_INT),
    (E.GL_RGBA, E.GL_INT),
    *[(f, t) for t, p in formats.PACKED_TYPES.items() for f in sorted(p.formats)],
]


def test_every_internal_format_stores_as_mesa(mesa):
    """Every GL 1.1 internal format from every representative format/type: the storage Mesa
    picks (*_SIZE), its texels read back as float (exact codes) and as 8 bits."""
    rng = np.random.default_rng(11)
    width, height = 5, 3
    reads = [(E.GL_RGBA, FLOAT, TIGHT, width * height * 16), (E.GL_RGBA, UBYTE, TIGHT, 60)]
    cases = [
        (
            internal,
            width,
            height,
            0,
            fmt,
            kind,
            random_data(rng, fmt, kind, width, height),
            TIGHT,
            [],
            reads,
        )  # fmt: skip
        for internal in sorted(formats.COLOR_INTERNAL_FORMATS)
        for fmt, kind in PAIRS
    ]
    theirs = mesa.run_each("probes_pixels:tex_images", [(cases,)])[0]
    assert_same(cases, glemu_results(cases), theirs)


def _every_10_bit_code(kind: int) -> bytes:
    """1024 words of a 10-10-10-2 type whose first field takes every 10-bit code (the others
    the same codes in other orders)."""
    i = np.arange(1024)
    fields = (i, (i * 7) % 1024, 1023 - i, i % 4)
    shifts = formats.PACKED_TYPES[kind].shifts()
    return sum(f << s for f, s in zip(fields, shifts, strict=True)).astype("<u4").tobytes()


def test_10_bit_codes_into_16_bits_as_mesa(mesa):
    """Every 10-bit code of the 10-10-10-2 types stored into each storage of 16 bits, read
    back exactly: Mesa packs the float it unpacked them to by util_format's rounding (820
    is 52530.5: 52531), not _mesa_float_to_unorm's ties to even."""
    reads = [(E.GL_RGBA, E.GL_UNSIGNED_SHORT, TIGHT, 1024 * 8)]
    cases = [
        (internal, 32, 32, 0, fmt, kind, _every_10_bit_code(kind), TIGHT, [], reads)
        for internal in sorted(formats.COLOR_INTERNAL_FORMATS)
        for kind in (E.GL_UNSIGNED_INT_10_10_10_2, E.GL_UNSIGNED_INT_2_10_10_10_REV)
        for fmt in (E.GL_RGBA, E.GL_BGRA)
        if formats.choose_storage(internal, fmt, kind, False).bits == 16
    ]
    theirs = mesa.run_each("probes_pixels:tex_images", [(cases,)])[0]
    assert_same(cases, glemu_results(cases), theirs)


UNPACK_STATES = [
    (1, 0, 0, 0, 0),
    (2, 0, 0, 0, 0),
    (4, 0, 0, 0, 0),
    (8, 0, 0, 0, 0),
    (4, 9, 0, 0, 0),
    (8, 7, 2, 3, 0),
    (1, 0, 0, 0, 1),
    (2, 6, 0, 0, 1),
]
# Swap bytes with skips are left out: Mesa swaps the image into a malloc'd copy without the
# skips and then reads that with them, so skipped pixels read bytes it never wrote.


def test_unpack_state_as_mesa(mesa):
    """Alignment, row length, skips and swap bytes on 1-, 2-, 3-, 4- and 16-byte pixels."""
    rng = np.random.default_rng(12)
    width, height = 5, 3
    sources = [
        (E.GL_RGBA, UBYTE),
        (E.GL_RGB, UBYTE),
        (E.GL_LUMINANCE, UBYTE),
        (E.GL_RGB, E.GL_UNSIGNED_SHORT),
        (E.GL_RGBA, E.GL_UNSIGNED_SHORT),
        (E.GL_RGBA, E.GL_UNSIGNED_SHORT_4_4_4_4),
        (E.GL_RGB, E.GL_UNSIGNED_SHORT_5_6_5),
        (E.GL_RGBA, E.GL_UNSIGNED_INT_8_8_8_8),
        (E.GL_RGBA, FLOAT),
        (E.GL_LUMINANCE_ALPHA, E.GL_SHORT),
    ]
    reads = [(E.GL_RGBA, FLOAT, TIGHT, width * height * 16)]
    cases = [
        (
            internal,
            width,
            height,
            0,
            fmt,
            kind,
            random_data(rng, fmt, kind, width, height, extra=400),
            unpack,
            [],
            reads,
        )  # fmt: skip
        for internal in (E.GL_RGBA, E.GL_RGB, E.GL_RGBA8, E.GL_RGB5, E.GL_LUMINANCE16)
        for fmt, kind in sources
        for unpack in UNPACK_STATES
    ]
    theirs = mesa.run_each("probes_pixels:tex_images", [(cases,)])[0]
    assert_same(cases, glemu_results(cases), theirs)


READ_FORMATS = [*formats.FORMAT_SWIZZLES, E.GL_COLOR_INDEX]
READ_TYPES = [*formats.ARRAY_TYPES, *formats.PACKED_TYPES, E.GL_BITMAP]
PACK_STATES = [(1, 0, 0, 0, 0), (4, 0, 0, 0, 0), (8, 7, 1, 2, 0), (2, 0, 0, 1, 1)]


def test_get_tex_image_packs_as_mesa(mesa):
    """glGetTexImage of several storages in every format and type (packed ones with the
    formats they take, GL_COLOR_INDEX's zeros with GL_BITMAP too) under several pack
    states, over a sentinel-filled buffer."""
    rng = np.random.default_rng(13)
    width, height = 3, 2
    reads = [
        (fmt, kind, pack, 1024)
        for fmt in READ_FORMATS
        for kind in READ_TYPES
        if not formats.teximage_format_error(E.GL_RGBA, fmt, kind)
        for pack in PACK_STATES
    ]
    cases = [
        (
            internal,
            width,
            height,
            0,
            E.GL_RGBA,
            FLOAT,
            random_data(rng, E.GL_RGBA, FLOAT, width, height),
            TIGHT,
            [],
            reads,
        )  # fmt: skip
        for internal in (
            E.GL_RGBA8,
            E.GL_RGB,
            E.GL_LUMINANCE,
            E.GL_LUMINANCE_ALPHA,
            E.GL_INTENSITY,
            E.GL_ALPHA,
            E.GL_RGB5_A1,
            E.GL_RGBA16,
            E.GL_LUMINANCE16,
            E.GL_RGB10_A2,
        )  # fmt: skip
    ]
    theirs = mesa.run_each("probes_pixels:tex_images", [(cases,)])[0]
    assert_same(cases, glemu_results(cases), theirs)


def test_sub_images_and_borders_as_mesa(mesa):
    """glTexSubImage2D at offsets in other formats and types; a bordered glTexImage2D is
    stored without its border (GL_TEXTURE_BORDER 0, the inner width and height)."""
    rng = np.random.default_rng(14)

    def sub(x, y, w, h, fmt, kind, unpack, extra=64):
        return (x, y, w, h, fmt, kind, random_data(rng, fmt, kind, w, h, extra), unpack)

    subs = [
        sub(1, 1, 3, 2, E.GL_RGB, E.GL_UNSIGNED_SHORT_5_6_5, TIGHT),
        sub(0, 2, 2, 1, E.GL_LUMINANCE, FLOAT, (4, 3, 0, 1, 0)),
        sub(4, 0, 2, 3, E.GL_BGRA, E.GL_SHORT, (2, 4, 1, 1, 0), extra=200),
        sub(0, 0, 2, 2, E.GL_RGB, E.GL_UNSIGNED_SHORT, (2, 3, 0, 0, 1)),
    ]
    reads = [(E.GL_RGBA, FLOAT, TIGHT, 6 * 4 * 16)]
    cases = [
        (internal, 6, 4, 0, E.GL_RGBA, UBYTE, random_data(rng, E.GL_RGBA, UBYTE, 6, 4), TIGHT,
         subs, reads)
        for internal in (E.GL_RGBA8, E.GL_RGB4, E.GL_LUMINANCE8_ALPHA8, E.GL_RGBA12,
                         E.GL_R3_G3_B2)
    ] + [
        (internal, 8, 6, 1, fmt, kind, random_data(rng, fmt, kind, 8, 6, 64), unpack, [], reads)
        for internal in (E.GL_RGBA, E.GL_LUMINANCE4_ALPHA4)
        for fmt, kind in ((E.GL_RGBA, UBYTE), (E.GL_LUMINANCE_ALPHA, E.GL_UNSIGNED_SHORT))
        for unpack in (TIGHT, (4, 10, 1, 2, 0))
    ]  # fmt: skip
    theirs = mesa.run_each("probes_pixels:tex_images", [(cases,)])[0]
    assert_same(cases, glemu_results(cases), theirs)


def test_format_and_type_errors_as_mesa(mesa):
    """glTexImage2D's format/type errors (GL 1.2's formats and types, GL_INTENSITY as a
    client format, unknown enums), for color, luminance and depth textures."""
    client_formats = [*formats.FORMAT_COMPONENTS, E.GL_INTENSITY, 0x1234]
    types = [*formats.ARRAY_TYPES, *formats.PACKED_TYPES, E.GL_BITMAP, E.GL_DOUBLE, 0x1234]
    internals = (E.GL_RGBA, E.GL_LUMINANCE, E.GL_DEPTH_COMPONENT)
    cases = [
        (i, 2, 2, 0, f, t)
        for i in internals
        for f in client_formats
        for t in types
        if i != E.GL_DEPTH_COMPONENT or (f != 0x1234 and t != 0x1234)  # those crash Mesa
    ]
    theirs = mesa.run_each("probes_pixels:tex_image_errors", [(cases,)])[0]
    base = {E.GL_DEPTH_COMPONENT: E.GL_DEPTH_COMPONENT}
    ours = [formats.teximage_format_error(base.get(i, i), f, t) for i, _, _, _, f, t in cases]
    assert ours == theirs


def test_client_data_as_pyopengl_passes_it(mesa):
    """Bytes, str, numpy arrays of other dtypes (converted by value), lists and nested
    lists, as PyOpenGL's glTexImage2D passes them (compared through a GL_RGBA8 texture)."""
    values = np.arange(16)
    cases = [
        (bytes(range(1, 17)), UBYTE, 2, 2),
        ("abcdefghijklmnop", UBYTE, 2, 2),
        (values.astype(np.uint8), UBYTE, 2, 2),
        (values * 20, UBYTE, 2, 2),
        (np.linspace(0, 300, 16), UBYTE, 2, 2),
        ((values * 300).astype(np.uint16), UBYTE, 2, 2),
        (values.astype(np.uint8) * 10, FLOAT, 2, 2),
        (np.linspace(0, 1, 16, dtype=np.float32), FLOAT, 2, 2),
        ((values * 0x01020304).astype(np.uint32)[:4], E.GL_UNSIGNED_INT_8_8_8_8, 2, 2),
        (values.astype(np.uint8)[:4], E.GL_UNSIGNED_INT_8_8_8_8, 2, 2),
        ([int(v) for v in values + 1], UBYTE, 2, 2),
        ([[[1, 2, 3, 4], [5, 6, 7, 8]], [[9, 10, 11, 12], [13, 14, 15, 16]]], UBYTE, 2, 2),
        ([0.5] * 16, FLOAT, 2, 2),
        ([0.5] * 16, UBYTE, 2, 2),
        (np.arange(32, dtype=np.uint8)[::2], UBYTE, 2, 2),
    ]
    theirs = mesa.run_each("probes_pixels:pyopengl_uploads", [(cases,)])[0]
    for (pixels, kind, width, height), mesa_result in zip(cases, theirs, strict=True):
        try:
            data = client.client_bytes(pixels, kind)
        except TypeError as exc:
            assert mesa_result == type(exc).__name__
            continue
        level = teximage.store_image(
            E.GL_RGBA8, E.GL_RGBA, width, height, E.GL_RGBA, kind, data, store("UNPACK", TIGHT)
        )
        target = np.zeros(width * height * 4, np.uint8)
        teximage.get_image(level, E.GL_RGBA, UBYTE, target, store("PACK", TIGHT))
        assert target.tobytes() == mesa_result, repr(pixels)[:60]


@pytest.mark.parametrize("kind", [0x1234, E.GL_DOUBLE])
def test_client_data_refuses_what_pyopengl_refuses(kind):
    if kind == 0x1234:
        with pytest.raises(KeyError):
            client.client_bytes(b"1234", kind)
    else:
        assert client.client_bytes(np.zeros(2), kind).size == 16
    assert client.client_bytes(None, UBYTE) is None
    assert client.client_bytes([], UBYTE) is None  # PyOpenGL: an empty list is NULL
