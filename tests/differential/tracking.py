"""What a deviation's condition sees of a call besides its arguments (``Deviation.when``):
the state a sequence's own calls have built up to the call, kept as Mesa 22.3 keeps what
decides whether a listed deviation shows. :func:`scopes` gives, for each call:

- ``list_mode``: the mode of the display list being compiled (0: none).
- ``grows_list_format``: the call grows vbo_save's vertex format (an attribute not given
  since the list last flushed its vertices, or one of more components: glVertex3 after
  glVertex2, glColor4 after glColor3) inside a primitive compiled into the list, while
  vertices are stored since that flush. vbo_save then wraps the primitive in two
  (``upgrade_vertex``); a draw is such a primitive, of glArrayElement calls. Every command
  compiled outside the list's primitives flushes the vertices and empties the format but
  the draws, a glBegin of a bad mode and a glMaterial of a bad face or parameter: there
  even glColor and glVertex are compiled as display-list opcodes, not into vbo_save's
  vertices (measured).
- ``in_list_primitive``: a glBegin compiled into the list is open (a glDrawArrays or
  glDrawElements compiled there ends it, as vbo_save's draws open and close their own).
- ``empty_line_loop``: at a glBegin(GL_LINE_LOOP) compiled into the list, that the
  primitive gets no vertex before its glEnd.
- ``values_carried``: at a draw compiled into the list without the vertex array, that
  vbo_save stores a vertex after it before flushing (the vertex takes the draw's values).
- ``vertex_array``: GL_VERTEX_ARRAY is surely enabled.
- ``material_before_flush``: at a glMaterial compiled outside the list's primitives, that
  it sets a material term a glMaterial in them set before a vertex since vbo_save last
  flushed them: GL_COMPILE_AND_EXECUTE's save_Materialfv executes the glMaterial before it
  flushes (and so executes) them, so the primitives' value wins (measured).
- ``color_alpha_kept``: at a glColor of three components given as floats, that the glColor
  calls since the last glBegin changed vbo's color size from four to three and back to
  four (Mesa then keeps the alpha; measured: a glGet between does not reset it).
- ``stored_flush_armed``: an executed glBegin/glEnd came, so vbo's flush of stored
  vertices may be armed (the commands that disarm it are not followed): glColorMaterial
  then flushes the current color under its old tracking first.
- ``evaluated_attributes``: an evaluator map of a color, normal or texture coordinate, or
  GL_AUTO_NORMAL, may be enabled (after a glPopAttrib, taken as enabled): an evaluation
  then leaves stale current values in Mesa (evaluated-attribute-changes-current).
- ``texcoord_components_kept``: at a glTexCoord, that it shrinks vbo's texture coordinate
  a second time since the last glBegin (it shrank, grew, and now has fewer components
  than the last: 3, 1, 2, then 1): Mesa then keeps the components past it, as for the
  color (found by the differential tester, session 14).

Where the calls do not tell (the server state glPopAttrib restores is not followed), the
state is the one under which a deviation's condition holds more often, so that the tester
never blames a difference on a bug it did not look for. Lists are followed: glCallList
runs the calls compiled into the list; glPushClientAttrib's stack is followed too.
"""

from __future__ import annotations

from typing import Any

import numpy as np

from glemu.api.arrays import _INTERLEAVED
from glemu.api.attrib import MAX_CLIENT_ATTRIB_STACK_DEPTH
from glemu.api.image_data import ARRAY_TYPE_OF
from glemu.api.lists import _LIST_NAME_TYPES, _list_names
from glemu.api.modes import CLIENT_ARRAYS
from glemu.core import enums as E
from glemu.core import state as S

from .generator import _POINTER_NAMES
from .runner import Call
from .values import MEMORY

_LIST_MODES = (E.GL_COMPILE, E.GL_COMPILE_AND_EXECUTE)
_PRIMITIVE_MODES = range(E.GL_POINTS, E.GL_POLYGON + 1)
_FACES = {E.GL_FRONT: (0,), E.GL_BACK: (1,), E.GL_FRONT_AND_BACK: (0, 1)}
_COLOR_TERMS = (E.GL_AMBIENT, E.GL_DIFFUSE, E.GL_SPECULAR, E.GL_EMISSION)
_MATERIAL_PNAMES = (*_COLOR_TERMS, E.GL_AMBIENT_AND_DIFFUSE, E.GL_SHININESS, E.GL_COLOR_INDEXES)
_SET_TERMS = (*_COLOR_TERMS, E.GL_SHININESS)  # those vbo_save keeps with the vertices

# Commands GL executes at once while a list is compiled (GL 2.1 section 5.4), as glemu's
# gl_command(compiled=False) marks them; they do not flush vbo_save's vertices.
_NOT_COMPILED = _POINTER_NAMES | {
    "glGenLists",
    "glDeleteLists",
    "glFlush",
    "glFinish",
    "glEnableClientState",
    "glDisableClientState",
    "glPushClientAttrib",
    "glPopClientAttrib",
    "glPixelStoref",
    "glPixelStorei",
    "glReadPixels",
    "glRenderMode",
    "glSelectBuffer",
    "glFeedbackBuffer",
    "glGenTextures",
    "glDeleteTextures",
    "glAreTexturesResident",
    # buffer objects and query names: executed at once, never compiled (Mesa's dlist.c)
    "glGenBuffers",
    "glBindBuffer",
    "glDeleteBuffers",
    "glBufferData",
    "glBufferSubData",
    "glMapBuffer",
    "glUnmapBuffer",
    "glGenQueries",
    "glDeleteQueries",
}
# Image commands whose pixel type PyOpenGL has no array type for: it raises KeyError before
# the call reaches the GL.
_IMAGE_COMMANDS = ("glTexImage", "glTexSubImage", "glDrawPixels")
# The draws, which vbo_save compiles as primitives of glArrayElement calls.
_DRAWS = (
    "glDrawArrays", "glDrawElements", "glDrawRangeElements", "glMultiDrawArrays",
    "glMultiDrawElements",
)  # fmt: skip
_POINTER_ARRAYS = {
    "glVertexPointer": E.GL_VERTEX_ARRAY,
    "glColorPointer": E.GL_COLOR_ARRAY,
    "glTexCoordPointer": E.GL_TEXTURE_COORD_ARRAY,
}


def _compiled(name: str) -> bool:
    return not (name in _NOT_COMPILED or name.startswith(("glGet", "glIs")))


def _reaches_gl(call: Call) -> bool:
    name, args = call
    return not name.startswith(_IMAGE_COMMANDS) or int(args[-2]) in ARRAY_TYPE_OF


def _is_vertex(name: str) -> bool:
    return name.startswith("glVertex") and not name.endswith("Pointer")


def _per_vertex(name: str) -> bool:
    """glVertex, glArrayElement, glMaterial and the attribute calls: what vbo_save stores
    in a primitive's vertices."""
    return (
        _is_vertex(name)
        or name in ("glArrayElement", "glMaterialf", "glMaterialfv", "glMateriali", "glMaterialiv")
        or _attribute(name) is not None
    )


def _shrinks_again(sizes: list[int], size: int) -> bool:
    """Whether a call of ``size`` components shrinks vbo's attribute a second time: its
    sizes since the last glBegin shrank and grew again, and this is fewer than the last."""
    return len(sizes) >= 3 and sizes[-3] > sizes[-2] < sizes[-1] > size


def _attribute(name: str) -> tuple[str, int] | None:
    """The vbo attribute and component count a glColor/glNormal/glTexCoord/glEdgeFlag/
    glIndex/glFogCoord/glSecondaryColor call gives (None for anything else). Mesa gives
    glColor3 of any type but float as four components (measured: glColor3us after glColor3f
    grows the format)."""
    for stem, attribute in (
        ("glColor", "color"),
        ("glNormal", "normal"),
        ("glTexCoord", "texcoord"),
    ):
        rest = name[len(stem) :]
        if name.startswith(stem) and rest[:1].isdigit():
            if attribute == "color" and rest[1:] not in ("f", "fv"):
                return attribute, 4
            return attribute, int(rest[0])
    if name in ("glEdgeFlag", "glEdgeFlagv"):
        return "edge flag", 1
    if name in ("glFogCoordf", "glFogCoordfv", "glFogCoordd", "glFogCoorddv"):
        return "fog coordinate", 1
    if name.startswith("glSecondaryColor3"):  # three components, whatever the type
        return "secondary color", 3
    if name.startswith("glIndex") and name[len("glIndex") :][:1] in ("s", "i", "f", "d", "u"):
        return "index", 1
    return None


def _elements(call: Call) -> Call:
    """What a primitive compiled from ``call`` stores, as a call: for a draw of a valid
    mode and some elements, a glArrayElement (vbo_save compiles the draw so); nothing for
    anything else outside a primitive."""
    name, args = call
    if name in _DRAWS and int(args[0]) in _PRIMITIVE_MODES and _draws_elements(name, args):
        return ("glArrayElement", (0,))
    return ("nothing", ())


def _draws_elements(name: str, args: tuple) -> bool:
    """Whether a draw's counts give it some elements."""
    if name in ("glMultiDrawArrays", "glMultiDrawElements"):
        counts = getattr(args[2] if name == "glMultiDrawArrays" else args[1], "values", ())
        return int(args[-1]) > 0 and any(int(c) > 0 for c in counts[: int(args[-1])])
    if name == "glDrawArrays":
        return int(args[2]) > 0
    return int(args[1] if name == "glDrawElements" else args[3]) > 0


def _refused_before_flush(call: Call) -> bool:
    """A glBegin of a bad mode, or a glMaterial of a bad face or parameter: Mesa's
    save_Begin and save_Materialfv record the error before they flush vbo_save's vertices,
    so the vertices stay stored (measured; a bad shininess is checked after the flush)."""
    name, args = call
    if name == "glBegin":
        return True  # one of a primitive mode opens a primitive instead
    if name.startswith("glMaterial"):
        return int(args[0]) not in _FACES or int(args[1]) not in _MATERIAL_PNAMES
    return False


def _material_terms(args: tuple, kinds: tuple = _COLOR_TERMS) -> frozenset:
    """The (face, term) pairs of a glMaterial call's terms of ``kinds`` (empty when its face
    or parameter is not one: Mesa sets nothing)."""
    face, pname = int(args[0]), int(args[1])
    if face not in _FACES or pname not in _MATERIAL_PNAMES:
        return frozenset()
    terms = (E.GL_AMBIENT, E.GL_DIFFUSE) if pname == E.GL_AMBIENT_AND_DIFFUSE else (pname,)
    return frozenset((f, t) for f in _FACES[face] for t in terms if t in kinds)


# The evaluator maps of attributes (Mesa evaluates no index map) and GL_AUTO_NORMAL.
_EVALUATED = frozenset(
    {E.GL_AUTO_NORMAL}
    | {
        first + offset
        for first in (E.GL_MAP1_COLOR_4, E.GL_MAP2_COLOR_4)
        for offset in (0, 2, 3, 4, 5, 6)  # color, normal, texture coordinates 1-4
    }
)


class Tracker:
    """Follows a sequence call by call (:meth:`scope` before each, then :meth:`follow`)."""

    def __init__(self) -> None:
        self.list_mode = 0
        self.compiled: list[Call] = []  # the calls of the list being compiled
        self.lists: dict[int, list[Call]] = {}
        self.list_base = 0
        self.inside = False  # between an executed glBegin and its glEnd
        # vbo_save: the list's open primitive, its vertex format since the last flush of
        # its vertices, and whether vertices are stored since then.
        self.list_primitive = False
        self.format: dict[Any, int] = {}
        self.stored = False
        # The (face, term) pairs of the glMaterial calls stored in them: since their last
        # vertex, and before one of their vertices.
        self.waiting_materials: set = set()
        self.stored_materials: set = set()
        self.line_loop_begin: int | None = None  # its glBegin, while it has no vertex
        self.draw_without_vertices: int | None = None  # such a draw, until a vertex
        self.seen: list[dict[str, Any]] = []  # the scopes given so far
        # Client arrays: the enabled ones and their sizes (the prologue gives size 4), and
        # glPushClientAttrib's stack of them (None: the mask had no vertex array bit).
        self.enabled_arrays: set[int] = set()
        self.client_stack: list[tuple[set, dict] | None] = []
        self.array_sizes = {array: 4 for array in _POINTER_ARRAYS.values()}
        # The component counts of the glColor and glTexCoord calls since a glBegin, each
        # change.
        self.sizes: dict[str, list[int]] = {"color": [], "texcoord": []}
        # An executed glBegin/glEnd came: vbo's flush of stored vertices may still be armed
        # (which commands disarm it is not followed: it is taken as armed).
        self.stored_flush_armed = False
        # The evaluator attribute maps and GL_AUTO_NORMAL enabled; None: not known.
        self.evaluated: set[int] | None = set()

    def scope(self, call: Call) -> dict[str, Any]:
        """What the conditions see of ``call``, made now (kept in :attr:`seen`: a line
        loop's glBegin learns at its glEnd whether it got a vertex)."""
        name, args = call
        self.seen.append(
            {
                "list_mode": self.list_mode,
                "in_list_primitive": self.list_primitive,
                "grows_list_format": bool(self.list_mode)
                and self.stored
                and bool(self._grown_format(call if self.list_primitive else _elements(call))),
                "empty_line_loop": False,  # set at the primitive's glEnd
                "values_carried": False,  # set at the next vertex stored
                "vertex_array": E.GL_VERTEX_ARRAY in self.enabled_arrays,
                "material_before_flush": name.startswith("glMaterial")
                and not self.list_primitive
                and bool(_material_terms(args, _SET_TERMS) & self.stored_materials),
                "color_alpha_kept": _attribute(name) == ("color", 3)
                and not self.inside
                and self.sizes["color"][-3:] == [4, 3, 4],
                "stored_flush_armed": self.stored_flush_armed and not self.inside,
                "evaluated_attributes": self.evaluated is None or bool(self.evaluated),
                "texcoord_components_kept": (_attribute(name) or ("",))[0] == "texcoord"
                and not self.inside
                and _shrinks_again(self.sizes["texcoord"], _attribute(name)[1]),
            }
        )
        return self.seen[-1]

    # -- compiling ---------------------------------------------------------------------

    def follow(self, call: Call) -> None:
        name, args = call
        if not _reaches_gl(call):
            return
        if not self.list_mode:
            if name == "glNewList" and not self.inside and int(args[0]) > 0:
                if int(args[1]) in _LIST_MODES:
                    self._new_list(int(args[0]), int(args[1]))
            self.execute(call)
            return
        if name == "glEndList":
            self.list_mode, self.list_primitive, self.line_loop_begin = 0, False, None
            self._flush_list_vertices()
            return
        if not _compiled(name) or name == "glNewList":  # a glNewList here: an error
            self.execute(call)
            return
        executes = self.list_mode == E.GL_COMPILE_AND_EXECUTE
        if self.list_primitive:
            if name == "glEnd":
                self._end_list_primitive()
            elif _per_vertex(name):
                self._store(call)
            elif name in _DRAWS:
                self._end_list_primitive()  # an error; vbo_save's own glEnd ends the primitive
                return
            else:
                return  # an error recorded into the list: the list only sets the error
            self.compiled.append(call)
            if executes:
                # The list's primitives run when vbo_save flushes them: the glMaterial and
                # vertices in them as inside any glBegin.
                self._execute_inside(call)
            return
        self.compiled.append(call)
        if name in _DRAWS:
            # vbo_save compiles a draw as a primitive of glArrayElement calls: nothing is
            # flushed, its elements are stored.
            elements = _elements(call)
            self._store(elements)
            if elements[0] != "nothing" and E.GL_VERTEX_ARRAY not in self.enabled_arrays:
                self.draw_without_vertices = len(self.seen) - 1
            if executes:
                self.execute(call)
            return
        if name == "glBegin" and int(args[0]) in _PRIMITIVE_MODES:
            self.list_primitive = True  # vbo_save's glBegin keeps the stored vertices
            if int(args[0]) == E.GL_LINE_LOOP:
                self.line_loop_begin = len(self.seen) - 1
            return
        # (a glArrayElement outside the list's primitives flushes nothing: measured)
        if not _refused_before_flush(call) and name != "glArrayElement":
            self._flush_list_vertices()
        if executes:
            self.execute(call)

    def _end_list_primitive(self) -> None:
        self.list_primitive = False
        if self.line_loop_begin is not None:
            self.seen[self.line_loop_begin]["empty_line_loop"] = True
            self.line_loop_begin = None

    def _new_list(self, list_name: int, mode: int) -> None:
        self.list_mode = mode
        self.compiled = self.lists[list_name] = []
        self.list_primitive = False
        self._flush_list_vertices()

    def _flush_list_vertices(self) -> None:
        self.format, self.stored, self.draw_without_vertices = {}, False, None
        self.waiting_materials, self.stored_materials = set(), set()

    def _grown_format(self, call: Call) -> list:
        """The attributes of vbo_save's vertex format the call makes larger."""
        return [
            (key, size) for key, size in self._format_of(call) if self.format.get(key, 0) < size
        ]

    def _format_of(self, call: Call) -> list[tuple[Any, int]]:
        name, args = call
        if _is_vertex(name):
            return [("position", int(name[len("glVertex")]))]
        attribute = _attribute(name)
        if attribute is not None:
            return [attribute]
        if name.startswith("glMultiTexCoord"):  # vbo_save's unit: the target's low 3 bits
            unit = int(args[0]) & 7
            return [("texcoord" if unit == 0 else ("texcoord", unit), int(name[15]))]
        if name.startswith("glMaterial"):
            face, pname = int(args[0]), int(args[1])
            faces = _FACES.get(face, ())
            pnames = (E.GL_AMBIENT, E.GL_DIFFUSE) if pname == E.GL_AMBIENT_AND_DIFFUSE else (pname,)
            return [(("material", f, p), 1) for f in faces for p in pnames]
        if name == "glArrayElement":
            return self._array_element_format()
        return []

    def _array_element_format(self) -> list[tuple[Any, int]]:
        """The attributes glArrayElement gives: one per enabled array (a position last)."""
        sizes = {
            E.GL_COLOR_ARRAY: ("color", self.array_sizes[E.GL_COLOR_ARRAY]),
            E.GL_NORMAL_ARRAY: ("normal", 3),
            E.GL_TEXTURE_COORD_ARRAY: ("texcoord", self.array_sizes[E.GL_TEXTURE_COORD_ARRAY]),
            E.GL_EDGE_FLAG_ARRAY: ("edge flag", 1),
            E.GL_INDEX_ARRAY: ("index", 1),
            E.GL_FOG_COORD_ARRAY: ("fog coordinate", 1),
            E.GL_SECONDARY_COLOR_ARRAY: ("secondary color", 3),
            E.GL_VERTEX_ARRAY: ("position", self.array_sizes[E.GL_VERTEX_ARRAY]),
        }
        return [sizes[a] for a in sizes if a in self.enabled_arrays]

    def _store(self, call: Call) -> None:
        for key, size in self._format_of(call):
            self.format[key] = max(self.format.get(key, 0), size)
        if call[0].startswith("glMaterial"):
            self.waiting_materials |= _material_terms(call[1], _SET_TERMS)
        if _is_vertex(call[0]) or (
            call[0] == "glArrayElement" and E.GL_VERTEX_ARRAY in self.enabled_arrays
        ):
            self.stored = True
            self.stored_materials |= self.waiting_materials
            self.waiting_materials = set()
            self.line_loop_begin = None
            if self.draw_without_vertices is not None:
                self.seen[self.draw_without_vertices]["values_carried"] = True
                self.draw_without_vertices = None

    # -- executing ---------------------------------------------------------------------

    def execute(self, call: Call, depth: int = 0) -> None:
        """A call GL executes now (outside a list, or executed as it is compiled)."""
        name, args = call
        if self.inside:
            self._execute_inside(call, depth)
            return
        if name == "glBegin":
            if int(args[0]) in _PRIMITIVE_MODES:
                self.inside = True
                self.sizes = {"color": [], "texcoord": []}
        elif name == "glCallList":
            self._call_list(int(args[0]), depth)
        elif name == "glCallLists":
            for list_name in self._list_names(args):
                self._call_list(self.list_base + list_name, depth)
        elif name == "glListBase":
            self.list_base = int(args[0])
        elif (attribute := _attribute(name)) is not None and attribute[0] in self.sizes:
            sizes = self.sizes[attribute[0]]
            if sizes[-1:] != [attribute[1]]:
                sizes.append(attribute[1])
        elif name in ("glEnable", "glDisable") and int(args[0]) in _EVALUATED:
            if self.evaluated is not None:
                (self.evaluated.add if name == "glEnable" else self.evaluated.discard)(int(args[0]))
        elif name == "glPopAttrib":
            self.evaluated = None
        elif name in ("glEnableClientState", "glDisableClientState") or (
            name in ("glEnable", "glDisable") and int(args[0]) in CLIENT_ARRAYS
        ):
            on = name in ("glEnable", "glEnableClientState")
            (self.enabled_arrays.add if on else self.enabled_arrays.discard)(int(args[0]))
        elif (
            name == "glPushClientAttrib" and len(self.client_stack) < MAX_CLIENT_ATTRIB_STACK_DEPTH
        ):
            saved = (set(self.enabled_arrays), dict(self.array_sizes))
            self.client_stack.append(saved if int(args[0]) & E.GL_CLIENT_VERTEX_ARRAY_BIT else None)
        elif name == "glPopClientAttrib" and self.client_stack:
            saved = self.client_stack.pop()
            if saved is not None:
                self.enabled_arrays, self.array_sizes = saved
        else:
            self._client_arrays(call)

    def _execute_inside(self, call: Call, depth: int = 0) -> None:
        """A call executed between glBegin and glEnd: only vertices, attributes and lists
        do anything there."""
        name, args = call
        if name == "glEnd":
            self.inside = False
            self.stored_flush_armed = True
        elif name == "glCallList":
            self._call_list(int(args[0]), depth)
        elif name == "glCallLists":
            for list_name in self._list_names(args):
                self._call_list(self.list_base + list_name, depth)

    def _call_list(self, list_name: int, depth: int) -> None:
        if depth >= S.MAX_LIST_NESTING:
            return
        for call in list(self.lists.get(list_name, ())):
            self.execute(call, depth + 1)

    @staticmethod
    def _list_names(args: tuple) -> list[int]:
        count, kind, names = int(args[0]), int(args[1]), args[2]
        if count < 0 or kind not in _LIST_NAME_TYPES:
            return []
        array = names.array() if isinstance(names, MEMORY) else np.asarray(names)
        return [int(n) for n in _list_names(count, kind, array)]

    def _client_arrays(self, call: Call) -> None:
        name, args = call
        if name in _POINTER_ARRAYS and int(args[0]) in (1, 2, 3, 4) and int(args[-2]) >= 0:
            self.array_sizes[_POINTER_ARRAYS[name]] = int(args[0])
        elif name == "glInterleavedArrays" and int(args[0]) in _INTERLEAVED and int(args[1]) >= 0:
            tex_size, color_size, _, has_normal, vertex_size = _INTERLEAVED[int(args[0])]
            self.enabled_arrays = {E.GL_VERTEX_ARRAY}
            self.array_sizes[E.GL_VERTEX_ARRAY] = vertex_size
            for array, size in (
                (E.GL_COLOR_ARRAY, color_size),
                (E.GL_TEXTURE_COORD_ARRAY, tex_size),
            ):
                if size:
                    self.enabled_arrays.add(array)
                    self.array_sizes[array] = size
            if has_normal:
                self.enabled_arrays.add(E.GL_NORMAL_ARRAY)


def scopes(calls: list[Call]) -> list[dict[str, Any]]:
    """For each call, what its deviation conditions see (the module doc)."""
    tracker = Tracker()
    for call in calls:
        tracker.scope(call)
        tracker.follow(call)
    return tracker.seen
