"""Fragment kernels: one compiled variant per ``FragmentKey``, run over bands of rows.

``band_kernel(key)`` builds the kernel as a closure over the key's choices: Numba takes a
closure's variables as constants and prunes the branches they decide before it types the
function, so a variant contains only its key's stages, and each program compiles only the
variants its state draws with. Numba's cache keeps each variant on disk under the
closure's values (one index for all variants), so a
variant is compiled once per machine; in memory at most KERNEL_VARIANTS are kept.

A kernel draws the primitives set up by ``raster`` (edges, bounds, planes, live) in the rows
[row_start, row_stop) of the buffers; ``Fragments.run`` cuts the buffer into bands and runs
them on the kernel threads (``threads.run_parts``). Every band visits the primitives in
order, so each pixel sees them in submission order and the image does not depend on the
number of bands.
"""

from __future__ import annotations

import functools
import threading
from collections import OrderedDict
from collections.abc import Callable

import numba as nb
import numpy as np

from ..jit.kernel_cache import name_variant
from ..jit.threads import run_parts, thread_count
from ..vertex import lighting as L
from .key import SHADE_FLAT, SHADE_PHONG, FragmentKey
from .stages import (
    PHONG_BATCH,
    PLANE_ATTRIBUTES,
    ROW_PAD,
    alive,
    all_alive,
    color_mask_bits,
    depth_test,
    inverse_w,
    light_fragments,
    load_fragment,
    perspective_span,
    stipple_test,
    store_row,
)

# Variants kept compiled in memory, the least recently used dropped first (each also
# stays in Numba's disk cache).
KERNEL_VARIANTS = 32
_variants: OrderedDict[FragmentKey, Callable[..., None]] = OrderedDict()
_variants_lock = threading.Lock()


@nb.njit(cache=True, inline="always")
def row_span(edges: np.ndarray, bounds: np.ndarray, t: int, y: int) -> tuple[int, int]:
    """Scan conversion of row ``y`` of primitive ``t``: its first column and how many
    columns are inside all its edges (A x + B y + C > 0) and its bounds."""
    x_first = bounds[t, 0]
    x_last = bounds[t, 2]
    for e in range(edges.shape[1]):  # 3 for triangles; lines and points vary
        a = edges[t, e, 0]
        rhs = -(edges[t, e, 1] * y + edges[t, e, 2])  # inside where a x > rhs
        if a > 0:
            x_first = max(x_first, rhs // a + 1)
        elif a < 0:
            x_last = min(x_last, -(rhs // -a) - 1)
        elif rhs >= 0:
            x_last = x_first - 1
    return x_first, x_last - x_first + 1


def band_kernel(key: FragmentKey) -> Callable[..., None]:
    """The fragment kernel for ``key`` (compiled on its first call)."""
    with _variants_lock:
        kernel = _variants.get(key)
        if kernel is None:
            kernel = _variants[key] = _make_band_kernel(key)
        _variants.move_to_end(key)
        while len(_variants) > KERNEL_VARIANTS:
            _variants.popitem(last=False)
        return kernel


def kept_variants() -> list[FragmentKey]:
    """The keys of the variants in memory, the least recently used first."""
    with _variants_lock:
        return list(_variants)


def _make_band_kernel(key: FragmentKey) -> Callable[..., None]:
    flat = key.shading == SHADE_FLAT
    phong = key.shading == SHADE_PHONG
    color_planes = 8 if key.color_sum else 4  # the secondary color's planes are added
    stippled_any = key.polygon_stipple
    depth_on = key.depth_test

    def draw_rows(
        edges, bounds, planes, live, faces, stippled, material_rows,
        stipple, depth_func, depth_write, kept, lights, model, materials,
        color, depth, row_start, row_stop,
    ):  # fmt: skip
        width = color.shape[1]
        depth_flat = depth.reshape(-1)
        color32 = color.view(np.uint32).reshape(-1)
        depths = np.empty(width + ROW_PAD, np.uint32)
        passed = np.empty(width + ROW_PAD, np.bool_)
        rw = np.empty(width + ROW_PAD, np.float32)
        values = np.empty((4, width + ROW_PAD), np.float32)
        kept32 = np.uint32(kept)
        if phong:
            points = np.empty((L.SCRATCH_ROWS, PHONG_BATCH))
            lit = np.empty((8, PHONG_BATCH))
            at = np.empty(PHONG_BATCH, np.uint64)  # each gathered fragment's pixel
            rows = np.empty(PHONG_BATCH, np.int64)  # and its primitive's material row, face
            sides = np.empty(PHONG_BATCH, np.int64)
            gathered = np.int64(0)  # not Literal[int](0): light_fragments is typed for int64
        for t in range(edges.shape[0]):
            if not live[t]:
                continue
            for y in range(max(bounds[t, 1], row_start), min(bounds[t, 3] + 1, row_stop)):
                x_first, span = row_span(edges, bounds, t, y)
                if span <= 0:
                    continue
                base = np.uint64(y * width + x_first)  # unsigned: no index wraps around
                all_alive(passed, span)
                if stippled_any:
                    if stippled[t]:
                        stipple_test(passed, span, x_first, stipple[(depth.shape[0] - 1 - y) & 31])
                if depth_on:
                    count = depth_test(
                        planes, t, y, x_first, span, depth_func, depth_write,
                        depth_flat, base, depths, passed,
                    )  # fmt: skip
                else:
                    count = alive(passed, span)
                if count == 0:
                    continue
                fy = np.float32(y)
                if phong:
                    inverse_w(planes, t, x_first, span, fy, rw)
                    for i in range(span):
                        if not passed[i]:
                            continue
                        if gathered == PHONG_BATCH:
                            light_fragments(
                                points, lit, at, rows, sides, gathered,
                                lights, model, materials, color32, kept32,
                            )  # fmt: skip
                            gathered = np.int64(0)
                        load_fragment(
                            points, gathered, planes, t, np.float32(x_first + i), fy, rw[i]
                        )
                        at[gathered] = base + np.uint64(i)
                        rows[gathered], sides[gathered] = material_rows[t], faces[t]
                        gathered += 1
                    continue
                if flat:
                    for c in range(4):
                        value = planes[t, PLANE_ATTRIBUTES + c, 0]
                        if color_planes == 8:
                            value += planes[t, PLANE_ATTRIBUTES + 4 + c, 0]
                        values[c, :span] = value
                else:
                    inverse_w(planes, t, x_first, span, fy, rw)
                    for p in range(color_planes):
                        perspective_span(
                            planes, t, PLANE_ATTRIBUTES + p, x_first, span, fy, rw, values,
                            p & 3, p >= 4,
                        )  # fmt: skip
                store_row(color32, base, span, passed, values, kept32)
        if phong:
            light_fragments(
                points, lit, at, rows, sides, gathered,
                lights, model, materials, color32, kept32,
            )  # fmt: skip

    return nb.njit(cache=True, nogil=True, error_model="numpy")(name_variant(draw_rows, key))


_NO_STIPPLE = np.ones((32, 32), np.bool_)


@functools.lru_cache(maxsize=16)
def _stipple_words(pattern: bytes) -> np.ndarray:
    """Each row of a (32, 32) bool stipple pattern as one word, bit x for column x, which
    the kernels test (kept: a draw would compute them again from the same pattern)."""
    rows = np.frombuffer(pattern, np.bool_).reshape(32, 32).astype(np.uint64)
    return (rows @ (1 << np.arange(32, dtype=np.uint64))).astype(np.uint32)


# What a variant without per-pixel lighting is given for its lighting arguments (one
# signature for all, so that the arguments' types never make another compile).
_NO_LIGHTS = np.zeros((0, L.LIGHT_WIDTH))
_NO_MODEL = np.zeros(L.MODEL_WIDTH)
_NO_MATERIALS = np.zeros((1, 2, L.MATERIAL_WIDTH))
_NO_ROWS = np.zeros(0, np.int64)


class Fragments:
    """One draw's per-fragment state (the uniforms of its kernels) and buffers, shared by
    the triangles, lines and points it draws."""

    def __init__(
        self,
        *,
        depth_test: bool,
        depth_func: int,
        depth_write: bool,
        color_mask: tuple,
        color: np.ndarray,
        depth: np.ndarray,
        threads: int | None = None,
        stipple: np.ndarray | None = None,
    ) -> None:
        pattern = _NO_STIPPLE if stipple is None else stipple
        # A copy of the kept words (which must stay as they are), writable: a read-only
        # array would be another compile of the kernels.
        self.stipple = _stipple_words(np.asarray(pattern, np.bool_).tobytes()).copy()
        self.depth_test = depth_test
        self.depth_func = depth_func
        self.depth_write = depth_write
        self.kept = color_mask_bits(color_mask)
        self.color = color
        self.depth = depth
        self.bands = max(1, threads or thread_count())

    def run(self, prims, *, shading: int, colors: int = 1, phong: tuple | None = None) -> None:
        """Draw set-up primitives (``raster.SetUp``); ``phong`` is (lights, model,
        materials, material_rows) for SHADE_PHONG."""
        key = FragmentKey(
            shading=shading,
            color_sum=colors == 2,
            polygon_stipple=bool(prims.stippled.any()),
            depth_test=self.depth_test,
        )
        if shading == SHADE_PHONG:
            assert phong is not None, "per-pixel lighting needs its lights and materials"
            lights, model, materials, rows = phong
        else:
            lights, model, materials, rows = _NO_LIGHTS, _NO_MODEL, _NO_MATERIALS, _NO_ROWS
        run_parts(
            band_kernel(key),
            self.color.shape[0],
            prims.edges,
            prims.bounds,
            prims.planes,
            prims.live,
            prims.faces,
            prims.stippled,
            rows,
            self.stipple,
            self.depth_func,
            self.depth_write,
            self.kept,
            lights,
            model,
            materials,
            self.color,
            self.depth,
            parts=self.bands,
            serial_below=0,
        )
