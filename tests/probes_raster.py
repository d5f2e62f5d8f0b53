"""Probes of the raster position and the pixel rectangles' errors, run on glemu and on Mesa
(``tests/test_raster_against_mesa.py``): each takes the GL namespace and returns what it
observed (errors, every raster state value through glGetFloatv)."""

from __future__ import annotations

from probes_state import _attempt

_RASTER = (
    "GL_CURRENT_RASTER_POSITION",
    "GL_CURRENT_RASTER_POSITION_VALID",
    "GL_CURRENT_RASTER_COLOR",
    "GL_CURRENT_RASTER_TEXTURE_COORDS",
    "GL_CURRENT_RASTER_DISTANCE",
    "GL_CURRENT_RASTER_INDEX",
)


def _raster(gl):
    """Every raster value as float32 bits (reprs of the floats), and the error flag."""
    values = [[repr(float(v)) for v in gl.glGetFloatv(getattr(gl, n)).reshape(-1)] for n in _RASTER]
    return [values, int(gl.glGetError())]


def _frame(gl):
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    gl.glFrustum(-1, 1, -1, 1, 1, 10)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glLoadIdentity()


def _lights(gl, case):
    """A lighting state for ``case``, set up under the identity modelview."""
    gl.glEnable(gl.GL_LIGHTING)
    gl.glEnable(gl.GL_LIGHT0)
    gl.glMaterialfv(gl.GL_FRONT_AND_BACK, gl.GL_SPECULAR, (0.6, 0.5, 0.4, 1))
    gl.glMaterialf(gl.GL_FRONT_AND_BACK, gl.GL_SHININESS, 12)
    gl.glMaterialfv(gl.GL_BACK, gl.GL_DIFFUSE, (0.1, 0.9, 0.1, 0.5))
    if case == "point":
        gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, (1, 1, 1, 1))
        gl.glLightf(gl.GL_LIGHT0, gl.GL_LINEAR_ATTENUATION, 0.3)
    elif case == "spot":
        gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, (0, 0, 2, 1))
        gl.glLightfv(gl.GL_LIGHT0, gl.GL_SPOT_DIRECTION, (0.2, 0, -1))
        gl.glLightf(gl.GL_LIGHT0, gl.GL_SPOT_CUTOFF, 30)
        gl.glLightf(gl.GL_LIGHT0, gl.GL_SPOT_EXPONENT, 3)
    elif case == "directional_spot":
        gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, (0.3, 0.2, 1, 0))
        gl.glLightfv(gl.GL_LIGHT0, gl.GL_SPOT_DIRECTION, (-0.3, -0.2, -1))
        gl.glLightf(gl.GL_LIGHT0, gl.GL_SPOT_CUTOFF, 60)
    elif case == "local_viewer":
        gl.glLightModeli(gl.GL_LIGHT_MODEL_LOCAL_VIEWER, 1)
        gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, (0.5, 1, 1, 0))
    elif case == "separate_specular":
        gl.glLightModeli(gl.GL_LIGHT_MODEL_COLOR_CONTROL, gl.GL_SEPARATE_SPECULAR_COLOR)
        gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, (0.5, 1, 1, 0))
    elif case == "two_side_back":
        gl.glLightModeli(gl.GL_LIGHT_MODEL_TWO_SIDE, 1)
        gl.glNormal3f(0, 0, -1)
    elif case == "color_material":
        gl.glEnable(gl.GL_COLOR_MATERIAL)
        gl.glColor4f(0.9, 0.2, 0.4, 0.7)
        gl.glEnable(gl.GL_LIGHT1)
        gl.glLightfv(gl.GL_LIGHT1, gl.GL_DIFFUSE, (0.2, 0.3, 0.9, 1))
        gl.glLightfv(gl.GL_LIGHT1, gl.GL_POSITION, (-1, 0.5, 2, 0))


def lit_raster_positions(gl):
    out = []
    cases = (
        "directional",
        "point",
        "spot",
        "directional_spot",
        "local_viewer",
        "separate_specular",
        "two_side_back",
        "color_material",
    )
    for case in cases:
        for moved in (False, True):
            gl.glPushAttrib(gl.GL_ALL_ATTRIB_BITS)
            _frame(gl)
            _lights(gl, case)
            if moved:
                gl.glTranslatef(0.3, 0.2, -2)
                gl.glRotatef(20, 0, 1, 0)
            else:
                gl.glTranslatef(0, 0, -3)
            gl.glNormal3f(0.2, 0.3, 0.5)  # not unit: GL_NORMALIZE is ignored
            gl.glEnable(gl.GL_NORMALIZE)
            if case == "two_side_back":
                gl.glNormal3f(0, 0, -1)
            gl.glRasterPos3f(0.1, -0.2, 0.3)
            out.append((case, moved, _raster(gl)))
            gl.glScalef(2, 2, 2)  # not length preserving: eye coordinates
            gl.glRasterPos3f(0.1, -0.2, 0.3)
            out.append((case, moved, "scaled", _raster(gl)))
            gl.glPopAttrib()
    return out


def raster_positions(gl):
    out = []
    _frame(gl)
    gl.glColor4f(2, -0.5, 0.25, 0.75)  # unlit: copied unclamped
    gl.glTexCoord4f(0.5, 0.25, 2, 2)
    for point in ((0, 0, -2), (0.5, 0.4, -5), (1, 1, -1), (0, 0, -1), (0, 0, -10), (3, 0, -2)):
        gl.glRasterPos3f(*point)
        out.append((point, _raster(gl)))
    for point in ((0, 0, -1.5, 0), (0, 0, 1, -1), (0, 0, 0, 0), (1, 2, -3, 2)):
        gl.glRasterPos4f(*point)
        out.append((point, _raster(gl)))
    gl.glRasterPos2i(0, 0)  # z 0 is in front of the near plane: invalid, the rest kept
    out.append(("2i", _raster(gl)))
    gl.glClipPlane(gl.GL_CLIP_PLANE0, (1, 0, 0, 0.1))
    gl.glEnable(gl.GL_CLIP_PLANE0)
    for x in (-0.2, -0.1, 0.3):
        gl.glRasterPos3f(x, 0, -2)
        out.append(("clip plane", x, _raster(gl)))
    gl.glDisable(gl.GL_CLIP_PLANE0)
    gl.glFogi(gl.GL_FOG_COORD_SRC, gl.GL_FOG_COORD)
    gl.glFogCoordf(3.5)
    gl.glRasterPos3f(0.1, 0.1, -2)
    out.append(("fog coord", _raster(gl)))
    gl.glFogi(gl.GL_FOG_COORD_SRC, gl.GL_FRAGMENT_DEPTH)
    gl.glMatrixMode(gl.GL_TEXTURE)
    gl.glTranslatef(0.25, 0.5, 0)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glRasterPos3f(0.1, 0.1, -2)
    out.append(("texture matrix", _raster(gl)))
    for mode in (gl.GL_OBJECT_LINEAR, gl.GL_EYE_LINEAR, gl.GL_SPHERE_MAP):
        gl.glTexGeni(gl.GL_S, gl.GL_TEXTURE_GEN_MODE, mode)
        gl.glTexGeni(gl.GL_T, gl.GL_TEXTURE_GEN_MODE, mode)
        gl.glEnable(gl.GL_TEXTURE_GEN_S)
        gl.glEnable(gl.GL_TEXTURE_GEN_T)
        gl.glNormal3f(0.3, 0.4, 0.8)
        gl.glRasterPos3f(0.2, -0.1, -2)
        out.append(("texgen", int(mode), _raster(gl)))
    gl.glDisable(gl.GL_TEXTURE_GEN_S)
    gl.glDisable(gl.GL_TEXTURE_GEN_T)
    gl.glDepthRange(0.2, 0.7)
    for args in ((10, 20), (10.5, -3.25, 0.5), (1, 2, 1.5), (-5, 7, -1)):
        getattr(gl, f"glWindowPos{len(args)}f")(*args)
        out.append(("window pos", args, _raster(gl)))
    gl.glWindowPos2i(5, 6)
    gl.glWindowPos3dv((7.5, 8.5, 0.25))
    out.append(("window pos v", _raster(gl)))
    gl.glPushAttrib(gl.GL_CURRENT_BIT)
    gl.glWindowPos2f(30, 40)
    gl.glPopAttrib()
    out.append(("popped", _raster(gl)))
    gl.glNewList(1, gl.GL_COMPILE)
    gl.glRasterPos3f(0.1, 0.2, -3)
    gl.glWindowPos2i(3, 4)
    gl.glEndList()
    out.append(("compiled", _raster(gl)))
    gl.glCallList(1)
    out.append(("called", _raster(gl)))
    gl.glBegin(gl.GL_POINTS)
    out.append(("in begin", _attempt(gl, gl.glRasterPos2f, 0, 0)))
    out.append(("in begin", _attempt(gl, gl.glBitmap, 0, 0, 0, 0, 1, 1, None)))
    out.append(("end", _attempt(gl, gl.glEnd), _raster(gl)))
    return out


def bitmap_moves_and_errors(gl):
    out = []
    gl.glWindowPos2f(10.25, 20.5)
    gl.glBitmap(0, 0, 0, 0, 5, -7.5, None)
    out.append(("moved", _raster(gl)))
    gl.glBitmap(8, 1, 0, 0, 2, 1, bytes([0xFF]))
    out.append(("drawn and moved", _raster(gl)))
    out.append(("negative", _attempt(gl, gl.glBitmap, -1, 1, 0, 0, 3, 3, bytes(4))))
    out.append(("after negative", _raster(gl)))
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    gl.glRasterPos3f(0, 0, 2)  # outside: invalid
    gl.glBitmap(0, 0, 0, 0, 24, 24, None)  # no move
    gl.glBitmap(8, 1, 0, 0, 2, 1, bytes([0xFF]))
    out.append(("invalid", _raster(gl)))
    gl.glWindowPos2i(0, 0)
    gl.glNewList(2, gl.GL_COMPILE)
    gl.glBitmap(0, 0, 0, 0, 3, 4, bytes(1))  # an empty image, not NULL: recorded
    gl.glEndList()
    out.append(("compiled", _raster(gl)))
    gl.glCallList(2)
    gl.glCallList(2)
    out.append(("called twice", _raster(gl)))
    for mode in (gl.GL_COMPILE, gl.GL_COMPILE_AND_EXECUTE):  # a NULL image: not recorded
        gl.glNewList(3, mode)
        out.append(("NULL", _attempt(gl, gl.glBitmap, 0, 0, 0, 0, 5, 6, None)))
        gl.glEndList()
        out.append(("NULL compiled", _raster(gl)))
        gl.glCallList(3)
        out.append(("NULL called", _raster(gl)))
    return out


def pixel_rectangle_errors(gl):
    out = []
    image = bytes(64)
    gl.glWindowPos2f(3.5, 4.5)
    calls = [
        (gl.glDrawPixels, 2, 2, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, image),
        (gl.glDrawPixels, -1, 2, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, image),
        (gl.glDrawPixels, 2, 2, 0x1234, gl.GL_UNSIGNED_BYTE, image),
        (gl.glDrawPixels, 2, 2, 0x1234, gl.GL_UNSIGNED_SHORT_5_6_5, image),
        (gl.glDrawPixels, 2, 2, gl.GL_RGBA, gl.GL_UNSIGNED_SHORT_5_6_5, image),
        (gl.glDrawPixels, 2, 2, gl.GL_RGB, gl.GL_BITMAP, image),
        (gl.glDrawPixels, 2, 2, gl.GL_COLOR_INDEX, gl.GL_BITMAP, image),
        (gl.glDrawPixels, 2, 2, gl.GL_DEPTH_COMPONENT, gl.GL_FLOAT, image),
        (gl.glDrawPixels, 2, 2, gl.GL_STENCIL_INDEX, gl.GL_UNSIGNED_BYTE, image),
        (gl.glDrawPixels, 0, 0, gl.GL_LUMINANCE_ALPHA, gl.GL_FLOAT, image),
        (gl.glCopyPixels, 0, 0, 2, 2, gl.GL_COLOR),
        (gl.glCopyPixels, 0, 0, -2, 2, gl.GL_COLOR),
        (gl.glCopyPixels, 0, 0, 2, 2, gl.GL_RGBA),
        (gl.glCopyPixels, 0, 0, 2, 2, gl.GL_DEPTH),
        (gl.glCopyPixels, 0, 0, 2, 2, gl.GL_STENCIL),
    ]
    for function, *args in calls:
        out.append((function.__name__, [int(a) for a in args[:-1]], _attempt(gl, function, *args)))
    out.append(("no move", _raster(gl)))
    gl.glBegin(gl.GL_POINTS)
    out.append(("in begin", _attempt(gl, gl.glDrawPixels, 1, 1, gl.GL_RGBA, gl.GL_FLOAT, image)))
    out.append(("in begin", _attempt(gl, gl.glCopyPixels, 0, 0, 1, 1, gl.GL_COLOR)))
    out.append(("end", _attempt(gl, gl.glEnd)))
    return out


def _lit(gl):
    """The pixels of the 16 x 16 window that are not black, as (x, y) pairs."""
    data = gl.glReadPixels(0, 0, 16, 16, gl.GL_RGB, gl.GL_UNSIGNED_BYTE)
    rows = [data[y * 48 : (y + 1) * 48] for y in range(16)]
    return [(x, y) for y, row in enumerate(rows) for x in range(16) if any(row[3 * x : 3 * x + 3])]


def nan_raster_position(gl):
    """A position of NaNs (under a matrix of infinities) stays valid; what each pixel
    rectangle draws there (the copy blitted and drawn) and glBitmap's move."""
    out = []
    image = bytes([200] * 16)
    for zoom in (1.0, 2.0):  # a zoomed copy is drawn, not blitted
        gl.glClear(gl.GL_COLOR_BUFFER_BIT)
        gl.glWindowPos2i(8, 8)
        gl.glDrawPixels(2, 2, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, image)
        gl.glLoadIdentity()
        gl.glScaled(1.0, 1.0, float("inf"))
        gl.glRasterPos3d(0.0, 0.0, 0.0)
        out.append(("NaN position", _raster(gl)))
        gl.glPixelZoom(1.0, zoom)
        gl.glCopyPixels(8, 8, 2, 2, gl.GL_COLOR)
        gl.glDrawPixels(2, 2, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, image)
        gl.glBitmap(8, 2, 0, 0, 3, 1, bytes([0xFF, 0xFF]))
        gl.glPixelZoom(1.0, 1.0)
        out.append(("drawn", _lit(gl), _raster(gl)))
    return out
