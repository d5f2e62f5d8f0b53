"""GL state, grouped as the GL 2.1 specification's state tables group it (section 6.2).

Each group is plain data so that ``glPushAttrib`` can copy a whole group and ``glGet*``
can read it back. The initial values are the specification's.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

import numpy as np

from ..texture.environment import COMBINE_DEFAULTS, CombineState
from . import enums as E

# Implementation limits, the values Mesa 22 reports.
MAX_MODELVIEW_STACK_DEPTH = 32
MAX_PROJECTION_STACK_DEPTH = 32
MAX_TEXTURE_STACK_DEPTH = 10
MAX_LIST_NESTING = 64
MAX_VIEWPORT_DIMS = 16384
VIEWPORT_BOUNDS = (-32768, 32767)  # where glViewport clamps x and y
SUBPIXEL_BITS = 8
MAX_CLIP_PLANES = 8  # llvmpipe's, so GL_CLIP_PLANE0 + 6 and + 7 exist too


@dataclass
class CurrentState:
    """GL_CURRENT_BIT: the values the next vertex takes, as tuples of floats named as
    :data:`glemu.vertex.batch.ATTRIBUTES` names them (the edge flag is (1.0,) or (0.0,))."""

    color: tuple = (1.0, 1.0, 1.0, 1.0)
    normal: tuple = (0.0, 0.0, 1.0)
    texcoord: tuple = (0.0, 0.0, 0.0, 1.0)  # unit 0's; texcoord1 ... texcoord7 the others'
    edge_flag: tuple = (1.0,)
    fog_coord: tuple = (0.0,)
    secondary_color: tuple = (0.0, 0.0, 0.0, 1.0)  # glSecondaryColor3's, alpha 1 as Mesa's
    index: tuple = (1.0,)  # glIndex's color index: stored, drawn with no effect (RGBA)
    texcoord1: tuple = (0.0, 0.0, 0.0, 1.0)
    texcoord2: tuple = (0.0, 0.0, 0.0, 1.0)
    texcoord3: tuple = (0.0, 0.0, 0.0, 1.0)
    texcoord4: tuple = (0.0, 0.0, 0.0, 1.0)
    texcoord5: tuple = (0.0, 0.0, 0.0, 1.0)
    texcoord6: tuple = (0.0, 0.0, 0.0, 1.0)
    texcoord7: tuple = (0.0, 0.0, 0.0, 1.0)


@dataclass
class RasterState:
    """The raster position (GL_CURRENT_BIT saves it with the current values): in window
    coordinates (y up) with the clip w, its distance from the eye, colors and texture
    coordinates, and whether it is valid. An invalid position keeps the values it had, as
    Mesa keeps them (GL leaves them undefined)."""

    position: tuple = (0.0, 0.0, 0.0, 1.0)
    distance: float = 0.0
    color: tuple = (1.0, 1.0, 1.0, 1.0)
    secondary_color: tuple = (0.0, 0.0, 0.0, 1.0)
    # each fixed-function unit's texture coordinates
    texcoords: tuple = ((0.0, 0.0, 0.0, 1.0),) * 8
    valid: bool = True


@dataclass
class WaitingValues:
    """What Mesa's vbo module keeps in its vertex until a command flushes it into the current
    state (``FLUSH_CURRENT``; ``api/flush.py``): the current color as last flushed (Mesa's
    ``ctx->Current`` color, which GL_COLOR_MATERIAL copies) and the glMaterial changes
    given since, which the flush writes again over whatever replaced them."""

    flushed_color: tuple = (1.0, 1.0, 1.0, 1.0)
    materials: list = field(default_factory=list)


@dataclass
class TransformState:
    """GL_TRANSFORM_BIT (the matrix stacks themselves are not pushed by glPushAttrib).
    ``clip_planes`` are in eye space: transformed by the inverse of the modelview current
    when glClipPlane was called (GL 2.1 section 2.12)."""

    matrix_mode: int = E.GL_MODELVIEW
    clip_planes: list = field(default_factory=lambda: [(0.0, 0.0, 0.0, 0.0)] * MAX_CLIP_PLANES)


@dataclass
class ViewportState:
    """GL_VIEWPORT_BIT."""

    x: int = 0
    y: int = 0
    width: int = 0
    height: int = 0
    near: float = 0.0
    far: float = 1.0


@dataclass
class PolygonState:
    """GL_POLYGON_BIT (its enables live in Context.enabled)."""

    cull_face_mode: int = E.GL_BACK
    front_face: int = E.GL_CCW
    front_mode: int = E.GL_FILL
    back_mode: int = E.GL_FILL
    offset_factor: float = 0.0
    offset_units: float = 0.0


@dataclass
class PolygonStippleState:
    """GL_POLYGON_STIPPLE_BIT: the 32 x 32 pattern, rows from the bottom, as (32, 32) bools
    indexed [y % 32, x % 32] in window coordinates."""

    pattern: np.ndarray = field(default_factory=lambda: np.ones((32, 32), np.bool_))


@dataclass
class ScissorState:
    """GL_SCISSOR_BIT (the enable lives in Context.enabled): x, y, width, height."""

    box: tuple = (0, 0, 0, 0)


MAX_LIGHTS = 8


@dataclass
class Light:
    """One light source; position and spot direction are in eye space, transformed by the
    modelview current when they were set (GL 2.1 section 2.14.1)."""

    ambient: tuple = (0.0, 0.0, 0.0, 1.0)
    diffuse: tuple = (0.0, 0.0, 0.0, 1.0)
    specular: tuple = (0.0, 0.0, 0.0, 1.0)
    position: tuple = (0.0, 0.0, 1.0, 0.0)
    spot_direction: tuple = (0.0, 0.0, -1.0)
    spot_exponent: float = 0.0
    spot_cutoff: float = 180.0
    attenuation: tuple = (1.0, 0.0, 0.0)  # constant, linear, quadratic


def _initial_lights() -> list[Light]:
    # Light 0 alone is white (GL 2.1 table 2.10).
    first = Light(diffuse=(1.0, 1.0, 1.0, 1.0), specular=(1.0, 1.0, 1.0, 1.0))
    return [first] + [Light() for _ in range(MAX_LIGHTS - 1)]


@dataclass
class Material:
    ambient: tuple = (0.2, 0.2, 0.2, 1.0)
    diffuse: tuple = (0.8, 0.8, 0.8, 1.0)
    specular: tuple = (0.0, 0.0, 0.0, 1.0)
    emission: tuple = (0.0, 0.0, 0.0, 1.0)
    shininess: float = 0.0
    color_indexes: tuple = (0.0, 1.0, 1.0)


@dataclass
class LightingState:
    """GL_LIGHTING_BIT: the shade model, lights, materials (front, back), the light model
    and color material (their enables live in Context.enabled)."""

    shade_model: int = E.GL_SMOOTH
    lights: list = field(default_factory=_initial_lights)
    materials: list = field(default_factory=lambda: [Material(), Material()])
    model_ambient: tuple = (0.2, 0.2, 0.2, 1.0)
    local_viewer: bool = False
    two_side: bool = False
    color_control: int = E.GL_SINGLE_COLOR
    color_material_face: int = E.GL_FRONT_AND_BACK
    color_material_mode: int = E.GL_AMBIENT_AND_DIFFUSE


@dataclass
class DepthBufferState:
    """GL_DEPTH_BUFFER_BIT."""

    func: int = E.GL_LESS
    mask: bool = True
    clear_value: float = 1.0


@dataclass
class ColorBufferState:
    """GL_COLOR_BUFFER_BIT (its enables live in Context.enabled). ``blend_func`` is
    (source RGB, destination RGB, source alpha, destination alpha)."""

    clear_color: tuple = (0.0, 0.0, 0.0, 0.0)
    color_mask: tuple = (True, True, True, True)
    alpha_func: int = E.GL_ALWAYS
    alpha_ref: float = 0.0
    blend_func: tuple = (E.GL_ONE, E.GL_ZERO, E.GL_ONE, E.GL_ZERO)
    blend_equation: int = E.GL_FUNC_ADD
    blend_color: tuple = (0.0, 0.0, 0.0, 0.0)
    logic_op: int = E.GL_COPY
    draw_buffer: int = E.GL_FRONT  # GL_BACK in a double-buffered context (Context sets it)
    # Color index mode's values, kept as Mesa keeps them (GLuint) with no effect in RGBA.
    index_mask: int = 0xFFFFFFFF
    clear_index: int = 0


@dataclass
class PixelModeState:
    """GL_PIXEL_MODE_BIT: the read buffer (GL_BACK in a double-buffered context), and
    glPixelTransfer's and glPixelZoom's values, as Mesa keeps them (GLfloat values, here
    floats rounded to float32; the index shift and offset as GLint, the flags as booleans).
    ``scale`` and ``bias`` are the RGBA ones."""

    read_buffer: int = E.GL_FRONT
    scale: tuple = (1.0, 1.0, 1.0, 1.0)
    bias: tuple = (0.0, 0.0, 0.0, 0.0)
    depth_scale: float = 1.0
    depth_bias: float = 0.0
    index_shift: int = 0
    index_offset: int = 0
    map_color: bool = False
    map_stencil: bool = False
    zoom: tuple = (1.0, 1.0)

    @property
    def rgba_scale_bias(self) -> bool:
        """Whether the RGBA scale and bias are not the identity (Mesa's IMAGE_SCALE_BIAS_BIT)."""
        return self.scale != (1.0, 1.0, 1.0, 1.0) or self.bias != (0.0, 0.0, 0.0, 0.0)

    @property
    def transfer_ops(self) -> bool:
        """Whether Mesa's ``_ImageTransferState`` is not 0: scale and bias, index shift or
        offset, or MAP_COLOR. Any of them, even the index ones alone, sends a glReadPixels or
        glTexImage of colors through RGBA float, which rounds otherwise than the direct
        conversion."""
        return (
            self.map_color
            or self.rgba_scale_bias
            or self.index_shift != 0
            or self.index_offset != 0
        )


# glPixelMap's tables (GL 2.1 table 6.34), in Mesa's order of their enums.
PIXEL_MAPS = (
    E.GL_PIXEL_MAP_I_TO_I,
    E.GL_PIXEL_MAP_S_TO_S,
    E.GL_PIXEL_MAP_I_TO_R,
    E.GL_PIXEL_MAP_I_TO_G,
    E.GL_PIXEL_MAP_I_TO_B,
    E.GL_PIXEL_MAP_I_TO_A,
    E.GL_PIXEL_MAP_R_TO_R,
    E.GL_PIXEL_MAP_G_TO_G,
    E.GL_PIXEL_MAP_B_TO_B,
    E.GL_PIXEL_MAP_A_TO_A,
)
MAX_PIXEL_MAP_TABLE = 256


@dataclass
class PixelMaps:
    """The pixel maps, each a float32 array of its entries as Mesa stores them (S_TO_S
    rounded, the color maps clamped to [0, 1]); initially one entry, 0.0. Not pushed by
    glPushAttrib (Mesa keeps them outside ``gl_pixel_attrib``)."""

    maps: dict = field(
        default_factory=lambda: {name: np.zeros(1, np.float32) for name in PIXEL_MAPS}
    )


MAX_EVAL_ORDER = 30  # Mesa's (config.h), which GL_MAX_EVAL_ORDER reports

# The evaluator targets with their components (Mesa's _mesa_evaluator_components), and each
# map's initial control point (Mesa's _mesa_init_eval).
MAP1_TARGETS: dict[int, int] = {
    E.GL_MAP1_VERTEX_3: 3,
    E.GL_MAP1_VERTEX_4: 4,
    E.GL_MAP1_INDEX: 1,
    E.GL_MAP1_COLOR_4: 4,
    E.GL_MAP1_NORMAL: 3,
    E.GL_MAP1_TEXTURE_COORD_1: 1,
    E.GL_MAP1_TEXTURE_COORD_2: 2,
    E.GL_MAP1_TEXTURE_COORD_3: 3,
    E.GL_MAP1_TEXTURE_COORD_4: 4,
}
MAP2_TARGETS: dict[int, int] = {
    target - E.GL_MAP1_COLOR_4 + E.GL_MAP2_COLOR_4: k for target, k in MAP1_TARGETS.items()
}
_INITIAL_POINTS = {
    E.GL_MAP1_VERTEX_3: (0.0, 0.0, 0.0, 1.0),
    E.GL_MAP1_VERTEX_4: (0.0, 0.0, 0.0, 1.0),
    E.GL_MAP1_INDEX: (1.0,),
    E.GL_MAP1_COLOR_4: (1.0, 1.0, 1.0, 1.0),
    E.GL_MAP1_NORMAL: (0.0, 0.0, 1.0),
    **dict.fromkeys(
        range(E.GL_MAP1_TEXTURE_COORD_1, E.GL_MAP1_TEXTURE_COORD_4 + 1), (0.0,) * 3 + (1.0,)
    ),
}


@dataclass
class EvalMap:
    """One evaluator map as Mesa keeps it: its orders (``orders[1]`` 1 for a 1D map), its
    domain in float32 and the reciprocals Mesa computes, and its control points
    (float32, (uorder, vorder, components)). Not pushed by glPushAttrib (GL 2.1 table 6.32
    puts the maps in no group)."""

    orders: tuple = (1, 1)
    domain: tuple = (0.0, 1.0, 0.0, 1.0)  # u1, u2, v1, v2
    reciprocals: tuple = (0.0, 0.0)  # 1 / (u2 - u1), 1 / (v2 - v1) once a glMap set them
    points: np.ndarray = field(default_factory=lambda: np.zeros((1, 1, 1), np.float32))


def initial_eval_maps() -> dict[int, EvalMap]:
    """Every map as Mesa begins it: order 1, domain [0, 1], the initial control point; the
    reciprocals 0, as Mesa's context is allocated zeroed and _mesa_init_eval sets none."""
    maps = {}
    for target, k in (*MAP1_TARGETS.items(), *MAP2_TARGETS.items()):
        first = target if target in MAP1_TARGETS else target - E.GL_MAP2_COLOR_4 + E.GL_MAP1_COLOR_4
        point = np.array(_INITIAL_POINTS[first][:k], np.float32).reshape(1, 1, k)
        maps[target] = EvalMap(points=point)
    return maps


@dataclass
class EvalState:
    """GL_EVAL_BIT's values besides its enables (which live in Context.enabled): the grids
    of glMapGrid1 and glMapGrid2, float32, with the steps Mesa keeps (0 until a glMapGrid
    sets them: Mesa's _mesa_init_eval does not)."""

    grid1: tuple = (1, 0.0, 1.0)  # un, u1, u2
    grid1_step: float = 0.0
    grid2: tuple = (1, 0.0, 1.0, 1, 0.0, 1.0)  # un, u1, u2, vn, v1, v2
    grid2_steps: tuple = (0.0, 0.0)


@dataclass
class MultisampleState:
    """GL_MULTISAMPLE_BIT's values (its enables live in Context.enabled): glSampleCoverage's,
    kept though there is no multisample buffer (GL_SAMPLE_BUFFERS is 0, as llvmpipe's)."""

    coverage_value: float = 1.0  # clamped to [0, 1]
    coverage_invert: int = 0  # the GLboolean byte as given: Mesa reads it back unchanged


@dataclass
class AccumState:
    """GL_ACCUM_BUFFER_BIT: the clear value, clamped to [-1, 1] as given."""

    clear_value: tuple = (0.0, 0.0, 0.0, 0.0)


@dataclass
class StencilState:
    """GL_STENCIL_BUFFER_BIT (the enable lives in Context.enabled). The reference, masks
    and clear value are kept as given, as Mesa keeps them (GLint and GLuint); the test
    and the writes use their low bits."""

    func: int = E.GL_ALWAYS
    ref: int = 0
    value_mask: int = 0xFF  # Mesa's initial masks: the buffer's 8 bits
    fail: int = E.GL_KEEP
    depth_fail: int = E.GL_KEEP
    depth_pass: int = E.GL_KEEP
    write_mask: int = 0xFF
    clear_value: int = 0


@dataclass
class FogState:
    """GL_FOG_BIT (the enable lives in Context.enabled). ``color`` is clamped to [0, 1]
    as Mesa reads it back for an RGBA8 buffer."""

    mode: int = E.GL_EXP
    density: float = 1.0
    start: float = 0.0
    end: float = 1.0
    index: float = 0.0
    color: tuple = (0.0, 0.0, 0.0, 0.0)
    coord_src: int = E.GL_FRAGMENT_DEPTH


@dataclass
class HintState:
    """GL_HINT_BIT."""

    hints: dict = field(
        default_factory=lambda: {
            E.GL_PERSPECTIVE_CORRECTION_HINT: E.GL_DONT_CARE,
            E.GL_POINT_SMOOTH_HINT: E.GL_DONT_CARE,
            E.GL_LINE_SMOOTH_HINT: E.GL_DONT_CARE,
            E.GL_POLYGON_SMOOTH_HINT: E.GL_DONT_CARE,
            E.GL_FOG_HINT: E.GL_DONT_CARE,
            E.GL_GENERATE_MIPMAP_HINT: E.GL_DONT_CARE,
            E.GL_TEXTURE_COMPRESSION_HINT: E.GL_DONT_CARE,
        }
    )


@dataclass
class ListState:
    """GL_LIST_BIT."""

    base: int = 0


@dataclass
class ClientArray:
    """One vertex array: ``gl*Pointer`` state plus its enable (client state, not pushed by
    glPushAttrib). ``data`` keeps the caller's data as a flat numpy array of its type; with
    a buffer object bound to GL_ARRAY_BUFFER at the call the array is ``buffer``'s bytes
    from ``pointer`` on, read when drawing. ``pointer`` is what glGetPointerv gives: the
    offset, or the client memory's address."""

    size: int
    type: int = E.GL_FLOAT
    stride: int = 0
    data: np.ndarray | None = None
    enabled: bool = False
    buffer: Any = None  # a core.buffer_objects.BufferObject
    pointer: int = 0


def client_arrays() -> dict[int, ClientArray]:
    return {
        E.GL_VERTEX_ARRAY: ClientArray(size=4),
        E.GL_NORMAL_ARRAY: ClientArray(size=3),
        E.GL_COLOR_ARRAY: ClientArray(size=4),
        E.GL_TEXTURE_COORD_ARRAY: ClientArray(size=4),
        E.GL_EDGE_FLAG_ARRAY: ClientArray(size=1, type=E.GL_UNSIGNED_BYTE),  # GLboolean
        E.GL_INDEX_ARRAY: ClientArray(size=1),
        E.GL_FOG_COORD_ARRAY: ClientArray(size=1),
        E.GL_SECONDARY_COLOR_ARRAY: ClientArray(size=3),
    }


@dataclass
class PixelStoreState:
    """GL_CLIENT_PIXEL_STORE_BIT. glReadPixels and the polygon stipple honour the skips,
    row lengths and alignments, glReadPixels GL_PACK_SWAP_BYTES, the stipple
    GL_*_LSB_FIRST; GL_UNPACK_SWAP_BYTES is only stored (no command unpacks components)."""

    values: dict = field(
        default_factory=lambda: {
            E.GL_PACK_ALIGNMENT: 4,
            E.GL_UNPACK_ALIGNMENT: 4,
            E.GL_PACK_ROW_LENGTH: 0,
            E.GL_UNPACK_ROW_LENGTH: 0,
            E.GL_PACK_SKIP_ROWS: 0,
            E.GL_UNPACK_SKIP_ROWS: 0,
            E.GL_PACK_SKIP_PIXELS: 0,
            E.GL_UNPACK_SKIP_PIXELS: 0,
            E.GL_PACK_SWAP_BYTES: 0,
            E.GL_UNPACK_SWAP_BYTES: 0,
            E.GL_PACK_LSB_FIRST: 0,
            E.GL_UNPACK_LSB_FIRST: 0,
            # 3D images only (pixels/unpack.image_slices)
            E.GL_PACK_IMAGE_HEIGHT: 0,
            E.GL_UNPACK_IMAGE_HEIGHT: 0,
            E.GL_PACK_SKIP_IMAGES: 0,
            E.GL_UNPACK_SKIP_IMAGES: 0,
        }
    )


# Texturing's limits, Mesa 22.3 llvmpipe's: 2D textures up to 16384 texels a side (15
# levels); 8 fixed-function texture units (GL_MAX_TEXTURE_UNITS, GL_MAX_TEXTURE_COORDS),
# each with its texture coordinates, environment, texgen and texture matrix stack, and 192
# units glActiveTexture selects (GL_MAX_COMBINED_TEXTURE_IMAGE_UNITS), which past the
# eighth only bind textures (measured).
MAX_TEXTURE_UNITS = 8
MAX_COMBINED_TEXTURE_IMAGE_UNITS = 192
MAX_TEXTURE_LEVELS = 15
MAX_TEXTURE_SIZE = 1 << (MAX_TEXTURE_LEVELS - 1)
# 3D textures: up to 2048 texels a side, 12 levels (llvmpipe's LP_MAX_TEXTURE_3D_LEVELS).
MAX_3D_TEXTURE_LEVELS = 12
MAX_3D_TEXTURE_SIZE = 1 << (MAX_3D_TEXTURE_LEVELS - 1)
MAX_TEXTURE_LOD_BIAS = 16.0
TEXTURE_TARGETS = (E.GL_TEXTURE_1D, E.GL_TEXTURE_2D, E.GL_TEXTURE_3D, E.GL_TEXTURE_CUBE_MAP)
# A cube map's faces, each a 2D image target of glTexImage2D & co., in Mesa's face order.
CUBE_FACES = tuple(range(E.GL_TEXTURE_CUBE_MAP_POSITIVE_X, E.GL_TEXTURE_CUBE_MAP_NEGATIVE_Z + 1))
TEXTURE_COORDINATES = (E.GL_S, E.GL_T, E.GL_R, E.GL_Q)
# The capabilities each unit has of its own (glEnable applies them to the active unit).
TEXGEN_CAPABILITIES = (
    E.GL_TEXTURE_GEN_S, E.GL_TEXTURE_GEN_T, E.GL_TEXTURE_GEN_R, E.GL_TEXTURE_GEN_Q,
)  # fmt: skip
UNIT_CAPABILITIES = (
    E.GL_TEXTURE_1D, E.GL_TEXTURE_2D, E.GL_TEXTURE_3D, E.GL_TEXTURE_CUBE_MAP, *TEXGEN_CAPABILITIES,
)  # fmt: skip


def _initial_planes() -> list:
    """Texgen's initial object and eye planes: s = x, t = y, r = q = 0 (GL 2.1 table 6.22)."""
    return [(1.0, 0.0, 0.0, 0.0), (0.0, 1.0, 0.0, 0.0), (0.0, 0.0, 0.0, 0.0), (0.0, 0.0, 0.0, 0.0)]


@dataclass
class TextureState:
    """A texture unit's part of GL_TEXTURE_BIT (the bound objects' parameters are saved
    with it by glPushAttrib): the names bound to each target, the unit's enables, the
    environment, and texgen for s, t, r, q. The texture objects themselves are the
    context's (``Context.textures``)."""

    bound: dict = field(default_factory=lambda: dict.fromkeys(TEXTURE_TARGETS, 0))
    enables: dict = field(default_factory=lambda: dict.fromkeys(UNIT_CAPABILITIES, False))
    env_mode: int = E.GL_MODULATE
    env_color: tuple = (0.0, 0.0, 0.0, 0.0)
    lod_bias: float = 0.0  # the environment's (GL_TEXTURE_FILTER_CONTROL)
    combine: CombineState = COMBINE_DEFAULTS  # GL_COMBINE's functions, sources, operands
    # Calls that changed the unit's state (Mesa's PopAttribState: glPopAttrib restores the
    # group only when it changed since the push; api/attrib.py)
    changes: int = 0
    gen_modes: list = field(default_factory=lambda: [E.GL_EYE_LINEAR] * 4)
    object_planes: list = field(default_factory=_initial_planes)
    eye_planes: list = field(default_factory=_initial_planes)  # in eye coordinates


# Capabilities glEnable/glDisable accept, with their initial values. Only GL_DITHER and
# GL_MULTISAMPLE start enabled. Capabilities whose effect is not built yet are still
# recorded, so programs can set and query them.
INITIAL_CAPABILITIES: dict[int, bool] = {
    E.GL_ALPHA_TEST: False,
    E.GL_AUTO_NORMAL: False,
    E.GL_BLEND: False,
    E.GL_COLOR_LOGIC_OP: False,
    E.GL_COLOR_MATERIAL: False,
    E.GL_COLOR_SUM: False,
    E.GL_CULL_FACE: False,
    E.GL_DEPTH_TEST: False,
    E.GL_DITHER: True,
    E.GL_FOG: False,
    E.GL_INDEX_LOGIC_OP: False,
    E.GL_LIGHTING: False,
    E.GL_LINE_SMOOTH: False,
    E.GL_LINE_STIPPLE: False,
    E.GL_MULTISAMPLE: True,
    E.GL_NORMALIZE: False,
    E.GL_POINT_SMOOTH: False,
    E.GL_POLYGON_OFFSET_FILL: False,
    E.GL_POLYGON_OFFSET_LINE: False,
    E.GL_POLYGON_OFFSET_POINT: False,
    E.GL_POLYGON_SMOOTH: False,
    E.GL_POLYGON_STIPPLE: False,
    E.GL_RESCALE_NORMAL: False,
    E.GL_SAMPLE_ALPHA_TO_COVERAGE: False,
    E.GL_SAMPLE_ALPHA_TO_ONE: False,
    E.GL_SAMPLE_COVERAGE: False,
    E.GL_SCISSOR_TEST: False,
    E.GL_STENCIL_TEST: False,
    **{E.GL_LIGHT0 + i: False for i in range(8)},
    **{E.GL_CLIP_PLANE0 + i: False for i in range(MAX_CLIP_PLANES)},
    **{E.GL_MAP1_COLOR_4 + i: False for i in range(9)},
    **{E.GL_MAP2_COLOR_4 + i: False for i in range(9)},
}


# Line and point limits, the values Mesa 22.3's llvmpipe reports (aliased and smooth alike).
LINE_WIDTH_RANGE = (1.0, 255.0)
POINT_SIZE_RANGE = (1.0, 255.0)
WIDTH_GRANULARITY = float(np.float32(0.1))  # GL_LINE_WIDTH_ and GL_POINT_SIZE_GRANULARITY


@dataclass
class LineState:
    """GL_LINE_BIT (smooth lines are not built yet)."""

    width: float = 1.0
    stipple_factor: int = 1
    stipple_pattern: int = 0xFFFF


@dataclass
class PointState:
    """GL_POINT_BIT (GL_POINT_SMOOTH lives in Context.enabled): the size and the point
    parameters (GL 1.4), Mesa's initial values."""

    size: float = 1.0
    size_min: float = 0.0
    size_max: float = 255.0
    fade_threshold: float = 1.0  # stored: it fades only multisampled points
    distance_attenuation: tuple = (1.0, 0.0, 0.0)  # constant, linear, quadratic

    @property
    def attenuated(self) -> bool:
        return self.distance_attenuation != (1.0, 0.0, 0.0)


MAX_NAME_STACK_DEPTH = 64
# Mesa's depths in a hit record: the float32 depth times (float)0xffffffff = 2^32, made an
# unsigned int as x86-64 converts it (through 64 bits: a depth of 1 wraps to 0).
_HIT_SCALE = np.float32(4294967295.0)


@dataclass
class SelectionState:
    """Selection (GL 2.1 section 5.2), as Mesa's ``feedback.c`` keeps it: the buffer
    glSelectBuffer named (``buffer``: the uint32 array GL writes, ``given``: the object the
    program gave, which PyOpenGL's glRenderMode reads back), its size, the values written
    (``count``: past the size on overflow), the hits, the name stack and the pending hit's
    depths (float32). No attribute group holds it."""

    buffer: np.ndarray | None = None
    given: object = None
    size: int = 0
    count: int = 0
    hits: int = 0
    names: list = field(default_factory=list)
    hit: bool = False
    min_z: float = 1.0
    max_z: float = 0.0

    def update_hit(self, z: np.ndarray) -> None:
        """Mesa's ``_mesa_update_hitflag`` for each of the float32 depths ``z``."""
        if len(z):
            low, high = np.float32(np.min(z)), np.float32(np.max(z))
            self.hit = True
            self.min_z = min(self.min_z, float(low))
            self.max_z = max(self.max_z, float(high))

    def write_hit_record(self) -> None:
        """Mesa's ``update_hit_record``: the pending hit, if any, as a record (the names'
        count, the depths scaled to 32 bits, the names), as much of it as fits."""
        if not self.hit:
            return
        depths = [int(np.float32(z) * _HIT_SCALE) & 0xFFFFFFFF for z in (self.min_z, self.max_z)]
        record = [len(self.names), *depths, *self.names]
        buffer = self.buffer
        if buffer is not None and self.count < min(self.size, len(buffer)):
            kept = record[: min(self.size, len(buffer)) - self.count]
            buffer[self.count : self.count + len(kept)] = kept
        self.count += len(record)
        self.hit, self.min_z, self.max_z = False, 1.0, -1.0
        self.hits += 1

    def reset_names(self) -> None:
        """The name stack emptied, no hit pending (Mesa's ``reset_name_stack_to_empty``)."""
        self.names, self.hit, self.min_z, self.max_z = [], False, 1.0, 0.0


# glFeedbackBuffer's types: what each vertex holds after x and y (z, w, color, texture).
FEEDBACK_TYPES = {
    E.GL_2D: (False, False, False, False),
    E.GL_3D: (True, False, False, False),
    E.GL_3D_COLOR: (True, False, True, False),
    E.GL_3D_COLOR_TEXTURE: (True, False, True, True),
    E.GL_4D_COLOR_TEXTURE: (True, True, True, True),
}


@dataclass
class FeedbackState:
    """Feedback (GL 2.1 section 5.3), as Mesa keeps it: the type, the buffer (float32;
    ``given`` and ``given_type`` as for selection: what PyOpenGL's glRenderMode parses),
    its size and the values written (past the size on overflow). ``line_reset`` is Mesa's
    feedback stage's flag: the next line is a GL_LINE_RESET_TOKEN (set by polygons drawn
    as lines where a primitive starts; the stage lives as long as the context)."""

    type: int = E.GL_2D
    buffer: np.ndarray | None = None
    given: object = None
    given_type: int | None = None
    size: int = 0
    count: int = 0
    line_reset: bool = False

    def write(self, values: np.ndarray) -> None:
        """``values`` (float32) after those written, as much as fits (Mesa's
        ``_mesa_feedback_token`` for each)."""
        buffer = self.buffer
        room = 0 if buffer is None else min(self.size, len(buffer)) - self.count
        if room > 0:
            kept = values[:room]
            buffer[self.count : self.count + len(kept)] = kept
        self.count += len(values)
