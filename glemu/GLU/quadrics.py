"""GLU quadrics as SGI libGLU 9.0 (``libutil/quad.c``) draws them.

Each shape is a function of a GL namespace (``glemu.GL`` when called through ``gluSphere``
& co., anything with ``glBegin``/``glEnd``/``glNormal3f``/``glTexCoord2f``/``glVertex3f`` in
the tests) that makes the same calls libGLU makes, in the same order, with the same values.
libGLU computes in C with ``GLfloat`` variables, ``double`` constants and libm's ``sin`` and
``cos`` of float angles; the expressions below keep each intermediate in the type C gives
it (``_d``: double, ``_f``: rounded to float), so that the vertices agree to the bit.

Where libGLU reads values it never computed (flat normals for GLU_POINT and GLU_SILHOUETTE
of spheres and cylinders, the smooth normal of a sphere's -z pole when stacks > slices),
glemu uses the values the code evidently meant: the smooth normals, and the last entry of
the slice cache (x and y of that normal are ~1e-7 times it).
"""

from __future__ import annotations

import ctypes
import math
import operator
from collections.abc import Callable, Sequence
from typing import Any

import numpy as np

from ..core import enums as E
from .constants import (
    GLU_ERROR,
    GLU_FILL,
    GLU_FLAT,
    GLU_INSIDE,
    GLU_INVALID_ENUM,
    GLU_INVALID_VALUE,
    GLU_LINE,
    GLU_NONE,
    GLU_OUTSIDE,
    GLU_POINT,
    GLU_SILHOUETTE,
    GLU_SMOOTH,
)

# libGLU's caches hold CACHE_SIZE (240) entries: slices (and a sphere's stacks) are clamped
# to one less.
_MAX_DIVISIONS = 239

Vertex = tuple[Any, Any, tuple[float, float, float]]  # (normal or None, texcoord or None, xyz)


class GLUQuadric:
    """A quadric's drawing state, with gluNewQuadric's defaults."""

    def __init__(self) -> None:
        self.normals = GLU_SMOOTH
        self.texture = False
        self.orientation = GLU_OUTSIDE
        self.draw_style = GLU_FILL
        self.error_callback: Callable[[int], Any] | None = None

    def error(self, code: int) -> None:
        """libGLU's gluQuadricError: the error goes to the callback, if there is one."""
        if self.error_callback is not None:
            self.error_callback(code)


# -- argument conversion, as ctypes converts PyOpenGL's arguments -------------------------


def quadric(quad: Any, name: str) -> GLUQuadric:
    if not isinstance(quad, GLUQuadric):
        raise TypeError(f"{name}: expected a quadric from gluNewQuadric, got {quad!r}")
    return quad


def gl_int(value: Any) -> int:
    """A GLint: an integer wrapped to 32 bits (ctypes rejects floats)."""
    return ctypes.c_int32(operator.index(value)).value


def gl_enum(value: Any) -> int:
    return ctypes.c_uint32(operator.index(value)).value


def store(memory: Any, value: float) -> None:
    """A GLU getter's value written where PyOpenGL passes the memory given to libGLU: a
    ctypes scalar (passed by reference) or an array."""
    if hasattr(memory, "value"):
        memory.value = value
    else:
        memory[0] = value


# -- state ---------------------------------------------------------------------------------


def set_callback(quad: GLUQuadric, which: int, function: Callable[[int], Any] | None) -> None:
    # PyOpenGL knows only GLU_ERROR and refuses any other before libGLU sees it.
    if which != GLU_ERROR:
        raise ValueError(f"Don't have a registered callback type for {which!r}")
    quad.error_callback = function


def set_normals(quad: GLUQuadric, normals: int) -> None:
    if normals not in (GLU_SMOOTH, GLU_FLAT, GLU_NONE):
        quad.error(GLU_INVALID_ENUM)
        return
    quad.normals = normals


def set_orientation(quad: GLUQuadric, orientation: int) -> None:
    if orientation not in (GLU_OUTSIDE, GLU_INSIDE):
        quad.error(GLU_INVALID_ENUM)
        return
    quad.orientation = orientation


def set_draw_style(quad: GLUQuadric, style: int) -> None:
    if style not in (GLU_POINT, GLU_LINE, GLU_FILL, GLU_SILHOUETTE):
        quad.error(GLU_INVALID_ENUM)
        return
    quad.draw_style = style


# -- float arithmetic as C does it ---------------------------------------------------------


def _d(values: Any) -> np.ndarray:
    return np.asarray(values, dtype=np.float64)


def _f(values: Any) -> np.ndarray:
    return np.asarray(values, dtype=np.float32)


def _sin_cos(angles: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """libm's sin and cos in double of float angles (numpy's may round differently); NaN
    where C's would be NaN, where Python's math raises."""
    values = [float(a) for a in angles.reshape(-1)]
    sines = [math.sin(a) if math.isfinite(a) else math.nan for a in values]
    cosines = [math.cos(a) if math.isfinite(a) else math.nan for a in values]
    return _d(sines), _d(cosines)


def _closed(values: np.ndarray) -> np.ndarray:
    """A slice cache with its entry [slices] = [0], so the last slice meets the first."""
    return np.concatenate([values, values[:1]])


def _xyz(x: Any, y: Any, z: Any) -> list[tuple[float, float, float]]:
    """Rows of float coordinates (broadcast), as Python floats for the GL calls."""
    x, y, z = np.broadcast_arrays(*(np.atleast_1d(_f(v)) for v in (x, y, z)))
    return list(zip(x.tolist(), y.tolist(), z.tolist(), strict=True))


def _st(s: Any, t: Any) -> list[tuple[float, float]]:
    s, t = np.broadcast_arrays(np.atleast_1d(_f(s)), np.atleast_1d(_f(t)))
    return list(zip(s.tolist(), t.tolist(), strict=True))


def _emit(gl: Any, mode: int, vertices: Sequence[Vertex]) -> None:
    """One primitive: per vertex its normal, then its texture coordinates, then itself."""
    gl.glBegin(mode)
    for normal, texcoord, position in vertices:
        if normal is not None:
            gl.glNormal3f(*normal)
        if texcoord is not None:
            gl.glTexCoord2f(*texcoord)
        gl.glVertex3f(*position)
    gl.glEnd()


def _strip(first: Sequence[Vertex], second: Sequence[Vertex]) -> list[Vertex]:
    """A quad strip's vertices: the two rows interleaved."""
    return [vertex for pair in zip(first, second, strict=True) for vertex in pair]


def _vertices(normals: Any, texcoords: Any, positions: list) -> list[Vertex]:
    """Rows of (normal, texcoord, position); a None column is a call not made."""
    count = len(positions)
    normals = [None] * count if normals is None else normals
    texcoords = [None] * count if texcoords is None else texcoords
    return list(zip(normals, texcoords, positions, strict=True))


# -- gluCylinder ---------------------------------------------------------------------------


def cylinder(
    gl: Any, quad: GLUQuadric, base: float, top: float, height: float, slices: int, stacks: int
) -> None:
    """Quad strips around +z, from radius ``base`` at z = 0 to ``top`` at z = ``height``."""
    slices = min(slices, _MAX_DIVISIONS)
    if slices < 2 or stacks < 1 or base < 0.0 or top < 0.0 or height < 0.0:
        quad.error(GLU_INVALID_VALUE)
        return
    with np.errstate(all="ignore"):
        delta = _f(base - top)
        length = _f(math.sqrt(float(delta * delta) + height * height))
        if length == 0.0:
            quad.error(GLU_INVALID_VALUE)
            return
        _draw_cylinder(gl, quad, base, height, slices, stacks, delta, length)


def _draw_cylinder(
    gl: Any,
    quad: GLUQuadric,
    base: float,
    height: float,
    slices: int,
    stacks: int,
    delta: np.ndarray,
    length: np.ndarray,
) -> None:
    normals, style, outside = quad.normals, quad.draw_style, quad.orientation == GLU_OUTSIDE
    z_normal = delta / length
    xy_ratio = _d(_f(height / _d(length)))
    if not outside:
        xy_ratio = -xy_ratio
    i = np.arange(slices + 1)
    sines, cosines = _sin_cos(_f(2 * math.pi * _d(i[:slices]) / slices))
    sin, cos = _closed(_f(sines)), _closed(_f(cosines))
    # The normals at the vertices, and (flat shading) those of the faces, half a slice back.
    sin2, cos2 = _closed(_f(xy_ratio * sines)), _closed(_f(xy_ratio * cosines))
    sines3, cosines3 = _sin_cos(_f(2 * math.pi * (_d(i[:slices]) - 0.5) / slices))
    sin3, cos3 = _closed(_f(xy_ratio * sines3)), _closed(_f(xy_ratio * cosines3))
    vertex_normals = _xyz(sin2, cos2, z_normal) if normals != GLU_NONE else None
    face_normals = _xyz(sin3, cos3, z_normal) if normals == GLU_FLAT else vertex_normals
    s = _f(1) - _f(i) / _f(slices)

    def ring(j: int, normal: Any) -> list[Vertex]:
        """The vertices at the stack boundary j, with the given normals."""
        radius = _f(base - _d(delta * (_f(j) / _f(stacks))))
        z = _f(_d(j) * height / stacks)
        texcoord = _st(s, _f(j) / _f(stacks)) if quad.texture else None
        return _vertices(normal, texcoord, _xyz(radius * sin, radius * cos, z))

    if style == GLU_FILL:
        for j in range(stacks):
            low, high = ring(j, face_normals), ring(j + 1, None)
            if outside:
                _emit(gl, E.GL_QUAD_STRIP, _strip(low, high))
            else:  # the same normal (once per pair) with the upper vertex first
                first = [(n, t, xyz) for (n, _, _), (_, t, xyz) in zip(low, high, strict=True)]
                second = [(None, t, xyz) for _, t, xyz in low]
                _emit(gl, E.GL_QUAD_STRIP, _strip(first, second))
    elif style == GLU_POINT:
        columns = [ring(j, vertex_normals) for j in range(stacks + 1)]
        points = [
            (column[k][0] if j == 0 else None, *column[k][1:])
            for k in range(slices)
            for j, column in enumerate(columns)
        ]
        _emit(gl, E.GL_POINTS, points)
    elif style in (GLU_LINE, GLU_SILHOUETTE):
        # GLU_LINE adds the inner rings to the silhouette: the end rings and the slice edges.
        inner = list(range(1, stacks)) if style == GLU_LINE else []
        for j in [*inner, 0, stacks]:
            _emit(gl, E.GL_LINE_STRIP, ring(j, face_normals))
        columns = [ring(j, None) for j in range(stacks + 1)]
        for k in range(slices):
            if normals != GLU_NONE:
                gl.glNormal3f(*_xyz(sin2[k], cos2[k], 0.0)[0])
            _emit(gl, E.GL_LINE_STRIP, [column[k] for column in columns])


# -- gluSphere -----------------------------------------------------------------------------


def sphere(gl: Any, quad: GLUQuadric, radius: float, slices: int, stacks: int) -> None:
    """Rings around the z axis from the pole at z = radius (stack 0) to z = -radius."""
    slices, stacks = min(slices, _MAX_DIVISIONS), min(stacks, _MAX_DIVISIONS)
    if slices < 2 or stacks < 1 or radius < 0.0:
        quad.error(GLU_INVALID_VALUE)
        return
    with np.errstate(all="ignore"):
        _draw_sphere(gl, quad, radius, slices, stacks)


def _draw_sphere(gl: Any, quad: GLUQuadric, radius: float, slices: int, stacks: int) -> None:
    normals, style, outside = quad.normals, quad.draw_style, quad.orientation == GLU_OUTSIDE
    sign = 1.0 if outside else -1.0
    i, j = np.arange(slices + 1), np.arange(stacks + 1)
    sines, cosines = _sin_cos(_f(2 * math.pi * _d(i[:slices]) / slices))
    sin_a, cos_a = _closed(_f(sines)), _closed(_f(cosines))
    sines, cosines = _sin_cos(_f(math.pi * _d(j) / stacks))
    sin_b, cos_b = _f(sign * sines), _f(sign * cosines)  # the normals' latitudes
    ring_radius, ring_z = _f(radius * sines), _f(radius * cosines)
    ring_radius[0] = ring_radius[stacks] = 0.0  # so that it comes to a point
    # Flat shading: the normals of the faces, half a slice and half a stack back.
    sines, cosines = _sin_cos(_f(2 * math.pi * (_d(i[:slices]) - 0.5) / slices))
    sin3_a, cos3_a = _closed(_f(sines)), _closed(_f(cosines))
    sines, cosines = _sin_cos(_f(math.pi * (_d(j) - 0.5) / stacks))
    sin3_b, cos3_b = _f(sign * sines), _f(sign * cosines)
    s = _f(1) - _f(i) / _f(slices)

    def ring(k: int) -> list[tuple[float, float, float]]:
        return _xyz(ring_radius[k] * sin_a, ring_radius[k] * cos_a, ring_z[k])

    def around(latitude_sin: Any, latitude_cos: Any, flat: bool = False) -> list:
        """Normals around a ring at a latitude: the vertices' (or, flat, the faces')."""
        if flat:
            return _xyz(sin3_a * latitude_sin, cos3_a * latitude_sin, latitude_cos)
        return _xyz(sin_a * latitude_sin, cos_a * latitude_sin, latitude_cos)

    def texcoords(k: int) -> list | None:
        return _st(s, _f(1) - _f(k) / _f(stacks)) if quad.texture else None

    def cap(z: float, pole: int, k: int, flat_k: int, pole_slice: int, reverse: bool) -> None:
        """A fan from the pole (stack ``pole``, at ``z``) to the ring at stack ``k``;
        reversed, it goes from the last slice to the first and each vertex takes the flat
        normal of the face after it (none for the first)."""
        rim_normals = None
        if normals == GLU_SMOOTH:
            latitude = sin_b[pole]
            pole_normal = _xyz(
                sin_a[pole_slice] * latitude, cos_a[pole_slice] * latitude, cos_b[pole]
            )
            gl.glNormal3f(*pole_normal[0])
            rim_normals = around(sin_b[k], cos_b[k])
        elif normals == GLU_FLAT:
            flat = around(sin3_b[flat_k], cos3_b[flat_k], flat=True)
            rim_normals = [*flat[1:], None] if reverse else flat
        rim = _vertices(rim_normals, None, ring(k))
        apex = (None, None, _xyz(0.0, 0.0, z)[0])
        _emit(gl, E.GL_TRIANGLE_FAN, [apex, *(rim[::-1] if reverse else rim)])

    if style == GLU_FILL:
        rows = range(stacks)
        if not quad.texture:  # the caps as fans (texture coordinates would differ at a pole)
            rows = range(1, stacks - 1)
            cap(radius, 0, 1, 1, 0, reverse=outside)
            # libGLU takes the -z pole's slice entry at index stacks, filled only to slices.
            cap(-radius, stacks, stacks - 1, stacks, min(stacks, slices), reverse=not outside)
        for k in rows:
            first, second = (k + 1, k) if outside else (k, k + 1)
            first_normals = second_normals = None
            if normals == GLU_SMOOTH:
                first_normals = around(sin_b[first], cos_b[first])
                second_normals = around(sin_b[second], cos_b[second])
            elif normals == GLU_FLAT:
                second_normals = around(sin3_b[k + 1], cos3_b[k + 1], flat=True)
            _emit(
                gl,
                E.GL_QUAD_STRIP,
                _strip(
                    _vertices(first_normals, texcoords(first), ring(first)),
                    _vertices(second_normals, texcoords(second), ring(second)),
                ),
            )
    elif style == GLU_POINT:
        points: list[Vertex] = []
        for k in range(stacks + 1):
            normal = around(sin_b[k], cos_b[k]) if normals != GLU_NONE else None
            points += _vertices(normal, texcoords(k), ring(k))[:slices]
        _emit(gl, E.GL_POINTS, points)
    elif style in (GLU_LINE, GLU_SILHOUETTE):  # both: the inner rings and the meridians
        flat = normals == GLU_FLAT
        for k in range(1, stacks):
            normal = around(sin_b[k], cos_b[k], flat) if normals != GLU_NONE else None
            _emit(gl, E.GL_LINE_STRIP, _vertices(normal, texcoords(k), ring(k)))
        latitude_sin, latitude_cos = (sin3_b, cos3_b) if flat else (sin_b, cos_b)
        t = _f(1) - _f(j) / _f(stacks)
        for m in range(slices):
            normal = None
            if normals != GLU_NONE:
                normal = _xyz(sin_a[m] * latitude_sin, cos_a[m] * latitude_sin, latitude_cos)
            texcoord = _st(s[m], t) if quad.texture else None
            meridian = _xyz(sin_a[m] * ring_radius, cos_a[m] * ring_radius, ring_z)
            _emit(gl, E.GL_LINE_STRIP, _vertices(normal, texcoord, meridian))


# -- gluPartialDisk and gluDisk -------------------------------------------------------------


def partial_disk(
    gl: Any,
    quad: GLUQuadric,
    inner: float,
    outer: float,
    slices: int,
    loops: int,
    start: float,
    sweep: float,
) -> None:
    """Loops in the z = 0 plane from radius ``outer`` inwards, the angles in degrees
    clockwise from +y."""
    slices = min(slices, _MAX_DIVISIONS)
    if slices < 2 or loops < 1 or outer <= 0.0 or inner < 0.0 or inner > outer:
        quad.error(GLU_INVALID_VALUE)
        return
    if sweep < -360.0:
        sweep = 360.0  # sic: libGLU makes any sweep below -360 a full turn
    if sweep > 360.0:
        sweep = 360.0
    if sweep < 0.0:
        start, sweep = start + sweep, -sweep
    with np.errstate(all="ignore"):
        _draw_partial_disk(gl, quad, inner, outer, slices, loops, start, sweep)


def _draw_partial_disk(
    gl: Any,
    quad: GLUQuadric,
    inner: float,
    outer: float,
    slices: int,
    loops: int,
    start: float,
    sweep: float,
) -> None:
    style, outside, full = quad.draw_style, quad.orientation == GLU_OUTSIDE, sweep == 360.0
    spokes = slices if full else slices + 1  # the radial lines (and point columns)
    delta = _f(outer - inner)
    offset = _f(start / 180.0 * math.pi)
    i = np.arange(slices + 1)
    sines, cosines = _sin_cos(_f(_d(offset) + (math.pi * sweep) / 180.0 * _d(i) / slices))
    sin, cos = _f(sines), _f(cosines)
    if full:
        sin[slices], cos[slices] = sin[0], cos[0]
    if quad.normals != GLU_NONE:
        gl.glNormal3f(0.0, 0.0, 1.0 if outside else -1.0)

    def ring(radius: np.ndarray) -> list[Vertex]:
        texcoord = None
        if quad.texture:
            scale = _f(_d(radius) / outer / 2)
            texcoord = _st(_d(scale * sin) + 0.5, _d(scale * cos) + 0.5)
        return _vertices(None, texcoord, _xyz(radius * sin, radius * cos, 0.0))

    def loop(j: int) -> list[Vertex]:
        """The circle j loops in from the outer one."""
        return ring(_f(outer - _d(delta * (_f(j) / _f(loops)))))

    if style == GLU_FILL:
        strips = loops
        if inner == 0.0:  # the innermost loop as a fan around the center
            strips = loops - 1
            center = (None, (0.5, 0.5) if quad.texture else None, (0.0, 0.0, 0.0))
            rim = loop(loops - 1)
            _emit(gl, E.GL_TRIANGLE_FAN, [center, *(rim[::-1] if outside else rim)])
        for j in range(strips):
            low, high = loop(j), loop(j + 1)
            _emit(gl, E.GL_QUAD_STRIP, _strip(low, high) if outside else _strip(high, low))
    elif style == GLU_POINT:
        circles = [loop(j) for j in range(loops + 1)]
        _emit(gl, E.GL_POINTS, [circle[k] for k in range(spokes) for circle in circles])
    elif style == GLU_LINE:
        if inner == outer:  # a single circle
            texcoord = _st(_d(sin / _f(2)) + 0.5, _d(cos / _f(2)) + 0.5) if quad.texture else None
            circle = _xyz(inner * _d(sin), inner * _d(cos), 0.0)
            _emit(gl, E.GL_LINE_STRIP, _vertices(None, texcoord, circle))
            return
        circles = [loop(j) for j in range(loops + 1)]
        for circle in circles:
            _emit(gl, E.GL_LINE_STRIP, circle)
        for k in range(spokes):
            _emit(gl, E.GL_LINE_STRIP, [circle[k] for circle in circles])
    elif style == GLU_SILHOUETTE:
        circles = [loop(j) for j in range(loops + 1)]
        if sweep < 360.0:  # the two straight edges
            for k in (0, slices):
                _emit(gl, E.GL_LINE_STRIP, [circle[k] for circle in circles])
        for circle in (circles[0],) if inner == outer else (circles[0], circles[loops]):
            _emit(gl, E.GL_LINE_STRIP, circle)


def disk(gl: Any, quad: GLUQuadric, inner: float, outer: float, slices: int, loops: int) -> None:
    partial_disk(gl, quad, inner, outer, slices, loops, 0.0, 360.0)
