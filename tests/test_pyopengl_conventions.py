"""The PyOpenGL conventions legacy programs rely on, as glemu.GL offers them."""

from __future__ import annotations

import ctypes

import numpy as np
import pytest

import glemu
import glemu.GL as gl
from glemu.core.errors import GLError, NullFunctionError


@pytest.fixture
def context():
    ctx = glemu.Context(8, 8)
    ctx.make_current()
    return ctx


def current_color():
    return gl.glGetFloatv(gl.GL_CURRENT_COLOR).tolist()


@pytest.mark.parametrize(
    "call",
    [
        lambda: gl.glColor3fv([0.25, 0.5, 0.75]),
        lambda: gl.glColor3fv((0.25, 0.5, 0.75)),
        lambda: gl.glColor3fv(np.array([0.25, 0.5, 0.75], np.float32)),
        lambda: gl.glColor3fv((ctypes.c_float * 3)(0.25, 0.5, 0.75)),
        lambda: gl.glColor3fv(gl.GLfloat_3(0.25, 0.5, 0.75)),
        lambda: gl.glColor(0.25, 0.5, 0.75),
        lambda: gl.glColor((0.25, 0.5, 0.75)),
        lambda: gl.glColor4f(0.25, 0.5, 0.75, 1.0),
        lambda: gl.glColor3d(np.float64(0.25), np.float32(0.5), 0.75),
    ],
)
def test_argument_forms(context, call):
    call()
    assert current_color() == [0.25, 0.5, 0.75, 1.0]


def test_suffixless_aliases(context):
    gl.glTranslate(1, 2, 3)
    gl.glRotate(90, 0, 0, 1)
    gl.glScale(2, 2, 2)
    expected = np.array([[0, 2, 0, 0], [-2, 0, 0, 0], [0, 0, 2, 0], [1, 2, 3, 1]], dtype=np.float64)
    assert np.allclose(gl.glGetDoublev(gl.GL_MODELVIEW_MATRIX), expected, atol=1e-6)
    gl.glNormal(0.0, 1.0, 0.0)
    assert gl.glGetFloatv(gl.GL_CURRENT_NORMAL).tolist() == [0.0, 1.0, 0.0]
    gl.glTexCoord(0.5, 0.25)
    assert gl.glGetFloatv(gl.GL_CURRENT_TEXTURE_COORDS).tolist() == [0.5, 0.25, 0.0, 1.0]


def test_matrix_round_trip_through_pyopengl_shapes(context):
    gl.glRotatef(30, 1, 2, 3)
    gl.glTranslatef(4, 5, 6)
    matrix = gl.glGetFloatv(gl.GL_MODELVIEW_MATRIX)
    assert matrix.shape == (4, 4) and matrix.dtype == np.float32
    gl.glLoadIdentity()
    gl.glLoadMatrixf(matrix)
    assert np.array_equal(gl.glGetFloatv(gl.GL_MODELVIEW_MATRIX), matrix)
    gl.glLoadMatrixd(matrix.reshape(-1).tolist())
    assert np.array_equal(gl.glGetFloatv(gl.GL_MODELVIEW_MATRIX), matrix)


def test_glerror_carries_code_and_operation(context):
    with pytest.raises(GLError) as caught:
        gl.glMatrixMode(gl.GL_LIGHTING)
    assert caught.value.err == gl.GL_INVALID_ENUM
    assert caught.value.baseOperation.__name__ == "glMatrixMode"
    assert caught.value.cArguments == (gl.GL_LIGHTING,)
    assert caught.value.description is None  # until formatted, as PyOpenGL's
    assert "description = b'invalid enumerant'" in str(caught.value)
    assert caught.value.description == b"invalid enumerant"
    assert gl.glGetError() == gl.GL_NO_ERROR  # the raise consumed the error
    assert gl.GLError is GLError


def test_error_checking_off_leaves_errors_in_the_flag(context):
    from glemu.api.command import Settings

    Settings.error_checking = False
    try:
        gl.glMatrixMode(gl.GL_LIGHTING)  # recorded
        gl.glPopMatrix()  # a second error is not recorded over the first
        assert gl.glGetError() == gl.GL_INVALID_ENUM
        assert gl.glGetError() == gl.GL_NO_ERROR
    finally:
        Settings.error_checking = True


def test_unimplemented_commands_are_false_and_name_themselves(context):
    import glemu.GLUT as glut

    assert not glut.glutEnterGameMode
    assert bool(gl.glVertex3f) and bool(gl.glDrawElements) and bool(gl.glEvalCoord1f)
    with pytest.raises(NullFunctionError, match="glutEnterGameMode"):
        glut.glutEnterGameMode()


def test_every_gl1_command_is_present_by_name():
    from glemu.core.enums import COMMANDS

    missing = [name for name in COMMANDS if not getattr(gl, name, None)]  # (a stand-in: false)
    assert missing == []
    assert len(COMMANDS) > 400


def test_commands_act_on_the_current_context():
    first, second = glemu.Context(4, 4), glemu.Context(4, 4)
    first.make_current()
    gl.glClearColor(1, 0, 0, 1)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT)
    second.make_current()
    gl.glClearColor(0, 0, 1, 1)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT)
    assert first.read_rgb()[0, 0].tolist() == [255, 0, 0]
    assert second.read_rgb()[0, 0].tolist() == [0, 0, 255]
    assert glemu.current_context() is second


def test_types_of_results(context):
    assert isinstance(gl.glGenLists(1), int)
    assert isinstance(gl.glGetString(gl.GL_VERSION), bytes)
    assert gl.glGetString(gl.GL_VERSION).startswith(b"1.5 ")
    assert isinstance(gl.glIsEnabled(gl.GL_DEPTH_TEST), int)
    assert isinstance(gl.glReadPixels(0, 0, 2, 2, gl.GL_RGB, gl.GL_UNSIGNED_BYTE), bytes)
    assert gl.glReadPixels(0, 0, 2, 3, gl.GL_RGBA, gl.GL_FLOAT).shape == (2, 3, 4)


def test_read_pixels_honours_pack_alignment_when_given_an_array(context):
    gl.glClearColor(1, 0.5, 0, 1)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT)
    gl.glPixelStorei(gl.GL_PACK_ALIGNMENT, 4)
    target = np.full(3 * 8, 9, np.uint8)  # rows of 3 RGB pixels: 9 bytes padded to 12
    gl.glReadPixels(0, 0, 3, 2, gl.GL_RGB, gl.GL_UNSIGNED_BYTE, target)
    row = [255, 128, 0] * 3
    # The padding is left as it was, as Mesa 22.3 leaves it (measured through PyOpenGL).
    assert target[:24].tolist() == row + [9, 9, 9] + row + [9, 9, 9]
    assert gl.glGetIntegerv(gl.GL_PACK_ALIGNMENT) == 4


def test_save_png_and_read_rgb(context, tmp_path):
    from PIL import Image

    gl.glClearColor(0, 1, 0, 1)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT)
    path = context.save_png(tmp_path / "out.png")
    image = np.asarray(Image.open(path))
    assert image.shape == (8, 8, 3) and image[0, 0].tolist() == [0, 255, 0]
    assert context.read_rgb().shape == (8, 8, 3)


@pytest.mark.parametrize("suffix", ["s", "i", "f", "d"])
@pytest.mark.parametrize("size", [2, 3, 4])
def test_every_glvertex_form_gives_the_same_vertex(context, size, suffix):
    """glVertex{2,3,4}{s,i,f,d}[v] all fill (x, y, z, w) with z = 0, w = 1 as needed."""
    from glemu.vertex.batch import VertexBatch

    values = (3, -2, 5, 2)[:size]
    expected = list(values) + [0.0, 1.0][size - 2 :] if size < 4 else list(values)
    for form in (f"glVertex{size}{suffix}", f"glVertex{size}{suffix}v"):
        batch = VertexBatch()
        context.vertex_sink = batch
        function = getattr(gl, form)
        function(values) if form.endswith("v") else function(*values)
        context.vertex_sink = None
        assert batch.resolve(context.current_values()).positions.tolist() == [expected], form


def test_a_context_without_a_depth_buffer():
    """GL 2.1 section 4.1.5: with no depth buffer the depth test always passes and writes
    nothing; GL_DEPTH_BITS is 0 and reading depth is GL_INVALID_OPERATION."""
    ctx = glemu.Context(8, 8, depth_buffer=False)
    ctx.make_current()
    assert gl.glGetIntegerv(gl.GL_DEPTH_BITS) == 0
    gl.glEnable(gl.GL_DEPTH_TEST)
    gl.glDepthFunc(gl.GL_NEVER)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)
    gl.glBegin(gl.GL_TRIANGLES)
    gl.glColor3f(1, 0, 0)
    for x, y in ((-1, -1), (1, -1), (-1, 1)):
        gl.glVertex2f(x, y)
    gl.glEnd()
    assert ctx.read_rgb()[7, 0].tolist() == [255, 0, 0]  # drawn although GL_NEVER
    with pytest.raises(GLError) as caught:
        gl.glReadPixels(0, 0, 1, 1, gl.GL_DEPTH_COMPONENT, gl.GL_FLOAT)
    assert caught.value.err == gl.GL_INVALID_OPERATION
