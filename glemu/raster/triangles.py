"""Stage 6 and 7, triangles: llvmpipe's scan conversion, then the per-fragment operations.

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

The work is split in two kernels: ``_setup`` (per triangle, in parallel) and ``_rasterize``
(per band of rows, in parallel, every band visiting the triangles in order), so each pixel
sees the triangles in submission order whatever the number of threads; per-pixel lighting
has its own ``_rasterize_phong`` (the same rows, lit per fragment), so that programs
without it do not wait for its compilation. ``raster_lines`` hands lines (four edges) and
points (none: their bounds are their squares) to the same ``Fragments.run``.
"""

from __future__ import annotations

import functools
import math
import sys
from dataclasses import dataclass
from typing import Any

import numba as nb
import numpy as np

from ..jit.intrinsics import fma32
from ..jit.threads import serial_if_few
from ..vertex.lighting import SCRATCH_ROWS, load_point, load_terms, shade_points

FIXED_ONE = 256  # 1/256 pixel subpixel precision (8 bits)
DEPTH_MAX = float((1 << 24) - 1)

# Face culling, as _setup takes it.
CULL_NONE, CULL_FRONT, CULL_BACK, CULL_ALL = 0, 1, 2, 3

# Depth functions, in the order of GL_NEVER .. GL_ALWAYS (0x0200 + i). Each is a set of
# bits, passing where z < stored (bit 0), z == stored (bit 1), z > stored (bit 2).
DEPTH_NEVER, DEPTH_LESS, DEPTH_EQUAL, DEPTH_LEQUAL = 0, 1, 2, 3
DEPTH_GREATER, DEPTH_NOTEQUAL, DEPTH_GEQUAL, DEPTH_ALWAYS = 4, 5, 6, 7

# Where each RGBA channel's byte sits in a pixel read as one native uint32.
CHANNEL_SHIFTS = (0, 8, 16, 24) if sys.byteorder == "little" else (24, 16, 8, 0)

# A row's passes over scratch arrays (depths, 1/w, colors) run on past its span to a
# multiple of ROW_PAD fragments where the arrays have room, so that no scalar loop finishes
# them (LLVM's vector loops leave up to 31 fragments to one, a cost per row).
ROW_PAD = 32

# Columns of the per-vertex window array.
WX, WY, WZ, WINV_W = 0, 1, 2, 3


@nb.njit(cache=True, inline="always")
def _snap(v: float) -> int:
    # float32 arithmetic, then round half to even (lrintf), as llvmpipe snaps.
    return int(np.rint(np.float32(np.float32(v) - np.float32(0.5)) * np.float32(FIXED_ONE)))


@nb.njit(cache=True, inline="always")
def _in_range(vertex: np.ndarray) -> bool:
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


@nb.njit(cache=True, parallel=True)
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
    clip_rect: np.ndarray,
    offset_units: float,
    offset_scale: float,
    edges: np.ndarray,
    bounds: np.ndarray,
    planes: np.ndarray,
    faces: np.ndarray,
    live: np.ndarray,
) -> None:
    """Per triangle: edges (m, 3, 3) int64 rows (A, B, C) with a pixel inside where
    A X + B Y + C > 0 at its center; bounds (m, 4) pixel columns/rows; planes
    (m, 2 + face_width, 3) for 1/w, z and each attribute (times 1/w unless flat); faces (m)
    0 front, 1 back (always 0 unless ``two_sided``); live (m) whether to draw.
    ``attributes`` holds ``face_width`` columns, or with ``per_face`` that many for each
    face, the back face's after the front's. A polygon offset (``offset_units`` already in
    depth units) moves the vertices' depths as llvmpipe's setup does."""
    m = triangles.shape[0]
    half = np.float32(0.5)
    for t in nb.prange(m):
        live[t] = False
        i0, i1, i2 = triangles[t, 0], triangles[t, 1], triangles[t, 2]
        if not (_in_range(window[i0]) and _in_range(window[i1]) and _in_range(window[i2])):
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
        for a in range(face_width):
            column = offset + a
            if flat:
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


@nb.njit(cache=True, inline="always")
def _evaluate(planes: np.ndarray, t: int, p: int, x: np.float32, y: np.float32) -> np.float32:
    # llvmpipe: fma(dady, y, fma(dadx, x, a0)) at the pixel center.
    return fma32(
        np.float32(planes[t, p, 2]),
        y,
        fma32(np.float32(planes[t, p, 1]), x, np.float32(planes[t, p, 0])),
    )


@nb.njit(cache=True, inline="always")
def _unorm8(c: np.float32) -> np.uint32:
    # Clamped (NaN to 0) with selects rather than branches, so that a row's loop vectorizes.
    c = c if c > np.float32(0.0) else np.float32(0.0)
    c = c if c < np.float32(1.0) else np.float32(1.0)
    return np.uint32(np.rint(np.float32(c * np.float32(255.0))))


# How fragments get their color from the planes.
SHADE_INTERPOLATED, SHADE_FLAT, SHADE_PHONG = 0, 1, 2
# Per-pixel lighting's planes after 1/w and z: eye position, normal, vertex color.
PHONG_EYE, PHONG_NORMAL, PHONG_COLOR, PHONG_WIDTH = 0, 3, 6, 10
# Fragments _rasterize_phong lights together: their scratch rows stay in the cache.
PHONG_BATCH = 128


@nb.njit(cache=True)
def phong_attributes(eye: np.ndarray, normals: np.ndarray, colors: np.ndarray) -> np.ndarray:
    """Per-pixel lighting's values of each vertex, (n, PHONG_WIDTH): the eye-space position
    (eye's first three columns), the eye-space normal and the RGBA color (``colors`` (n, 4),
    or (1, 4) for every vertex). One pass (numpy's concatenate of the three took 2.6 ms of
    a 1024 x 1024 Phong frame, 0.7 here)."""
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


@nb.njit(cache=True, inline="always")
def _padded(span: int, scratch: np.ndarray) -> int:
    """``span`` rounded up to a multiple of ROW_PAD, within ``scratch``'s last axis; a
    span shorter than ROW_PAD is left as it is (a scalar loop is faster there)."""
    if span < ROW_PAD:
        return span
    return min(-(-span // ROW_PAD) * ROW_PAD, scratch.shape[-1])


@nb.njit(cache=True, inline="always")
def _row_fragments(
    edges: np.ndarray,
    bounds: np.ndarray,
    planes: np.ndarray,
    t: int,
    y: int,
    stippled: np.ndarray,
    stipple: np.ndarray,
    depth_test: bool,
    depth_func: int,
    depth_write: bool,
    depth: np.ndarray,
    depth_flat: np.ndarray,
    depths: np.ndarray,
    passed: np.ndarray,
) -> tuple[int, int, int]:
    """Row ``y`` of primitive ``t``: its first column, its span of columns, and how many
    of them pass the stipple and depth tests (``passed``; depths written as they pass).
    A row's fragments go through in passes (depth, tests, then the caller's colors and
    writes), so the passes without branches vectorize."""
    x_first = bounds[t, 0]
    x_last = bounds[t, 2]
    for e in range(edges.shape[1]):  # 3 for triangles; lines and points vary
        a = edges[t, e, 0]
        rhs = -(edges[t, e, 1] * y + edges[t, e, 2])  # inside where a x > rhs
        if a > 0:
            x_first = max(x_first, rhs // a + 1)
        elif a < 0:
            x_last = min(x_last, -(rhs // -a) - 1)
        elif rhs >= 0:
            x_last = x_first - 1
    span = x_last - x_first + 1
    if span <= 0:
        return x_first, 0, 0
    fy = np.float32(y)
    # The plane's terms as locals, so the loop keeps them in registers and vectorizes.
    z0, dzdx, dzdy = planes[t, 1, 0], planes[t, 1, 1], planes[t, 1, 2]
    for i in range(_padded(span, depths)):
        z = fma32(dzdy, fy, fma32(dzdx, np.float32(x_first + i), z0))
        z = min(max(z, np.float32(0.0)), np.float32(1.0))
        depths[i] = np.uint32(np.rint(np.float32(z * np.float32(DEPTH_MAX))))
    # The tests without branches: the stipple row's bit for x (all set when not stippled),
    # the depth function's bit for how z compares (ALWAYS when the test is off); the depth
    # stored back is the old one where the fragment fails or writes are off.
    bits = stipple[(depth.shape[0] - 1 - y) & 31] if stippled[t] else np.uint32(0xFFFFFFFF)
    func = depth_func if depth_test else DEPTH_ALWAYS
    write = depth_test and depth_write
    base = np.uint64(y * depth.shape[1] + x_first)  # unsigned: no index wraps around
    count = 0
    for i in range(span):
        at = base + np.uint64(i)
        z, stored = depths[i], depth_flat[at]
        order = np.uint32(z >= stored) + np.uint32(z > stored)  # 0 less, 1 equal, 2 greater
        keep = (bits >> np.uint32((x_first + i) & 31)) & (np.uint32(func) >> order) & 1 != 0
        depth_flat[at] = z if keep and write else stored
        passed[i] = keep
        count += keep
    return x_first, span, count


@nb.njit(cache=True, inline="always")
def _inverse_w(planes: np.ndarray, t: int, x_first: int, span: int, fy: np.float32, out):
    w0, dwdx, dwdy = planes[t, 0, 0], planes[t, 0, 1], planes[t, 0, 2]
    n = _padded(span, out)
    if dwdx == 0 and dwdy == 0:
        # Affine (an orthographic projection): a zero slope times x >= 0 adds the slope's
        # zero whatever x is, so 1/w is the same at every pixel center of the row.
        out[:n] = np.float32(1.0) / fma32(dwdy, fy, fma32(dwdx, np.float32(x_first), w0))
        return
    for i in range(n):
        out[i] = np.float32(1.0) / fma32(dwdy, fy, fma32(dwdx, np.float32(x_first + i), w0))


@nb.njit(cache=True, inline="always")
def _perspective_span(planes, t, p, x_first, span, fy, inverse_w, values, c, add) -> None:
    """values[c, :span] = (or, with ``add``, +=) plane p at the row's pixel centers times
    1/w, and on to the padding; the plane's terms are locals so that the loop keeps them in
    registers and vectorizes."""
    a0, dadx, dady = planes[t, p, 0], planes[t, p, 1], planes[t, p, 2]
    for i in range(_padded(span, values)):
        a = fma32(dady, fy, fma32(dadx, np.float32(x_first + i), a0)) * inverse_w[i]
        values[c, i] = values[c, i] + a if add else a


@nb.njit(cache=True, inline="always")
def _write_row(color32, width, y, x_first, span, passed, values, color_mask) -> None:
    """Row y's passed fragments, values (4, span) RGBA in [0, 1] (clamped here), into the
    channels color_mask enables: each pixel as one uint32 of ``color32`` (the color buffer
    as one flat row of words), selected without branches."""
    base = np.uint64(y * width + x_first)  # unsigned: no index wraps around
    kept = np.uint32(0)
    for c in range(4):
        if color_mask[c]:
            kept |= np.uint32(0xFF) << np.uint32(CHANNEL_SHIFTS[c])
    for i in range(span):
        word = (
            (_unorm8(values[0, i]) << np.uint32(CHANNEL_SHIFTS[0]))
            | (_unorm8(values[1, i]) << np.uint32(CHANNEL_SHIFTS[1]))
            | (_unorm8(values[2, i]) << np.uint32(CHANNEL_SHIFTS[2]))
            | (_unorm8(values[3, i]) << np.uint32(CHANNEL_SHIFTS[3]))
        )
        at = base + np.uint64(i)
        old = color32[at]
        new = (old & ~kept) | (word & kept)
        color32[at] = new if passed[i] else old


@nb.njit(cache=True, parallel=True)
def _rasterize(
    edges: np.ndarray,
    bounds: np.ndarray,
    planes: np.ndarray,
    live: np.ndarray,
    flat: bool,
    colors: int,
    stippled: np.ndarray,
    stipple: np.ndarray,
    depth_test: bool,
    depth_func: int,
    depth_write: bool,
    color_mask: np.ndarray,
    color: np.ndarray,
    depth: np.ndarray,
    bands: int,
) -> None:
    """Fragments of the primitives set up in (edges, bounds, planes, live), per band of
    rows, colored by their planes (``flat``: by the planes' constants). A primitive marked
    in ``stippled`` keeps only the fragments whose bit of the polygon stipple is set: bit
    x modulo 32 of the word ``stipple`` (32) holds for GL's window y modulo 32. ``colors``
    is how many RGBA colors the planes carry (2: primary and secondary, summed per
    fragment)."""
    height, width = color.shape[0], color.shape[1]
    rows_per_band = (height + bands - 1) // bands
    for band in nb.prange(bands):
        band_top = band * rows_per_band
        band_bottom = min(height, band_top + rows_per_band) - 1
        depth_flat = depth.reshape(-1)
        color32 = color.view(np.uint32).reshape(-1)
        depths = np.empty(width + ROW_PAD, np.uint32)
        passed = np.empty(width, np.bool_)
        inverse_w = np.empty(width + ROW_PAD, np.float32)
        values = np.empty((4, width + ROW_PAD), np.float32)
        flat_rgba = np.empty(4, np.float32)
        for t in range(edges.shape[0]):
            if not live[t]:
                continue
            if flat:
                for c in range(4):
                    flat_rgba[c] = planes[t, 2 + c, 0]
                    if colors == 2:
                        flat_rgba[c] += planes[t, 6 + c, 0]
            for y in range(max(bounds[t, 1], band_top), min(bounds[t, 3], band_bottom) + 1):
                x_first, span, count = _row_fragments(
                    edges, bounds, planes, t, y, stippled, stipple,
                    depth_test, depth_func, depth_write, depth, depth_flat, depths, passed,
                )  # fmt: skip
                if count == 0:
                    continue
                fy = np.float32(y)
                if flat:
                    for c in range(4):
                        values[c, :span] = flat_rgba[c]
                else:
                    _inverse_w(planes, t, x_first, span, fy, inverse_w)
                    for p in range(4 * colors):  # the secondary color's planes added
                        _perspective_span(
                            planes, t, 2 + p, x_first, span, fy, inverse_w, values, p & 3, p >= 4
                        )
                _write_row(color32, width, y, x_first, span, passed, values, color_mask)


@nb.njit(cache=True, parallel=True)
def _rasterize_phong(
    edges: np.ndarray,
    bounds: np.ndarray,
    planes: np.ndarray,
    live: np.ndarray,
    faces: np.ndarray,
    lights: np.ndarray,
    model: np.ndarray,
    materials: np.ndarray,
    material_rows: np.ndarray,
    stippled: np.ndarray,
    stipple: np.ndarray,
    depth_test: bool,
    depth_func: int,
    depth_write: bool,
    color_mask: np.ndarray,
    color: np.ndarray,
    depth: np.ndarray,
    bands: int,
) -> None:
    """``_rasterize`` for per-pixel lighting: the planes carry PHONG_WIDTH values and each
    fragment is lit (``lighting.shade_points``) with its primitive's face and material row.
    The fragments that pass the tests in a band are gathered, from primitive to primitive,
    and lit and written together, PHONG_BATCH at a time and in the order they passed: the
    tests see every earlier depth at once, and a later fragment's color still overwrites
    an earlier one's. A kernel of its own, as the lighting makes it slow to compile."""
    height, width = color.shape[0], color.shape[1]
    rows_per_band = (height + bands - 1) // bands
    for band in nb.prange(bands):
        band_top = band * rows_per_band
        band_bottom = min(height, band_top + rows_per_band) - 1
        depth_flat = depth.reshape(-1)
        depths = np.empty(width, np.uint32)
        passed = np.empty(width, np.bool_)
        inverse_w = np.empty(width, np.float32)
        points = np.empty((SCRATCH_ROWS, PHONG_BATCH))
        lit = np.empty((8, PHONG_BATCH))
        at = np.empty((PHONG_BATCH, 2), np.int64)  # each gathered fragment's (y, x)
        rows = np.empty(PHONG_BATCH, np.int64)  # and its primitive's material row and face
        sides = np.empty(PHONG_BATCH, np.int64)
        gathered = 0
        for t in range(edges.shape[0]):
            if not live[t]:
                continue
            for y in range(max(bounds[t, 1], band_top), min(bounds[t, 3], band_bottom) + 1):
                x_first, span, count = _row_fragments(
                    edges, bounds, planes, t, y, stippled, stipple,
                    depth_test, depth_func, depth_write, depth, depth_flat, depths, passed,
                )  # fmt: skip
                if count == 0:
                    continue
                fy = np.float32(y)
                _inverse_w(planes, t, x_first, span, fy, inverse_w)
                for i in range(span):
                    if passed[i]:
                        gathered = _gather(
                            points, lit, at, rows, sides, gathered, planes, t, x_first + i, y,
                            inverse_w[i], material_rows[t], faces[t], lights, model, materials,
                            color, color_mask,
                        )  # fmt: skip
        _light_fragments(
            points, lit, at, rows, sides, gathered, lights, model, materials, color, color_mask
        )


@nb.njit(cache=True, inline="always")
def _gather(
    points, lit, at, rows, sides, gathered, planes, t, x, y, rw, material_row, face,
    lights, model, materials, color, color_mask,
) -> int:  # fmt: skip
    """Gather fragment (x, y) of primitive t (1/w there: ``rw``), lighting and writing
    the gathered ones first when the scratch is full; how many are gathered now."""
    if gathered == points.shape[1]:
        _light_fragments(
            points, lit, at, rows, sides, gathered, lights, model, materials, color, color_mask
        )
        gathered = 0
    _load_fragment(points, gathered, planes, t, np.float32(x), np.float32(y), rw)
    at[gathered, 0], at[gathered, 1] = y, x
    rows[gathered], sides[gathered] = material_row, face
    return gathered + 1


@nb.njit(cache=True, inline="always")
def _load_fragment(points, k, planes, t, fx, fy, rw) -> None:
    """Per-pixel lighting's point k: the perspective-correct eye position and normal
    (renormalized), and the vertex color for color material."""
    px = _evaluate(planes, t, 2 + PHONG_EYE, fx, fy) * rw
    py = _evaluate(planes, t, 3 + PHONG_EYE, fx, fy) * rw
    pz = _evaluate(planes, t, 4 + PHONG_EYE, fx, fy) * rw
    nx = _evaluate(planes, t, 2 + PHONG_NORMAL, fx, fy) * rw
    ny = _evaluate(planes, t, 3 + PHONG_NORMAL, fx, fy) * rw
    nz = _evaluate(planes, t, 4 + PHONG_NORMAL, fx, fy) * rw
    length = math.sqrt(nx * nx + ny * ny + nz * nz)
    inv = 1.0 / length if length > 0.0 else 0.0
    vertex_color = (
        np.float64(_evaluate(planes, t, 2 + PHONG_COLOR, fx, fy) * rw),
        np.float64(_evaluate(planes, t, 3 + PHONG_COLOR, fx, fy) * rw),
        np.float64(_evaluate(planes, t, 4 + PHONG_COLOR, fx, fy) * rw),
        np.float64(_evaluate(planes, t, 5 + PHONG_COLOR, fx, fy) * rw),
    )
    load_point(points, k, (px, py, pz), (nx * inv, ny * inv, nz * inv), vertex_color)


@nb.njit(cache=True, inline="always")
def _light_fragments(
    points, lit, at, rows, sides, count, lights, model, materials, color, color_mask
) -> None:
    """Light the ``count`` gathered fragments, each with its primitive's material row and
    face, and write them: primary plus secondary, each clamped, in float32."""
    load_terms(points, count, materials, rows, sides, model)
    shade_points(points, count, lights, model, lit)
    for k in range(count):
        y, x = at[k, 0], at[k, 1]
        for c in range(4):
            if color_mask[c]:
                value = np.float32(min(max(lit[c, k], 0.0), 1.0)) + np.float32(
                    min(max(lit[4 + c, k], 0.0), 1.0)
                )
                color[y, x, c] = _unorm8(value)


@dataclass
class SetUp:
    """Primitives ready for ``_rasterize``: edges (m, e, 3), bounds (m, 4), planes
    (m, 2 + k, 3) in float32 as llvmpipe keeps them, live, faces (0 front, 1 back) and
    stippled (polygon stipple) per primitive."""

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


_NO_STIPPLE = np.ones((32, 32), np.bool_)


@functools.lru_cache(maxsize=16)
def _stipple_words(pattern: bytes) -> np.ndarray:
    """Each row of a (32, 32) bool stipple pattern as one word, bit x for column x, which
    the kernels test (kept: a draw would compute them again from the same pattern)."""
    rows = np.frombuffer(pattern, np.bool_).reshape(32, 32).astype(np.uint64)
    return (rows @ (1 << np.arange(32, dtype=np.uint64))).astype(np.uint32)


class Fragments:
    """The per-fragment state and buffers a draw writes with, and how fragments are
    colored; built once per draw by the pipeline and shared by triangles, lines, points."""

    def __init__(
        self,
        *,
        depth_test: bool,
        depth_func: int,
        depth_write: bool,
        color_mask: tuple,
        color: np.ndarray,
        depth: np.ndarray,
        threads: int | None = None,
        stipple: np.ndarray | None = None,
    ) -> None:
        pattern = _NO_STIPPLE if stipple is None else stipple
        # A copy of the kept words (which must stay as they are), writable: a read-only
        # array would be another compile of the kernels.
        self.stipple = _stipple_words(np.asarray(pattern, np.bool_).tobytes()).copy()
        self.depth_test = depth_test
        self.depth_func = depth_func
        self.depth_write = depth_write
        self.color_mask = np.asarray(color_mask, np.bool_)
        self.color = color
        self.depth = depth
        self.bands = max(1, threads or nb.get_num_threads())

    def run(
        self, prims: SetUp, *, shading: int, colors: int = 1, phong: tuple | None = None
    ) -> None:
        """Rasterize set-up primitives; ``phong`` is (lights, model, materials,
        material_rows) for SHADE_PHONG."""
        if shading == SHADE_PHONG:
            assert phong is not None, "per-pixel lighting needs its lights and materials"
            lights, model, materials, rows = phong
            _rasterize_phong(
                prims.edges,
                prims.bounds,
                prims.planes,
                prims.live,
                prims.faces,
                lights,
                model,
                materials,
                rows,
                prims.stippled,
                self.stipple,
                self.depth_test,
                self.depth_func,
                self.depth_write,
                self.color_mask,
                self.color,
                self.depth,
                self.bands,
            )
            return
        _rasterize(
            prims.edges,
            prims.bounds,
            prims.planes,
            prims.live,
            shading == SHADE_FLAT,
            colors,
            prims.stippled,
            self.stipple,
            self.depth_test,
            self.depth_func,
            self.depth_write,
            self.color_mask,
            self.color,
            self.depth,
            self.bands,
        )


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
) -> SetUp:
    """Set up ``triangles`` (m, 4: v0, v1, v2, provoking).

    ``window`` (n, 4) holds x, y (down), z in [0, 1] and 1/w per vertex; ``attributes`` the
    values to interpolate: ``colors`` RGBA colors per face (front, then back when
    ``two_sided``), or with SHADE_PHONG the PHONG_WIDTH values. ``clip_rect`` is the
    inclusive pixel columns and rows (x0, y0, x1, y1) that may be written; ``offset`` the
    polygon offset (units in depth units, factor) llvmpipe's setup applies; ``stippled``
    whether the polygon stipple applies.
    """
    m = len(triangles)
    face_width = PHONG_WIDTH if shading == SHADE_PHONG else 4 * colors
    prims = SetUp.empty(m, 3, 2 + face_width)
    prims.stippled[:] = stippled
    if m == 0:
        return prims
    with serial_if_few(m):
        _setup(
            np.ascontiguousarray(window, np.float64),
            np.ascontiguousarray(attributes, np.float64),
            np.ascontiguousarray(triangles, np.int64),
            cull,
            front_ccw,
            shading == SHADE_FLAT,
            two_sided,
            two_sided and shading != SHADE_PHONG,
            face_width,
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
