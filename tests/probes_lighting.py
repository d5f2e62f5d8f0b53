"""Lighting state probes: glLight, glMaterial, glLightModel, glColorMaterial and their
queries and errors, run on glemu and on Mesa."""

from __future__ import annotations

from probes_state import _attempt, _get_all


def _light_values(gl, light):
    out = []
    for pname in (
        "GL_AMBIENT",
        "GL_DIFFUSE",
        "GL_SPECULAR",
        "GL_POSITION",
        "GL_SPOT_DIRECTION",
        "GL_SPOT_EXPONENT",
        "GL_SPOT_CUTOFF",
        "GL_CONSTANT_ATTENUATION",
        "GL_LINEAR_ATTENUATION",
        "GL_QUADRATIC_ATTENUATION",
    ):
        out.append(
            (
                pname,
                gl.glGetLightfv(light, getattr(gl, pname)),
                gl.glGetLightiv(light, getattr(gl, pname)),
            )
        )
    return out


def _material_values(gl, face):
    out = []
    for pname in (
        "GL_AMBIENT",
        "GL_DIFFUSE",
        "GL_SPECULAR",
        "GL_EMISSION",
        "GL_SHININESS",
        "GL_COLOR_INDEXES",
    ):
        out.append(
            (
                pname,
                gl.glGetMaterialfv(face, getattr(gl, pname)),
                gl.glGetMaterialiv(face, getattr(gl, pname)),
            )
        )
    return out


def light_defaults_and_queries(gl):
    out = [_light_values(gl, gl.GL_LIGHT0), _light_values(gl, gl.GL_LIGHT5)]
    for name in (
        "GL_LIGHT_MODEL_AMBIENT",
        "GL_LIGHT_MODEL_LOCAL_VIEWER",
        "GL_LIGHT_MODEL_TWO_SIDE",
        "GL_LIGHT_MODEL_COLOR_CONTROL",
        "GL_COLOR_MATERIAL_FACE",
        "GL_COLOR_MATERIAL_PARAMETER",
        "GL_MAX_LIGHTS",
        "GL_COLOR_MATERIAL",
        "GL_LIGHT7",
    ):
        out.append((name, _get_all(gl, getattr(gl, name))))
    out.append(_material_values(gl, gl.GL_FRONT))
    return out


def light_positions_under_modelview(gl):
    gl.glTranslatef(1, 2, 3)
    gl.glRotatef(90, 0, 0, 1)
    gl.glScalef(2, 2, 2)
    gl.glLightfv(gl.GL_LIGHT1, gl.GL_POSITION, (1, 0, 0, 1))
    gl.glLightfv(gl.GL_LIGHT2, gl.GL_POSITION, (0, 1, 0, 0))
    gl.glLightfv(gl.GL_LIGHT1, gl.GL_SPOT_DIRECTION, (1, 0, 0))
    gl.glLighti(gl.GL_LIGHT1, gl.GL_SPOT_CUTOFF, 45)
    gl.glLightiv(gl.GL_LIGHT1, gl.GL_DIFFUSE, (2147483647, 0, -2147483647 - 1, 1073741824))
    gl.glLightiv(gl.GL_LIGHT2, gl.GL_POSITION, (3, -4, 5, 0))
    return [_light_values(gl, gl.GL_LIGHT1), _light_values(gl, gl.GL_LIGHT2)]


def lighting_errors(gl):
    out = []
    light = gl.GL_LIGHT0
    for function, *args in [
        (gl.glLightf, light, gl.GL_SPOT_EXPONENT, -1.0),
        (gl.glLightf, light, gl.GL_SPOT_EXPONENT, 128.5),
        (gl.glLightf, light, gl.GL_SPOT_CUTOFF, 91.0),
        (gl.glLightf, light, gl.GL_SPOT_CUTOFF, -0.5),
        (gl.glLightf, light, gl.GL_SPOT_CUTOFF, 180.0),
        (gl.glLightf, light, gl.GL_CONSTANT_ATTENUATION, -0.1),
        (gl.glLightf, light, gl.GL_QUADRATIC_ATTENUATION, -2.0),
        (gl.glLightf, gl.GL_LIGHT0 + 8, gl.GL_SPOT_CUTOFF, 10.0),
        (gl.glLightfv, light, gl.GL_SHININESS, (1, 2, 3, 4)),
        (gl.glMaterialf, gl.GL_FRONT, gl.GL_SHININESS, 129.0),
        (gl.glMaterialf, gl.GL_FRONT, gl.GL_SHININESS, -1.0),
        (gl.glMaterialfv, gl.GL_LEFT, gl.GL_DIFFUSE, (1, 1, 1, 1)),
        (gl.glMaterialfv, gl.GL_FRONT, gl.GL_POSITION, (1, 1, 1, 1)),
        (gl.glGetMaterialfv, gl.GL_FRONT_AND_BACK, gl.GL_DIFFUSE),
        (gl.glLightModeli, gl.GL_LIGHT_MODEL_COLOR_CONTROL, gl.GL_FLAT),
        (gl.glLightModeli, gl.GL_SPOT_CUTOFF, 1),
        (gl.glColorMaterial, gl.GL_FRONT, gl.GL_SHININESS),
        (gl.glColorMaterial, gl.GL_LEFT, gl.GL_DIFFUSE),
    ]:
        out.append((function.__name__, _attempt(gl, function, *args)))
    out.append(_light_values(gl, light))
    out.append(_material_values(gl, gl.GL_FRONT))
    out.append(gl.glGetIntegerv(gl.GL_LIGHT_MODEL_COLOR_CONTROL))
    return out


def materials_and_color_material(gl):
    out = []
    gl.glMaterialfv(gl.GL_FRONT, gl.GL_AMBIENT_AND_DIFFUSE, (0.1, 0.2, 0.3, 0.4))
    gl.glMaterialiv(gl.GL_BACK, gl.GL_SPECULAR, (2147483647, 1073741824, 0, 2147483647))
    gl.glMateriali(gl.GL_FRONT_AND_BACK, gl.GL_SHININESS, 17)
    gl.glMaterialfv(gl.GL_FRONT, gl.GL_COLOR_INDEXES, (1, 2, 3))
    out += [_material_values(gl, gl.GL_FRONT), _material_values(gl, gl.GL_BACK)]
    gl.glColorMaterial(gl.GL_BACK, gl.GL_EMISSION)
    gl.glEnable(gl.GL_COLOR_MATERIAL)
    gl.glColor4f(0.9, 0.8, 0.7, 0.6)
    out += [_material_values(gl, gl.GL_FRONT), _material_values(gl, gl.GL_BACK)]
    gl.glMaterialfv(gl.GL_BACK, gl.GL_EMISSION, (0, 0, 1, 1))  # tracked: ignored
    gl.glMaterialfv(gl.GL_BACK, gl.GL_DIFFUSE, (0, 1, 0, 1))  # not tracked: taken
    gl.glColor3f(0.25, 0.5, 0.75)
    gl.glDisable(gl.GL_COLOR_MATERIAL)
    gl.glColor3f(1, 1, 1)  # no longer tracked
    out += [_material_values(gl, gl.GL_BACK)]
    gl.glLightModelfv(gl.GL_LIGHT_MODEL_AMBIENT, (0.5, 0.25, 0.125, 1))
    gl.glLightModeli(gl.GL_LIGHT_MODEL_TWO_SIDE, 3)
    gl.glLightModelf(gl.GL_LIGHT_MODEL_LOCAL_VIEWER, 0.5)
    gl.glLightModeli(gl.GL_LIGHT_MODEL_COLOR_CONTROL, gl.GL_SEPARATE_SPECULAR_COLOR)
    for name in (
        "GL_LIGHT_MODEL_AMBIENT",
        "GL_LIGHT_MODEL_LOCAL_VIEWER",
        "GL_LIGHT_MODEL_TWO_SIDE",
        "GL_LIGHT_MODEL_COLOR_CONTROL",
        "GL_COLOR_MATERIAL_FACE",
        "GL_COLOR_MATERIAL_PARAMETER",
    ):
        out.append((name, _get_all(gl, getattr(gl, name))))
    gl.glBegin(gl.GL_TRIANGLES)
    gl.glMaterialfv(gl.GL_FRONT, gl.GL_EMISSION, (0.3, 0.3, 0.3, 1))
    gl.glEnd()
    out.append(_material_values(gl, gl.GL_FRONT))
    return out


def push_and_pop_attributes(gl):
    """Each attribute group comes back from glPopAttrib; the stack overflows at 16."""
    out = []
    watched = [
        "GL_CURRENT_COLOR",
        "GL_CURRENT_NORMAL",
        "GL_LIGHT_MODEL_AMBIENT",
        "GL_SHADE_MODEL",
        "GL_LIGHTING",
        "GL_LIGHT3",
        "GL_COLOR_MATERIAL",
        "GL_COLOR_MATERIAL_PARAMETER",
        "GL_DEPTH_TEST",
        "GL_DEPTH_FUNC",
        "GL_DEPTH_WRITEMASK",
        "GL_CULL_FACE",
        "GL_CULL_FACE_MODE",
        "GL_FRONT_FACE",
        "GL_VIEWPORT",
        "GL_DEPTH_RANGE",
        "GL_MATRIX_MODE",
        "GL_NORMALIZE",
        "GL_COLOR_CLEAR_VALUE",
        "GL_COLOR_WRITEMASK",
        "GL_LINE_WIDTH",
        "GL_POINT_SIZE",
        "GL_LIST_BASE",
        "GL_FOG_HINT",
        "GL_ATTRIB_STACK_DEPTH",
    ]

    def snapshot():
        return [(name, gl.glGetFloatv(getattr(gl, name))) for name in watched] + [
            gl.glGetLightfv(gl.GL_LIGHT3, gl.GL_POSITION),
            gl.glGetMaterialfv(gl.GL_BACK, gl.GL_EMISSION),
        ]

    def change():
        gl.glColor3f(0.1, 0.2, 0.3)
        gl.glNormal3f(1, 0, 0)
        gl.glLightModelfv(gl.GL_LIGHT_MODEL_AMBIENT, (0.5, 0.5, 0.5, 1))
        gl.glShadeModel(gl.GL_FLAT)
        gl.glEnable(gl.GL_LIGHTING)
        gl.glEnable(gl.GL_LIGHT3)  # GL_ENABLE_BIT alone does not restore it in Mesa 22.3
        gl.glLightfv(gl.GL_LIGHT3, gl.GL_POSITION, (1, 2, 3, 1))
        gl.glMaterialfv(gl.GL_BACK, gl.GL_EMISSION, (0.3, 0.2, 0.1, 1))
        gl.glColorMaterial(gl.GL_FRONT, gl.GL_SPECULAR)
        gl.glEnable(gl.GL_DEPTH_TEST)
        gl.glDepthFunc(gl.GL_GREATER)
        gl.glDepthMask(gl.GL_FALSE)
        gl.glEnable(gl.GL_CULL_FACE)
        gl.glCullFace(gl.GL_FRONT)
        gl.glFrontFace(gl.GL_CW)
        gl.glViewport(1, 2, 3, 4)
        gl.glDepthRange(0.25, 0.75)
        gl.glMatrixMode(gl.GL_PROJECTION)
        gl.glEnable(gl.GL_NORMALIZE)
        gl.glClearColor(0.5, 0.25, 0.125, 1)
        gl.glColorMask(0, 1, 0, 1)
        gl.glLineWidth(3)
        gl.glPointSize(4)
        gl.glListBase(9)
        gl.glHint(gl.GL_FOG_HINT, gl.GL_NICEST)

    before = snapshot()
    for bits in (
        "GL_ALL_ATTRIB_BITS",
        "GL_LIGHTING_BIT",
        "GL_ENABLE_BIT",
        "GL_CURRENT_BIT",
        "GL_DEPTH_BUFFER_BIT",
        "GL_POLYGON_BIT",
        "GL_VIEWPORT_BIT",
        "GL_TRANSFORM_BIT",
        "GL_COLOR_BUFFER_BIT",
        "GL_LINE_BIT",
        "GL_POINT_BIT",
        "GL_LIST_BIT",
        "GL_HINT_BIT",
    ):
        gl.glPushAttrib(getattr(gl, bits))
        change()
        inside = snapshot()
        gl.glPopAttrib()
        out.append((bits, inside[-3:], snapshot()))
        # put everything back for the next bit
        gl.glPushAttrib(gl.GL_ALL_ATTRIB_BITS)
        gl.glPopAttrib()
    out.append(before)
    out.append(_attempt(gl, gl.glPopAttrib))
    results = [_attempt(gl, gl.glPushAttrib, gl.GL_CURRENT_BIT)[0] for _ in range(17)]
    out.append(results)
    out.append(gl.glGetIntegerv(gl.GL_ATTRIB_STACK_DEPTH))
    out.append(_get_all(gl, gl.GL_MAX_ATTRIB_STACK_DEPTH))
    gl.glPushClientAttrib(gl.GL_CLIENT_ALL_ATTRIB_BITS)
    gl.glEnableClientState(gl.GL_VERTEX_ARRAY)
    gl.glPixelStorei(gl.GL_PACK_ALIGNMENT, 8)
    gl.glPopClientAttrib()
    out.append((gl.glIsEnabled(gl.GL_VERTEX_ARRAY), gl.glGetIntegerv(gl.GL_PACK_ALIGNMENT)))
    out.append(_attempt(gl, gl.glPopClientAttrib))
    return out


def _lit_triangle_pixel(gl, color=None, list_name=0):
    """A lit triangle over the whole 16 x 16 window (its color given inside glBegin/glEnd,
    or not), drawn at once or from list ``list_name``; the pixel at its middle."""
    if list_name:
        gl.glNewList(list_name, gl.GL_COMPILE)
    gl.glBegin(gl.GL_TRIANGLES)
    if color is not None:
        gl.glColor3f(*color)
    gl.glNormal3f(0, 0, 1)
    for x, y in ((-1, -1), (3, -1), (-1, 3)):
        gl.glVertex2f(x, y)
    gl.glEnd()
    if list_name:
        gl.glEndList()
        gl.glCallList(list_name)
    data = gl.glReadPixels(8, 8, 1, 1, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE)
    return list(bytes(data))


def color_material_waits_for_a_flush(gl):
    """GL_COLOR_MATERIAL enabled after a glMaterial of the term it tracks (the Red Book's
    colormat.c): Mesa's vbo vertex keeps the glMaterial until a command flushes it, after the
    enable copied the color, and copies the color again only when it changed (api/flush.py).
    Each case: the pixels of the lit triangles drawn after it."""
    red = (0.5, 0.0, 0.0, 1.0)
    gl.glEnable(gl.GL_LIGHTING)
    gl.glEnable(gl.GL_LIGHT0)
    gl.glLightModelfv(gl.GL_LIGHT_MODEL_AMBIENT, (0, 0, 0, 1))
    out = []
    setups = {
        "material, tracking, enable": lambda: None,
        "then an unchanged color": lambda: gl.glColor3f(1, 1, 1),
        "then a new color": lambda: gl.glColor3f(0, 1, 0),
        "then a query": lambda: gl.glGetFloatv(gl.GL_CURRENT_COLOR),
        "then disabled and enabled": lambda: (
            gl.glDisable(gl.GL_COLOR_MATERIAL),
            gl.glEnable(gl.GL_COLOR_MATERIAL),
        ),
        "then tracking the ambient": lambda: gl.glColorMaterial(gl.GL_FRONT, gl.GL_AMBIENT),
        "then disabled": lambda: gl.glDisable(gl.GL_COLOR_MATERIAL),
        "then a new color, disabled": lambda: (
            gl.glColor3f(0, 1, 0),
            gl.glDisable(gl.GL_COLOR_MATERIAL),
        ),
        "then pushed, disabled, a material, popped": lambda: (
            gl.glPushAttrib(gl.GL_LIGHTING_BIT),
            gl.glDisable(gl.GL_COLOR_MATERIAL),
            gl.glMaterialfv(gl.GL_FRONT, gl.GL_DIFFUSE, (0, 0, 0.5, 1)),
            gl.glPopAttrib(),
        ),
    }
    for name, then in setups.items():
        gl.glColor4f(1, 1, 1, 1)
        gl.glDisable(gl.GL_COLOR_MATERIAL)
        gl.glMaterialfv(gl.GL_FRONT, gl.GL_DIFFUSE, (0.8, 0.8, 0.8, 1))
        gl.glMaterialfv(gl.GL_FRONT, gl.GL_AMBIENT, (0.2, 0.2, 0.2, 1))
        gl.glBegin(gl.GL_POINTS)  # flushes what the previous case left waiting
        gl.glEnd()
        gl.glMaterialfv(gl.GL_FRONT, gl.GL_DIFFUSE, red)
        gl.glColorMaterial(gl.GL_FRONT, gl.GL_DIFFUSE)
        gl.glEnable(gl.GL_COLOR_MATERIAL)
        then()
        out.append(
            (
                name,
                _lit_triangle_pixel(gl),
                _lit_triangle_pixel(gl, color=(1, 1, 1)),
                _lit_triangle_pixel(gl),
                _lit_triangle_pixel(gl, color=(0, 0, 1)),
                _lit_triangle_pixel(gl),
                _lit_triangle_pixel(gl, list_name=3),
                list(gl.glGetMaterialfv(gl.GL_FRONT, gl.GL_DIFFUSE)),
            )
        )
    return out


def scalar_forms_of_vector_parameters(gl):
    """glLightf, glLighti, glLightModelf and glLightModeli of a vector parameter: Mesa takes
    the value as (param, 0, 0, 0) (scalar-light-vector-parameter). Each: the error and the
    vector read back, and the pixel of a lit triangle under the light it made."""
    out = []
    for setter, pname in (
        (gl.glLightf, gl.GL_POSITION),
        (gl.glLighti, gl.GL_POSITION),
        (gl.glLightf, gl.GL_SPOT_DIRECTION),
        (gl.glLightf, gl.GL_DIFFUSE),
        (gl.glLighti, gl.GL_AMBIENT),
    ):
        setter(gl.GL_LIGHT1, pname, 3)
        out.append((gl.glGetError(), list(gl.glGetLightfv(gl.GL_LIGHT1, pname))))
    for setter in (gl.glLightModelf, gl.glLightModeli):
        setter(gl.GL_LIGHT_MODEL_AMBIENT, 1)
        out.append((gl.glGetError(), list(gl.glGetFloatv(gl.GL_LIGHT_MODEL_AMBIENT))))
    gl.glEnable(gl.GL_LIGHTING)
    gl.glEnable(gl.GL_LIGHT1)
    gl.glLightfv(gl.GL_LIGHT1, gl.GL_DIFFUSE, (1, 1, 1, 1))
    gl.glLightf(gl.GL_LIGHT1, gl.GL_POSITION, 1)  # a directional light along +x
    out.append(_lit_triangle_pixel(gl))
    return out
