"""The rasterizer fuzzer: random primitives and rasterization state, hostile ones included,
drawn by glemu with its kernels compiled under NUMBA_BOUNDSCHECK=1.

Each example is a GL program: a context from 1 x 1 to 8192 wide or high (at most
MAX_PIXELS pixels), a viewport from 0 x 0 to past 16384 x 16384 anywhere around it, an
optional scissor box, a clear, then state changes and glBegin/glEnd batches of every
primitive mode. Vertices are clip coordinates (identity matrices, or random ones) from tiny
to 3e38, NaN and infinity, w near and below 0, aimed at pixels of the context or anywhere,
with repeated, sliver and collinear vertices; the state covers polygon modes, culling,
offset, wide lines and large points, both stipples, user clip planes, depth test, color
mask, flat, smooth and per-pixel shading, two-sided lighting, and textures (1D and 2D
images of any size with or without borders and mipmaps, every filter, wrap and
environment, hostile LOD parameters, texture coordinates, texgen and texture matrices).
Every example must

* run without an exception (an index out of bounds is one under NUMBA_BOUNDSCHECK=1),
* write nothing outside the region the state allows: the scissor box, and the viewport
  when only filled triangles are drawn (a negative index passes Numba's bounds check by
  wrapping around, so this is what catches it),
* give the same color and depth buffers with 1 and 2 threads,
* leave the context working: a point drawn after the hostile state is reset lands on its
  pixel with its color, and glGetError is GL_NO_ERROR,
* finish within ``--timeout`` seconds (faulthandler kills a hung process and the example
  is printed).

CI (tests/test_raster_fuzz.py) runs ``DEFAULT_EXAMPLES`` derandomized examples. A longer
run, with a random seed printed first and failures kept in .hypothesis/raster_fuzz (replayed
first on the next run):

    python3 -m tests.fuzz_raster --examples 5000 [--seed N]

Run without NUMBA_BOUNDSCHECK=1 it runs itself again under it, with a fresh Numba cache.
"""

from __future__ import annotations

import argparse
import faulthandler
import math
import os
import random
import shutil
import subprocess
import sys
import tempfile
import time
from collections.abc import Iterator
from contextlib import contextmanager
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
from hypothesis import HealthCheck, given, note, seed, settings
from hypothesis import strategies as st
from hypothesis.database import DirectoryBasedExampleDatabase

import glemu
import glemu.GL as gl
from glemu.api.fragment_ops import BLEND_EQUATIONS, BLEND_FACTORS
from glemu.fragment.kernels import STENCIL_OP_CODES
from glemu.primitive.assembly import TRIANGLE_MODES

DEFAULT_EXAMPLES = 200
COMPILE_TIMEOUT = 1200.0  # seconds for the bounds-checked compile on a busy machine
MAX_PIXELS = 1 << 20  # per context: two contexts of color, depth and stencil stay small
MAX_SIDE = 8192
DATABASE = Path(__file__).resolve().parent.parent / ".hypothesis" / "raster_fuzz"


class GLEnum(int):
    """A GL constant that the example programs print by name."""

    def __new__(cls, value: int, name: str) -> GLEnum:
        constant = super().__new__(cls, value)
        constant.name = name
        return constant

    def __repr__(self) -> str:
        return f"gl.{self.name}"


class _Named:
    def __getattr__(self, name: str) -> GLEnum:
        return GLEnum(getattr(gl, name), name)


E = _Named()  # E.GL_CULL_FACE is gl.GL_CULL_FACE, printed by name
_CLEAR_BITS = "GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT"

NAN, INF = math.nan, math.inf
HUGE = [1e30, -1e30, 3e38, -3e38, 1e38, 1e20, -1e20]
TINY = [0.0, -0.0, 1e-30, -1e-30, 1e-38, 1e-45, -1e-45, 1e-7, -1e-7]
SPECIAL = [NAN, INF, -INF]

# GL_POINTS .. GL_POLYGON
MODES = [
    getattr(E, name)
    for name in "GL_POINTS GL_LINES GL_LINE_LOOP GL_LINE_STRIP GL_TRIANGLES GL_TRIANGLE_STRIP"
    " GL_TRIANGLE_FAN GL_QUADS GL_QUAD_STRIP GL_POLYGON".split()
]
FACES = [E.GL_FRONT, E.GL_BACK, E.GL_FRONT_AND_BACK]
# The depth functions, those passing most first (hypothesis favours the first choices).
DEPTH_FUNCS = [E.GL_ALWAYS, E.GL_LESS, E.GL_LEQUAL, E.GL_GEQUAL, E.GL_GREATER]
DEPTH_FUNCS += [E.GL_NOTEQUAL, E.GL_EQUAL, E.GL_NEVER]

Call = tuple[str, tuple]


@dataclass
class Case:
    """One example: a context, the calls fixed for the whole example (viewport, scissor,
    clear), then the state changes and batches."""

    width: int
    height: int
    phong: bool  # Context(shading="phong")
    viewport: tuple[int, int, int, int]
    scissor: tuple[int, int, int, int] | None
    setup: list[Call]
    steps: list[Call] = field(default_factory=list)
    # Whether anything may reach past the viewport: points, lines, unfilled polygons.
    beyond_viewport: bool = False

    def program(self) -> str:
        """The example as a runnable program."""
        lines = [
            "import glemu, glemu.GL as gl",
            "NAN, INF = float('nan'), float('inf')",
            f"context = glemu.Context({self.width}, {self.height}, "
            f"shading={'phong' if self.phong else None!r})",
        ]
        for name, args in self.setup + self.steps:
            lines.append(f"gl.{name}({', '.join(_literal(a) for a in args)})")
        return "\n".join(lines)

    def __repr__(self) -> str:
        return f"<Case {self.width}x{self.height}, {len(self.steps)} calls>"


def _literal(value) -> str:
    if isinstance(value, float):
        if math.isnan(value):
            return "NAN"
        if math.isinf(value):
            return "INF" if value > 0 else "-INF"
        return repr(value)
    if isinstance(value, tuple | list):
        return "(" + ", ".join(_literal(v) for v in value) + (",)" if len(value) == 1 else ")")
    return repr(value)


# -- strategies -----------------------------------------------------------------------------

ordinary = st.floats(-2.0, 2.0, width=32)
hostile = st.one_of(
    st.sampled_from(HUGE + TINY + SPECIAL),
    st.floats(-1e30, 1e30),
    st.floats(allow_nan=True, allow_infinity=True, width=32),
)
scalars = st.one_of(ordinary, ordinary, ordinary, hostile)
unit = st.one_of(st.floats(0.0, 1.0, width=32), st.floats(0.0, 1.0, width=32), hostile)
w_values = st.one_of(
    st.just(1.0),
    st.just(1.0),
    st.floats(0.25, 4.0, width=32),
    st.sampled_from([0.0, -0.0, 1e-30, -1e-30, 1e-7, -1e-7, 1e-45, -1.0, -1e-3, 1e30]),
    scalars,
)
# Pixel coordinates: anywhere, or at pixel centers, edges and 1/256 steps (ties of the fill
# rule and of the line ends' diamond test).
subpixel = st.sampled_from([0.0, 0.5, 1 / 256, 0.5 - 1 / 256, 0.5 + 1 / 512, 255 / 256, 1 / 3])


@st.composite
def pixel_coordinate(draw, size: int) -> float:
    if draw(st.booleans()):
        return draw(st.floats(-4.0, size + 4.0))
    return draw(st.integers(-2, size + 2)) + draw(subpixel)


@st.composite
def vertices(draw, case: Case, count: int) -> list[tuple[float, float, float, float]]:
    """``count`` clip positions, some repeating, nearly repeating or between earlier ones;
    most aimed at the context's pixels, with w = 1 in a batch of only such vertices."""
    vx, vy, vw, vh = case.viewport
    tame = draw(st.booleans())
    out: list[tuple[float, float, float, float]] = []
    for _ in range(count):
        kind = "pixel" if tame else draw(st.sampled_from(["pixel", "pixel", "raw", "derived"]))
        if kind == "derived" and out:
            a = draw(st.sampled_from(out))
            b = draw(st.sampled_from(out))
            how = draw(st.sampled_from(["same", "sliver", "between"]))
            if how == "same":
                vertex = a
            elif how == "sliver":
                d = draw(st.sampled_from([1e-7, 1e-6, 1 / 512, 1e-3, 1e-30]))
                vertex = (a[0] + d * draw(st.sampled_from([-1, 0, 1])), a[1] + d, a[2], a[3])
            else:
                t = draw(st.sampled_from([0.5, 1 / 3, 2.0, -1.0, 1e-7]))
                vertex = tuple(p + t * (q - p) for p, q in zip(a, b, strict=True))
        elif kind == "pixel" and vw > 0 and vh > 0:
            w = 1.0 if tame else draw(w_values)
            px = draw(pixel_coordinate(case.width))
            py = draw(pixel_coordinate(case.height))
            z = draw(st.floats(-1.0, 1.0) if tame else st.one_of(st.floats(-1.5, 1.5), scalars))
            vertex = ((2 * (px - vx) / vw - 1) * w, (2 * (py - vy) / vh - 1) * w, z * w, w)
        else:
            vertex = (draw(scalars), draw(scalars), draw(scalars), draw(w_values))
        with np.errstate(all="ignore"):
            out.append(tuple(float(np.float32(c)) for c in vertex))
    return out


def _capability(cap: int) -> st.SearchStrategy[list[Call]]:
    return st.booleans().map(lambda on: [("glEnable" if on else "glDisable", (cap,))])


positive = st.one_of(
    st.floats(0.5, 12.0, width=32),
    st.sampled_from([1.0, 1.5, 2.5, 3.0, 64.0, 255.0, 256.0, 1e-30, 1e30, INF, NAN]),
)


@st.composite
def state_change(draw, case: Case) -> list[Call]:
    """A few calls changing one part of the rasterization state."""
    part = draw(
        st.sampled_from(
            [
                "shade",
                "polygon_mode",
                "cull",
                "offset",
                "width",
                "size",
                "line_stipple",
                "polygon_stipple",
                "clip_plane",
                "depth",
                "color_mask",
                "fragment_ops",
                "smooth",
                "lighting",
                "texture",
                "matrix",
            ]
        )
    )
    if part == "shade":
        mode = draw(st.sampled_from([E.GL_FLAT, E.GL_SMOOTH, E.GL_PHONG_WIN]))
        return [("glShadeModel", (mode,))]
    if part == "polygon_mode":
        mode = draw(st.sampled_from([E.GL_FILL, E.GL_LINE, E.GL_POINT]))
        if mode != E.GL_FILL:
            case.beyond_viewport = True
        return [("glPolygonMode", (draw(st.sampled_from(FACES)), mode))]
    if part == "cull":
        return draw(_capability(E.GL_CULL_FACE)) + [
            ("glCullFace", (draw(st.sampled_from(FACES)),)),
            ("glFrontFace", (draw(st.sampled_from([E.GL_CCW, E.GL_CW])),)),
        ]
    if part == "offset":
        cap = draw(
            st.sampled_from(
                [
                    E.GL_POLYGON_OFFSET_FILL,
                    E.GL_POLYGON_OFFSET_LINE,
                    E.GL_POLYGON_OFFSET_POINT,
                ]
            )
        )
        return draw(_capability(cap)) + [("glPolygonOffset", (draw(scalars), draw(scalars)))]
    if part == "width":
        return [("glLineWidth", (draw(positive),))]
    if part == "size":
        return [("glPointSize", (draw(positive),))]
    if part == "line_stipple":
        factor = draw(st.one_of(st.integers(1, 4), st.sampled_from([0, 255, 256, 1000, -5])))
        pattern = draw(st.one_of(st.integers(0, 0xFFFF), st.sampled_from([0, 0xFFFF, 0x5555])))
        return draw(_capability(E.GL_LINE_STIPPLE)) + [("glLineStipple", (factor, pattern))]
    if part == "polygon_stipple":
        pattern = draw(st.one_of(st.binary(min_size=128, max_size=128), st.just(bytes(128))))
        return draw(_capability(E.GL_POLYGON_STIPPLE)) + [("glPolygonStipple", (pattern,))]
    if part == "clip_plane":
        plane = draw(st.integers(0, 7))
        equation = tuple(draw(scalars) for _ in range(4))
        cap = GLEnum(gl.GL_CLIP_PLANE0 + plane, f"GL_CLIP_PLANE0 + {plane}")
        return draw(_capability(cap)) + [("glClipPlane", (cap, equation))]
    if part == "depth":
        near = draw(st.floats(0.0, 1.0))
        far = draw(st.floats(0.0, 1.0))
        return draw(_capability(E.GL_DEPTH_TEST)) + [
            ("glDepthFunc", (draw(st.sampled_from(DEPTH_FUNCS)),)),
            ("glDepthMask", (draw(st.booleans()),)),
            ("glDepthRange", (near, far)),
        ]
    if part == "color_mask":
        return [("glColorMask", tuple(draw(st.booleans()) for _ in range(4)))]
    if part == "fragment_ops":
        fraction = st.sampled_from([0.0, 0.25, 0.5, 100.5 / 255, 1.0])
        factors = st.sampled_from(sorted(BLEND_FACTORS))
        calls = draw(_capability(E.GL_ALPHA_TEST)) + [
            ("glAlphaFunc", (draw(st.sampled_from(DEPTH_FUNCS)), draw(fraction))),
        ]
        calls += draw(_capability(E.GL_BLEND)) + [
            ("glBlendFuncSeparate", tuple(draw(factors) for _ in range(4))),
            ("glBlendEquation", (draw(st.sampled_from(sorted(BLEND_EQUATIONS))),)),
            ("glBlendColor", tuple(draw(fraction) for _ in range(4))),
        ]
        stencil_values = st.sampled_from([0, 1, 0x0F, 0x80, 0xFF, 0x1FF])
        calls += draw(_capability(E.GL_STENCIL_TEST)) + [
            ("glStencilFunc", (draw(st.sampled_from(DEPTH_FUNCS)), draw(stencil_values), 0xFF)),
            (
                "glStencilOp",
                tuple(draw(st.sampled_from(sorted(STENCIL_OP_CODES))) for _ in range(3)),
            ),
            ("glStencilMask", (draw(stencil_values),)),
        ]
        calls += draw(_capability(E.GL_FOG)) + [
            ("glFogi", (E.GL_FOG_MODE, draw(st.sampled_from([E.GL_LINEAR, E.GL_EXP, E.GL_EXP2])))),
            ("glFogf", (E.GL_FOG_DENSITY, draw(st.sampled_from([0.0, 0.5, 1e30])))),
            ("glFogf", (E.GL_FOG_START, draw(scalars))),
            ("glFogf", (E.GL_FOG_END, draw(scalars))),
        ]
        logic_op = draw(st.integers(E.GL_CLEAR, E.GL_SET))
        return calls + draw(_capability(E.GL_COLOR_LOGIC_OP)) + [("glLogicOp", (logic_op,))]
    if part == "smooth":  # quads reaching past the viewport, within the window
        case.beyond_viewport = True
        return draw(_capability(E.GL_POINT_SMOOTH)) + draw(_capability(E.GL_LINE_SMOOTH))
    if part == "lighting":
        calls = draw(_capability(E.GL_LIGHTING)) + draw(_capability(E.GL_LIGHT0))
        calls += [
            (
                "glLightfv",
                (E.GL_LIGHT0, E.GL_POSITION, tuple(draw(scalars) for _ in range(4))),
            ),
            ("glLightModeli", (E.GL_LIGHT_MODEL_TWO_SIDE, int(draw(st.booleans())))),
        ]
        if draw(st.booleans()):
            control = draw(st.sampled_from([E.GL_SEPARATE_SPECULAR_COLOR, E.GL_SINGLE_COLOR]))
            calls.append(("glLightModeli", (E.GL_LIGHT_MODEL_COLOR_CONTROL, control)))
            calls.append(("glMaterialf", (E.GL_FRONT_AND_BACK, E.GL_SHININESS, 20.0)))
            calls.append(("glMaterialfv", (E.GL_FRONT, E.GL_SPECULAR, (1.0, 1.0, 1.0, 1.0))))
        if draw(st.booleans()):
            calls.append(("glLightf", (E.GL_LIGHT0, E.GL_SPOT_CUTOFF, draw(st.floats(0, 90)))))
        calls += draw(_capability(E.GL_COLOR_MATERIAL))
        return calls
    if part == "texture":
        return draw(texture_state())
    # A projection, modelview or texture matrix other than the identity: a scale (maybe
    # singular or overflowing) or anything.
    matrix_mode = draw(st.sampled_from([E.GL_PROJECTION, E.GL_MODELVIEW, E.GL_TEXTURE]))
    if draw(st.booleans()):
        matrix = tuple(draw(scalars) if i % 5 == 0 else 0.0 for i in range(16))
    else:
        matrix = tuple(draw(scalars) for _ in range(16))
    return [("glMatrixMode", (matrix_mode,)), ("glLoadMatrixf", (matrix,))]


TEXTURE_FORMATS = [E.GL_RGBA, E.GL_RGB, E.GL_LUMINANCE, E.GL_LUMINANCE_ALPHA, E.GL_ALPHA]
TEXTURE_FORMATS += [E.GL_INTENSITY, E.GL_RGB5_A1, E.GL_R3_G3_B2]
MIN_FILTERS = [E.GL_NEAREST, E.GL_LINEAR, E.GL_NEAREST_MIPMAP_NEAREST]
MIN_FILTERS += [E.GL_LINEAR_MIPMAP_NEAREST, E.GL_NEAREST_MIPMAP_LINEAR, E.GL_LINEAR_MIPMAP_LINEAR]
WRAPS = [E.GL_REPEAT, E.GL_CLAMP, E.GL_CLAMP_TO_EDGE, E.GL_CLAMP_TO_BORDER, E.GL_MIRRORED_REPEAT]
ENV_MODES = [E.GL_MODULATE, E.GL_DECAL, E.GL_BLEND, E.GL_REPLACE, E.GL_ADD, E.GL_COMBINE]
COMBINE_FUNCTIONS = [E.GL_REPLACE, E.GL_MODULATE, E.GL_ADD, E.GL_ADD_SIGNED, E.GL_INTERPOLATE]
COMBINE_FUNCTIONS += [E.GL_SUBTRACT, E.GL_DOT3_RGB, E.GL_DOT3_RGBA]
TEXGEN_MODES = [E.GL_OBJECT_LINEAR, E.GL_EYE_LINEAR, E.GL_SPHERE_MAP]
TEXGEN_MODES += [E.GL_NORMAL_MAP, E.GL_REFLECTION_MAP]
lod_values = st.one_of(st.sampled_from([-1000.0, 0.0, 0.5, 1.0, 3.0, 1000.0]), scalars)
level_values = st.one_of(st.integers(0, 4), st.sampled_from([1000, 14, 15]))


@st.composite
def texture_state(draw) -> list[Call]:
    """A 1D or 2D texture bound and enabled or not: its image (any size up to 32 with or
    without a border, random texels, maybe mipmapped), parameters, environment and texgen."""
    target = draw(st.sampled_from([E.GL_TEXTURE_2D, E.GL_TEXTURE_1D]))
    border = draw(st.sampled_from([0, 0, 0, 1]))
    sizes = st.sampled_from([1, 2, 3, 4, 7, 8, 16, 32])
    width = draw(sizes) + 2 * border
    height = draw(sizes) + 2 * border if target == E.GL_TEXTURE_2D else 1
    rng = np.random.default_rng(draw(st.integers(0, 2**32 - 1)))
    texels = rng.integers(0, 256, width * height * 4, dtype=np.uint8).tobytes()
    internal = draw(st.sampled_from(TEXTURE_FORMATS))
    enable = draw(st.sampled_from(["glEnable", "glEnable", "glDisable"]))
    calls: list[Call] = [(enable, (target,))]
    if draw(st.booleans()):
        calls.append(("glTexParameteri", (target, E.GL_GENERATE_MIPMAP, draw(st.booleans()))))
    if target == E.GL_TEXTURE_2D:
        image = (target, 0, internal, width, height, border, E.GL_RGBA, E.GL_UNSIGNED_BYTE)
        calls.append(("glTexImage2D", (*image, texels)))
    else:
        image = (target, 0, internal, width, border, E.GL_RGBA, E.GL_UNSIGNED_BYTE)
        calls.append(("glTexImage1D", (*image, texels)))
    calls += [
        ("glTexParameteri", (target, E.GL_TEXTURE_MIN_FILTER, draw(st.sampled_from(MIN_FILTERS)))),
        (
            "glTexParameteri",
            (target, E.GL_TEXTURE_MAG_FILTER, draw(st.sampled_from([E.GL_NEAREST, E.GL_LINEAR]))),
        ),
        ("glTexParameteri", (target, E.GL_TEXTURE_WRAP_S, draw(st.sampled_from(WRAPS)))),
        ("glTexParameteri", (target, E.GL_TEXTURE_WRAP_T, draw(st.sampled_from(WRAPS)))),
        (
            "glTexParameterfv",
            (target, E.GL_TEXTURE_BORDER_COLOR, tuple(draw(unit) for _ in "rgba")),
        ),
    ]
    if draw(st.booleans()):
        calls += [
            ("glTexParameterf", (target, E.GL_TEXTURE_MIN_LOD, draw(lod_values))),
            ("glTexParameterf", (target, E.GL_TEXTURE_MAX_LOD, draw(lod_values))),
            ("glTexParameterf", (target, E.GL_TEXTURE_LOD_BIAS, draw(lod_values))),
            ("glTexParameteri", (target, E.GL_TEXTURE_BASE_LEVEL, draw(level_values))),
            ("glTexParameteri", (target, E.GL_TEXTURE_MAX_LEVEL, draw(level_values))),
            ("glTexEnvf", (E.GL_TEXTURE_FILTER_CONTROL, E.GL_TEXTURE_LOD_BIAS, draw(lod_values))),
        ]
    mode = draw(st.sampled_from(ENV_MODES))
    calls.append(("glTexEnvi", (E.GL_TEXTURE_ENV, E.GL_TEXTURE_ENV_MODE, mode)))
    calls.append(("glTexEnvfv", (E.GL_TEXTURE_ENV, E.GL_TEXTURE_ENV_COLOR, (0.3, 0.6, 0.9, 0.5))))
    if mode == E.GL_COMBINE:
        for pname in (E.GL_COMBINE_RGB, E.GL_COMBINE_ALPHA):
            function = draw(
                st.sampled_from(
                    COMBINE_FUNCTIONS[:6] if pname == E.GL_COMBINE_ALPHA else COMBINE_FUNCTIONS
                )
            )
            calls.append(("glTexEnvi", (E.GL_TEXTURE_ENV, pname, function)))
        calls.append(
            (
                "glTexEnvf",
                (E.GL_TEXTURE_ENV, E.GL_RGB_SCALE, draw(st.sampled_from([1.0, 2.0, 4.0]))),
            )
        )
    if draw(st.booleans()):
        coordinate = draw(st.sampled_from([E.GL_S, E.GL_T]))
        calls += draw(
            _capability(E.GL_TEXTURE_GEN_S if coordinate == E.GL_S else E.GL_TEXTURE_GEN_T)
        )
        calls.append(
            ("glTexGeni", (coordinate, E.GL_TEXTURE_GEN_MODE, draw(st.sampled_from(TEXGEN_MODES))))
        )
        plane = tuple(draw(scalars) for _ in range(4))
        calls.append(
            (
                "glTexGenfv",
                (coordinate, draw(st.sampled_from([E.GL_OBJECT_PLANE, E.GL_EYE_PLANE])), plane),
            )
        )
    return calls


@st.composite
def batch(draw, case: Case) -> list[Call]:
    mode = draw(st.sampled_from(MODES))
    if mode not in TRIANGLE_MODES:
        case.beyond_viewport = True
    count = draw(st.one_of(st.integers(3, 8), st.integers(3, 8), st.integers(0, 24)))
    calls: list[Call] = [("glBegin", (mode,))]
    for vertex in draw(vertices(case, count)):
        if draw(st.booleans()):
            calls.append(("glColor4f", tuple(draw(unit) for _ in range(4))))
        if draw(st.integers(0, 3)) == 0:
            calls.append(("glNormal3f", tuple(draw(scalars) for _ in range(3))))
        if draw(st.integers(0, 5)) == 0:
            calls.append(("glEdgeFlag", (draw(st.booleans()),)))
        if draw(st.integers(0, 2)) == 0:
            coordinates = (draw(scalars), draw(scalars), draw(scalars), draw(w_values))
            calls.append(("glTexCoord4f", coordinates))
        calls.append(("glVertex4f", vertex))
    calls.append(("glEnd", ()))
    return calls


sides = st.one_of(
    st.integers(1, 48),
    st.integers(1, 48),
    st.sampled_from([1, 2, 3, 255, 256, 257, 1023, 4096, MAX_SIDE]),
    st.integers(1, MAX_SIDE),
)
far_sides = st.one_of(
    st.sampled_from([0, 1, 2, 255, 256, 4096, 8192, 16384, 20000]), st.integers(0, MAX_SIDE)
)
far_offsets = st.one_of(st.integers(-20000, 20000), st.sampled_from([-16384, 8191, 16383]))


@st.composite
def boxes(draw, width: int, height: int) -> tuple[int, int, int, int]:
    """A viewport or scissor box: the window's, one around it, or anything up to 20000."""
    kind = draw(st.sampled_from(["window", "near", "far"]))
    if kind == "window":
        return (0, 0, width, height)
    if kind == "near":
        x, y = draw(st.integers(-8, width)), draw(st.integers(-8, height))
        return (x, y, draw(st.integers(0, 2 * width + 8)), draw(st.integers(0, 2 * height + 8)))
    return (draw(far_offsets), draw(far_offsets), draw(far_sides), draw(far_sides))


@st.composite
def cases(draw) -> Case:
    width = draw(sides)
    height = min(draw(sides), max(1, MAX_PIXELS // width))
    viewport = draw(boxes(width, height))
    setup: list[Call] = [("glViewport", viewport)]
    scissor = None
    if draw(st.integers(0, 2)) == 0:
        scissor = draw(boxes(width, height))
        setup += [("glScissor", scissor), ("glEnable", (E.GL_SCISSOR_TEST,))]
    setup += [
        ("glClearColor", (0.2, 0.4, 0.6, 0.8)),
        ("glClearDepth", (draw(st.sampled_from([1.0, 1.0, 1.0, 0.5, 0.0])),)),
        ("glClear", (GLEnum(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT, _CLEAR_BITS),)),
    ]
    case = Case(width, height, draw(st.booleans()), viewport, scissor, setup)
    # The viewport as GL clamps it, for aiming vertices and for the region check.
    case.viewport = (viewport[0], viewport[1], min(viewport[2], 16384), min(viewport[3], 16384))
    if draw(st.integers(0, 2)) == 0:  # (a third of the cases textured from the start)
        case.steps += draw(texture_state())
    for _ in range(draw(st.integers(1, 6))):
        if draw(st.booleans()):
            case.steps += draw(state_change(case))
        case.steps += draw(batch(case))
    return case


# -- running and checking -------------------------------------------------------------------


def _run(calls: list[Call]) -> None:
    for name, args in calls:
        getattr(gl, name)(*args)


def render(case: Case, threads: int, draw_steps: bool = True) -> tuple[glemu.Context, tuple]:
    """The case drawn with ``threads`` row bands; the context and (color, depth, stencil)."""
    context = glemu.Context(
        case.width, case.height, threads=threads, shading="phong" if case.phong else None
    )
    context.make_current()
    _run(case.setup + (case.steps if draw_steps else []))
    fb = context.framebuffer
    return context, (fb.color.copy(), fb.depth.copy(), fb.stencil.copy())


def writable(case: Case) -> np.ndarray:
    """(height, width) bool: the pixels the case may write, in framebuffer rows (top down)."""
    mask = np.zeros((case.height, case.width), np.bool_)
    boxes = [case.scissor] if case.scissor is not None else []
    if not case.beyond_viewport:
        boxes.append(case.viewport)
    x0, y0, x1, y1 = 0, 0, case.width, case.height  # GL window coordinates, y up
    for x, y, w, h in boxes:
        x0, y0, x1, y1 = max(x0, x), max(y0, y), min(x1, x + w), min(y1, y + h)
    if x0 < x1 and y0 < y1:
        mask[case.height - y1 : case.height - y0, x0:x1] = True
    return mask


def _witness(case: Case) -> tuple[int, int]:
    """Reset the state that could hide a point, draw one at a pixel center and return the
    pixel (GL window x, y)."""
    x, y = case.width // 2, case.height // 2
    for cap in [
        gl.GL_SCISSOR_TEST, gl.GL_DEPTH_TEST, gl.GL_LIGHTING, gl.GL_COLOR_MATERIAL,
        gl.GL_ALPHA_TEST, gl.GL_BLEND, gl.GL_COLOR_LOGIC_OP, gl.GL_STENCIL_TEST, gl.GL_FOG,
        gl.GL_POINT_SMOOTH, gl.GL_LINE_SMOOTH, gl.GL_TEXTURE_1D, gl.GL_TEXTURE_2D,
    ]:  # fmt: skip
        gl.glDisable(cap)
    for plane in range(8):
        gl.glDisable(gl.GL_CLIP_PLANE0 + plane)
    gl.glColorMask(True, True, True, True)
    gl.glViewport(0, 0, case.width, case.height)
    for matrix_mode in (gl.GL_PROJECTION, gl.GL_MODELVIEW):
        gl.glMatrixMode(matrix_mode)
        gl.glLoadIdentity()
    gl.glPointSize(1.0)
    gl.glBegin(gl.GL_POINTS)
    gl.glColor4f(1.0, 0.0, 1.0, 1.0)
    gl.glVertex2f(2 * (x + 0.5) / case.width - 1, 2 * (y + 0.5) / case.height - 1)
    gl.glEnd()
    return x, y


def check(case: Case) -> None:
    """Draw the case with 1 and 2 threads and hold it to the module's rules."""
    images = []
    for threads in (1, 2):
        context, buffers = render(case, threads)
        x, y = _witness(case)
        row = case.height - 1 - y
        assert context.framebuffer.color[row, x].tolist() == [255, 0, 255, 255], (
            f"the point drawn after the case is missing at ({x}, {y})"
        )
        assert gl.glGetError() == gl.GL_NO_ERROR
        images.append(buffers)
        del context
    for name, one, two in zip(("color", "depth", "stencil"), *images, strict=True):
        assert np.array_equal(one, two), f"{name} differs between 1 and 2 threads"
    _, blank = render(case, 1, draw_steps=False)
    outside = ~writable(case)
    for name, drawn, cleared in zip(("color", "depth", "stencil"), images[0], blank, strict=True):
        differs = (drawn != cleared).reshape(outside.shape + (-1,)).any(axis=-1)
        changed = np.argwhere(outside & differs)
        assert len(changed) == 0, (
            f"{name} written outside the scissor box / viewport at rows, columns "
            f"{changed[:5].tolist()}"
        )


# A case touching every kernel (filled, unfilled and stippled triangles, lines, points, per
# pixel lighting), drawn once first so that compiling is not counted against the timeout.
def _warm_up() -> None:
    for phong in (False, True):
        case = Case(8, 8, phong, (0, 0, 8, 8), None, [("glViewport", (0, 0, 8, 8))])
        quad = [(-0.9, -0.9, 0.0, 1.0), (0.9, -0.9, 0.5, 1.0), (0.9, 0.9, 0.0, 1.0)]
        quad.append((-0.9, 3.0, 0.0, 1.0))  # clipped
        outline = [("glPolygonMode", (gl.GL_FRONT_AND_BACK, gl.GL_LINE))]
        stipples = [("glEnable", (gl.GL_LINE_STIPPLE,)), ("glLineStipple", (1, 0x0F0F))]
        stipples += [("glEnable", (gl.GL_POLYGON_STIPPLE,)), ("glPolygonStipple", (bytes(128),))]
        light = [("glEnable", (gl.GL_LIGHTING,)), ("glEnable", (gl.GL_LIGHT0,))]
        texture = [("glEnable", (gl.GL_TEXTURE_2D,))]
        texture += [("glTexImage2D", (gl.GL_TEXTURE_2D, 0, gl.GL_RGBA, 1, 1, 0, gl.GL_RGBA,
                                      gl.GL_UNSIGNED_BYTE, bytes(4)))]  # fmt: skip
        texture += [("glTexParameteri", (gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MIN_FILTER, gl.GL_LINEAR))]
        texture += [("glTexParameteri", (gl.GL_TEXTURE_2D, gl.GL_TEXTURE_WRAP_S, gl.GL_CLAMP))]
        flat = [("glShadeModel", (gl.GL_FLAT,))]
        for state in ([], light, outline, stipples, flat, texture):
            case.steps += state + [("glEnable", (gl.GL_DEPTH_TEST,))]
            for mode in (gl.GL_QUADS, gl.GL_LINE_LOOP, gl.GL_POINTS):
                case.steps += [("glBegin", (mode,))]
                case.steps += [("glVertex4f", v) for v in quad] + [("glEnd", ())]
            check(case)


@contextmanager
def watchdog(seconds: float, program: str, hang_file: Path | None) -> Iterator[None]:
    """Kill the process (faulthandler: it works while a kernel holds the GIL) when the
    block runs longer than ``seconds``; ``program`` is in ``hang_file`` for the report."""
    if hang_file is not None:
        hang_file.write_text(program)
    faulthandler.dump_traceback_later(seconds, exit=True)
    try:
        yield
    finally:
        faulthandler.cancel_dump_traceback_later()


def fuzz(examples: int, rng_seed: int | None, timeout: float, hang_file: Path | None) -> int:
    """Run ``examples`` examples in this process (derandomized without ``rng_seed``);
    returns the number run. Raises on the first failure, after shrinking it."""
    started = time.monotonic()
    with watchdog(COMPILE_TIMEOUT, "# compiling the kernels", hang_file):
        _warm_up()
    print(f"warm-up (compiling the kernels): {time.monotonic() - started:.1f} s", flush=True)
    ran = 0

    @settings(
        max_examples=examples,
        deadline=None,  # the watchdog bounds an example's time; timings here are noisy
        derandomize=rng_seed is None,
        database=None if rng_seed is None else DirectoryBasedExampleDatabase(DATABASE),
        suppress_health_check=[HealthCheck.too_slow, HealthCheck.data_too_large],
        print_blob=True,
    )
    @given(cases())
    def run(case: Case) -> None:
        nonlocal ran
        ran += 1
        program = case.program()
        note(program)
        with watchdog(timeout, program, hang_file):
            check(case)

    if rng_seed is not None:
        run = seed(rng_seed)(run)
    started = time.monotonic()
    run()
    print(f"{ran} examples in {time.monotonic() - started:.1f} s, no failure", flush=True)
    return ran


def run_bounds_checked(
    arguments: list[str], timeout: float | None = None, numba_cache: Path | None = None
) -> int:
    """Run this module with ``arguments`` in a process with NUMBA_BOUNDSCHECK=1 and a fresh
    Numba cache (so no kernel compiled without the checks is reused), or ``numba_cache``, one
    that only bounds-checked kernels went into; its output goes to ours. Returns its exit
    status."""
    scratch = Path(tempfile.mkdtemp(prefix="glemu-fuzz-"))
    hang_file = scratch / "current_example.py"
    cache = numba_cache or scratch / "numba"
    env = dict(os.environ, NUMBA_BOUNDSCHECK="1", NUMBA_CACHE_DIR=str(cache))
    command = [sys.executable, str(Path(__file__).resolve()), *arguments]
    try:
        status = subprocess.run(command + ["--hang-file", str(hang_file)], env=env, timeout=timeout)
        if status.returncode != 0 and hang_file.exists():
            print(f"the example running when the process ended:\n{hang_file.read_text()}")
        return status.returncode
    finally:
        shutil.rmtree(scratch, ignore_errors=True)


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--examples", type=int, default=DEFAULT_EXAMPLES)
    parser.add_argument("--seed", type=int, help="a random one (printed) unless given")
    parser.add_argument(
        "--derandomize", action="store_true", help="CI's fixed examples, no database"
    )
    parser.add_argument("--timeout", type=float, default=120.0, help="seconds per example")
    parser.add_argument("--hang-file", type=Path, help=argparse.SUPPRESS)
    args = parser.parse_args(argv)
    if os.environ.get("NUMBA_BOUNDSCHECK") != "1":
        return run_bounds_checked(sys.argv[1:] if argv is None else argv)
    rng_seed = None
    if not args.derandomize:
        rng_seed = args.seed if args.seed is not None else random.randrange(1 << 32)
        print(f"seed {rng_seed}", flush=True)
    fuzz(args.examples, rng_seed, args.timeout, args.hang_file)
    return 0


if __name__ == "__main__":
    sys.exit(main())
