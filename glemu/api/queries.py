"""State queries: glGetError, glGetString and glGet{Boolean,Integer,Float,Double}v.

Every queryable value is one row of ``STATE``: how to read it from the context and its kind,
which decides the conversions of GL 2.1 section 6.1.2 (as Mesa's ``get.c`` performs them).
The PyOpenGL layer gives the results numpy's types and PyOpenGL's shapes.
"""

from __future__ import annotations

from collections.abc import Callable
from typing import Any

import numpy as np

from ..core import enums as E
from ..core import state as S
from ..core.context import Context
from ..core.dirty import Dirty
from ..core.version import __version__
from ..pixels import compressed
from ..vertex.batch import texcoord_attribute
from .command import gl_command
from .convert import c_integer
from .flush import flush_current

_INT32 = np.dtype(np.int32)

INT, UINT, ENUM, BOOL = "int", "uint", "enum", "bool"
FLOAT, NORMALIZED, MATRIX = "float", "normalized", "matrix"

Getter = Callable[[Context], Any]


def _const(*values: Any) -> Getter:
    return lambda ctx: values


def _matrix(mode: int) -> Getter:
    return lambda ctx: np.asarray(ctx.stacks[mode][-1]).T.reshape(-1)  # column-major, as GL


def _transpose_matrix(mode: int) -> Getter:
    return lambda ctx: np.asarray(ctx.stacks[mode][-1]).reshape(-1)  # row-major (TRANSPOSE_*)


def _depth(mode: int) -> Getter:
    return lambda ctx: (len(ctx.stacks[mode]),)


def _array_state(array: int, attribute: str) -> Getter:
    return lambda ctx: (getattr(ctx.arrays[array], attribute),)


def _name_of(buffer: Any) -> int:
    return 0 if buffer is None else buffer.name


def _pixel_mode(attribute: str, index: int | None = None) -> Getter:
    """A glPixelTransfer or glPixelZoom value (``index``: of a tuple of them)."""
    if index is None:
        return lambda ctx: (getattr(ctx.pixel_mode, attribute),)
    return lambda ctx: (getattr(ctx.pixel_mode, attribute)[index],)


STATE: dict[int, tuple[Getter, str]] = {
    # current values
    E.GL_CURRENT_COLOR: (lambda ctx: ctx.current.color, NORMALIZED),
    E.GL_CURRENT_NORMAL: (lambda ctx: ctx.current.normal, NORMALIZED),
    E.GL_CURRENT_TEXTURE_COORDS: (
        lambda ctx: getattr(ctx.current, texcoord_attribute(ctx.active_texture)),
        FLOAT,
    ),
    E.GL_CURRENT_FOG_COORD: (lambda ctx: ctx.current.fog_coord, FLOAT),
    E.GL_CURRENT_SECONDARY_COLOR: (lambda ctx: ctx.current.secondary_color, NORMALIZED),
    E.GL_CURRENT_INDEX: (lambda ctx: ctx.current.index, FLOAT),
    E.GL_EDGE_FLAG: (lambda ctx: (ctx.current.edge_flag[0] == 1.0,), BOOL),
    E.GL_CURRENT_RASTER_POSITION: (lambda ctx: ctx.raster.position, FLOAT),
    E.GL_CURRENT_RASTER_DISTANCE: (lambda ctx: (ctx.raster.distance,), FLOAT),
    E.GL_CURRENT_RASTER_COLOR: (lambda ctx: ctx.raster.color, NORMALIZED),
    E.GL_CURRENT_RASTER_TEXTURE_COORDS: (
        lambda ctx: ctx.raster.texcoords[ctx.active_texture],
        FLOAT,
    ),
    E.GL_CURRENT_RASTER_POSITION_VALID: (lambda ctx: (ctx.raster.valid,), BOOL),
    E.GL_CURRENT_RASTER_INDEX: (_const(1.0), FLOAT),  # Mesa's constant in an RGBA context
    # transform
    E.GL_MATRIX_MODE: (lambda ctx: (ctx.transform.matrix_mode,), ENUM),
    E.GL_MODELVIEW_MATRIX: (_matrix(E.GL_MODELVIEW), MATRIX),
    E.GL_PROJECTION_MATRIX: (_matrix(E.GL_PROJECTION), MATRIX),
    E.GL_TEXTURE_MATRIX: (_matrix(E.GL_TEXTURE), MATRIX),
    E.GL_TRANSPOSE_MODELVIEW_MATRIX: (_transpose_matrix(E.GL_MODELVIEW), MATRIX),
    E.GL_TRANSPOSE_PROJECTION_MATRIX: (_transpose_matrix(E.GL_PROJECTION), MATRIX),
    # unit 0's, whichever is active, as Mesa's get table reads it (texture-transpose-unit-0)
    E.GL_TRANSPOSE_TEXTURE_MATRIX: (
        lambda ctx: np.asarray(ctx.texture_stacks[0][-1]).reshape(-1),
        MATRIX,
    ),
    E.GL_MODELVIEW_STACK_DEPTH: (_depth(E.GL_MODELVIEW), INT),
    E.GL_PROJECTION_STACK_DEPTH: (_depth(E.GL_PROJECTION), INT),
    E.GL_TEXTURE_STACK_DEPTH: (_depth(E.GL_TEXTURE), INT),
    E.GL_VIEWPORT: (
        lambda ctx: (ctx.viewport.x, ctx.viewport.y, ctx.viewport.width, ctx.viewport.height),
        INT,
    ),
    E.GL_DEPTH_RANGE: (lambda ctx: (ctx.viewport.near, ctx.viewport.far), NORMALIZED),
    # rasterization and fragments
    E.GL_CULL_FACE_MODE: (lambda ctx: (ctx.polygon.cull_face_mode,), ENUM),
    E.GL_FRONT_FACE: (lambda ctx: (ctx.polygon.front_face,), ENUM),
    E.GL_SHADE_MODEL: (lambda ctx: (ctx.lighting.shade_model,), ENUM),
    E.GL_POLYGON_MODE: (lambda ctx: (ctx.polygon.front_mode, ctx.polygon.back_mode), ENUM),
    E.GL_POLYGON_OFFSET_FACTOR: (lambda ctx: (ctx.polygon.offset_factor,), FLOAT),
    E.GL_POLYGON_OFFSET_UNITS: (lambda ctx: (ctx.polygon.offset_units,), FLOAT),
    E.GL_LINE_STIPPLE_PATTERN: (lambda ctx: (ctx.line.stipple_pattern,), INT),
    E.GL_LINE_STIPPLE_REPEAT: (lambda ctx: (ctx.line.stipple_factor,), INT),
    E.GL_SCISSOR_BOX: (lambda ctx: ctx.scissor.box, INT),
    # lighting
    E.GL_LIGHT_MODEL_AMBIENT: (lambda ctx: ctx.lighting.model_ambient, NORMALIZED),
    E.GL_LIGHT_MODEL_LOCAL_VIEWER: (lambda ctx: (ctx.lighting.local_viewer,), BOOL),
    E.GL_LIGHT_MODEL_TWO_SIDE: (lambda ctx: (ctx.lighting.two_side,), BOOL),
    E.GL_LIGHT_MODEL_COLOR_CONTROL: (lambda ctx: (ctx.lighting.color_control,), ENUM),
    E.GL_COLOR_MATERIAL_FACE: (lambda ctx: (ctx.lighting.color_material_face,), ENUM),
    E.GL_COLOR_MATERIAL_PARAMETER: (lambda ctx: (ctx.lighting.color_material_mode,), ENUM),
    E.GL_MAX_LIGHTS: (_const(S.MAX_LIGHTS), INT),
    E.GL_MAX_CLIP_PLANES: (_const(S.MAX_CLIP_PLANES), INT),
    E.GL_ATTRIB_STACK_DEPTH: (lambda ctx: (len(ctx.attrib_stack),), INT),
    E.GL_CLIENT_ATTRIB_STACK_DEPTH: (lambda ctx: (len(ctx.client_attrib_stack),), INT),
    E.GL_MAX_ATTRIB_STACK_DEPTH: (_const(16), INT),
    E.GL_MAX_CLIENT_ATTRIB_STACK_DEPTH: (_const(16), INT),
    E.GL_DEPTH_FUNC: (lambda ctx: (ctx.depth.func,), ENUM),
    E.GL_DEPTH_WRITEMASK: (lambda ctx: (ctx.depth.mask,), BOOL),
    E.GL_SAMPLE_COVERAGE_VALUE: (lambda ctx: (ctx.multisample.coverage_value,), FLOAT),
    E.GL_SAMPLE_COVERAGE_INVERT: (lambda ctx: (ctx.multisample.coverage_invert,), BOOL),
    E.GL_DEPTH_CLEAR_VALUE: (lambda ctx: (ctx.depth.clear_value,), NORMALIZED),
    E.GL_COLOR_CLEAR_VALUE: (lambda ctx: ctx.color_buffer.clear_color, NORMALIZED),
    E.GL_COLOR_WRITEMASK: (lambda ctx: ctx.color_buffer.color_mask, BOOL),
    E.GL_ALPHA_TEST_FUNC: (lambda ctx: (ctx.color_buffer.alpha_func,), ENUM),
    E.GL_ALPHA_TEST_REF: (lambda ctx: (ctx.color_buffer.alpha_ref,), NORMALIZED),
    E.GL_BLEND_SRC: (lambda ctx: (ctx.color_buffer.blend_func[0],), ENUM),
    E.GL_BLEND_DST: (lambda ctx: (ctx.color_buffer.blend_func[1],), ENUM),
    E.GL_BLEND_SRC_RGB: (lambda ctx: (ctx.color_buffer.blend_func[0],), ENUM),
    E.GL_BLEND_DST_RGB: (lambda ctx: (ctx.color_buffer.blend_func[1],), ENUM),
    E.GL_BLEND_SRC_ALPHA: (lambda ctx: (ctx.color_buffer.blend_func[2],), ENUM),
    E.GL_BLEND_DST_ALPHA: (lambda ctx: (ctx.color_buffer.blend_func[3],), ENUM),
    E.GL_BLEND_EQUATION: (lambda ctx: (ctx.color_buffer.blend_equation,), ENUM),
    E.GL_BLEND_COLOR: (lambda ctx: ctx.color_buffer.blend_color, NORMALIZED),
    E.GL_LOGIC_OP_MODE: (lambda ctx: (ctx.color_buffer.logic_op,), ENUM),
    E.GL_FOG_MODE: (lambda ctx: (ctx.fog.mode,), ENUM),
    E.GL_FOG_DENSITY: (lambda ctx: (ctx.fog.density,), FLOAT),
    E.GL_FOG_START: (lambda ctx: (ctx.fog.start,), FLOAT),
    E.GL_FOG_END: (lambda ctx: (ctx.fog.end,), FLOAT),
    E.GL_FOG_INDEX: (lambda ctx: (ctx.fog.index,), FLOAT),
    E.GL_FOG_COLOR: (lambda ctx: ctx.fog.color, NORMALIZED),
    E.GL_FOG_COORD_SRC: (lambda ctx: (ctx.fog.coord_src,), ENUM),
    E.GL_STENCIL_CLEAR_VALUE: (lambda ctx: (ctx.stencil.clear_value,), INT),
    E.GL_STENCIL_FUNC: (lambda ctx: (ctx.stencil.func,), ENUM),
    # Mesa reads the reference back clamped to the buffer's range, the masks as given.
    E.GL_STENCIL_REF: (lambda ctx: (min(max(ctx.stencil.ref, 0), ctx.stencil_max),), INT),
    E.GL_STENCIL_VALUE_MASK: (lambda ctx: (ctx.stencil.value_mask,), UINT),
    E.GL_STENCIL_WRITEMASK: (lambda ctx: (ctx.stencil.write_mask,), UINT),
    E.GL_STENCIL_FAIL: (lambda ctx: (ctx.stencil.fail,), ENUM),
    E.GL_STENCIL_PASS_DEPTH_FAIL: (lambda ctx: (ctx.stencil.depth_fail,), ENUM),
    E.GL_STENCIL_PASS_DEPTH_PASS: (lambda ctx: (ctx.stencil.depth_pass,), ENUM),
    # GLuints Mesa reads back as GLints (the initial mask ~0 as -1).
    E.GL_INDEX_WRITEMASK: (lambda ctx: (c_integer(ctx.color_buffer.index_mask, _INT32),), INT),
    E.GL_INDEX_CLEAR_VALUE: (lambda ctx: (c_integer(ctx.color_buffer.clear_index, _INT32),), INT),
    E.GL_LINE_WIDTH: (lambda ctx: (ctx.line.width,), FLOAT),
    E.GL_POINT_SIZE: (lambda ctx: (ctx.point.size,), FLOAT),
    E.GL_POINT_SIZE_MIN: (lambda ctx: (ctx.point.size_min,), FLOAT),
    E.GL_POINT_SIZE_MAX: (lambda ctx: (ctx.point.size_max,), FLOAT),
    E.GL_POINT_FADE_THRESHOLD_SIZE: (lambda ctx: (ctx.point.fade_threshold,), FLOAT),
    E.GL_POINT_DISTANCE_ATTENUATION: (lambda ctx: ctx.point.distance_attenuation, FLOAT),
    # display lists
    # A GLuint, which Mesa reads back as a GLint (glListBase(-1) gives -1).
    E.GL_LIST_BASE: (lambda ctx: (c_integer(ctx.list_state.base, _INT32),), INT),
    E.GL_LIST_INDEX: (lambda ctx: (ctx.compiling_name,), INT),
    E.GL_LIST_MODE: (
        lambda ctx: (
            0
            if ctx.compiling is None
            else E.GL_COMPILE_AND_EXECUTE
            if ctx.compile_and_execute
            else E.GL_COMPILE,
        ),
        ENUM,
    ),
    # selection and feedback
    E.GL_RENDER_MODE: (lambda ctx: (ctx.render_mode,), ENUM),
    E.GL_SELECTION_BUFFER_SIZE: (lambda ctx: (ctx.selection.size,), INT),
    E.GL_NAME_STACK_DEPTH: (lambda ctx: (len(ctx.selection.names),), INT),
    E.GL_MAX_NAME_STACK_DEPTH: (_const(S.MAX_NAME_STACK_DEPTH), INT),
    E.GL_FEEDBACK_BUFFER_SIZE: (lambda ctx: (ctx.feedback.size,), INT),
    E.GL_FEEDBACK_BUFFER_TYPE: (lambda ctx: (ctx.feedback.type,), ENUM),
    # framebuffer and implementation limits, as Mesa's llvmpipe reports them
    E.GL_RED_BITS: (_const(8), INT),
    E.GL_GREEN_BITS: (_const(8), INT),
    E.GL_BLUE_BITS: (_const(8), INT),
    E.GL_ALPHA_BITS: (_const(8), INT),
    E.GL_DEPTH_BITS: (lambda ctx: (24 if ctx.has_depth_buffer else 0,), INT),
    E.GL_STENCIL_BITS: (lambda ctx: (ctx.stencil_bits,), INT),
    E.GL_ACCUM_RED_BITS: (lambda ctx: (ctx.accum_bits,), INT),
    E.GL_ACCUM_GREEN_BITS: (lambda ctx: (ctx.accum_bits,), INT),
    E.GL_ACCUM_BLUE_BITS: (lambda ctx: (ctx.accum_bits,), INT),
    E.GL_ACCUM_ALPHA_BITS: (lambda ctx: (ctx.accum_bits,), INT),
    E.GL_ACCUM_CLEAR_VALUE: (lambda ctx: ctx.accum.clear_value, NORMALIZED),
    E.GL_INDEX_BITS: (_const(0), INT),
    E.GL_RGBA_MODE: (_const(True), BOOL),
    E.GL_INDEX_MODE: (_const(False), BOOL),
    E.GL_DOUBLEBUFFER: (lambda ctx: (ctx.double_buffer,), BOOL),
    E.GL_STEREO: (_const(False), BOOL),
    E.GL_AUX_BUFFERS: (_const(0), INT),
    E.GL_SAMPLE_BUFFERS: (_const(0), INT),
    E.GL_SAMPLES: (_const(0), INT),
    E.GL_DRAW_BUFFER: (lambda ctx: (ctx.color_buffer.draw_buffer,), ENUM),
    E.GL_READ_BUFFER: (lambda ctx: (ctx.pixel_mode.read_buffer,), ENUM),
    # pixel transfer and zoom (the pixel maps' sizes follow the table)
    **{
        pname: (_pixel_mode(name, i), FLOAT)
        for name, pnames in (
            ("scale", (E.GL_RED_SCALE, E.GL_GREEN_SCALE, E.GL_BLUE_SCALE, E.GL_ALPHA_SCALE)),
            ("bias", (E.GL_RED_BIAS, E.GL_GREEN_BIAS, E.GL_BLUE_BIAS, E.GL_ALPHA_BIAS)),
            ("zoom", (E.GL_ZOOM_X, E.GL_ZOOM_Y)),
        )
        for i, pname in enumerate(pnames)
    },
    E.GL_DEPTH_SCALE: (_pixel_mode("depth_scale"), FLOAT),
    E.GL_DEPTH_BIAS: (_pixel_mode("depth_bias"), FLOAT),
    E.GL_INDEX_SHIFT: (_pixel_mode("index_shift"), INT),
    E.GL_INDEX_OFFSET: (_pixel_mode("index_offset"), INT),
    E.GL_MAP_COLOR: (_pixel_mode("map_color"), BOOL),
    E.GL_MAP_STENCIL: (_pixel_mode("map_stencil"), BOOL),
    E.GL_MAX_PIXEL_MAP_TABLE: (_const(S.MAX_PIXEL_MAP_TABLE), INT),
    E.GL_SUBPIXEL_BITS: (_const(S.SUBPIXEL_BITS), INT),
    E.GL_MAX_MODELVIEW_STACK_DEPTH: (_const(S.MAX_MODELVIEW_STACK_DEPTH), INT),
    E.GL_MAX_PROJECTION_STACK_DEPTH: (_const(S.MAX_PROJECTION_STACK_DEPTH), INT),
    E.GL_MAX_TEXTURE_STACK_DEPTH: (_const(S.MAX_TEXTURE_STACK_DEPTH), INT),
    E.GL_MAX_LIST_NESTING: (_const(S.MAX_LIST_NESTING), INT),
    E.GL_MAX_TEXTURE_SIZE: (_const(S.MAX_TEXTURE_SIZE), INT),
    E.GL_MAX_TEXTURE_LOD_BIAS: (_const(S.MAX_TEXTURE_LOD_BIAS), FLOAT),
    E.GL_NUM_COMPRESSED_TEXTURE_FORMATS: (_const(len(compressed.LISTED)), INT),
    E.GL_COMPRESSED_TEXTURE_FORMATS: (_const(*compressed.LISTED), ENUM),
    E.GL_ACTIVE_TEXTURE: (lambda ctx: (E.GL_TEXTURE0 + ctx.active_texture,), ENUM),
    E.GL_CLIENT_ACTIVE_TEXTURE: (lambda ctx: (E.GL_TEXTURE0 + ctx.client_active_texture,), ENUM),
    E.GL_MAX_TEXTURE_UNITS: (_const(S.MAX_TEXTURE_UNITS), INT),
    E.GL_TEXTURE_BINDING_1D: (lambda ctx: (ctx.texture.bound[E.GL_TEXTURE_1D],), INT),
    E.GL_TEXTURE_BINDING_2D: (lambda ctx: (ctx.texture.bound[E.GL_TEXTURE_2D],), INT),
    E.GL_TEXTURE_BINDING_3D: (lambda ctx: (ctx.texture.bound[E.GL_TEXTURE_3D],), INT),
    E.GL_MAX_3D_TEXTURE_SIZE: (_const(S.MAX_3D_TEXTURE_SIZE), INT),
    E.GL_TEXTURE_BINDING_CUBE_MAP: (
        lambda ctx: (ctx.texture.bound[E.GL_TEXTURE_CUBE_MAP],),
        INT,
    ),
    E.GL_MAX_CUBE_MAP_TEXTURE_SIZE: (_const(S.MAX_TEXTURE_SIZE), INT),
    E.GL_MAX_VIEWPORT_DIMS: (_const(S.MAX_VIEWPORT_DIMS, S.MAX_VIEWPORT_DIMS), INT),
    # glDrawRangeElements' recommended limits: Mesa's Const.MaxArrayLockSize
    E.GL_MAX_ELEMENTS_VERTICES: (_const(3000), INT),
    E.GL_MAX_ELEMENTS_INDICES: (_const(3000), INT),
    E.GL_LINE_WIDTH_RANGE: (_const(*S.LINE_WIDTH_RANGE), FLOAT),
    E.GL_ALIASED_LINE_WIDTH_RANGE: (_const(*S.LINE_WIDTH_RANGE), FLOAT),
    E.GL_LINE_WIDTH_GRANULARITY: (_const(S.WIDTH_GRANULARITY), FLOAT),
    E.GL_POINT_SIZE_RANGE: (_const(*S.POINT_SIZE_RANGE), FLOAT),
    E.GL_ALIASED_POINT_SIZE_RANGE: (_const(*S.POINT_SIZE_RANGE), FLOAT),
    E.GL_POINT_SIZE_GRANULARITY: (_const(S.WIDTH_GRANULARITY), FLOAT),
    # client state
    E.GL_VERTEX_ARRAY_SIZE: (_array_state(E.GL_VERTEX_ARRAY, "size"), INT),
    E.GL_VERTEX_ARRAY_TYPE: (_array_state(E.GL_VERTEX_ARRAY, "type"), ENUM),
    E.GL_VERTEX_ARRAY_STRIDE: (_array_state(E.GL_VERTEX_ARRAY, "stride"), INT),
    E.GL_NORMAL_ARRAY_TYPE: (_array_state(E.GL_NORMAL_ARRAY, "type"), ENUM),
    E.GL_NORMAL_ARRAY_STRIDE: (_array_state(E.GL_NORMAL_ARRAY, "stride"), INT),
    E.GL_COLOR_ARRAY_SIZE: (_array_state(E.GL_COLOR_ARRAY, "size"), INT),
    E.GL_COLOR_ARRAY_TYPE: (_array_state(E.GL_COLOR_ARRAY, "type"), ENUM),
    E.GL_COLOR_ARRAY_STRIDE: (_array_state(E.GL_COLOR_ARRAY, "stride"), INT),
    E.GL_TEXTURE_COORD_ARRAY_SIZE: (_array_state(E.GL_TEXTURE_COORD_ARRAY, "size"), INT),
    E.GL_TEXTURE_COORD_ARRAY_TYPE: (_array_state(E.GL_TEXTURE_COORD_ARRAY, "type"), ENUM),
    E.GL_TEXTURE_COORD_ARRAY_STRIDE: (_array_state(E.GL_TEXTURE_COORD_ARRAY, "stride"), INT),
    E.GL_EDGE_FLAG_ARRAY_STRIDE: (_array_state(E.GL_EDGE_FLAG_ARRAY, "stride"), INT),
    E.GL_INDEX_ARRAY_TYPE: (_array_state(E.GL_INDEX_ARRAY, "type"), ENUM),
    E.GL_INDEX_ARRAY_STRIDE: (_array_state(E.GL_INDEX_ARRAY, "stride"), INT),
    E.GL_FOG_COORD_ARRAY_TYPE: (_array_state(E.GL_FOG_COORD_ARRAY, "type"), ENUM),
    E.GL_FOG_COORD_ARRAY_STRIDE: (_array_state(E.GL_FOG_COORD_ARRAY, "stride"), INT),
    E.GL_SECONDARY_COLOR_ARRAY_SIZE: (_array_state(E.GL_SECONDARY_COLOR_ARRAY, "size"), INT),
    E.GL_SECONDARY_COLOR_ARRAY_TYPE: (_array_state(E.GL_SECONDARY_COLOR_ARRAY, "type"), ENUM),
    E.GL_SECONDARY_COLOR_ARRAY_STRIDE: (_array_state(E.GL_SECONDARY_COLOR_ARRAY, "stride"), INT),
    # buffer objects: the bindings' names (an array keeps the object its pointer was given
    # in, deleted or not)
    E.GL_ARRAY_BUFFER_BINDING: (lambda ctx: (_name_of(ctx.array_buffer),), INT),
    E.GL_ELEMENT_ARRAY_BUFFER_BINDING: (lambda ctx: (_name_of(ctx.element_buffer),), INT),
    **{
        binding: ((lambda a: lambda ctx: (_name_of(ctx.arrays[a].buffer),))(array), INT)
        for binding, array in (
            (E.GL_VERTEX_ARRAY_BUFFER_BINDING, E.GL_VERTEX_ARRAY),
            (E.GL_NORMAL_ARRAY_BUFFER_BINDING, E.GL_NORMAL_ARRAY),
            (E.GL_COLOR_ARRAY_BUFFER_BINDING, E.GL_COLOR_ARRAY),
            (E.GL_INDEX_ARRAY_BUFFER_BINDING, E.GL_INDEX_ARRAY),
            (E.GL_TEXTURE_COORD_ARRAY_BUFFER_BINDING, E.GL_TEXTURE_COORD_ARRAY),
            (E.GL_EDGE_FLAG_ARRAY_BUFFER_BINDING, E.GL_EDGE_FLAG_ARRAY),
            (E.GL_SECONDARY_COLOR_ARRAY_BUFFER_BINDING, E.GL_SECONDARY_COLOR_ARRAY),
            (E.GL_FOG_COORD_ARRAY_BUFFER_BINDING, E.GL_FOG_COORD_ARRAY),
        )
    },
}
# Every capability reads back as a boolean, and so does every client array's enable.
for _cap in S.INITIAL_CAPABILITIES:
    STATE[_cap] = ((lambda cap: lambda ctx: (ctx.enabled[cap],))(_cap), BOOL)
for _cap in S.UNIT_CAPABILITIES:  # the active unit's (false past the fixed-function units)
    STATE[_cap] = (
        (lambda cap: lambda ctx: (ctx.active_texture < S.MAX_TEXTURE_UNITS
                                  and ctx.texture.enables[cap],))(_cap),
        BOOL,
    )  # fmt: skip
for _array in S.client_arrays():
    STATE[_array] = ((lambda a: lambda ctx: (ctx.arrays[a].enabled,))(_array), BOOL)
for _pname in S.PixelStoreState().values:
    STATE[_pname] = ((lambda p: lambda ctx: (ctx.pixel_store.values[p],))(_pname), INT)
for _target in S.HintState().hints:
    STATE[_target] = ((lambda t: lambda ctx: (ctx.hints.hints[t],))(_target), ENUM)
# evaluators (their enables are capabilities)
STATE[E.GL_MAP1_GRID_DOMAIN] = (lambda ctx: ctx.evaluation.grid1[1:], FLOAT)
STATE[E.GL_MAP1_GRID_SEGMENTS] = (lambda ctx: ctx.evaluation.grid1[:1], INT)
STATE[E.GL_MAP2_GRID_DOMAIN] = (
    lambda ctx: ctx.evaluation.grid2[1:3] + ctx.evaluation.grid2[4:],
    FLOAT,
)
STATE[E.GL_MAP2_GRID_SEGMENTS] = (lambda ctx: ctx.evaluation.grid2[::3], INT)
STATE[E.GL_MAX_EVAL_ORDER] = (_const(S.MAX_EVAL_ORDER), INT)
for _map in S.PIXEL_MAPS:  # GL_PIXEL_MAP_I_TO_I_SIZE is GL_PIXEL_MAP_I_TO_I + 0x40, ...
    STATE[_map + 0x40] = ((lambda m: lambda ctx: (len(ctx.pixel_maps.maps[m]),))(_map), INT)


# State Mesa keeps in double precision; the rest of the float state is GLfloat.
_KEPT_IN_DOUBLE = frozenset({E.GL_DEPTH_CLEAR_VALUE, E.GL_DEPTH_RANGE})


def round_half_away(x: float) -> int:
    """Mesa's IROUND (lroundf): to the nearest integer, halves away from zero."""
    if not abs(x) < 2.0**63:  # lroundf gives LONG_MIN, whose low 32 bits are 0
        return 0
    return int(np.sign(x) * np.floor(abs(x) + 0.5))


def scaled_to_int(x: float) -> int:
    """Mesa's FLOAT_TO_INT: [-1, 1] onto the integer range by truncation; out of range (and
    NaN) gives INT_MIN, as the x86 conversion Mesa compiles to does."""
    scaled = 2147483647.0 * x
    if not -2147483648.0 <= scaled < 2147483648.0:
        return -2147483648
    return int(scaled)


def _as_integers(values: Any, kind: str) -> np.ndarray:
    if kind in (NORMALIZED, MATRIX):
        # Matrices too: GL 2.1 section 6.1.2 says they are rounded, Mesa scales them like
        # colors (see conformance/MESA_DEVIATIONS.md).
        converted = [scaled_to_int(float(v)) for v in values]
    elif kind == FLOAT:
        converted = [round_half_away(float(v)) for v in values]
    elif kind == BOOL:
        converted = [_boolean_byte(v) for v in values]
    elif kind == UINT:  # a GLuint beyond GLint's range reads as INT_MAX (Mesa's get.c)
        converted = [min(int(v), 2147483647) for v in values]
    else:
        converted = [int(v) for v in values]
    return np.array(converted, np.int64).astype(np.int32)


def _boolean_byte(value: Any) -> int:
    """A boolean state value as the GLboolean byte Mesa keeps: glDepthMask(2) reads back
    as 2 through glGetBooleanv, glGetIntegerv and glGetDoublev."""
    return int(value) & 0xFF


# The current values: a glGet of one flushes Mesa's vbo vertex (api/flush.py).
_CURRENT_VALUES = frozenset(
    {
        E.GL_CURRENT_COLOR,
        E.GL_CURRENT_NORMAL,
        E.GL_CURRENT_TEXTURE_COORDS,
        E.GL_CURRENT_INDEX,
        E.GL_EDGE_FLAG,
        E.GL_CURRENT_FOG_COORD,
        E.GL_CURRENT_SECONDARY_COLOR,
    }
)


# The state only the units with texture coordinates have, with the error glGet sets past
# them (Mesa's get.c, measured).
_COORDINATE_UNIT_STATE = {
    E.GL_CURRENT_TEXTURE_COORDS: E.GL_INVALID_OPERATION,
    E.GL_CURRENT_RASTER_TEXTURE_COORDS: E.GL_INVALID_OPERATION,
    E.GL_TEXTURE_MATRIX: E.GL_INVALID_OPERATION,
    E.GL_TEXTURE_STACK_DEPTH: E.GL_INVALID_OPERATION,
    **dict.fromkeys(S.TEXGEN_CAPABILITIES, E.GL_INVALID_VALUE),
}


def get_values(ctx: Context, pname: int, as_type: str) -> np.ndarray | None:
    """The state value ``pname`` converted for glGet{as_type}v, flat; None (and
    GL_INVALID_ENUM) for an unknown name."""
    entry = STATE.get(pname)
    if entry is None:
        ctx.set_error(E.GL_INVALID_ENUM)
        return None
    if pname in _COORDINATE_UNIT_STATE and ctx.active_texture >= S.MAX_TEXTURE_UNITS:
        ctx.set_error(_COORDINATE_UNIT_STATE[pname])
        return None
    getter, kind = entry
    if pname in _CURRENT_VALUES:
        flush_current(ctx)
    values = getter(ctx)
    if kind in (FLOAT, NORMALIZED, MATRIX) and pname not in _KEPT_IN_DOUBLE:
        values = np.asarray(values, np.float64).astype(np.float32).tolist()  # Mesa's GLfloat
    if as_type == "boolean":
        # A boolean reads back as the byte it was given (Mesa keeps GLboolean as is).
        return np.array(
            [_boolean_byte(v) if kind == BOOL else (1 if v else 0) for v in values], np.uint8
        )
    if as_type == "integer":
        return _as_integers(values, kind)
    dtype = np.float32 if as_type == "float" else np.float64
    if kind == BOOL:  # Mesa: glGetFloatv gives 1.0 for any true byte, glGetDoublev the byte
        values = [(1.0 if v else 0.0) if as_type == "float" else _boolean_byte(v) for v in values]
    return np.array([float(v) for v in values], dtype)


def _getter(name: str, as_type: str) -> Callable[..., Any]:
    @gl_command(
        name,
        "enum out",
        convert=lambda pname, _output=None: (pname,),
        compiled=False,
        dirties=Dirty.NONE,
    )
    def get(ctx: Context, pname: int) -> np.ndarray | None:
        return get_values(ctx, pname, as_type)

    return get


glGetBooleanv = _getter("glGetBooleanv", "boolean")
glGetIntegerv = _getter("glGetIntegerv", "integer")
glGetFloatv = _getter("glGetFloatv", "float")
glGetDoublev = _getter("glGetDoublev", "double")


@gl_command("glGetError", allowed_in_begin=True, compiled=False, dirties=Dirty.NONE)
def get_error(ctx: Context) -> int:
    if refused_in_begin(ctx):
        return 0
    code, ctx.error_flag = ctx.error_flag, E.GL_NO_ERROR
    return code


def refused_in_begin(ctx: Context) -> bool:
    """For the commands that return a value: between glBegin and glEnd they set
    GL_INVALID_OPERATION and return 0, as Mesa's ASSERT_OUTSIDE_BEGIN_END_WITH_RETVAL
    does (made with allowed_in_begin=True, as Command.execute would return None)."""
    if ctx.primitive_mode is None:
        return False
    ctx.set_error(E.GL_INVALID_OPERATION)
    return True


# The extensions glemu has, every command and enum of each: the GL 1.x features that began
# as them (whose commands are the core ones under another name, pyopengl/features.py), and
# its own per-pixel lighting.
EXTENSIONS = (
    "GL_ARB_depth_texture",
    "GL_ARB_multitexture",
    "GL_ARB_occlusion_query",
    "GL_ARB_point_parameters",
    "GL_ARB_shadow",
    "GL_ARB_texture_compression",
    "GL_ARB_texture_cube_map",
    "GL_ARB_texture_env_add",
    "GL_ARB_texture_env_combine",
    "GL_ARB_texture_env_crossbar",
    "GL_ARB_texture_env_dot3",
    "GL_ARB_transpose_matrix",
    "GL_ARB_vertex_buffer_object",
    "GL_ARB_window_pos",
    "GL_EXT_bgra",
    "GL_EXT_blend_color",
    "GL_EXT_blend_func_separate",
    "GL_EXT_blend_minmax",
    "GL_EXT_blend_subtract",
    "GL_EXT_draw_range_elements",
    "GL_EXT_fog_coord",
    "GL_EXT_multi_draw_arrays",
    "GL_EXT_packed_pixels",
    "GL_EXT_rescale_normal",
    "GL_EXT_secondary_color",
    "GL_EXT_separate_specular_color",
    "GL_EXT_stencil_wrap",
    "GL_EXT_texture_compression_latc",
    "GL_EXT_texture_compression_s3tc",
    "GL_EXT_texture3D",
    "GL_EXT_texture_env_add",
    "GL_EXT_texture_lod_bias",
    "GL_S3_s3tc",
    "GL_SGIS_generate_mipmap",
    "GL_SGIS_texture_edge_clamp",
    "GL_WIN_phong_shading",
)

STRINGS: dict[int, bytes] = {
    E.GL_VENDOR: b"glemu",
    E.GL_RENDERER: b"glemu (Numba scanline rasterizer)",
    E.GL_VERSION: f"1.5 glemu {__version__}".encode(),
    E.GL_EXTENSIONS: " ".join(EXTENSIONS).encode(),
}


@gl_command("glGetString", "enum", compiled=False, dirties=Dirty.NONE)
def get_string(ctx: Context, name: int) -> bytes | None:
    if name not in STRINGS:
        ctx.set_error(E.GL_INVALID_ENUM)
        return None
    return STRINGS[name]
