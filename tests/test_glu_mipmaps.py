"""glemu.GLU's gluScaleImage and mipmap builds against SGI libGLU 9.0 (through PyOpenGL on
Mesa): tests/probes_mipmaps.py runs the same cases on both.

gluScaleImage's output is compared byte for byte (the memory around it too), for every
format and type of GL 1.2 (packed types, BGR/BGRA and GL_BITMAP included), enlarging,
shrinking and halving odd sizes, under every pixel store setting. The builds are compared
by what they leave in the texture: every level's size, internal format and texels, read
back as unsigned shorts (internal formats of 16 bits keep what libGLU computed to 16 bits;
signed values are clamped at 0 there), with the result, the GL error and the pixel store.

libGLU uploads some levels that Mesa reads past (the first level it computes, its rows not
padded to the alignment; the 1D levels of a packed type, of which it computes only the
first short per pixel): there it reads memory libGLU never wrote, whose bytes are whatever
the allocator held, so only the texels libGLU wrote are compared (``_written_texels``).
"""

from __future__ import annotations

import itertools

import numpy as np
import pytest
from conftest import run_glemu
from probes_mipmaps import DTYPES, build, scale

import glemu
import glemu.GL as gl
from glemu.GLU import GLU_INVALID_ENUM, GLU_INVALID_OPERATION, GLU_INVALID_VALUE
from glemu.pixels.formats import FORMAT_COMPONENTS, PACKED_TYPES

ARRAY_TYPES = [f"GL_{t}" for t in ("UNSIGNED_BYTE", "BYTE", "UNSIGNED_SHORT", "SHORT")]
ARRAY_TYPES += ["GL_UNSIGNED_INT", "GL_INT", "GL_FLOAT"]
PACKED = {  # each packed type: the formats it packs
    name: [f for f in ("GL_RGB", "GL_RGBA", "GL_BGRA") if getattr(gl, f) in packed.formats]
    for name, packed in (
        (n, PACKED_TYPES.get(getattr(gl, n))) for n in dir(gl) if n.startswith("GL_")
    )
    if packed is not None
}
FORMATS = sorted(
    name for name in dir(gl) if name.startswith("GL_") and getattr(gl, name) in FORMAT_COMPONENTS
)


def _element_bytes(type_name: str) -> int:
    packed = PACKED_TYPES.get(getattr(gl, type_name))
    return packed.word_bits // 8 if packed else np.dtype(DTYPES[type_name]).itemsize


def _memory_for(width: int, height: int, store: dict, prefix: str) -> int:
    """Bytes enough for an image of any type under the store's row length and skips."""
    value = lambda name: store.get(f"GL_{prefix}_{name}", 0)  # noqa: E731
    row = max(value("ROW_LENGTH"), width, 0) + value("SKIP_PIXELS") + 2
    return (value("SKIP_ROWS") + max(height, 0) + 1) * row * 16 + 64


def run_cases(mesa, probe, cases: list[dict]) -> tuple[list, list]:
    """The probe's observations of each case, on glemu and on Mesa (fresh contexts)."""
    ours = []
    for case in cases:
        glemu.Context(16, 16).make_current()
        ours.append(probe(gl, case))
    theirs = mesa.run_each(f"probes_mipmaps:{probe.__name__}", [(case,) for case in cases])
    return ours, theirs


def assert_all_same(cases: list[dict], ours: list, theirs: list, same=None) -> None:
    """Every case's observations equal (``same(case, a, b)``: a comparison of its own),
    reporting the cases that differ."""
    same = same or (lambda case, a, b: a == b)
    differing = [
        (case, a, b) for case, a, b in zip(cases, ours, theirs, strict=True) if not same(case, a, b)
    ]
    details = "\n".join(
        f"{case}:\n  glemu {a!r:.300}\n  libGLU {b!r:.300}" for case, a, b in differing[:5]
    )
    assert not differing, f"{len(differing)} of {len(cases)} cases differ:\n{details}"


# -- gluScaleImage ----------------------------------------------------------------------------

_SIZES = [((5, 3), (7, 4)), ((7, 5), (3, 2)), ((4, 4), (2, 2)), ((1, 1), (3, 2)), ((6, 1), (4, 1))]
_SIZES += [((3, 7), (3, 7)), ((9, 2), (2, 9)), ((2, 6), (1, 3))]


def scale_case(fmt, type_in, size_in, size_out, type_out=None, store=None, seed=0, **extra):
    store = store or {}
    return {
        "format": fmt,
        "type_in": type_in,
        "type_out": type_out or type_in,
        "width_in": size_in[0],
        "height_in": size_in[1],
        "width_out": size_out[0],
        "height_out": size_out[1],
        "store": store,
        "seed": seed,
        "bytes_in": _memory_for(*size_in, store, "UNPACK"),
        "bytes_out": _memory_for(*size_out, store, "PACK"),
        **extra,
    }


def _types_of(fmt: str) -> list[str]:
    return ARRAY_TYPES + [t for t, formats in PACKED.items() if fmt in formats] + ["GL_BITMAP"]


EVERY_FORMAT_AND_TYPE = [
    scale_case(fmt, kind, *sizes, seed=seed)
    for seed, (fmt, kind, sizes) in enumerate(
        (fmt, kind, sizes) for fmt in FORMATS for kind in _types_of(fmt) for sizes in _SIZES
    )
]
CONVERSIONS = [
    scale_case(fmt, type_in, *_SIZES[seed % len(_SIZES)], type_out=type_out, seed=seed)
    for seed, (fmt, type_in, type_out) in enumerate(
        (fmt, a, b)
        for fmt in ("GL_RGBA", "GL_RGB", "GL_LUMINANCE", "GL_COLOR_INDEX")
        for a, b in itertools.product(_types_of(fmt), repeat=2)
    )
]
STORES = [
    {"GL_UNPACK_ALIGNMENT": 1, "GL_PACK_ALIGNMENT": 8},
    {"GL_UNPACK_ALIGNMENT": 8, "GL_PACK_ALIGNMENT": 2},
    {"GL_UNPACK_ROW_LENGTH": 11, "GL_UNPACK_SKIP_ROWS": 2, "GL_UNPACK_SKIP_PIXELS": 3},
    {"GL_PACK_ROW_LENGTH": 9, "GL_PACK_SKIP_ROWS": 1, "GL_PACK_SKIP_PIXELS": 5},
    {"GL_UNPACK_ROW_LENGTH": 2, "GL_PACK_ROW_LENGTH": 3},  # rows shorter than the image
    {"GL_UNPACK_SWAP_BYTES": 1},
    {"GL_PACK_SWAP_BYTES": 1, "GL_PACK_ALIGNMENT": 1},
    {"GL_UNPACK_LSB_FIRST": 1, "GL_PACK_LSB_FIRST": 1, "GL_UNPACK_SKIP_PIXELS": 3},
    {"GL_PACK_SKIP_PIXELS": 5, "GL_UNPACK_SKIP_PIXELS": 7, "GL_PACK_ALIGNMENT": 1},
]
PIXEL_STORES = [
    scale_case(fmt, kind, *_SIZES[seed % len(_SIZES)], store=store, seed=seed)
    for seed, (store, (fmt, kind)) in enumerate(
        itertools.product(
            STORES,
            [
                ("GL_RGB", "GL_UNSIGNED_BYTE"),
                ("GL_LUMINANCE_ALPHA", "GL_SHORT"),
                ("GL_BGRA", "GL_UNSIGNED_INT"),
                ("GL_RGBA", "GL_FLOAT"),
                ("GL_RGB", "GL_UNSIGNED_SHORT_5_6_5_REV"),
                ("GL_BGRA", "GL_UNSIGNED_INT_2_10_10_10_REV"),
                ("GL_COLOR_INDEX", "GL_BITMAP"),
                ("GL_RGB", "GL_BITMAP"),
            ],
        )
    )
]
ODD_SIZES = [
    scale_case("GL_RGBA", kind, size_in, size_out, seed=seed)
    for seed, (kind, (size_in, size_out)) in enumerate(
        itertools.product(
            ["GL_UNSIGNED_BYTE", "GL_FLOAT", "GL_UNSIGNED_SHORT_4_4_4_4"],
            [
                ((64, 48), (3, 5)),
                ((2, 3), (40, 33)),
                ((17, 1), (1, 1)),
                ((1, 1), (1, 1)),
                ((1, 13), (1, 5)),
                ((33, 17), (16, 8)),
                ((16, 8), (33, 17)),
                ((100, 3), (7, 3)),
            ],
        )
    )
]
FLOAT_SPECIALS = [
    scale_case(fmt, "GL_FLOAT", *sizes, type_out=out, seed=seed, specials=True)
    for seed, (fmt, out, sizes) in enumerate(
        itertools.product(
            ["GL_RGBA", "GL_COLOR_INDEX"],
            ["GL_UNSIGNED_SHORT", "GL_FLOAT", "GL_BYTE"],
            _SIZES,
        )
    )
]


@pytest.mark.parametrize(
    "cases",
    [EVERY_FORMAT_AND_TYPE, CONVERSIONS, PIXEL_STORES, ODD_SIZES, FLOAT_SPECIALS],
    ids=["every-format-and-type", "conversions", "pixel-stores", "odd-sizes", "float-specials"],
)
def test_scaled_images_are_libglus_byte_for_byte(mesa, cases):
    ours, theirs = run_cases(mesa, scale, cases)
    assert_all_same(cases, ours, theirs)


# -- the mipmap builds ------------------------------------------------------------------------

# Internal formats of 16 bits per channel for each format: the levels keep what libGLU made.
_INTERNAL = {
    "GL_RGBA": "GL_RGBA16",
    "GL_BGRA": "GL_RGBA16",
    "GL_LUMINANCE_ALPHA": "GL_LUMINANCE16_ALPHA16",
}
_INTERNAL.update(GL_LUMINANCE="GL_LUMINANCE16", GL_ALPHA="GL_ALPHA16")
_BUILD_FORMATS = ["GL_RGBA", "GL_RGB", "GL_BGRA", "GL_BGR", "GL_LUMINANCE_ALPHA", "GL_LUMINANCE"]
_BUILD_FORMATS += ["GL_ALPHA", "GL_RED", "GL_BLUE"]
_SIZES_2D = [(8, 8), (16, 4), (1, 8), (8, 1), (5, 3), (7, 9), (3, 1), (12, 5), (33, 17), (2, 2)]
_SIZES_2D += [(1, 1), (6, 6), (64, 2), (1, 3), (4, 4)]
_WIDTHS_1D = [8, 5, 1, 3, 16, 33, 2, 64, 6, 12]


# The 10-bit packed types into 10 bits: Mesa stores 820 / 1023 in 16 bits as 52531, glemu
# (its glTexImage, not its GLU) as 52530.
_INTERNAL_OF_TYPE = {
    "GL_UNSIGNED_INT_10_10_10_2": "GL_RGB10_A2",
    "GL_UNSIGNED_INT_2_10_10_10_REV": "GL_RGB10_A2",
}


def build_case(function, fmt, kind, size, internal=None, store=None, seed=0, **extra):
    store = store or {}
    internal = internal or _INTERNAL_OF_TYPE.get(kind)
    two_d = "2D" in function
    width, height = (size, 1) if not two_d else size
    case = {
        "function": function,
        "target": "GL_TEXTURE_2D" if two_d else "GL_TEXTURE_1D",
        "internal": internal or _INTERNAL.get(fmt, "GL_RGB16"),
        "format": fmt,
        "type": kind,
        "width": width,
        "store": store,
        "seed": seed,
        "bytes": _memory_for(width, height, store, "UNPACK"),
        **extra,
    }
    if two_d:
        case["height"] = height
    return case


def _build_types(fmt: str) -> list[str]:
    return ARRAY_TYPES + [t for t, formats in PACKED.items() if fmt in formats]


def _every_type(function: str, sizes: list) -> list[dict]:
    combos = [(fmt, kind) for fmt in _BUILD_FORMATS for kind in _build_types(fmt)]
    combos += [(fmt, "GL_BITMAP") for fmt in ("GL_LUMINANCE", "GL_RGB")]
    return [
        build_case(function, fmt, kind, size, seed=seed)
        for seed, ((fmt, kind), size) in enumerate(itertools.product(combos, sizes[:4]))
    ] + [
        build_case(function, fmt, kind, sizes[(seed + 4) % len(sizes)], seed=seed)
        for seed, (fmt, kind) in enumerate(combos)
    ]


def _nearest_power(value: int) -> int:
    top = value.bit_length() - 1
    return 1 << (top + 1) if top and value >> (top - 1) == 3 else 1 << top


def _fitted(width: int, height: int) -> tuple[int, int]:
    """The size gluBuild*Mipmaps fits an image to: the nearest powers of two, halved until
    level 1 fits in 2^13 (GL_MAX_TEXTURE_SIZE's level 1)."""
    width, height = _nearest_power(width), _nearest_power(height)
    while max(width, height) > 2**14:
        width, height = max(width >> 1, 1), max(height >> 1, 1)
    return width, height


def _first_computed(case: dict) -> tuple[int, int, int] | None:
    """The level libGLU's 2D build computes first and uploads unpadded, and its size."""
    width, height = case["width"], case["height"]
    first, base, top = case.get("levels", (0, 0, 99))
    if "Levels" in case["function"]:
        fit = width, height
    else:
        fit = _fitted(width, height)
    if fit != (width, height):
        return first, *fit
    if (width, height) == (1, 1) or not base <= first + 1 <= top:
        return None
    return first + 1, max(width // 2, 1), max(height // 2, 1)


def _written_texels(case: dict, level: int, width: int, height: int) -> np.ndarray | None:
    """Which of a level's texels Mesa read from memory libGLU wrote (None: all of them)."""
    kind = case["type"]
    elements = 1 if kind in PACKED else FORMAT_COMPONENTS[getattr(gl, case["format"])]
    texels = np.arange(width * height)
    if kind == "GL_BITMAP":
        return None
    if "1D" in case["function"]:  # a packed type's: one short per pixel is computed
        scaled = (
            level > case.get("levels", (0,))[0] or _fitted(case["width"], 1)[0] != case["width"]
        )
        if kind not in PACKED or not scaled:
            return None
        return (texels + 1) * FORMAT_COMPONENTS[getattr(gl, case["format"])] <= width
    computed = _first_computed(case)
    if computed is None or computed != (level, width, height) or height == 1:
        return None
    pixel = elements * _element_bytes(kind)
    alignment = case["store"].get("GL_UNPACK_ALIGNMENT", 4)
    stride = -(-width * pixel // alignment) * alignment
    start = texels // width * stride + texels % width * pixel
    return start + pixel <= width * height * pixel


def _same_build(case: dict, ours, theirs) -> bool:
    """The same result, error, pixel store and levels, comparing the texels libGLU wrote."""
    if ours[:3] != theirs[:3]:
        return False
    for level, ((ours_values, ours_texels), (their_values, their_texels)) in enumerate(
        zip(ours[3], theirs[3], strict=True)
    ):
        if ours_values != their_values or (ours_texels is None) != (their_texels is None):
            return False
        if ours_texels is None:
            continue
        a, b = np.array(ours_texels).reshape(-1, 4), np.array(their_texels).reshape(-1, 4)
        written = _written_texels(case, level, *ours_values[:2])
        if written is not None:
            a, b = a[written], b[written]
        if not np.array_equal(a, b):
            return False
    return True


BUILD_2D = _every_type("gluBuild2DMipmaps", _SIZES_2D)
BUILD_1D = _every_type("gluBuild1DMipmaps", _WIDTHS_1D)
_LEVEL_RANGES = [(0, 0, 3), (0, 1, 2), (2, 2, 5), (1, 3, 4), (0, 0, 0), (3, 3, 3), (-1, 0, 2)]
LEVELS = [
    build_case(function, fmt, kind, size, levels=levels, seed=seed)
    for seed, (function, (fmt, kind), size, levels) in enumerate(
        (function, combo, size, levels)
        for function, sizes in (
            ("gluBuild2DMipmapLevels", [(8, 8), (16, 4), (2, 8), (3, 4), (8, 6), (1, 1)]),
            ("gluBuild1DMipmapLevels", [8, 16, 1, 4]),
        )
        for combo in [
            ("GL_RGBA", "GL_UNSIGNED_BYTE"),
            ("GL_RGB", "GL_FLOAT"),
            ("GL_LUMINANCE_ALPHA", "GL_UNSIGNED_SHORT"),
            ("GL_BGRA", "GL_UNSIGNED_SHORT_4_4_4_4_REV"),
            ("GL_LUMINANCE", "GL_BITMAP"),
        ]
        for size in sizes
        for levels in _LEVEL_RANGES
    )
]
_BUILD_STORES = [
    {"GL_UNPACK_ALIGNMENT": 1},
    {"GL_UNPACK_ALIGNMENT": 2},
    {"GL_UNPACK_ALIGNMENT": 8},
    {"GL_UNPACK_ROW_LENGTH": 13, "GL_UNPACK_SKIP_ROWS": 2, "GL_UNPACK_SKIP_PIXELS": 3},
    {"GL_UNPACK_ROW_LENGTH": 2, "GL_UNPACK_ALIGNMENT": 1},  # rows shorter than the image
    {"GL_UNPACK_SWAP_BYTES": 1},
    {"GL_UNPACK_SWAP_BYTES": 1, "GL_UNPACK_ALIGNMENT": 1, "GL_UNPACK_SKIP_PIXELS": 1},
    {"GL_UNPACK_LSB_FIRST": 1, "GL_UNPACK_SKIP_PIXELS": 5},
    {"GL_PACK_ALIGNMENT": 8, "GL_PACK_ROW_LENGTH": 3, "GL_PACK_SWAP_BYTES": 1},
]
BUILD_STORES = [
    build_case(function, fmt, kind, size if "2D" in function else size[0], store=store, seed=seed)
    for seed, (store, function, (fmt, kind), size) in enumerate(
        itertools.product(
            _BUILD_STORES,
            ["gluBuild2DMipmaps", "gluBuild1DMipmaps"],
            [
                ("GL_RGB", "GL_UNSIGNED_BYTE"),
                ("GL_RGBA", "GL_SHORT"),
                ("GL_LUMINANCE", "GL_FLOAT"),
                ("GL_BGRA", "GL_UNSIGNED_INT"),
                ("GL_RGB", "GL_UNSIGNED_SHORT_5_6_5"),
                ("GL_RGB", "GL_BITMAP"),
            ],
            [(8, 4), (5, 6), (1, 4)],
        )
    )
]
PROGRAMS = [  # as programs call it: 8-bit internal formats, unpack alignment 1
    build_case("gluBuild2DMipmaps", "GL_RGBA", "GL_UNSIGNED_BYTE", (64, 64), internal=3,
               store={"GL_UNPACK_ALIGNMENT": 1}),
    build_case("gluBuild2DMipmaps", "GL_RGB", "GL_UNSIGNED_BYTE", (256, 256), internal=3),
    build_case("gluBuild2DMipmaps", "GL_RGB", "GL_UNSIGNED_BYTE", (100, 75), internal="GL_RGB"),
    build_case("gluBuild2DMipmaps", "GL_RGBA", "GL_UNSIGNED_BYTE", (128, 40), internal=4),
    build_case("gluBuild2DMipmaps", "GL_LUMINANCE", "GL_UNSIGNED_BYTE", (30, 30), internal=1),
    build_case("gluBuild1DMipmaps", "GL_RGB", "GL_UNSIGNED_BYTE", 32, internal=3),
    build_case("gluBuild2DMipmaps", "GL_RGBA", "GL_FLOAT", (20, 12), internal="GL_RGBA16",
               specials=True),
]  # fmt: skip


# Four ints whose average libGLU's halving (in float) rounds otherwise than integers would,
# across a step of 16 bits, by channel: a 2 x 2 RGBA image of them has a level 1 that shows.
_INT_QUADRUPLES = [
    [1059121048, 800518811, 1257457753, 938528560],
    [1664081171, 1661576127, 1808546093, 676503997],
    [839788146, 1127704995, 2122113836, 1067171853],
    [1135233740, 1359738591, 883476945, 1647124329],
    [1373330444, 1266738361, 1388401765, 1301457170],
    [1902230954, 1936650638, 2089845750, 1306622958],
    [1954611035, 1951673418, 1064731515, 1804919948],
    [1291209353, 1659471456, 908165456, 1842938081],
]
FLOAT_ROUNDED_INTS = [
    build_case(
        "gluBuild2DMipmaps",
        "GL_RGBA",
        "GL_INT",
        (2, 2),
        values=np.array(_INT_QUADRUPLES[first : first + 4]).T.reshape(-1).tolist(),
    )
    for first in (0, 4)
]

# Larger than GL_MAX_TEXTURE_SIZE (2^14) allows: the proxies halve the fitted size until
# level 1 fits, and the box filter then spans 2 or 3 input pixels (its inner columns, and
# for the tall images its drifting first and last columns).
TOO_LARGE = [
    build_case("gluBuild2DMipmaps", "GL_RGBA", "GL_UNSIGNED_BYTE", (1, 49152), internal=4),
    build_case("gluBuild2DMipmaps", "GL_RGB", "GL_UNSIGNED_SHORT_5_6_5", (1, 49152)),
    build_case("gluBuild2DMipmaps", "GL_LUMINANCE", "GL_FLOAT", (2, 40000)),
    build_case("gluBuild2DMipmaps", "GL_RGB", "GL_UNSIGNED_BYTE", (40000, 2), internal=3),
    build_case("gluBuild1DMipmaps", "GL_RGBA", "GL_SHORT", 40000),
]


@pytest.mark.parametrize(
    "cases",
    [BUILD_2D, BUILD_1D, LEVELS, BUILD_STORES, PROGRAMS, FLOAT_ROUNDED_INTS, TOO_LARGE],
    ids=["2d", "1d", "levels", "pixel-stores", "programs", "float-rounded-ints", "too-large"],
)
def test_mipmap_levels_are_libglus(mesa, cases):
    ours, theirs = run_cases(mesa, build, cases)
    assert_all_same(cases, ours, theirs, _same_build)


# -- errors and calling conventions -----------------------------------------------------------

SCALE_ERRORS = (
    [
        scale_case("GL_RGB", "GL_UNSIGNED_BYTE", size_in, size_out)  # empty: 0, nothing written
        for size_in, size_out in [((0, 3), (2, 2)), ((3, 3), (2, 0)), ((0, -1), (2, 2))]
    ]
    + [
        scale_case("GL_RGB", "GL_UNSIGNED_BYTE", size_in, size_out)  # GLU_INVALID_VALUE
        for size_in, size_out in [((-1, 3), (2, 2)), ((3, 3), (2, -5))]
    ]
    + [
        scale_case(fmt, type_in, (3, 3), (2, 2), type_out=type_out)
        for fmt, type_in, type_out in [
            ("GL_INTENSITY", "GL_UNSIGNED_BYTE", None),  # a texture's format, not a pixel format
            ("GL_RGBA8", "GL_UNSIGNED_BYTE", None),
            ("GL_RGB", "GL_DOUBLE", None),
            ("GL_RGB", "GL_UNSIGNED_BYTE", "GL_DOUBLE"),
            ("GL_RGBA", "GL_UNSIGNED_SHORT_5_6_5", None),  # GLU_INVALID_OPERATION
            ("GL_RGB", "GL_UNSIGNED_BYTE", "GL_UNSIGNED_INT_8_8_8_8"),
            ("GL_LUMINANCE", "GL_UNSIGNED_BYTE_3_3_2", None),
        ]
    ]
    + [scale_case("GL_RGB", "GL_DOUBLE", (-1, 3), (2, 2))]
)  # the sizes first
BUILD_ERRORS = [
    build_case(function, fmt, kind, size, **extra)
    for function, fmt, kind, size, extra in [
        ("gluBuild2DMipmaps", "GL_INTENSITY", "GL_UNSIGNED_BYTE", (4, 4), {}),
        ("gluBuild2DMipmaps", "GL_RGB", "GL_DOUBLE", (4, 4), {}),
        ("gluBuild2DMipmaps", "GL_STENCIL_INDEX", "GL_UNSIGNED_BYTE", (4, 4), {}),
        ("gluBuild2DMipmaps", "GL_RGBA", "GL_UNSIGNED_SHORT_5_6_5", (4, 4), {}),
        ("gluBuild2DMipmaps", "GL_RGB", "GL_UNSIGNED_BYTE", (0, 4), {}),
        ("gluBuild2DMipmaps", "GL_RGB", "GL_UNSIGNED_BYTE", (4, -1), {}),
        ("gluBuild2DMipmaps", "GL_INTENSITY", "GL_UNSIGNED_BYTE", (0, 4), {}),  # format first
        ("gluBuild1DMipmaps", "GL_RGB", "GL_UNSIGNED_BYTE", 0, {}),
        ("gluBuild1DMipmaps", "GL_BGRA", "GL_UNSIGNED_BYTE_3_3_2", 4, {}),
        ("gluBuild2DMipmapLevels", "GL_RGB", "GL_UNSIGNED_BYTE", (4, 4), {"levels": (1, 0, 2)}),
        ("gluBuild2DMipmapLevels", "GL_RGB", "GL_UNSIGNED_BYTE", (4, 4), {"levels": (0, -1, 2)}),
        ("gluBuild2DMipmapLevels", "GL_RGB", "GL_UNSIGNED_BYTE", (4, 4), {"levels": (0, 2, 1)}),
        ("gluBuild2DMipmapLevels", "GL_RGB", "GL_UNSIGNED_BYTE", (4, 4), {"levels": (0, 0, 3)}),
        ("gluBuild2DMipmapLevels", "GL_RGB", "GL_UNSIGNED_BYTE", (3, 5), {"levels": (0, 0, 0)}),
        ("gluBuild2DMipmapLevels", "GL_RGB", "GL_UNSIGNED_BYTE", (0, 4), {"levels": (0, 0, 2)}),
        ("gluBuild1DMipmapLevels", "GL_RGB", "GL_UNSIGNED_BYTE", 6, {"levels": (0, 0, 0)}),
        ("gluBuild1DMipmapLevels", "GL_RGB", "GL_UNSIGNED_BYTE", 8, {"levels": (2, 2, 6)}),
        # what GL refuses: libGLU returns 0 and leaves the error
        ("gluBuild2DMipmaps", "GL_RGB", "GL_UNSIGNED_BYTE", (4, 4), {"target": "GL_TEXTURE_1D"}),
        ("gluBuild1DMipmaps", "GL_RGB", "GL_UNSIGNED_BYTE", 4, {"target": "GL_TEXTURE_2D"}),
        ("gluBuild2DMipmaps", "GL_RGB", "GL_UNSIGNED_BYTE", (4, 4), {"internal": 0}),
        ("gluBuild2DMipmaps", "GL_RGB", "GL_UNSIGNED_BYTE", (5, 3), {"internal": 7}),
        ("gluBuild1DMipmaps", "GL_RGB", "GL_FLOAT", 5, {"internal": "GL_RGBA8"}),
        ("gluBuild2DMipmaps", "GL_DEPTH_COMPONENT", "GL_FLOAT", (4, 4), {}),
        (
            "gluBuild2DMipmaps",
            "GL_RGB",
            "GL_UNSIGNED_BYTE",
            (4, 4),
            {"target": "GL_TEXTURE_3D", "bind": "GL_TEXTURE_2D"},
        ),
    ]
]


# -- the 3D builds ----------------------------------------------------------------------------

# (Not a level one texel high and more than two deep after another such: libGLU keeps its
# image size, and halving it reads past the level's memory.)
_SIZES_3D = [(4, 4, 4), (8, 2, 4), (1, 1, 8), (4, 1, 2), (1, 4, 4), (2, 2, 1), (2, 8, 1)]
_SIZES_3D += [(5, 3, 6), (3, 3, 3), (6, 2, 5), (1, 1, 1), (16, 4, 2)]


def build_case_3d(function, fmt, kind, size, store=None, seed=0, **extra):
    """A 3D build's case; the unpack alignment 1 unless the store says (libGLU uploads its
    levels unpadded: under a larger alignment Mesa reads past the memory it wrote)."""
    store = {"GL_UNPACK_ALIGNMENT": 1, **(store or {})}
    width, height, depth = size
    image = (store.get("GL_UNPACK_IMAGE_HEIGHT", 0) or height) + store.get("GL_UNPACK_SKIP_ROWS", 0)
    images = depth + store.get("GL_UNPACK_SKIP_IMAGES", 0) + 1
    return {
        "function": function,
        "target": "GL_TEXTURE_3D",
        "internal": _INTERNAL_OF_TYPE.get(kind) or _INTERNAL.get(fmt, "GL_RGB16"),
        "format": fmt,
        "type": kind,
        "width": width,
        "height": height,
        "depth": depth,
        "store": store,
        "seed": seed,
        "bytes": images * _memory_for(width, image, store, "UNPACK"),
        **extra,
    }


def _defined_3d(kind: str, size: tuple[int, int, int]) -> bool:
    """Whether libGLU's halvings of the levels from ``size`` (fitted to powers of two) read
    only memory it wrote: a packed type's slice one texel wide or high steps two images a
    pixel, past the level (halveImagePackedPixelSlice), and once a level is one texel high
    libGLU keeps its image size, too large for the next level's slices."""
    width, height, depth = (_nearest_power(side) for side in size)
    row, image = width, width * height
    while depth > 1:
        if image != row * height or (kind in PACKED and (width == 1) != (height == 1)):
            return False
        if width > 1:
            width, row = width // 2, row // 2
        if height > 1:
            height, image = height // 2, row * (height // 2)
        depth //= 2
    return True


_COMBOS_3D = [(fmt, kind) for fmt in _BUILD_FORMATS[:6] for kind in _build_types(fmt)]
BUILD_3D = [
    build_case_3d("gluBuild3DMipmaps", fmt, kind, _SIZES_3D[seed % len(_SIZES_3D)], seed=seed)
    for seed, (fmt, kind) in enumerate(
        itertools.product(["GL_RGBA", "GL_RGB", "GL_LUMINANCE"], ARRAY_TYPES)
    )
] + [
    build_case_3d("gluBuild3DMipmaps", fmt, kind, size, seed=seed)
    for seed, (fmt, kind) in enumerate(_COMBOS_3D)
    for size in [_SIZES_3D[(seed * 5) % len(_SIZES_3D)]]
    if _defined_3d(kind, size)
]
_STORES_3D = [
    {"GL_UNPACK_ALIGNMENT": 4},
    {"GL_UNPACK_ALIGNMENT": 8},
    {"GL_UNPACK_ROW_LENGTH": 7, "GL_UNPACK_SKIP_ROWS": 2, "GL_UNPACK_SKIP_PIXELS": 1},
    {"GL_UNPACK_IMAGE_HEIGHT": 6, "GL_UNPACK_SKIP_IMAGES": 2},
    {"GL_UNPACK_SWAP_BYTES": 1},
    # (the scaled image is written under the pack state into memory of its size: a pack
    # row length or skips would write past it, in libGLU too)
    {"GL_PACK_SWAP_BYTES": 1},
]
STORES_3D = [
    build_case_3d(function, fmt, kind, size, store=store, seed=seed, levels=(0, 0, 9))
    for seed, (function, store, (fmt, kind), size) in enumerate(
        itertools.product(
            ["gluBuild3DMipmaps", "gluBuild3DMipmapLevels"],
            _STORES_3D,
            [("GL_RGBA", "GL_UNSIGNED_BYTE"), ("GL_RGB", "GL_FLOAT"), ("GL_RGBA", "GL_SHORT")],
            [(4, 4, 4), (4, 2, 8), (5, 3, 2)],
        )
    )
    if (function == "gluBuild3DMipmaps" or size != (5, 3, 2)) and _defined_3d(kind, size)
]
LEVELS_3D = [
    build_case_3d("gluBuild3DMipmapLevels", fmt, kind, size, levels=levels, seed=seed)
    for seed, ((fmt, kind), size, levels) in enumerate(
        itertools.product(
            [("GL_RGBA", "GL_UNSIGNED_BYTE"), ("GL_RGB", "GL_UNSIGNED_SHORT_5_6_5")],
            [(8, 4, 2), (4, 4, 1), (1, 2, 8), (3, 4, 2)],
            [(0, 0, 3), (0, 1, 2), (2, 2, 5), (1, 3, 4), (0, 0, 0), (-1, 0, 2)],
        )
    )
    if _defined_3d(kind, size)
]
ERRORS_3D = [
    build_case_3d(function, fmt, kind, size, **extra)
    for function, fmt, kind, size, extra in [
        ("gluBuild3DMipmaps", "GL_RGB", "GL_BITMAP", (4, 4, 4), {}),
        ("gluBuild3DMipmaps", "GL_COLOR_INDEX", "GL_BITMAP", (4, 4, 4), {}),
        ("gluBuild3DMipmaps", "GL_RGB", "GL_UNSIGNED_BYTE", (4, 0, 4), {}),
        ("gluBuild3DMipmaps", "GL_RGB", "GL_UNSIGNED_BYTE", (4, 4, -1), {}),
        ("gluBuild3DMipmaps", "GL_RGB", "GL_DOUBLE", (4, 4, 4), {}),
        ("gluBuild3DMipmaps", "GL_RGBA", "GL_UNSIGNED_SHORT_5_6_5", (4, 4, 4), {}),
        ("gluBuild3DMipmapLevels", "GL_RGB", "GL_UNSIGNED_BYTE", (4, 4, 4), {"levels": (0, 0, 3)}),
        ("gluBuild3DMipmapLevels", "GL_RGB", "GL_UNSIGNED_BYTE", (3, 5, 6), {"levels": (0, 0, 0)}),
        ("gluBuild3DMipmaps", "GL_RGB", "GL_UNSIGNED_BYTE", (4, 4, 4), {"internal": 0}),
        (
            "gluBuild3DMipmaps",
            "GL_RGB",
            "GL_UNSIGNED_BYTE",
            (4, 4, 4),
            {"target": "GL_TEXTURE_2D", "bind": "GL_TEXTURE_3D"},
        ),
        ("gluBuild3DMipmaps", "GL_RGB", "GL_UNSIGNED_BYTE", (3000, 1, 1), {}),
    ]
]


@pytest.mark.parametrize(
    "cases",
    [BUILD_3D, STORES_3D, LEVELS_3D, ERRORS_3D],
    ids=["every-type", "pixel-stores", "levels", "errors"],
)
def test_3d_builds_are_libglus(mesa, cases):
    ours, theirs = run_cases(mesa, build, cases)
    assert_all_same(cases, ours, theirs)


def test_scale_errors_are_libglus(mesa):
    ours, theirs = run_cases(mesa, scale, SCALE_ERRORS)
    assert_all_same(SCALE_ERRORS, ours, theirs)
    codes = {0, GLU_INVALID_ENUM, GLU_INVALID_VALUE, GLU_INVALID_OPERATION}
    assert {result for result, *_ in theirs} == codes


def test_build_errors_are_libglus(mesa):
    ours, theirs = run_cases(mesa, build, BUILD_ERRORS)
    assert_all_same(BUILD_ERRORS, ours, theirs, _same_build)
    seen = {(result, error) for result, error, *_ in theirs}
    assert seen >= {(GLU_INVALID_ENUM, 0), (0, gl.GL_INVALID_ENUM), (0, gl.GL_INVALID_VALUE)}


def test_glu_functions_take_their_arguments_as_pyopengl_does(mesa):
    ours, theirs = run_glemu("probes_mipmaps:conventions"), mesa.run("probes_mipmaps:conventions")
    assert ours == theirs
    outcomes = {label: outcome[0] for label, outcome, _ in theirs}
    assert outcomes["scale, too few"] == outcomes["build 1D, a float level"] == "raise"
