"""GLError as PyOpenGL raises it, for a failing call of each module of glemu/api, against
PyOpenGL on Mesa: the code, the command that failed (the entry point called, by its GL name),
the argument tuples' values, the result, and the message.

PyOpenGL 4.0 and 3.1.10 raise the same for these: 4.0 names the codes itself
(GLError.ERROR_NAMES), 3.1 through GLU's gluErrorString, with the same strings; 4.0 checks
errors through GL_KHR_debug where the context has it, and still reads the code as 3.1 does
(the description is not the driver's message but for PyOpenGL_accelerate's C dispatch,
which glemu does not follow).

Where PyOpenGL cannot size an array for a pname or type (glGetFloatv(5), glColorPointer of
GL_BITMAP) it raises KeyError before calling the GL; glemu has the GL set GL_INVALID_ENUM
and raises it, as a program calling the C function sees."""

from __future__ import annotations

import re

import numpy as np
import pytest
from conftest import assert_same_observations
from conventions_calls import observe_error

import glemu
import glemu.GL as gl
from glemu.core import enums as E
from glemu.core.errors import GLError

_PLANE = (1.0, 2.0, 3.0, 4.0)

# Failing calls: (label, [(command, arguments), ...]); the GLError comes from the last but
# for the calls inside glBegin/glEnd, which PyOpenGL does not check: then glEnd raises it.
FAILING = {
    # api/attrib.py
    "glPopAttrib underflow": [("glPopAttrib", ())],
    "glPopClientAttrib underflow": [("glPopClientAttrib", ())],
    "glPushAttrib with an int more": [("glPushAttrib", (E.GL_ALL_ATTRIB_BITS,))] * 17,
    # api/buffers.py
    "glClear of a bad bit": [("glClear", (0x8000,))],
    "glPixelStorei alignment 3": [("glPixelStorei", (E.GL_PACK_ALIGNMENT, 3))],
    "glPixelStoref alignment 3": [("glPixelStoref", (E.GL_UNPACK_ALIGNMENT, 3.0))],
    "glReadPixels of doubles": [("glReadPixels", (0, 0, 2, 2, E.GL_RGBA, E.GL_DOUBLE))],
    "glClearColor inside glBegin": [
        ("glBegin", (E.GL_POINTS,)),
        ("glClearColor", (0.0, 0.0, 0.0, 1.0)),
        ("glEnd", ()),
    ],
    # api/clipping.py
    "glClipPlane of plane 8": [("glClipPlane", (E.GL_CLIP_PLANE0 + 8, _PLANE))],
    "glGetClipPlane of plane 8": [("glGetClipPlane", (E.GL_CLIP_PLANE0 + 8,))],
    # api/lighting.py
    "glLightf spot exponent 200": [("glLightf", (E.GL_LIGHT0, E.GL_SPOT_EXPONENT, 200.0))],
    "glLighti of light 8": [("glLighti", (E.GL_LIGHT0 + 8, E.GL_SPOT_CUTOFF, 45))],
    "glLightfv spot cutoff 100": [("glLightfv", (E.GL_LIGHT0, E.GL_SPOT_CUTOFF, (100.0,)))],
    "glLightiv of a bad pname": [("glLightiv", (E.GL_LIGHT0, E.GL_SHININESS, (1, 2, 3, 4)))],
    "glMaterialf shininess 500": [("glMaterialf", (E.GL_FRONT, E.GL_SHININESS, 500))],
    "glMateriali of a bad face": [("glMateriali", (E.GL_LEFT, E.GL_SHININESS, 1))],
    "glMaterialfv shininess 500": [("glMaterialfv", (E.GL_FRONT, E.GL_SHININESS, (500.0,)))],
    "glMaterialiv of a bad face": [("glMaterialiv", (E.GL_LEFT, E.GL_DIFFUSE, (1, 2, 3, 4)))],
    "glMaterial shininess 500": [("glMaterial", (E.GL_FRONT, E.GL_SHININESS, 500))],
    "glLight spot cutoff 100": [("glLight", (E.GL_LIGHT0, E.GL_SPOT_CUTOFF, 100))],
    "glLightModeli color control 5": [("glLightModeli", (E.GL_LIGHT_MODEL_COLOR_CONTROL, 5))],
    "glLightModelfv of a bad pname": [("glLightModelfv", (E.GL_SHININESS, (1.0,)))],
    "glColorMaterial of GL_SHININESS": [("glColorMaterial", (E.GL_FRONT, E.GL_SHININESS))],
    "glGetLightfv of light 8": [("glGetLightfv", (E.GL_LIGHT0 + 8, E.GL_POSITION))],
    "glGetMaterialiv of both faces": [("glGetMaterialiv", (E.GL_FRONT_AND_BACK, E.GL_DIFFUSE))],
    # api/lists.py
    "glNewList of list 0": [("glNewList", (0, E.GL_COMPILE))],
    "glNewList of a bad mode": [("glNewList", (1, E.GL_POINTS))],
    "glEndList outside a list": [("glEndList", ())],
    "glCallList of list 0": [("glCallList", (0,))],
    "glGenLists of -1": [("glGenLists", (-1,))],
    "glDeleteLists of -1": [("glDeleteLists", (1, -1))],
    "glCallLists of a bad type": [("glCallLists", (1, E.GL_POINTS, np.array([1], np.uint32)))],
    "glIsList inside glBegin": [("glBegin", (E.GL_LINES,)), ("glIsList", (1,)), ("glEnd", ())],
    # api/modes.py
    "glEnable of 5": [("glEnable", (5,))],
    "glDisable of 5 with an int more": [("glDisable", (5, 7))],
    "glIsEnabled of 5": [("glIsEnabled", (5,))],
    "glEnableClientState of 5": [("glEnableClientState", (5,))],
    "glCullFace of 5": [("glCullFace", (5,))],
    "glFrontFace of 5": [("glFrontFace", (5,))],
    "glShadeModel of 5": [("glShadeModel", (5,))],
    "glDepthFunc of 5": [("glDepthFunc", (5,))],
    "glHint of a bad target": [("glHint", (5, E.GL_NICEST))],
    # api/queries.py
    "glGetString of 5": [("glGetString", (5,))],
    "glGetError inside glBegin": [("glBegin", (E.GL_POINTS,)), ("glGetError", ()), ("glEnd", ())],
    # api/rasterization.py
    "glLineWidth 0": [("glLineWidth", (0.0,))],
    "glPointSize -1": [("glPointSize", (-1.0,))],
    "glPolygonMode of a bad mode": [("glPolygonMode", (E.GL_FRONT, 5))],
    "glScissor of width -1": [("glScissor", (0, 0, -1, 4))],
    "glPolygonStipple inside glBegin": [
        ("glBegin", (E.GL_POINTS,)),
        ("glPolygonStipple", (bytes(128),)),
        ("glEnd", ()),
    ],
    # api/transform.py
    "glMatrixMode of 5": [("glMatrixMode", (5,))],
    "glPopMatrix underflow": [("glPopMatrix", ())],
    "glPushMatrix overflow": [("glPushMatrix", ())] * 32,
    "glFrustum of zeros": [("glFrustum", (0.0, 0.0, 0.0, 0.0, 0.0, 0.0))],
    "glOrtho of a flat box": [("glOrtho", (-1.0, 1.0, 2.0, 2.0, -1.0, 1.0))],
    "glViewport of width -1": [("glViewport", (0, 0, -1, 4))],
    "glMultMatrixf inside glBegin": [
        ("glBegin", (E.GL_POINTS,)),
        ("glMultMatrixf", (tuple(float(v) for v in range(16)),)),
        ("glEnd", ()),
    ],
    "glRotatef inside glBegin": [
        ("glBegin", (E.GL_POINTS,)),
        ("glRotatef", (30.0, 0.0, 0.0, 1.0)),
        ("glEnd", ()),
    ],
    # api/vertex.py
    "glBegin of 99": [("glBegin", (99,)), ("glEnd", ())],
    "glEnd outside glBegin": [("glEnd", ())],
    "glRectf inside glBegin": [
        ("glBegin", (E.GL_POINTS,)),
        ("glRectf", (0.0, 0.0, 1.0, 1.0)),
        ("glEnd", ()),
    ],
    "glRectiv inside glBegin": [
        ("glBegin", (E.GL_POINTS,)),
        ("glRectiv", ((0, 0), (1, 1))),
        ("glEnd", ()),
    ],
    # api/arrays.py
    "glVertexPointer of size 5": [("glVertexPointer", (5, E.GL_FLOAT, 0, ((1.0, 2.0),)))],
    "glColorPointer of size 2": [("glColorPointer", (2, E.GL_FLOAT, 0, (1.0, 2.0)))],
    "glNormalPointer of stride -1": [("glNormalPointer", (E.GL_FLOAT, -1, (1.0, 2.0, 3.0)))],
    "glEdgeFlagPointer of stride -1": [("glEdgeFlagPointer", (-1, (1, 0)))],
    "glDrawArrays of mode 99": [("glDrawArrays", (99, 0, 1))],
    "glDrawElements of mode 99": [("glDrawElements", (99, 1, E.GL_UNSIGNED_INT, (0,)))],
    "glDrawElementsui of mode 99": [("glDrawElementsui", (99, (0,)))],
    "glInterleavedArrays of a bad format": [
        ("glInterleavedArrays", (5, 0, np.zeros(4, np.float32)))
    ],
}


def _message(error: GLError) -> str:
    """str(error), with the reprs of arrays (PyOpenGL's ctypes arrays, glemu's numpy ones:
    the same values, shown differently) left out, and so a tuple on one line (PyOpenGL puts
    a tuple one item to a line when its repr is 40 characters or more, which its arrays'
    long reprs make it)."""
    text = re.sub(
        r"<[^<>]* object at 0x[0-9a-f]+>|array\([^()]*\)|<cparam [^>]*>|c_float\([^()]*\)",
        "<array>",
        str(error),
    )
    # PyOpenGL's own constants show their names (a program's are glemu's or PyOpenGL's).
    text = re.sub(r"\bGL_[A-Z0-9_]+\b", lambda name: str(getattr(E, name.group())), text)
    return text.replace("(\n\t\t", "(").replace(",\n\t\t", ", ").replace(",\n\t)", ")")


def failing_call(gl, label: str) -> list:
    """The last call of FAILING[label]'s GLError, as plain values, and its message."""
    *before, last = FAILING[label]
    for name, args in before:
        getattr(gl, name)(*args)
    try:
        getattr(gl, last[0])(*last[1])
    except gl.GLError as error:
        # The description is filled in when the error is formatted.
        unformatted = error.description
        return [observe_error(error), unformatted, _message(error), repr(error), error.description]
    return ["no GLError"]


@pytest.fixture(scope="session")  # once, whatever the order (conftest.py)
def raised_on_mesa(mesa):
    labels = sorted(FAILING)
    raised = mesa.run_each("test_glerror:failing_call", [(label,) for label in labels])
    return dict(zip(labels, raised, strict=True))


@pytest.mark.parametrize("label", sorted(FAILING))
def test_glerror_as_pyopengl_raises_it(raised_on_mesa, label):
    glemu.Context(16, 16).make_current()
    assert_same_observations(failing_call(gl, label), raised_on_mesa[label], label)


def test_glerror_message_is_pyopengl_4s():
    """The form PyOpenGL 4.0 prints (and 3.1: the same code): each field set, one to a line,
    a long tuple one item to a line."""
    error = GLError(1280, None, (1028, 4609, 500), gl.glMaterialf)
    assert error.description is None
    assert str(error) == (
        "GLError(\n\terr = 1280,\n\tdescription = b'invalid enumerant',\n"
        "\tbaseOperation = glMaterialf,\n\tcArguments = (1028, 4609, 500)\n)"
    )
    assert error.description == b"invalid enumerant"
    assert (
        repr(error)
        == "GLError( err=1280, description = b'invalid enumerant', baseOperation = glMaterialf )"
    )
    values = (3.25, 4.25, 5.25, 6.25, 7.25, 8.25)
    wrapped = GLError(1281, None, (1, 2, values), gl.glLightfv, (1,), (2,))
    assert f"\tcArguments = (\n\t\t1,\n\t\t2,\n\t\t{values},\n\t)" in str(wrapped)
    assert GLError(1285).args == (1285, None)
