"""``OpenGL.GLE`` (and ``OpenGL.raw.GLE``): the GLE tubing and extrusion library, which
glemu does not have. Its constants are GLE's; its functions are false and raise
``NullFunctionError``, as PyOpenGL's are where libgle is not installed, so a program
that imports GLE without calling it runs."""

from __future__ import annotations

import ctypes

from .features import Unavailable

GLE_TEXTURE_ENABLE = 0x10000
GLE_TEXTURE_STYLE_MASK = 0xFF
GLE_TEXTURE_VERTEX_FLAT = 1
GLE_TEXTURE_NORMAL_FLAT = 2
GLE_TEXTURE_VERTEX_CYL = 3
GLE_TEXTURE_NORMAL_CYL = 4
GLE_TEXTURE_VERTEX_SPH = 5
GLE_TEXTURE_NORMAL_SPH = 6
GLE_TEXTURE_VERTEX_MODEL_FLAT = 7
GLE_TEXTURE_NORMAL_MODEL_FLAT = 8
GLE_TEXTURE_VERTEX_MODEL_CYL = 9
GLE_TEXTURE_NORMAL_MODEL_CYL = 10
GLE_TEXTURE_VERTEX_MODEL_SPH = 11
GLE_TEXTURE_NORMAL_MODEL_SPH = 12
TUBE_JN_RAW = 0x1
TUBE_JN_ANGLE = 0x2
TUBE_JN_CUT = 0x3
TUBE_JN_ROUND = 0x4
TUBE_JN_MASK = 0xF
TUBE_JN_CAP = 0x10
TUBE_NORM_FACET = 0x100
TUBE_NORM_EDGE = 0x200
TUBE_NORM_PATH_EDGE = 0x400
TUBE_NORM_MASK = 0xF00
TUBE_CONTOUR_CLOSED = 0x1000

gleDouble = ctypes.c_double
gleAffine = gleDouble * 3 * 2

for _name in (
    "gleExtrusion",
    "gleGetJoinStyle",
    "gleGetNumSides",
    "gleHelicoid",
    "gleLathe",
    "glePolyCone",
    "glePolyCylinder",
    "gleScrew",
    "gleSetJoinStyle",
    "gleSetNumSides",
    "gleSpiral",
    "gleSuperExtrusion",
    "gleTextureMode",
    "gleToroid",
    "gleTwistExtrusion",
    "rot_about_axis",
    "rot_axis",
    "rot_omega",
    "rot_prince",
    "urot_about_axis",
    "urot_axis",
    "urot_omega",
    "urot_prince",
    "uview_direction",
    "uviewpoint",
):
    globals()[_name] = Unavailable(_name, "the GLE library")

__all__ = [n for n in globals() if n.startswith(("gle", "GLE_", "TUBE_", "rot_", "urot_", "uview"))]
