"""GL state, grouped as the GL 2.1 specification's state tables group it (section 6.2).

Each group is plain data so that ``glPushAttrib`` can copy a whole group and ``glGet*``
can read it back. The initial values are the specification's.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from . import enums as E

# Implementation limits, the values Mesa 22 reports.
MAX_MODELVIEW_STACK_DEPTH = 32
MAX_PROJECTION_STACK_DEPTH = 32
MAX_TEXTURE_STACK_DEPTH = 10
MAX_LIST_NESTING = 64
MAX_VIEWPORT_DIMS = 16384
VIEWPORT_BOUNDS = (-32768, 32767)  # where glViewport clamps x and y
SUBPIXEL_BITS = 8


def identity() -> np.ndarray:
    return np.eye(4, dtype=np.float64)


@dataclass
class CurrentState:
    """GL_CURRENT_BIT: the values the next vertex takes, as tuples of floats named as
    :data:`glemu.batch.ATTRIBUTES` names them (the edge flag is (1.0,) or (0.0,))."""

    color: tuple = (1.0, 1.0, 1.0, 1.0)
    normal: tuple = (0.0, 0.0, 1.0)
    texcoord: tuple = (0.0, 0.0, 0.0, 1.0)
    edge_flag: tuple = (1.0,)


@dataclass
class TransformState:
    """GL_TRANSFORM_BIT (the matrix stacks themselves are not pushed by glPushAttrib)."""

    matrix_mode: int = E.GL_MODELVIEW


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
    """GL_POLYGON_BIT (the parts that exist so far)."""

    cull_face_mode: int = E.GL_BACK
    front_face: int = E.GL_CCW


@dataclass
class LightingState:
    """GL_LIGHTING_BIT (the parts that exist so far)."""

    shade_model: int = E.GL_SMOOTH


@dataclass
class DepthBufferState:
    """GL_DEPTH_BUFFER_BIT."""

    func: int = E.GL_LESS
    mask: bool = True
    clear_value: float = 1.0


@dataclass
class ColorBufferState:
    """GL_COLOR_BUFFER_BIT (the parts that exist so far)."""

    clear_color: tuple = (0.0, 0.0, 0.0, 0.0)
    color_mask: tuple = (True, True, True, True)


@dataclass
class StencilState:
    """GL_STENCIL_BUFFER_BIT (the clear value; stencil testing is not built yet)."""

    clear_value: int = 0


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
        }
    )


@dataclass
class ListState:
    """GL_LIST_BIT."""

    base: int = 0


@dataclass
class ClientArray:
    """One vertex array: ``gl*Pointer`` state plus its enable (client state, not pushed by
    glPushAttrib). ``data`` keeps the caller's data as a flat numpy array of its type."""

    size: int
    type: int = E.GL_FLOAT
    stride: int = 0
    data: np.ndarray | None = None
    enabled: bool = False


def _client_arrays() -> dict[int, ClientArray]:
    return {
        E.GL_VERTEX_ARRAY: ClientArray(size=4),
        E.GL_NORMAL_ARRAY: ClientArray(size=3),
        E.GL_COLOR_ARRAY: ClientArray(size=4),
        E.GL_TEXTURE_COORD_ARRAY: ClientArray(size=4),
        E.GL_EDGE_FLAG_ARRAY: ClientArray(size=1, type=E.GL_UNSIGNED_BYTE),  # GLboolean
        E.GL_INDEX_ARRAY: ClientArray(size=1),
    }


@dataclass
class PixelStoreState:
    """GL_CLIENT_PIXEL_STORE_BIT (alignments only; the other pixel-store values are kept so
    they can be read back)."""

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
        }
    )


# Capabilities glEnable/glDisable accept, with their initial values. Only GL_DITHER and
# GL_MULTISAMPLE start enabled. Capabilities whose effect is not built yet are still
# recorded, so programs can set and query them.
INITIAL_CAPABILITIES: dict[int, bool] = {
    E.GL_ALPHA_TEST: False,
    E.GL_AUTO_NORMAL: False,
    E.GL_BLEND: False,
    E.GL_COLOR_LOGIC_OP: False,
    E.GL_COLOR_MATERIAL: False,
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
    E.GL_TEXTURE_1D: False,
    E.GL_TEXTURE_2D: False,
    E.GL_TEXTURE_3D: False,
    E.GL_TEXTURE_GEN_Q: False,
    E.GL_TEXTURE_GEN_R: False,
    E.GL_TEXTURE_GEN_S: False,
    E.GL_TEXTURE_GEN_T: False,
    **{E.GL_LIGHT0 + i: False for i in range(8)},
    **{E.GL_CLIP_PLANE0 + i: False for i in range(6)},
    **{E.GL_MAP1_COLOR_4 + i: False for i in range(9)},
    **{E.GL_MAP2_COLOR_4 + i: False for i in range(9)},
}
