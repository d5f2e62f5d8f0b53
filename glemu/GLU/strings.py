"""gluErrorString's and gluGetString's strings, as SGI libGLU 9.0 returns them."""

from __future__ import annotations

from ..core import enums as E
from ..core.errors import GLError
from .constants import (
    GLU_EXTENSIONS,
    GLU_INCOMPATIBLE_GL_VERSION,
    GLU_INVALID_ENUM,
    GLU_INVALID_OPERATION,
    GLU_INVALID_VALUE,
    GLU_NURBS_ERROR1,
    GLU_OUT_OF_MEMORY,
    GLU_TESS_ERROR1,
    GLU_VERSION,
)

# Codes of the imaging subset and of GL 3.0 (EXT_framebuffer_object) that libGLU names too.
_GL_TABLE_TOO_LARGE = 0x8031

_NURBS_ERRORS = (
    "spline order un-supported",
    "too few knots",
    "valid knot range is empty",
    "decreasing knot sequence knot",
    "knot multiplicity greater than order of spline",
    "gluEndCurve() must follow gluBeginCurve()",
    "gluBeginCurve() must precede gluEndCurve()",
    "missing or extra geometric data",
    "can't draw piecewise linear trimming curves",
    "missing or extra domain data",
    "missing or extra domain data",
    "gluEndTrim() must precede gluEndSurface()",
    "gluBeginSurface() must precede gluEndSurface()",
    "curve of improper type passed as trim curve",
    "gluBeginSurface() must precede gluBeginTrim()",
    "gluEndTrim() must follow gluBeginTrim()",
    "gluBeginTrim() must precede gluEndTrim()",
    "invalid or missing trim curve",
    "gluBeginTrim() must precede gluPwlCurve()",
    "piecewise linear trimming curve referenced twice",
    "piecewise linear trimming curve and nurbs curve mixed",
    "improper usage of trim data type",
    "nurbs curve referenced twice",
    "nurbs curve and piecewise linear trimming curve mixed",
    "nurbs surface referenced twice",
    "invalid property",
    "gluEndSurface() must follow gluBeginSurface()",
    "intersecting or misoriented trim curves",
    "intersecting trim curves",
    "UNUSED",
    "unconnected trim curves",
    "unknown knot error",
    "negative vertex count encountered",
    "negative byte-stride encounteed",  # sic
    "unknown type descriptor",
    "null control point reference",
    "duplicate point on piecewise linear trimming curve",
)

_TESS_ERRORS = (
    "gluTessBeginPolygon() must precede a gluTessEndPolygon()",
    "gluTessBeginContour() must precede a gluTessEndContour()",
    "gluTessEndPolygon() must follow a gluTessBeginPolygon()",
    "gluTessEndContour() must follow a gluTessBeginContour()",
    "a coordinate is too large",
    "need combine callback",
)

ERRORS: dict[int, bytes] = {
    E.GL_NO_ERROR: b"no error",
    **GLError.ERROR_NAMES,  # GL's codes, named as PyOpenGL 4.0 and libGLU name them
    _GL_TABLE_TOO_LARGE: b"table too large",
    GLU_INVALID_ENUM: b"invalid enumerant",
    GLU_INVALID_VALUE: b"invalid value",
    GLU_OUT_OF_MEMORY: b"out of memory",
    GLU_INCOMPATIBLE_GL_VERSION: b"incompatible gl version",
    GLU_INVALID_OPERATION: b"invalid operation",
    **{GLU_NURBS_ERROR1 + k: text.encode() for k, text in enumerate(_NURBS_ERRORS)},
    **{GLU_TESS_ERROR1 + k: text.encode() for k, text in enumerate(_TESS_ERRORS)},
}

STRINGS: dict[int, bytes] = {
    GLU_VERSION: b"1.3",
    GLU_EXTENSIONS: b"GLU_EXT_nurbs_tessellator GLU_EXT_object_space_tess ",
}
