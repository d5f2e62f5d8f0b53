"""Stage 4's lighting: GL 2.1 section 2.14's equation, as Mesa's fixed-function vertex
program computes it (``ffvertex_prog.c``), in one Numba pass over all vertices and lights.

The same ``shade`` function lights a vertex (flat and Gouraud shading) or a fragment (per-
pixel Phong shading, from the eye-space position and normal interpolated across the
triangle), so the two cannot drift apart.

State is packed into arrays by ``pack_lights``/``pack_materials``/``pack_model``:

* a light row: ambient, diffuse, specular (4 each), position (4, eye space), spot direction
  (3, eye space, normalized here), spot exponent, cos(cutoff) (or -1 for cutoff 180),
  constant, linear and quadratic attenuation; then what is the same at every point,
  computed here as ``shade`` would: for a positional light its position divided by w, for
  a directional one (w = 0) the unit direction, its attenuation (the spot factor) and, for
  a viewer at infinity, the half vector and the inverse of its length;
* a material row per face: ambient, diffuse, specular, emission (4 each), shininess;
* the model: global ambient (4), local viewer, two-sided, separate specular, and the color
  material mode as one flag per tracked term and face.
"""

from __future__ import annotations

import math
from dataclasses import replace
from typing import Any

import numba as nb
import numpy as np

from . import enums as E

# Columns of a packed light.
L_AMBIENT, L_DIFFUSE, L_SPECULAR, L_POSITION = 0, 4, 8, 12
L_SPOT_DIRECTION, L_SPOT_EXPONENT, L_SPOT_COS_CUTOFF = 16, 19, 20
L_CONSTANT, L_LINEAR, L_QUADRATIC = 21, 22, 23
L_DIRECTION, L_DIRECTIONAL_ATTENUATION, L_HALF, L_HALF_INVERSE = 24, 27, 28, 31
L_POINT = 24  # (x/w, y/w, z/w) of a positional light, in the columns of L_DIRECTION
LIGHT_WIDTH = 32

# Columns of a packed material (one face).
M_AMBIENT, M_DIFFUSE, M_SPECULAR, M_EMISSION, M_SHININESS = 0, 4, 8, 12, 16
MATERIAL_WIDTH = 17
MATERIAL_TERMS = {  # glMaterial pname -> column
    E.GL_AMBIENT: M_AMBIENT,
    E.GL_DIFFUSE: M_DIFFUSE,
    E.GL_SPECULAR: M_SPECULAR,
    E.GL_EMISSION: M_EMISSION,
}

FACES = {E.GL_FRONT: (0,), E.GL_BACK: (1,), E.GL_FRONT_AND_BACK: (0, 1)}

# Columns of the packed light model.
P_AMBIENT, P_LOCAL_VIEWER, P_TWO_SIDE, P_SEPARATE_SPECULAR = 0, 4, 5, 6
P_TRACK = 7  # 2 faces x 4 terms (ambient, diffuse, specular, emission): 1.0 where tracked
MODEL_WIDTH = 15

# Outputs per vertex: front primary, front secondary, back primary, back secondary.
OUTPUT_WIDTH = 16


def pack_model(
    ambient: tuple,
    local_viewer: bool,
    two_side: bool,
    separate_specular: bool,
    color_material: tuple[int, int] | None,
) -> np.ndarray:
    """The light model; ``color_material`` is (face, mode) when GL_COLOR_MATERIAL is on."""
    model = np.zeros(MODEL_WIDTH)
    model[P_AMBIENT : P_AMBIENT + 4] = ambient
    model[P_LOCAL_VIEWER] = float(local_viewer)
    model[P_TWO_SIDE] = float(two_side)
    model[P_SEPARATE_SPECULAR] = float(separate_specular)
    if color_material is not None:
        face, mode = color_material
        terms = {
            E.GL_AMBIENT: (0,),
            E.GL_DIFFUSE: (1,),
            E.GL_SPECULAR: (2,),
            E.GL_EMISSION: (3,),
            E.GL_AMBIENT_AND_DIFFUSE: (0, 1),
        }[mode]
        for f in FACES[face]:
            for term in terms:
                model[P_TRACK + 4 * f + term] = 1.0
    return model


def pack_light(
    ambient: tuple,
    diffuse: tuple,
    specular: tuple,
    position: tuple,
    spot_direction: tuple,
    spot_exponent: float,
    spot_cutoff: float,
    attenuation: tuple,
) -> np.ndarray:
    row = np.zeros(LIGHT_WIDTH)
    row[L_AMBIENT : L_AMBIENT + 4] = ambient
    row[L_DIFFUSE : L_DIFFUSE + 4] = diffuse
    row[L_SPECULAR : L_SPECULAR + 4] = specular
    row[L_POSITION : L_POSITION + 4] = position
    direction = np.asarray(spot_direction, np.float64)
    length = math.sqrt(float(direction @ direction))
    row[L_SPOT_DIRECTION : L_SPOT_DIRECTION + 3] = direction / length if length > 0 else 0.0
    row[L_SPOT_EXPONENT] = spot_exponent
    # Mesa: the cosine of the cutoff, clamped at 0; a cutoff of 180 turns the spot off.
    row[L_SPOT_COS_CUTOFF] = (
        -1.0 if spot_cutoff == 180.0 else max(math.cos(math.radians(spot_cutoff)), 0.0)
    )
    row[L_CONSTANT], row[L_LINEAR], row[L_QUADRATIC] = attenuation
    w = float(position[3])
    if w == 0.0:
        _directional_constants(row)
    else:
        row[L_POINT : L_POINT + 3] = [float(v) / w for v in row[L_POSITION : L_POSITION + 3]]
    return row


def _directional_constants(row: np.ndarray) -> None:
    """A directional light's per-point values, with ``shade``'s operations in its order
    (Python's float arithmetic, sqrt and pow are the same IEEE double operations)."""
    lx, ly, lz = (float(v) for v in row[L_POSITION : L_POSITION + 3])
    length = math.sqrt(lx * lx + ly * ly + lz * lz)
    inv = 1.0 / length if length > 0.0 else 0.0
    lx, ly, lz = lx * inv, ly * inv, lz * inv
    row[L_DIRECTION : L_DIRECTION + 3] = lx, ly, lz
    attenuation = 1.0
    cos_cutoff = float(row[L_SPOT_COS_CUTOFF])
    if cos_cutoff >= 0.0:
        dx, dy, dz = (float(v) for v in row[L_SPOT_DIRECTION : L_SPOT_DIRECTION + 3])
        s = -(lx * dx + ly * dy + lz * dz)
        if s > cos_cutoff:
            exponent = float(row[L_SPOT_EXPONENT])
            attenuation *= (0.0 if s <= 0.0 else s**exponent) if exponent else 1.0
        else:
            attenuation = 0.0
    row[L_DIRECTIONAL_ATTENUATION] = attenuation
    hx, hy, hz = lx + 0.0, ly + 0.0, lz + 1.0  # the eye direction (0, 0, 1) at infinity
    length = math.sqrt(hx * hx + hy * hy + hz * hz)
    row[L_HALF : L_HALF + 3] = hx, hy, hz
    row[L_HALF_INVERSE] = 1.0 / length if length > 0.0 else 0.0


def material_change(face: int, pname: int, values: tuple) -> tuple:
    """A glMaterial call as a masked change of both faces' packed materials: 2 x 17 values,
    then 2 x 17 flags saying which were given (the batch's event for a material)."""
    change = np.zeros(4 * MATERIAL_WIDTH)
    columns = (
        [MATERIAL_TERMS[E.GL_AMBIENT], MATERIAL_TERMS[E.GL_DIFFUSE]]
        if pname == E.GL_AMBIENT_AND_DIFFUSE
        else [MATERIAL_TERMS[pname]]
        if pname in MATERIAL_TERMS
        else [M_SHININESS]
    )
    for f in FACES[face]:
        for column in columns:
            start = f * MATERIAL_WIDTH + column
            width = 1 if column == M_SHININESS else 4
            change[start : start + width] = values[:width]
            change[2 * MATERIAL_WIDTH + start : 2 * MATERIAL_WIDTH + start + width] = 1.0
    return tuple(change.tolist())


def packed_materials(lighting: Any) -> np.ndarray:
    """Both faces' materials as the lighting kernel takes them, (2 * 17,)."""
    rows = []
    for material in lighting.materials:
        rows += [
            *material.ambient,
            *material.diffuse,
            *material.specular,
            *material.emission,
            material.shininess,
        ]
    return np.array(rows, np.float64)


def apply_material_change(lighting: Any, change: tuple) -> None:
    values = np.asarray(change[: 2 * MATERIAL_WIDTH]).reshape(2, MATERIAL_WIDTH)
    given = np.asarray(change[2 * MATERIAL_WIDTH :]).reshape(2, MATERIAL_WIDTH) > 0
    for f, material in enumerate(lighting.materials):
        fields = {}
        for name, column in (("ambient", 0), ("diffuse", 4), ("specular", 8), ("emission", 12)):
            if given[f, column]:
                fields[name] = tuple(values[f, column : column + 4].tolist())
        if given[f, M_SHININESS]:
            fields["shininess"] = float(values[f, M_SHININESS])
        lighting.materials[f] = replace(material, **fields)


@nb.njit(cache=True, inline="always")
def _power(base: float, exponent: float) -> float:
    """base ** exponent for the spot and specular factors (exponent in (0, 128])."""
    # pow(0, y) is 0 for every y (Mesa's LIT), including y = 0 handled by the caller.
    if base <= 0.0:
        return 0.0
    # base < 2^k, so the power is below 2^(k * exponent): below 2^-30 it is taken as 0
    # instead of calling pow (most specular factors of a shiny surface). That moves a
    # color by less than 1e-9, far less than llvmpipe's own pow (polynomial exp2 and log2)
    # errs by.
    if math.frexp(base)[1] * exponent < -30.0:
        return 0.0
    return base**exponent


@nb.njit(cache=True, inline="always")
def _material_term(
    model: np.ndarray, color: np.ndarray, material: np.ndarray, face: int, term: int, c: int
) -> float:
    """Material term ``term`` (0 ambient .. 3 emission), channel ``c``, of ``face``: the
    vertex color where GL_COLOR_MATERIAL tracks it, else the material's."""
    if model[P_TRACK + 4 * face + term]:
        return color[c]
    return material[face, 4 * term + c]


@nb.njit(cache=True, inline="always")
def shade(
    px: float,
    py: float,
    pz: float,
    nx: float,
    ny: float,
    nz: float,
    color: np.ndarray,
    material: np.ndarray,
    lights: np.ndarray,
    model: np.ndarray,
    out: np.ndarray,
    face: int,
) -> None:
    """Light one point for one face (0 front, 1 back: the normal reversed and the back
    material); writes primary RGBA into out[0:4] and secondary into out[4:8], unclamped.
    Allocates nothing: it runs once per fragment in per-pixel shading."""
    if face == 1:
        nx, ny, nz = -nx, -ny, -nz
    shininess = material[face, M_SHININESS]
    # The material's ambient, diffuse and specular RGB, or the color where tracked.
    ambient = (
        _material_term(model, color, material, face, 0, 0),
        _material_term(model, color, material, face, 0, 1),
        _material_term(model, color, material, face, 0, 2),
    )
    diffuse = (
        _material_term(model, color, material, face, 1, 0),
        _material_term(model, color, material, face, 1, 1),
        _material_term(model, color, material, face, 1, 2),
    )
    specular = (
        _material_term(model, color, material, face, 2, 0),
        _material_term(model, color, material, face, 2, 1),
        _material_term(model, color, material, face, 2, 2),
    )
    for c in range(3):
        out[c] = (
            _material_term(model, color, material, face, 3, c) + model[P_AMBIENT + c] * (ambient[c])
        )
        out[4 + c] = 0.0
    out[3] = _material_term(model, color, material, face, 1, 3)  # diffuse alpha, never lit
    out[7] = 0.0
    secondary = 4 if model[P_SEPARATE_SPECULAR] else 0

    # The direction to the eye, for a local viewer.
    local_viewer = model[P_LOCAL_VIEWER] != 0.0
    if local_viewer:
        length = math.sqrt(px * px + py * py + pz * pz)
        inv = 1.0 / length if length > 0.0 else 0.0
        ex, ey, ez = -px * inv, -py * inv, -pz * inv
    else:
        ex, ey, ez = 0.0, 0.0, 1.0

    for i in range(lights.shape[0]):
        light = lights[i]
        w = light[L_POSITION + 3]
        if w == 0.0:
            lx, ly, lz = light[L_DIRECTION], light[L_DIRECTION + 1], light[L_DIRECTION + 2]
            attenuation = light[L_DIRECTIONAL_ATTENUATION]
        else:
            attenuation = 1.0
            lx = light[L_POINT] - px
            ly = light[L_POINT + 1] - py
            lz = light[L_POINT + 2] - pz
            distance = math.sqrt(lx * lx + ly * ly + lz * lz)
            inv = 1.0 / distance if distance > 0.0 else 0.0
            lx, ly, lz = lx * inv, ly * inv, lz * inv
            k0, k1, k2 = light[L_CONSTANT], light[L_LINEAR], light[L_QUADRATIC]
            if not (k0 == 1.0 and k1 == 0.0 and k2 == 0.0):
                attenuation = 1.0 / (k0 + k1 * distance + k2 * distance * distance)
            cos_cutoff = light[L_SPOT_COS_CUTOFF]
            if cos_cutoff >= 0.0:  # a spot light
                s = -(
                    lx * light[L_SPOT_DIRECTION]
                    + ly * light[L_SPOT_DIRECTION + 1]
                    + lz * light[L_SPOT_DIRECTION + 2]
                )
                if s > cos_cutoff:
                    exponent = light[L_SPOT_EXPONENT]
                    attenuation *= _power(s, exponent) if exponent else 1.0
                else:
                    attenuation = 0.0
        n_dot_l = nx * lx + ny * ly + nz * lz
        diffuse_factor = n_dot_l if n_dot_l > 0.0 else 0.0
        for c in range(3):
            lit = light[L_AMBIENT + c] * ambient[c]
            lit += diffuse_factor * light[L_DIFFUSE + c] * diffuse[c]
            out[c] += attenuation * lit
        if n_dot_l > 0.0:
            if w == 0.0 and not local_viewer:
                hx, hy, hz = light[L_HALF], light[L_HALF + 1], light[L_HALF + 2]
                inv = light[L_HALF_INVERSE]
            else:
                hx, hy, hz = lx + ex, ly + ey, lz + ez
                length = math.sqrt(hx * hx + hy * hy + hz * hz)
                inv = 1.0 / length if length > 0.0 else 0.0
            n_dot_h = (nx * hx + ny * hy + nz * hz) * inv
            specular_factor = 1.0 if shininess == 0.0 else _power(n_dot_h, shininess)
            for c in range(3):
                out[secondary + c] += (
                    attenuation * specular_factor * light[L_SPECULAR + c] * specular[c]
                )


@nb.njit(cache=True, parallel=True)
def light_vertices(
    eye: np.ndarray,
    normals: np.ndarray,
    colors: np.ndarray,
    materials: np.ndarray,
    material_rows: np.ndarray,
    lights: np.ndarray,
    model: np.ndarray,
) -> np.ndarray:
    """(n, 16): front primary, front secondary, back primary, back secondary, each clamped
    to [0, 1]. ``materials`` is (k, 2, 17); vertex v takes materials[material_rows[v]]."""
    n = eye.shape[0]
    out = np.zeros((n, OUTPUT_WIDTH))
    faces = 2 if model[P_TWO_SIDE] else 1
    chunk = 1024  # vertices per task: the scratch row is allocated once per chunk
    for first in nb.prange((n + chunk - 1) // chunk):
        result = np.empty(8)
        for v in range(first * chunk, min(n, (first + 1) * chunk)):
            material = materials[material_rows[v]]
            for face in range(faces):
                shade(
                    eye[v, 0],
                    eye[v, 1],
                    eye[v, 2],
                    normals[v, 0],
                    normals[v, 1],
                    normals[v, 2],
                    colors[v],
                    material,
                    lights,
                    model,
                    result,
                    face,
                )
                for c in range(8):
                    value = result[c]
                    out[v, 8 * face + c] = (
                        0.0 if not value > 0.0 else (1.0 if value > 1.0 else value)
                    )
    return out


def eye_normals(normals: np.ndarray, modelview: np.ndarray, normalize: bool, rescale: bool):
    """Normals to eye space by the inverse transpose of the modelview's upper 3x3 (GL 2.1
    section 2.11.3), rescaled (GL_RESCALE_NORMAL) and normalized (GL_NORMALIZE) as enabled."""
    # Infinite or NaN normals or matrices are GL's "undefined results", never a warning.
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):
        upper = modelview[:3, :3]
        if not np.isfinite(upper).all():
            # No inverse (LAPACK's SVD fails or never ends on infinities): Mesa then keeps
            # the identity, as for clip planes (api/clipping.py).
            inverse = np.eye(3)
        elif np.linalg.det(upper):
            inverse = np.linalg.inv(upper)
        else:
            inverse = np.linalg.pinv(upper)
        eye = normals @ inverse  # row vectors: n^T M^-1 = (M^-T n)^T
        if rescale and not normalize:
            # Mesa: 1 / length of the inverse's third row (entries 2, 6, 10 column-major).
            eye = eye / math.sqrt(float(inverse[2] @ inverse[2]))
        if normalize:
            lengths = np.sqrt((eye * eye).sum(axis=1))
            eye = np.where(lengths[:, None] > 0, eye / lengths[:, None], eye)
    return eye
