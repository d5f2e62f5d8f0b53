"""Texture objects (GL 2.1 section 3.8.12): their parameters, their images per level, and
whether they are complete (section 3.8.10), which decides whether a unit textures at all."""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

from . import enums as E
from .state import MAX_TEXTURE_LEVELS

# The minification filters that read more than the base level.
MIPMAP_FILTERS = frozenset(
    {
        E.GL_NEAREST_MIPMAP_NEAREST,
        E.GL_LINEAR_MIPMAP_NEAREST,
        E.GL_NEAREST_MIPMAP_LINEAR,
        E.GL_LINEAR_MIPMAP_LINEAR,
    }
)


_NOT_PARAMETERS = frozenset({"name", "target", "levels", "faces", "version", "packed"})


@dataclass
class TextureObject:
    """A texture object (GL 2.1 table 6.20, 6.21). ``target`` is 0 until the name is first
    bound; ``levels`` holds each level's image (``pixels.StoredImage``) or None.
    ``version`` counts the changes of its images and parameters (a parameter set to the
    value it has is none): what the fragment stage derives from the object is kept by it,
    and Mesa's state validation sees them (``api.ops.validate_state``)."""

    name: int
    target: int = 0
    levels: list = field(default_factory=lambda: [None] * MAX_TEXTURE_LEVELS)
    # A cube map's six faces' levels (``levels`` the first's); empty for other targets.
    faces: list = field(default_factory=list)
    min_filter: int = E.GL_NEAREST_MIPMAP_LINEAR
    mag_filter: int = E.GL_LINEAR
    wrap_s: int = E.GL_REPEAT
    wrap_t: int = E.GL_REPEAT
    wrap_r: int = E.GL_REPEAT
    border_color: tuple = (0.0, 0.0, 0.0, 0.0)
    min_lod: float = -1000.0
    max_lod: float = 1000.0
    base_level: int = 0
    max_level: int = 1000
    priority: float = 1.0
    lod_bias: float = 0.0
    generate_mipmap: bool = False
    # GL 1.4's depth textures (their comparison is not built yet: stored, queried)
    depth_mode: int = E.GL_LUMINANCE
    compare_mode: int = E.GL_NONE
    compare_func: int = E.GL_LEQUAL
    version: int = 0
    # What the fragment stage made of the images, with the version it was made at.
    packed: Any = field(default=None, repr=False, compare=False)

    def __post_init__(self) -> None:
        if self.target in (E.GL_TEXTURE_CUBE_MAP, E.GL_PROXY_TEXTURE_CUBE_MAP):
            self.take_target(self.target)

    def take_target(self, target: int) -> None:
        """The object's target, given when it is first bound (a cube map gets its faces)."""
        self.target = target
        if target in (E.GL_TEXTURE_CUBE_MAP, E.GL_PROXY_TEXTURE_CUBE_MAP) and not self.faces:
            self.faces = [self.levels] + [[None] * MAX_TEXTURE_LEVELS for _ in range(5)]

    def face(self, k: int) -> CubeFace:
        """Face k of a cube map as the image commands take it (``CubeFace``)."""
        return CubeFace(self, k)

    def changed(self) -> None:
        self.version += 1

    def parameters(self) -> dict:
        """The parameters (everything but the name, target, images and version), which
        GL_TEXTURE_BIT saves and restores."""
        return {key: value for key, value in vars(self).items() if key not in _NOT_PARAMETERS}

    def restore(self, parameters: dict) -> None:
        if parameters != self.parameters():
            vars(self).update(parameters)
            self.changed()

    def level_count(self) -> int:
        """The levels a complete texture samples, from the base level on: the base
        level's and each half of it down to 1 x 1, up to GL_TEXTURE_MAX_LEVEL; one without
        mipmapping."""
        base = self.levels[self.base_level] if self.base_level < MAX_TEXTURE_LEVELS else None
        if base is None:
            return 0
        if self.min_filter not in MIPMAP_FILTERS:
            return 1
        last = self.base_level + max(base.width, base.height, base.depth).bit_length() - 1
        return min(last, self.max_level, MAX_TEXTURE_LEVELS - 1) - self.base_level + 1

    def complete(self) -> bool:
        """Whether the object is complete for its filters (section 3.8.10): a base level
        of positive size, and with a mipmap filter every level to the last with half the
        size of the one before (each side at least 1; a 3D image's depth too) and the base
        level's format; a cube map's faces each so, and cube complete: square, of one size
        and internal format."""
        if self.base_level > self.max_level:
            return False
        count = self.level_count()
        if count == 0:
            return False
        base = self.levels[self.base_level]
        if base.width == 0 or base.height == 0 or base.depth == 0:
            return False
        for levels in self.faces or [self.levels]:  # a cube map: each face, square, alike
            face = levels[self.base_level]
            if self.faces and (
                face is None
                or face.width != base.height
                or (face.width, face.height, face.internal)
                != (base.width, base.height, base.internal)
            ):
                return False
            for k in range(1, count):
                level: Any = levels[self.base_level + k]
                if (
                    level is None
                    or level.width != max(base.width >> k, 1)
                    or level.height != max(base.height >> k, 1)
                    or level.depth != max(base.depth >> k, 1)
                    or level.internal != base.internal
                ):
                    return False
        return True


class CubeFace:
    """One face of a cube map as glTexImage2D & co. change it: its own levels, the cube
    map's parameters and version (every other attribute is the cube map's)."""

    def __init__(self, cube: TextureObject, k: int) -> None:
        self.cube, self.levels = cube, cube.faces[k]

    def __getattr__(self, name: str) -> Any:
        return getattr(self.cube, name)
