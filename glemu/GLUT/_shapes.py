"""GLUT's shapes with freeglut 3.4's geometry: the same vertices, normals, winding, order
and draw calls, so that images match Mesa drawing freeglut's.

Every number is computed in float32 with the operations of freeglut's C in the same order
(``fg_geometry.c``, ``fg_teapot.c``), so the vertices are equal bit for bit, not merely
close. Shapes are drawn as freeglut draws them with OpenGL 1.1: client vertex and normal
arrays, ``glDrawArrays`` for the triangle-faced solids, ``glDrawElements`` with unsigned
short indices for the decomposed faces and the strips (one call per strip), line loops or
strips for the wire forms, and the client arrays disabled afterwards.

Generators return a :class:`Mesh`; :func:`draw_solid` and :func:`draw_wire` issue its calls.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from . import _teapot_data

F = np.float32


@dataclass
class Mesh:
    """Vertex and normal arrays (float32, n x 3) and the draws that use them: each part is
    (mode, first, count) for glDrawArrays when ``indices`` is None, else (mode, indices)."""

    vertices: np.ndarray
    normals: np.ndarray
    parts: list
    texcoords: np.ndarray | None = None


def draw(mesh: Mesh) -> None:
    """Issue freeglut's GL 1.1 calls for the mesh."""
    from .. import GL

    GL.glEnableClientState(GL.GL_VERTEX_ARRAY)
    GL.glEnableClientState(GL.GL_NORMAL_ARRAY)
    GL.glVertexPointer(3, GL.GL_FLOAT, 0, mesh.vertices)
    GL.glNormalPointer(GL.GL_FLOAT, 0, mesh.normals)
    if mesh.texcoords is not None:
        GL.glEnableClientState(GL.GL_TEXTURE_COORD_ARRAY)
        GL.glTexCoordPointer(2, GL.GL_FLOAT, 0, mesh.texcoords)
    for part in mesh.parts:
        if len(part) == 3:
            GL.glDrawArrays(*part)
        else:
            mode, indices = part
            GL.glDrawElements(mode, len(indices), GL.GL_UNSIGNED_SHORT, indices)
    GL.glDisableClientState(GL.GL_VERTEX_ARRAY)
    GL.glDisableClientState(GL.GL_NORMAL_ARRAY)
    if mesh.texcoords is not None:
        GL.glDisableClientState(GL.GL_TEXTURE_COORD_ARRAY)


# GL's primitive modes, named here so that the generators need no GL import.
LINES, LINE_LOOP, LINE_STRIP, TRIANGLES, TRIANGLE_STRIP = 0x0001, 0x0002, 0x0003, 0x0004, 0x0005


def _strips(indices: np.ndarray, mode: int) -> list:
    """One draw per row of ``indices``, as freeglut's loop over parts."""
    return [(mode, row) for row in indices.astype(np.uint16)]


# -- polyhedra ---------------------------------------------------------------------------

# Triangles that freeglut cuts quads and pentagons into (fg_geometry.c's vert4Decomp and
# vert5Decomp), counter-clockwise as the faces are.
_DECOMPOSITION = {4: (0, 1, 2, 0, 2, 3), 5: (0, 1, 2, 0, 2, 4, 4, 2, 3)}


@dataclass(frozen=True)
class Polyhedron:
    vertices: tuple
    normals: tuple  # one per face
    faces: tuple  # vertex indices per face, counter-clockwise seen from outside


def polyhedron_arrays(shape: Polyhedron, scale: float = 1.0) -> tuple[np.ndarray, np.ndarray]:
    """One vertex per face corner with the face's normal, faces in order."""
    faces = np.array(shape.faces)
    vertices = np.array(shape.vertices, F)[faces].reshape(-1, 3)
    if scale != 1.0:
        vertices = F(scale) * vertices
    normals = np.repeat(np.array(shape.normals, F), faces.shape[1], axis=0)
    return vertices, normals


def polyhedron_mesh(shape: Polyhedron, wire: bool, scale: float = 1.0) -> Mesh:
    vertices, normals = polyhedron_arrays(shape, scale)
    count, edges = np.array(shape.faces).shape
    if wire:
        parts = [(LINE_LOOP, face * edges, edges) for face in range(count)]
    elif edges == 3:
        parts = [(TRIANGLES, 0, len(vertices))]
    else:
        corners = np.arange(count)[:, None] * edges + np.array(_DECOMPOSITION[edges])
        parts = [(TRIANGLES, corners.reshape(-1).astype(np.uint16))]
    return Mesh(vertices, normals, parts)


_PHI, _IPHI = 1.61803398875, 0.61803398875
_A, _B = 0.525731112119, 0.850650808354

CUBE = Polyhedron(
    vertices=(
        (0.5, 0.5, 0.5), (-0.5, 0.5, 0.5), (-0.5, -0.5, 0.5), (0.5, -0.5, 0.5),
        (0.5, -0.5, -0.5), (0.5, 0.5, -0.5), (-0.5, 0.5, -0.5), (-0.5, -0.5, -0.5),
    ),
    normals=((0, 0, 1), (1, 0, 0), (0, 1, 0), (-1, 0, 0), (0, -1, 0), (0, 0, -1)),
    faces=(
        (0, 1, 2, 3), (0, 3, 4, 5), (0, 5, 6, 1), (1, 6, 7, 2), (7, 4, 3, 2), (4, 7, 6, 5),
    ),
)  # fmt: skip

DODECAHEDRON = Polyhedron(
    vertices=(
        (0.0, _PHI, _IPHI), (-1.0, 1.0, 1.0), (-_IPHI, 0.0, _PHI), (_IPHI, 0.0, _PHI),
        (1.0, 1.0, 1.0), (0.0, _PHI, -_IPHI), (1.0, 1.0, -1.0), (_IPHI, 0.0, -_PHI),
        (-_IPHI, 0.0, -_PHI), (-1.0, 1.0, -1.0), (0.0, -_PHI, _IPHI), (1.0, -1.0, 1.0),
        (-1.0, -1.0, 1.0), (0.0, -_PHI, -_IPHI), (-1.0, -1.0, -1.0), (1.0, -1.0, -1.0),
        (_PHI, -_IPHI, 0.0), (_PHI, _IPHI, 0.0), (-_PHI, _IPHI, 0.0), (-_PHI, -_IPHI, 0.0),
    ),
    normals=(
        (0.0, _A, _B), (0.0, _A, -_B), (0.0, -_A, _B), (0.0, -_A, -_B),
        (_B, 0.0, _A), (-_B, 0.0, _A), (_B, 0.0, -_A), (-_B, 0.0, -_A),
        (_A, _B, 0.0), (_A, -_B, 0.0), (-_A, _B, 0.0), (-_A, -_B, 0.0),
    ),
    faces=(
        (0, 1, 2, 3, 4), (5, 6, 7, 8, 9), (10, 11, 3, 2, 12), (13, 14, 8, 7, 15),
        (3, 11, 16, 17, 4), (2, 1, 18, 19, 12), (7, 6, 17, 16, 15), (8, 14, 19, 18, 9),
        (17, 6, 5, 0, 4), (16, 11, 10, 13, 15), (18, 1, 0, 5, 9), (19, 14, 13, 10, 12),
    ),
)  # fmt: skip

ICOSAHEDRON = Polyhedron(
    vertices=(
        (1.0, 0.0, 0.0),
        (0.447213595500, 0.894427191000, 0.0),
        (0.447213595500, 0.276393202252, 0.850650808354),
        (0.447213595500, -0.723606797748, 0.525731112119),
        (0.447213595500, -0.723606797748, -0.525731112119),
        (0.447213595500, 0.276393202252, -0.850650808354),
        (-0.447213595500, -0.894427191000, 0.0),
        (-0.447213595500, -0.276393202252, 0.850650808354),
        (-0.447213595500, 0.723606797748, 0.525731112119),
        (-0.447213595500, 0.723606797748, -0.525731112119),
        (-0.447213595500, -0.276393202252, -0.850650808354),
        (-1.0, 0.0, 0.0),
    ),
    # freeglut's table: the cross products of each face's edges, not exactly unit length
    normals=(
        (0.760845213037948, 0.470228201835026, 0.341640786498800),
        (0.760845213036861, -0.179611190632978, 0.552786404500000),
        (0.760845213033849, -0.581234022404097, 0.0),
        (0.760845213036861, -0.179611190632978, -0.552786404500000),
        (0.760845213037948, 0.470228201835026, -0.341640786498800),
        (0.179611190628666, 0.760845213037948, 0.552786404498399),
        (0.179611190634277, -0.290617011204044, 0.894427191000000),
        (0.179611190633958, -0.940456403667806, 0.0),
        (0.179611190634278, -0.290617011204044, -0.894427191000000),
        (0.179611190628666, 0.760845213037948, -0.552786404498399),
        (-0.179611190633958, 0.940456403667806, 0.0),
        (-0.179611190634277, 0.290617011204044, 0.894427191000000),
        (-0.179611190628666, -0.760845213037948, 0.552786404498399),
        (-0.179611190628666, -0.760845213037948, -0.552786404498399),
        (-0.179611190634277, 0.290617011204044, -0.894427191000000),
        (-0.760845213036861, 0.179611190632978, -0.552786404500000),
        (-0.760845213033849, 0.581234022404097, 0.0),
        (-0.760845213036861, 0.179611190632978, 0.552786404500000),
        (-0.760845213037948, -0.470228201835026, 0.341640786498800),
        (-0.760845213037948, -0.470228201835026, -0.341640786498800),
    ),
    faces=(
        (0, 1, 2), (0, 2, 3), (0, 3, 4), (0, 4, 5), (0, 5, 1),
        (1, 8, 2), (2, 7, 3), (3, 6, 4), (4, 10, 5), (5, 9, 1),
        (1, 9, 8), (2, 8, 7), (3, 7, 6), (4, 6, 10), (5, 10, 9),
        (11, 9, 10), (11, 8, 9), (11, 7, 8), (11, 6, 7), (11, 10, 6),
    ),
)  # fmt: skip

_S3 = 0.577350269189  # sqrt(1/3)
OCTAHEDRON = Polyhedron(
    vertices=((1, 0, 0), (0, 1, 0), (0, 0, 1), (-1, 0, 0), (0, -1, 0), (0, 0, -1)),
    normals=tuple(
        (sx * _S3, sy * _S3, sz * _S3) for sx in (1, -1) for sy in (1, -1) for sz in (1, -1)
    ),
    faces=(
        (0, 1, 2), (0, 5, 1), (0, 2, 4), (0, 4, 5), (3, 2, 1), (3, 1, 5), (3, 4, 2), (3, 5, 4),
    ),
)  # fmt: skip

_R, _H = 0.707106781187, 0.353553390594
RHOMBIC_DODECAHEDRON = Polyhedron(
    vertices=(
        (0.0, 0.0, 1.0), (_R, 0.0, 0.5), (0.0, _R, 0.5), (-_R, 0.0, 0.5), (0.0, -_R, 0.5),
        (_R, _R, 0.0), (-_R, _R, 0.0), (-_R, -_R, 0.0), (_R, -_R, 0.0),
        (_R, 0.0, -0.5), (0.0, _R, -0.5), (-_R, 0.0, -0.5), (0.0, -_R, -0.5), (0.0, 0.0, -1.0),
    ),
    normals=(
        (_H, _H, 0.5), (-_H, _H, 0.5), (-_H, -_H, 0.5), (_H, -_H, 0.5),
        (0.0, 1.0, 0.0), (-1.0, 0.0, 0.0), (0.0, -1.0, 0.0), (1.0, 0.0, 0.0),
        (_H, _H, -0.5), (-_H, _H, -0.5), (-_H, -_H, -0.5), (_H, -_H, -0.5),
    ),
    faces=(
        (0, 1, 5, 2), (0, 2, 6, 3), (0, 3, 7, 4), (0, 4, 8, 1),
        (5, 10, 6, 2), (6, 11, 7, 3), (7, 12, 8, 4), (8, 9, 5, 1),
        (5, 9, 13, 10), (6, 10, 13, 11), (7, 11, 13, 12), (8, 12, 13, 9),
    ),
)  # fmt: skip

_T1, _T2, _T3 = 0.333333333333, 0.942809041582, 0.471404520791
TETRAHEDRON = Polyhedron(
    vertices=(
        (1.0, 0.0, 0.0), (-_T1, _T2, 0.0), (-_T1, -_T3, 0.816496580928),
        (-_T1, -_T3, -0.816496580928),
    ),
    # each face's normal is minus the vertex not on it
    normals=((-1.0, 0.0, 0.0), (_T1, -_T2, 0.0), (_T1, _T3, -0.816496580928),
             (_T1, _T3, 0.816496580928)),
    faces=((1, 3, 2), (0, 2, 3), (0, 3, 1), (0, 1, 2)),
)  # fmt: skip


def sierpinski_sponge(levels: int, offset: tuple, scale: float, wire: bool) -> Mesh | None:
    """4**levels tetrahedra, each drawn with its faces' normals (fghSierpinskiSponge)."""
    if levels < 0:
        return None
    base = np.array(TETRAHEDRON.vertices, F)
    corners = base[np.array(TETRAHEDRON.faces)].reshape(-1, 3)
    normals = np.repeat(np.array(TETRAHEDRON.normals, F), 3, axis=0)
    pieces: list[np.ndarray] = []

    def generate(level: int, at: tuple[float, float, float], size: np.float32) -> None:
        if level == 0:
            pieces.append(np.array(at, np.float64).astype(F) + size * corners)
            return
        size = F(size / 2.0)
        for vertex in base:  # freeglut offsets by the vertices in table order
            local = tuple(float(at[k]) + float(size * vertex[k]) for k in range(3))
            generate(level - 1, local, size)

    generate(levels, tuple(float(v) for v in offset), F(scale))
    vertices = np.concatenate(pieces)
    normals = np.tile(normals, (len(pieces), 1))
    if wire:
        parts = [(LINE_LOOP, face * 3, 3) for face in range(len(vertices) // 3)]
    else:
        parts = [(TRIANGLES, 0, len(vertices))]
    return Mesh(vertices, normals, parts)


# -- shapes of revolution ----------------------------------------------------------------


def circle_table(n: int, half: bool) -> tuple[np.ndarray, np.ndarray]:
    """sin and cos at n + 1 steps around the circle (or half of it), the last equal to the
    first (or to pi); a negative n goes the other way (fghCircleTable)."""
    size = abs(n)
    angle = F((1 if half else 2) * F(math.pi)) / F(n if n != 0 else 1)
    sin, cos = np.zeros(size + 1, F), np.zeros(size + 1, F)
    sin[0], cos[0] = 0.0, 1.0
    for i in range(1, size):
        step = float(angle * F(i))
        sin[i], cos[i] = math.sin(step), math.cos(step)
    if half:
        sin[size], cos[size] = 0.0, -1.0
    else:
        sin[size], cos[size] = sin[0], cos[0]
    return sin, cos


def sphere_mesh(radius: float, slices: int, stacks: int, wire: bool) -> Mesh | None:
    if slices <= 0 or stacks < 2:
        return None
    radius = F(radius)
    sin1, cos1 = circle_table(-slices, False)
    sin2, cos2 = circle_table(stacks, True)
    x = cos1[None, :slices] * sin2[1:stacks, None]
    y = sin1[None, :slices] * sin2[1:stacks, None]
    z = np.broadcast_to(cos2[1:stacks, None], x.shape)
    ring = np.stack([x, y, z], axis=-1).reshape(-1, 3)
    normals = np.concatenate([[[0, 0, 1]], ring, [[0, 0, -1]]]).astype(F)
    vertices = np.concatenate([[[0, 0, radius]], ring * radius, [[0, 0, -radius]]]).astype(F)
    last = len(vertices) - 1
    if wire:
        column = 1 + np.arange(slices)[:, None] + np.arange(stacks - 1)[None, :] * slices
        slice_lines = np.hstack([np.zeros((slices, 1), int), column, np.full((slices, 1), last)])
        stack_loops = 1 + np.arange(stacks - 1)[:, None] * slices + np.arange(slices)
        parts = _strips(slice_lines, LINE_STRIP) + _strips(stack_loops, LINE_LOOP)
        return Mesh(vertices, normals, parts)
    around = np.append(np.arange(slices), 0)  # each strip closes on its first slice
    strips = [np.stack([around + 1, np.zeros_like(around)], axis=1).reshape(-1)]
    for i in range(stacks - 2):
        offset = 1 + i * slices
        strips.append(np.stack([offset + around + slices, offset + around], axis=1).reshape(-1))
    offset = 1 + (stacks - 2) * slices
    strips.append(np.stack([np.full_like(around, last), offset + around], axis=1).reshape(-1))
    return Mesh(vertices, normals, _strips(np.array(strips), TRIANGLE_STRIP))


def _side_strips(first_ring: int, rings: int, slices: int) -> list[np.ndarray]:
    """Strips between consecutive rings of ``slices`` vertices, from ring ``first_ring``."""
    around = np.append(np.arange(slices), 0)
    return [
        np.stack([offset + around, offset + around + slices], axis=1).reshape(-1)
        for offset in (1 + (first_ring + i) * slices for i in range(rings))
    ]


def cone_mesh(base: float, height: float, slices: int, stacks: int, wire: bool) -> Mesh | None:
    if slices <= 0 or stacks < 1:
        return None
    base, height = F(base), F(height)
    z_step, r_step = F(height / F(stacks)), F(base / F(stacks))
    hypot = math.sqrt(float(F(height * height + base * base)))
    cos_n, sin_n = F(float(height) / hypot), F(float(base) / hypot)
    sin, cos = circle_table(-slices, False)
    sin, cos = sin[:slices], cos[:slices]
    vertices = [np.zeros((1, 3), F), np.stack([cos * base, sin * base, np.zeros_like(cos)], 1)]
    normals = [np.tile(F([0, 0, -1]), (slices + 1, 1))]
    z, r = F(0), base
    for _ in range(stacks + 1):
        vertices.append(np.stack([cos * r, sin * r, np.full_like(cos, z)], axis=1))
        normals.append(np.stack([cos * cos_n, sin * cos_n, np.full_like(cos, sin_n)], axis=1))
        z, r = F(z + z_step), F(r - r_step)
    vertices_, normals_ = np.concatenate(vertices).astype(F), np.concatenate(normals).astype(F)
    if wire:
        ends = 1 + np.arange(slices)
        lines = np.stack([ends + slices, ends + (stacks + 1) * slices], axis=1).reshape(1, -1)
        loops = 1 + (np.arange(stacks)[:, None] + 1) * slices + np.arange(slices)
        return Mesh(vertices_, normals_, _strips(lines, LINES) + _strips(loops, LINE_LOOP))
    around = np.append(np.arange(slices), 0)
    cap = np.stack([np.zeros_like(around), around + 1], axis=1).reshape(-1)
    strips = [cap, *_side_strips(1, stacks, slices)]
    return Mesh(vertices_, normals_, _strips(np.array(strips), TRIANGLE_STRIP))


def cylinder_mesh(
    radius: float, height: float, slices: int, stacks: int, wire: bool
) -> Mesh | None:
    if slices <= 0 or stacks < 1:
        return None
    radius, height = F(radius), F(height)
    z_step = F(height / F(stacks))
    sin, cos = circle_table(-slices, False)
    sin, cos = sin[:slices], cos[:slices]
    zeros = np.zeros_like(cos)
    vertices = [np.zeros((1, 3), F), np.stack([cos * radius, sin * radius, zeros], 1)]
    normals = [np.tile(F([0, 0, -1]), (slices + 1, 1))]
    z = F(0)
    for _ in range(stacks + 1):
        vertices.append(np.stack([cos * radius, sin * radius, np.full_like(cos, z)], axis=1))
        normals.append(np.stack([cos, sin, zeros], axis=1))
        z = F(z + z_step)
    z = F(z - z_step)
    vertices.append(np.stack([cos * radius, sin * radius, np.full_like(cos, z)], axis=1))
    vertices.append(F([[0, 0, height]]))
    normals.append(np.tile(F([0, 0, 1]), (slices + 1, 1)))
    vertices_, normals_ = np.concatenate(vertices).astype(F), np.concatenate(normals).astype(F)
    last = len(vertices_) - 1
    if wire:
        ends = 1 + np.arange(slices)
        lines = np.stack([ends + slices, ends + (stacks + 1) * slices], axis=1).reshape(1, -1)
        loops = 1 + (np.arange(stacks + 1)[:, None] + 1) * slices + np.arange(slices)
        return Mesh(vertices_, normals_, _strips(lines, LINES) + _strips(loops, LINE_LOOP))
    around = np.append(np.arange(slices), 0)
    top = np.stack([np.zeros_like(around), around + 1], axis=1).reshape(-1)
    offset = 1 + (stacks + 2) * slices
    bottom = np.stack([offset + around, np.full_like(around, last)], axis=1).reshape(-1)
    strips = [top, *_side_strips(1, stacks, slices), bottom]
    return Mesh(vertices_, normals_, _strips(np.array(strips), TRIANGLE_STRIP))


def torus_mesh(inner: float, outer: float, sides: int, rings: int, wire: bool) -> Mesh | None:
    if sides < 2 or rings < 2:
        return None
    inner, outer = F(inner), F(outer)
    sin_psi, cos_psi = circle_table(rings, False)
    sin_phi, cos_phi = circle_table(-sides, False)
    cp, sp = cos_psi[:rings, None], sin_psi[:rings, None]
    cf, sf = cos_phi[None, :sides], sin_phi[None, :sides]
    across = outer + cf * inner
    shape = (rings, sides)
    vertices = np.stack([cp * across, sp * across, np.broadcast_to(sf * inner, shape)], -1)
    normals = np.stack([cp * cf, sp * cf, np.broadcast_to(sf, shape)], -1)
    vertices, normals = vertices.reshape(-1, 3).astype(F), normals.reshape(-1, 3).astype(F)
    grid = np.arange(rings)[:, None] * sides + np.arange(sides)[None, :]
    if wire:
        return Mesh(vertices, normals, _strips(grid, LINE_LOOP) + _strips(grid.T, LINE_LOOP))
    strips = []
    for i in range(sides):
        step = -i if i == sides - 1 else 1
        column = np.append(grid[:, i], i)
        strips.append(np.stack([column, column + step], axis=1).reshape(-1))
    return Mesh(vertices, normals, _strips(np.array(strips), TRIANGLE_STRIP))


# -- the teapot --------------------------------------------------------------------------

SOLID_SUBDIVISIONS, WIRE_SUBDIVISIONS = 8, 10
TEAPOT_Z_OFFSET = F(1.575)  # centers the teapot on the origin


def _bernstein(n: int) -> tuple[np.ndarray, np.ndarray]:
    """The cubic Bernstein polynomials and their derivatives at n even steps (n x 4)."""
    x = np.arange(n, dtype=F) / F(n - 1.0)
    inv = F(1) - x
    ii, xx = inv * inv, x * x
    values = np.stack([inv * ii, F(3) * x * ii, F(3) * xx * inv, x * xx], axis=1)
    slopes = np.stack(
        [F(-3) * ii, F(3) * ii - F(6) * x * inv, F(6) * x * inv - F(3) * xx, F(3) * xx], axis=1
    )
    return values, slopes


def _copies(values: np.ndarray, rotate: bool) -> np.ndarray:
    """A patch's n x n x 3 grid turned into its four quadrants about y, or itself and its
    mirror across z = 0 with the rows reversed to keep the winding."""
    if rotate:
        x, y, z = values[..., 0], values[..., 1], values[..., 2]
        turns = [values, np.stack([z, y, -x], -1), np.stack([-x, y, -z], -1)]
        return np.stack([*turns, np.stack([-z, y, x], -1)])
    mirror = values[::-1].copy()
    mirror[..., 2] = -mirror[..., 2]
    return np.stack([values, mirror])


def _patch(points: np.ndarray, n: int, normal_fix: int) -> tuple[np.ndarray, np.ndarray]:
    """Vertices and unit normals of one bicubic patch on an n x n grid (evalBezierWithNorm),
    summed in float32 in freeglut's order."""
    b0, b1 = _bernstein(n)
    vertex = np.zeros((n, n, 3), F)
    tan1 = np.zeros((n, n, 3), F)
    tan2 = np.zeros((n, n, 3), F)
    for i in range(4):
        row0 = np.zeros((n, 3), F)  # along v, for every v
        row1 = np.zeros((n, 3), F)
        for j in range(4):
            row0 = row0 + b0[:, j, None] * points[i, j]
            row1 = row1 + b1[:, j, None] * points[i, j]
        vertex = vertex + b0[:, None, i, None] * row0[None]
        tan1 = tan1 + b0[:, None, i, None] * row1[None]
        tan2 = tan2 + b1[:, None, i, None] * row0[None]
    normal = np.stack(
        [
            tan1[..., 1] * tan2[..., 2] - tan1[..., 2] * tan2[..., 1],
            tan1[..., 2] * tan2[..., 0] - tan1[..., 0] * tan2[..., 2],
            tan1[..., 0] * tan2[..., 1] - tan1[..., 1] * tan2[..., 0],
        ],
        axis=-1,
    )
    length = np.sqrt(normal[..., 0] * normal[..., 0] + normal[..., 1] * normal[..., 1]
                     + normal[..., 2] * normal[..., 2])  # fmt: skip
    with np.errstate(invalid="ignore", divide="ignore"):  # the lid's tip: fixed below
        normal = normal / length[..., None]
    if normal_fix:
        normal[0] = F([0, 1 if normal_fix == 1 else -1, 0])
    return vertex, normal


def teapot_arrays(scale: float, n: int) -> tuple[np.ndarray, np.ndarray]:
    """All 32 patches' grid vertices and normals, in freeglut's order (fghTeaset)."""
    data = np.array(_teapot_data.CONTROL_POINTS, F)
    vertices, normals = [], []
    for p, patch in enumerate(_teapot_data.PATCHES):
        c = data[list(patch)]
        # freeglut turns z up into y up and centers the teapot in the control points
        points = np.stack(
            [c[:, 0] * F(scale) / F(2), (c[:, 2] - TEAPOT_Z_OFFSET) * F(scale) / F(2),
             -c[:, 1] * F(scale) / F(2)], axis=-1,
        ).reshape(4, 4, 3)  # fmt: skip
        fix = {_teapot_data.LID_TOP_PATCH: 1, _teapot_data.BOTTOM_PATCH: 2}.get(p, 0)
        vertex, normal = _patch(points, n, fix)
        rotate = p < _teapot_data.ROTATED_PATCHES
        vertices.append(_copies(vertex, rotate).reshape(-1, 3))
        normals.append(_copies(normal, rotate).reshape(-1, 3))
    return np.concatenate(vertices), np.concatenate(normals)


class TeapotCache:
    """freeglut keeps the normals it computed at the first size drawn and recomputes only
    the vertices when the size changes; so does this, for the same normals."""

    def __init__(self, n: int) -> None:
        self.n = n
        self.normals: np.ndarray | None = None
        self.vertices: np.ndarray | None = None
        self.scale: float | None = None

    def arrays(self, scale: float) -> tuple[np.ndarray, np.ndarray]:
        scale = float(F(scale))
        if self.normals is None or scale != self.scale:
            vertices, normals = teapot_arrays(scale, self.n)
            if self.normals is None:
                self.normals = normals
            self.vertices, self.scale = vertices, scale
        assert self.vertices is not None
        return self.vertices, self.normals


_SOLID_TEAPOT, _WIRE_TEAPOT = TeapotCache(SOLID_SUBDIVISIONS), TeapotCache(WIRE_SUBDIVISIONS)


def teapot_mesh(scale: float, wire: bool) -> Mesh:
    cache = _WIRE_TEAPOT if wire else _SOLID_TEAPOT
    vertices, normals = cache.arrays(scale)
    n = cache.n
    patches = len(vertices) // (n * n)
    grid = np.arange(n * n).reshape(n, n)  # [row u, column v]
    starts = np.arange(patches)[:, None, None] * n * n
    if wire:
        along_u = (starts + grid.T[None]).reshape(-1, n)
        along_v = (starts + grid[None]).reshape(-1, n)
        return Mesh(vertices, normals, _strips(np.concatenate([along_u, along_v]), LINE_STRIP))
    a = grid[:-1, :-1]
    b, c, d = a + n, a + n + 1, a + 1  # B and C one row further
    quads = np.stack([a, b, c, a, c, d], axis=-1).reshape(1, -1, 6)
    indices = (starts.reshape(-1, 1, 1) + quads).reshape(-1).astype(np.uint16)
    tex = np.arange(n, dtype=F) / F(n - 1.0)
    texcoords = np.stack(np.meshgrid(tex, tex, indexing="ij"), -1).reshape(-1, 2)
    return Mesh(vertices, normals, [(TRIANGLES, indices)], np.tile(texcoords, (patches, 1)))
