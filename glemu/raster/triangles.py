"""Stage 6, triangles: llvmpipe's triangle setup, for the fragment stage's scan.

Coordinates here are window coordinates with y pointing down (row 0 at the top), the frame
llvmpipe rasterizes a window-system buffer in; ``pipeline`` flips y before calling in.

* Vertices snap to 1/256 pixel: ``X = rint(256 (x - 0.5))`` in float32 as llvmpipe does, so
  pixel centers land on integers.
* Edge functions are exact 64-bit integers. A pixel center exactly on an edge belongs to the
  triangle when the edge is a left edge, or a horizontal edge at the triangle's bottom
  (GL's lower-left origin: llvmpipe's ``bottom_edge_rule``).
* Zero snapped area draws nothing; the sign of the snapped area is the facing.
* Attributes are planes through the unsnapped float positions, perspective-correct (a/w and
  1/w interpolated) unless flat; depth is linear in window space, clamped to [0, 1] and
  stored as 24-bit integers.

``_setup`` (per triangle, on the kernel threads) gives each triangle's edges, bounds and
attribute planes; the fragment stage (``glemu.fragment``) scans them row by row. Lines and
points are set up by ``raster_lines`` for the same fragment stage.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import numba as nb
import numpy as np

from ..fragment.kernels import Fragments
from ..fragment.key import SHADE_FLAT, SHADE_PHONG
from ..fragment.stages import PHONG_COLOR, PHONG_EYE, PHONG_NORMAL, PHONG_WIDTH
from ..jit.intrinsics import fma32
from ..jit.threads import run_parts

FIXED_ONE = 256  # 1/256 pixel subpixel precision (8 bits)

# Face culling, as _setup takes it.
CULL_NONE, CULL_FRONT, CULL_BACK, CULL_ALL = 0, 1, 2, 3

# Columns of the per-vertex window array.
WX, WY, WZ, WINV_W = 0, 1, 2, 3


@nb.njit(cache=True, inline="always")
def _snap(v: float) -> int:
    # float32 arithmetic, then round half to even (lrintf), as llvmpipe snaps.
    return int(np.rint(np.float32(np.float32(v) - np.float32(0.5)) * np.float32(FIXED_ONE)))


@nb.njit(cache=True, inline="always")
def in_range(vertex: np.ndarray) -> bool:
    # Far beyond any viewport (|x|, |y| < 2^16 after clipping), small enough for int64 edges.
    limit = 1 << 20
    return (
        abs(vertex[WX]) < limit
        and abs(vertex[WY]) < limit
        and np.isfinite(vertex[WZ])
        and np.isfinite(vertex[WINV_W])
    )


@nb.njit(cache=True, inline="always")
def _clamp01(v: np.float32) -> np.float32:
    return min(max(v, np.float32(0.0)), np.float32(1.0))


@nb.njit(cache=True, inline="always")
def _plane(
    a0: np.float32,
    a1: np.float32,
    a2: np.float32,
    x0c: np.float32,
    y0c: np.float32,
    dx01o: np.float32,
    dy01o: np.float32,
    dx20o: np.float32,
    dy20o: np.float32,
    out: np.ndarray,
) -> None:
    """An attribute's plane (a at pixel (0, 0), da/dx, da/dy), in float32 in the order of
    llvmpipe's setup (``lp_state_setup.c``)."""
    da01 = a0 - a1
    da20 = a2 - a0
    dadx = da01 * dy20o - da20 * dy01o
    dady = da20 * dx01o - da01 * dx20o
    out[0] = a0 - (dadx * x0c + dady * y0c)
    out[1] = dadx
    out[2] = dady


@nb.njit(cache=True, error_model="numpy")
def window_positions(clip: np.ndarray, scale: np.ndarray, translate: np.ndarray) -> np.ndarray:
    """(n, 4) window x, y, z and 1/w from float32 clip positions, as llvmpipe computes
    them: 1/w, ndc = clip * (1/w), then fma(ndc, scale, translate), all in float32."""
    n = clip.shape[0]
    window = np.empty((n, 4))
    for v in range(n):
        inv_w = np.float32(1.0) / clip[v, 3]
        for k in range(3):
            window[v, k] = fma32(clip[v, k] * inv_w, scale[k], translate[k])
        window[v, 3] = inv_w
    return window


# The numpy error model: a division by zero gives inf (the checks below rely on it).
@nb.njit(cache=True, nogil=True, error_model="numpy")
def _setup(
    window: np.ndarray,
    attributes: np.ndarray,
    triangles: np.ndarray,
    cull: int,
    front_ccw: bool,
    flat: bool,
    two_sided: bool,
    per_face: bool,
    face_width: int,
    trailing: int,
    clip_rect: np.ndarray,
    offset_units: float,
    offset_scale: float,
    edges: np.ndarray,
    bounds: np.ndarray,
    planes: np.ndarray,
    faces: np.ndarray,
    live: np.ndarray,
    start: int,
    stop: int,
) -> None:
    """Triangles [start, stop): edges (m, 3, 3) int64 rows (A, B, C) with a pixel inside where
    A X + B Y + C > 0 at its center; bounds (m, 4) pixel columns/rows; planes
    (m, 2 + face_width, 3) for 1/w, z and each attribute (times 1/w unless flat); faces (m)
    0 front, 1 back (always 0 unless ``two_sided``); live (m) whether to draw.
    ``attributes`` holds ``face_width`` columns, or with ``per_face`` that many for each
    face, the back face's after the front's, then ``trailing`` columns always interpolated
    (smooth points' and lines' coverage coordinates, the texture and fog coordinates), planes
    2 + face_width on. A polygon offset (``offset_units`` already in
    depth units) moves the vertices' depths as llvmpipe's setup does."""
    half = np.float32(0.5)
    for t in range(start, stop):
        live[t] = False
        i0, i1, i2 = triangles[t, 0], triangles[t, 1], triangles[t, 2]
        if not (in_range(window[i0]) and in_range(window[i1]) and in_range(window[i2])):
            continue  # only a vertex at w = 0 gets here; it has no window position
        x0, y0 = _snap(window[i0, WX]), _snap(window[i0, WY])
        x1, y1 = _snap(window[i1, WX]), _snap(window[i1, WY])
        x2, y2 = _snap(window[i2, WX]), _snap(window[i2, WY])
        # llvmpipe's area: positive for triangles counter-clockwise in GL's window (y up).
        area = (x0 - x1) * (y2 - y0) - (x2 - x0) * (y0 - y1)
        if area == 0:
            continue
        front = (area > 0) == front_ccw
        if cull == CULL_ALL or (cull == CULL_FRONT and front) or (cull == CULL_BACK and not front):
            continue
        if area < 0:  # llvmpipe sets every triangle up counter-clockwise: (v1, v0, v2)
            i0, i1 = i1, i0
            x0, y0, x1, y1 = x1, y1, x0, y0
        faces[t] = 0 if front or not two_sided else 1
        xs = (x0, x1, x2)
        ys = (y0, y1, y2)
        for i in range(3):
            j = (i + 1) % 3
            dcdx = ys[i] - ys[j]
            dcdy = xs[i] - xs[j]
            c = dcdx * xs[i] - dcdy * ys[i]
            # Ties: left edges and (bottom_edge_rule) GL-bottom edges are inside.
            if dcdx < 0 or (dcdx == 0 and dcdy < 0):
                c += 1
            edges[t, i, 0] = -dcdx * FIXED_ONE
            edges[t, i, 1] = dcdy * FIXED_ONE
            edges[t, i, 2] = c
        xmin = min(x0, min(x1, x2))
        xmax = max(x0, max(x1, x2))
        ymin = min(y0, min(y1, y2))
        ymax = max(y0, max(y1, y2))
        # Pixel centers are at integer multiples of FIXED_ONE.
        bounds[t, 0] = max(clip_rect[0], -((-xmin) // FIXED_ONE))
        bounds[t, 1] = max(clip_rect[1], -((-ymin) // FIXED_ONE))
        bounds[t, 2] = min(clip_rect[2], xmax // FIXED_ONE)
        bounds[t, 3] = min(clip_rect[3], ymax // FIXED_ONE)
        if bounds[t, 0] > bounds[t, 2] or bounds[t, 1] > bounds[t, 3]:
            continue

        # Attribute planes through the float positions, in float32 as llvmpipe sets them up.
        p0x, p0y = np.float32(window[i0, WX]), np.float32(window[i0, WY])
        p1x, p1y = np.float32(window[i1, WX]), np.float32(window[i1, WY])
        p2x, p2y = np.float32(window[i2, WX]), np.float32(window[i2, WY])
        x0c, y0c = p0x - half, p0y - half
        dx01, dy01 = p0x - p1x, p0y - p1y
        dx20, dy20 = p2x - p0x, p2y - p0y
        ooa = np.float32(1.0) / (dx01 * dy20 - dy01 * dx20)
        if not np.isfinite(ooa):
            continue
        dx01o, dy01o, dx20o, dy20o = dx01 * ooa, dy01 * ooa, dx20 * ooa, dy20 * ooa
        _plane(
            np.float32(window[i0, WINV_W]),
            np.float32(window[i1, WINV_W]),
            np.float32(window[i2, WINV_W]),
            x0c,
            y0c,
            dx01o,
            dy01o,
            dx20o,
            dy20o,
            planes[t, 0],
        )
        z0 = np.float32(window[i0, WZ])
        z1 = np.float32(window[i1, WZ])
        z2 = np.float32(window[i2, WZ])
        if offset_units != 0.0 or offset_scale != 0.0:
            # lp_do_offset_tri: the slopes from cross(v0 - v1, v2 - v0), each vertex moved
            # and clamped to [0, 1].
            dz01 = z0 - z1
            dz20 = z2 - z0
            dzdx = abs((dz20 * dy01 - dy20 * dz01) * ooa)
            dzdy = abs((dx20 * dz01 - dz20 * dx01) * ooa)
            steepest = dzdx if not dzdx <= dzdy else dzdy  # LLVM's unordered "greater"
            zoffset = np.float32(offset_units) + steepest * np.float32(offset_scale)
            z0 = _clamp01(z0 + zoffset)
            z1 = _clamp01(z1 + zoffset)
            z2 = _clamp01(z2 + zoffset)
        _plane(z0, z1, z2, x0c, y0c, dx01o, dy01o, dx20o, dy20o, planes[t, 1])
        offset = face_width * faces[t] if per_face else 0
        provoking = triangles[t, 3]
        for a in range(face_width + trailing):
            column = offset + a  # a color of the face, else a trailing column
            if a >= face_width:
                column = attributes.shape[1] - trailing + (a - face_width)
            if flat and a < face_width:
                planes[t, 2 + a, 0] = np.float32(attributes[provoking, column])
                planes[t, 2 + a, 1] = 0.0
                planes[t, 2 + a, 2] = 0.0
                continue
            _plane(
                np.float32(attributes[i0, column]) * np.float32(window[i0, WINV_W]),
                np.float32(attributes[i1, column]) * np.float32(window[i1, WINV_W]),
                np.float32(attributes[i2, column]) * np.float32(window[i2, WINV_W]),
                x0c,
                y0c,
                dx01o,
                dy01o,
                dx20o,
                dy20o,
                planes[t, 2 + a],
            )
        live[t] = True


@nb.njit(cache=True)
def phong_attributes(eye: np.ndarray, normals: np.ndarray, colors: np.ndarray) -> np.ndarray:
    """Per-pixel lighting's values of each vertex, (n, PHONG_WIDTH): the eye-space position
    (eye's first three columns), the eye-space normal and the RGBA color (``colors`` (n, 4),
    or (1, 4) for every vertex), in one pass rather than numpy's concatenate of the three."""
    n = eye.shape[0]
    color_step = 1 if colors.shape[0] == n else 0
    out = np.empty((n, PHONG_WIDTH))
    for i in range(n):
        for k in range(3):
            out[i, PHONG_EYE + k] = eye[i, k]
            out[i, PHONG_NORMAL + k] = normals[i, k]
        for c in range(4):
            out[i, PHONG_COLOR + c] = colors[i * color_step, c]
    return out


@dataclass
class SetUp:
    """Primitives ready for the fragment stage (``fragment.kernels``): edges (m, e, 3),
    bounds (m, 4), planes (m, 2 + k, 3) in float32 as llvmpipe keeps them, live, faces (0
    front, 1 back) and stippled (polygon stipple) per primitive."""

    edges: np.ndarray
    bounds: np.ndarray
    planes: np.ndarray
    live: np.ndarray
    faces: np.ndarray
    stippled: np.ndarray

    @classmethod
    def empty(cls, m: int, edge_count: int, plane_count: int) -> SetUp:
        """Nothing live yet; edges, bounds and planes left unwritten (tens of megabytes a
        frame): a setup writes them for the primitives it makes live, and only those are
        read."""
        return cls(
            np.empty((m, edge_count, 3), np.int64),
            np.empty((m, 4), np.int64),
            np.empty((m, plane_count, 3), np.float32),
            np.zeros(m, np.bool_),
            np.zeros(m, np.int64),
            np.zeros(m, np.bool_),
        )


def interleave(parts: list[tuple[SetUp, np.ndarray]], m: int) -> SetUp:
    """Primitives of several kinds as one sequence: each part's rows go to its positions.
    Missing edges are padded with an edge every pixel is inside (0 X + 0 Y + 1 > 0)."""
    edge_count = max(part.edges.shape[1] for part, _ in parts)
    out = SetUp.empty(m, edge_count, parts[0][0].planes.shape[1])
    out.edges[:] = (0, 0, 1)
    for part, rows in parts:
        out.edges[rows, : part.edges.shape[1]] = part.edges
        out.bounds[rows] = part.bounds
        out.planes[rows] = part.planes
        out.live[rows] = part.live
        out.faces[rows] = part.faces
        out.stippled[rows] = part.stippled
    return out


def setup_triangles(
    window: np.ndarray,
    attributes: np.ndarray,
    triangles: np.ndarray,
    *,
    cull: int,
    front_ccw: bool,
    shading: int,
    clip_rect: tuple[int, int, int, int],
    two_sided: bool = False,
    colors: int = 1,
    offset: tuple[float, float] = (0.0, 0.0),
    stippled: bool = False,
    trailing: int = 0,
    coverage: int = 0,
) -> SetUp:
    """Set up ``triangles`` (m, 4: v0, v1, v2, provoking).

    ``window`` (n, 4) holds x, y (down), z in [0, 1] and 1/w per vertex; ``attributes`` the
    values to interpolate: ``colors`` RGBA colors per face (front, then back when
    ``two_sided``), or with SHADE_PHONG the PHONG_WIDTH values. ``clip_rect`` is the
    inclusive pixel columns and rows (x0, y0, x1, y1) that may be written; ``offset`` the
    polygon offset (units in depth units, factor) llvmpipe's setup applies; ``stippled``
    whether the polygon stipple applies; ``trailing`` how many values never flat follow
    the attributes (the texture coordinates, the fog coordinate), ``coverage`` how many
    coverage coordinates of a smooth point or line (``raster.smooth``) come between them.
    """
    m = len(triangles)
    face_width = PHONG_WIDTH if shading == SHADE_PHONG else 4 * colors
    prims = SetUp.empty(m, 3, 2 + face_width + coverage + trailing)
    prims.stippled[:] = stippled
    if m == 0:
        return prims
    run_parts(
        _setup,
        m,
        np.ascontiguousarray(window, np.float64),
        np.ascontiguousarray(attributes, np.float64),
        np.ascontiguousarray(triangles, np.int64),
        cull,
        front_ccw,
        shading == SHADE_FLAT,
        two_sided,
        two_sided and shading != SHADE_PHONG,
        face_width,
        coverage + trailing,
        np.asarray(clip_rect, np.int64),
        np.float32(offset[0]),
        np.float32(offset[1]),
        prims.edges,
        prims.bounds,
        prims.planes,
        prims.faces,
        prims.live,
    )
    return prims


def rasterize_triangles(
    window: np.ndarray,
    attributes: np.ndarray,
    triangles: np.ndarray,
    fragments: Fragments,
    *,
    shading: int,
    colors: int = 1,
    phong: tuple | None = None,
    **setup: Any,
) -> None:
    """Set up and draw ``triangles`` (see ``setup_triangles`` for the arguments)."""
    if len(triangles) == 0:
        return
    prims = setup_triangles(window, attributes, triangles, shading=shading, colors=colors, **setup)
    fragments.run(prims, shading=shading, colors=colors, phong=phong)
