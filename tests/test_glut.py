"""glemu.GLUT: freeglut's shapes vertex by vertex against real freeglut, and GLUT's window,
callback and main-loop semantics, offscreen."""

from __future__ import annotations

import json
import subprocess
import sys
import time

import numpy as np
import pytest
from freeglut_shapes import SHAPES, STATIC

import glemu.GL as gl
import glemu.GLUT as glut
from glemu.core.errors import NullFunctionError
from glemu.GLUT import _shapes

# -- the shapes against freeglut -----------------------------------------------------------


@pytest.fixture
def session():
    """A fresh GLUT session with one window, as a program has after glutCreateWindow."""
    glut.SESSION.reset()
    glut.glutInit(["test"])
    glut.glutInitWindowSize(32, 32)
    glut.glutCreateWindow("test")
    yield glut.SESSION
    glut.SESSION.reset()


def drawn_meshes(monkeypatch, function: str, args: tuple) -> list[_shapes.Mesh]:
    """The meshes glemu.GLUT's shape function hands to GL."""
    meshes: list[_shapes.Mesh] = []
    monkeypatch.setattr(_shapes, "draw", meshes.append)
    getattr(glut, function)(*args)
    return meshes


def primitives(mesh: _shapes.Mesh) -> dict[str, tuple[np.ndarray, np.ndarray]]:
    """Triangles and line segments in the order GL assembles them from the mesh's draws:
    kind -> (positions, normals), P x corners x 3."""
    found: dict[str, list[np.ndarray]] = {"tri": [], "line": []}
    for part in mesh.parts:
        mode = part[0]
        index = np.arange(part[1], part[1] + part[2]) if len(part) == 3 else part[1]
        index = index.astype(np.int64)
        n = len(index)
        if mode == _shapes.TRIANGLES:
            found["tri"].append(index.reshape(-1, 3))
        elif mode == _shapes.TRIANGLE_STRIP:
            k = np.arange(n - 2)
            odd = k % 2
            found["tri"].append(np.stack([index[k + odd], index[k + 1 - odd], index[k + 2]], 1))
        elif mode == _shapes.LINES:
            found["line"].append(index.reshape(-1, 2))
        else:
            ends = np.append(index, index[0]) if mode == _shapes.LINE_LOOP else index
            found["line"].append(np.stack([ends[:-1], ends[1:]], axis=1))
    return {
        kind: (mesh.vertices[np.concatenate(rows)], mesh.normals[np.concatenate(rows)])
        for kind, rows in found.items()
        if rows
    }


def matched(ours: np.ndarray, theirs: np.ndarray) -> np.ndarray:
    """For each primitive, the rotation of our corners that best matches theirs (Mesa may
    start a triangle at another corner; the winding and the order must be the same)."""
    corners = ours.shape[1]
    errors = np.stack(
        [np.abs(np.roll(ours, r, axis=1) - theirs).max(axis=(1, 2)) for r in range(corners)]
    )
    return errors.argmin(axis=0)


@pytest.mark.parametrize("label,function,args", SHAPES, ids=[s[0] for s in SHAPES])
def test_shape_primitives_match_freeglut(freeglut, monkeypatch, label, function, args):
    """Every triangle and line of the shape, in freeglut's order and winding, at the same
    object-space positions with the same normals (to float32 rounding through Mesa)."""
    monkeypatch.setattr(glut.SESSION, "initialized", True)  # as after glutInit
    meshes = drawn_meshes(monkeypatch, function, args)
    assert len(meshes) == 1
    ours = primitives(meshes[0])
    kinds = {key.split("/")[1][:-4] for key in freeglut if key.startswith(f"{label}/")}
    kinds &= {"tri", "line"}
    assert kinds == set(ours), f"{label}: primitive kinds {sorted(ours)} != {sorted(kinds)}"
    for kind in kinds:
        positions, normals = ours[kind]
        theirs = freeglut[f"{label}/{kind}_pos"], freeglut[f"{label}/{kind}_normal"]
        assert positions.shape == theirs[0].shape, f"{label}: {positions.shape} primitives"
        rotation = matched(positions.astype(np.float64), theirs[0])
        if kind == "line":
            assert not rotation.any(), f"{label}: a line runs the other way"
        turned = np.arange(positions.shape[1])
        order = (turned[None, :] - rotation[:, None]) % positions.shape[1]
        pick = np.arange(len(positions))[:, None]
        position_error = np.abs(positions[pick, order] - theirs[0]).max()
        normal_error = np.abs(normals[pick, order] - theirs[1]).max()
        print(f"{label} {kind}: {len(positions)}, position error {position_error:.1e}, "
              f"normal error {normal_error:.1e}")  # fmt: skip
        assert position_error < 1e-5 and normal_error < 1e-5


@pytest.mark.parametrize("label", sorted(STATIC))
def test_shape_arrays_equal_freeglut_bit_for_bit(freeglut, monkeypatch, label):
    """The arrays freeglut keeps (polyhedra, teapot) are ours float for float: same float32
    arithmetic in the same order, and the teapot's normals kept from the first size."""
    monkeypatch.setattr(glut.SESSION, "initialized", True)  # as after glutInit
    # The teapots' kept normals start empty, as in the probe's fresh freeglut process (a
    # teapot drawn earlier by another test would have fixed them at its own size).
    for name, n in (
        ("_SOLID_TEAPOT", _shapes.SOLID_SUBDIVISIONS),
        ("_WIRE_TEAPOT", _shapes.WIRE_SUBDIVISIONS),
    ):
        monkeypatch.setattr(_shapes, name, _shapes.TeapotCache(n))
    for prior_label, function, args in SHAPES:  # the sizes drawn before, as the probe drew
        meshes = drawn_meshes(monkeypatch, function, args)
        if prior_label == label:
            break
    mesh = meshes[0]
    assert np.array_equal(mesh.vertices, freeglut[f"{label}/vertices"])
    assert np.array_equal(mesh.normals, freeglut[f"{label}/normals"])


def test_teapot_keeps_the_normals_of_its_first_size():
    cache = _shapes.TeapotCache(_shapes.SOLID_SUBDIVISIONS)
    _, first = cache.arrays(1.0)
    vertices, normals = cache.arrays(0.6)
    assert normals is first
    assert np.array_equal(vertices, _shapes.teapot_arrays(0.6, 8)[0])
    assert not np.array_equal(normals, _shapes.teapot_arrays(0.6, 8)[1])


def test_shapes_take_numbers_only(session):
    with pytest.raises(TypeError, match=r"glutSolidSphere: radius must be a number, not str"):
        glut.glutSolidSphere("big", 10, 10)
    with pytest.raises(TypeError, match=r"glutSolidTorus: sides must be an integer"):
        glut.glutSolidTorus(0.1, 1.0, 2.5j, 8)
    with pytest.raises(TypeError, match=r"glutSolidCone takes 4 arguments"):
        glut.glutSolidCone(1, 2, 3)


def test_shapes_need_glut_init():
    glut.SESSION.reset()
    with pytest.raises(glut.GLUTError, match="glutSolidCube.*without first calling 'glutInit'"):
        glut.glutSolidCube(1.0)


def test_degenerate_subdivisions_draw_nothing(session, monkeypatch):
    for function, args in (
        ("glutSolidSphere", (1.0, 0, 5)),
        ("glutSolidSphere", (1.0, 5, 1)),
        ("glutSolidCone", (1.0, 1.0, 5, 0)),
        ("glutSolidTorus", (0.2, 1.0, 1, 5)),
        ("glutSolidSierpinskiSponge", (-1, (0, 0, 0), 1.0)),
    ):
        assert drawn_meshes(monkeypatch, function, args) == []


def test_shapes_leave_the_client_arrays_disabled(session):
    gl.glEnableClientState(gl.GL_VERTEX_ARRAY)  # freeglut disables them, whatever they were
    glut.glutSolidIcosahedron()
    glut.glutSolidTeapot(0.5)
    for array in (gl.GL_VERTEX_ARRAY, gl.GL_NORMAL_ARRAY, gl.GL_TEXTURE_COORD_ARRAY):
        assert not gl.glIsEnabled(array)


# -- windows, callbacks and the main loop ------------------------------------------------


def run_main_loop(policy: glut.Policy) -> glut.ProgramStopped | SystemExit | None:
    glut.SESSION.policy = policy
    try:
        glut.glutMainLoop()
    except (glut.ProgramStopped, SystemExit) as stop:
        return stop
    finally:
        glut.SESSION.policy = glut.Policy()
    return None


def test_reshape_comes_before_the_first_display_then_idle_drives_frames(session):
    events = []
    glut.glutReshapeFunc(lambda w, h: events.append(("reshape", w, h)))
    glut.glutVisibilityFunc(lambda state: events.append(("visible", state)))

    def display():
        events.append(("display",))
        glut.glutSwapBuffers()

    glut.glutDisplayFunc(display)
    glut.glutIdleFunc(lambda: (events.append(("idle",)), glut.glutPostRedisplay()))
    frames = []
    stop = run_main_loop(glut.Policy(3, lambda window, n: frames.append((window.id, n))))
    assert isinstance(stop, glut.ProgramStopped) and stop.status == 0
    assert events == [
        ("reshape", 32, 32),
        ("visible", glut.GLUT_VISIBLE),
        ("display",),
        ("idle",),
        ("display",),
        ("idle",),
        ("display",),
    ]
    assert frames == [(1, 1), (1, 2), (1, 3)]


def test_timers_run_in_program_time_without_waiting(session):
    seen = []

    def tick(value):
        seen.append((value, glut.glutGet(glut.GLUT_ELAPSED_TIME)))
        glut.glutPostRedisplay()
        glut.glutTimerFunc(1000, tick, value + 1)

    glut.glutDisplayFunc(glut.glutSwapBuffers)
    glut.glutTimerFunc(1000, tick, 0)
    start = time.monotonic()
    run_main_loop(glut.Policy(4))
    assert time.monotonic() - start < 2.0  # three seconds of program time
    assert [value for value, _ in seen] == [0, 1, 2]
    assert all(1000 * (v + 1) <= ms < 1000 * (v + 1) + 500 for v, ms in seen)


def test_a_loop_without_frames_is_stopped(session):
    glut.glutDisplayFunc(lambda: None)  # never swaps
    glut.glutIdleFunc(glut.glutPostRedisplay)
    stop = run_main_loop(glut.Policy(1, max_frame_time=0.5))
    assert isinstance(stop, glut.ProgramStopped) and stop.status == 1
    assert "frame 1 did not end within 0.5 s of program time" in stop.message


def test_waiting_for_input_that_never_comes_is_stopped(session):
    glut.glutDisplayFunc(glut.glutSwapBuffers)
    stop = run_main_loop(glut.Policy(2))
    assert isinstance(stop, glut.ProgramStopped) and stop.status == 1
    assert "waits for input" in stop.message and "after 1 frame(s) of the 2" in stop.message


def test_scripted_keys_come_between_frames(session):
    keys = []
    glut.glutDisplayFunc(glut.glutSwapBuffers)
    glut.glutKeyboardFunc(lambda k, x, y: (keys.append(k), glut.glutPostRedisplay()))
    glut.glutKeyboardUpFunc(lambda k, x, y: keys.append(("up", k)))
    glut.glutSpecialFunc(lambda k, x, y: (keys.append(k), glut.glutPostRedisplay()))
    frames = []
    policy = glut.Policy(
        3,
        lambda window, n: frames.append((n, list(keys))),
        [glut.KeyEvent(key=b"a"), glut.KeyEvent(special=glut.GLUT_KEY_F1)],
    )
    run_main_loop(policy)
    assert frames == [(1, []), (2, [b"a", ("up", b"a")]), (3, [b"a", ("up", b"a"), 1])]


def test_leave_main_loop_exits_or_returns_as_freeglut(session):
    closed = []
    glut.glutDisplayFunc(lambda: (glut.glutSwapBuffers(), glut.glutLeaveMainLoop()))
    glut.glutCloseFunc(lambda: closed.append(glut.glutGetWindow()))
    stop = run_main_loop(glut.Policy(5))
    assert isinstance(stop, SystemExit) and stop.code == 0  # freeglut exits by default
    # fgDeinitialize destroyed the window (its close callback ran) and GLUT with it
    assert closed == [1] and glut.glutGet(glut.GLUT_INIT_STATE) == 0
    glut.glutInit()
    glut.glutCreateWindow(b"again")
    glut.glutDisplayFunc(lambda: (glut.glutSwapBuffers(), glut.glutLeaveMainLoop()))
    glut.glutSetOption(glut.GLUT_ACTION_ON_WINDOW_CLOSE, glut.GLUT_ACTION_GLUTMAINLOOP_RETURNS)
    assert run_main_loop(glut.Policy(5)) is None
    assert glut.SESSION.windows == {}


def test_several_windows_have_their_own_contexts(session):
    first = glut.glutGetWindow()
    glut.glutInitWindowSize(48, 24)
    glut.glutInitWindowPosition(10, 20)
    glut.glutInitDisplayMode(glut.GLUT_DOUBLE | glut.GLUT_RGBA | glut.GLUT_DEPTH)
    second = glut.glutCreateWindow(b"second")
    assert (first, second) == (1, 2) and glut.glutGetWindow() == 2
    assert [glut.glutGet(q) for q in (glut.GLUT_WINDOW_X, glut.GLUT_WINDOW_Y)] == [10, 20]
    assert glut.glutGet(glut.GLUT_WINDOW_WIDTH) == 48
    assert glut.glutGet(glut.GLUT_WINDOW_DOUBLEBUFFER) == 1
    assert glut.glutGet(glut.GLUT_WINDOW_DEPTH_SIZE) == 24
    gl.glClearColor(1, 0, 0, 1)
    glut.glutSetWindow(first)
    assert glut.glutGet(glut.GLUT_WINDOW_WIDTH) == 32
    assert glut.glutGet(glut.GLUT_WINDOW_DOUBLEBUFFER) == 0
    assert gl.glGetFloatv(gl.GL_COLOR_CLEAR_VALUE).tolist() == [0, 0, 0, 0]
    windows = glut.SESSION.windows
    assert windows[1].context is not windows[2].context
    glut.glutDestroyWindow(second)
    assert list(windows) == [1]


def test_single_buffered_frames_end_at_flush(session):
    frames = []
    glut.SESSION.policy = glut.Policy(None, lambda window, n: frames.append(n))
    gl.glFlush()
    gl.glFinish()
    glut.glutSwapBuffers()  # freeglut flushes a single-buffered window
    glut.glutInitDisplayMode(glut.GLUT_DOUBLE)
    glut.glutCreateWindow("double")
    gl.glFlush()  # not the end of a frame in a double-buffered window
    glut.glutSwapBuffers()
    glut.SESSION.policy = glut.Policy()
    assert frames == [1, 2, 3, 4]


def test_glut_get_answers_as_freeglut(session):
    assert glut.glutGet(glut.GLUT_INIT_STATE) == 1
    assert glut.glutGet(glut.GLUT_SCREEN_WIDTH) == 1280
    assert glut.glutGet(glut.GLUT_INIT_WINDOW_WIDTH) == 32
    assert glut.glutGet(glut.GLUT_WINDOW_RGBA) == 1
    assert 0 <= glut.glutGet(glut.GLUT_ELAPSED_TIME) < 5000
    assert glut.glutGet(0x01FC) == 30400  # GLUT_VERSION: freeglut 3.4.0
    assert glut.glutGet(12345) == -1
    assert glut.glutDeviceGet(glut.GLUT_HAS_KEYBOARD) == 1


def test_glut_errors_are_freeglut_s(session):
    glut.SESSION.reset()
    with pytest.raises(glut.GLUTError, match="glutCreateWindow.*without first calling"):
        glut.glutCreateWindow("x")
    glut.glutInit()
    with pytest.raises(glut.GLUTError, match="reinitialization"):
        glut.glutInit()
    with pytest.raises(glut.GLUTError, match="glutDisplayFunc.*no current window"):
        glut.glutDisplayFunc(lambda: None)
    glut.glutCreateWindow("x")
    with pytest.raises(glut.GLUTError, match="No display callback registered for window 1"):
        glut.glutMainLoop()
    with pytest.raises(TypeError, match="glutInitWindowSize: the width must be an integer"):
        glut.glutInitWindowSize("wide", 10)
    with pytest.raises(TypeError, match="glutDisplayFunc: the callback must be callable"):
        glut.glutDisplayFunc(42)


def test_menus_and_window_calls_are_accepted(session):
    menu = glut.glutCreateMenu(lambda value: None)
    glut.glutAddMenuEntry("one", 1)
    glut.glutAddMenuEntry(b"two", 2)
    glut.glutAttachMenu(glut.GLUT_RIGHT_BUTTON)
    assert glut.glutGetMenu() == menu and glut.glutGet(glut.GLUT_MENU_NUM_ITEMS) == 2
    glut.glutRemoveMenuItem(1)
    assert glut.glutGet(glut.GLUT_MENU_NUM_ITEMS) == 1
    for call in (glut.glutFullScreen, glut.glutShowWindow, glut.glutPopWindow):
        call()
    glut.glutSetWindowTitle("renamed")
    glut.glutSetCursor(glut.GLUT_CURSOR_CROSSHAIR)
    glut.glutReshapeWindow(100, 100)  # the size stays: frames keep one size
    assert glut.glutGet(glut.GLUT_WINDOW_WIDTH) == 32
    assert glut.glutGet(glut.GLUT_WINDOW_CURSOR) == glut.GLUT_CURSOR_CROSSHAIR


def test_unimplemented_glut_commands_are_false_and_named():
    assert not glut.glutGameModeString and glut.glutSolidTeapot and glut.glutBitmapCharacter
    with pytest.raises(NullFunctionError, match="glutGameModeString is not implemented"):
        glut.glutGameModeString(b"640x480")


def test_every_pyopengl_glut_name_is_offered():
    """The names ``from OpenGL.GLUT import *`` gives, with freeglut's values for the
    constants (read from PyOpenGL in a process of its own)."""
    probe = (
        "import OpenGL.GLUT as g, json; v = {n: getattr(g, n) for n in dir(g)}; "
        "print(json.dumps({n: int(x) if isinstance(x, int) else None for n, x in v.items() "
        "if n.startswith(('glut', 'GLUT_'))}))"
    )
    done = subprocess.run([sys.executable, "-c", probe], capture_output=True, text=True)
    theirs = json.loads(done.stdout)
    missing = sorted(set(theirs) - set(glut.__all__))
    assert not missing
    wrong = {n: v for n, v in theirs.items() if v is not None and getattr(glut, n) != v}
    assert not wrong


def test_windows_have_a_stencil_buffer_when_they_ask_for_one(session):
    """As freeglut on Mesa (measured under Xvfb): GLUT_STENCIL gives 8 bits, none without
    it, and with none the stencil test passes and writes nothing."""
    for mode, bits in ((glut.GLUT_RGBA | glut.GLUT_DEPTH, 0), (glut.GLUT_STENCIL, 8)):
        glut.glutInitDisplayMode(mode)
        glut.glutCreateWindow(b"stencil")
        assert gl.glGetIntegerv(gl.GL_STENCIL_BITS) == bits
        assert glut.glutGet(glut.GLUT_WINDOW_STENCIL_SIZE) == bits
        gl.glClearStencil(5)
        gl.glClear(gl.GL_STENCIL_BUFFER_BIT | gl.GL_COLOR_BUFFER_BIT)
        gl.glEnable(gl.GL_STENCIL_TEST)
        gl.glStencilFunc(gl.GL_NEVER, 0, 0xFF)
        gl.glRectf(-1, -1, 1, 1)  # white where a stencil test can fail it
        drawn = gl.glReadPixels(0, 0, 1, 1, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE)
        assert drawn == (bytes([255] * 4) if bits == 0 else bytes(4))
        if bits == 0:
            with pytest.raises(gl.GLError) as error:
                gl.glReadPixels(0, 0, 1, 1, gl.GL_STENCIL_INDEX, gl.GL_UNSIGNED_BYTE)
            assert error.value.err == gl.GL_INVALID_OPERATION
