"""One runner for both GLs: a call sequence executed against a GL namespace, observed.

``run(gl, calls)`` executes ``PROLOGUE + calls + EPILOGUE`` on ``gl`` (``glemu.GL`` with its
error checking off, or Mesa's ``OpenGL.GL`` with PyOpenGL's off, seen through
:class:`RawQueries`) and returns one observation per call: the error ``glGetError`` gives
after it, and its result (query values flat, output buffers as bytes). Between a glBegin
call and the next glEnd call the error is not read (``glGetError`` there is itself an error,
and PyOpenGL does not read it either): the glEnd's observation shows the first error made
inside. The epilogue ends any primitive and list left open and takes a snapshot of every
state value (:func:`snapshot_calls`).
"""

from __future__ import annotations

import ctypes
import math
from typing import Any

import numpy as np

from glemu.api.lighting import _LIGHT_PARAMETERS, _MATERIAL_PARAMETERS
from glemu.api.queries import STATE
from glemu.core import enums as E
from glemu.core import state as S
from glemu.texture.environment import COMBINE_PNAMES

from .values import MEMORY, Enum, Out, Pattern

Call = tuple[str, tuple]
Observation = tuple[Any, Any]  # (error or None when not read, result)

WIDTH = HEIGHT = 16  # the window of every sequence
ARRAY_BYTES = 2048  # each vertex array's memory: enough for index 8 at stride 64 of doubles
_POINTER_ARRAYS = (
    ("glVertexPointer", (4, Enum("GL_FLOAT"), 0)),
    ("glNormalPointer", (Enum("GL_FLOAT"), 0)),
    ("glColorPointer", (4, Enum("GL_FLOAT"), 0)),
    ("glTexCoordPointer", (4, Enum("GL_FLOAT"), 0)),
    ("glEdgeFlagPointer", (0,)),
    ("glIndexPointer", (Enum("GL_FLOAT"), 0)),
    ("glFogCoordPointer", (Enum("GL_FLOAT"), 0)),
    ("glSecondaryColorPointer", (3, Enum("GL_FLOAT"), 0)),
)
# Every array gets memory before anything can enable it: Mesa would read address 0.
PROLOGUE: list[Call] = [
    (name, (*args, Pattern("uint8" if name == "glEdgeFlagPointer" else "float32", n, i)))
    for i, (name, args) in enumerate(_POINTER_ARRAYS)
    for n in [ARRAY_BYTES if name == "glEdgeFlagPointer" else ARRAY_BYTES // 4]
]

QUERIED_PNAMES = sorted(STATE)
LIGHT_PNAMES = sorted(_LIGHT_PARAMETERS)
MATERIAL_PNAMES = sorted(p for p in _MATERIAL_PARAMETERS if p != E.GL_AMBIENT_AND_DIFFUSE)
CAPABILITIES = sorted([*S.INITIAL_CAPABILITIES, *S.UNIT_CAPABILITIES]) + sorted(S.client_arrays())
MAX_LIST_NAME = 8  # the names sequences define lists under


# The snapshot reads each state value as an integer and as a double: together they show
# every value's conversions apart from the boolean and float ones, which the generator's own
# queries cover (test_every_state_value_is_queried_through_all_four_getters); reading all
# four here would make the snapshot most of the tester's time.
SNAPSHOT_GETTERS = ("glGetIntegerv", "glGetDoublev")


def snapshot_calls() -> list[Call]:
    """Every state value, through :data:`SNAPSHOT_GETTERS` and the light, material, clip
    plane, list and stipple queries."""
    calls: list[Call] = [(g, (p,)) for p in QUERIED_PNAMES for g in SNAPSHOT_GETTERS]
    calls += [("glIsEnabled", (cap,)) for cap in CAPABILITIES]
    for light in range(S.MAX_LIGHTS):
        for pname in LIGHT_PNAMES:
            for getter in ("glGetLightfv", "glGetLightiv"):
                calls.append((getter, (E.GL_LIGHT0 + light, pname)))
    for face in (E.GL_FRONT, E.GL_BACK):
        for pname in MATERIAL_PNAMES:
            for getter in ("glGetMaterialfv", "glGetMaterialiv"):
                calls.append((getter, (face, pname)))
    calls += [("glGetClipPlane", (E.GL_CLIP_PLANE0 + i,)) for i in range(S.MAX_CLIP_PLANES)]
    calls += [("glIsList", (name,)) for name in range(MAX_LIST_NAME + 2)]
    for getter in PIXEL_MAP_GETTERS:
        calls += [(getter, (pixel_map,)) for pixel_map in S.PIXEL_MAPS]
    calls.append(("glGetPolygonStipple", (Out(STIPPLE_BYTES),)))
    for target in (*S.MAP1_TARGETS, *S.MAP2_TARGETS):
        for query in (E.GL_COEFF, E.GL_ORDER, E.GL_DOMAIN):
            calls.append(("glGetMapfv", (target, query, Out(MAP_READBACK, "float32"))))
    return calls + _texture_snapshot()


MAP_READBACK = 4096  # glGetMap's buffer, bytes: more than the largest map sequences make


def _texture_snapshot() -> list[Call]:
    """The bound 1D and 2D textures' parameters, their first levels' parameters and images,
    the environment and texgen."""
    calls: list[Call] = []
    for target in (E.GL_TEXTURE_1D, E.GL_TEXTURE_2D):
        calls += [("glGetTexParameterfv", (target, pname)) for pname in TEXTURE_PNAMES]
        for level in (0, 1):
            calls += [
                ("glGetTexLevelParameteriv", (target, level, pname))
                for pname in TEXTURE_LEVEL_PNAMES
            ]
        image = (target, 0, E.GL_RGBA, E.GL_FLOAT, Out(TEXTURE_READBACK))
        calls.append(("glGetTexImage", image))
    calls += [("glGetTexEnvfv", (E.GL_TEXTURE_ENV, pname)) for pname in ENV_PNAMES]
    calls.append(("glGetTexEnvfv", (E.GL_TEXTURE_FILTER_CONTROL, E.GL_TEXTURE_LOD_BIAS)))
    for coord in (E.GL_S, E.GL_T, E.GL_R, E.GL_Q):
        calls += [("glGetTexGendv", (coord, pname)) for pname in GEN_PNAMES]
    return calls


PIXEL_MAP_GETTERS = ("glGetPixelMapfv", "glGetPixelMapuiv", "glGetPixelMapusv")
TEXTURE_GETTERS = (
    "glGetTexParameterfv",
    "glGetTexParameteriv",
    "glGetTexLevelParameterfv",
    "glGetTexLevelParameteriv",
    "glGetTexEnvfv",
    "glGetTexEnviv",
    "glGetTexGenfv",
    "glGetTexGeniv",
    "glGetTexGendv",
)
TEXTURE_PNAMES = [
    getattr(E, f"GL_{name}")
    for name in (
        "TEXTURE_MIN_FILTER TEXTURE_MAG_FILTER TEXTURE_WRAP_S TEXTURE_WRAP_T TEXTURE_WRAP_R "
        "TEXTURE_BORDER_COLOR TEXTURE_PRIORITY TEXTURE_RESIDENT TEXTURE_MIN_LOD TEXTURE_MAX_LOD "
        "TEXTURE_BASE_LEVEL TEXTURE_MAX_LEVEL TEXTURE_LOD_BIAS GENERATE_MIPMAP "
        "DEPTH_TEXTURE_MODE TEXTURE_COMPARE_MODE TEXTURE_COMPARE_FUNC"
    ).split()
]
TEXTURE_LEVEL_PNAMES = [
    getattr(E, f"GL_TEXTURE_{name}")
    for name in (
        "WIDTH HEIGHT DEPTH BORDER INTERNAL_FORMAT RED_SIZE GREEN_SIZE BLUE_SIZE ALPHA_SIZE "
        "LUMINANCE_SIZE INTENSITY_SIZE DEPTH_SIZE COMPRESSED"
    ).split()
]
ENV_PNAMES = [E.GL_TEXTURE_ENV_MODE, E.GL_TEXTURE_ENV_COLOR, *sorted(COMBINE_PNAMES)]
GEN_PNAMES = [E.GL_TEXTURE_GEN_MODE, E.GL_OBJECT_PLANE, E.GL_EYE_PLANE]
TEXELS_BYTES = 16384  # an image's memory: the largest IMAGE_SIZES image under any unpack state
TEXTURE_READBACK = 98304  # glGetTexImage's: a 64 x 64 level of floats under any pack state
STIPPLE_BYTES = 4096  # room for the 32 x 32 pattern under any pixel store the generator sets
# glEnd first: Mesa crashes in a glEndList that comes inside a glBegin recorded in the list.
EPILOGUE: list[Call] = [("glEnd", ()), ("glEndList", ()), ("glEnd", ())] + snapshot_calls()

# The results that are not compared: strings name the implementation.
_UNCOMPARED = frozenset({"glGetString"})
# Results that are addresses: compared as NULL or not, and as offsets below 64 KiB (a
# buffer's; client memory's addresses differ from process to process).
_ADDRESSES = frozenset({"glMapBuffer", "glGetPointerv"})


def _address(value: Any) -> Any:
    if value is None:
        return None
    value = int(value)
    return value if value < 1 << 16 else "an address"


def _argument(value: Any, alive: list) -> Any:
    if isinstance(value, MEMORY):
        array = value.array()
        alive.append(array)  # client memory must outlive the pointers GL keeps to it
        return array
    return value


# The buffer object and occlusion query getters, with the type of their values.
BUFFER_QUERIES = {
    "glGetBufferParameteriv": np.int32,
    "glGetQueryiv": np.int32,
    "glGetQueryObjectiv": np.int32,
    "glGetQueryObjectuiv": np.uint32,
}
_QUERIES = frozenset(
    {
        "glGetBooleanv",
        "glGetIntegerv",
        "glGetFloatv",
        "glGetDoublev",
        "glGetLightfv",
        "glGetLightiv",
        "glGetMaterialfv",
        "glGetMaterialiv",
        "glGetClipPlane",
        *PIXEL_MAP_GETTERS,
        *TEXTURE_GETTERS,
        *BUFFER_QUERIES,
    }
)


def _plain(value: Any, query: bool) -> Any:
    """A result as plain data: numbers, bytes, and a query's values as a flat tuple."""
    if query and value is not None:
        return tuple(np.asarray(value).reshape(-1).tolist()) or None  # None: nothing written
    if value is None or isinstance(value, bool | int | float | bytes):
        return value
    if isinstance(value, np.ndarray):
        if value.dtype == np.uint8 and value.ndim == 1 and value.size > 64:
            return value.tobytes()
        return tuple(value.reshape(-1).tolist())
    if isinstance(value, np.generic):
        return value.item()
    if isinstance(value, list | tuple):
        return tuple(x for v in value for x in np.asarray(v).reshape(-1).tolist())
    return repr(type(value))


def run(gl: Any, calls: list[Call]) -> list[Observation]:
    """Execute the prologue, ``calls`` and the epilogue on ``gl``: one observation per call."""
    alive: list = []
    observations: list[Observation] = []
    between = False  # PyOpenGL's rule: from a glBegin call to the next glEnd call
    for name, args in PROLOGUE + calls + EPILOGUE:
        converted = [_argument(a, alive) for a in args]
        function = getattr(gl, name)
        if name in MAP_COMMANDS:  # PyOpenGL's glMap forms of C arguments
            function = getattr(function, "baseFunction", function)
        try:
            result = function(*converted)
        except Exception as exc:  # noqa: BLE001 - an exception is an observation too
            result = ("raised", type(exc).__name__)
        if any(isinstance(a, Out) for a in args):
            result = next(c for a, c in zip(args, converted, strict=True) if isinstance(a, Out))
        elif name in _RAW_COMMANDS:
            result = None  # void in C; PyOpenGL's gl*Pointer return the array given
        elif name in _ADDRESSES:
            result = _address(result)
        elif name == "glRenderMode":
            result = _render_mode_result(result)
        if name == "glBegin":
            between = True
        elif name == "glEnd":
            between = False
        error = None if between else int(gl.glGetError())
        if error or name in _UNCOMPARED:
            result = None  # a failed query's output is not defined
        elif name in MAP_GETTERS:
            result = result.tobytes()
        observations.append((error, _plain(result, name in _QUERIES)))
    return observations


def _render_mode_result(result: Any) -> Any:
    """What PyOpenGL's glRenderMode returned as plain values: the count, or each hit
    record's depths and names, or each feedback record's token and vertices' values."""
    if not isinstance(result, list):
        return result
    values: list = []
    for record in result:
        if hasattr(record, "names"):  # a GLSelectRecord
            values += [float(record.near), float(record.far), *map(int, record.names)]
            continue
        values.append(int(record[0]))
        for item in record[1:]:
            parts = (item.vertex, item.color, item.texture) if hasattr(item, "vertex") else [item]
            values += [float(v) for part in parts if part is not None for v in np.ravel(part)]
    return tuple(values)


def run_batch(gl: Any, sequences: list[list[Call]]) -> list[list[Observation]]:
    """For glemu: each sequence on a fresh context."""
    import glemu

    results = []
    for calls in sequences:
        glemu.Context(WIDTH, HEIGHT).make_current()
        results.append(run(gl, calls))
    return results


def run_glemu(sequences: list[list[Call]]) -> list[list[Observation]]:
    import glemu.GL
    from glemu.api.command import Settings

    checking = Settings.error_checking
    Settings.error_checking = False  # as OpenGL.ERROR_CHECKING = False
    try:
        return run_batch(glemu.GL, sequences)
    finally:
        Settings.error_checking = checking


def run_on_mesa(GL: Any, calls: list[Call]) -> list[Observation]:  # noqa: N803 - GL's name
    """The Mesa worker's side (``MesaRenderer.run_each``): one sequence on a fresh context.
    PyOpenGL's data of the context goes first: a new context can reuse an old one's
    address, and its selection and feedback buffers would be taken for the new one's."""
    from OpenGL import contextdata

    contextdata.cleanupContext()
    return run(RawQueries(GL), calls)


# -- Mesa through PyOpenGL ----------------------------------------------------------------

_SENTINELS = {  # what an output element holds until GL writes it (a NaN nobody writes)
    np.uint8: 0xA5,
    np.int32: -0x5A5A5A5B,
    np.uint32: 0xA5A5A5A5,
    np.uint16: 0xA5A5,
}
_FLOAT_SENTINEL_BITS = {
    np.float32: (np.uint32, 0x7FA5A5A5),
    np.float64: (np.uint64, 0x7FF4A5A5A5A5A5A5),
}


def _sentinel_buffer(dtype: Any, size: int = 32) -> np.ndarray:
    if dtype in _FLOAT_SENTINEL_BITS:
        bits, value = _FLOAT_SENTINEL_BITS[dtype]
        return np.full(size, value, bits).view(dtype)
    return np.full(size, _SENTINELS[dtype], dtype)


def _written(buffer: np.ndarray) -> np.ndarray:
    """The elements before the first one GL left as the sentinel."""
    if buffer.dtype.kind == "f":
        bits, value = _FLOAT_SENTINEL_BITS[buffer.dtype.type]
        untouched = buffer.view(bits) == value
    else:
        untouched = buffer == _SENTINELS[buffer.dtype.type]
    return buffer[: int(np.argmax(untouched)) if untouched.any() else buffer.size]


class RawQueries:
    """``OpenGL.GL`` whose queries, pointers and client-memory commands call the C entry
    points: PyOpenGL's wrappers refuse pnames it has no size for and check arguments, where
    the tester wants what Mesa itself does. A query's result is the values written into a
    sentinel-filled buffer, so their number is compared too."""

    def __init__(self, GL: Any) -> None:  # noqa: N803
        from OpenGL.raw.GL.VERSION import GL_1_0, GL_1_1, GL_1_2, GL_1_4, GL_1_5

        self._gl = GL
        self._raw = {**vars(GL_1_0), **vars(GL_1_1), **vars(GL_1_2), **vars(GL_1_4)}
        self._raw.update(vars(GL_1_5))
        for name, dtype in (
            ("glGetBooleanv", np.uint8),
            ("glGetIntegerv", np.int32),
            ("glGetFloatv", np.float32),
            ("glGetDoublev", np.float64),
            ("glGetLightfv", np.float32),
            ("glGetLightiv", np.int32),
            ("glGetMaterialfv", np.float32),
            ("glGetMaterialiv", np.int32),
            ("glGetClipPlane", np.float64),
            ("glGetPixelMapfv", np.float32),
            ("glGetPixelMapuiv", np.uint32),
            ("glGetPixelMapusv", np.uint16),
            *((name, _TEXTURE_GETTER_TYPES[name[-2]]) for name in TEXTURE_GETTERS),
            *BUFFER_QUERIES.items(),
        ):
            setattr(self, name, self._querier(name, dtype))

    def _querier(self, name: str, dtype: Any) -> Any:
        raw = self._raw[name]
        size = S.MAX_PIXEL_MAP_TABLE + 1 if name in PIXEL_MAP_GETTERS else 32

        def query(*args: Any) -> np.ndarray:
            buffer = _sentinel_buffer(dtype, size)
            raw(*args, buffer.ctypes.data_as(ctypes.c_void_p))
            return _written(buffer)

        return query

    def __getattr__(self, name: str) -> Any:
        raw = self._raw.get(name)
        if raw is not None and name in _RAW_COMMANDS:
            return lambda *args: raw(*[_pointer(a) for a in args])
        return getattr(self._gl, name)


_TEXTURE_GETTER_TYPES = {"f": np.float32, "i": np.int32, "d": np.float64}

# The evaluator commands of client memory: glMap's C forms (PyOpenGL's ``baseFunction``) and
# glGetMap, whose buffers are compared as bytes (the values exactly).
MAP_GETTERS = ("glGetMapdv", "glGetMapfv", "glGetMapiv")
MAP_COMMANDS = ("glMap1f", "glMap1d", "glMap2f", "glMap2d", *MAP_GETTERS)

# Commands taking client memory: called raw with the numpy array's address.
_RAW_COMMANDS = frozenset(
    {
        "glVertexPointer",
        "glNormalPointer",
        "glColorPointer",
        "glTexCoordPointer",
        "glEdgeFlagPointer",
        "glIndexPointer",
        "glInterleavedArrays",
        "glDrawElements",
        "glCallLists",
        "glPolygonStipple",
        "glGetPolygonStipple",
        "glReadPixels",
        "glGetTexImage",
        "glFogCoordPointer",
        "glSecondaryColorPointer",
        "glDrawRangeElements",
        "glMultiDrawArrays",
        "glMultiDrawElements",
        "glBufferData",
        "glBufferSubData",
        "glGetBufferSubData",
        *MAP_COMMANDS,
    }
)


def _pointer(value: Any) -> Any:
    return value.ctypes.data_as(ctypes.c_void_p) if isinstance(value, np.ndarray) else value


# -- comparing --------------------------------------------------------------------------

_FLOAT32_ROUNDING = 4 * 2.0**-24  # a few float32 roundings, relative to the value's scale


def same_result(ours: Any, theirs: Any) -> bool:
    """Equal; floats within float32 rounding of the largest magnitude in the same result
    (matrices and transformed positions are float32 products on both sides)."""
    if isinstance(ours, tuple) and isinstance(theirs, tuple):
        if len(ours) != len(theirs):
            return False
        if not any(isinstance(v, float) for v in ours + theirs):
            return ours == theirs
        finite = [abs(v) for v in ours + theirs if isinstance(v, float) and math.isfinite(v)]
        scale = max(finite, default=0.0)
        return all(_same_number(a, b, scale) for a, b in zip(ours, theirs, strict=True))
    if isinstance(ours, float) and isinstance(theirs, float):
        return _same_number(ours, theirs, abs(theirs) if math.isfinite(theirs) else 0.0)
    return type(ours) is type(theirs) and ours == theirs


def _same_number(a: Any, b: Any, scale: float) -> bool:
    if type(a) is not type(b):
        return False
    if isinstance(a, int):
        return a == b
    if math.isnan(a) or math.isnan(b):
        return math.isnan(a) and math.isnan(b)
    if math.isinf(a) or math.isinf(b):
        return a == b
    return abs(a - b) <= _FLOAT32_ROUNDING * scale


def first_mismatch(ours: list[Observation], theirs: list[Observation]) -> int | None:
    """The index (into prologue + calls + epilogue) of the first call observed differently."""
    for index, ((error_a, result_a), (error_b, result_b)) in enumerate(
        zip(ours, theirs, strict=True)
    ):
        if error_a != error_b or not same_result(result_a, result_b):
            return index
    return None
