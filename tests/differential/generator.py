"""Random call sequences over everything glemu implements, valid and invalid.

Each sequence mixes state commands with arguments valid or not (bad enums, out-of-range
values), queries of any state value through any getter, glBegin/glEnd blocks holding
commands that are not allowed there, bursts of pushes and pops past the stacks' ends,
display lists used and misused, vertex arrays and draws.

Some sequences would make Mesa read memory it does not own or run for ever, and are never
generated (:class:`Safety` says which; the shrinker asks it too): a draw after a vertex-array
command with bad arguments (Mesa keeps a negative stride), and list calls that could form a
cycle with more than one way round (a list calling itself twice runs 2^64 times), a copy
into a texture once the read buffer may be GL_NONE, and a texture base level past the last
level (both crash Mesa 22.3).
"""

from __future__ import annotations

import itertools
import random
from collections.abc import Callable
from importlib.metadata import version

from glemu.api import fragment_ops
from glemu.api.arrays import _INTERLEAVED
from glemu.api.textures import MIN_FILTERS, WRAP_MODES
from glemu.core import enums as E
from glemu.core import state as S
from glemu.fragment.kernels import STENCIL_OP_CODES
from glemu.pixels import compressed
from glemu.pixels.formats import ARRAY_TYPES, FORMAT_SWIZZLES, INTERNAL_FORMATS, PACKED_TYPES
from glemu.texture import environment as env

from .runner import (
    ARRAY_BYTES,
    CAPABILITIES,
    LIGHT_PNAMES,
    MAP_READBACK,
    MATERIAL_PNAMES,
    MAX_LIST_NAME,
    PROLOGUE,
    QUERIED_PNAMES,
    STIPPLE_BYTES,
    TEXELS_BYTES,
    TEXTURE_LEVEL_PNAMES,
    TEXTURE_READBACK,
    Call,
)
from .values import Data, Enum, Offset, Out, Pattern, Ramp


def _enums(*names: str) -> list[Enum]:
    return [Enum(n) for n in names]


def _by_value(values: list[int]) -> list[int]:
    """The values as named enums where glemu.core.enums has a name (GL_CLIP_PLANE6 has none)."""
    names: dict[int, str] = {}
    for name in sorted(dir(E)):
        if name.startswith("GL_") and isinstance(getattr(E, name), int):
            names.setdefault(getattr(E, name), name)
    return [Enum(names[v]) if v in names else v for v in values]


# Values no command of the tested set accepts where an enum is expected (other commands'
# enums and numbers that name nothing).
BAD_ENUMS: list[int] = [
    0x1234,
    0xFFFF,
    0x7FFFFFFF,
    *_enums("GL_FLOAT", "GL_RGBA", "GL_COMPILE", "GL_MODELVIEW", "GL_LINE", "GL_SMOOTH"),
]
PNAMES = _by_value(QUERIED_PNAMES)
GETTERS = ("glGetBooleanv", "glGetIntegerv", "glGetFloatv", "glGetDoublev")
CAPS = _by_value(CAPABILITIES)
CLIENT_ARRAYS = _enums(
    "GL_VERTEX_ARRAY",
    "GL_NORMAL_ARRAY",
    "GL_COLOR_ARRAY",
    "GL_TEXTURE_COORD_ARRAY",
    "GL_EDGE_FLAG_ARRAY",
    "GL_INDEX_ARRAY",
)
LIGHTS = [Enum(f"GL_LIGHT{i}") for i in range(S.MAX_LIGHTS)]
LIGHT_PARAMS = _by_value(LIGHT_PNAMES)
MATERIAL_PARAMS = _by_value(MATERIAL_PNAMES) + _enums("GL_AMBIENT_AND_DIFFUSE")
FACES = _enums("GL_FRONT", "GL_BACK", "GL_FRONT_AND_BACK")
MODES = _enums(
    "GL_POINTS",
    "GL_LINES",
    "GL_LINE_LOOP",
    "GL_LINE_STRIP",
    "GL_TRIANGLES",
    "GL_TRIANGLE_STRIP",
    "GL_TRIANGLE_FAN",
    "GL_QUADS",
    "GL_QUAD_STRIP",
    "GL_POLYGON",
)
MATRIX_MODES = _enums("GL_MODELVIEW", "GL_PROJECTION", "GL_TEXTURE")
TYPES = _enums(
    "GL_BYTE", "GL_UNSIGNED_BYTE", "GL_SHORT", "GL_UNSIGNED_SHORT", "GL_INT", "GL_UNSIGNED_INT"
) + _enums("GL_FLOAT", "GL_DOUBLE")
_DTYPES = {
    E.GL_BYTE: "int8",
    E.GL_UNSIGNED_BYTE: "uint8",
    E.GL_SHORT: "int16",
    E.GL_UNSIGNED_SHORT: "uint16",
    E.GL_INT: "int32",
    E.GL_UNSIGNED_INT: "uint32",
    E.GL_FLOAT: "float32",
    E.GL_DOUBLE: "float64",
}
ATTRIB_BITS = _enums(
    "GL_CURRENT_BIT",
    "GL_POINT_BIT",
    "GL_LINE_BIT",
    "GL_POLYGON_BIT",
    "GL_POLYGON_STIPPLE_BIT",
    "GL_LIGHTING_BIT",
    "GL_FOG_BIT",
    "GL_DEPTH_BUFFER_BIT",
    "GL_STENCIL_BUFFER_BIT",
    "GL_VIEWPORT_BIT",
    "GL_TRANSFORM_BIT",
    "GL_ENABLE_BIT",
    "GL_COLOR_BUFFER_BIT",
    "GL_HINT_BIT",
    "GL_EVAL_BIT",
    "GL_LIST_BIT",
    "GL_TEXTURE_BIT",
    "GL_SCISSOR_BIT",
    "GL_MULTISAMPLE_BIT",
    "GL_PIXEL_MODE_BIT",
)
HINT_TARGETS = _by_value(sorted(S.HintState().hints))
COMPARISONS = _enums(
    "GL_NEVER", "GL_LESS", "GL_EQUAL", "GL_LEQUAL", "GL_GREATER", "GL_NOTEQUAL", "GL_GEQUAL",
    "GL_ALWAYS", "GL_ADD",
)  # fmt: skip
FRACTIONS = (0.0, 0.25, 0.5, 100.5 / 255, 1.0, -1.0, 2.0)
BLEND_FACTORS = _by_value(sorted(fragment_ops.BLEND_FACTORS)) + _enums("GL_SRC1_ALPHA", "GL_ADD")
BLEND_EQUATIONS = _by_value(sorted(fragment_ops.BLEND_EQUATIONS)) + _enums("GL_ONE")
FOG_PNAMES = _enums(
    "GL_FOG_MODE", "GL_FOG_DENSITY", "GL_FOG_START", "GL_FOG_END", "GL_FOG_INDEX",
    "GL_FOG_COLOR", "GL_FOG_COORD_SRC", "GL_FOG",
)  # fmt: skip
FOG_ENUMS = _enums("GL_LINEAR", "GL_EXP", "GL_EXP2", "GL_FOG_COORD", "GL_FRAGMENT_DEPTH", "GL_ADD")
STENCIL_OPS = _by_value(sorted(STENCIL_OP_CODES)) + _enums("GL_ADD")
STENCIL_VALUES = (0, 1, 0x0F, 0x5A, 0xFF, 0x1FF, 300, 0xFFFFFFFF)
LOGIC_OPS = _by_value(list(range(E.GL_CLEAR, E.GL_SET + 1))) + _enums("GL_ZERO")
PIXEL_STORE = _by_value(sorted(S.PixelStoreState().values))
COLOR_BUFFERS = _enums(
    "GL_FRONT", "GL_BACK", "GL_FRONT_AND_BACK", "GL_LEFT", "GL_BACK_LEFT", "GL_NONE",
    "GL_FRONT_RIGHT", "GL_AUX1", "GL_BLEND",
)  # fmt: skip
POINT_PARAMETERS = _enums(
    "GL_POINT_SIZE_MIN", "GL_POINT_SIZE_MAX", "GL_POINT_FADE_THRESHOLD_SIZE",
    "GL_POINT_DISTANCE_ATTENUATION",
)  # fmt: skip
ACCUM_OPS = _enums("GL_ACCUM", "GL_LOAD", "GL_RETURN", "GL_MULT", "GL_ADD", "GL_ZERO")
# (Not GL_COLOR_INDEX: Mesa prints an "implementation error" for each; probes_transfer.py
# compares its GL_INVALID_OPERATION.)
READ_FORMATS = _enums(
    "GL_RED", "GL_GREEN", "GL_BLUE", "GL_ALPHA", "GL_RGB", "GL_RGBA", "GL_BGR", "GL_BGRA"
) + _enums("GL_DEPTH_COMPONENT", "GL_STENCIL_INDEX", "GL_LUMINANCE", "GL_LUMINANCE_ALPHA")
READ_TYPES = _enums(
    "GL_UNSIGNED_BYTE", "GL_BYTE", "GL_UNSIGNED_SHORT", "GL_SHORT", "GL_UNSIGNED_INT", "GL_INT"
) + _enums("GL_FLOAT")
TRANSFER_PNAMES = _enums(
    *(f"GL_{c}_{v}" for c in ("RED", "GREEN", "BLUE", "ALPHA", "DEPTH") for v in ("SCALE", "BIAS")),
    "GL_INDEX_SHIFT", "GL_INDEX_OFFSET", "GL_MAP_COLOR", "GL_MAP_STENCIL",
)  # fmt: skip
TRANSFER_VALUES = (0.0, 1.0, -1.0, 0.5, 2.0, 0.25, -0.3, 3.0, 1.5, 7.0, -2.0, 1e30)
PIXEL_MAPS = _by_value(list(S.PIXEL_MAPS))
# Evaluators: the targets, orders (30 is the largest Mesa takes; with a glMap2's other order
# at most 4, the largest map fills runner.MAP_READBACK), grids, parameters, mesh ranges,
# glGetMap's forms, and the control points' memory (elements: more than a compiled glMap2
# reads, (31 - 1) * 125 + (31 - 1) * 5 + 4).
MAP1_TARGETS = _by_value(sorted(S.MAP1_TARGETS))
MAP2_TARGETS = _by_value(sorted(S.MAP2_TARGETS))
EVAL_ORDERS = (1, 2, 3, 4, 2, 3, 5, 30, 31, 0, -1)
GRID_SEGMENTS = (1, 2, 3, 5, 8, 0, -1)
EVAL_PARAMETERS = (0.0, 1.0, 0.5, -1.0, 2.0, 0.25, 1.5, -0.75, 3.0)
MESH_RANGES = (0, 1, 2, 3, 5, -1, -2)
MAP_GETTERS = (("glGetMapdv", "float64"), ("glGetMapfv", "float32"), ("glGetMapiv", "int32"))
EVAL_POINTS = 4096

# The maps' sizes (257 for glPixelMapfv only: compiled, the integer forms convert the values
# into a 256-entry array on Mesa's stack first) and values (none reads back as the 0xA5A5
# sentinel of the ushort queries).
MAP_SIZES = (1, 1, 2, 4, 8, 256, 3, 0, -1)
MAP_VALUES = (0.0, 0.25, 0.5, 1.0, -0.5, 1.5, 0.3, 2.5, 3.0, 7.0, 100.0, 255.0, -3.5)
FEEDBACK_TYPES = _by_value(sorted(S.FEEDBACK_TYPES))
LIST_TYPES = TYPES[:-1] + _enums("GL_2_BYTES", "GL_3_BYTES", "GL_4_BYTES")
INTERLEAVED = _by_value(sorted(_INTERLEAVED))
FLOATS = [0.0, 1.0, -1.0, 0.5, 2.0, -2.5, 0.25, 3.0, 10.0, 100.0, 1e-3, 1e30, float("inf")]
BITMAP_BYTES = 128  # a 9 x 2 bitmap's memory under any unpack state the generator sets
READBACK = 8192  # bytes of the buffer glReadPixels writes: 4 x 4 floats under any pack state

# Textures: the targets (bad ones too), the names sequences bind, and image arguments.
TEXTURE_TARGETS = _enums("GL_TEXTURE_1D", "GL_TEXTURE_2D")
# (3D images and cube map faces have calls of their own, ``texture_images_beyond_2d``: a 3D
# image of IMAGE_SIZES would have Mesa read past the image memory (TEXELS_BYTES), and faces
# want square images.)
BAD_TEXTURE_TARGETS = [*_enums("GL_TEXTURE", "GL_TEXTURE_ENV", "GL_PROXY_TEXTURE_1D"), *BAD_ENUMS]
TEXTURE_NAMES = (0, 1, 2, 3, 4, 5)
PROXY_TARGETS = {1: Enum("GL_PROXY_TEXTURE_1D"), 2: Enum("GL_PROXY_TEXTURE_2D")}
# (The depth formats too; not the float formats: Mesa has them, glemu has not yet.)
INTERNAL_FORMAT_CHOICES = _by_value(sorted(INTERNAL_FORMATS))
BAD_INTERNAL_FORMATS = [0, 5, *_enums("GL_COLOR_INDEX", "GL_BGRA"), 0x1234, 0x7FFFFFFF]
# (Not GL_COLOR_INDEX data: under most unpack states Mesa reads past the end of the RGBA image
# it makes of the indices, uninitialized memory (color-index-texture-unpacked-twice);
# probes_textures.py: color_index_images compares it under states that stay inside.)
# The color formats, and depth data for depth textures.
IMAGE_FORMATS = _by_value(sorted(FORMAT_SWIZZLES)) + _enums("GL_DEPTH_COMPONENT")
# glMultiTexCoord's targets: units 0-3, and ones whose low 3 bits name a unit (Mesa's vbo
# reads only those bits).
MULTI_TEXCOORD_TARGETS = [
    *_enums("GL_TEXTURE0", "GL_TEXTURE1", "GL_TEXTURE3", "GL_TEXTURE9"),
    0x1234,
]
BAD_IMAGE_FORMATS = [*_enums("GL_STENCIL_INDEX", "GL_INTENSITY"), 0x1234]
IMAGE_TYPES = _by_value(sorted(ARRAY_TYPES))
IMAGE_TYPES += _by_value(sorted(PACKED_TYPES))
BAD_IMAGE_TYPES = [*_enums("GL_BITMAP", "GL_DOUBLE"), 0x1234]
_WORD_DTYPES = {8: "uint8", 16: "uint16", 32: "uint32"}
# Sizes an image with data may have (the memory given holds the largest under any unpack
# state), sizes only a NULL image or a proxy may have, and levels.
IMAGE_SIZES = (0, 1, 2, 3, 4, 5, 8, 16, -1)
# A 3D image's sides: two texels and a border at most stay inside TEXELS_BYTES under any
# unpack state the generator sets (skips and lengths of 8 at most).
SIDES_3D = (0, 1, 1, 2, 2, -1)
CUBE_FACES = _enums(
    *(f"GL_TEXTURE_CUBE_MAP_{s}_{a}" for a in "XYZ" for s in ("POSITIVE", "NEGATIVE"))
)
TARGETS_3D = _enums("GL_TEXTURE_3D", "GL_PROXY_TEXTURE_3D")
# The compressed formats glemu takes, their GL_S3_s3tc names, and the generic ones. (Not
# FXT1 nor the EAC R11/RG11 formats, which llvmpipe lists and takes: glemu has them not yet.)
COMPRESSED_FORMATS = _by_value(
    sorted({*compressed.FORMATS, *compressed.ALIASES, *compressed.GENERIC})
)
LARGE_SIZES = (64, 2048, 16384, 16385, 1 << 20)
LEVELS = (0, 0, 0, 1, 2, 3, 4, -1, 14, 15, 16)
BORDERS = (0, 0, 0, 0, 1, 2, -1)
TEX_PARAMETERS = {
    Enum("GL_TEXTURE_MIN_FILTER"): _by_value(list(MIN_FILTERS)),
    Enum("GL_TEXTURE_MAG_FILTER"): _enums("GL_NEAREST", "GL_LINEAR"),
    **dict.fromkeys(
        _enums("GL_TEXTURE_WRAP_S", "GL_TEXTURE_WRAP_T", "GL_TEXTURE_WRAP_R"),
        _by_value(list(WRAP_MODES)),
    ),
    **dict.fromkeys(
        _enums("GL_TEXTURE_BORDER_COLOR", "GL_TEXTURE_PRIORITY", "GL_TEXTURE_MIN_LOD"),
        [0.0, 0.5, 1.0, -0.25, 2.0, 1000.0],
    ),
    **dict.fromkeys(
        _enums("GL_TEXTURE_MAX_LOD", "GL_TEXTURE_LOD_BIAS"), [0.0, 0.5, 1.0, -2.0, 3.0, 1000.0]
    ),
    # (No base level past the last level: Mesa 22.3 then reads past its array of levels
    # when it draws, and crashes from about 200 on; measured.)
    Enum("GL_TEXTURE_BASE_LEVEL"): [0, 1, 2, 3, 14, -1],
    Enum("GL_TEXTURE_MAX_LEVEL"): [0, 1, 2, 3, 1000, -1],
    Enum("GL_GENERATE_MIPMAP"): [0, 1, 2],
    Enum("GL_DEPTH_TEXTURE_MODE"): _enums("GL_LUMINANCE", "GL_INTENSITY", "GL_ALPHA"),
    Enum("GL_TEXTURE_COMPARE_MODE"): _enums("GL_NONE", "GL_COMPARE_R_TO_TEXTURE"),
    Enum("GL_TEXTURE_COMPARE_FUNC"): COMPARISONS,
}
ENV_PARAMETERS = {
    Enum("GL_TEXTURE_ENV_MODE"): _by_value(list(env.ENV_MODES)),
    Enum("GL_TEXTURE_ENV_COLOR"): [0.0, 0.25, 0.5, 1.0, -0.5, 2.0],
    **dict.fromkeys(
        _enums("GL_COMBINE_RGB", "GL_COMBINE_ALPHA"),
        _enums("GL_REPLACE", "GL_MODULATE", "GL_ADD", "GL_ADD_SIGNED", "GL_INTERPOLATE")
        + _enums("GL_SUBTRACT", "GL_DOT3_RGB", "GL_DOT3_RGBA"),
    ),
    **dict.fromkeys(
        _enums(*(f"GL_SOURCE{i}_{c}" for i in range(3) for c in ("RGB", "ALPHA"))),
        _enums("GL_TEXTURE", "GL_CONSTANT", "GL_PRIMARY_COLOR", "GL_PREVIOUS", "GL_TEXTURE0"),
    ),
    **dict.fromkeys(
        _enums(*(f"GL_OPERAND{i}_{c}" for i in range(3) for c in ("RGB", "ALPHA"))),
        _enums("GL_SRC_COLOR", "GL_ONE_MINUS_SRC_COLOR", "GL_SRC_ALPHA")
        + _enums("GL_ONE_MINUS_SRC_ALPHA"),
    ),
    **dict.fromkeys(_enums("GL_RGB_SCALE", "GL_ALPHA_SCALE"), [1.0, 2.0, 4.0, 3.0, 0.5]),
}
ENV_TARGETS = _enums("GL_TEXTURE_ENV", "GL_TEXTURE_FILTER_CONTROL")
GEN_COORDS = _enums("GL_S", "GL_T", "GL_R", "GL_Q")
GEN_MODES = _enums(
    "GL_OBJECT_LINEAR", "GL_EYE_LINEAR", "GL_SPHERE_MAP", "GL_NORMAL_MAP", "GL_REFLECTION_MAP"
)
GEN_PNAMES = _enums("GL_TEXTURE_GEN_MODE", "GL_OBJECT_PLANE", "GL_EYE_PLANE")
LEVEL_PNAMES = _by_value(TEXTURE_LEVEL_PNAMES)
_VECTOR_PNAMES = frozenset(
    {E.GL_TEXTURE_BORDER_COLOR, E.GL_TEXTURE_ENV_COLOR, E.GL_OBJECT_PLANE, E.GL_EYE_PLANE}
)

# Every pointer command: (name, sizes, types, leading arguments it has).
POINTERS = (
    ("glVertexPointer", (2, 3, 4), _enums("GL_SHORT", "GL_INT", "GL_FLOAT", "GL_DOUBLE")),
    ("glColorPointer", (3, 4), TYPES),
    ("glTexCoordPointer", (1, 2, 3, 4), _enums("GL_SHORT", "GL_INT", "GL_FLOAT", "GL_DOUBLE")),
    ("glNormalPointer", None, _enums("GL_BYTE", "GL_SHORT", "GL_INT", "GL_FLOAT", "GL_DOUBLE")),
    ("glIndexPointer", None, _enums("GL_UNSIGNED_BYTE", "GL_SHORT", "GL_INT", "GL_FLOAT")),
    ("glEdgeFlagPointer", None, None),
)
BUFFER_TARGETS = _enums("GL_ARRAY_BUFFER", "GL_ELEMENT_ARRAY_BUFFER")
BUFFER_PNAMES = _enums("GL_BUFFER_SIZE", "GL_BUFFER_USAGE", "GL_BUFFER_ACCESS", "GL_BUFFER_MAPPED")
ELEMENT_TYPES = _enums("GL_UNSIGNED_BYTE", "GL_UNSIGNED_SHORT", "GL_UNSIGNED_INT")
POINTER_PNAMES = _enums(
    *(f"GL_{a}_ARRAY_POINTER" for a in ("VERTEX", "NORMAL", "COLOR", "INDEX", "TEXTURE_COORD")),
    "GL_EDGE_FLAG_ARRAY_POINTER", "GL_FOG_COORD_ARRAY_POINTER",
    "GL_SECONDARY_COLOR_ARRAY_POINTER",
)  # fmt: skip
_ARRAY_DRAWS = frozenset(
    {
        "glDrawArrays", "glDrawElements", "glArrayElement", "glDrawRangeElements",
        "glMultiDrawArrays", "glMultiDrawElements",
    }
)  # fmt: skip
_ELEMENT_DRAWS = frozenset({"glDrawElements", "glDrawRangeElements", "glMultiDrawElements"})
_POINTER_NAMES = frozenset(p[0] for p in POINTERS) | {"glInterleavedArrays"}
# Buffer objects: a block binds a buffer of BUFFER_BYTES, points arrays at offsets into it,
# draws (indices within ELEMENT_BYTES of an element array buffer), and points every array
# back at client memory with both targets unbound (Generator.buffer_block).
BUFFER_BYTES = 512
ELEMENT_BYTES = 64
_ARRAY_BUFFER = E.GL_ARRAY_BUFFER
_ELEMENT_BUFFER = E.GL_ELEMENT_ARRAY_BUFFER
# Every array's pointer command (the runner's prologue gives each client memory).
_ALL_POINTERS = frozenset(name for name, _ in PROLOGUE)
USAGES = _enums(
    *(f"GL_{f}_{u}" for f in ("STREAM", "STATIC", "DYNAMIC") for u in ("DRAW", "READ", "COPY"))
)


# PyOpenGL 3.1's glRenderMode raises AttributeError whenever it leaves GL_SELECT or
# GL_FEEDBACK (it asks ctypes for a ``voidp`` it does not have; measured with 3.1.10 on
# Mesa), and its glGetPointerv does not return the pointer (a tuple came back): there is
# nothing to compare them with, so under 3.1 sequences call neither.
SELECTS = not version("PyOpenGL").startswith("3.")
_PYOPENGL_31_UNCOMPARABLE = frozenset() if SELECTS else frozenset({"glRenderMode", "glGetPointerv"})


class Safety:
    """What a sequence may do next without making Mesa misbehave (see the module doc),
    followed call by call. The list rule: while any list may be compiling, glCallList names
    only lists above every name that may be compiling, at most once per list, and glCallLists
    is not called; so every list calls at most one other, higher one."""

    def __init__(self) -> None:
        self.poisoned = False  # a pointer command had bad arguments: no draws from arrays
        self.compiling: set[int] = set()  # names of glNewList calls that may be compiling
        self.calls_in_list = 0
        self.maybe_inside = False  # a glBegin may be open (or a list may have opened one)
        # GL_AUTO_NORMAL: Mesa's de Casteljau reads past the control points of a vertex map
        # of order 1 (every map's initial order), memory it never wrote. A 2D evaluation is
        # made only while GL_AUTO_NORMAL is surely off, or both vertex maps surely have
        # orders of 2 or more (a glMap2 executed that cannot fail; a list call may change
        # them).
        self.auto_normal = False  # may be enabled
        self.auto_normal_ever = False  # was enabled (a glPopAttrib may enable it again)
        self.patches_ordered = {E.GL_MAP2_VERTEX_3: False, E.GL_MAP2_VERTEX_4: False}
        # Mesa 22.3 crashes at glEndList when a list called a list between glBegin and glEnd,
        # and when glEndList comes while a glBegin recorded in the list is open.
        self.begin_in_list = False
        # Mesa 22.3 also crashes at a glCallList compiled after a glBegin/glEnd in the list
        # in which the saved vertex format grew after a vertex (an attribute first given
        # after a vertex, or a vertex of more coordinates), until the list ends; and, once
        # a glCallList has been compiled into the list, at such a call itself (seeds 1 and 7
        # of the long run: glNewList, glCallList(6), glBegin(GL_QUADS), glVertex4s,
        # glNormal3i; or glVertex2d then glVertex4f in the primitive).
        self.vertex_size = 0  # the most coordinates of a vertex in the list's open glBegin
        self.format_grew_in_list = False
        self.called_in_list = False  # a glCallList compiled since the last glEndList
        # Mesa 22.3 crashes copying into a texture with no read buffer (glReadBuffer(GL_NONE)
        # then glCopyTexImage1D: measured, session 15); glPopAttrib may bring it back.
        self.read_buffer_none = False
        # Buffer objects: Mesa reads wherever a pointer given while a buffer was bound, or
        # an index pointer taken as an offset, points. A draw is safe while no array may
        # read a buffer (or right after a buffer block's data, ``fresh``), and an elements
        # draw of client indices while no element array buffer may be bound.
        self.array_bound = False  # a buffer may be bound to GL_ARRAY_BUFFER
        self.element_bound = False
        self.arrays_in_buffers = False  # some array may point into a buffer
        self.fresh = False  # the array buffer has BUFFER_BYTES, and no array points elsewhere
        self.element_fresh = False  # the element array buffer has ELEMENT_BYTES
        self.client_pointed = set(_ALL_POINTERS)  # the arrays pointed at client memory

    def allows(self, call: Call) -> bool:
        name, args = call
        if name in _PYOPENGL_31_UNCOMPARABLE:
            return False
        if name in _ARRAY_DRAWS:
            return self._draw_allowed(name, args)
        if name == "glCallLists":
            return not self.compiling
        if name == "glEndList":
            return not self.begin_in_list
        if name == "glBitmap" and self.compiling:
            # Mesa 22.3 crashes compiling a glBitmap of a negative size with an image
            # (save_Bitmap makes a texture of (GLuint) -1 rows: measured, session 14).
            return args[0] >= 0 and args[1] >= 0
        if name.startswith("glCopyTex") and self.read_buffer_none:
            return False
        if name.startswith(_EVALUATIONS_2D) and self.auto_normal:
            return all(self.patches_ordered.values())
        if self.called_in_list and self._grows_format(name):
            return False
        if name == "glCallList" and self.compiling:
            return (
                self.calls_in_list == 0
                and int(args[0]) > max(self.compiling)
                and not self.begin_in_list
                and not self.format_grew_in_list
            )
        return True

    def follow(self, call: Call) -> None:
        name, args = call
        if name == "glReadBuffer" and args[0] == E.GL_NONE:
            self.read_buffer_none = True
        self._follow_patches(name, args)
        self._follow_buffers(name, args)
        if name in _POINTER_NAMES and not _valid_pointer(call):
            self.poisoned = True
        elif name == "glNewList":
            self.compiling.add(int(args[0]))
            self.calls_in_list = 0
        elif name == "glEndList" and not self.maybe_inside:
            self.compiling.clear()
            self.begin_in_list = False
            self.format_grew_in_list = False
            self.called_in_list = False
        elif self.begin_in_list and (_is_vertex(name) or _is_attribute(name)):
            self.format_grew_in_list = self.format_grew_in_list or self._grows_format(name)
            if _is_vertex(name):
                self.vertex_size = max(self.vertex_size, _coordinates(name))
        elif name == "glCallList":
            self.calls_in_list += 1 if self.compiling else 0
            self.called_in_list = self.called_in_list or bool(self.compiling)
            self.maybe_inside = True
        elif name in ("glBegin", "glCallLists"):
            self.maybe_inside = True
            self.begin_in_list = self.begin_in_list or (name == "glBegin" and bool(self.compiling))
        elif name == "glEnd":
            self.maybe_inside = False
            self.begin_in_list = False
            self.vertex_size = 0

    def _follow_patches(self, name: str, args: tuple) -> None:
        if name == "glEnable" and args[0] == E.GL_AUTO_NORMAL:
            self.auto_normal = self.auto_normal_ever = True
        elif name == "glPopAttrib":
            self.auto_normal = self.auto_normal or self.auto_normal_ever
        elif name == "glDisable" and args[0] == E.GL_AUTO_NORMAL and not self.maybe_inside:
            self.auto_normal = self.auto_normal and bool(self.compiling)
        elif name.startswith("glMap2") and args[0] in self.patches_ordered:
            target, u1, u2, ustride, uorder, v1, v2, vstride, vorder = args[:9]
            k = S.MAP2_TARGETS[int(target)]
            executes = not self.compiling and not self.maybe_inside
            if executes and u1 != u2 and v1 != v2 and min(ustride, vstride) >= k:
                if 2 <= min(uorder, vorder) and max(uorder, vorder) <= S.MAX_EVAL_ORDER:
                    self.patches_ordered[target] = True
            if min(uorder, vorder) < 2:
                self.patches_ordered[target] = False  # (it may succeed, or run later)
        elif name in ("glCallList", "glCallLists"):
            self.patches_ordered = dict.fromkeys(self.patches_ordered, False)

    def _follow_buffers(self, name: str, args: tuple) -> None:
        if name == "glBindBuffer" and args[0] == _ARRAY_BUFFER:
            self.array_bound, self.fresh = int(args[1]) != 0, False
        elif name == "glBindBuffer" and args[0] == _ELEMENT_BUFFER:
            self.element_bound, self.element_fresh = int(args[1]) != 0, False
        elif name == "glBufferData" and args[0] == _ARRAY_BUFFER and self.array_bound:
            self.fresh = args[1] == BUFFER_BYTES and args[3] in USAGES
            self.fresh = self.fresh and not self.arrays_in_buffers
        elif name == "glBufferData" and args[0] == _ELEMENT_BUFFER and self.element_bound:
            self.element_fresh = args[1] == ELEMENT_BYTES and args[3] in USAGES
        elif name in _ALL_POINTERS or name == "glInterleavedArrays":
            if isinstance(args[-1], Offset) and not (self.array_bound and self.fresh):
                self.poisoned = True  # an address, or an offset into a buffer of any size
            if self.array_bound:
                self.arrays_in_buffers = True
                self.client_pointed.discard(name)
            elif name != "glInterleavedArrays":
                self.client_pointed.add(name)
                self.arrays_in_buffers = self.arrays_in_buffers and (
                    len(self.client_pointed) < len(_ALL_POINTERS)
                )
        elif name in ("glPopClientAttrib", "glDeleteBuffers"):  # bindings maybe changed
            self.array_bound = self.element_bound = self.arrays_in_buffers = True
            self.fresh = self.element_fresh = False
            self.client_pointed.clear()

    def _draw_allowed(self, name: str, args: tuple) -> bool:
        if self.poisoned or (self.arrays_in_buffers and not self.fresh):
            return False
        if name in _ELEMENT_DRAWS:
            offsets = name == "glMultiDrawElements" or isinstance(args[-1], Offset)
            if not offsets:
                return not self.element_bound
            # Compiled, vbo_save reads indices at an unaligned offset too, as large numbers.
            return (
                self.element_bound
                and self.element_fresh
                and not (self.compiling and _unaligned(name, args))
            )
        return True

    def _grows_format(self, name: str) -> bool:
        """Whether the call grows the list primitive's saved vertex format after a vertex:
        an attribute, or a vertex of more coordinates (glArrayElement counts as more than
        any glVertex: the arrays it reads are not followed here)."""
        if not (self.begin_in_list and self.vertex_size):
            return False
        return _is_attribute(name) or (_is_vertex(name) and _coordinates(name) > self.vertex_size)


_EVALUATIONS_2D = ("glEvalCoord2", "glEvalPoint2", "glEvalMesh2")
_ATTRIBUTES = (
    "glColor", "glNormal", "glTexCoord", "glMultiTexCoord", "glEdgeFlag", "glIndex", "glMaterial",
)  # fmt: skip
_NOT_ATTRIBUTES = ("glColorMaterial", "glColorMask", "glIndexMask")


def _is_vertex(name: str) -> bool:
    return (name.startswith("glVertex") and not name.endswith("Pointer")) or (
        name == "glArrayElement"
    )


def _coordinates(vertex: str) -> int:
    """glVertex{2,3,4}*'s coordinates; 5 for glArrayElement, which may add attributes."""
    return int(vertex[len("glVertex")]) if vertex.startswith("glVertex") else 5


def _is_attribute(name: str) -> bool:
    return (
        name.startswith(_ATTRIBUTES)
        and not name.endswith("Pointer")
        and not name.startswith(_NOT_ATTRIBUTES)
    )


def _unaligned(name: str, args: tuple) -> bool:
    """Whether an elements draw's offsets are not multiples of its index size."""
    kind = args[4] if name == "glDrawRangeElements" else args[2]
    size = {E.GL_UNSIGNED_SHORT: 2, E.GL_UNSIGNED_INT: 4}.get(kind, 1)
    offsets = args[3].values if name == "glMultiDrawElements" else (args[-1].value,)
    return any(offset % size for offset in offsets)


def _valid_pointer(call: Call) -> bool:
    name, args = call
    if name == "glInterleavedArrays":
        return args[0] in _INTERLEAVED and args[1] >= 0
    for pointer, sizes, types in POINTERS:
        if pointer == name:
            size = args[0] if sizes else None
            rest = args[1:] if sizes else args
            kind = rest[0] if types else None
            stride = rest[-2]
            return (
                (sizes is None or size in sizes)
                and (types is None or kind in types)
                and stride >= 0
            )
    return True


def is_safe(calls: list[Call]) -> bool:
    safety = Safety()
    for call in calls:
        if not safety.allows(call):
            return False
        safety.follow(call)
    return True


class Generator:
    """``sequence(n)``: n calls (a glBegin block or a burst counts its calls)."""

    def __init__(self, rng: random.Random) -> None:
        self.rng = rng
        # The state queries walk every (getter, pname) pair in a shuffled order, over and
        # over, so that a campaign reads each state value through each getter.
        pairs = [(getter, pname) for getter in GETTERS for pname in PNAMES]
        rng.shuffle(pairs)
        self._state_queries = itertools.cycle(pairs)
        self._pending_query: tuple | None = None  # a pair a bad pname took the place of
        self._makers: list[tuple[float, Callable[[], list[Call]]]] = [
            (10, self.query),
            (6, self.capability),
            (5, self.transform),
            (2, self.stack_burst),
            (4, self.attributes),
            (4, self.current),
            (4, self.lighting),
            (4, self.material),
            (4, self.raster_state),
            (3, self.framebuffer),
            (3, self.pixels),
            (3, self.transfer),
            (3, self.raster),
            (5, self.lists),
            (4, self.begin_block),
            (3, self.arrays),
            (2, self.clip_plane),
            (6, self.textures),
            (2, self.texture_images_beyond_2d),
            (3, self.buffers),
            (2, self.buffer_block),
            (2, self.occlusion),
            (3, self.selection),
            (4, self.evaluators),
        ]
        self._weights = [w for w, _ in self._makers]

    def sequence(self, length: int) -> list[Call]:
        calls: list[Call] = []
        safety = Safety()
        while len(calls) < length:
            (maker,) = self.rng.choices([m for _, m in self._makers], self._weights)
            for call in maker():
                if len(calls) < length and safety.allows(call):
                    safety.follow(call)
                    calls.append(call)
        return calls

    # -- choices ------------------------------------------------------------------------

    def pick(self, valid: list, bad: list | None = None, p_bad: float = 0.15):
        """Mostly a valid value, sometimes a bad one."""
        if self.rng.random() < p_bad:
            return self.rng.choice(bad if bad is not None else BAD_ENUMS)
        return self.rng.choice(valid)

    def number(self) -> float:
        return self.rng.choice(FLOATS) * self.rng.choice((1, 1, -1))

    def numbers(self, count: int) -> tuple:
        return tuple(self.number() for _ in range(count))

    # -- makers -------------------------------------------------------------------------

    def query(self) -> list[Call]:
        r = self.rng.random()
        if r < 0.6:
            pair, self._pending_query = self._pending_query, None
            getter, pname = pair or next(self._state_queries)
            if self.rng.random() < 0.08:
                self._pending_query = getter, pname  # queried next time: none is skipped
                pname = self.rng.choice(BAD_ENUMS)
            return [(getter, (pname,))]
        if r < 0.7:
            return [("glIsEnabled", (self.pick(CAPS),))]
        if r < 0.82:
            getter = self.rng.choice(("glGetLightfv", "glGetLightiv"))
            light = self.pick(LIGHTS, [E.GL_LIGHT0 + 8, 0, *BAD_ENUMS], 0.1)
            return [(getter, (light, self.pick(LIGHT_PARAMS, p_bad=0.1)))]
        if r < 0.92:
            getter = self.rng.choice(("glGetMaterialfv", "glGetMaterialiv"))
            return [
                (getter, (self.pick(FACES[:2], FACES[2:] + BAD_ENUMS), self.pick(MATERIAL_PARAMS)))
            ]
        if r < 0.96:
            return [
                (
                    "glGetString",
                    (self.pick(_enums("GL_VENDOR", "GL_RENDERER", "GL_VERSION", "GL_EXTENSIONS")),),
                )
            ]
        if r < 0.98:
            return [("glGetPointerv", (self.pick(POINTER_PNAMES),))]
        return [("glGetPolygonStipple", (Out(STIPPLE_BYTES),))]

    def capability(self) -> list[Call]:
        r = self.rng.random()
        if r < 0.7:
            return [(self.rng.choice(("glEnable", "glDisable")), (self.pick(CAPS),))]
        return [
            (
                self.rng.choice(("glEnableClientState", "glDisableClientState")),
                (self.pick(CLIENT_ARRAYS),),
            )
        ]

    def transform(self) -> list[Call]:
        rng = self.rng
        kind = rng.randrange(9)
        precision = rng.choice("fd")
        if kind == 0:
            return [("glMatrixMode", (self.pick(MATRIX_MODES),))]
        if kind == 1:
            return [("glLoadIdentity", ())]
        if kind == 2:
            name = rng.choice(
                ("glLoadMatrix", "glMultMatrix", "glLoadTransposeMatrix", "glMultTransposeMatrix")
            )
            return [
                (
                    f"{name}{precision}",
                    (tuple(rng.choice((0.0, 1.0, -1.0, 0.5, 2.0, 3.0)) for _ in range(16)),),
                )
            ]
        if kind == 3:
            return [(f"glTranslate{precision}", self.numbers(3))]
        if kind == 4:
            return [(f"glScale{precision}", self.numbers(3))]
        if kind == 5:
            angle = rng.choice((0.0, 30.0, 45.0, 90.0, 180.0, -60.0, 370.0, 1e-3))
            axis = rng.choice(
                (
                    (0.0, 0.0, 1.0),
                    (1.0, 0.0, 0.0),
                    (0.0, 1.0, 0.0),
                    (1.0, 1.0, 0.0),
                    (0.0, 0.0, 0.0),
                    self.numbers(3),
                )
            )
            return [(f"glRotate{precision}", (angle, *axis))]
        if kind == 6:
            values = [rng.choice((-1.0, 1.0, 0.0, 0.5, 2.0, 10.0, -2.0)) for _ in range(6)]
            return [(rng.choice(("glFrustum", "glOrtho")), tuple(values))]
        if kind == 7:
            return [
                (
                    "glViewport",
                    tuple(rng.choice((0, 1, 4, 16, -3, 20000, 40000, -40000)) for _ in range(4)),
                )
            ]
        return [
            (
                "glDepthRange",
                (rng.choice((0.0, 1.0, 0.25, -0.5, 2.0)), rng.choice((0.0, 1.0, 0.75, 1.5))),
            )
        ]

    def stack_burst(self) -> list[Call]:
        rng = self.rng
        mode = [("glMatrixMode", (rng.choice(MATRIX_MODES),))] if rng.random() < 0.5 else []
        kind = rng.randrange(3)
        if kind == 0:
            count = rng.choice((2, 9, 11, 31, 33))
            return (
                mode
                + [("glPushMatrix", ())] * count
                + [("glPopMatrix", ())] * rng.randrange(count + 3)
            )
        if kind == 1:
            return [("glPushAttrib", (self.mask(),)) for _ in range(rng.choice((2, 16, 17)))] + [
                ("glPopAttrib", ())
            ] * rng.randrange(19)
        return [
            (
                "glPushClientAttrib",
                (
                    rng.choice(
                        (
                            E.GL_CLIENT_ALL_ATTRIB_BITS,
                            E.GL_CLIENT_PIXEL_STORE_BIT,
                            E.GL_CLIENT_VERTEX_ARRAY_BIT,
                        )
                    ),
                ),
            )
        ] * rng.choice((2, 17)) + [("glPopClientAttrib", ())] * rng.randrange(19)

    def mask(self) -> int:
        r = self.rng.random()
        if r < 0.1:
            return E.GL_ALL_ATTRIB_BITS
        if r < 0.15:
            return self.rng.choice((0, self.rng.getrandbits(32)))
        mask = 0
        for bit in self.rng.sample(ATTRIB_BITS, self.rng.randint(1, 4)):
            mask |= bit
        return mask

    def attributes(self) -> list[Call]:
        rng = self.rng
        r = rng.random()
        if r < 0.35:
            return [("glPushAttrib", (self.mask(),))]
        if r < 0.65:
            return [("glPopAttrib", ())]
        if r < 0.8:
            bits = rng.choice(
                (
                    E.GL_CLIENT_ALL_ATTRIB_BITS,
                    E.GL_CLIENT_PIXEL_STORE_BIT,
                    E.GL_CLIENT_VERTEX_ARRAY_BIT,
                    0,
                )
            )
            return [("glPushClientAttrib", (bits,))]
        return [("glPopClientAttrib", ())]

    def current(self) -> list[Call]:
        rng = self.rng
        kind = rng.randrange(8)
        suffix = rng.choice(("b", "s", "i", "f", "d", "ub", "us", "ui"))
        vector = rng.random() < 0.3
        integer_values = (0, 1, -1, 127, 255, 32767, -32768, 65535, 2147483647, -2147483648)

        def values(count: int, suffix: str) -> tuple:
            if suffix in "fd":
                return self.numbers(count)
            allowed = [v for v in integer_values if _fits(v, suffix)]
            return tuple(rng.choice(allowed) for _ in range(count))

        if kind <= 1:
            size = rng.choice((3, 4))
            name, args = f"glColor{size}{suffix}", values(size, suffix)
        elif kind == 2:
            suffix = rng.choice(("b", "s", "i", "f", "d"))
            name, args = f"glNormal3{suffix}", values(3, suffix)
        elif kind == 3 and rng.random() < 0.3:
            # Four components only: the shrinking of glTexCoord's (texcoord-shrunk-twice-
            # keeps-components) is followed for unit 0's calls alone.
            suffix = rng.choice("sifd")
            target = rng.choice(MULTI_TEXCOORD_TARGETS)
            name, args = f"glMultiTexCoord4{suffix}", values(4, suffix)
            if vector:
                return [(name + "v", (target, args))]
            return [(name, (target, *args))]
        elif kind == 3:
            size, suffix = rng.randint(1, 4), rng.choice("sifd")
            name, args = f"glTexCoord{size}{suffix}", values(size, suffix)
        elif kind == 4:
            name, args = f"glFogCoord{rng.choice('fd')}", values(1, "f")
        elif kind == 5:
            name, args = f"glSecondaryColor3{suffix}", values(3, suffix)
        elif kind == 6:
            suffix = rng.choice(("s", "i", "f", "d", "ub"))
            name, args = f"glIndex{suffix}", values(1, suffix)
        else:
            return [("glEdgeFlag", (rng.choice((0, 1, 2, 255)),))]
        return [(name + "v", (args,))] if vector else [(name, args)]

    def lighting(self) -> list[Call]:
        rng = self.rng
        r = rng.random()
        light = self.pick(LIGHTS, [E.GL_LIGHT0 + 8, *BAD_ENUMS], 0.05)
        pname = self.pick(LIGHT_PARAMS, p_bad=0.08)
        if r < 0.45:
            name = rng.choice(("glLightfv", "glLightiv"))
            if name == "glLightiv":
                params = tuple(
                    rng.choice((0, 1, -1, 2, 90, 128, 180, 2147483647)) for _ in range(4)
                )
            else:
                params = tuple(
                    rng.choice((0.0, 1.0, -1.0, 0.5, 2.0, 45.0, 90.0, 128.0, 180.0, 129.0, -0.5))
                    for _ in range(4)
                )
            return [(name, (light, pname, params))]
        if r < 0.6:
            name = rng.choice(("glLightf", "glLighti"))
            value = rng.choice((0, 1, 2, 45, 90, 128, 180, -1, 200))
            return [(name, (light, pname, float(value) if name == "glLightf" else value))]
        if r < 0.85:
            name = rng.choice(
                ("glLightModelf", "glLightModeli", "glLightModelfv", "glLightModeliv")
            )
            model_pname = self.pick(
                _enums(
                    "GL_LIGHT_MODEL_AMBIENT",
                    "GL_LIGHT_MODEL_LOCAL_VIEWER",
                    "GL_LIGHT_MODEL_TWO_SIDE",
                    "GL_LIGHT_MODEL_COLOR_CONTROL",
                )
            )
            value = rng.choice((0, 1, 2, E.GL_SINGLE_COLOR, E.GL_SEPARATE_SPECULAR_COLOR))
            if name.endswith("v"):
                params = (value, *(rng.choice((0, 1, 2)) for _ in range(3)))
                return [
                    (
                        name,
                        (model_pname, tuple(float(p) for p in params) if "f" in name else params),
                    )
                ]
            return [(name, (model_pname, float(value) if name == "glLightModelf" else value))]
        return [
            (
                "glColorMaterial",
                (
                    self.pick(FACES),
                    self.pick(
                        _enums(
                            "GL_EMISSION",
                            "GL_AMBIENT",
                            "GL_DIFFUSE",
                            "GL_SPECULAR",
                            "GL_AMBIENT_AND_DIFFUSE",
                        )
                    ),
                ),
            )
        ]

    def material(self) -> list[Call]:
        rng = self.rng
        name = rng.choice(("glMaterialfv", "glMaterialiv", "glMaterialf", "glMateriali"))
        face = self.pick(FACES)
        pname = self.pick(MATERIAL_PARAMS)
        if name.endswith("v"):
            if name == "glMaterialiv":
                params = tuple(rng.choice((0, 1, -1, 64, 128, 129, 2147483647)) for _ in range(4))
            else:
                params = tuple(
                    rng.choice((0.0, 1.0, 0.5, -1.0, 64.0, 128.0, 129.0, 2.0)) for _ in range(4)
                )
            return [(name, (face, pname, params))]
        value = rng.choice((0, 1, 10, 128, 129, -1))
        return [(name, (face, pname, float(value) if name == "glMaterialf" else value))]

    def raster_state(self) -> list[Call]:
        rng = self.rng
        kind = rng.randrange(15)
        if kind == 0:
            r = rng.random()
            if r < 0.3:
                pname = self.pick(POINT_PARAMETERS)
                if rng.random() < 0.5:
                    name, count = rng.choice((("glPointParameterf", 1), ("glPointParameteri", 1)))
                    value = rng.choice(FRACTIONS + (3.0, 300.0))
                    return [(name, (pname, int(value) if name[-1] == "i" else value))]
                vector = tuple(rng.choice(FRACTIONS) for _ in range(3))
                if rng.random() < 0.5:
                    return [("glPointParameterfv", (pname, vector))]
                return [("glPointParameteriv", (pname, tuple(int(v) for v in vector)))]
            if r < 0.4:
                return [("glSampleCoverage", (rng.choice(FRACTIONS), rng.choice((0, 1, 5))))]
            return [
                (
                    rng.choice(("glLineWidth", "glPointSize")),
                    (rng.choice((1.0, 2.0, 0.5, 0.0, -1.0, 300.0, float("nan"), float("inf"))),),
                )
            ]
        if kind == 1:
            return [
                (
                    "glLineStipple",
                    (rng.choice((1, 0, -3, 3, 256, 300)), rng.choice((0xFFFF, 0x0F0F, 0, 0x1FFFF))),
                )
            ]
        if kind == 2:
            return [
                (
                    "glPolygonMode",
                    (
                        self.pick(FACES),
                        self.pick(
                            _enums("GL_POINT", "GL_LINE", "GL_FILL"),
                            _enums("GL_FLOAT", "GL_SMOOTH"),
                        ),
                    ),
                )
            ]
        if kind == 3:
            return [("glPolygonOffset", (self.number(), self.number()))]
        if kind == 4:
            return [("glPolygonStipple", (Pattern("uint8", STIPPLE_BYTES, rng.randrange(11)),))]
        if kind == 5:
            return [("glScissor", tuple(rng.choice((0, 1, 4, 16, -2, 40000)) for _ in range(4)))]
        if kind == 6:
            return [("glCullFace", (self.pick(FACES),))]
        if kind == 7:
            return [("glFrontFace", (self.pick(_enums("GL_CW", "GL_CCW")),))]
        if kind == 8:
            return [("glShadeModel", (self.pick(_enums("GL_FLAT", "GL_SMOOTH")),))]
        if kind == 9:
            return [
                (
                    "glDepthFunc",
                    (
                        self.pick(
                            _enums(
                                "GL_NEVER",
                                "GL_LESS",
                                "GL_EQUAL",
                                "GL_LEQUAL",
                                "GL_GREATER",
                                "GL_NOTEQUAL",
                                "GL_GEQUAL",
                                "GL_ALWAYS",
                            )
                        ),
                    ),
                )
            ]
        return [
            (
                "glHint",
                (
                    self.pick(HINT_TARGETS),
                    self.pick(_enums("GL_FASTEST", "GL_NICEST", "GL_DONT_CARE")),
                ),
            )
        ]

    def framebuffer(self) -> list[Call]:
        rng = self.rng
        kind = rng.randrange(15)
        if kind == 0:
            return [
                ("glClearColor", tuple(rng.choice((0.0, 0.5, 1.0, -1.0, 2.0)) for _ in range(4)))
            ]
        if kind == 1:
            return [("glClearDepth", (rng.choice((0.0, 0.5, 1.0, -1.0, 2.0)),))]
        if kind == 2:
            return [("glClearStencil", (rng.choice((0, 1, 255, 256, -1)),))]
        if kind == 3:
            bits = rng.choice(
                (
                    E.GL_COLOR_BUFFER_BIT,
                    E.GL_DEPTH_BUFFER_BIT | E.GL_COLOR_BUFFER_BIT,
                    E.GL_STENCIL_BUFFER_BIT,
                    E.GL_ACCUM_BUFFER_BIT,
                    0,
                    0x8000,
                    1,
                )
            )
            return [("glClear", (bits,))]
        if kind == 4:
            return [("glDepthMask", (rng.choice((0, 1, 2, 255)),))]
        if kind == 5:
            return [("glColorMask", tuple(rng.choice((0, 1, 2)) for _ in range(4)))]
        if kind == 6:
            return [("glAlphaFunc", (self.pick(COMPARISONS), rng.choice(FRACTIONS)))]
        if kind == 7:
            factors = tuple(self.pick(BLEND_FACTORS) for _ in range(4))
            if rng.random() < 0.5:
                return [("glBlendFunc", factors[:2])]
            return [("glBlendFuncSeparate", factors)]
        if kind == 8:
            if rng.random() < 0.5:
                return [("glBlendEquation", (self.pick(BLEND_EQUATIONS),))]
            return [("glBlendColor", tuple(rng.choice(FRACTIONS) for _ in range(4)))]
        if kind == 9:
            return [("glLogicOp", (self.pick(LOGIC_OPS),))]
        if kind == 10:
            return [
                (
                    "glStencilFunc",
                    (
                        self.pick(COMPARISONS),
                        rng.choice(STENCIL_VALUES),
                        rng.choice(STENCIL_VALUES),
                    ),
                )
            ]
        if kind == 11:
            return [("glStencilOp", tuple(self.pick(STENCIL_OPS) for _ in range(3)))]
        if kind == 12:
            return [("glStencilMask", (rng.choice(STENCIL_VALUES),))]
        if kind == 13:
            return [self.fog()]
        if kind == 14 and rng.random() < 0.6:
            if rng.random() < 0.5:
                return [("glIndexMask", (rng.choice(STENCIL_VALUES),))]
            return [("glClearIndex", (rng.choice((0.0, 2.7, 5.0, -1.0, 1e10, 65536.5)),))]
        return [(rng.choice(("glFlush", "glFinish")), ())]

    def fog(self) -> Call:
        rng = self.rng
        pname = self.pick(FOG_PNAMES)
        if pname == E.GL_FOG_COLOR:
            values = tuple(rng.choice(FRACTIONS) for _ in range(4))
            if rng.random() < 0.5:
                return ("glFogfv", (pname, values))
            return (
                "glFogiv",
                (pname, tuple(rng.choice((0, 1, 2**30, -(2**31))) for _ in range(4))),
            )
        if pname in (E.GL_FOG_MODE, E.GL_FOG_COORD_SRC):
            value = self.pick(FOG_ENUMS)
            return (rng.choice(("glFogi", "glFogf")), (pname, value))
        if rng.random() < 0.5:
            return ("glFogi", (pname, rng.choice((0, 1, 3, -1))))
        return ("glFogf", (pname, rng.choice((0.0, 0.5, 1.0, 3.0, -1.0, 1e30))))

    def pixels(self) -> list[Call]:
        rng = self.rng
        r = rng.random()
        if r < 0.15:
            name = rng.choice(("glDrawBuffer", "glReadBuffer"))
            return [(name, (self.pick(COLOR_BUFFERS),))]
        if r < 0.2:
            return [("glClearAccum", tuple(rng.choice(FRACTIONS) for _ in range(4)))]
        if r < 0.25:
            return [("glAccum", (self.pick(ACCUM_OPS), rng.choice(FRACTIONS)))]
        if r < 0.6:
            name = rng.choice(("glPixelStorei", "glPixelStoref"))
            pname = self.pick(PIXEL_STORE)
            value = rng.choice((0, 1, 2, 3, 4, 8, -1, 5))
            return [(name, (pname, float(value) if name == "glPixelStoref" else value))]
        rect = (
            rng.choice((0, 2, -2, 14)),
            rng.choice((0, 3, -1, 15)),
            rng.choice((0, 1, 4, -1)),
            rng.choice((0, 1, 4, -1)),
        )
        return [
            ("glReadPixels", (*rect, self.pick(READ_FORMATS), self.pick(READ_TYPES), Out(READBACK)))
        ]

    def transfer(self) -> list[Call]:
        """glPixelTransfer, glPixelZoom, glPixelMap and glGetPixelMap (of known maps only:
        PyOpenGL's glGetPixelMap raises KeyError for another before calling GL, which
        tests/probes_transfer.py compares)."""
        rng = self.rng
        r = rng.random()
        if r < 0.4:
            name = rng.choice(("glPixelTransferf", "glPixelTransferi"))
            value = rng.choice(TRANSFER_VALUES)
            if name == "glPixelTransferi":
                value = int(value) if abs(value) < 2**31 else -1
            return [(name, (self.pick(TRANSFER_PNAMES, p_bad=0.08), value))]
        if r < 0.5:
            return [("glPixelZoom", (rng.choice(TRANSFER_VALUES), rng.choice(TRANSFER_VALUES)))]
        if r < 0.8:
            name = rng.choice(("glPixelMapfv", "glPixelMapuiv", "glPixelMapusv"))
            size = rng.choice(MAP_SIZES + ((257,) if name == "glPixelMapfv" else ()))
            count = max(size, 1)
            if name == "glPixelMapfv":
                values = Data("float32", tuple(rng.choice(MAP_VALUES) for _ in range(count)))
            else:
                dtype, top = ("uint32", 2**32 - 1) if name == "glPixelMapuiv" else ("uint16", 65535)
                choices = (0, 1, 3, 255, top // 2, top)
                values = Data(dtype, tuple(rng.choice(choices) for _ in range(count)))
            return [(name, (self.pick(PIXEL_MAPS, p_bad=0.08), size, values))]
        name = rng.choice(("glGetPixelMapfv", "glGetPixelMapuiv", "glGetPixelMapusv"))
        return [(name, (rng.choice(PIXEL_MAPS),))]

    def raster(self) -> list[Call]:
        """glRasterPos and glWindowPos of every form, glBitmap (moves, empty and NULL
        images, negative sizes), and glDrawPixels and glCopyPixels of a few pixels: their
        errors and the raster state they leave (the snapshot reads it)."""
        rng = self.rng
        r = rng.random()
        if r < 0.6:
            stem, size = (
                ("glRasterPos", rng.choice((2, 3, 4)))
                if r < 0.4
                else ("glWindowPos", rng.choice((2, 3)))
            )
            suffix = rng.choice("sifd")
            if suffix in "fd":
                args = tuple(
                    rng.choice((0.0, 0.5, -0.25, 1.0, -1.0, 2.0, 0.999, 5.5)) for _ in range(size)
                )
            else:
                args = tuple(rng.choice((0, 1, -1, 3, 100, -7)) for _ in range(size))
            name = f"{stem}{size}{suffix}"
            return [(name + "v", (args,))] if rng.random() < 0.3 else [(name, args)]
        if r < 0.85:
            width, height = rng.choice((0, 1, 8, 9, -1)), rng.choice((0, 1, 2, -1))
            image = None  # or memory for the largest bitmap under any unpack state
            if rng.random() < 0.6:
                image = Ramp("uint8", BITMAP_BYTES, rng.randrange(256))
            elif rng.random() < 0.5:
                image = Data("uint8", (0,) * BITMAP_BYTES)
            moves = tuple(rng.choice((0.0, 1.0, -2.5, 8.0, 0.25)) for _ in range(4))
            return [("glBitmap", (width, height, *moves, image))]
        if r < 0.95:
            width, height = rng.choice((0, 1, 2, -1)), rng.choice((0, 1, 2))
            fmt = self.pick(READ_FORMATS, p_bad=0.1)
            kind = self.pick(READ_TYPES, p_bad=0.1)
            return [("glDrawPixels", (width, height, fmt, kind, self.texels(kind)))]
        kind = self.pick(_enums("GL_COLOR", "GL_DEPTH", "GL_STENCIL"), p_bad=0.2)
        rect = (rng.choice((0, 1, -2)), rng.choice((0, 2)), rng.choice((0, 1, 3, -1)), 2)
        return [("glCopyPixels", (*rect, kind))]

    def selection(self) -> list[Call]:
        """Selection and feedback: the buffers (sizes up to their arrays', negative, 0; bad
        feedback types), glRenderMode of every mode and bad ones, the name stack's commands
        past both ends, glPassThrough; sometimes a whole pass around a few primitives. The
        draws of the other makers land in whatever mode is set, and glRenderMode's results
        (PyOpenGL's hit records and parsed feedback) are compared."""
        rng = self.rng
        modes = _enums("GL_RENDER", "GL_SELECT", "GL_FEEDBACK")
        select = ("glSelectBuffer", (rng.choice((0, 1, 5, 16, 64, -1)), Out(256, "uint32")))
        kind = self.pick(FEEDBACK_TYPES, _enums("GL_RGBA", "GL_COLOR_INDEX"), p_bad=0.1)
        feedback = (
            "glFeedbackBuffer",
            (rng.choice((0, 1, 7, 64, 512, -1)), kind, Out(2048, "float32")),
        )
        names = [
            ("glInitNames", ()),
            ("glPushName", (rng.choice((0, 1, 7, 0xFFFFFFFF)),)),
            ("glPopName", ()),
            ("glLoadName", (rng.choice((0, 2, 0x80000000)),)),
            ("glPassThrough", (rng.choice(FLOATS),)),
        ]
        r = rng.random()
        if r < 0.3:
            mode = rng.choice(("GL_SELECT", "GL_FEEDBACK"))
            calls = [select if mode == "GL_SELECT" else feedback, ("glRenderMode", (Enum(mode),))]
            calls += rng.sample(names, 2) + self.begin_block() + rng.sample(names, 1)
            return calls + [("glRenderMode", (self.pick(modes, _enums("GL_RGBA")),))]
        if r < 0.5:
            return [("glRenderMode", (self.pick(modes, _enums("GL_RGBA", "GL_POINT")),))]
        if r < 0.65:
            return [select]
        if r < 0.8:
            return [feedback]
        burst = (
            [names[0]] + [names[1]] * rng.choice((1, 3, 65)) + [names[2]] * rng.choice((1, 2, 66))
        )
        return rng.sample(names, rng.randint(1, 3)) if rng.random() < 0.6 else burst

    def list_name(self) -> int:
        return self.rng.choice((*range(1, MAX_LIST_NAME + 1), 0))

    def lists(self) -> list[Call]:
        rng = self.rng
        kind = rng.randrange(9)
        if kind <= 1:
            return [
                (
                    "glNewList",
                    (self.list_name(), self.pick(_enums("GL_COMPILE", "GL_COMPILE_AND_EXECUTE"))),
                )
            ]
        if kind <= 3:
            return [("glEndList", ())]
        if kind == 4:
            return [("glCallList", (rng.choice((*range(1, MAX_LIST_NAME + 1), 0, 99)),))]
        if kind == 5:
            kind_enum = self.pick(LIST_TYPES)
            count = rng.choice((0, 1, 2, 2, -1))
            names = [rng.randrange(MAX_LIST_NAME + 1) for _ in range(max(count, 0))]
            return [("glCallLists", (count, kind_enum, _list_names(kind_enum, names)))]
        if kind == 6:
            return [("glGenLists", (rng.choice((0, 1, 2, 5, -1)),))]
        if kind == 7:
            return [
                (
                    "glDeleteLists",
                    (rng.choice((0, 1, 3, 7, 4294967295)), rng.choice((0, 1, 2, 10, -1, 1000))),
                )
            ]
        if rng.random() < 0.5:
            return [("glIsList", (rng.choice((0, 1, 2, 5, 8, 99)),))]
        return [("glListBase", (rng.choice((0, 1, 2, -1, 100)),))]

    def vertex(self) -> Call:
        rng = self.rng
        size = rng.choice((2, 3, 4))
        suffix = rng.choice("sifd")
        values = tuple(rng.choice((0, 1, -1, 2)) for _ in range(size))
        if suffix in "fd":
            values = tuple(float(v) / 2 for v in values)
        return (f"glVertex{size}{suffix}", values)

    def begin_block(self) -> list[Call]:
        rng = self.rng
        calls: list[Call] = [("glBegin", (self.pick(MODES, p_bad=0.08),))]
        for _ in range(rng.randrange(7)):
            r = rng.random()
            if r < 0.45:
                calls.append(self.vertex())
            elif r < 0.6:
                calls += self.current()
            elif r < 0.68:
                calls += self.material()
            elif r < 0.72:
                calls.append(("glArrayElement", (rng.randrange(8),)))
            elif r < 0.76:
                calls.append(("glCallList", (rng.randrange(1, MAX_LIST_NAME + 1),)))
            elif r < 0.82:
                calls.append(self.evaluation())
            else:  # anything else, which is mostly not allowed here
                others = [(w, m) for w, m in self._makers if m != self.begin_block]
                (maker,) = rng.choices([m for _, m in others], [w for w, _ in others])
                calls += maker()[:1]
        if rng.random() < 0.9:
            calls.append(("glEnd", ()))
        return calls

    def evaluators(self) -> list[Call]:
        """glMap1 and glMap2 (PyOpenGL's C forms) of every target with orders, strides and
        domains valid or not, glMapGrid, glGetMap into a buffer, the maps' enables,
        glEvalMesh, and evaluations in and out of glBegin/glEnd. The control points are a
        block of memory larger than any order and stride here reach (a compiled glMap
        copies them before any check)."""
        rng = self.rng
        r = rng.random()
        kind = rng.choice("fd")
        dtype = "float32" if kind == "f" else "float64"
        points = Pattern(dtype, EVAL_POINTS, rng.randrange(11))
        if r < 0.2:
            target = self.pick(MAP1_TARGETS, MAP2_TARGETS + BAD_ENUMS[:2])
            k = S.MAP1_TARGETS.get(int(target), 4)
            u1, u2 = self._domain()
            args = (target, u1, u2, rng.choice((k, k, k + 1, 2 * k, k - 1, 0)))
            return [(f"glMap1{kind}", (*args, rng.choice(EVAL_ORDERS), points))]
        if r < 0.4:
            target = self.pick(MAP2_TARGETS, MAP1_TARGETS + BAD_ENUMS[:2])
            k = S.MAP2_TARGETS.get(int(target), 4)
            uorder, vorder = rng.choice(EVAL_ORDERS), rng.choice(EVAL_ORDERS[:6])
            if rng.random() < 0.5:
                uorder, vorder = vorder, uorder
            ustride = rng.choice((k * max(vorder, 1), k * max(vorder, 1) + 1, k, 1, 0))
            vstride = rng.choice((k, k, k + 1, k - 1, 0))
            u1, u2 = self._domain()
            v1, v2 = self._domain()
            args = (target, u1, u2, ustride, uorder, v1, v2, vstride, vorder, points)
            return [(f"glMap2{kind}", args)]
        if r < 0.5:
            if rng.random() < 0.5:
                return [(f"glMapGrid1{kind}", (rng.choice(GRID_SEGMENTS), *self._domain()))]
            u, v = self._domain(), self._domain()
            return [
                (
                    f"glMapGrid2{kind}",
                    (rng.choice(GRID_SEGMENTS), *u, rng.choice(GRID_SEGMENTS), *v),
                )
            ]
        if r < 0.65:
            getter, dtype = rng.choice(MAP_GETTERS)
            target = self.pick(MAP1_TARGETS + MAP2_TARGETS)
            query = self.pick(_enums("GL_COEFF", "GL_ORDER", "GL_DOMAIN"))
            return [(getter, (target, query, Out(MAP_READBACK, dtype)))]
        if r < 0.8:
            name = rng.choice(("glEnable", "glEnable", "glDisable"))
            return [(name, (rng.choice(MAP1_TARGETS + MAP2_TARGETS),))]
        if r < 0.9:
            first, last = rng.choice(MESH_RANGES), rng.choice(MESH_RANGES)
            if rng.random() < 0.4:
                mode = self.pick(_enums("GL_POINT", "GL_LINE"), _enums("GL_FILL", "GL_POINTS"))
                return [("glEvalMesh1", (mode, first, last))]
            mode = self.pick(_enums("GL_POINT", "GL_LINE", "GL_FILL"), p_bad=0.08)
            return [
                (
                    "glEvalMesh2",
                    (mode, first, last, rng.choice(MESH_RANGES), rng.choice(MESH_RANGES)),
                )
            ]
        if r < 0.93:
            return [self.evaluation()]
        if r < 0.96:
            return self._patches_with_auto_normal(kind, points)
        mode = self.pick(MODES, p_bad=0.0)
        return [
            ("glBegin", (mode,)),
            *(self.evaluation() for _ in range(rng.randrange(1, 6))),
            ("glEnd", ()),
        ]

    def _patches_with_auto_normal(self, kind: str, points: Pattern) -> list[Call]:
        """Both vertex patches of orders 2 and more, GL_AUTO_NORMAL on, a mesh or
        evaluations (lit or not), GL_AUTO_NORMAL off (most of the time)."""
        rng = self.rng
        calls: list[Call] = []
        for target, k in ((E.GL_MAP2_VERTEX_3, 3), (E.GL_MAP2_VERTEX_4, 4)):
            uorder, vorder = rng.choice((2, 3, 4, 5)), rng.choice((2, 3, 4, 5))
            args = (0.0, 1.0, k * vorder, uorder, -1.0, 1.0, k, vorder, points)
            calls.append((f"glMap2{kind}", (_by_value([target])[0], *args)))
        calls.append(("glEnable", (Enum("GL_AUTO_NORMAL"),)))
        calls.append(("glEnable", (rng.choice(MAP2_TARGETS),)))
        mode = self.pick(_enums("GL_POINT", "GL_LINE", "GL_FILL"), p_bad=0.0)
        calls.append(("glEvalMesh2", (mode, 0, rng.choice((1, 2, 3)), 0, rng.choice((1, 2)))))
        calls.append(self.evaluation())
        if rng.random() < 0.8:
            calls.append(("glDisable", (Enum("GL_AUTO_NORMAL"),)))
        return calls

    def evaluation(self) -> Call:
        """One glEvalCoord or glEvalPoint of any form."""
        rng = self.rng
        r = rng.random()
        if r < 0.3:
            return ("glEvalPoint1", (rng.choice(MESH_RANGES),))
        if r < 0.5:
            return ("glEvalPoint2", (rng.choice(MESH_RANGES), rng.choice(MESH_RANGES)))
        dimension, kind, vector = rng.choice("12"), rng.choice("fd"), rng.random() < 0.4
        values = tuple(rng.choice(EVAL_PARAMETERS) for _ in range(int(dimension)))
        name = f"glEvalCoord{dimension}{kind}{'v' if vector else ''}"
        return (name, (values,) if vector else values)

    def _domain(self) -> tuple[float, float]:
        low = self.rng.choice(EVAL_PARAMETERS)
        return low, self.rng.choice((low,) + EVAL_PARAMETERS)

    def arrays(self) -> list[Call]:
        rng = self.rng
        kind = rng.randrange(6)
        if kind <= 1:
            name, sizes, types = rng.choice(POINTERS)
            stride = rng.choice((0, 0, 8, 16, 32, 64, -4))
            if types is None:
                return [(name, (stride, Pattern("uint8", ARRAY_BYTES, rng.randrange(11))))]
            kind_enum = self.pick(types, p_bad=0.08)
            dtype = _DTYPES.get(kind_enum, "float32")
            memory = Pattern(dtype, ARRAY_BYTES // _itemsize(dtype), rng.randrange(11))
            if sizes is None:
                return [(name, (kind_enum, stride, memory))]
            return [(name, (self.pick(list(sizes), [0, 1, 5], 0.08), kind_enum, stride, memory))]
        if kind == 2:
            fmt = self.pick(INTERLEAVED, p_bad=0.08)
            stride = rng.choice((0, 0, 64, -4))
            return [
                (
                    "glInterleavedArrays",
                    (fmt, stride, Pattern("float32", ARRAY_BYTES // 4, rng.randrange(11))),
                )
            ]
        if kind == 3:
            return [
                (
                    "glDrawArrays",
                    (
                        self.pick(MODES, p_bad=0.08),
                        rng.randrange(4),
                        rng.choice((0, 1, 3, 4, 5, -1)),
                    ),
                )
            ]
        if kind == 4:
            index_type = self.pick(
                _enums("GL_UNSIGNED_BYTE", "GL_UNSIGNED_SHORT", "GL_UNSIGNED_INT"), p_bad=0.08
            )
            count = rng.choice((0, 1, 3, 4, 6, -1))
            dtype = _DTYPES.get(index_type, "uint8")
            indices = Data(dtype, tuple(rng.randrange(8) for _ in range(max(count, 1))))
            return [("glDrawElements", (self.pick(MODES, p_bad=0.08), count, index_type, indices))]
        return [("glArrayElement", (rng.randrange(8),))]

    # -- textures ------------------------------------------------------------------------

    def texture_target(self, proxy_dims: int = 0) -> int:
        """GL_TEXTURE_1D or 2D (the proxy of ``proxy_dims`` dimensions sometimes), or a bad
        target."""
        valid = list(TEXTURE_TARGETS)
        if proxy_dims:
            valid.append(PROXY_TARGETS[proxy_dims])
        return self.pick(valid, BAD_TEXTURE_TARGETS, 0.08)

    def texels(self, kind: int) -> Ramp:
        """Image memory holding the largest image of IMAGE_SIZES (and glDrawPixels') under
        any unpack state the generator sets, in the dtype PyOpenGL converts ``kind``'s data
        to (so that it is passed as it is)."""
        packed = PACKED_TYPES.get(kind)
        dtype = _WORD_DTYPES[packed.word_bits] if packed else _DTYPES.get(kind, "uint8")
        return Ramp(dtype, TEXELS_BYTES // _itemsize(dtype), self.rng.randrange(256))

    def unit(self) -> Enum | int:
        """A texture unit for glActiveTexture and glClientActiveTexture: mostly the first
        few; past the 8 with coordinates, and a bad one, now and then; never past 31, where
        Mesa's texture matrix commands write past its stacks."""
        rng = self.rng
        if rng.random() < 0.85:
            return Enum(f"GL_TEXTURE{rng.choice((0, 0, 1, 2, 3, 7))}")
        return rng.choice((Enum("GL_TEXTURE8"), Enum("GL_TEXTURE31"), 0x1234, 0))

    def image_arguments(self, dims: int, target: int) -> tuple[tuple, Ramp | None]:
        """Sizes and data of a glTexImage: small images with data, and now and then a large
        one with a NULL image or a proxy target (Mesa would read past the memory given)."""
        rng = self.rng
        proxy = target == PROXY_TARGETS[dims]
        large = rng.random() < 0.1
        sizes = tuple(
            rng.choice(LARGE_SIZES if large and rng.random() < 0.7 else IMAGE_SIZES)
            for _ in range(dims)
        )
        kind = self.pick(IMAGE_TYPES, BAD_IMAGE_TYPES, 0.06)
        data = None if (large and not proxy) or rng.random() < 0.1 else self.texels(kind)
        if not proxy:  # a legal size past 64 only for proxies (glGetTexImage's memory)
            sizes = tuple(min(size, 64) if size <= S.MAX_TEXTURE_SIZE else size for size in sizes)
        fmt = self.pick(IMAGE_FORMATS, BAD_IMAGE_FORMATS, 0.06)
        return (*sizes, rng.choice(BORDERS), fmt, kind), data

    def texture_images_beyond_2d(self) -> list[Call]:
        """3D images, cube map faces and compressed images, valid or not, small enough for
        the image memory; not glGetCompressedTexImage (the bytes Mesa's encoders leave
        unwritten: probes_compressed.py compares it)."""
        rng = self.rng
        r = rng.random()
        level, border = rng.choice(LEVELS), rng.choice(BORDERS)
        kind = self.pick(IMAGE_TYPES, BAD_IMAGE_TYPES, 0.06)
        fmt = self.pick(IMAGE_FORMATS, BAD_IMAGE_FORMATS, 0.06)
        data = None if rng.random() < 0.1 else self.texels(kind)
        internal = self.pick(INTERNAL_FORMAT_CHOICES, BAD_INTERNAL_FORMATS, 0.06)
        if r < 0.25:
            target = self.pick(TARGETS_3D, BAD_TEXTURE_TARGETS, 0.08)
            sizes = tuple(rng.choice(SIDES_3D) for _ in range(3))
            return [("glTexImage3D", (target, level, internal, *sizes, border, fmt, kind, data))]
        if r < 0.4:
            target = self.pick(TARGETS_3D[:1], BAD_TEXTURE_TARGETS, 0.08)
            offsets = tuple(rng.choice((0, 0, 1, -1, 3)) for _ in range(3))
            sizes = tuple(rng.choice(SIDES_3D) for _ in range(3))
            return [("glTexSubImage3D", (target, level, *offsets, *sizes, fmt, kind, data))]
        if r < 0.48:
            target = self.pick(TARGETS_3D[:1], BAD_TEXTURE_TARGETS, 0.08)
            offsets = tuple(rng.choice((0, 0, 1, -1, 3)) for _ in range(3))
            corner = tuple(rng.choice((0, 0, 2, -3, 12)) for _ in range(2))
            sizes = tuple(rng.choice(SIDES_3D) for _ in range(2))
            return [("glCopyTexSubImage3D", (target, level, *offsets, *corner, *sizes))]
        face = self.pick(CUBE_FACES, [Enum("GL_TEXTURE_CUBE_MAP"), *BAD_TEXTURE_TARGETS], 0.08)
        side = rng.choice(IMAGE_SIZES)
        height = side if rng.random() < 0.9 else rng.choice(IMAGE_SIZES)
        if r < 0.68:
            return [
                ("glTexImage2D", (face, level, internal, side, height, border, fmt, kind, data))
            ]
        if r < 0.75:
            corner = tuple(rng.choice((0, 0, 2, -3, 12)) for _ in range(2))
            args = (face, level, internal, *corner, side, height, border)
            return [("glCopyTexImage2D", args)]
        # Compressed: a 2D texture's or a face's image of blocks, their bytes (PyOpenGL's
        # imageSize) right or wrong.
        target = face if rng.random() < 0.3 else self.texture_target()
        internal = self.pick(COMPRESSED_FORMATS, BAD_INTERNAL_FORMATS, 0.08)
        width, height = rng.choice((4, 8, 1, 2, 5, 0, -1)), rng.choice((4, 8, 1, 3, 0))
        packed = compressed.compressed_format(internal)
        size = compressed.image_size(packed, max(width, 0), height) if packed else 64
        size = size if rng.random() < 0.8 else rng.choice((0, max(size - 1, 0), size + 8))
        blocks = Ramp("uint8", size, rng.randrange(256))
        if r < 0.9:
            args = (target, level, internal, width, height, border, blocks)
            return [("glCompressedTexImage2D", args)]
        offsets = tuple(rng.choice((0, 0, 4, 2, -4)) for _ in range(2))
        args = (target, level, *offsets, width, height, internal, blocks)
        return [("glCompressedTexSubImage2D", args)]

    def textures(self) -> list[Call]:
        """Texture objects, images (glTexImage, glTexSubImage and the copies), parameters,
        the environment and texgen, their queries, and textured quads read back."""
        rng = self.rng
        r = rng.random()
        dims = rng.choice((1, 2, 2))
        stem = f"{dims}D"
        if r < 0.04:
            return [(rng.choice(("glActiveTexture", "glClientActiveTexture")), (self.unit(),))]
        if r < 0.08:
            return [("glBindTexture", (self.texture_target(), rng.choice((*TEXTURE_NAMES, 99))))]
        if r < 0.11:
            names = Data("uint32", tuple(rng.choice(TEXTURE_NAMES) for _ in range(3)))
            return [("glDeleteTextures", (rng.choice((1, 2, 3, 0, -1)), names))]
        if r < 0.13:
            return [(rng.choice(("glGenTextures", "glIsTexture")), (rng.choice((0, 1, 2, 3, -1)),))]
        if r < 0.15:
            names = Data("uint32", tuple(rng.choice(TEXTURE_NAMES) for _ in range(2)))
            priorities = Data("float32", (rng.choice((0.0, 0.5, 1.0, -1.0, 2.0)), 0.25))
            return [("glPrioritizeTextures", (rng.choice((1, 2, 0, -1)), names, priorities))]
        if r < 0.33:
            target = self.texture_target(dims)
            (*sizes, border, fmt, kind), data = self.image_arguments(dims, target)
            internal = self.pick(INTERNAL_FORMAT_CHOICES, BAD_INTERNAL_FORMATS, 0.06)
            level = rng.choice(LEVELS)
            args = (target, level, internal, *sizes, border, fmt, kind, data)
            return [(f"glTexImage{stem}", args)]
        if r < 0.41:
            target = self.texture_target()
            offsets = tuple(rng.choice((0, 0, 1, 2, 3, -1, -2, 8)) for _ in range(dims))
            sizes = tuple(rng.choice(IMAGE_SIZES) for _ in range(dims))
            kind = self.pick(IMAGE_TYPES, BAD_IMAGE_TYPES, 0.06)
            fmt = self.pick(IMAGE_FORMATS, BAD_IMAGE_FORMATS, 0.06)
            args = (target, rng.choice(LEVELS), *offsets, *sizes, fmt, kind, self.texels(kind))
            return [(f"glTexSubImage{stem}", args)]
        if r < 0.47:
            target = self.texture_target()
            internal = self.pick(INTERNAL_FORMAT_CHOICES, BAD_INTERNAL_FORMATS, 0.06)
            corner = tuple(rng.choice((0, 0, 2, -3, 12)) for _ in range(2))
            sizes = tuple(rng.choice(IMAGE_SIZES) for _ in range(dims))
            args = (target, rng.choice(LEVELS), internal, *corner, *sizes, rng.choice(BORDERS))
            return [(f"glCopyTexImage{stem}", args)]
        if r < 0.51:
            target = self.texture_target()
            offsets = tuple(rng.choice((0, 0, 1, 3, -1, 8)) for _ in range(dims))
            corner = tuple(rng.choice((0, 0, 2, -3, 12)) for _ in range(2))
            sizes = tuple(rng.choice(IMAGE_SIZES) for _ in range(dims))
            args = (target, rng.choice(LEVELS), *offsets, *corner, *sizes)
            return [(f"glCopyTexSubImage{stem}", args)]
        if r < 0.64:
            pname = self.pick(list(TEX_PARAMETERS), p_bad=0.06)
            return [
                self.parameter_call(
                    "glTexParameter", self.texture_target(), pname, TEX_PARAMETERS.get(pname, [0])
                )
            ]
        if r < 0.74:
            pname = self.pick(list(ENV_PARAMETERS) + [Enum("GL_TEXTURE_LOD_BIAS")], p_bad=0.06)
            target = ENV_TARGETS[pname == E.GL_TEXTURE_LOD_BIAS]
            target = self.pick([target], [ENV_TARGETS[pname != E.GL_TEXTURE_LOD_BIAS], *BAD_ENUMS])
            values = ENV_PARAMETERS.get(pname, [0.0, 0.5, -1.0, 2.0])
            return [self.parameter_call("glTexEnv", target, pname, values)]
        if r < 0.82:
            coord = self.pick(GEN_COORDS, p_bad=0.06)
            pname = self.pick(GEN_PNAMES, p_bad=0.06)
            values = GEN_MODES if pname == E.GL_TEXTURE_GEN_MODE else [0.0, 1.0, -0.5, 2.0]
            return [self.parameter_call("glTexGen", coord, pname, values, "ifd")]
        if r < 0.9:
            return [self.texture_query()]
        return self.textured_quad()

    def parameter_call(
        self, stem: str, target: int, pname: int, values: list, suffixes: str = "if"
    ) -> Call:
        """glTexParameter/glTexEnv/glTexGen in a scalar or vector form: one value, or four
        (color and plane pnames) from ``values``."""
        rng = self.rng
        suffix = rng.choice(suffixes)
        vector = rng.random() < 0.4
        count = 4 if pname in _VECTOR_PNAMES else 1
        chosen = [rng.choice(values) for _ in range(count)]
        if suffix == "i":
            chosen = [int(v) if abs(v) < 2**31 else 2**31 - 1 for v in chosen]
        else:
            chosen = [float(v) for v in chosen]
        if vector or count > 1:
            dtype = {"i": "int32", "f": "float32", "d": "float64"}[suffix]
            return (f"{stem}{suffix}v", (target, pname, Data(dtype, tuple(chosen))))
        return (f"{stem}{suffix}", (target, pname, chosen[0]))

    def texture_query(self) -> Call:
        rng = self.rng
        r = rng.random()
        suffix = rng.choice("if")
        if r < 0.3:
            pname = self.pick(list(TEX_PARAMETERS) + _enums("GL_TEXTURE_RESIDENT"), p_bad=0.06)
            return (f"glGetTexParameter{suffix}v", (self.texture_target(), pname))
        if r < 0.55:
            pname = self.pick(LEVEL_PNAMES, p_bad=0.06)
            target = self.texture_target(rng.choice((1, 2)))
            return (f"glGetTexLevelParameter{suffix}v", (target, rng.choice(LEVELS), pname))
        if r < 0.7:
            pname = self.pick(list(ENV_PARAMETERS), p_bad=0.06)
            return (f"glGetTexEnv{suffix}v", (self.pick(ENV_TARGETS), pname))
        if r < 0.8:
            suffix = rng.choice("ifd")
            return (f"glGetTexGen{suffix}v", (self.pick(GEN_COORDS), self.pick(GEN_PNAMES)))
        fmt = self.pick(IMAGE_FORMATS, BAD_IMAGE_FORMATS, 0.06)
        kind = self.pick(IMAGE_TYPES, BAD_IMAGE_TYPES, 0.06)
        target = (
            self.texture_target()
            if rng.random() < 0.7
            else rng.choice((*TARGETS_3D[:1], *CUBE_FACES))
        )
        args = (target, rng.choice(LEVELS), fmt, kind, Out(TEXTURE_READBACK))
        return ("glGetTexImage", args)

    def textured_quad(self) -> list[Call]:
        """A quad over most of the window with texture coordinates past [0, 1], under
        whatever texture state the sequence built, read back."""
        rng = self.rng
        target = rng.choice(
            (*TEXTURE_TARGETS, *TEXTURE_TARGETS, *_enums("GL_TEXTURE_3D", "GL_TEXTURE_CUBE_MAP"))
        )
        low, high = rng.choice(((0.0, 1.0), (-0.5, 1.5), (0.25, 0.75), (-2.0, 3.0)))
        corners = ((-0.9, -0.8), (0.9, -0.8), (0.8, 0.9), (-0.8, 0.9))
        coords = ((low, low), (high, low), (high, high), (low, high))
        depths = (low, 0.5, high, 0.5)  # r: a 3D texture's slices, a cube map's direction
        calls: list[Call] = [("glEnable", (target,)), ("glBegin", (Enum("GL_QUADS"),))]
        for (x, y), (s, t), r in zip(corners, coords, depths, strict=True):
            q = rng.choice((1.0, 1.0, 2.0, 0.5))
            calls += [("glTexCoord4f", (s * q, t * q, r * q, q)), ("glVertex2f", (x, y))]
        calls += [
            ("glEnd", ()),
            (
                "glReadPixels",
                (0, 0, 16, 16, Enum("GL_RGBA"), Enum("GL_UNSIGNED_BYTE"), Out(READBACK)),
            ),
        ]
        return calls

    def clip_plane(self) -> list[Call]:
        plane = self.pick(
            [Enum(f"GL_CLIP_PLANE{i}") for i in range(6)]
            + [E.GL_CLIP_PLANE0 + 6, E.GL_CLIP_PLANE0 + 7],
            [E.GL_CLIP_PLANE0 + 8, *BAD_ENUMS],
            0.1,
        )
        if self.rng.random() < 0.6:
            return [("glClipPlane", (plane, self.numbers(4)))]
        return [("glGetClipPlane", (plane,))]

    # -- buffer objects and occlusion queries -------------------------------------------------

    def _target(self) -> int:
        return self.pick(BUFFER_TARGETS, p_bad=0.1)

    def buffers(self) -> list[Call]:
        """One buffer object command, valid or not (no draw: see buffer_block)."""
        rng = self.rng
        kind = rng.randrange(10)
        name = rng.choice((0, 1, 2, 3, 4, 9))
        if kind == 0:
            return [("glGenBuffers", (rng.choice((1, 2, 0, -1)),))]
        if kind == 1:
            return [("glBindBuffer", (self._target(), name))]
        if kind == 2:
            names = Data("uint32", (name, rng.choice((1, 2, 3, 4))))
            return [("glDeleteBuffers", (rng.choice((1, 2, 0, -1)), names))]
        if kind == 3:
            return [("glIsBuffer", (name,))]
        if kind == 4:
            size = rng.choice((0, 16, 64, 256, -1))
            data = Pattern("uint8", 256, rng.randrange(11)) if rng.random() < 0.7 else None
            return [("glBufferData", (self._target(), size, data, self.pick(USAGES)))]
        if kind == 5:
            offset, size = rng.choice((-1, 0, 4, 60, 250)), rng.choice((0, 4, 16, -1))
            data = Pattern("uint8", 64, rng.randrange(11))
            return [("glBufferSubData", (self._target(), offset, size, data))]
        if kind == 6:
            offset, size = rng.choice((-1, 0, 4, 60, 250)), rng.choice((0, 4, 16, -1))
            return [("glGetBufferSubData", (self._target(), offset, size, Out(256)))]
        if kind == 7:
            access = self.pick(_enums("GL_READ_ONLY", "GL_WRITE_ONLY", "GL_READ_WRITE"))
            return [("glMapBuffer", (self._target(), access))]
        if kind == 8:
            return [("glUnmapBuffer", (self._target(),))]
        return [("glGetBufferParameteriv", (self._target(), rng.choice(BUFFER_PNAMES)))]

    def buffer_block(self) -> list[Call]:
        """Arrays and indices in buffers, drawn: a buffer of BUFFER_BYTES bound, arrays at
        offsets into it, maybe an element array buffer of ELEMENT_BYTES, draws of every kind
        reading within them, then every array back in client memory with nothing bound."""
        rng = self.rng
        data = Pattern("float32", BUFFER_BYTES // 4, rng.randrange(11))
        calls: list[Call] = [
            ("glBindBuffer", (_ARRAY_BUFFER, rng.choice((1, 2)))),
            ("glBufferData", (_ARRAY_BUFFER, BUFFER_BYTES, data, rng.choice(USAGES))),
        ]
        for name, sizes, types in rng.sample(POINTERS, rng.randrange(1, 4)):
            kind_enum = rng.choice(types) if types else None
            stride, offset = rng.choice((0, 8, 16, 32)), Offset(rng.choice((0, 4, 8, 64)))
            if name == "glEdgeFlagPointer":
                calls.append((name, (stride, offset)))
            elif sizes is None:
                calls.append((name, (kind_enum, stride, offset)))
            else:
                calls.append((name, (rng.choice(sizes), kind_enum, stride, offset)))
            calls.append(("glEnableClientState", (rng.choice(CLIENT_ARRAYS),)))
        element_type = rng.choice(ELEMENT_TYPES)
        if rng.random() < 0.7:
            dtype = _DTYPES[element_type]
            indices = Pattern(dtype, ELEMENT_BYTES // _itemsize(dtype), rng.randrange(11))
            calls.append(("glBindBuffer", (_ELEMENT_BUFFER, rng.choice((3, 4)))))
            calls.append(
                ("glBufferData", (_ELEMENT_BUFFER, ELEMENT_BYTES, indices, rng.choice(USAGES)))
            )
        for _ in range(rng.randrange(1, 4)):
            mode, count = self.pick(MODES, p_bad=0.05), rng.choice((0, 1, 3, 4, 6, -1))
            offset = rng.choice((0, 1, 2, 4, 16))
            draw = rng.randrange(6)
            pointer = Offset(offset)
            if draw == 0:
                calls.append(("glDrawArrays", (mode, rng.randrange(4), count)))
            elif draw == 1:
                kind = self.pick([element_type], p_bad=0.08)  # the buffer's indices' type
                calls.append(("glDrawElements", (mode, count, kind, pointer)))
            elif draw == 2:
                start, end = rng.choice(((0, 10), (2, 7), (5, 3)))
                calls.append(
                    ("glDrawRangeElements", (mode, start, end, count, element_type, pointer))
                )
            elif draw == 3:
                firsts = Data("int32", (0, rng.randrange(4)))
                counts = Data("int32", (rng.choice((3, 4, 0)), rng.choice((2, 4, -1))))
                calls.append(
                    ("glMultiDrawArrays", (mode, firsts, counts, rng.choice((2, 1, 0, -1))))
                )
            elif draw == 4:
                counts = Data("int32", (rng.choice((3, 4, 0)), rng.choice((2, 4, -1))))
                pointers = Data("uint64", (offset, rng.choice((0, 4, 8))))
                primcount = rng.choice((2, 1, 0, -1))
                calls.append(
                    ("glMultiDrawElements", (mode, counts, element_type, pointers, primcount))
                )
            else:
                calls.append(("glArrayElement", (rng.randrange(8),)))
        calls += [("glBindBuffer", (_ARRAY_BUFFER, 0)), ("glBindBuffer", (_ELEMENT_BUFFER, 0))]
        return calls + list(PROLOGUE)

    def occlusion(self) -> list[Call]:
        """Occlusion queries: names, queries and results, and a draw counted."""
        rng = self.rng
        kind = rng.randrange(8)
        name = rng.choice((1, 2, 3, 0, 7))
        target = self.pick(_enums("GL_SAMPLES_PASSED"), p_bad=0.1)
        if kind == 0:
            return [("glGenQueries", (rng.choice((1, 2, 0)),))]
        if kind == 1:
            return [("glDeleteQueries", (rng.choice((1, 2, 0, -1)), Data("uint32", (name, 2))))]
        if kind == 2:
            return [("glIsQuery", (name,))]
        if kind == 3:
            return [("glBeginQuery", (target, name))]
        if kind == 4:
            return [("glEndQuery", (target,))]
        if kind == 5:
            pname = self.pick(_enums("GL_QUERY_COUNTER_BITS", "GL_CURRENT_QUERY"), p_bad=0.1)
            return [("glGetQueryiv", (target, pname))]
        getter = rng.choice(("glGetQueryObjectiv", "glGetQueryObjectuiv"))
        pname = self.pick(_enums("GL_QUERY_RESULT", "GL_QUERY_RESULT_AVAILABLE"), p_bad=0.1)
        if kind == 6:
            return [(getter, (name, pname))]
        return [
            ("glBeginQuery", (Enum("GL_SAMPLES_PASSED"), name)),
            *self.begin_block()[:8],
            ("glEnd", ()),
            ("glEndQuery", (Enum("GL_SAMPLES_PASSED"),)),
            (getter, (name, pname)),
        ]


def _itemsize(dtype: str) -> int:
    return {
        "int8": 1,
        "uint8": 1,
        "int16": 2,
        "uint16": 2,
        "int32": 4,
        "uint32": 4,
        "float32": 4,
        "float64": 8,
    }[dtype]


def _fits(value: int, suffix: str) -> bool:
    bits = {"b": 8, "s": 16, "i": 32, "ub": 8, "us": 16, "ui": 32}[suffix]
    if suffix.startswith("u"):
        return 0 <= value < 1 << bits
    return -(1 << (bits - 1)) <= value < 1 << (bits - 1)


def _list_names(kind: int, names: list[int]) -> Data:
    """glCallLists' names as client memory of the type ``kind`` names."""
    if kind in (E.GL_2_BYTES, E.GL_3_BYTES, E.GL_4_BYTES):
        width = {E.GL_2_BYTES: 2, E.GL_3_BYTES: 3, E.GL_4_BYTES: 4}[kind]
        return Data("uint8", tuple(b for n in names for b in n.to_bytes(width, "big")) or (0,))
    return Data(_DTYPES.get(kind, "uint8"), tuple(names) or (0,))


def generate(seed: int, count: int, length: int) -> list[list[Call]]:
    """``count`` sequences of ``length`` calls, the same for the same seed."""
    generator = Generator(random.Random(seed))
    return [generator.sequence(length) for _ in range(count)]
