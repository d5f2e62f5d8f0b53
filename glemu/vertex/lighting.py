"""Stage 4's lighting: GL 2.1 section 2.14's equation, as Mesa's fixed-function vertex
program computes it (``ffvertex_prog.c``), in double precision, in Numba passes that
vectorize.

The same ``shade_points`` routine lights vertices (flat and Gouraud shading) and fragments
(per-pixel Phong shading, from the eye-space position and normal interpolated across the
triangle), so the two cannot drift apart.

State is packed into arrays by ``pack_lights``/``pack_materials``/``pack_model``:

* a light row: ambient, diffuse, specular (4 each), position (4, eye space), spot direction
  (3, eye space, normalized here), spot exponent, cos(cutoff) (or -1 for cutoff 180),
  constant, linear and quadratic attenuation; then what is the same at every point,
  computed here as ``shade_points`` would: for a positional light its position divided by w, for
  a directional one (w = 0) the unit direction, its attenuation (the spot factor) and, for
  a viewer at infinity, the half vector and the inverse of its length;
* a material row per face: ambient, diffuse, specular, emission (4 each), shininess;
* the model: global ambient (4), local viewer, two-sided, separate specular, and the color
  material mode as one flag per tracked term and face.
"""

from __future__ import annotations

import math
from typing import Any

import numba as nb
import numpy as np

from ..core import enums as E
from ..jit.intrinsics import bits_of, float_of, fma64
from ..jit.threads import SERIAL_BELOW, run_parts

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
    """A directional light's per-point values, with ``shade_points``' operations in its
    order (Python's float arithmetic and sqrt are the same IEEE double operations; its pow
    is libm's, within 2e-12 of the kernel's ``_power``)."""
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
    change = [0.0] * (4 * MATERIAL_WIDTH)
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
            change[start : start + width] = map(float, values[:width])
            change[2 * MATERIAL_WIDTH + start : 2 * MATERIAL_WIDTH + start + width] = [1.0] * width
    return tuple(change)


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
    """Apply a ``material_change`` to the lighting state's materials (a face none of whose
    terms is given keeps its Material object: runs of primitives compare them by identity)."""
    flags = 2 * MATERIAL_WIDTH
    for f, material in enumerate(lighting.materials):
        base = f * MATERIAL_WIDTH
        fields = {}
        for name, column in (("ambient", 0), ("diffuse", 4), ("specular", 8), ("emission", 12)):
            if change[flags + base + column] > 0:
                fields[name] = tuple(change[base + column : base + column + 4])
        if change[flags + base + M_SHININESS] > 0:
            fields["shininess"] = change[base + M_SHININESS]
        if fields:  # (the constructor: dataclasses.replace costs twice as much)
            lighting.materials[f] = type(material)(**{**vars(material), **fields})


_TWO_52 = 4503599627370496.0
_TWO_52_BITS = 0x4330000000000000
_ROUNDER = 6755399441055744.0  # 1.5 * 2^52: adding and subtracting it rounds to an integer
_ROUNDER_BITS = 0x4338000000000000
_LN2_HIGH = 0.6931471803691238  # ln 2 in two parts (fdlibm's): e * _LN2_HIGH is exact
_LN2_LOW = 1.9082149292705877e-10
_LOG2E = 1.4426950408889634


@nb.njit(cache=True, inline="always", error_model="numpy")
def _power(base: float, exponent: float) -> float:
    """base ** exponent for the spot and specular factors (exponent in (0, 128]), 0 for a
    base <= 0 as Mesa's LIT gives. exp(exponent * ln(base)) from series, without a call or
    a branch, so that it vectorizes: within 2e-12 of libm's pow (tests/test_lighting.py),
    far closer than llvmpipe's float32 exp2/log2 polynomials."""
    # base = m 2^e, m in [sqrt(1/2), sqrt(2)); subnormals scaled by 2^54 first.
    tiny = base < 2.2250738585072014e-308
    x = base * 18014398509481984.0 if tiny else base
    bits = bits_of(x)
    e = float_of(((bits >> 52) & 0x7FF) | _TWO_52_BITS) - _TWO_52 - (1077.0 if tiny else 1023.0)
    m = float_of((bits & 0xFFFFFFFFFFFFF) | 0x3FF0000000000000)
    high = m > 1.4142135623730951
    m = m * 0.5 if high else m
    e = e + 1.0 if high else e
    # ln m = 2 atanh(t) = 2 (t + t^3/3 + t^5/5 + ...), t = (m - 1) / (m + 1), |t| < 0.172
    t = (m - 1.0) / (m + 1.0)
    t2 = t * t
    series = 1.0 / 15.0
    series = fma64(series, t2, 1.0 / 13.0)
    series = fma64(series, t2, 1.0 / 11.0)
    series = fma64(series, t2, 1.0 / 9.0)
    series = fma64(series, t2, 1.0 / 7.0)
    series = fma64(series, t2, 1.0 / 5.0)
    series = fma64(series, t2, 1.0 / 3.0)
    series = fma64(series, t2, 1.0)
    z = exponent * (e * _LN2_HIGH) + exponent * (e * _LN2_LOW + 2.0 * t * series)
    # exp z = 2^k exp r, k = round(z / ln 2), |r| <= ln(2) / 2: Taylor to r^10 / 10!
    k = (z * _LOG2E + _ROUNDER) - _ROUNDER
    r = (z - k * _LN2_HIGH) - k * _LN2_LOW
    taylor = 1.0 / 3628800.0  # 1 / 10!
    taylor = fma64(taylor, r, 1.0 / 362880.0)
    taylor = fma64(taylor, r, 1.0 / 40320.0)
    taylor = fma64(taylor, r, 1.0 / 5040.0)
    taylor = fma64(taylor, r, 1.0 / 720.0)
    taylor = fma64(taylor, r, 1.0 / 120.0)
    taylor = fma64(taylor, r, 1.0 / 24.0)
    taylor = fma64(taylor, r, 1.0 / 6.0)
    taylor = fma64(taylor, r, 0.5)
    taylor = fma64(taylor, r, 1.0)
    taylor = fma64(taylor, r, 1.0)
    clamped = min(max(k, -1021.0), 1023.0)  # no subnormal product below (slow)
    scale = float_of((bits_of(clamped + _ROUNDER) - _ROUNDER_BITS + 1023) << 52)
    result = taylor * scale
    result = 0.0 if k < -1021.0 else (math.inf if k > 1023.0 else result)
    result = 0.0 if base <= 0.0 else result
    return base if base != base else result  # NaN stays NaN


# Rows of the scratch array lighting works in: one column per point (structure of arrays,
# so that the loops over points vectorize). ``load_point`` fills the eye-space position,
# normal and the point's color, ``load_terms`` the material's terms for each point's face
# (the normal reversed for the back face), the color where GL_COLOR_MATERIAL tracks it;
# then ``shade_points`` keeps its values per light in the rest.
S_POSITION, S_NORMAL, S_COLOR = 0, 3, 6
S_AMBIENT, S_DIFFUSE, S_SPECULAR, S_EMISSION, S_SHININESS = 10, 13, 17, 20, 23
S_EYE = 24  # the unit direction to a local viewer
S_ATTENUATION, S_SPOT, S_N_DOT_L, S_N_DOT_H = 27, 28, 29, 30
SCRATCH_ROWS = 31


@nb.njit(cache=True, inline="always")
def load_point(points: np.ndarray, i: int, position: tuple, normal: tuple, color: tuple) -> None:
    """Column ``i`` of ``points``: a point's eye-space position, normal and RGBA color."""
    for k in range(3):
        points[S_POSITION + k, i] = position[k]
        points[S_NORMAL + k, i] = normal[k]
    for c in range(4):
        points[S_COLOR + c, i] = color[c]


@nb.njit(cache=True, inline="always")
def load_terms(
    points: np.ndarray,
    count: int,
    materials: np.ndarray,
    rows: np.ndarray,
    faces: np.ndarray,
    model: np.ndarray,
) -> None:
    """The material terms of the first ``count`` points: point i is lit for faces[i] (0
    front, 1 back: its normal is reversed here, in place, so points are lit for the back
    once per load) with materials[rows[i], faces[i]]."""
    tracking = (  # (a tuple: the fragment kernels, which call this, allocate nothing)
        model[P_TRACK] != 0.0, model[P_TRACK + 1] != 0.0, model[P_TRACK + 2] != 0.0,
        model[P_TRACK + 3] != 0.0, model[P_TRACK + 4] != 0.0, model[P_TRACK + 5] != 0.0,
        model[P_TRACK + 6] != 0.0, model[P_TRACK + 7] != 0.0,
    )  # fmt: skip
    for i in range(count):
        face = faces[i]
        material = materials[rows[i], face]
        for term, row, channels in (
            (0, S_AMBIENT, 3), (1, S_DIFFUSE, 4), (2, S_SPECULAR, 3), (3, S_EMISSION, 3),
        ):  # fmt: skip
            tracked = tracking[4 * face + term]
            for c in range(channels):
                points[row + c, i] = points[S_COLOR + c, i] if tracked else material[4 * term + c]
        points[S_SHININESS, i] = material[M_SHININESS]
        if face == 1:
            for k in range(3):
                points[S_NORMAL + k, i] = -points[S_NORMAL + k, i]


@nb.njit(cache=True, inline="always", error_model="numpy")
def _half_vector_term(nx, ny, nz, lx, ly, lz, ex, ey, ez) -> float:
    """n.h with h the normalized sum of the directions to the light and to the eye."""
    hx, hy, hz = lx + ex, ly + ey, lz + ez
    length = math.sqrt(hx * hx + hy * hy + hz * hz)
    inv = 1.0 / length if length > 0.0 else 0.0
    return (nx * hx + ny * hy + nz * hz) * inv


@nb.njit(cache=True, error_model="numpy")
def shade_points(
    points: np.ndarray, count: int, lights: np.ndarray, model: np.ndarray, out: np.ndarray
) -> None:
    """Light the first ``count`` points loaded in ``points``: primary RGBA into out[0:4, i]
    and secondary into out[4:8, i], unclamped. Vertices (flat and Gouraud shading) and
    fragments (per-pixel Phong shading) are lit by this one routine. Light by light, in
    passes over the points; each point's operations are those of GL 2.1 section 2.14.1 in
    Mesa's order (ffvertex_prog.c), in double precision. The passes read rows as 1-D
    arrays and the light's values as locals, and choose by selects rather than branches,
    so that LLVM vectorizes them; the numpy error model lets a division by 0 give inf."""
    px, py, pz = points[S_POSITION], points[S_POSITION + 1], points[S_POSITION + 2]
    nx, ny, nz = points[S_NORMAL], points[S_NORMAL + 1], points[S_NORMAL + 2]
    ex, ey, ez = points[S_EYE], points[S_EYE + 1], points[S_EYE + 2]
    attenuation, spot_cosine = points[S_ATTENUATION], points[S_SPOT]
    n_dot_l, n_dot_h, shininess = points[S_N_DOT_L], points[S_N_DOT_H], points[S_SHININESS]
    # Loops rather than slice assignments here: an array-to-array slice assignment brings
    # numpy's shape-mismatch error and its message formatting into the compile.
    for c in range(3):
        emission, ambient = points[S_EMISSION + c], points[S_AMBIENT + c]
        global_ambient = model[P_AMBIENT + c]
        for i in range(count):
            out[c, i] = emission[i] + global_ambient * ambient[i]
            out[4 + c, i] = 0.0
    for i in range(count):
        out[3, i] = points[S_DIFFUSE + 3, i]  # diffuse alpha, never lit
        out[7, i] = 0.0
    secondary = 4 if model[P_SEPARATE_SPECULAR] else 0
    local_viewer = model[P_LOCAL_VIEWER] != 0.0
    if local_viewer:
        for i in range(count):
            length = math.sqrt(px[i] * px[i] + py[i] * py[i] + pz[i] * pz[i])
            inv = 1.0 / length if length > 0.0 else 0.0
            ex[i], ey[i], ez[i] = -px[i] * inv, -py[i] * inv, -pz[i] * inv
    else:
        for i in range(count):
            ex[i], ey[i], ez[i] = 0.0, 0.0, 1.0
    for light in lights:
        # Pass 1: the direction to the light, its attenuation, the spot's cosine, n.l and
        # n.h for every point.
        if light[L_POSITION + 3] == 0.0:  # directional: one direction and attenuation
            spot = False
            lx, ly, lz = light[L_DIRECTION], light[L_DIRECTION + 1], light[L_DIRECTION + 2]
            for i in range(count):
                attenuation[i] = light[L_DIRECTIONAL_ATTENUATION]
            for i in range(count):
                n_dot_l[i] = nx[i] * lx + ny[i] * ly + nz[i] * lz
            if local_viewer:
                for i in range(count):
                    n_dot_h[i] = _half_vector_term(
                        nx[i], ny[i], nz[i], lx, ly, lz, ex[i], ey[i], ez[i]
                    )
            else:  # the half vector is the light's, computed once (pack_light)
                hx, hy, hz = light[L_HALF], light[L_HALF + 1], light[L_HALF + 2]
                half_inverse = light[L_HALF_INVERSE]
                for i in range(count):
                    n_dot_h[i] = (nx[i] * hx + ny[i] * hy + nz[i] * hz) * half_inverse
        else:
            spot = light[L_SPOT_COS_CUTOFF] >= 0.0
            x0, y0, z0 = light[L_POINT], light[L_POINT + 1], light[L_POINT + 2]
            k0, k1, k2 = light[L_CONSTANT], light[L_LINEAR], light[L_QUADRATIC]
            attenuated = not (k0 == 1.0 and k1 == 0.0 and k2 == 0.0)
            dx, dy, dz = (
                light[L_SPOT_DIRECTION],
                light[L_SPOT_DIRECTION + 1],
                light[L_SPOT_DIRECTION + 2],
            )
            for i in range(count):
                lx, ly, lz = x0 - px[i], y0 - py[i], z0 - pz[i]
                distance = math.sqrt(lx * lx + ly * ly + lz * lz)
                inv = 1.0 / distance if distance > 0.0 else 0.0
                lx, ly, lz = lx * inv, ly * inv, lz * inv
                by_distance = 1.0 / (k0 + k1 * distance + k2 * distance * distance)
                attenuation[i] = by_distance if attenuated else 1.0
                spot_cosine[i] = -(lx * dx + ly * dy + lz * dz)
                n_dot_l[i] = nx[i] * lx + ny[i] * ly + nz[i] * lz
                n_dot_h[i] = _half_vector_term(nx[i], ny[i], nz[i], lx, ly, lz, ex[i], ey[i], ez[i])
        # Pass 2: the spot's cosine and n.h raised to their exponents, computed for every
        # point and then selected, so that the loops vectorize; skipped when no point is
        # inside the spot's cone, or none faces the light (the values are then unused).
        if spot:
            cos_cutoff, exponent = light[L_SPOT_COS_CUTOFF], light[L_SPOT_EXPONENT]
            inside = 0
            for i in range(count):
                inside += spot_cosine[i] > cos_cutoff
            raised = exponent != 0.0 and inside > 0
            for i in range(count):
                powered = _power(spot_cosine[i], exponent) if raised else 1.0
                spotted = attenuation[i] * powered
                attenuation[i] = spotted if spot_cosine[i] > cos_cutoff else 0.0
        facing = 0
        for i in range(count):
            facing += n_dot_l[i] > 0.0
        if facing > 0:
            for i in range(count):
                powered = _power(n_dot_h[i], shininess[i])
                powered = 1.0 if shininess[i] == 0.0 else powered
                n_dot_h[i] = powered if n_dot_l[i] > 0.0 else n_dot_h[i]
        # Pass 3: the sums; the specular term only where n.l > 0, into the secondary color's
        # row or, with none, the primary's. Each loop stores into one row: LLVM vectorizes
        # a loop only when few pairs of its arrays may overlap (one loop storing into both
        # rows, the second chosen at run time, did not). The channels, 3, come from out's
        # shape (4 + 4 rows), not a constant: LLVM then keeps one copy of the vectorized
        # loops, not three, each compiled.
        for c in range(out.shape[0] // 2 - 1):
            light_ambient, light_diffuse = light[L_AMBIENT + c], light[L_DIFFUSE + c]
            light_specular = light[L_SPECULAR + c]
            ambient, diffuse = points[S_AMBIENT + c], points[S_DIFFUSE + c]
            specular = points[S_SPECULAR + c]
            primary, sums = out[c], out[secondary + c]
            for i in range(count):
                diffuse_factor = n_dot_l[i] if n_dot_l[i] > 0.0 else 0.0
                lit = light_ambient * ambient[i]
                lit += diffuse_factor * light_diffuse * diffuse[i]
                primary[i] += attenuation[i] * lit
            for i in range(count):
                term = attenuation[i] * n_dot_h[i] * light_specular * specular[i]
                value = sums[i]
                sums[i] = value + term if n_dot_l[i] > 0.0 else value


# Vertices lit together: their scratch rows stay in the cache.
LIGHT_CHUNK = 256


def light_vertices(
    eye: np.ndarray,
    normals: np.ndarray,
    colors: np.ndarray,
    materials: np.ndarray,
    material_rows: np.ndarray,
    lights: np.ndarray,
    model: np.ndarray,
) -> np.ndarray:
    """Each vertex's colors, clamped to [0, 1]: front primary RGBA, then with a separate
    specular color the front secondary, then for two-sided lighting the back's the same
    way: (n, 4), (n, 8) or (n, 16). ``materials`` is (k, 2, 17); vertex v takes
    materials[material_rows[v]]; ``colors`` is (n, 4), or (1, 4) for every vertex."""
    n = eye.shape[0]
    faces = 2 if model[P_TWO_SIDE] else 1
    parts = 2 if model[P_SEPARATE_SPECULAR] else 1
    out = np.empty((n, 4 * parts * faces))
    chunks = -(-n // LIGHT_CHUNK)
    args = (eye, normals, colors, materials, material_rows, lights, model, out)
    run_parts(_light_chunks, chunks, *args, serial_below=SERIAL_BELOW // LIGHT_CHUNK)
    return out


@nb.njit(cache=True, nogil=True, error_model="numpy")
def _light_chunks(
    eye, normals, colors, materials, material_rows, lights, model, out, start, stop
) -> None:
    """``light_vertices`` for the vertices of chunks [start, stop) of LIGHT_CHUNK."""
    n = eye.shape[0]
    color_step = 1 if colors.shape[0] == n else 0
    faces = 2 if model[P_TWO_SIDE] else 1
    parts = 2 if model[P_SEPARATE_SPECULAR] else 1
    points = np.empty((SCRATCH_ROWS, LIGHT_CHUNK))
    lit = np.empty((8, LIGHT_CHUNK))
    point_faces = np.empty(LIGHT_CHUNK, np.int64)
    for chunk in range(start, stop):
        first = chunk * LIGHT_CHUNK
        count = min(n, first + LIGHT_CHUNK) - first
        for i in range(count):
            v = first + i
            row = v * color_step
            load_point(
                points,
                i,
                (eye[v, 0], eye[v, 1], eye[v, 2]),
                (normals[v, 0], normals[v, 1], normals[v, 2]),
                (colors[row, 0], colors[row, 1], colors[row, 2], colors[row, 3]),
            )
        for face in range(faces):  # the back's terms (and reversed normals) after the front's
            point_faces[:] = face
            load_terms(points, count, materials, material_rows[first:], point_faces, model)
            shade_points(points, count, lights, model, lit)
            for i in range(count):
                for c in range(4 * parts):
                    value = lit[c, i]
                    out[first + i, 4 * parts * face + c] = (
                        0.0 if not value > 0.0 else (1.0 if value > 1.0 else value)
                    )


def eye_normals(
    normals: np.ndarray, inverse: np.ndarray, normalize: bool, rescale: bool
) -> np.ndarray:
    """Normals to eye space by the transpose of ``inverse``, the modelview's inverse upper
    3x3 as Mesa keeps it (GL 2.1 section 2.11.3; vertex/stage.py: _eye_normals), rescaled
    (GL_RESCALE_NORMAL) and normalized (GL_NORMALIZE) as enabled."""
    # Infinite or NaN normals or matrices are GL's "undefined results", never a warning.
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):
        eye = normals @ inverse  # row vectors: n^T M^-1 = (M^-T n)^T
        if rescale and not normalize:
            # Mesa: 1 / length of the inverse's third row (entries 2, 6, 10 column-major).
            eye = eye / math.sqrt(float(inverse[2] @ inverse[2]))
        if normalize:
            x, y, z = eye[:, 0], eye[:, 1], eye[:, 2]
            lengths = np.sqrt(x * x + y * y + z * z)[:, None]  # the sum's order of .sum()
            np.divide(eye, lengths, out=eye, where=lengths > 0)  # eye is the product's
    return eye
