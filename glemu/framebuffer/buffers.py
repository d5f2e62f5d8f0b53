"""Stage 7's storage: the color (front, and back), depth, stencil and accumulation buffers,
and their conversions.

Rows are stored top row first (the order llvmpipe renders a window-system buffer in, and
the order images are written); GL's window y counts from the bottom, so ``glReadPixels``
flips.
"""

from __future__ import annotations

import numpy as np

DEPTH_MAX = (1 << 24) - 1  # 24-bit depth buffer


def read_rectangle(buffer: np.ndarray, x: int, y: int, width: int, height: int) -> np.ndarray:
    """A window rectangle of ``buffer`` (rows stored top-down, GL's x, y from the bottom
    left), the bottom row first; the part outside the window zeros."""
    out = np.zeros((height, width, *buffer.shape[2:]), buffer.dtype)
    rows, columns = buffer.shape[:2]
    x0, x1 = max(x, 0), min(x + width, columns)
    y0, y1 = max(y, 0), min(y + height, rows)
    if x0 < x1 and y0 < y1:
        out[y0 - y : y1 - y, x0 - x : x1 - x] = buffer[rows - y1 : rows - y0, x0:x1][::-1]
    return out


def float_to_unorm8(values: tuple) -> np.ndarray:
    """Color channels in [0, 1] to 8-bit: clamped (NaN to 0), then rounded to nearest even
    (Python's round, as np.rint; numpy's own calls cost ten times more for four values)."""
    return np.array(
        [round(min(max(v, 0.0), 1.0) * 255.0) if v == v else 0 for v in values], np.uint8
    )


def depth_to_unorm24(z: float) -> int:
    """A depth value in [0, 1] to the 24-bit buffer's integer."""
    z = min(max(float(z), 0.0), 1.0)
    return int(round(z * DEPTH_MAX))


class Framebuffer:
    """RGBA8 color, 24-bit depth (in uint32) and 8-bit stencil, ``height`` x ``width``;
    ``color`` is the front buffer, ``back`` the back buffer of a double-buffered one, else
    ``color`` itself (a single-buffered window's GL_BACK is its one buffer, as in Mesa);
    ``accum`` the accumulation buffer, signed 16-bit RGBA as Mesa's, or None."""

    def __init__(
        self, width: int, height: int, *, double_buffer: bool = False, accum: bool = False
    ) -> None:
        self.width = width
        self.height = height
        self.color = np.zeros((height, width, 4), dtype=np.uint8)
        self.back = np.zeros_like(self.color) if double_buffer else self.color
        self.depth = np.zeros((height, width), dtype=np.uint32)
        self.stencil = np.zeros((height, width), dtype=np.uint8)
        self.accum = np.zeros((height, width, 4), dtype=np.int16) if accum else None
        # The fragments that passed the depth and stencil tests in each row, ever (occlusion
        # queries read how much they grow): the fragment kernels add to their rows' counts.
        self.samples = np.zeros(height, dtype=np.int64)

    def region(self, box: tuple[int, int, int, int] | None) -> tuple[slice, slice]:
        """The rows and columns of the window rectangle ``box`` (x, y, width, height in
        GL's bottom-up window coordinates) within the buffers; None is the whole window."""
        if box is None:
            return slice(None), slice(None)
        x, y, width, height = box
        x0, x1 = min(max(x, 0), self.width), min(max(x + width, 0), self.width)
        y0, y1 = min(max(y, 0), self.height), min(max(y + height, 0), self.height)
        return slice(self.height - y1, self.height - y0), slice(x0, x1)

    def clear_color(
        self, color: np.ndarray, rgba: np.ndarray, mask: tuple, box: tuple | None = None
    ) -> None:
        """Fill the color buffer ``color`` (within ``box``, see ``region``) with ``rgba``
        (uint8) in the channels ``mask`` enables."""
        # Each pixel's four bytes as one word: a fill of words is ten times faster than
        # assigning channels (numpy copies those a byte at a time).
        pixels = color.view(np.uint32)[self.region(box)]
        word = np.ascontiguousarray(rgba, np.uint8).view(np.uint32)[0]
        kept = np.array([0xFF if enabled else 0 for enabled in mask], np.uint8).view(np.uint32)[0]
        if kept == 0xFFFFFFFF:
            pixels[...] = word
        elif kept:
            pixels &= ~kept
            pixels |= word & kept

    def clear_depth(self, value: int, box: tuple | None = None) -> None:
        self.depth[self.region(box)] = value

    def clear_stencil(self, value: int, write_mask: int, box: tuple | None = None) -> None:
        """Fill the stencil buffer (within ``box``) with ``value``'s low 8 bits in the
        bits ``write_mask`` lets a write change."""
        kept = write_mask & 0xFF
        region = self.stencil[self.region(box)]
        region &= np.uint8(~kept & 0xFF)
        region |= np.uint8(value & kept)
