"""Texture coordinates per vertex (GL 2.1 section 2.11.4), as Mesa's fixed-function vertex
program makes them (``ffvertex_prog.c: build_texture_transform``): each coordinate the
vertex's own or generated (texgen), then the four taken through the texture matrix, in
float32. A plane is applied as a row of a matrix is (``matrices.transform_spans``: the DP4
of the program), so planes are transformed as positions are."""

from __future__ import annotations

import numpy as np

from ..core import enums as E
from ..core import state as S
from . import matrices as M

# The modes that read the eye-space normal (and, but for the normal map, the position).
_NORMAL_MODES = frozenset({E.GL_SPHERE_MAP, E.GL_REFLECTION_MAP, E.GL_NORMAL_MAP})


def generated_modes(texture: S.TextureState) -> list[int | None]:
    """Each of the unit's s, t, r, q's texgen mode, None where its texgen is off."""
    return [
        texture.gen_modes[k] if texture.enables[cap] else None
        for k, cap in enumerate(S.TEXGEN_CAPABILITIES)
    ]


def needs_normals(modes: list[int | None]) -> bool:
    return any(mode in _NORMAL_MODES for mode in modes)


def texture_coordinates(
    given: np.ndarray,
    modes: list[int | None],
    texture: S.TextureState,
    texture_matrix: np.ndarray | None,
    objects: np.ndarray,
    eye: np.ndarray | None,
    normals: np.ndarray | None,
) -> np.ndarray:
    """(n, 4) float32 texture coordinates. ``given`` (n, 4) are the vertices' own,
    ``modes`` each coordinate's texgen (``generated_modes``); ``objects`` (n, 4) the
    object-space positions, ``eye`` (n, 4) the eye-space ones (for EYE_LINEAR and the
    maps), ``normals`` (n, 3) the eye-space normals (for the maps). ``texture_matrix`` is
    None where it does not apply (the identity, or as Mesa's state validation decides:
    ``api.ops.validate_state``)."""
    n = len(given)
    out = np.array(np.broadcast_to(given, (n, 4)), np.float32)
    if any(mode == E.GL_OBJECT_LINEAR for mode in modes):
        planes = np.array(texture.object_planes, np.float32)
        linear = M.transform_spans([planes], [n], objects)
        _take(out, linear, modes, E.GL_OBJECT_LINEAR)
    if any(mode == E.GL_EYE_LINEAR for mode in modes):
        assert eye is not None, "EYE_LINEAR texgen needs the eye-space positions"
        planes = np.array(texture.eye_planes, np.float32)
        linear = M.transform_spans([planes], [n], eye)
        _take(out, linear, modes, E.GL_EYE_LINEAR)
    if needs_normals(modes):
        assert eye is not None and normals is not None, "texgen maps need eye and normals"
        n32 = np.asarray(normals, np.float32)
        _take(out, _padded(n32), modes, E.GL_NORMAL_MAP)
        reflected = _reflections(np.asarray(eye, np.float32), n32)
        _take(out, _padded(reflected), modes, E.GL_REFLECTION_MAP)
        _take(out, _sphere_map(reflected), modes, E.GL_SPHERE_MAP)
    if texture_matrix is not None:
        out = M.transform_spans([texture_matrix], [n], out)
    return out


def _take(out: np.ndarray, values: np.ndarray, modes: list[int | None], mode: int) -> None:
    for k, coordinate_mode in enumerate(modes):
        if coordinate_mode == mode:
            out[:, k] = values[:, k]


def _padded(xyz: np.ndarray) -> np.ndarray:
    return np.concatenate([xyz, np.ones((len(xyz), 1), np.float32)], axis=1)


def _reflections(eye: np.ndarray, normals: np.ndarray) -> np.ndarray:
    """r = u - 2 n (n . u) with u the unit vector to the eye position (float32)."""
    u = eye[:, :3] / np.sqrt((eye[:, :3] * eye[:, :3]).sum(axis=1, dtype=np.float32))[:, None]
    dot = (normals * u).sum(axis=1, dtype=np.float32)[:, None]
    return (u - np.float32(2.0) * normals * dot).astype(np.float32)


def _sphere_map(r: np.ndarray) -> np.ndarray:
    """s, t = r.xy / m + 1/2 with m = 2 sqrt(rx^2 + ry^2 + (rz + 1)^2)."""
    z1 = r[:, 2] + np.float32(1.0)
    scale = np.float32(0.5) / np.sqrt(r[:, 0] * r[:, 0] + r[:, 1] * r[:, 1] + z1 * z1)
    out = np.zeros((len(r), 4), np.float32)
    out[:, 0] = r[:, 0] * scale + np.float32(0.5)
    out[:, 1] = r[:, 1] * scale + np.float32(0.5)
    return out
