"""One valid call of every entry point glemu implements, the argument forms PyOpenGL programs
give it, and the probe that makes a call and observes what it did, run alike on glemu.GL and
on PyOpenGL + Mesa (``MesaRenderer.run_each``): see tests/test_argument_conventions.py."""

from __future__ import annotations

import ctypes
import re
from collections.abc import Callable
from typing import Any

import numpy as np

from glemu.core import enums as E

# -- a valid call of each entry point -----------------------------------------------------

_VERTEX = (3, 5, 0, 1)
_FLOATS = (0.25, 0.5, 0.75, 1.0)
# Integer components that each type holds, distinct after normalization.
_INTEGERS = {
    "b": (10, 20, 30, 40),
    "ub": (64, 128, 192, 255),
    "s": (1000, 2000, 3000, 4000),
    "us": (16384, 32768, 49152, 65535),
    "i": (2**28, 2**29, 2**30, 2**31 - 1),
    "ui": (2**30, 2**31, 3 * 2**30, 2**32 - 1),
}
_MATRIX = tuple(float(v) for v in (2, 0, 0, 0, 0, 3, 0, 0, 0, 0, 4, 0, 1, 2, 3, 1))
# glMultiDrawElements' index pointers: the addresses of two one-index arrays (kept alive).
_INDEX_ARRAYS = (np.array([0], np.uint32), np.array([1], np.uint32))
_INDEX_POINTERS = np.array([a.ctypes.data for a in _INDEX_ARRAYS], np.uint64)
_STIPPLE = bytes(range(128))


_IMAGE_SUFFIXES = ("b", "ub", "s", "us", "i", "ui", "f")
_DXT1 = 0x83F0  # GL_COMPRESSED_RGB_S3TC_DXT1_EXT
_INDEX = ("s", "i", "f", "d", "ub")
_IMAGE_DTYPES = dict(zip(_IMAGE_SUFFIXES, ("i1", "u1", "i2", "u2", "i4", "u4", "f4"), strict=True))


def _typed_image(suffix: str, rank: int) -> np.ndarray:
    """An RGBA image for a typed upload: 1 pixel (1D), 1 x 1 (2D) or 1 x 1 x 1 (3D) of the
    suffix's type."""
    shape = (*(1,) * rank, 4)
    values = np.array(_components(suffix, 4), np.float64)
    return values.reshape(shape).astype(_IMAGE_DTYPES[suffix])


def _components(suffix: str, count: int, floats: tuple = _FLOATS) -> tuple:
    return floats[:count] if suffix in ("f", "d") else _INTEGERS[suffix][:count]


def _immediate_samples() -> dict[str, tuple]:
    samples: dict[str, tuple] = {}
    for size in (2, 3, 4):
        for suffix in "sifd":
            values = tuple(float(v) for v in _VERTEX[:size]) if suffix in "fd" else _VERTEX[:size]
            samples[f"glVertex{size}{suffix}"] = values
            samples[f"glVertex{size}{suffix}v"] = (values,)
    for size in (3, 4):
        for suffix in ("b", "s", "i", "f", "d", "ub", "us", "ui"):
            values = _components(suffix, size)
            samples[f"glColor{size}{suffix}"] = values
            samples[f"glColor{size}{suffix}v"] = (values,)
    for suffix in ("b", "s", "i", "f", "d", "ub", "us", "ui"):
        values = _components(suffix, 3)
        samples[f"glSecondaryColor3{suffix}"] = values
        samples[f"glSecondaryColor3{suffix}v"] = (values,)
    for suffix in "bsifd":
        values = _components(suffix, 3, (0.0, 0.6, 0.8))
        samples[f"glNormal3{suffix}"] = values
        samples[f"glNormal3{suffix}v"] = (values,)
    for size in (1, 2, 3, 4):
        for suffix in "sifd":
            values = _FLOATS[:size] if suffix in "fd" else (1, 2, 3, 4)[:size]
            samples[f"glTexCoord{size}{suffix}"] = values
            samples[f"glTexCoord{size}{suffix}v"] = (values,)
            samples[f"glMultiTexCoord{size}{suffix}"] = (E.GL_TEXTURE0, *values)
            samples[f"glMultiTexCoord{size}{suffix}v"] = (E.GL_TEXTURE0, values)
    for suffix in "sifd":
        corners = (2, 3, 9, 12) if suffix in "si" else (2.0, 3.0, 9.0, 12.0)
        samples[f"glRect{suffix}"] = corners
        samples[f"glRect{suffix}v"] = (corners[:2], corners[2:])
    for suffix in "sifd":
        position = (0.25, 0.5, 0.75, 1.0) if suffix in "fd" else (0, 1, 0, 1)
        window = (3.0, 5.0, 0.25) if suffix in "fd" else (3, 5, 1)
        for size in (2, 3, 4):
            samples[f"glRasterPos{size}{suffix}"] = position[:size]
            samples[f"glRasterPos{size}{suffix}v"] = (position[:size],)
        for size in (2, 3):
            samples[f"glWindowPos{size}{suffix}"] = window[:size]
            samples[f"glWindowPos{size}{suffix}v"] = (window[:size],)
    return samples


_POINTER_TYPES = {"b": "GL_BYTE", "ub": "GL_UNSIGNED_BYTE", "s": "GL_SHORT"}
_POINTER_TYPES.update(us="GL_UNSIGNED_SHORT", i="GL_INT", ui="GL_UNSIGNED_INT")
_POINTER_TYPES.update(f="GL_FLOAT", d="GL_DOUBLE")


def _pointer_samples() -> dict[str, tuple]:
    samples: dict[str, tuple] = {
        "glVertexPointer": (2, E.GL_FLOAT, 0, ((3.0, 5.0), (6.0, 7.0))),
        "glColorPointer": (3, E.GL_FLOAT, 0, ((0.25, 0.5, 0.75),)),
        "glTexCoordPointer": (2, E.GL_FLOAT, 0, ((0.25, 0.5),)),
        "glNormalPointer": (E.GL_FLOAT, 0, ((0.0, 0.6, 0.8),)),
        "glIndexPointer": (E.GL_FLOAT, 0, (1.0, 2.0)),
        "glEdgeFlagPointer": (0, (0, 1)),
        "glEdgeFlagPointerb": ((0, 1),),
        "glInterleavedArrays": (E.GL_V2F, 0, (3.0, 5.0, 6.0, 7.0)),
    }
    for suffix in ("b", "s", "i", "f", "d"):
        samples[f"glVertexPointer{suffix}"] = (((3, 5), (6, 7)),)
        samples[f"glTexCoordPointer{suffix}"] = (((1, 2),),)
        samples[f"glNormalPointer{suffix}"] = (((0, 1, 1),),)
    for suffix in _POINTER_TYPES:
        samples[f"glColorPointer{suffix}"] = (((1, 2, 3),),)
    for suffix in ("b", "ub", "s", "i", "f", "d"):
        samples[f"glIndexPointer{suffix}"] = ((1, 2),)
    return samples


def _evaluator_samples() -> dict[str, tuple]:
    curve = ((0.0, 0.0, 0.0), (0.5, 1.0, 0.0), (1.0, 0.0, 0.5))
    patch = (((0.0, 0.0, 0.0), (1.0, 0.0, 0.0)), ((0.0, 1.0, 0.0), (1.0, 1.0, 1.0)))
    samples: dict[str, tuple] = {}
    for t in "fd":
        samples[f"glMap1{t}"] = (E.GL_MAP1_VERTEX_3, 0.0, 1.0, curve)
        samples[f"glMap2{t}"] = (E.GL_MAP2_VERTEX_3, 0.0, 1.0, -1.0, 1.0, patch)
        samples[f"glMapGrid1{t}"] = (4, 0.0, 1.0)
        samples[f"glMapGrid2{t}"] = (4, 0.0, 1.0, 3, -1.0, 1.0)
        samples[f"glEvalCoord1{t}"] = (0.5,)
        samples[f"glEvalCoord1{t}v"] = ((0.5,),)
        samples[f"glEvalCoord2{t}"] = (0.5, 0.25)
        samples[f"glEvalCoord2{t}v"] = ((0.5, 0.25),)
    for t, dtype in (("d", np.float64), ("f", np.float32), ("i", np.int32)):
        samples[f"glGetMap{t}v"] = (E.GL_MAP1_VERTEX_3, E.GL_COEFF, _MAP_OUTPUT[dtype])
    return {
        **samples,
        "glEvalPoint1": (2,),
        "glEvalPoint2": (2, 1),
        "glEvalMesh1": (E.GL_LINE, 0, 4),
        "glEvalMesh2": (E.GL_FILL, 0, 4, 0, 3),
    }


# glGetMap's output arrays (PyOpenGL calls it straight through ctypes: it writes into them).
_MAP_OUTPUT = {dtype: np.zeros(16, dtype) for dtype in (np.float64, np.float32, np.int32)}


SAMPLES: dict[str, tuple] = {
    **_immediate_samples(),
    **_pointer_samples(),
    "glColor": (0.25, 0.5, 0.75),
    "glVertex": (3.0, 5.0),
    "glRasterPos": (0.25, 0.5),
    "glBitmap": (8, 2, 0.0, 0.0, 3.0, 1.0, bytes([0xF0, 0x0F])),
    "glDrawPixels": (2, 2, E.GL_RGBA, E.GL_UNSIGNED_BYTE, bytes(range(16))),
    **{f"glDrawPixels{suffix}": (E.GL_RGBA, _typed_image(suffix, 2)) for suffix in _IMAGE_SUFFIXES},
    "glCopyPixels": (0, 0, 4, 4, E.GL_COLOR),
    **{f"glIndex{suffix}": (3,) if suffix in ("s", "i", "ub") else (3.5,) for suffix in _INDEX},
    **{f"glIndex{suffix}v": ((3,) if suffix in ("s", "i", "ub") else (3.5,),) for suffix in _INDEX},
    "glIndexMask": (0x35,),
    "glClearIndex": (2.5,),
    "glPixelTransferf": (E.GL_RED_SCALE, 0.5),
    "glPixelTransferi": (E.GL_INDEX_SHIFT, 2),
    "glPixelZoom": (2.0, -1.5),
    "glPixelMapfv": (E.GL_PIXEL_MAP_I_TO_R, 2, (0.25, 0.75)),
    "glPixelMapuiv": (E.GL_PIXEL_MAP_I_TO_G, 2, (2**31, 2**32 - 1)),
    "glPixelMapusv": (E.GL_PIXEL_MAP_S_TO_S, 2, (3, 9)),
    "glGetPixelMapfv": (E.GL_PIXEL_MAP_I_TO_R,),
    **_evaluator_samples(),
    "glGetPixelMapuiv": (E.GL_PIXEL_MAP_I_TO_R,),
    "glGetPixelMapusv": (E.GL_PIXEL_MAP_I_TO_R,),
    "glNormal": (0.0, 0.6, 0.8),
    "glTexCoord": (0.25, 0.5),
    "glRotate": (30.0, 0.0, 0.0, 1.0),
    "glRotated": (30.0, 0.0, 0.0, 1.0),
    "glRotatef": (30.0, 0.0, 0.0, 1.0),
    "glTranslate": (1.0, 2.0, 3.0),
    "glTranslated": (1.0, 2.0, 3.0),
    "glTranslatef": (1.0, 2.0, 3.0),
    "glScale": (2.0, 3.0, 4.0),
    "glScaled": (2.0, 3.0, 4.0),
    "glScalef": (2.0, 3.0, 4.0),
    "glLoadMatrixf": (_MATRIX,),
    "glLoadMatrixd": (_MATRIX,),
    "glMultMatrixf": (_MATRIX,),
    "glMultMatrixd": (_MATRIX,),
    "glLoadIdentity": (),
    "glMatrixMode": (E.GL_PROJECTION,),
    "glPushMatrix": (),
    "glPopMatrix": (),
    "glFrustum": (-1.0, 1.0, -1.0, 1.0, 1.0, 10.0),
    "glOrtho": (-2.0, 2.0, -2.0, 2.0, -2.0, 2.0),
    "glViewport": (1, 2, 10, 12),
    "glDepthRange": (0.25, 0.75),
    "glBegin": (E.GL_POINTS,),
    "glEnd": (),
    "glEdgeFlag": (0,),
    "glEdgeFlagv": ((0,),),
    "glArrayElement": (0,),
    "glDrawArrays": (E.GL_POINTS, 0, 2),
    "glDrawElements": (E.GL_POINTS, 2, E.GL_UNSIGNED_INT, (0, 1)),
    "glDrawElementsub": (E.GL_POINTS, (0, 1)),
    "glDrawElementsus": (E.GL_POINTS, (0, 1)),
    "glDrawElementsui": (E.GL_POINTS, (0, 1)),
    "glEnable": (E.GL_LIGHTING,),
    "glDisable": (E.GL_DITHER,),
    "glIsEnabled": (E.GL_DITHER,),
    "glEnableClientState": (E.GL_NORMAL_ARRAY,),
    "glDisableClientState": (E.GL_VERTEX_ARRAY,),
    "glCullFace": (E.GL_FRONT,),
    "glFrontFace": (E.GL_CW,),
    "glShadeModel": (E.GL_FLAT,),
    "glDepthFunc": (E.GL_LEQUAL,),
    "glAlphaFunc": (E.GL_GEQUAL, 0.25),
    "glBlendFunc": (E.GL_SRC_ALPHA, E.GL_ONE_MINUS_SRC_ALPHA),
    "glBlendFuncSeparate": (E.GL_SRC_ALPHA, E.GL_ONE, E.GL_ONE, E.GL_ZERO),
    "glBlendEquation": (E.GL_FUNC_REVERSE_SUBTRACT,),
    "glBlendColor": (0.25, 0.5, 0.75, 1.0),
    "glLogicOp": (E.GL_XOR,),
    "glStencilFunc": (E.GL_EQUAL, 1, 0xFF),
    "glStencilOp": (E.GL_KEEP, E.GL_INCR_WRAP, E.GL_REPLACE),
    "glStencilMask": (0x0F,),
    "glFogf": (E.GL_FOG_DENSITY, 0.5),
    "glFogi": (E.GL_FOG_MODE, E.GL_LINEAR),
    "glFogfv": (E.GL_FOG_COLOR, (0.25, 0.5, 0.75, 1.0)),
    "glFogiv": (E.GL_FOG_MODE, (E.GL_EXP2,)),
    "glFogCoordf": (2.5,),
    "glFogCoordd": (-3.0,),
    "glFogCoordfv": ((1.5,),),
    "glFogCoorddv": ((4.0,),),
    "glFogCoordPointer": (E.GL_FLOAT, 0, np.array([1.0, 2.0, 3.0], np.float32)),
    "glSecondaryColorPointer": (3, E.GL_UNSIGNED_BYTE, 0, np.array([9, 8, 7], np.uint8)),
    "glDrawBuffer": (E.GL_BACK,),
    "glReadBuffer": (E.GL_FRONT_AND_BACK,),
    "glRenderMode": (E.GL_RENDER,),
    "glSelectBuffer": (4,),
    "glFeedbackBuffer": (4, E.GL_3D),
    "glInitNames": (),
    "glPushName": (3,),
    "glPopName": (),
    "glLoadName": (2,),
    "glPassThrough": (1.5,),
    "glClearAccum": (0.25, -0.5, 2.0, 1.0),
    "glAccum": (E.GL_LOAD, 0.5),
    "glDepthMask": (0,),
    "glColorMask": (1, 0, 1, 0),
    "glHint": (E.GL_FOG_HINT, E.GL_NICEST),
    "glClear": (E.GL_COLOR_BUFFER_BIT,),
    "glClearColor": (0.25, 0.5, 0.75, 1.0),
    "glClearDepth": (0.5,),
    "glClearStencil": (3,),
    "glFlush": (),
    "glFinish": (),
    "glPixelStorei": (E.GL_PACK_ALIGNMENT, 2),
    "glPixelStoref": (E.GL_PACK_ALIGNMENT, 2.0),
    "glReadPixels": (0, 0, 2, 2, E.GL_RGBA, E.GL_UNSIGNED_BYTE),
    **{
        f"glReadPixels{suffix}": (0, 0, 2, 2, E.GL_RGBA)
        for suffix in ("b", "ub", "s", "us", "i", "ui", "f", "d")
    },
    "glLineWidth": (2.0,),
    "glPointSize": (3.0,),
    "glPointParameterf": (E.GL_POINT_SIZE_MIN, 2.5),
    "glPointParameteri": (E.GL_POINT_SIZE_MAX, 7),
    "glPointParameterfv": (E.GL_POINT_DISTANCE_ATTENUATION, (0.5, 0.25, 0.125)),
    "glPointParameteriv": (E.GL_POINT_DISTANCE_ATTENUATION, (1, 2, 3)),
    "glSampleCoverage": (0.5, 1),
    "glLineStipple": (2, 0x0F0F),
    "glPolygonMode": (E.GL_FRONT, E.GL_LINE),
    "glPolygonOffset": (1.0, 2.0),
    "glPolygonStipple": (_STIPPLE,),
    "glGetPolygonStipple": (),
    "glGetPolygonStippleub": (),
    "glScissor": (1, 2, 3, 4),
    "glClipPlane": (E.GL_CLIP_PLANE0, (1.0, 2.0, 3.0, 4.0)),
    "glGetClipPlane": (E.GL_CLIP_PLANE0,),
    "glLightf": (E.GL_LIGHT0, E.GL_SPOT_CUTOFF, 45.0),
    "glLighti": (E.GL_LIGHT0, E.GL_SPOT_CUTOFF, 45),
    "glLightfv": (E.GL_LIGHT0, E.GL_POSITION, (1.0, 2.0, 3.0, 1.0)),
    "glLightiv": (E.GL_LIGHT0, E.GL_POSITION, (1, 2, 3, 1)),
    "glLight": (E.GL_LIGHT0, E.GL_POSITION, (1.0, 2.0, 3.0, 1.0)),
    "glGetLightfv": (E.GL_LIGHT0, E.GL_POSITION),
    "glGetLightiv": (E.GL_LIGHT0, E.GL_POSITION),
    "glMaterialf": (E.GL_FRONT, E.GL_SHININESS, 10.0),
    "glMateriali": (E.GL_FRONT, E.GL_SHININESS, 10),
    "glMaterialfv": (E.GL_FRONT, E.GL_DIFFUSE, _FLOATS),
    "glMaterialiv": (E.GL_FRONT, E.GL_DIFFUSE, _INTEGERS["i"]),
    "glMaterial": (E.GL_FRONT, E.GL_DIFFUSE, _FLOATS),
    "glGetMaterialfv": (E.GL_FRONT, E.GL_DIFFUSE),
    "glGetMaterialiv": (E.GL_FRONT, E.GL_DIFFUSE),
    "glLightModelf": (E.GL_LIGHT_MODEL_TWO_SIDE, 1.0),
    "glLightModeli": (E.GL_LIGHT_MODEL_TWO_SIDE, 1),
    "glLightModelfv": (E.GL_LIGHT_MODEL_AMBIENT, _FLOATS),
    "glLightModeliv": (E.GL_LIGHT_MODEL_AMBIENT, _INTEGERS["i"]),
    "glColorMaterial": (E.GL_FRONT, E.GL_DIFFUSE),
    "glGetBooleanv": (E.GL_DEPTH_WRITEMASK,),
    "glGetIntegerv": (E.GL_VIEWPORT,),
    "glGetFloatv": (E.GL_CURRENT_COLOR,),
    "glGetDoublev": (E.GL_DEPTH_RANGE,),
    "glGetBoolean": (E.GL_DEPTH_WRITEMASK,),
    "glGetInteger": (E.GL_VIEWPORT,),
    "glGetFloat": (E.GL_CURRENT_COLOR,),
    "glGetDouble": (E.GL_DEPTH_RANGE,),
    "glGetError": (),
    "glGetString": (E.GL_VENDOR,),
    "glPushAttrib": (E.GL_LIGHTING_BIT,),
    "glPopAttrib": (),
    "glPushClientAttrib": (E.GL_CLIENT_PIXEL_STORE_BIT,),
    "glPopClientAttrib": (),
    "glGenLists": (1,),
    "glNewList": (1, E.GL_COMPILE),
    "glEndList": (),
    "glCallList": (1,),
    "glCallLists": ((1,),),
    "glListBase": (3,),
    "glDeleteLists": (1, 1),
    "glIsList": (1,),
    # GL 1.5's buffer objects and occlusion queries (a buffer 1 of 16 bytes is bound to
    # GL_ARRAY_BUFFER first, and query 1 has a result: _setup)
    "glGenBuffers": (2,),
    "glBindBuffer": (E.GL_ARRAY_BUFFER, 1),
    "glDeleteBuffers": (1, (1,)),
    "glIsBuffer": (1,),
    "glBufferData": (E.GL_ARRAY_BUFFER, 8, bytes(range(8)), E.GL_STATIC_DRAW),
    "glBufferSubData": (E.GL_ARRAY_BUFFER, 4, 4, bytes(range(4))),
    "glGetBufferSubData": (E.GL_ARRAY_BUFFER, 4, 8),
    "glMapBuffer": (E.GL_ARRAY_BUFFER, E.GL_READ_ONLY),
    "glUnmapBuffer": (E.GL_ARRAY_BUFFER,),
    "glGetBufferParameteriv": (E.GL_ARRAY_BUFFER, E.GL_BUFFER_SIZE),
    "glGetBufferPointerv": (E.GL_ARRAY_BUFFER, E.GL_BUFFER_MAP_POINTER),
    "glGenQueries": (2,),
    "glDeleteQueries": (1, (1,)),
    "glIsQuery": (1,),
    "glBeginQuery": (E.GL_SAMPLES_PASSED, 2),
    "glEndQuery": (E.GL_SAMPLES_PASSED,),
    "glGetQueryiv": (E.GL_SAMPLES_PASSED, E.GL_QUERY_COUNTER_BITS),
    "glGetQueryObjectiv": (1, E.GL_QUERY_RESULT),
    "glGetQueryObjectuiv": (1, E.GL_QUERY_RESULT_AVAILABLE),
    "glDrawRangeElements": (E.GL_POINTS, 0, 1, 2, E.GL_UNSIGNED_INT, (0, 1)),
    "glMultiDrawArrays": (E.GL_POINTS, (0, 1), (1, 1), 2),
    "glMultiDrawElements": (E.GL_POINTS, (1, 1), E.GL_UNSIGNED_INT, _INDEX_POINTERS, 2),
    "glLoadTransposeMatrixf": (_MATRIX,),
    "glLoadTransposeMatrixd": (_MATRIX,),
    "glMultTransposeMatrixf": (_MATRIX,),
    "glMultTransposeMatrixd": (_MATRIX,),
    "glGetPointerv": (E.GL_VERTEX_ARRAY_POINTER,),
    "glActiveTexture": (E.GL_TEXTURE1,),
    "glClientActiveTexture": (E.GL_TEXTURE1,),
    "glGenTextures": (2,),
    "glBindTexture": (E.GL_TEXTURE_2D, 3),
    "glDeleteTextures": ((3,),),
    "glIsTexture": (3,),
    "glPrioritizeTextures": (1, (3,), (0.5,)),
    "glAreTexturesResident": ((3,),),
    "glTexParameterf": (E.GL_TEXTURE_2D, E.GL_TEXTURE_MIN_LOD, 1.5),
    "glTexParameteri": (E.GL_TEXTURE_2D, E.GL_TEXTURE_MIN_FILTER, E.GL_LINEAR),
    "glTexParameterfv": (E.GL_TEXTURE_2D, E.GL_TEXTURE_BORDER_COLOR, _FLOATS),
    "glTexParameteriv": (E.GL_TEXTURE_2D, E.GL_TEXTURE_BORDER_COLOR, _INTEGERS["i"]),
    "glTexParameter": (E.GL_TEXTURE_2D, E.GL_TEXTURE_MAG_FILTER, E.GL_NEAREST),
    "glGetTexParameterfv": (E.GL_TEXTURE_2D, E.GL_TEXTURE_BORDER_COLOR),
    "glGetTexParameteriv": (E.GL_TEXTURE_2D, E.GL_TEXTURE_MIN_FILTER),
    "glTexEnvf": (E.GL_TEXTURE_ENV, E.GL_TEXTURE_ENV_MODE, float(E.GL_DECAL)),
    "glTexEnvi": (E.GL_TEXTURE_ENV, E.GL_TEXTURE_ENV_MODE, E.GL_ADD),
    "glTexEnvfv": (E.GL_TEXTURE_ENV, E.GL_TEXTURE_ENV_COLOR, _FLOATS),
    "glTexEnviv": (E.GL_TEXTURE_ENV, E.GL_TEXTURE_ENV_COLOR, _INTEGERS["i"]),
    "glGetTexEnvfv": (E.GL_TEXTURE_ENV, E.GL_TEXTURE_ENV_COLOR),
    "glGetTexEnviv": (E.GL_TEXTURE_ENV, E.GL_TEXTURE_ENV_MODE),
    "glTexGenf": (E.GL_S, E.GL_TEXTURE_GEN_MODE, float(E.GL_OBJECT_LINEAR)),
    "glTexGeni": (E.GL_T, E.GL_TEXTURE_GEN_MODE, E.GL_SPHERE_MAP),
    "glTexGend": (E.GL_S, E.GL_TEXTURE_GEN_MODE, float(E.GL_EYE_LINEAR)),
    "glTexGenfv": (E.GL_S, E.GL_OBJECT_PLANE, _FLOATS),
    "glTexGeniv": (E.GL_S, E.GL_OBJECT_PLANE, (1, 2, 3, 4)),
    "glTexGendv": (E.GL_T, E.GL_EYE_PLANE, _FLOATS),
    "glGetTexGenfv": (E.GL_S, E.GL_OBJECT_PLANE),
    "glGetTexGeniv": (E.GL_S, E.GL_TEXTURE_GEN_MODE),
    "glGetTexGendv": (E.GL_T, E.GL_EYE_PLANE),
    "glTexImage1D": (
        E.GL_TEXTURE_1D,
        0,
        E.GL_RGBA,
        2,
        0,
        E.GL_RGBA,
        E.GL_UNSIGNED_BYTE,
        bytes(range(8)),
    ),
    "glTexImage2D": (
        E.GL_TEXTURE_2D,
        0,
        E.GL_RGB,
        2,
        2,
        0,
        E.GL_RGB,
        E.GL_UNSIGNED_BYTE,
        bytes(range(16)),
    ),
    "glTexSubImage1D": (E.GL_TEXTURE_1D, 0, 1, 1, E.GL_RGBA, E.GL_UNSIGNED_BYTE, bytes(4)),
    "glTexSubImage2D": (E.GL_TEXTURE_2D, 0, 1, 0, 1, 2, E.GL_RGB, E.GL_FLOAT, _FLOATS[:3] * 2),
    "glCopyTexImage1D": (E.GL_TEXTURE_1D, 0, E.GL_RGB, 1, 2, 4, 0),
    "glCopyTexImage2D": (E.GL_TEXTURE_2D, 0, E.GL_LUMINANCE, 1, 2, 4, 2, 0),
    "glCopyTexSubImage1D": (E.GL_TEXTURE_1D, 0, 1, 0, 0, 1),
    "glCopyTexSubImage2D": (E.GL_TEXTURE_2D, 0, 0, 1, 2, 3, 1, 1),
    "glGetTexImage": (E.GL_TEXTURE_2D, 0, E.GL_RGBA, E.GL_UNSIGNED_BYTE),
    **{
        f"glGetTexImage{suffix}": (E.GL_TEXTURE_2D, 0, E.GL_RGBA)
        for suffix in ("b", "ub", "s", "us", "i", "ui", "f", "d")
    },
    **{
        f"glTexImage1D{suffix}": (
            E.GL_TEXTURE_1D,
            0,
            E.GL_RGBA,
            0,
            E.GL_RGBA,
            _typed_image(suffix, 1),
        )
        for suffix in _IMAGE_SUFFIXES
    },
    **{
        f"glTexImage2D{suffix}": (
            E.GL_TEXTURE_2D,
            0,
            E.GL_RGBA,
            0,
            E.GL_RGBA,
            _typed_image(suffix, 2),
        )
        for suffix in _IMAGE_SUFFIXES
    },
    **{
        f"glTexSubImage1D{suffix}": (E.GL_TEXTURE_1D, 0, 1, E.GL_RGBA, _typed_image(suffix, 1))
        for suffix in _IMAGE_SUFFIXES
    },
    **{
        f"glTexSubImage2D{suffix}": (E.GL_TEXTURE_2D, 0, 0, 1, E.GL_RGBA, _typed_image(suffix, 2))
        for suffix in _IMAGE_SUFFIXES
    },
    "glTexImage3D": (
        E.GL_TEXTURE_3D,
        0,
        E.GL_RGBA,
        1,
        1,
        2,
        0,
        E.GL_RGBA,
        E.GL_UNSIGNED_BYTE,
        bytes(range(8)),
    ),
    "glTexSubImage3D": (
        E.GL_TEXTURE_3D,
        0,
        1,
        0,
        1,
        1,
        1,
        1,
        E.GL_RGBA,
        E.GL_UNSIGNED_BYTE,
        bytes(4),
    ),
    "glCopyTexSubImage3D": (E.GL_TEXTURE_3D, 0, 0, 1, 1, 2, 3, 1, 1),
    **{
        f"glTexImage3D{suffix}": (
            E.GL_TEXTURE_3D,
            0,
            E.GL_RGBA,
            0,
            E.GL_RGBA,
            _typed_image(suffix, 3),
        )
        for suffix in _IMAGE_SUFFIXES
    },
    **{
        f"glTexSubImage3D{suffix}": (
            E.GL_TEXTURE_3D,
            0,
            0,
            1,
            1,
            E.GL_RGBA,
            _typed_image(suffix, 3),
        )
        for suffix in _IMAGE_SUFFIXES
    },
    "glCompressedTexImage1D": (E.GL_TEXTURE_1D, 0, _DXT1, 4, 0, bytes(8)),
    "glCompressedTexImage2D": (E.GL_TEXTURE_2D, 0, _DXT1, 4, 4, 0, bytes(range(8))),
    "glCompressedTexSubImage1D": (E.GL_TEXTURE_1D, 0, 0, 4, _DXT1, bytes(8)),
    "glCompressedTexSubImage2D": (E.GL_TEXTURE_2D, 0, 0, 0, 4, 4, _DXT1, bytes(range(8, 16))),
    "glCompressedTexImage3D": (E.GL_TEXTURE_3D, 0, _DXT1, 4, 4, 1, 0, bytes(8)),
    "glCompressedTexSubImage3D": (E.GL_TEXTURE_3D, 0, 0, 0, 0, 4, 4, 1, _DXT1, bytes(8)),
    "glGetCompressedTexImage": (E.GL_TEXTURE_2D, 0, np.zeros(8, np.uint8)),
    "glGetTexLevelParameteriv": (E.GL_TEXTURE_2D, 0, E.GL_TEXTURE_WIDTH),
    "glGetTexLevelParameterfv": (E.GL_TEXTURE_2D, 0, E.GL_TEXTURE_HEIGHT),
}


def _setup(gl: Any, name: str) -> None:
    """What a call of ``name`` needs made first: a primitive open, a list compiled, arrays."""
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glOrtho(0, 16, 0, 16, -1, 1)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    if name.startswith("glVertex") and "Pointer" not in name or name == "glEnd":
        gl.glBegin(gl.GL_POINTS)
    elif name in ("glPopMatrix", "glPopAttrib", "glPopClientAttrib"):
        getattr(gl, name.replace("Pop", "Push"))(*(() if name == "glPopMatrix" else (0,)))
    elif name == "glEndList":
        gl.glNewList(1, gl.GL_COMPILE)
    elif name in ("glCallList", "glCallLists", "glIsList", "glDeleteLists"):
        gl.glNewList(1, gl.GL_COMPILE)
        gl.glColor3f(0.25, 0.5, 0.75)
        gl.glEndList()
    elif name.startswith(("glTexSubImage", "glCopyTexSubImage", "glGetTex", "glTexParameter")):
        data = bytes(range(16))
        gl.glTexImage1D(
            gl.GL_TEXTURE_1D, 0, gl.GL_RGBA, 4, 0, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, data
        )
        gl.glTexImage2D(
            gl.GL_TEXTURE_2D, 0, gl.GL_RGBA, 2, 2, 0, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, data
        )
        gl.glTexImage3D(
            gl.GL_TEXTURE_3D, 0, gl.GL_RGBA, 2, 2, 2, 0, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, data * 2
        )
    elif name.startswith(("glCompressedTexSubImage", "glGetCompressedTexImage")):
        gl.glCompressedTexImage2D(gl.GL_TEXTURE_2D, 0, _DXT1, 4, 4, 0, bytes(range(8)))
    elif name in (
        "glDeleteTextures",
        "glIsTexture",
        "glPrioritizeTextures",
        "glAreTexturesResident",
    ):
        gl.glBindTexture(gl.GL_TEXTURE_2D, 3)
    elif name.startswith(("glEvalCoord", "glEvalPoint", "glEvalMesh")):
        gl.glMap1f(gl.GL_MAP1_VERTEX_3, 0, 1, np.array([[2, 2, 0], [14, 12, 0]], np.float32))
        square = np.array([[[2, 2, 0], [2, 14, 0]], [[14, 2, 0], [14, 14, 0]]], np.float32)
        gl.glMap2f(gl.GL_MAP2_VERTEX_3, 0, 1, 0, 1, square)
        gl.glMapGrid1f(4, 0, 1)
        gl.glMapGrid2f(4, 0, 1, 3, 0, 1)
        gl.glEnable(gl.GL_MAP1_VERTEX_3)
        gl.glEnable(gl.GL_MAP2_VERTEX_3)
        if not name.startswith("glEvalMesh"):
            gl.glBegin(gl.GL_POINTS)
    elif name in _BUFFER_COMMANDS:
        gl.glBindBuffer(gl.GL_ARRAY_BUFFER, 1)
        gl.glBufferData(gl.GL_ARRAY_BUFFER, 16, bytes(range(16)), gl.GL_STATIC_DRAW)
        if name in ("glUnmapBuffer", "glGetBufferPointerv"):
            gl.glMapBuffer(gl.GL_ARRAY_BUFFER, gl.GL_READ_WRITE)
    elif name in ("glEndQuery", "glGetQueryObjectiv", "glGetQueryObjectuiv", "glIsQuery"):
        gl.glBeginQuery(gl.GL_SAMPLES_PASSED, 1)
        if name != "glEndQuery":
            gl.glEndQuery(gl.GL_SAMPLES_PASSED)
    elif name.startswith(("glArrayElement", "glDrawArrays", "glDrawElements", "glDrawRange")) or (
        name.startswith("glMultiDraw")
    ):
        gl.glVertexPointer(2, gl.GL_FLOAT, 0, np.array([[3, 5], [6, 7]], np.float32))
        gl.glColorPointer(3, gl.GL_FLOAT, 0, np.array([[0.25, 0.5, 0.75]] * 2, np.float32))
        gl.glEnableClientState(gl.GL_VERTEX_ARRAY)
        gl.glEnableClientState(gl.GL_COLOR_ARRAY)


def _teardown(gl: Any, name: str) -> None:
    """Close what the call opened (after a glBegin, whether or not it succeeded)."""
    if name.startswith("glVertex") and "Pointer" not in name or name in ("glBegin", "glEnd"):
        gl.glEnd()  # (after glEnd: for a glEnd that raised before ending the primitive)
    elif name.startswith(("glEvalCoord", "glEvalPoint")):
        gl.glEnd()
    elif name == "glNewList":
        gl.glEndList()
    elif name in ("glBeginQuery", "glEndQuery") and gl.glGetQueryiv(
        gl.GL_SAMPLES_PASSED, gl.GL_CURRENT_QUERY
    ):
        gl.glEndQuery(gl.GL_SAMPLES_PASSED)
    elif name in _BUFFER_COMMANDS:
        gl.glBindBuffer(gl.GL_ARRAY_BUFFER, 1)
        if gl.glGetBufferParameteriv(gl.GL_ARRAY_BUFFER, gl.GL_BUFFER_MAPPED):
            gl.glUnmapBuffer(gl.GL_ARRAY_BUFFER)


# The buffer commands, which _setup gives a bound buffer.
_BUFFER_COMMANDS = frozenset(
    {
        "glBindBuffer", "glDeleteBuffers", "glIsBuffer", "glBufferData", "glBufferSubData",
        "glGetBufferSubData", "glMapBuffer", "glUnmapBuffer", "glGetBufferParameteriv",
        "glGetBufferPointerv",
    }
)  # fmt: skip


# -- the argument forms -------------------------------------------------------------------

# The C type each entry point's array argument has (by the name's type suffix).
_ARRAY_DTYPES = {
    "b": np.int8,
    "ub": np.uint8,
    "s": np.int16,
    "us": np.uint16,
    "i": np.int32,
    "ui": np.uint32,
    "f": np.float32,
    "d": np.float64,
}


def array_dtype(name: str) -> type:
    """The numpy type of the C array ``name`` takes (its type suffix, GLfloat otherwise)."""
    stem = name.removesuffix("v")
    for suffix in ("ub", "us", "ui", "b", "s", "i", "f", "d"):
        if stem.endswith(suffix) and not stem.endswith("Pointer"):
            return _ARRAY_DTYPES[suffix]
    return np.float64 if name in ("glClipPlane", "glLoadMatrixd", "glMultMatrixd") else np.float32


def _scalar_forms(value: Any) -> dict[str, Any]:
    if isinstance(value, float):
        return {"np.float32": np.float32(value), "np.float64": np.float64(value), "int": int(value)}
    forms = {"np.int64": np.int64(value), "float": float(value)}
    if -(2**31) <= value < 2**31:
        forms["np.int32"] = np.int32(value)
    if value in (0, 1):
        forms["np.bool_"] = np.bool_(value)
    return forms


def _array_forms(value: tuple, dtype: type) -> dict[str, Any]:
    flat = np.array(value).reshape(-1)
    forms = {
        "list": list(value),
        "short tuple": value[:-1],
        "long tuple": (*value, value[-1]),
        "scalar": value[0],
        "float32 array": flat.astype(np.float32),
        "float64 array": flat.astype(np.float64),
        "int32 array": flat.astype(np.int32),
        "bool array": flat.astype(bool),
        "short array": flat[:-1].astype(dtype),
        "long array": np.append(flat, flat[-1]).astype(dtype),
        "2-D array": flat.astype(dtype).reshape(1, -1),
        "ctypes array": np.ctypeslib.as_ctypes(flat.astype(dtype)),
        "ctypes double array": (ctypes.c_double * flat.size)(*flat.tolist()),
        "numpy scalars": [np.dtype(dtype).type(v) for v in flat.tolist()],
    }
    if isinstance(value[0], tuple | list):  # nested: glRect's corners, pointers' rows
        forms = {k: v for k, v in forms.items() if not k.startswith(("short", "long", "scalar"))}
    if not value[:-1]:
        forms.pop("short tuple", None), forms.pop("short array", None)
    return forms


# The integer vector forms of immediate mode take the forms of arrays their float twins take
# (all of them, in the table): a few each.
_FEWER_FORMS = ("list", "short tuple", "long tuple", "float64 array", "ctypes array")
_TWINS = re.compile(r"gl(Vertex|Color|Normal|TexCoord|Rect)\d?(b|s|i|us|ui)v")


# The output array each query may be given: its type and the sampled pname's size.
_OUTPUTS = {
    "glGetBooleanv": (np.uint8, 1),
    "glGetIntegerv": (np.int32, 4),
    "glGetFloatv": (np.float32, 4),
    "glGetDoublev": (np.float64, 2),
    "glGetLightfv": (np.float32, 4),
    "glGetLightiv": (np.int32, 4),
    "glGetMaterialfv": (np.float32, 4),
    "glGetMaterialiv": (np.int32, 4),
    "glGetClipPlane": (np.float64, 4),
    "glGetPolygonStipple": (np.uint8, 128),
}
for _alias in ("glGetBoolean", "glGetInteger", "glGetFloat", "glGetDouble"):
    _OUTPUTS[_alias] = _OUTPUTS[_alias + "v"]
_OUTPUTS["glGetPolygonStippleub"] = _OUTPUTS["glGetPolygonStipple"]
_OUTPUTS.update(
    glGetBufferParameteriv=(np.int32, 1),
    glGetQueryiv=(np.int32, 1),
    glGetQueryObjectiv=(np.int32, 1),
    glGetQueryObjectuiv=(np.uint32, 1),
)


# Commands whose added argument is one they take: glGet*v's output array, glCallLists' type,
# glReadPixels' array.
_OPTIONAL_TRAILING = frozenset(
    {
        "glGetBooleanv",
        "glGetIntegerv",
        "glGetFloatv",
        "glGetDoublev",
        "glGetBoolean",
        "glGetInteger",
        "glGetFloat",
        "glGetDouble",
        "glGetLightfv",
        "glGetLightiv",
        "glGetMaterialfv",
        "glGetMaterialiv",
        "glGetClipPlane",
        "glGetPolygonStipple",
        "glGetPolygonStippleub",
        "glCallLists",
        "glGetTexParameterfv",
        "glGetTexParameteriv",
        "glGetTexEnvfv",
        "glGetTexEnviv",
        "glGetTexGenfv",
        "glGetTexGeniv",
        "glGetTexGendv",
        "glGetTexLevelParameteriv",
        "glGetTexLevelParameterfv",
        "glGetBufferParameteriv",
        "glGetBufferSubData",
        "glGetBufferPointerv",
        "glGetQueryiv",
        "glGetQueryObjectiv",
        "glGetQueryObjectuiv",
        "glDeleteQueries",
    }
)


# Forms that make the GL read memory PyOpenGL never wrote: glDrawElements' indices short of
# its count (an index read past them takes a vertex from anywhere; Mesa crashes), and a
# numpy array short of what glLightfv & co. read (the values past it are the allocator's:
# zeros mostly, not always). Past a short list or tuple the GL reads the zeros of the
# ctypes array's inline buffer, which the table compares.
_READS_PAST = (
    frozenset(
        (name, index, form)
        for name, index in (("glDrawElements", 3), ("glDrawRangeElements", 5))
        for form in ("scalar", "short tuple", "short array", "ctypes array", "ctypes double array")
    )
    | frozenset(  # the multi-draws' counts (and firsts) short of their primitive count
        (name, index, form)
        for name, index in (
            ("glMultiDrawArrays", 1),
            ("glMultiDrawArrays", 2),
            ("glMultiDrawElements", 1),
        )
        for form in ("scalar", "short tuple", "short array", "ctypes array", "ctypes double array")
    )
    | frozenset(
        (f"gl{stem}{kind}v", 1 if stem == "LightModel" else 2, "short array")
        for stem in ("Light", "Material", "LightModel")
        for kind in "if"
    )
    | frozenset(
        (f"gl{stem}{kind}v", 2, "short array")
        for stem in ("TexParameter", "TexEnv", "TexGen")
        for kind in "ifd"
    )
)


def variants(name: str) -> list[tuple[str, tuple]]:
    """The calls of ``name`` to compare: its sample, with an argument more or fewer, and each
    argument in the other forms PyOpenGL takes."""
    args = SAMPLES[name]
    calls = [("as sampled", args)]
    # (an extra int after glReadPixels' or glGetTexImage's arguments is an address to write)
    if not name.startswith(("glReadPixels", "glGetTexImage")) and name not in _OPTIONAL_TRAILING:
        calls += [("extra int", (*args, 7)), ("extra float", (*args, 0.5))]
        calls += [("extra None", (*args, None)), ("extra tuple", (*args, (1, 2)))]
    if name in _OUTPUTS:
        dtype, size = _OUTPUTS[name]
        calls += [("output array", (*args, np.zeros(size, dtype))), ("output None", (*args, None))]
        calls += [("output list", (*args, [0] * size)), ("two more", (*args, None, 7))]
    if args:
        calls.append(("one fewer", args[:-1]))
    for i, value in enumerate(args):
        if isinstance(value, bool) or not isinstance(value, int | float | tuple):
            continue
        forms = (
            _array_forms(value, array_dtype(name))
            if isinstance(value, tuple)
            else _scalar_forms(value)
        )
        if _TWINS.fullmatch(name):
            forms = {form: forms[form] for form in _FEWER_FORMS if form in forms}
        for form, replaced in forms.items():
            if (name, i, form) in _READS_PAST:
                continue
            calls.append((f"argument {i} as {form}", (*args[:i], replaced, *args[i + 1 :])))
    return calls


# -- the probe ----------------------------------------------------------------------------


def _plain(value: Any) -> Any:
    """A result as comparable data: its type's name with numbers and lists."""
    if isinstance(value, np.ndarray | ctypes.Array):
        # (PyOpenGL returns a ctypes array where glemu has a numpy one: the C array it made
        # of a list; both are the same numbers of the same type.)
        array = np.ctypeslib.as_array(value) if isinstance(value, ctypes.Array) else value
        return ["array", str(array.dtype), array.tolist()]
    if isinstance(value, np.generic):
        return [type(value).__name__, value.item()]
    if isinstance(value, bytes):
        return ["bytes", len(value)]
    if isinstance(value, list | tuple):
        return [type(value).__name__, [_plain(v) for v in value]]
    if isinstance(value, ctypes._SimpleCData):
        return ["array", str(np.ctypeslib.as_array(value).dtype), value.value]
    return [type(value).__name__, value]


def _values(arguments: Any) -> Any:
    """The numbers a GLError's argument tuple holds (arrays and ctypes arrays as lists)."""
    if arguments is None:
        return None
    out = []
    for value in arguments:
        if type(value).__name__ == "CArgObject":  # ctypes' byref(), PyOpenGL's for a number
            value = value._obj
        if isinstance(value, ctypes._SimpleCData):  # PyOpenGL's C array of one number
            value = np.array([value.value])
        if isinstance(value, np.ndarray | ctypes.Array):
            out.append(np.ctypeslib.as_array(value).reshape(-1).tolist())
        elif isinstance(value, np.generic):
            out.append(value.item())
        elif isinstance(value, int | float | bool) or value is None:
            out.append(value if isinstance(value, float | None) else int(value))
        else:
            out.append(type(value).__name__)
    return out


def observe_error(error: Exception) -> list:
    """What a GLError carries, as plain values."""
    operation = error.baseOperation  # type: ignore[attr-defined]
    return [
        "GLError",
        error.err,  # type: ignore[attr-defined]
        getattr(operation, "__name__", operation),
        _values(error.pyArgs),  # type: ignore[attr-defined]
        _values(error.cArgs),  # type: ignore[attr-defined]
        _values(error.cArguments),  # type: ignore[attr-defined]
        error.result,  # type: ignore[attr-defined]
    ]


def _outcome(call: Callable[[], Any]) -> list:
    try:
        return ["returned", _plain(call())]
    except Exception as exc:
        if type(exc).__name__ == "GLError":
            return observe_error(exc)
        return ["raised", type(exc).__name__]


_LIGHT_PNAMES = (
    E.GL_AMBIENT,
    E.GL_DIFFUSE,
    E.GL_SPECULAR,
    E.GL_POSITION,
    E.GL_SPOT_DIRECTION,
    E.GL_SPOT_EXPONENT,
    E.GL_SPOT_CUTOFF,
    E.GL_CONSTANT_ATTENUATION,
)
_MATERIAL_PNAMES = (E.GL_AMBIENT, E.GL_DIFFUSE, E.GL_SPECULAR, E.GL_EMISSION, E.GL_SHININESS)
_MATRICES = (
    E.GL_MATRIX_MODE,
    E.GL_MODELVIEW_MATRIX,
    E.GL_PROJECTION_MATRIX,
    E.GL_MODELVIEW_STACK_DEPTH,
)
_ARRAYS = (
    E.GL_VERTEX_ARRAY,
    E.GL_NORMAL_ARRAY,
    E.GL_COLOR_ARRAY,
    E.GL_TEXTURE_COORD_ARRAY,
    E.GL_VERTEX_ARRAY_SIZE,
    E.GL_VERTEX_ARRAY_TYPE,
    E.GL_VERTEX_ARRAY_STRIDE,
    E.GL_COLOR_ARRAY_SIZE,
    E.GL_COLOR_ARRAY_TYPE,
    E.GL_NORMAL_ARRAY_TYPE,
    E.GL_TEXTURE_COORD_ARRAY_SIZE,
    E.GL_TEXTURE_COORD_ARRAY_TYPE,
    E.GL_INDEX_ARRAY_TYPE,
    E.GL_EDGE_FLAG_ARRAY_STRIDE,
)
# The state the other commands set.
_SETTINGS = (
    E.GL_VIEWPORT,
    E.GL_DEPTH_RANGE,
    E.GL_LIGHTING,
    E.GL_DITHER,
    E.GL_CULL_FACE_MODE,
    E.GL_FRONT_FACE,
    E.GL_SHADE_MODEL,
    E.GL_DEPTH_FUNC,
    E.GL_DEPTH_WRITEMASK,
    E.GL_COLOR_WRITEMASK,
    E.GL_FOG_HINT,
    E.GL_COLOR_CLEAR_VALUE,
    E.GL_DEPTH_CLEAR_VALUE,
    E.GL_STENCIL_CLEAR_VALUE,
    E.GL_PACK_ALIGNMENT,
    E.GL_LINE_WIDTH,
    E.GL_POINT_SIZE,
    E.GL_LINE_STIPPLE_PATTERN,
    E.GL_LINE_STIPPLE_REPEAT,
    E.GL_POLYGON_MODE,
    E.GL_POLYGON_OFFSET_FACTOR,
    E.GL_POLYGON_OFFSET_UNITS,
    E.GL_SCISSOR_BOX,
    E.GL_ATTRIB_STACK_DEPTH,
    E.GL_CLIENT_ATTRIB_STACK_DEPTH,
    E.GL_LIST_BASE,
    E.GL_NORMAL_ARRAY,
    E.GL_VERTEX_ARRAY,
)


_PIXEL_MODE = (
    E.GL_RED_SCALE,
    E.GL_INDEX_SHIFT,
    E.GL_ZOOM_X,
    E.GL_ZOOM_Y,
    E.GL_PIXEL_MAP_I_TO_R_SIZE,
    E.GL_PIXEL_MAP_I_TO_G_SIZE,
    E.GL_PIXEL_MAP_S_TO_S_SIZE,
)
_RASTER = (
    E.GL_CURRENT_RASTER_POSITION,
    E.GL_CURRENT_RASTER_POSITION_VALID,
    E.GL_CURRENT_RASTER_COLOR,
    E.GL_CURRENT_RASTER_TEXTURE_COORDS,
    E.GL_CURRENT_RASTER_DISTANCE,
)


def _pixels(gl: Any) -> list:
    """The pixels drawn, as (row, column) pairs."""
    data = np.frombuffer(gl.glReadPixels(0, 0, 16, 16, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE), np.uint8)
    return np.argwhere(data.reshape(16, 16, 4).any(axis=2)).tolist()


def _watched(name: str) -> Callable[[Any], list]:
    """What a call of ``name`` changes, read back."""

    def values(*pnames: int) -> Callable[[Any], list]:
        return lambda gl: [gl.glGetDoublev(p).reshape(-1).tolist() for p in pnames]

    if name.startswith(("glEvalCoord", "glEvalPoint", "glEvalMesh")):
        return lambda gl: [_pixels(gl), values(E.GL_CURRENT_COLOR)(gl)]
    if name.startswith(("glMap1", "glMap2")):
        return _map_state
    if name.startswith("glMapGrid"):
        return values(*_GRIDS)
    if name.startswith(("glVertex", "glRect", "glDraw", "glArrayElement", "glBegin", "glEnd")):
        if "Pointer" not in name and name != "glEndList":
            return lambda gl: [_pixels(gl), values(E.GL_CURRENT_COLOR)(gl)]
    prefixes = {
        "glColorMaterial": values(E.GL_COLOR_MATERIAL_FACE, E.GL_COLOR_MATERIAL_PARAMETER),
        "glColorMask": values(E.GL_COLOR_WRITEMASK),
        "glColor": values(E.GL_CURRENT_COLOR),
        "glNormal": values(E.GL_CURRENT_NORMAL),
        "glTexCoord": values(E.GL_CURRENT_TEXTURE_COORDS),
        "glMultiTexCoord": values(E.GL_CURRENT_TEXTURE_COORDS),
        "glActiveTexture": values(E.GL_ACTIVE_TEXTURE),
        "glClientActiveTexture": values(E.GL_CLIENT_ACTIVE_TEXTURE),
        "glEdgeFlag": values(E.GL_EDGE_FLAG),
        "glLightModel": values(
            E.GL_LIGHT_MODEL_AMBIENT, E.GL_LIGHT_MODEL_TWO_SIDE, E.GL_LIGHT_MODEL_LOCAL_VIEWER
        ),
        "glLight": lambda gl: [
            gl.glGetLightfv(gl.GL_LIGHT0, p).reshape(-1).tolist() for p in _LIGHT_PNAMES
        ],
        "glMaterial": lambda gl: [
            gl.glGetMaterialfv(gl.GL_FRONT, p).reshape(-1).tolist() for p in _MATERIAL_PNAMES
        ],
        "glClipPlane": lambda gl: gl.glGetClipPlane(gl.GL_CLIP_PLANE0).tolist(),
        "glCallList": lambda gl: [values(E.GL_CURRENT_COLOR, E.GL_LIST_BASE)(gl)],
        "glRasterPos": values(*_RASTER),
        "glIndexMask": values(E.GL_INDEX_WRITEMASK),
        "glIndex": values(E.GL_CURRENT_INDEX),
        "glClearIndex": values(E.GL_INDEX_CLEAR_VALUE),
        "glPixel": values(*_PIXEL_MODE),
        "glWindowPos": values(*_RASTER),
        "glBitmap": lambda gl: [_pixels(gl), values(*_RASTER)(gl)],
        "glCopyPixels": lambda gl: [_pixels(gl), values(*_RASTER)(gl)],
    }
    if name in _BUFFER_COMMANDS or name == "glGenBuffers":
        return _buffer_state
    if "Quer" in name:
        return lambda gl: [int(gl.glGetQueryiv(gl.GL_SAMPLES_PASSED, gl.GL_CURRENT_QUERY))]
    for prefix, read in prefixes.items():
        if name.startswith(prefix) and "Pointer" not in name:
            return read
    if "Pointer" in name or name == "glInterleavedArrays":
        return values(*_ARRAYS)
    if name.startswith(("glLoad", "glMult", "glRotate", "glTranslate", "glScale", "glMatrix")):
        return values(*_MATRICES)
    if name in ("glFrustum", "glOrtho", "glPushMatrix", "glPopMatrix"):
        return values(*_MATRICES)
    if name in ("glNewList", "glEndList", "glGenLists", "glDeleteLists", "glIsList"):
        return lambda gl: [bool(gl.glIsList(n)) for n in (1, 2)]
    return values(*_SETTINGS)


_GRIDS = (
    E.GL_MAP1_GRID_DOMAIN, E.GL_MAP1_GRID_SEGMENTS, E.GL_MAP2_GRID_DOMAIN, E.GL_MAP2_GRID_SEGMENTS
)  # fmt: skip


def _map_state(gl: Any) -> list:
    """The sampled maps' control points, orders and domains."""
    out = []
    for target in (E.GL_MAP1_VERTEX_3, E.GL_MAP2_VERTEX_3):
        for query in (E.GL_COEFF, E.GL_ORDER, E.GL_DOMAIN):
            values = np.full(32, -7.0, np.float32)
            gl.glGetMapfv(target, query, values)
            out.append(values.tolist())
    return out


def _buffer_state(gl: Any) -> list:
    """The array buffer binding, and the bound buffer's size, whether it is mapped, and its
    bytes when it is not."""
    name = int(gl.glGetIntegerv(gl.GL_ARRAY_BUFFER_BINDING))
    if not name:
        return [name]
    size = int(gl.glGetBufferParameteriv(gl.GL_ARRAY_BUFFER, gl.GL_BUFFER_SIZE))
    mapped = int(gl.glGetBufferParameteriv(gl.GL_ARRAY_BUFFER, gl.GL_BUFFER_MAPPED))
    data = [] if mapped else gl.glGetBufferSubData(gl.GL_ARRAY_BUFFER, 0, size).tolist()
    return [name, size, mapped, data]


def _restore(gl: Any) -> None:
    """Back to the state ``run_cases`` saved (its own push of every attribute and matrix),
    whatever a case pushed or popped, with no list and no error left."""
    if gl.glGetIntegerv(gl.GL_LIST_INDEX):
        gl.glEndList()  # a glEndList that raised
    while gl.glGetIntegerv(gl.GL_ATTRIB_STACK_DEPTH) > 1:
        gl.glPopAttrib()
    while gl.glGetIntegerv(gl.GL_CLIENT_ATTRIB_STACK_DEPTH) > 1:
        gl.glPopClientAttrib()
    for mode, depth in (
        (gl.GL_PROJECTION, gl.GL_PROJECTION_STACK_DEPTH),
        (gl.GL_MODELVIEW, gl.GL_MODELVIEW_STACK_DEPTH),
    ):
        gl.glMatrixMode(mode)
        while gl.glGetIntegerv(depth) > 1:
            gl.glPopMatrix()
        gl.glLoadIdentity()
    gl.glPopClientAttrib()
    gl.glPopAttrib()
    gl.glDeleteLists(1, 4)
    while gl.glGetError():
        pass


def run_cases(gl: Any, name: str) -> list:
    """Call ``name`` in each of its forms (``variants``), each from the context's first
    state: what the call returned or raised, then the state it changes."""
    read = _watched(name)
    results = []
    for _, args in variants(name):
        gl.glPushAttrib(gl.GL_ALL_ATTRIB_BITS)
        gl.glPushClientAttrib(gl.GL_CLIENT_ALL_ATTRIB_BITS)
        gl.glClear(gl.GL_COLOR_BUFFER_BIT)
        _setup(gl, name)
        outcome = _outcome(lambda a=args: getattr(gl, name)(*a))
        if name == "glMapBuffer" and outcome[0] == "returned" and outcome[1][1]:
            outcome[1][1] = "an address"  # (each process maps elsewhere)
        if name == "glGetString" and outcome[0] == "returned":
            outcome[1] = outcome[1][0]  # the vendor's name: bytes on both sides
        try:
            _teardown(gl, name)
        except Exception:  # noqa: BLE001 - PyOpenGL raises glEnd's error after a refused glBegin
            pass
        error = gl.glGetError()  # (and an error of the teardown's own)
        results.append([outcome, error, read(gl)])
        _restore(gl)
    return results
