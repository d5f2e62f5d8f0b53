"""``glemu compile``: every kernel glemu draws with compiled into Numba's cache, by drawing
small scenes that need each of them for every signature glemu calls it with."""

from __future__ import annotations

import argparse
import os
import sys
import time
from pathlib import Path
from typing import Any

import numpy as np
from numba.core.dispatcher import Dispatcher

from .. import GL, GLU
from ..core.context import Context
from ..jit.kernel_cache import PACKAGE, WARNING, uses_temporary_folder
from .demo import draw_demo


def warm_up() -> None:
    """Draw, in small contexts, what makes every kernel compile for every signature
    glemu calls it with: triangles, lines and points in every state that picks another
    kernel or other argument types (lighting per vertex and per pixel, polygon modes,
    stipples, clipping, user planes, the scissor test, arrays and lists), a triangle in
    each combination of the shading, color sum, stipple and depth test choices of the
    fragment stage (its variants, fragment.key), and in the variants of blending (with the
    common factors), the alpha test, the stencil test and fog most programs draw with. Other
    variants compile when first drawn."""

    def scene(draw: Any, size: tuple[int, int] = (64, 48)) -> None:
        context = Context(*size)
        context.make_current()
        draw(GL)
        GL.glFinish()
        context.read_rgba()

    scene(lambda gl: draw_demo(gl, 64, 48))
    for shading in (GL.GL_FLAT, GL.GL_SMOOTH, GL.GL_PHONG_WIN):
        scene(lambda gl, shading=shading: _lit_spheres(gl, GLU, shading))
    scene(_lines_and_points)
    scene(_polygon_modes)
    scene(_clipped_arrays_and_lists)
    scene(_every_fragment_variant)
    scene(_common_blended_variants)
    scene(_text_and_images)
    scene(_compressed_image)


def _lit_spheres(gl: Any, glu: Any, shading: int) -> None:
    gl.glEnable(gl.GL_DEPTH_TEST)
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    gl.glFrustum(-1, 1, -0.75, 0.75, 1, 10)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glLoadIdentity()
    gl.glTranslatef(0, 0, -4)
    gl.glScalef(1.0, 0.9, 1.0)
    gl.glEnable(gl.GL_LIGHTING)
    gl.glShadeModel(shading)
    lights = [  # directional; point with attenuation; spot
        ((1, 1, 1, 0), {}),
        ((-1, 0, 2, 1), {gl.GL_LINEAR_ATTENUATION: 0.3}),
        ((0, 2, 1, 1), {gl.GL_SPOT_CUTOFF: 30.0, gl.GL_SPOT_EXPONENT: 4.0}),
    ]
    for number, (position, parameters) in enumerate(lights):
        light = gl.GL_LIGHT0 + number
        gl.glEnable(light)
        gl.glLightfv(light, gl.GL_POSITION, position)
        gl.glLightfv(light, gl.GL_SPECULAR, (1, 1, 1, 1))
        for name, value in parameters.items():
            gl.glLightf(light, name, value)
    gl.glLightfv(gl.GL_LIGHT2, gl.GL_SPOT_DIRECTION, (0, -1, -0.5))
    gl.glMaterialfv(gl.GL_FRONT_AND_BACK, gl.GL_SPECULAR, (1, 1, 1, 1))
    gl.glMaterialf(gl.GL_FRONT_AND_BACK, gl.GL_SHININESS, 30)
    quadric = glu.gluNewQuadric()
    for two_sided, local_viewer, separate in ((0, 0, 0), (1, 1, 1)):
        gl.glLightModeli(gl.GL_LIGHT_MODEL_TWO_SIDE, two_sided)
        gl.glLightModeli(gl.GL_LIGHT_MODEL_LOCAL_VIEWER, local_viewer)
        control = gl.GL_SEPARATE_SPECULAR_COLOR if separate else gl.GL_SINGLE_COLOR
        gl.glLightModeli(gl.GL_LIGHT_MODEL_COLOR_CONTROL, control)
        (gl.glEnable if separate else gl.glDisable)(gl.GL_NORMALIZE)
        glu.gluSphere(quadric, 1.0, 12, 8)
        gl.glEnable(gl.GL_COLOR_MATERIAL)
        gl.glBegin(gl.GL_TRIANGLES)  # a color and a material per vertex
        for x, y in ((-1, -1), (1, -1), (0, 1)):
            gl.glColor3f(x * 0.5 + 0.5, y * 0.5 + 0.5, 0.5)
            gl.glMaterialf(gl.GL_FRONT, gl.GL_SHININESS, 10 + 20 * (x + 1))
            gl.glNormal3f(x, y, 1)
            gl.glVertex3f(x, y, 0.5)
        gl.glEnd()
        gl.glDisable(gl.GL_COLOR_MATERIAL)
    glu.gluDeleteQuadric(quadric)


def _every_fragment_variant(gl: Any) -> None:
    """A triangle under every combination of the state the fragment key is made of."""
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_SPECULAR, (1, 1, 1, 1))
    gl.glMaterialfv(gl.GL_FRONT, gl.GL_SPECULAR, (1, 1, 1, 1))
    for shade in (gl.GL_FLAT, gl.GL_SMOOTH, gl.GL_PHONG_WIN):
        for color_sum in (False, True):
            for stipple in (False, True):
                for depth in (False, True):
                    gl.glShadeModel(shade)
                    lit = color_sum or shade == gl.GL_PHONG_WIN
                    for capability, on in (
                        (gl.GL_LIGHTING, lit),
                        (gl.GL_LIGHT0, lit),
                        (gl.GL_POLYGON_STIPPLE, stipple),
                        (gl.GL_DEPTH_TEST, depth),
                    ):
                        (gl.glEnable if on else gl.glDisable)(capability)
                    control = gl.GL_SEPARATE_SPECULAR_COLOR if color_sum else gl.GL_SINGLE_COLOR
                    gl.glLightModeli(gl.GL_LIGHT_MODEL_COLOR_CONTROL, control)
                    gl.glBegin(gl.GL_TRIANGLES)
                    for x, y in ((-1, -1), (1, -1), (0, 1)):
                        gl.glColor3f(x * 0.5 + 0.5, y * 0.5 + 0.5, 0.5)
                        gl.glNormal3f(x, y, 1)
                        gl.glVertex2f(x, y)
                    gl.glEnd()
                    gl.glFinish()


def _text_and_images(gl: Any) -> None:
    """A bitmap (GLUT's text) and an image by glDrawPixels, with the depth test off and on:
    the pixel rectangles' variants (fragment.key.SHADE_IMAGE)."""
    gl.glPixelStorei(gl.GL_UNPACK_ALIGNMENT, 1)
    for depth in (False, True):
        (gl.glEnable if depth else gl.glDisable)(gl.GL_DEPTH_TEST)
        gl.glWindowPos2i(2, 2)
        gl.glBitmap(8, 2, 0.0, 0.0, 9.0, 0.0, bytes((0x3C, 0xFF)))
        gl.glDrawPixels(2, 2, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, bytes(range(16)))


def _compressed_image(gl: Any) -> None:
    """An image Mesa compresses on upload and an ETC2 one: the encoders and the ETC2 decoder
    (``pixels.compressed``), one signature for every format."""
    image = bytes(range(64))
    gl.glTexImage2D(gl.GL_TEXTURE_2D, 0, gl.GL_COMPRESSED_RGBA, 4, 4, 0, gl.GL_RGBA,
                    gl.GL_UNSIGNED_BYTE, image)  # fmt: skip
    gl.glCompressedTexImage2D(gl.GL_TEXTURE_2D, 0, 0x9278, 4, 4, 0, image[:16])  # ETC2 RGBA8


def _common_blended_variants(gl: Any) -> None:
    """Translucent smooth triangles with the depth test on and off, flat ones without it
    (overlays), and alpha-tested, stencil-tested (reflections) and fogged smooth ones with
    it. The blend factors are the key's: the smooth ones are blended by the common pairs,
    GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA (translucency), GL_ONE, GL_ONE and GL_SRC_ALPHA,
    GL_ONE (additive glows and particles), the flat ones by the first."""
    over = (gl.GL_SRC_ALPHA, gl.GL_ONE_MINUS_SRC_ALPHA)
    pairs = (over, (gl.GL_ONE, gl.GL_ONE), (gl.GL_SRC_ALPHA, gl.GL_ONE))
    gl.glAlphaFunc(gl.GL_GREATER, 0.5)
    gl.glStencilFunc(gl.GL_EQUAL, 1, 0xFF)
    for shade, depth, blend, alpha, stencil, fog in (
        *((gl.GL_SMOOTH, True, pair, False, False, None) for pair in pairs),
        *((gl.GL_SMOOTH, False, pair, False, False, None) for pair in pairs),
        (gl.GL_FLAT, False, over, False, False, None),
        (gl.GL_SMOOTH, True, None, True, False, None),
        (gl.GL_SMOOTH, True, None, False, True, None),
        (gl.GL_SMOOTH, True, None, False, False, gl.GL_LINEAR),
        (gl.GL_SMOOTH, True, None, False, False, gl.GL_EXP),
    ):
        gl.glShadeModel(shade)
        for capability, on in (
            (gl.GL_DEPTH_TEST, depth),
            (gl.GL_BLEND, blend is not None),
            (gl.GL_ALPHA_TEST, alpha),
            (gl.GL_STENCIL_TEST, stencil),
            (gl.GL_FOG, fog is not None),
        ):
            (gl.glEnable if on else gl.glDisable)(capability)
        if blend is not None:
            gl.glBlendFunc(*blend)
        if fog is not None:
            gl.glFogi(gl.GL_FOG_MODE, fog)
        gl.glBegin(gl.GL_TRIANGLES)
        for x, y in ((-1, -1), (1, -1), (0, 1)):
            gl.glColor4f(x * 0.5 + 0.5, y * 0.5 + 0.5, 0.5, 0.75)
            gl.glVertex2f(x, y)
        gl.glEnd()
        gl.glFinish()


def _lines_and_points(gl: Any) -> None:
    gl.glEnable(gl.GL_DEPTH_TEST)
    for width, stipple in ((1.0, False), (3.0, True)):
        gl.glLineWidth(width)
        gl.glPointSize(width)
        (gl.glEnable if stipple else gl.glDisable)(gl.GL_LINE_STIPPLE)
        gl.glLineStipple(2, 0x0F0F)
        for mode in (gl.GL_LINES, gl.GL_LINE_STRIP, gl.GL_LINE_LOOP, gl.GL_POINTS):
            for shade in (gl.GL_FLAT, gl.GL_SMOOTH):
                gl.glShadeModel(shade)
                gl.glBegin(mode)
                for x, y in ((-0.9, -0.8), (0.7, -0.2), (-0.3, 0.9), (2.0, 0.1)):
                    gl.glColor3f(abs(x), abs(y), 0.5)
                    gl.glVertex3f(x, y, x * 0.5)
                gl.glEnd()


def _polygon_modes(gl: Any) -> None:
    gl.glEnable(gl.GL_DEPTH_TEST)
    quad = ((-0.8, -0.8), (0.8, -0.7), (0.7, 0.8), (-0.7, 0.6))
    for front, back in ((gl.GL_LINE, gl.GL_POINT), (gl.GL_FILL, gl.GL_LINE)):
        gl.glPolygonMode(gl.GL_FRONT, front)
        gl.glPolygonMode(gl.GL_BACK, back)
        for offset in (gl.GL_POLYGON_OFFSET_FILL, gl.GL_POLYGON_OFFSET_LINE):
            gl.glEnable(offset)
            gl.glPolygonOffset(1.0, 1.0)
            for order in (quad, quad[::-1]):
                gl.glBegin(gl.GL_POLYGON)
                for x, y in order:
                    gl.glEdgeFlag(x > 0)
                    gl.glColor3f(abs(x), abs(y), 0.5)
                    gl.glVertex2f(x, y)
                gl.glEnd()
            gl.glDisable(offset)
    gl.glPolygonMode(gl.GL_FRONT_AND_BACK, gl.GL_FILL)
    gl.glEnable(gl.GL_POLYGON_STIPPLE)
    gl.glPolygonStipple(bytes(range(128)))
    gl.glRectf(-0.5, -0.5, 0.5, 0.5)
    gl.glDisable(gl.GL_POLYGON_STIPPLE)
    gl.glEnable(gl.GL_POLYGON_OFFSET_FILL)
    gl.glRectf(-0.4, -0.4, 0.4, 0.4)  # the offset in llvmpipe's own path


def _clipped_arrays_and_lists(gl: Any) -> None:
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    gl.glFrustum(-1, 1, -1, 1, 1, 5)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glEnable(gl.GL_CLIP_PLANE0)
    gl.glClipPlane(gl.GL_CLIP_PLANE0, (1.0, 0.2, 0.0, 0.3))
    gl.glEnable(gl.GL_SCISSOR_TEST)
    gl.glScissor(4, 4, 50, 36)
    vertices = np.array(
        [(-2, -1, -0.5), (1, -1, -3), (0, 2, -6), (1, 1, -2), (-1, 1, -2), (0, -1, -1)], "f"
    )
    colors = np.linspace(0, 1, vertices.size, dtype="f").reshape(vertices.shape)
    gl.glEnableClientState(gl.GL_VERTEX_ARRAY)
    gl.glEnableClientState(gl.GL_COLOR_ARRAY)
    gl.glVertexPointer(3, gl.GL_FLOAT, 0, vertices)
    gl.glColorPointer(3, gl.GL_FLOAT, 0, colors)
    lines = gl.glGenLists(1)
    gl.glNewList(lines, gl.GL_COMPILE)
    for mode in (gl.GL_TRIANGLES, gl.GL_LINES, gl.GL_POINTS):
        gl.glDrawArrays(mode, 0, 6)
        gl.glDrawElements(mode, 6, gl.GL_UNSIGNED_INT, np.arange(6, dtype=np.uint32))
    gl.glEndList()
    gl.glCallList(lines)
    for mode in (gl.GL_TRIANGLE_STRIP, gl.GL_LINE_LOOP):
        gl.glDrawArrays(mode, 0, 6)
        gl.glDrawElements(mode, 6, gl.GL_UNSIGNED_BYTE, np.arange(6, dtype=np.uint8))


def add_arguments(parser: argparse.ArgumentParser) -> None:
    del parser  # no options


def _cache_folders() -> list[Path]:
    """The folders the kernels of glemu's modules imported so far are cached in."""
    folders = {
        Path(value.stats.cache_path)
        for name, module in list(sys.modules.items())
        if name == "glemu" or name.startswith("glemu.")
        for value in vars(module).values()
        if isinstance(value, Dispatcher) and value.stats.cache_path
    }
    return sorted(folders)


def run(args: argparse.Namespace) -> int:
    """``glemu compile``: compile every kernel into the cache this process uses, and say
    which that is (the install's own, that every user reads, when it can be written)."""
    start = time.perf_counter()
    warm_up()
    folders = _cache_folders()
    kernels = sum(1 for folder in folders for _ in folder.glob("*.nbi"))
    where = Path(os.path.commonpath(folders))
    print(f"glemu compile: {kernels} kernels in {where} ({time.perf_counter() - start:.1f} s)")
    if uses_temporary_folder():
        print(f"glemu compile: {WARNING.removeprefix('glemu: ')}", file=sys.stderr)
        return 1
    if not where.is_relative_to(PACKAGE) and not os.environ.get("NUMBA_CACHE_DIR"):
        print(
            f"glemu compile: that is this user's cache: {PACKAGE} is not writable; to fill "
            "the cache every user reads, run glemu compile as the user who installed glemu"
        )
    return 0
