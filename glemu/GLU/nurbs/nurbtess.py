"""The part of libGLU 9.0's ``nurbtess`` that triangulates a monotone polygon
(``monoTriangulation.cc``, ``internals/monoTriangulationBackend.cc``, ``monoPolyPart.cc``,
``partitionX.cc``, ``polyDBG.cc``, ``sampleMonoPoly.cc``'s triangulateConvexPoly and
triangulateXYMono): the boundary as a cycle of vertex runs, triangulated by a reflex chain
walked down its two monotone chains, or by fans between its two sides. Every run starts
where the one before ends; a run's first vertex is its ``head`` (libGLU's directedLine) or
``tail`` (its Arc), its last the next one's. All in float arithmetic, as libGLU computes
it.
"""

from __future__ import annotations

from collections.abc import Callable

import numpy as np

from .trims import area

F32 = np.float32
Fan = Callable[[list], None]
Comp = Callable[[tuple, tuple], int]


def comp_y(a: tuple, b: tuple) -> int:
    """compV2InY: -1 when a is below b (or level with it and to its left)."""
    if a[1] < b[1] or (a[1] == b[1] and a[0] < b[0]):
        return -1
    return 0 if a[1] == b[1] and a[0] == b[0] else 1


def comp_x(a: tuple, b: tuple) -> int:
    """compV2InX: -1 when a is left of b (or above it and below)."""
    if a[0] < b[0] or (a[0] == b[0] and a[1] < b[1]):
        return -1
    return 0 if a[0] == b[0] and a[1] == b[1] else 1


def lines_of(arcs: list) -> list:
    """arcLoopToDLineLoop: each arc one run if it is straight (two vertices, or its first,
    second and last in line), else one run per edge."""
    lines = []
    for pts in arcs:
        if len(pts) == 2 or area(pts[0], pts[1], pts[-1]) == 0.0:
            lines.append(pts)
        else:
            lines += [[pts[i], pts[i + 1]] for i in range(len(pts) - 1)]
    return lines


class ReflexChain:
    """reflexChain: the vertices not yet in a triangle, every one reflex."""

    def __init__(self, increasing: bool, fan: Fan) -> None:
        self.queue: list = []
        self.increasing = increasing
        self.fan = fan

    def output_fan(self, v: tuple) -> None:
        q = self.queue if self.increasing else self.queue[::-1]
        self.fan([v, *q])

    def process(self, v: tuple) -> None:
        q = self.queue
        if len(q) <= 1:
            q.append(v)
            return
        j = len(q) - 1
        i = j
        while i >= 1:
            if self.increasing:
                reflex = area(q[i - 1], q[i], v) <= 0.0
            else:
                reflex = area(v, q[i], q[i - 1]) <= 0.0
            if reflex:
                break
            i -= 1
        if i < j:
            run = q[i : j + 1]
            self.fan([v, *(run if self.increasing else run[::-1])])
        del q[i + 1 :]
        q.append(v)


def mono_rec(top: tuple, bot: tuple, inc: list, dec: list, comp: Comp, fan: Fan) -> None:
    """monoTriangulationRecFun (and its Backend twin), its tail recursion a loop."""
    ic = dc = 0
    while True:
        if ic >= len(inc) or dc >= len(dec):
            chain = ReflexChain(ic < len(inc), fan)
            chain.process(top)
            for v in dec[dc:] if ic >= len(inc) else inc[ic:]:
                chain.process(v)
            chain.process(bot)
            return
        if comp(inc[ic], dec[dc]) <= 0:
            chain = ReflexChain(False, fan)
            chain.process(top)
            i = dc
            while i < len(dec) and comp(inc[ic], dec[i]) <= 0:
                chain.process(dec[i])
                i += 1
            chain.output_fan(inc[ic])
            top, dc = dec[i - 1], i
        else:
            chain = ReflexChain(True, fan)
            chain.process(top)
            i = ic
            while i < len(inc) and comp(inc[i], dec[dc]) > 0:
                chain.process(inc[i])
                i += 1
            chain.output_fan(dec[dc])
            top, ic = inc[i - 1], i


def extremes(lines: list, comp: Comp) -> tuple:
    """The first runs whose first vertices are the highest and the lowest by ``comp``."""
    top = bot = 0
    for k in range(1, len(lines)):
        if comp(lines[top][0], lines[k][0]) < 0:
            top = k
        if comp(lines[bot][0], lines[k][0]) > 0:
            bot = k
    return top, bot


def chains(lines: list, top: int, bot: int) -> tuple:
    """The vertices between the top and bottom runs' first ones: down the runs in order
    (the increasing chain, libGLU's left) and against it (the decreasing, its right)."""
    n = len(lines)
    inc = list(lines[top][1:-1])
    k = (top + 1) % n
    while k != bot:
        inc += lines[k][:-1]
        k = (k + 1) % n
    dec = []
    k = (top - 1) % n
    while k != bot:
        dec += lines[k][-2::-1]
        k = (k - 1) % n
    dec += lines[bot][-2:0:-1]
    return inc, dec


def mono_triangulation(lines: list, comp: Comp, fan: Fan) -> None:
    """monoTriangulationFun (and monoTriangulationFunBackend, on arcs): the top and bottom
    runs by ``comp`` of their first vertices, the chains between them down each side."""
    top, bot = extremes(lines, comp)
    inc, dec = chains(lines, top, bot)
    if inc or dec:
        mono_rec(lines[top][0], lines[bot][0], inc, dec, comp, fan)


def xy_mono(upper: list, lower: list, key: int, fan: Fan) -> None:
    """triangulateXYMono (and the Backend's evalUStrip / evalVStrip): fans between two
    runs of vertices ordered in coordinate ``key``, from their low ends."""
    nu, nl = len(upper), len(lower)
    if upper[0][key] <= lower[0][key]:
        i, j, most = 1, 0, upper[0]
    else:
        i, j, most = 0, 1, lower[0]
    while True:
        if i >= nu:
            if j < nl - 1:
                fan([most, *lower[j:]])
            return
        if j >= nl:
            if i < nu - 1:
                fan([most, *upper[nu - 1 : i - 1 if i else None : -1]])
            return
        if upper[i][key] <= lower[j][key]:
            k = i
            while k < nu and not upper[k][key] > lower[j][key]:
                k += 1
            k -= 1
            fan([lower[j], *upper[k : i - 1 if i else None : -1], most])
            i = k + 1
            most = upper[k]
        else:
            points = [upper[i], most]
            k = j
            while k < nl and not lower[k][key] >= upper[i][key]:
                points.append(lower[k])
                k += 1
            fan(points)
            j = k
            most = lower[j - 1]


def _xy_mono_tb(left: list, right: list, fan: Fan) -> None:
    """triangulateXYMonoTB: fans between a left and a right run, from their tops (its
    last fan repeating one vertex as libGLU's does)."""
    nl, nr = len(left), len(right)
    if left[0][1] >= right[0][1]:
        i, j, most = 1, 0, left[0]
    else:
        i, j, most = 0, 1, right[0]
    while True:
        if i >= nl:
            if j < nr - 1:
                fan([most, *[right[j]] * (nr - j)])
            return
        if j >= nr:
            if i < nl - 1:
                fan([most, *left[i:]])
            return
        if left[i][1] >= right[j][1]:
            k = i
            while k < nl and not left[k][1] < right[j][1]:
                k += 1
            k -= 1
            fan([right[j], most, *left[i : k + 1]])
            i = k + 1
            most = left[k]
        else:
            k = j
            while k < nr and not right[k][1] <= left[i][1]:
                k += 1
            k -= 1
            fan([left[i], *right[k : j - 1 if j else None : -1], most])
            j = k + 1
            most = right[j - 1]


def is_convex(lines: list) -> bool:
    """DBG_isConvex: no run turning clockwise into the next."""
    n = len(lines)
    return not any(area(lines[k][0], lines[k][-1], lines[(k + 1) % n][-1]) < 0.0 for k in range(n))


def is_u_direction(lines: list) -> bool:
    """DBG_is_U_direction: more vertices on runs wider than tall than on the others."""
    u = v = 0
    for pts in lines:
        if abs(F32(pts[0][0] - pts[-1][0])) <= abs(F32(pts[0][1] - pts[-1][1])):
            v += len(pts)
        else:
            u += len(pts)
    return u > v


def interior_cusps_x(lines: list) -> list:
    """findInteriorCuspsX: the runs whose first vertex is extreme in x among its
    neighbours' (isCuspX) where the boundary turns clockwise (isReflexX)."""
    n, cusps = len(lines), []
    for k in range(n):
        t, p, nx = lines[k][0], lines[k - 1][0], lines[(k + 1) % n][0]
        cp, cn = comp_x(t, p), comp_x(t, nx)
        if not ((cp != -1 and cn != -1) or (cp != 1 and cn != 1)):
            continue
        a, c = p, lines[k][-1]
        bx, by = F32(10 * F32(t[0] - a[0])), F32(10 * F32(t[1] - a[1]))
        cx, cy = F32(10 * F32(c[0] - a[0])), F32(10 * F32(c[1] - a[1]))
        if float(F32(F32(bx * cy) - F32(cx * by))) < -1.0e-6:
            cusps.append(k)
    return cusps


def split_at_cusp(lines: list, cusp: int, fan: Fan) -> None:
    """polygonConvert from the cusp, findDiagonal_singleCuspX and connectDiagonal_2slines:
    the region cut from the cusp to the first vertex past it in x, each part triangulated
    as x-monotone (the whole region when there is none)."""
    edges = [[p[i], p[i + 1]] for p in lines[cusp:] + lines[:cusp] for i in range(len(p) - 1)]
    head = edges[0][0]
    beyond = 1 if comp_x(head, edges[0][1]) == -1 else -1
    other = next((k for k in range(1, len(edges)) if comp_x(head, edges[k][0]) == beyond), None)
    if other is None:
        mono_triangulation(lines, comp_x, fan)
        return
    far = edges[other][0]
    mono_triangulation([[far, head], *edges[:other]], comp_x, fan)
    mono_triangulation([[head, far], *edges[other:]], comp_x, fan)


def convex(lines: list, ulinear: bool, vlinear: bool, fan: Fan) -> None:
    """triangulateConvexPoly: fans between the lower and upper sides, or the left and right
    ones, as the surface is linear or the region wide."""
    n = len(lines)
    top, bot = extremes(lines, comp_y)

    def first(start: int, stop: int, turns) -> int:
        k = start
        while k != stop and not turns(lines[k]):
            k = (k + 1) % n
        return k

    left = first(top, bot, lambda p: p[-1][0] >= p[0][0])
    right = first(bot, top, lambda p: p[-1][0] <= p[0][0])

    def forward(start: int, stop: int, skip: int) -> list:
        out, k = [], start
        while k != stop:
            out += lines[k][skip:]
            k = (k + 1) % n
        return out

    def backward(start: int, stop: int, skip: int) -> list:
        out, k = [], (start - 1) % n
        while k != (stop - 1) % n:
            out += lines[k][len(lines[k]) - 1 : skip - 1 if skip else None : -1]
            k = (k - 1) % n
        return out

    if vlinear or (not ulinear and is_u_direction(lines)):
        xy_mono(backward(left, right, 0), forward(left, right, 0), 0, fan)
    else:
        _xy_mono_tb(forward(top, bot, 1), backward(top, bot, 1), fan)


def rec_gen_opt(top: tuple, bot: tuple, inc: list, dec: list, fan: Fan) -> None:
    """monoTriangulationRecGenOpt: the region between the chains as a polygon of edges,
    triangulated as x-monotone (cut at its one interior cusp in x, if it has one)."""
    ring = [top, *inc, bot, *dec[::-1], top]
    poly = [[ring[k], ring[k + 1]] for k in range(len(ring) - 1)]
    cusps = interior_cusps_x(poly)
    if not cusps:
        mono_triangulation(poly, comp_x, fan)
    elif len(cusps) == 1:
        split_at_cusp(poly, cusps[0], fan)
    else:
        for part in _mono_poly_part(poly):
            mono_triangulation(part, comp_x, fan)


class _Line:
    """A directedLine of two vertices in a linked polygon (``head`` its first)."""

    __slots__ = ("head", "tail", "prev", "next")

    def __init__(self, head: tuple, tail: tuple) -> None:
        self.head, self.tail = head, tail
        self.prev = self.next = self


def _connect(v1: _Line, v2: _Line) -> tuple:
    """directedLine::connectDiagonal_2slines: the polygon cut by the diagonal from v1's
    head to v2's; the parts from the diagonal's two copies (v2 to v1, v1 to v2)."""
    down, up = _Line(v2.head, v1.head), _Line(v1.head, v2.head)
    v1_prev, v2_prev = v1.prev, v2.prev
    v1.prev, v2_prev.next, down.next, down.prev = down, down, v1, v2_prev
    v2.prev, v1_prev.next, up.next, up.prev = up, up, v2, v1_prev
    return down, up


def _mono_poly_part(edges: list) -> list:
    """monoPolyPart: a v-monotone polygon of edges cut by diagonals into u-monotone ones,
    in libGLU's list order (the last part first), each as its edges from its first."""
    lines = [_Line(a, b) for a, b in edges]
    for k, line in enumerate(lines):
        line.next, line.prev = lines[(k + 1) % len(lines)], lines[k - 1]
    polygon = lines[0]
    if len(lines) <= 3:
        return [edges]

    def ring(start: _Line) -> list:
        out, line = [], start
        while True:
            out.append([line.head, line.tail])
            line = line.next
            if line is start:
                return out

    def u_maximal(v: _Line) -> bool:
        return comp_x(v.prev.head, v.head) == -1 and comp_x(v.next.head, v.head) == -1

    def u_minimal(v: _Line) -> bool:
        return comp_x(v.prev.head, v.head) == 1 and comp_x(v.next.head, v.head) == 1

    top = bot = polygon
    line = polygon.next
    while line is not polygon:
        if comp_y(top.head, line.head) < 0:
            top = line
        if comp_y(bot.head, line.head) > 0:
            bot = line
        line = line.next

    def walk_down(start: _Line, leftmost: _Line, forward: bool) -> tuple:
        """The first u extreme after ``start`` towards the bottom (or the bottom), and the
        least (forward) or greatest u passed."""
        extreme = u_maximal if forward else u_minimal
        line = start.next if forward else start.prev
        while line is not bot:
            if (line.head[0] < leftmost.head[0]) if forward else (line.head[0] > leftmost.head[0]):
                leftmost = line
            if extreme(line):
                return line, leftmost
            line = line.next if forward else line.prev
        if (bot.head[0] < leftmost.head[0]) if forward else (bot.head[0] > leftmost.head[0]):
            leftmost = bot
        return bot, leftmost

    a, c = walk_down(top, top, True)
    b, d = walk_down(top, top, False)
    if c.head[0] >= d.head[0]:
        return [edges]
    line = top
    while comp_y(line.head, b.head) == 1:
        line = line.next
    g = line.prev
    line = top
    while comp_y(line.head, a.head) == 1:
        line = line.prev
    h = line.next
    parts, current = [], polygon
    while not (a is bot and b is bot):
        if comp_y(a.head, b.head) == 1:  # a above b
            e, line = None, c
            while line is not d:
                if line.head[0] >= a.head[0]:
                    e = line
                    break
                line = line.prev
            e = d if e is None else e
            if e.head[0] > h.head[0]:
                e = h
            p1, p2 = _connect(a, e)
            parts.insert(0, p2)
            current = p1
            if e is d:
                d = p1
            if e is h:
                h = p1
            if g.head[1] >= a.head[1]:
                g = a
            a, c = walk_down(a, a, True)
            if a is bot:
                h = bot
            else:
                line = h
                while comp_y(line.head, a.head) == 1:
                    line = line.prev
                h = line.next
        else:  # a below b
            f, line = None, d
            while line is not c:
                if line.head[0] <= b.head[0]:
                    f = line
                    break
                line = line.next
            f = c if f is None else f
            if f.head[0] < g.head[0]:
                f = g
            p1, p2 = _connect(f, b)
            parts.insert(0, p2)
            current = p1
            b = p1
            if h.head[1] >= b.head[1]:
                h = p1
            b, d = walk_down(b, b, False)
            if b is bot:
                g = bot
            else:
                line = g
                while comp_y(line.head, b.head) == 1:
                    line = line.next
                g = line.prev
    return [ring(current), *(ring(p) for p in parts)]
