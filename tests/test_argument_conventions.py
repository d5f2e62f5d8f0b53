"""PyOpenGL's argument conventions in every entry point glemu implements, against PyOpenGL on
Mesa: each call of tests/conventions_calls.py (an argument more, one fewer, numpy scalars in
every position, each array as a list, tuple, short or long one, numpy array of another type,
ctypes array, ...) is made on both, and what it returned or raised, the GL error and the
state it changes must be the same. PyOpenGL is the one installed (4.0 on CI; the suite runs
under 3.1.10 too), and where 3.1 differs glemu does as 4.0 does (below)."""

from __future__ import annotations

import ctypes

import numpy as np
import pytest
from conftest import assert_matches_mesa, assert_same_observations
from conventions_calls import SAMPLES, run_cases, variants
from reference_pyopengl import is_3

import glemu
import glemu.GL as gl
from glemu.core.enums import COMMANDS
from glemu.core.errors import NullFunctionError

# Where glemu does not do what PyOpenGL does, and why.
KNOWN_DIFFERENCES = {
    # A number where client memory is expected: PyOpenGL makes a ctypes number of it, which
    # its pointer conversion refuses for the 8- and 16-bit types only (ArgumentError or
    # TypeError); glemu takes it as one element, as PyOpenGL does for the others.
    ("glEdgeFlagPointer", "argument 1 as scalar"): "a number as a byte pointer",
    ("glEdgeFlagPointerb", "argument 0 as scalar"): "a number as a byte pointer",
    ("glIndexPointers", "argument 0 as scalar"): "a number as a short pointer",
    ("glIndexPointerub", "argument 0 as scalar"): "a number as a byte pointer",
    ("glDrawElementsub", "argument 1 as scalar"): "a number as a byte pointer",
    ("glDrawElementsus", "argument 1 as scalar"): "a number as a short pointer",
    ("glPixelMapusv", "argument 2 as scalar"): "a number as a short pointer",
    ("glGetPixelMapusv", "extra int"): "a number as a short pointer",
    # PyOpenGL 4.0 refuses the ctypes array numpy makes (np.ctypeslib.as_ctypes) of floats
    # for the names (ValueError) where it takes one made by ctypes; glemu reads its memory.
    ("glDeleteBuffers", "argument 1 as ctypes array"): "a numpy-made ctypes float array",
    ("glDeleteQueries", "argument 1 as ctypes array"): "a numpy-made ctypes float array",
}
# What PyOpenGL 4.0 changed from 3.1.10, where glemu does as 4.0 does (each checked on glemu
# alone below): under 3.1 these entry points are not compared.
PYOPENGL_31_CHANGES = {
    # 3.1 passes GL_BYTE, which these arrays do not take (GL_INVALID_ENUM); 4.0 widens the
    # bytes to GL_INT.
    "glIndexPointerb": "GL_INT, not GL_BYTE",
    "glTexCoordPointerb": "GL_INT, not GL_BYTE",
    # 3.1 converts the flags to GLushort (two bytes each, read by the GL as two flags).
    "glEdgeFlagPointer": "GLboolean bytes, not GLushort",
    # 3.1's wrapper fails without an array to read into.
    "glGetPolygonStipple": "an array of its own",
    "glGetPolygonStippleub": "an array of its own",
    # glDeleteTextures(textures, n): 4.0 takes the second argument as the count and refuses
    # a tuple before it (TypeError); 3.1 passes it to ctypes as the array (ArgumentError).
    "glDeleteTextures": "an extra argument as the count, not the array",
    # 3.1's (OpenGL/GL/pointers.py) returns the array last given for the pointer, or a
    # c_void_p; 4.0's returns the pointer as a numpy uint64 (not measured under 3.1).
    "glGetPointerv": "a numpy uint64, not the array given or a c_void_p",
    # 3.1's wrapper calls glget.glGetTexLevelParameteriv, which 3.1 lacks: AttributeError.
    "glGetCompressedTexImage": "the image's bytes, not an AttributeError",
}


@pytest.fixture(scope="session")  # once, whatever the order (conftest.py)
def observations(mesa):
    """Each sampled entry point's calls on Mesa and on glemu (Mesa's worker works while
    glemu does)."""
    names = sorted(SAMPLES)
    mesa.submit_run_each("conventions_calls:run_cases", [(name,) for name in names])
    ours = {}
    for name in names:
        glemu.Context(16, 16).make_current()
        ours[name] = run_cases(gl, name)
    theirs = dict(zip(names, mesa.collect(), strict=True))
    return ours, theirs, is_3(mesa)


def test_every_entry_point_glemu_implements_is_sampled():
    implemented = {n for n in dir(gl) if n.startswith("gl") and callable(getattr(gl, n))}
    implemented = {n for n in implemented if getattr(gl, n)}
    assert implemented == set(SAMPLES)


@pytest.mark.parametrize("name", sorted(SAMPLES))
def test_entry_point_takes_what_pyopengl_takes(observations, name):
    ours, theirs, version_3 = observations
    if version_3 and name in PYOPENGL_31_CHANGES:
        pytest.skip(
            f"PyOpenGL 3.1 differs from 4.0, which glemu follows: {name} takes "
            f"{PYOPENGL_31_CHANGES[name]}"
        )
    for (variant, _), a, b in zip(variants(name), ours[name], theirs[name], strict=True):
        if (name, variant) in KNOWN_DIFFERENCES:  # PyOpenGL 4.0's; under 3.1 not compared
            assert version_3 or a != b, f"{name} {variant}: now as PyOpenGL; drop it"
            continue
        assert_same_observations(a, b, f"{name}({variant})")


# -- short arrays: drawn as Mesa draws them ----------------------------------------------


def short_light_and_material_arrays(gl) -> None:
    """A lit quad whose light position, material and light model ambient are given one value
    short: the GL reads a zero for each (a directional light, an alpha of zero)."""
    gl.glClearColor(0, 0, 0, 1)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT)
    gl.glEnable(gl.GL_LIGHTING)
    gl.glEnable(gl.GL_LIGHT0)
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, (0.3, 0.4, 1.0))  # w read as 0
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_SPOT_DIRECTION, [0.0, 0.0])
    gl.glMaterialfv(gl.GL_FRONT, gl.GL_DIFFUSE, (0.9, 0.5, 0.2))
    gl.glMaterialfv(gl.GL_FRONT, gl.GL_SPECULAR, [1.0, 1.0])
    gl.glMaterial(gl.GL_FRONT, gl.GL_SHININESS, 20)
    gl.glLightModelfv(gl.GL_LIGHT_MODEL_AMBIENT, (0.3, 0.1))
    gl.glBegin(gl.GL_QUADS)
    for x, y in ((-0.8, -0.8), (0.8, -0.8), (0.8, 0.8), (-0.8, 0.8)):
        gl.glNormal3f(x, y, 1.0)
        gl.glVertex2f(x, y)
    gl.glEnd()


def test_short_arrays_draw_as_on_mesa(mesa):
    assert_matches_mesa(mesa, "test_argument_conventions:short_light_and_material_arrays", 32, 32)


# -- PyOpenGL's own names ----------------------------------------------------------------


def pyopengl_names(gl) -> list:
    """The names PyOpenGL's OpenGL.GL defines beyond the commands it declares: its
    suffix-less aliases and typed forms, with the name of what each calls."""
    import importlib
    import pkgutil
    import re

    import OpenGL.raw.GL.VERSION as versions

    declared = set()
    for module in [
        f"OpenGL.raw.GL.VERSION.{m.name}" for m in pkgutil.iter_modules(versions.__path__)
    ]:
        declared |= set(vars(importlib.import_module(module)))
    declared |= set(vars(importlib.import_module("OpenGL.raw.GL.ARB.imaging")))
    return sorted(
        (name, getattr(getattr(gl, name), "__name__", name))
        for name in vars(gl)
        if name.startswith("gl")
        and name not in declared
        and not name.startswith("glInit")
        and not re.search("[A-Z]{2,}$", name)  # extensions' commands (KHR debug output)
        and callable(getattr(gl, name))
    )


def test_pyopengl_names_are_glemu_names(mesa):
    """Each of PyOpenGL's names is glemu's: working where glemu implements what it calls (and
    then in the table above), else false and raising NullFunctionError; and glemu has no name
    of its own that PyOpenGL lacks."""
    theirs = mesa.run("test_argument_conventions:pyopengl_names")
    assert {"glMaterial", "glLight", "glColor", "glVertex", "glRasterPos"} <= {n for n, _ in theirs}
    for name, target in theirs:
        ours = getattr(gl, name)
        if name in SAMPLES:
            assert ours, name
            continue
        assert not ours and not getattr(gl, target), (name, target)
        with pytest.raises(NullFunctionError, match=name):
            ours()
    own = {n for n in dir(gl) if n.startswith("gl") and n not in COMMANDS}
    assert own <= {n for n, _ in theirs}


def test_material_and_light_aliases_dispatch_as_pyopengl(context):
    gl.glMaterial(gl.GL_FRONT, gl.GL_DIFFUSE, (0.25, 0.5, 0.75, 1.0))  # one array: glMaterialfv
    gl.glMaterial(gl.GL_FRONT, gl.GL_SHININESS, 20)  # one value: glMaterialfv of it
    gl.glMaterial(gl.GL_BACK, gl.GL_SHININESS, 30, 7)  # more: glMaterialf, the 7 passed on
    gl.glLight(gl.GL_LIGHT0, gl.GL_SPOT_CUTOFF, 45)  # glLightfv
    assert gl.glGetMaterialfv(gl.GL_FRONT, gl.GL_DIFFUSE).tolist() == [0.25, 0.5, 0.75, 1.0]
    assert gl.glGetMaterialfv(gl.GL_FRONT, gl.GL_SHININESS) == 20
    assert gl.glGetMaterialfv(gl.GL_BACK, gl.GL_SHININESS) == 30
    assert gl.glGetLightfv(gl.GL_LIGHT0, gl.GL_SPOT_CUTOFF) == 45
    with pytest.raises(ctypes.ArgumentError):
        gl.glMaterial(
            gl.GL_FRONT, gl.GL_DIFFUSE, 1.0, 0.0, 0.0, 1.0
        )  # glMaterialf(..., 1.0, 0.0, ...)


@pytest.fixture
def context():
    ctx = glemu.Context(8, 8)
    ctx.make_current()
    return ctx


# -- where PyOpenGL 3.1 differs: glemu does as 4.0 ----------------------------------------


def test_byte_pointers_widen_to_int_as_pyopengl_4(context):
    """glVertexPointerb, glTexCoordPointerb and glIndexPointerb pass GL_INT (3.1: GL_BYTE,
    an error for these arrays)."""
    for name, kind in (
        ("glVertexPointerb", gl.GL_VERTEX_ARRAY_TYPE),
        ("glTexCoordPointerb", gl.GL_TEXTURE_COORD_ARRAY_TYPE),
        ("glIndexPointerb", gl.GL_INDEX_ARRAY_TYPE),
    ):
        returned = getattr(gl, name)([[1, 2], [3, 4]])
        assert returned.dtype == np.int32 and gl.glGetIntegerv(kind) == gl.GL_INT, name


def test_edge_flag_pointer_keeps_bytes_as_pyopengl_4(context):
    """glEdgeFlagPointer's array is GLboolean (3.1 made GLushorts of it)."""
    assert gl.glEdgeFlagPointer(0, [0, 1, 1]).dtype == np.uint8
    assert gl.glEdgeFlagPointerb([0, 1, 1]).dtype == np.int8


def test_delete_textures_takes_a_second_argument_as_the_count_as_pyopengl_4(context):
    """glDeleteTextures((3,), 7): PyOpenGL 4.0 compares the count with the array it was given
    first (a TypeError), where 3.1 handed the 7 to ctypes as the array (ArgumentError)."""
    with pytest.raises(TypeError):  # (ctypes.ArgumentError is not a TypeError)
        gl.glDeleteTextures((3,), 7)


def test_pointer_query_returns_a_number_as_pyopengl_4(context):
    """glGetPointerv gives the pointer as a numpy uint64 (3.1: the array given, or a
    c_void_p): an offset into the buffer bound when it was given, here."""
    gl.glBindBuffer(gl.GL_ARRAY_BUFFER, 1)
    gl.glVertexPointer(3, gl.GL_FLOAT, 0, 12)
    pointer = gl.glGetPointerv(gl.GL_VERTEX_ARRAY_POINTER)
    assert type(pointer) is np.uint64 and pointer == 12


def test_polygon_stipple_query_makes_its_array_as_pyopengl_4(context):
    pattern = gl.glGetPolygonStipple()
    assert pattern.dtype == np.uint8 and pattern.size == 128 and (pattern == 255).all()
