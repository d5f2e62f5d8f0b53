"""Stage 4, the vertex stage: positions to clip space (float32, in Mesa's order: the
combined modelview-projection) and lighting, per vertex or carried forward to be lit per
pixel."""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass
from itertools import accumulate

import numpy as np

from ..core import enums as E
from ..core.context import Context
from ..core.dirty import LIGHTS_STATE
from ..fragment.key import SHADE_FLAT, SHADE_INTERPOLATED, SHADE_PHONG
from ..raster import triangles as raster
from . import lighting as L
from . import matrices as M
from . import texcoords as T
from .batch import Vertices, texcoord_attribute


@dataclass(frozen=True)
class Shaded:
    """The vertex stage's output: clip positions and the values the rasterizer takes."""

    clip: np.ndarray  # (n, 4), float32 values
    # (n, 4 * colors per face [* 2 faces]), or (n, PHONG_WIDTH); then the ``trailing``
    # values: the texture coordinates of ``texture_units`` units, with ``fog`` the fog
    # coordinate
    attributes: np.ndarray
    shading: int  # fragment.key.SHADE_*
    colors: int = 1  # RGBA colors per face: 2 with a separate specular color
    two_sided: bool = False
    phong: tuple | None = None  # (lights, model, materials (k, 2, 17), each vertex's row)
    texture_units: int = 0  # how many units' texture coordinates (s, t, r, q each) follow
    fog: bool = False

    @property
    def trailing(self) -> int:
        """The values after the colors: the texture coordinates, then the fog coordinate
        (never flat, the same for both faces)."""
        return 4 * self.texture_units + self.fog

    def front_values(self) -> np.ndarray:
        """What lines and points take: the front colors, then the trailing values."""
        front = self.attributes[:, : 4 * self.colors]
        if not self.trailing:
            return front
        return np.concatenate([front, self.attributes[:, -self.trailing :]], axis=1)


def _shade_model(ctx: Context) -> int:
    model = ctx.lighting.shade_model
    if model == E.GL_FLAT:
        return SHADE_FLAT
    lit = ctx.enabled[E.GL_LIGHTING]
    if lit and (model == E.GL_PHONG_WIN or ctx.shading == "phong"):
        return SHADE_PHONG
    return SHADE_INTERPOLATED


def vertex_stage(
    ctx: Context,
    vertices: Vertices,
    per_pixel_allowed: bool,
    materials: tuple[np.ndarray, np.ndarray] | None = None,
    matrices: tuple[np.ndarray, list[tuple[int, np.ndarray]]] | None = None,
    color_varies: bool | None = None,
) -> Shaded:
    """Transform (float32, in Mesa's order: the combined modelview-projection) and light.

    ``materials`` is (table, rows): both faces' packed materials (k, 34) and each vertex's
    row in the table; by default the batch's own per-vertex materials, or the lighting
    state's for all. ``matrices`` is (projection, [(count, modelview), ...]):
    the first ``count`` vertices take the first modelview, and so on; by default all take
    the current ones. ``color_varies``: whether the primitives' vertices were given colors
    (GL_COLOR_MATERIAL then tracks them, else the material holds the color); by default,
    whether the vertices' colors are more than one constant row."""
    projection, modelviews = matrices or (ctx.projection, [(len(vertices), ctx.modelview)])
    positions = np.asarray(vertices.positions, np.float32)
    counts = [count for count, _ in modelviews]
    parts = list(accumulate(counts, initial=0))
    ranges = [
        (slice(first, last), modelview)
        for first, last, (_, modelview) in zip(parts[:-1], parts[1:], modelviews, strict=True)
    ]
    combined = [_combined(projection, modelview) for _, modelview in modelviews]
    clip = M.transform_spans(combined, counts, positions)
    shading = _shade_model(ctx)
    lit = ctx.enabled[E.GL_LIGHTING]
    fogged = ctx.enabled[E.GL_FOG]
    fog_by_depth = fogged and ctx.fog.coord_src == E.GL_FRAGMENT_DEPTH
    # The units whose coordinates follow: those that apply a texture; under GL_FEEDBACK,
    # unit 0 only, which it reports, its vertices' own coordinates when it applies none
    # (Mesa's program then writes them unchanged: no texgen, no texture matrix).
    units = [unit for unit, _ in ctx.applied_units()]
    if ctx.render_mode == E.GL_FEEDBACK:
        generated = T.generated_modes(ctx.texture_units[0]) if 0 in units else [None] * 4
        units, units_modes = [0], [generated]
    else:
        units_modes = [T.generated_modes(ctx.texture_units[unit]) for unit in units]
    gen_modes = [mode for modes in units_modes for mode in modes]
    eye_texgen = any(mode not in (None, E.GL_OBJECT_LINEAR) for mode in gen_modes)
    eye32 = None  # eye space: for lighting, fog by depth, texgen from eye space
    if lit or fog_by_depth or eye_texgen:
        eye32 = M.transform_spans([m for _, m in modelviews], counts, positions)
    fog = _fog_coordinates(vertices, eye32 if fog_by_depth else None) if fogged else None
    normals = None
    if lit or T.needs_normals(gen_modes):
        normals = _eye_normals(ctx, vertices.normal, ranges)
    texcoords = None
    if units:
        texcoords = np.concatenate(
            [
                T.texture_coordinates(
                    getattr(vertices, texcoord_attribute(unit)),
                    modes,
                    ctx.texture_units[unit],
                    ctx.texture_stacks[unit][-1] if ctx.texture_matrix_applied[unit] else None,
                    positions,
                    eye32,
                    normals,
                )  # fmt: skip
                for unit, modes in zip(units, units_modes, strict=True)
            ],
            axis=1,
        )
    if not lit:
        return _with_trailing(_unlit(ctx, vertices, clip, shading), texcoords, fog)

    lighting = ctx.lighting
    eye = eye32.astype(np.float64)  # as the lighting kernel takes them
    lights = ctx.derived.get("packed lights", LIGHTS_STATE, lambda: _packed_lights(ctx))
    separate = lighting.color_control == E.GL_SEPARATE_SPECULAR_COLOR
    # A constant color (a read-only view of one row, see batch.constant) goes to the kernels
    # as that row, not copied to every vertex: (n, 4) or (1, 4), as they take it.
    color = vertices.color
    constant_color = color.strides[0] == 0
    if color_varies is None:
        color_varies = not constant_color
    # GL_COLOR_MATERIAL takes the tracked terms from the vertices' colors where they were
    # given; otherwise Mesa lights with the material, into which the color was copied when it
    # changed (api/flush.py: a glMaterial given before glEnable(GL_COLOR_MATERIAL) stays).
    tracking = (
        (lighting.color_material_face, lighting.color_material_mode)
        if ctx.enabled[E.GL_COLOR_MATERIAL] and color_varies
        else None
    )
    model = L.pack_model(
        lighting.model_ambient, lighting.local_viewer, lighting.two_side, separate, tracking
    )
    if materials is None:
        if vertices.material is not None:
            materials = vertices.material, np.arange(len(vertices))
        else:
            materials = L.packed_materials(lighting)[None, :], np.zeros(len(vertices), np.int64)
    table, rows = materials
    # Contiguous and writable for the kernels: Numba compiles a kernel again (seconds, in
    # parallel ones) for each read-only argument, and batches keep theirs read-only.
    table = np.require(table[:, : 2 * L.MATERIAL_WIDTH], np.float64, "CW")
    table = table.reshape(-1, 2, L.MATERIAL_WIDTH)
    rows = np.require(rows, np.int64, "CW")
    colors = np.require(color[:1] if constant_color else color, np.float64, "CW")
    assert len(colors) in (1, len(positions)), "a color per vertex, or one for all"
    if shading == SHADE_PHONG and per_pixel_allowed:
        attributes = raster.phong_attributes(eye, normals, colors)
        shaded = Shaded(
            clip,
            attributes,
            shading,
            two_sided=lighting.two_side,
            phong=(lights, model, table, rows),
        )
        return _with_trailing(shaded, texcoords, fog)
    if shading == SHADE_PHONG:
        shading = SHADE_INTERPOLATED  # lines and points are lit per vertex
    lit_colors = L.light_vertices(eye, normals, colors, table, rows, lights, model)
    shaded = Shaded(
        clip, lit_colors, shading, colors=2 if separate else 1, two_sided=lighting.two_side
    )
    return _with_trailing(shaded, texcoords, fog)


def _unlit(ctx: Context, vertices: Vertices, clip: np.ndarray, shading: int) -> Shaded:
    """The vertices' colors, clamped; with GL_COLOR_SUM their secondary colors after them,
    clamped too, without alpha: the sum keeps the primary's (GL 2.1 section 3.9; lit, the
    secondary color is the separate specular, and GL_COLOR_SUM changes nothing, as Mesa
    draws it)."""
    primary = np.clip(vertices.color, 0.0, 1.0)
    if not ctx.enabled[E.GL_COLOR_SUM]:
        return Shaded(clip, primary, shading)
    secondary = np.clip(vertices.secondary_color, 0.0, 1.0)
    secondary[:, 3] = 0.0
    return Shaded(clip, np.concatenate([primary, secondary], axis=1), shading, colors=2)


def _fog_coordinates(vertices: Vertices, eye: np.ndarray | None) -> np.ndarray:
    """(n, 1): each vertex's fog coordinate, as Mesa's fixed-function vertex program makes
    it (``ffvertex_prog.c: build_fog``): for GL_FRAGMENT_DEPTH the eye-space distance to the
    plane z = 0, |z_eye| (the default GL_EYE_PLANE_ABSOLUTE_NV); for GL_FOG_COORD the
    magnitude of the vertex's glFogCoord, in float32. ``eye`` is None for GL_FOG_COORD."""
    if eye is None:
        return np.abs(np.asarray(vertices.fog_coord, np.float32)).astype(np.float64)
    return np.abs(eye[:, 2:3]).astype(np.float64)


def _with_trailing(shaded: Shaded, texcoords: np.ndarray | None, fog: np.ndarray | None) -> Shaded:
    """``shaded`` with the texture coordinates and the fog coordinate after its attributes
    (each only when there is one)."""
    parts = [part for part in (texcoords, fog) if part is not None]
    if not parts:
        return shaded
    attributes = np.concatenate([shaded.attributes, *parts], axis=1)
    return dataclasses.replace(
        shaded,
        attributes=attributes,
        texture_units=0 if texcoords is None else texcoords.shape[1] // 4,
        fog=fog is not None,
    )


# What a draw computes again from the same state, kept for the next draws (a program that
# flushes its batches often, say by a glEnable between objects, pays it at every draw):
# at most this many.
MAX_KEPT = 64
_COMBINED: dict[tuple[int, int], tuple[np.ndarray, np.ndarray, np.ndarray]] = {}


def _combined(projection: np.ndarray, modelview: np.ndarray) -> np.ndarray:
    """projection x modelview in float32 (Mesa's order); by identity, as matrix commands
    replace a stack's matrix, never change it in place (the pair is kept with the product,
    so the ids stay theirs)."""
    key = id(projection), id(modelview)
    held = _COMBINED.get(key)
    if held is None:
        if len(_COMBINED) >= MAX_KEPT:
            _COMBINED.clear()
        held = _COMBINED[key] = projection, modelview, M.multiply(projection, modelview)
    return held[2]


def _packed_lights(ctx: Context) -> np.ndarray:
    """The enabled lights, each packed for the lighting kernels (``lighting.pack_light``)."""
    rows = [
        L.pack_light(
            light.ambient,
            light.diffuse,
            light.specular,
            light.position,
            light.spot_direction,
            light.spot_exponent,
            light.spot_cutoff,
            light.attenuation,
        )
        for i, light in enumerate(ctx.lighting.lights)
        if ctx.enabled[E.GL_LIGHT0 + i]
    ]
    return np.array(rows).reshape(-1, L.LIGHT_WIDTH)


# At most this many normals per product: numpy's BLAS multiplies longer arrays on threads
# of its own, which next to the kernels' threads on a busy machine wait for cores far longer
# than the product takes.
NORMAL_ROWS = 16384


def _eye_normals(
    ctx: Context, normals: np.ndarray, ranges: list[tuple[slice, np.ndarray]]
) -> np.ndarray:
    """Each range's normals in eye space under its modelview, by the inverse Mesa keeps
    for it (its analysis: the identity for a matrix it finds singular, infinities and NaNs
    through). Consecutive ranges whose inverses have the same upper 3x3 (a translation
    apart) go together, NORMAL_ROWS at a time (BLAS gives a row the same bits in any
    product)."""
    groups: list[list] = []
    for rows, modelview in ranges:
        inverse = np.ascontiguousarray(M.analysed_inverse(modelview)[:3, :3], np.float64)
        if groups and groups[-1][2].tobytes() == inverse.tobytes():
            groups[-1][1] = rows.stop
        else:
            groups.append([rows.start, rows.stop, inverse])
    out = np.empty((len(normals), 3))
    for first, stop, inverse in groups:
        for start in range(first, stop, NORMAL_ROWS):
            rows = slice(start, min(start + NORMAL_ROWS, stop))
            out[rows] = L.eye_normals(
                normals[rows],
                inverse,
                ctx.enabled[E.GL_NORMALIZE],
                ctx.enabled[E.GL_RESCALE_NORMAL],
            )
    return out
