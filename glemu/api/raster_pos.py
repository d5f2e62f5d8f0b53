"""The raster position: glRasterPos* and glWindowPos* (GL 2.1 section 2.13), as Mesa 22.3
computes it on the CPU (``rastpos.c``), in float32.

glRasterPos transforms its point by the modelview and projection, drops it (only the
valid flag changes) outside the view volume (bounds inclusive) or a user clip plane (in
clip space), then maps it to window coordinates (y up, no rounding) and takes the
current color, or with lighting on the color Mesa's ``shade_rastpos`` computes: its own
lighting code, not the vertex stage's, which uses only the front material, skips a light
whose attenuation is below 1e-3 or outside its spot cone (its ambient too), ignores
GL_NORMALIZE and GL_RESCALE_NORMAL, clamps, and, whenever Mesa works in eye coordinates
(``need_eye_coordinates``), lights the object-space point against eye-space lights. The
texture coordinates are the current ones (texgen applied where enabled) times the texture
matrix. glWindowPos sets the position directly (z mapped into the depth range), always
valid, with the current colors clamped and the current texture coordinates as they are.
"""

from __future__ import annotations

from typing import Any

import numpy as np

from ..core import enums as E
from ..core import state as S
from ..core.context import Context
from ..core.dirty import Dirty
from ..primitive.clip import clip_space_planes
from ..vertex import matrices as M
from ..vertex.batch import texcoord_attribute
from .command import gl_command
from .convert import SUFFIX_C_TYPES
from .flush import flush_current

F32 = np.float32
_ZERO, _ONE = F32(0.0), F32(1.0)


def _point(m: np.ndarray, p: tuple) -> tuple:
    """Mesa's TRANSFORM_POINT: m x p in float32, summed left to right."""
    out = M.transform_points(m, np.array([p], np.float32))[0]
    return tuple(F32(v) for v in out)


def _normal_times(n: tuple, m: np.ndarray) -> tuple:
    """Mesa's TRANSFORM_NORMAL(n, m): the row vector n times m's upper 3 x 3."""
    m = np.asarray(m, np.float32)
    return tuple((n[0] * m[0, c] + n[1] * m[1, c]) + n[2] * m[2, c] for c in range(3))


def _dot3(a: tuple, b: tuple) -> np.float32:
    return (a[0] * b[0] + a[1] * b[1]) + a[2] * b[2]


def _normalized(v: tuple) -> tuple:
    """Mesa's NORMALIZE_3FV: unchanged when its length is 0."""
    length = _dot3(v, v)
    if not length:
        return v
    scale = _ONE / np.sqrt(length)
    return tuple(c * scale for c in v)


def _f32(values: tuple) -> tuple:
    return tuple(F32(v) for v in values)


def _clamped(values: tuple) -> tuple:
    return tuple(float(min(max(F32(v), _ZERO), _ONE)) for v in values)


def need_eye_coordinates(ctx: Context) -> bool:
    """Mesa's ``_NeedEyeCoords``: whether its fixed-function state works in eye space (a
    positional or spot light, local viewer, separate specular, a modelview that is not
    length preserving, with lighting on; eye-space texgen on a unit with a texture
    enabled; point attenuation)."""
    on = ctx.enabled
    lighting = ctx.lighting
    if on[E.GL_LIGHTING]:
        if lighting.local_viewer or lighting.color_control == E.GL_SEPARATE_SPECULAR_COLOR:
            return True
        for i, light in enumerate(lighting.lights):
            if on[E.GL_LIGHT0 + i] and (light.position[3] != 0.0 or light.spot_cutoff != 180.0):
                return True
        if not M.length_preserving(ctx.modelview):
            return True
    for unit in ctx.texture_units:
        enables = unit.enables
        if any(enables[target] for target in S.TEXTURE_TARGETS):
            for i, coordinate in enumerate(S.TEXGEN_CAPABILITIES):
                if enables[coordinate] and unit.gen_modes[i] != E.GL_OBJECT_LINEAR:
                    return True
    return ctx.point.attenuated


class _LightTerms:
    """What Mesa's light.c derives from one enabled light for ``shade_rastpos``: its
    position (eye or object space, divided by w), direction to an infinite light and half
    vector, spot direction and attenuation, and its products with the front material."""

    def __init__(self, ctx: Context, light: Any, eye_space: bool, eye_z: tuple) -> None:
        material = ctx.lighting.materials[0]
        self.ambient = tuple(
            F32(a) * F32(m) for a, m in zip(light.ambient[:3], material.ambient[:3], strict=True)
        )
        self.diffuse = tuple(
            F32(a) * F32(m) for a, m in zip(light.diffuse[:3], material.diffuse[:3], strict=True)
        )
        self.specular = tuple(
            F32(a) * F32(m) for a, m in zip(light.specular[:3], material.specular[:3], strict=True)
        )
        self.attenuation = _f32(light.attenuation)
        self.positional = light.position[3] != 0.0
        self.spot = light.spot_cutoff != 180.0
        self.spot_exponent = F32(light.spot_exponent)
        cos_cutoff = F32(np.cos(F32(light.spot_cutoff) * np.pi / 180.0))
        self.cos_cutoff = max(cos_cutoff, _ZERO)
        position = _f32(light.position)
        if not eye_space:
            position = _point(M.analysed_inverse(ctx.modelview), position)
        if self.positional:
            w_inverse = _ONE / position[3]
            self.position = tuple(c * w_inverse for c in position[:3])
        else:
            self.direction = _normalized(position[:3])
            self.half = _normalized(
                tuple(d + z for d, z in zip(self.direction, eye_z, strict=True))
            )
            self.spot_attenuation = _ONE
        if self.spot:
            spot = _normalized(_f32(light.spot_direction))
            if not eye_space:
                spot = _normal_times(spot, ctx.modelview)
            self.spot_direction = _normalized(spot)
            if not self.positional:
                along = -_dot3(self.direction, self.spot_direction)
                self.spot_attenuation = (
                    F32(np.power(along, self.spot_exponent)) if along > self.cos_cutoff else _ZERO
                )


def _shade(ctx: Context, vertex: tuple, normal: tuple, eye_space: bool) -> tuple:
    """Mesa's ``shade_rastpos``: the (primary, secondary) raster colors lit at ``vertex``
    (the object-space point, whatever the space) with ``normal``, clamped."""
    lighting, on = ctx.lighting, ctx.enabled
    material = lighting.materials[0]
    eye_z = (_ZERO, _ZERO, _ONE)
    if not eye_space:
        eye_z = _normal_times(eye_z, ctx.modelview)
    model_ambient = _f32(lighting.model_ambient)
    diffuse = [
        F32(e) + F32(a) * m
        for e, a, m in zip(material.emission[:3], material.ambient[:3], model_ambient, strict=False)
    ]
    diffuse_alpha = min(max(F32(material.diffuse[3]), _ZERO), _ONE)
    specular = [_ZERO, _ZERO, _ZERO]
    shininess = F32(material.shininess)
    separate = lighting.color_control == E.GL_SEPARATE_SPECULAR_COLOR
    for i, light in enumerate(lighting.lights):
        if not on[E.GL_LIGHT0 + i]:
            continue
        terms = _LightTerms(ctx, light, eye_space, eye_z)
        if not terms.positional:
            to_light = terms.direction
            attenuation = terms.spot_attenuation
        else:
            to_light = tuple(p - v for p, v in zip(terms.position, vertex, strict=False))
            distance = np.sqrt(_dot3(to_light, to_light))
            if distance > F32(1e-6):
                inverse = _ONE / distance
                to_light = tuple(c * inverse for c in to_light)
            kc, kl, kq = terms.attenuation
            attenuation = _ONE / (kc + distance * (kl + distance * kq))
            if terms.spot:
                along = -_dot3(to_light, terms.spot_direction)
                if along < terms.cos_cutoff:
                    continue
                attenuation *= F32(np.power(along, terms.spot_exponent))
        if attenuation < F32(1e-3):
            continue
        n_dot_l = _dot3(normal, to_light)
        if n_dot_l < _ZERO:
            diffuse = [d + attenuation * a for d, a in zip(diffuse, terms.ambient, strict=True)]
            continue
        contribution = [a + n_dot_l * d for a, d in zip(terms.ambient, terms.diffuse, strict=True)]
        highlight = [_ZERO, _ZERO, _ZERO]
        if lighting.local_viewer:
            view = _normalized(vertex[:3])
            half = _normalized(tuple(l - v for l, v in zip(to_light, view, strict=True)))  # noqa: E741
        elif terms.positional:
            half = _normalized(tuple(l + z for l, z in zip(to_light, eye_z, strict=True)))  # noqa: E741
        else:
            half = terms.half
        n_dot_h = _dot3(normal, half)
        if n_dot_h > _ZERO:
            coefficient = F32(np.power(n_dot_h, shininess))
            if coefficient > F32(1e-10):
                target = highlight if separate else contribution
                for c in range(3):
                    target[c] = target[c] + coefficient * terms.specular[c]
        diffuse = [d + attenuation * c for d, c in zip(diffuse, contribution, strict=True)]
        specular = [s + attenuation * h for s, h in zip(specular, highlight, strict=True)]
    return _clamped((*diffuse, diffuse_alpha)), _clamped((*specular, _ONE))


def _texgen(unit: S.TextureState, obj: tuple, eye: tuple, normal: tuple, texcoord: list) -> None:
    """Mesa's ``compute_texgen`` for the raster position: the unit's enabled coordinates of
    ``texcoord`` generated (the sphere map from ``normal`` as the raster position has it)."""
    u = _normalized(eye[:3])
    two_nu = F32(2.0) * _dot3(normal, u)
    r = tuple(uc - nc * two_nu for uc, nc in zip(u, normal, strict=True))
    m = (r[0] * r[0] + r[1] * r[1]) + (r[2] + _ONE) * (r[2] + _ONE)
    m_inverse = F32(0.5) * (_ONE / np.sqrt(m)) if m > _ZERO else _ZERO
    for i, gen in enumerate(S.TEXGEN_CAPABILITIES):
        if not unit.enables[gen]:
            continue
        mode = unit.gen_modes[i]
        if mode == E.GL_OBJECT_LINEAR:
            plane = _f32(unit.object_planes[i])
            texcoord[i] = ((obj[0] * plane[0] + obj[1] * plane[1]) + obj[2] * plane[2]) + obj[
                3
            ] * plane[3]
        elif mode == E.GL_EYE_LINEAR:
            plane = _f32(unit.eye_planes[i])
            texcoord[i] = ((eye[0] * plane[0] + eye[1] * plane[1]) + eye[2] * plane[2]) + eye[
                3
            ] * plane[3]
        elif mode == E.GL_SPHERE_MAP:
            texcoord[i] = r[i] * m_inverse + F32(0.5)
        elif mode == E.GL_REFLECTION_MAP:
            texcoord[i] = r[i]
        elif mode == E.GL_NORMAL_MAP:
            texcoord[i] = normal[i]


def _outside(clip: tuple, ctx: Context) -> bool:
    """Whether Mesa drops the point: outside the view volume (its bounds inside) or behind
    an enabled user clip plane, tested in clip space."""
    x, y, z, w = clip
    if z < -w or z > w or x > w or x < -w or y > w or y < -w:
        return True
    for plane in clip_space_planes(ctx, ctx.projection).astype(np.float32):
        if ((x * plane[0] + y * plane[1]) + z * plane[2]) + w * plane[3] < _ZERO:
            return True
    return False


def _raster_pos(ctx: Context, x: float, y: float, z: float, w: float) -> None:
    flush_current(ctx)
    raster = ctx.raster
    obj = _f32((x, y, z, w))
    eye = _point(ctx.modelview, obj)
    clip = _point(ctx.projection, eye)
    if _outside(clip, ctx):
        raster.valid = False
        return
    with np.errstate(all="ignore"):
        d = _ONE if clip[3] == _ZERO else _ONE / clip[3]
        vp = ctx.viewport
        half_w, half_h = F32(0.5) * F32(vp.width), F32(0.5) * F32(vp.height)
        scale = (half_w, half_h, F32(0.5 * (vp.far - vp.near)))
        translate = (half_w + F32(vp.x), half_h + F32(vp.y), F32(0.5 * (vp.near + vp.far)))
        window = tuple(float(clip[k] * d * scale[k] + translate[k]) for k in range(3))
        raster.position = (*window, float(clip[3]))
        current = ctx.current
        if ctx.fog.coord_src == E.GL_FOG_COORD:
            raster.distance = float(current.fog_coord[0])
        else:
            raster.distance = float(np.sqrt((eye[0] * eye[0] + eye[1] * eye[1]) + eye[2] * eye[2]))
        eye_space = need_eye_coordinates(ctx)
        normal = _f32(current.normal)
        if eye_space:
            normal = _normal_times(normal, M.analysed_inverse(ctx.modelview))
        if ctx.enabled[E.GL_LIGHTING]:
            raster.color, raster.secondary_color = _shade(ctx, obj, normal, eye_space)
        else:
            raster.color = tuple(current.color)
            raster.secondary_color = tuple(current.secondary_color)
        # Every unit's: generated where its texgen is on, through its texture matrix
        # (whether or not it applies a texture: Mesa's rastpos.c).
        texcoords = []
        for k, unit in enumerate(ctx.texture_units):
            texcoord = list(_f32(getattr(current, texcoord_attribute(k))))
            if any(unit.enables[gen] for gen in S.TEXGEN_CAPABILITIES):
                _texgen(unit, obj, eye, normal, texcoord)
            matrix = ctx.texture_stacks[k][-1]
            texcoords.append(tuple(float(c) for c in _point(matrix, tuple(texcoord))))
        raster.texcoords = tuple(texcoords)
    raster.valid = True
    _select(ctx)


def _select(ctx: Context) -> None:
    """A valid raster position is a hit at its depth while selecting (Mesa's rastpos.c)."""
    if ctx.render_mode == E.GL_SELECT:
        ctx.selection.update_hit(np.float32([ctx.raster.position[2]]))


def _window_pos(ctx: Context, x: float, y: float, z: float, w: float = 1.0) -> None:
    """Mesa's ``window_pos3f`` (the MESA 4-component forms then set w)."""
    flush_current(ctx)
    raster, current, vp = ctx.raster, ctx.current, ctx.viewport
    depth = F32(min(max(F32(z), _ZERO), _ONE)) * F32(vp.far - vp.near) + F32(vp.near)
    raster.position = (float(F32(x)), float(F32(y)), float(depth), float(F32(w)))
    raster.valid = True
    coordinate = ctx.fog.coord_src == E.GL_FOG_COORD
    raster.distance = float(current.fog_coord[0]) if coordinate else 0.0
    raster.color = _clamped(current.color)
    raster.secondary_color = _clamped(current.secondary_color)
    raster.texcoords = tuple(
        tuple(getattr(current, texcoord_attribute(k))) for k in range(S.MAX_TEXTURE_UNITS)
    )
    _select(ctx)


def _padded(defaults: tuple):
    """The arguments of a form with fewer components, padded as Mesa pads them (z 0, w 1),
    each converted to float as C converts it."""

    def convert(*args: Any) -> tuple:
        if len(args) == 1:  # a vector form's array
            args = tuple(args[0].tolist())
        values = tuple(float(F32(a)) for a in args)
        return values + defaults[len(values) :]

    return convert


def _define(stem: str, impl: Any, defaults: tuple, sizes: tuple[int, ...]) -> dict[str, Any]:
    forms = {}
    for size in sizes:
        for suffix in ("s", "i", "f", "d"):
            c_type = SUFFIX_C_TYPES[suffix]
            for name, params in (
                (f"{stem}{size}{suffix}", " ".join([c_type] * size)),
                (f"{stem}{size}{suffix}v", f"{c_type}[{size}]"),
            ):
                forms[name] = gl_command(
                    name, params, convert=_padded(defaults), dirties=Dirty.NONE, validates=True
                )(impl)
    return forms


VARIANTS = {
    **_define("glRasterPos", _raster_pos, (0.0, 0.0, 0.0, 1.0), (2, 3, 4)),
    **_define("glWindowPos", _window_pos, (0.0, 0.0, 0.0, 1.0), (2, 3)),
}
