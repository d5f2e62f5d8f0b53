"""Where Numba keeps glemu's compiled kernels, and ``glemu compile``, which fills that place.

Numba looks for a cache of each ``cache=True`` function, at import, in this order:
``NUMBA_CACHE_DIR``, the ``__pycache__`` folder beside the source, ``~/.cache/numba``. It
takes the ``__pycache__`` folder only if it can write there (it creates a file to see), even
to read; so a kernel cache filled when glemu was installed is ignored by every user who
cannot write to the install, who then compiles again into ``~/.cache/numba`` (24-70 s), and
without a writable home no place is left at all: ``import glemu`` failed with "cannot cache
function ...: no locator available".

:func:`install`, called by ``import glemu`` before any kernel is defined, puts a locator of
its own first, for glemu's source files only. ``NUMBA_CACHE_DIR``, when set, and a writable
``__pycache__`` (a development checkout, a user's own install) stay Numba's business, as
before. Otherwise the kernels are cached in ``$XDG_CACHE_HOME/glemu`` (``~/.cache/glemu``),
or failing that in a temporary folder that lives as long as the process; in both, each
kernel found in the install's own ``__pycache__`` and not yet in the user's folder is
linked to from there (:func:`_link_shared`), so a cache filled at install time by
``glemu compile`` is read by every user and nothing is compiled. A kernel compiled anyway
(another CPU, a new signature) is saved into the user's folder: Numba writes a file under a
temporary name and renames it over the link, so the shared file is never written. With
only the temporary folder, the first compilation prints one warning saying where to point
``NUMBA_CACHE_DIR``.
"""

from __future__ import annotations

import argparse
import atexit
import contextlib
import os
import shutil
import sys
import tempfile
import time
from collections import defaultdict
from pathlib import Path
from typing import Any

from numba.core import caching, config, event

PACKAGE = Path(__file__).resolve().parent
# Numba's own __pycache__ locator (_InTreeCacheLocator in older Numba, such as 0.59)
IN_TREE = getattr(caching, "InTreeCacheLocator", None) or caching._InTreeCacheLocator

WARNING = (
    "glemu: no writable folder for Numba's cache of glemu's kernels (the install is "
    "read-only and so is the home folder), so they are compiled again in every process; "
    "set NUMBA_CACHE_DIR to a writable folder, or run `glemu compile` as the installer to "
    "fill the install's own cache"
)


class _Place:
    """The folder the locator caches into, chosen once per process."""

    root: Path | None = None
    temporary = False
    linked: set[Path] = set()  # the cache folders already linked to the shared ones


def _usable(folder: Path) -> bool:
    """Whether ``folder`` exists or can be made, and a file can be written in it."""
    try:
        folder.mkdir(parents=True, exist_ok=True)
        tempfile.TemporaryFile(dir=folder).close()
    except OSError:
        return False
    return True


def _user_folder() -> Path | None:
    """``$XDG_CACHE_HOME/glemu``, else ``~/.cache/glemu``; None without an absolute home."""
    base = os.environ.get("XDG_CACHE_HOME") or os.path.join(os.path.expanduser("~"), ".cache")
    return Path(base, "glemu") if os.path.isabs(base) else None


def _root() -> Path | None:
    if _Place.root is None:
        user = _user_folder()
        if user is not None and _usable(user):
            _Place.root = user
        else:
            try:
                _Place.root = Path(tempfile.mkdtemp(prefix="glemu-kernels-"))
            except OSError:
                print(WARNING, file=sys.stderr)  # Numba's own error follows
                return None
            _Place.temporary = True
            atexit.register(shutil.rmtree, _Place.root, ignore_errors=True)
            _warn_at_first_compilation()
    return _Place.root


def _link_shared(shared: Path, own: Path) -> None:
    """Link the files of each kernel cached in ``shared`` into ``own`` where ``own`` has no
    index of its own for that kernel (an index, ``NAME.nbi``, names its overloads' data
    files, ``NAME.N.nbc``: the group is linked together, replacing any stray data file, so
    that an index never names another's data)."""
    try:
        names = os.listdir(shared)
    except OSError:
        return
    data: dict[str, list[str]] = defaultdict(list)
    for name in names:
        if name.endswith(".nbc"):
            data[name.rsplit(".", 2)[0]].append(name)
    for index in (name for name in names if name.endswith(".nbi")):
        mine = own / index
        if os.path.lexists(mine) and not mine.is_symlink():
            continue  # compiled by this user: theirs stands
        relink = not os.path.lexists(mine)
        for name in [*data[index[: -len(".nbi")]], index]:  # the index last
            if not relink and os.path.lexists(own / name):
                continue
            temporary = own / f".{name}.{os.getpid()}.link"
            with contextlib.suppress(OSError):  # another process links the same
                os.symlink(shared / name, temporary)
                os.replace(temporary, own / name)


def _warn_at_first_compilation() -> None:
    """Print WARNING when a glemu kernel is first compiled into the temporary folder."""

    class Warn(event.Listener):
        warned = False

        def on_start(self, ev: event.Event) -> None:
            cache = getattr(ev.data.get("dispatcher"), "_cache", None)
            path = getattr(cache, "cache_path", None) or ""
            if not self.warned and path.startswith(str(_Place.root)):
                self.warned = True
                print(WARNING, file=sys.stderr, flush=True)

        def on_end(self, ev: event.Event) -> None:
            pass

    event.register("numba:compile", Warn())


class GlemuLocator(caching._SourceFileBackedLocatorMixin, caching._CacheLocator):
    """glemu's kernels, where Numba would cache them in a read-only ``__pycache__`` or
    nowhere: the user's (or a temporary) folder, linked to the shared cache."""

    def __init__(self, py_func: Any, py_file: str, root: Path) -> None:
        self._py_file = py_file
        self._lineno = py_func.__code__.co_firstlineno
        self._cache_path = str(root / self.get_suitable_cache_subpath(py_file))

    def get_cache_path(self) -> str:
        return self._cache_path

    @classmethod
    def from_function(cls, py_func: Any, py_file: str) -> GlemuLocator | None:
        if config.CACHE_DIR or not Path(py_file).resolve().is_relative_to(PACKAGE):
            return None
        if IN_TREE.from_function(py_func, py_file) is not None:
            return None  # __pycache__ is writable: Numba's own place, as before
        root = _root()
        if root is None:
            return None
        self = cls(py_func, py_file, root)
        own = Path(self._cache_path)
        if own not in _Place.linked:
            if not _usable(own):
                return None
            _Place.linked.add(own)
            _link_shared(Path(py_file).parent / "__pycache__", own)
        return self


def install() -> None:
    """Put glemu's locator first in Numba's list (once)."""
    if GlemuLocator not in caching.CacheImpl._locator_classes:
        caching.CacheImpl._locator_classes.insert(0, GlemuLocator)


# -- glemu compile ------------------------------------------------------------------------


def warm_up() -> None:
    """Draw, in small contexts, what makes every kernel compile for every signature
    glemu calls it with: triangles, lines and points in every state that picks another
    kernel or other argument types (lighting per vertex and per pixel, polygon modes,
    stipples, clipping, user planes, the scissor test, arrays and lists)."""
    from . import GL, GLU
    from .context import Context
    from .demo import draw_demo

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
    import numpy as np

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


def run(args: argparse.Namespace) -> int:
    """``glemu compile``: compile every kernel into the cache this process uses, and say
    which that is (the install's own, that every user reads, when it can be written)."""
    from . import raster

    start = time.perf_counter()
    warm_up()
    folder = Path(raster._setup.stats.cache_path)
    kernels = sum(1 for _ in folder.glob("*.nbi"))
    print(f"glemu compile: {kernels} kernels in {folder} ({time.perf_counter() - start:.1f} s)")
    if _Place.temporary:
        print(f"glemu compile: {WARNING.removeprefix('glemu: ')}", file=sys.stderr)
        return 1
    if not folder.is_relative_to(PACKAGE) and not os.environ.get("NUMBA_CACHE_DIR"):
        print(
            f"glemu compile: that is this user's cache: {PACKAGE} is not writable; to fill "
            "the cache every user reads, run glemu compile as the user who installed glemu"
        )
    return 0
