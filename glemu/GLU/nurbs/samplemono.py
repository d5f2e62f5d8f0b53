"""libGLU 9.0's sampleMonoPoly on a grid finer than two lines in both directions
(``sampleMonoPoly.cc``, ``sampleComp.cc``, ``sampleCompTop.cc``, ``sampleCompBot.cc``,
``sampleCompRight.h`` / ``.cc``, ``gridWrap.cc``, ``rectBlock.cc``): a v-monotone region's
two chains walked down the grid's v lines; each run of lines holding grid points inside the
region (a connected component) has its grid points meshed (a rectangle block, drawn after
every fan), and the region between them and the chains fanned on each side, above and
below; what holds no grid point is triangulated whole. The chains are libGLU's left
(increasing) and right (decreasing) vertex arrays; a grid boundary chain holds, for each v
line, the first grid u line inside the region and the first one inside it on the line
below too (``inner``). All in float arithmetic, as libGLU computes it.
"""

from __future__ import annotations

import numpy as np

from . import nurbtess as N
from .trims import area, c_int

F32 = np.float32
NAN = F32(np.nan)


class Grid:
    """gridWrap: the u and v values of a region's grid lines."""

    def __init__(self, nu: int, nv: int, umin: F32, umax: F32, vmin: F32, vmax: F32) -> None:
        self.nu, self.nv = nu, nv
        self.umin, self.umax, self.vmin, self.vmax = umin, umax, vmin, vmax
        self.u = _values(umin, umax, nu)
        self.v = _values(vmin, vmax, nv)

    def u_at(self, i: int) -> F32:
        return self.u[i] if 0 <= i < self.nu else NAN

    def fan_with_point(self, v: int, left: int, right: int, vert: tuple, fan: N.Fan) -> None:
        """outputFanWithPoint: a vertex and the grid points of a v line between two u lines."""
        if left >= right:
            return
        vv = self.v[v]
        order = range(left, right + 1) if vert[1] > vv else range(right, left - 1, -1)
        fan([vert, *((self.u[i], vv) for i in order)])


def _values(low: F32, high: F32, n: int) -> list:
    with np.errstate(all="ignore"):
        step = F32(F32(high - low) / F32(n - 1))
        values, value = [F32(low)], F32(low)
        for _ in range(1, n):
            value = F32(value + step)
            values.append(value)
    values[-1] = F32(high)
    return values


class Chain:
    """gridBoundaryChain: for the v lines from ``first`` down, a u line index, the inner
    index, and the grid point."""

    def __init__(self, grid: Grid, first: int, uline: list, inner: list) -> None:
        self.grid, self.first = grid, first
        self.uline, self.inner = uline, inner
        self.n = len(uline)
        self.verts = [(grid.u_at(u), grid.v[first - i]) for i, u in enumerate(uline)]

    def vline(self, i: int) -> int:
        return self.first - i

    def v(self, i: int) -> F32:
        return self.verts[i][1]

    def u(self, i: int) -> F32:
        return self.verts[i][0]

    def lookfor(self, v: F32, i1: int, i2: int) -> int:
        while i1 < i2 - 1:
            mid = (i1 + i2) // 2
            if v > self.verts[mid][1]:
                i2 = mid
            else:
                i1 = mid
        return i1

    def end_fan(self, i: int, fan: N.Fan, left: bool) -> None:
        """leftEndFan / rightEndFan: the step of the boundary from v line i-1 to i."""
        a, b = self.uline[i], self.uline[i - 1]
        if a == b:
            return
        u, low, high = self.grid.u, min(a, b), max(a, b)
        if (a < b) == left:
            fan([self.verts[i - 1], *((u[j], self.v(i)) for j in range(low, high + 1))])
        else:
            fan([self.verts[i], *((u[j], self.v(i - 1)) for j in range(high, low - 1, -1))])


# -- vertexArray's searches ------------------------------------------------------------------


def _below_gen(a: list, v: F32, start: int, end: int) -> int:
    if start > end or a[end][1] > v:
        return end + 1
    i = end - 1
    while i >= start and not a[i][1] > v:
        i -= 1
    return i + 1


def _strict_below_gen(a: list, v: F32, start: int, end: int) -> int:
    if start > end or a[end][1] >= v:
        return end + 1
    i = end - 1
    while i >= start and not a[i][1] >= v:
        i -= 1
    return i + 1


def _first_above_equal_gen(a: list, v: F32, start: int, end: int) -> int:
    if start > end or a[start][1] < v:
        return start - 1
    i = start
    while i <= end and not a[i][1] <= v:
        i += 1
    if i > end:
        return end
    return i if a[i][1] == v else i - 1


def _above_gen(a: list, v: F32, start: int, end: int) -> int:
    if start > end or a[start][1] < v:
        return start - 1
    i = start + 1
    while i <= end and not a[i][1] < v:
        i += 1
    return i - 1


def _skip_equality(a: list, v: F32, start: int, end: int) -> int:
    if a[start][1] != v:
        return start
    i = start + 1
    while i <= end and a[i][1] == v:
        i += 1
    return i - 1


def _intersect_chain(chain: list, start: int, end: int, a: tuple, b: tuple) -> bool:
    """DBG_intersectChain: whether segment a b crosses an edge of the chain."""
    for i in range(start, end - 1):
        c, d = chain[i], chain[i + 1]
        if F32(area(c, d, a) * area(c, d, b)) < 0 and F32(area(a, b, c) * area(a, b, d)) < 0:
            return True
    return False


# -- the triangulations the components use ---------------------------------------------------


def _part(chain: list | None, start: int, end: int) -> list:
    """A vertexArray's vertices from start to end (none when end is before start)."""
    return list(chain[start : end + 1]) if chain and end >= start else []


def _rec_gen(top, bot, inc, ic, ie, dec, dc, de, fan) -> None:
    """monoTriangulationRecGen."""
    N.mono_rec(top, bot, _part(inc, ic, ie), _part(dec, dc, de), N.comp_y, fan)


def _rec_gen_opt(top, bot, inc, ic, ie, dec, dc, de, fan) -> None:
    """monoTriangulationRecGenOpt on parts of two chains."""
    N.rec_gen_opt(top, bot, _part(inc, ic, ie), _part(dec, dc, de), fan)


def _mono2(top, bot, chain: list, small: int, large: int, increasing: bool, fan) -> None:
    """monoTriangulation2: the region between one chain part and the segment top bot."""
    while True:
        if small > large:
            return
        if small == large:
            if increasing:
                fan([chain[small], bot, top])
            else:
                fan([chain[small], top, bot])
            return
        if increasing and bot[1] == chain[large][1]:
            fan([bot, chain[large - 1], chain[large]])
            large -= 1
            continue
        if not increasing and top[1] == chain[small][1]:
            fan([top, chain[small + 1], chain[small]])
            small += 1
            continue
        break
    reflex = N.ReflexChain(increasing, fan)
    reflex.process(top)
    for i in range(small, large + 1):
        reflex.process(chain[i])
    reflex.process(bot)


def _mono_opt(poly: list, fan) -> None:
    """monoTriangulationOpt."""
    cusps = N.interior_cusps_x(poly)
    if not cusps:
        N.mono_triangulation(poly, N.comp_x, fan)
    elif len(cusps) == 1:
        N.split_at_cusp(poly, cusps[0], fan)
    else:
        N.mono_triangulation(poly, N.comp_y, fan)


def _strip_of_fan(chain, large, small, grid: Grid, vline, us, ul, fan, up: bool, left: bool):
    """stripOfFanLeft / stripOfFanRight: fans between a chain part and a grid v line."""
    gv = grid.v[vline]
    forward = up if left else not up
    trims = chain[small : large + 1] if forward else chain[small : large + 1][::-1]
    points = [(grid.u[i], gv) for i in range(us, ul + 1)]
    if up:
        N.xy_mono(points, trims, 0, fan)
    else:
        N.xy_mono(trims, points, 0, fan)


def _edges(points: list) -> list:
    return [[points[k], points[k + 1]] for k in range(len(points) - 1)]


# -- sampleMonoPoly --------------------------------------------------------------------------


def sample_mono_poly(lines: list, grid: Grid, ulinear: bool, vlinear: bool, fan: N.Fan) -> list:
    """sampleMonoPoly: the region's fans (to ``fan``, empty ones dropped as primStream drops
    them), and the rectangle blocks (up and low v lines, the left and right inner u indices
    of each) evalRBArray meshes after them."""

    def emit(points: list) -> None:
        if points:
            fan(points)

    if grid.nu == 2 or grid.nv == 2:  # the grid too coarse to sample on
        if ulinear and grid.nu == 2:
            N.mono_triangulation(lines, N.comp_y, emit)
            return []
        if N.is_convex(lines) and len(lines) >= 4:
            N.convex(lines, ulinear, vlinear, emit)
            return []
        if vlinear or N.is_u_direction(lines):
            cusps = N.interior_cusps_x(lines)
            if not cusps:
                N.mono_triangulation(lines, N.comp_x, emit)
                return []
            if len(cusps) == 1:
                N.split_at_cusp(lines, cusps[0], emit)
                return []
    return _sample(lines, grid, emit)


def _sample(lines: list, grid: Grid, fan) -> list:
    """sampleMonoPoly's general case: the boundary chains against the grid, then
    sampleMonoPolyRec."""
    top, bot = N.extremes(lines, N.comp_y)
    top_v, bot_v = lines[top][0], lines[bot][0]
    with np.errstate(all="ignore"):
        vrange = F32(grid.vmax - grid.vmin)
        first = c_int(F32(F32(F32(top_v[1] - grid.vmin) / vrange) * F32(grid.nv - 1)))
        last = c_int(F32(F32(F32(bot_v[1] - grid.vmin) / vrange) * F32(grid.nv - 1))) + 1
        gv = [grid.v[i] for i in range(first, last - 1, -1)]
        left = Chain(grid, first, *_left_indices(lines, top, gv, grid.v[first], grid))
        right = Chain(grid, first, *_right_indices(lines, top, gv, grid))
    inc, dec = N.chains(lines, top, bot)
    blocks: list = []
    _sample_rec(top_v, bot_v, inc, 0, dec, 0, left, right, 0, fan, blocks)
    return blocks


def _left_indices(lines: list, top: int, gv: list, v_first: F32, grid: Grid) -> tuple:
    """findLeftGridIndices: per v line, the first grid u line right of the left boundary,
    and right of the boundary between it and the line above (inner)."""
    n, d = len(lines), top
    umin, umax, nu = grid.umin, grid.umax, grid.nu
    vtail = F32(float(v_first) + 1.0)
    horizontal, slope = False, F32(0.0)
    urange, indices, inner = F32(umax - umin), [], []
    most = umin
    for g in gv:
        if vtail > g:
            while (vtail := lines[d][-1][1]) > g:
                most = max(most, lines[d][-1][0])
                d = (d + 1) % n
            head, tail = lines[d][0], lines[d][-1]
            horizontal = float(abs(F32(head[1] - vtail))) < 0.00001
            if not horizontal:
                slope = F32(F32(head[0] - tail[0]) / F32(head[1] - vtail))
        head, tail = lines[d][0], lines[d][-1]
        if horizontal:
            u = max(head[0], tail[0])
        else:
            u = F32(F32(slope * F32(g - vtail)) + tail[0])
        most = max(most, u)
        if u < umin and float(u) >= float(umin) - 0.00001:
            u = umin
        if u > umax and float(u) <= float(umax) + 0.00001:
            u = umax
        index = nu - 1 if u == umax else c_int(F32(F32(F32(u - umin) / urange) * F32(nu - 1))) + 1
        indices.append(min(index, nu - 1))
        inner.append(c_int(F32(F32(F32(most - umin) / urange) * F32(nu - 1))) + 1)
        most = u
    return indices, inner


def _right_indices(lines: list, top: int, gv: list, grid: Grid) -> tuple:
    """findRightGridIndices: per v line, the last grid u line left of the right boundary,
    and left of the boundary between it and the line above (inner)."""
    n = len(lines)
    umin, umax, nu = grid.umin, grid.umax, grid.nu
    d = (top - 1) % n
    vhead = lines[d][-1][1]
    slope, urange, indices, inner = F32(0.0), F32(umax - umin), [], []
    least = umax
    for g in gv:
        if vhead >= g:
            while (vhead := lines[d][0][1]) > g:
                least = min(least, lines[d][0][0])
                d = (d - 1) % n
            while lines[d][0][1] == g:
                d = (d - 1) % n
            head, tail = lines[d][0], lines[d][-1]
            slope = F32(F32(tail[0] - head[0]) / F32(tail[1] - head[1]))
        head = lines[d][0]
        u = F32(F32(slope * F32(g - head[1])) + head[0])
        u = umin if u < umin else (umax if u > umax else u)
        least = min(least, u)
        if u == umin:
            indices.append(0)
        else:
            indices.append(c_int(np.ceil(F32(F32(F32(u - umin) / urange) * F32(nu - 1)))) - 1)
        inner.append(c_int(np.ceil(F32(F32(F32(least - umin) / urange) * F32(nu - 1)))) - 1)
        least = u
    return indices, inner


def _sample_rec(top, bot, left, ls, right, rs, lg: Chain, rg: Chain, start, fan, blocks) -> None:
    """sampleMonoPolyRec, its tail recursion a loop."""
    while True:
        if top[1] <= bot[1]:
            return
        i = start
        while i < lg.n and not lg.v(i) < top[1]:
            i += 1
        index1, skipped = i, 0
        while index1 < lg.n and not lg.uline[index1] <= rg.uline[index1]:
            skipped += 1
            index1 += 1
        if index1 >= lg.n:
            if skipped < 2:
                _rec_gen_opt(top, bot, left, ls, len(left) - 1, right, rs, len(right) - 1, fan)
            else:
                N.mono_rec(top, bot, left[ls:], right[rs:], N.comp_y, fan)
            return
        index2 = index1 + 1
        while index2 < lg.n and lg.inner[index2] <= rg.inner[index2]:
            index2 += 1
        index2 -= 1
        bot_left = _strict_below_gen(left, lg.v(index2), ls, len(left) - 1)
        bot_right = _strict_below_gen(right, rg.v(index2), rs, len(right) - 1)
        neck = _neck(left, bot_left, right, bot_right, lg, rg, index2)
        if neck is None:
            comp_bot, next_top = bot, bot
            bot_left, bot_right = len(left) - 1, len(right) - 1
            next_ls = next_rs = 0
        else:
            nl, nr = neck
            if left[nl][1] <= right[nr][1]:
                comp_bot, bot_left, bot_right = left[nl], nl - 1, nr
                next_top, next_ls, next_rs = right[nr], nl, nr + 1
            else:
                comp_bot, bot_left, bot_right = right[nr], nl, nr - 1
                next_top, next_ls, next_rs = left[nl], nl + 1, nr
        up = _up_corners(top, left, ls, bot_left, right, rs, bot_right, lg.v(index1),
                         lg.u(index1), rg.u(index1))  # fmt: skip
        down = _down_corners(comp_bot, left, ls, bot_left, right, rs, bot_right, lg.v(index2),
                             lg.u(index2), rg.u(index2))  # fmt: skip
        _side_comp(top, comp_bot, left, ls, bot_left, right, rs, bot_right, lg, index1, index2,
                   up[:2], down[:2], fan, True)  # fmt: skip
        _side_comp(top, comp_bot, right, rs, bot_right, left, ls, bot_left, rg, index1, index2,
                   up[2:], down[2:], fan, False)  # fmt: skip
        _top_comp(top, left, ls, right, rs, lg, rg, index1, up, fan)
        _bot_comp(comp_bot, left, bot_left, right, bot_right, lg, rg, index2, down, fan)
        blocks.append((lg.vline(index1), lg.vline(index2), lg.inner[index1 : index2 + 1],
                       rg.inner[index1 : index2 + 1]))  # fmt: skip
        top, ls, rs, start = next_top, next_ls, next_rs, index2 + 1


def _neck(left, bot_left, right, bot_right, lg: Chain, rg: Chain, start: int):
    """findNeckF: the left and right vertices where the region narrows below the
    component, or None."""
    if bot_left >= len(left) or bot_right >= len(right):
        return None
    v = min(left[bot_left][1], right[bot_right][1])
    i = start
    while i < lg.n and not (lg.v(i) <= v and lg.uline[i] <= rg.uline[i]):
        i += 1
    if i == lg.n:
        return None
    gv = lg.v(i)
    bot_left2 = max(_first_above_equal_gen(left, gv, bot_left, len(left) - 1) - 1, bot_left)
    bot_right2 = max(_first_above_equal_gen(right, gv, bot_right, len(right) - 1) - 1, bot_right)
    neck_left = bot_left
    for k in range(bot_left + 1, bot_left2 + 1):
        if left[k][0] > left[neck_left][0]:
            neck_left = k
    neck_right = bot_right
    for k in range(bot_right + 1, bot_right2 + 1):
        if right[k][0] < right[neck_right][0]:
            neck_right = k
    return neck_left, neck_right


def _up_corners(top, left, ls, le, right, rs, re, v, uleft, uright) -> tuple:
    """findUpCorners: where the component's upper left and right corners are (0 the left
    chain, 1 the top vertex, 2 the right chain) and their indices."""
    i1 = _first_above_equal_gen(left, v, ls, le)
    i2 = _first_above_equal_gen(right, v, rs, re)
    if i2 >= ls:  # (libGLU compares with the left chain's start)
        i2 = _skip_equality(right, v, i2, re)
    chains = (left, ls, le, right, rs, re)
    return _corners(top, chains, v, uleft, uright, i1, i1 >= ls, i2, i2 >= rs, False)


def _down_corners(bot, left, ls, le, right, rs, re, v, uleft, uright) -> tuple:
    """findDownCorners: where the component's lower left and right corners are."""
    i1 = _below_gen(left, v, ls, le)
    i2 = _below_gen(right, v, rs, re)
    if i2 <= re:
        i2 = _skip_equality(right, v, i2, re)
    chains = (left, ls, le, right, rs, re)
    return _corners(bot, chains, v, uleft, uright, i1, i1 <= le, i2, i2 <= re, True)


def _corners(vertex, chains, v, uleft, uright, i1, on_left, i2, on_right, down) -> tuple:
    """findUpCorners' and findDownCorners' choice from the first chain vertices past the
    grid line (i1, i2, when ``on_left`` / ``on_right``): each corner the vertex itself or a
    chain vertex, unless the segment to the grid line's end crosses the chain."""
    left, ls, le, right, rs, re = chains
    lgp, rgp = (uleft, v), (uright, v)

    def onward(i: int, start: int, end: int) -> range:
        return range(i + 1, end + 1) if down else range(i - 1, start - 1, -1)

    def beyond(a: F32, b: F32) -> bool:  # a further from the grid line than b
        return a < b if down else a > b

    if not on_left and not on_right:
        return 1, 0, 1, 0
    if not on_left:
        k = _extreme(right, i2, onward(i2, rs, re), lower=True)
        if _intersect_chain(right, rs, re, lgp, vertex):
            return 2, i2, 2, i2
        return (1, 0, 2, i2) if vertex[0] < right[k][0] else (2, k, 2, i2)
    if not on_right:
        k = i1
        if down:
            while k <= le and not left[k][1] < v:
                k += 1
            if k > le:
                return 0, i1, 1, 0
        k = _extreme(left, k, onward(k, ls, le), lower=False)
        if _intersect_chain(left, ls, le, rgp, vertex):
            return 0, i1, 0, i1
        return (0, i1, 1, 0) if vertex[0] > left[k][0] else (0, i1, 0, k)
    if not beyond(left[i1][1], right[i2][1]):
        k = i1
        for i in onward(i1, ls, le):
            if beyond(left[i][1], right[i2][1]):
                break
            if left[i][0] > left[k][0]:
                k = i
        if _intersect_chain(left, ls, le, rgp, right[i2]):
            return 0, i1, 0, i1
        if left[k][0] >= right[i2][0] or left[k][0] >= uright:
            return 0, i1, 0, k
        return 0, i1, 2, i2
    k = i2
    for i in onward(i2, rs, re):
        if beyond(right[i][1], left[i1][1]):
            break
        if right[i][0] < right[k][0]:
            k = i
    if _intersect_chain(right, rs, re, lgp, left[i1]):
        return 2, i2, 2, i2
    if right[k][0] <= left[i1][0] or right[k][0] <= uleft:
        return 2, k, 2, i2
    return 0, i1, 2, i2


def _extreme(chain: list, first: int, others, lower: bool) -> int:
    """The first index of the least (``lower``) or greatest u among ``first`` and others."""
    k = first
    for i in others:
        if (chain[i][0] < chain[k][0]) if lower else (chain[i][0] > chain[k][0]):
            k = i
    return k


# -- the sides (sampleCompLeft, sampleCompRight) ---------------------------------------------


def _side_comp(top, bot, chain, start, end, other, ostart, oend, g: Chain, i1, i2, up, down,
               fan, left: bool) -> None:  # fmt: skip
    """sampleCompLeft (``left``, the chain the left one) and sampleCompRight: the strip
    between the chain and the component's grid boundary, cut where the chain has vertices
    between the first and last grid lines."""
    mid1 = _below_gen(chain, g.v(i1), start, end)
    mid2 = -1
    gmid1 = gmid2 = 0
    if mid1 <= end and i1 < i2 and chain[mid1][1] >= g.v(i2):
        mid2 = _above_gen(chain, g.v(i2), mid1, end)
        if left:
            gmid1 = g.lookfor(chain[mid1][1], i1, i2)
            gmid2 = 1 + g.lookfor(chain[mid2][1], gmid1, i2)
        else:
            gmid1 = i1
            if g.v(i1) != chain[mid1][1]:
                while g.v(gmid1) > chain[mid1][1]:
                    gmid1 += 1
                gmid1 -= 1
            gmid2 = gmid1 + 1
            while gmid2 <= i2 and not g.v(gmid2) <= chain[mid2][1]:
                gmid2 += 1
    own = 0 if left else 2  # a corner on this chain
    if up[0] == own:
        ctop, cstart, oup_end = chain[up[1]], up[1] + 1, -1
    else:
        ctop, cstart, oup_end = top, start, -1 if up[0] == 1 else up[1]
    if down[0] == own:
        cbot, cend, odown_start = chain[down[1]], down[1] - 1, oend + 1
    else:
        cbot, cend, odown_start = bot, end, oend + 1 if down[0] == 1 else down[1]
    if mid2 >= 0:
        _side_region(ctop, chain[mid1], chain, cstart, mid1 - 1, g, i1, gmid1, other, ostart,
                     oup_end, 0, -1, fan, left)  # fmt: skip
        _side_region(chain[mid2], cbot, chain, mid2 + 1, cend, g, gmid2, i2, other, 0, -1,
                     odown_start, oend, fan, left)  # fmt: skip
        _strip_rec(chain, mid1, mid2, g, gmid1, gmid2, fan, left)
    else:
        _side_region(ctop, cbot, chain, cstart, cend, g, i1, i2, other, ostart, oup_end,
                     odown_start, oend, fan, left)  # fmt: skip


def _side_region(top, bot, chain, start, end, g: Chain, gb, ge, other, oub, oue, odb, ode, fan,
                 left: bool) -> None:  # fmt: skip
    """sampleLeftSingleTrimEdgeRegionGen / sampleRightSingleTrimEdgeRegionGen: the grid
    boundary's steps fanned, then the region between the chain part and the boundary (with
    the other chain's parts above and below) triangulated."""
    points = list(other[oub : oue + 1]) if oue >= oub else []
    points.append(g.verts[gb])
    for i in range(gb + 1, ge + 1):
        points.append(g.verts[i])
        g.end_fan(i, fan, left)
    points += other[odb : ode + 1] if ode >= odb else []
    if left:
        _rec_gen(top, bot, chain, start, end, points, 0, len(points) - 1, fan)
    else:
        _rec_gen(top, bot, points, 0, len(points) - 1, chain, start, end, fan)


def _single_region(upper, lower, g: Chain, begin, end, fan, left: bool) -> None:
    """sampleLeftSingleTrimEdgeRegion / sampleRightSingleTrimEdgeRegion."""
    points = [g.verts[begin]]
    for i in range(begin + 1, end + 1):
        points.append(g.verts[i])
        g.end_fan(i, fan, left)
    _mono2(upper, lower, points, 0, end - begin, not left, fan)


def _strip_rec(chain, top_i, bot_i, g: Chain, gs, ge, fan, left: bool) -> None:
    """sampleLeftStripRecF / sampleRightStripRecF, the tail recursion a loop."""
    while True:
        if top_i > bot_i or gs >= ge:
            return
        second = g.v(gs + 1)
        i1 = top_i
        while (chain[i1][1] > second) if left else (chain[i1][1] >= second):
            i1 += 1
            if i1 > bot_i:
                break
        if left:
            if i1 > bot_i or chain[i1][1] < second:
                i1 -= 1
        else:
            i1 -= 1
        _one_grid_step(chain, top_i, i1, g, gs, fan, left)
        if chain[i1][1] == second:
            top_i, gs = i1, gs + 1
            continue
        if i1 >= bot_i:
            return
        lower = chain[i1 + 1]
        i2 = gs + 1
        while (g.v(i2) >= lower[1]) if left else (g.v(i2) > lower[1]):
            i2 += 1
            if i2 > ge:
                break
        i2 -= 1
        _single_region(chain[i1], lower, g, gs + 1, i2, fan, left)
        top_i, gs = i1 + 1, i2


def _one_grid_step(chain, begin, end, g: Chain, gs, fan, left: bool) -> None:
    """sampleLeftOneGridStep / sampleRightOneGridStep: the chain part between two grid v
    lines and the boundary's step between them."""
    vup, vlow = g.v(gs), g.v(gs + 1)
    if not any(vlow < p[1] < vup for p in chain[begin : end + 1]):  # checkMiddle
        g.end_fan(gs + 1, fan, left)
        _mono2(g.verts[gs], g.verts[gs + 1], chain, begin, end, left, fan)
        return
    u = g.grid.u
    inner, upper, lower = g.inner[gs + 1], g.uline[gs], g.uline[gs + 1]
    part = chain[begin : end + 1]
    if left:
        edges = [[(u[i], vup), (u[i - 1], vup)] for i in range(inner, upper, -1)]
        edges += _edges([(u[upper], vup), *part, (u[lower], vlow)])
        edges += [[(u[i], vlow), (u[i + 1], vlow)] for i in range(lower, inner)]
        edges.append([(u[inner], vlow), (u[inner], vup)])
    else:
        edges = [[(u[i], vup), (u[i - 1], vup)] for i in range(upper, inner, -1)]
        edges.append([(u[inner], vup), (u[inner], vlow)])
        edges += [[(u[i], vlow), (u[i + 1], vlow)] for i in range(inner, lower)]
        edges += _edges([(u[lower], vlow), *part[::-1], (u[upper], vup)])
    _mono_opt(edges, fan)


# -- above and below (sampleCompTop, sampleCompBot) ------------------------------------------


def _top_comp(top, left, ls, right, rs, lg: Chain, rg: Chain, i1, up, fan) -> None:
    """sampleCompTop."""
    lw, li, rw, ri = up
    grid = lg.grid
    gv, gl, gr = lg.vline(i1), lg.uline[i1], rg.uline[i1]
    if lw == 1 and rw == 1:
        grid.fan_with_point(gv, gl, gr, top, fan)
    elif lw != 0:
        start, t = (rs, top) if lw == 1 else (li + 1, right[li])
        _top_right_with_grid_line(t, right, start, ri, grid, gv, gl, gr, fan)
    else:
        _top_simple(top, left, ls, right, rs, lg, rg, i1, up, fan)


def _top_right_with_grid_line(top, right, start, end, grid: Grid, gv, gl, gr, fan) -> None:
    """sampleTopRightWithGridLine(Post)."""
    if end < start:
        grid.fan_with_point(gv, gl, gr, top, fan)
        return
    large = end
    while large >= start and not right[large][0] <= grid.u[gr]:
        large -= 1
    small = 0
    if large >= start:
        small = large
        while small > start and not right[small - 1][0] >= right[small][0]:
            small -= 1
    if large < end:
        temp_top = right[large] if large >= start else top
        _rec_gen_opt(temp_top, (grid.u[gr], grid.v[gv]), None, 1, 0, right, large + 1, end, fan)
    if large >= start:
        _strip_of_fan(right, large, small, grid, gv, gl, gr, fan, False, False)
        _mono2(top, (grid.u[gl], grid.v[gv]), right, start, small, False, fan)
    else:
        grid.fan_with_point(gv, gl, gr, top, fan)


def _top_simple(top, left, ls, right, rs, lg: Chain, rg: Chain, i1, up, fan) -> None:
    """sampleCompTopSimple."""
    lw, li, rw, ri = up
    grid = lg.grid
    gv, gl, gr = lg.vline(i1), lg.uline[i1], rg.uline[i1]
    points = [(grid.u[i], grid.v[gv]) for i in range(gr, gl - 1, -1)]
    r_start = rs if lw != 2 else li + 1
    r_end = rs - 1 if rw != 2 else ri
    actual_right = list(right[r_start : r_end + 1]) if r_end >= r_start else []
    actual_right += points
    l_end = ls - 1 if lw != 0 else li
    l_start = ls if rw != 0 else ri + 1
    if lw == 0:
        actual_top = left[ri] if rw == 0 else top
    elif lw == 1:
        actual_top = top
    else:
        actual_top = right[li]
    actual_bot = points[gr - gl]
    n = len(actual_right)
    if left[l_end][1] == actual_bot[1]:
        _top_simple_opt(grid, gv, actual_top, left[l_end], left, l_start, l_end - 1, actual_right,
                        0, n - 1, fan)  # fmt: skip
    else:
        _top_simple_opt(grid, gv, actual_top, actual_bot, left, l_start, l_end, actual_right, 0,
                        n - 2, fan)  # fmt: skip


def _top_simple_opt(grid: Grid, gv, top, bot, inc, ic, ie, dec, dc, de, fan) -> None:
    """sampleCompTopSimpleOpt: the region above a component cut at the grid v lines
    above, where both chains pass below them."""
    while True:
        if gv <= 0 or de < dc or ie < ic or grid.v[gv + 1] >= top[1]:
            _rec_gen_opt(top, bot, inc, ic, ie, dec, dc, de, fan)
            return
        current = grid.v[gv + 1]
        if not (inc[ie][1] <= current and dec[de][1] < current):
            gv += 1
            continue
        i = ie
        while i >= ic and not inc[i][1] > current:
            i -= 1
        i += 1
        j = de
        while j >= dc and not dec[j][1] >= current:
            j -= 1
        j += 1
        if inc[i][1] <= dec[j][1]:
            k = j
            while k <= de and not dec[k][1] < inc[i][1]:
                k += 1
            best = j
            least = F32(abs(F32(inc[i][0] - dec[j][0])))
            for m in range(j + 1, k):
                d = F32(abs(F32(inc[i][0] - dec[m][0])))
                if d <= least:
                    least, best = d, m
            _rec_gen_opt(dec[best], bot, inc, i, ie, dec, best + 1, de, fan)
            bot, ie, de = inc[i], i - 1, best
        else:
            k = i
            while k <= ie and not inc[k][1] <= dec[j][1]:
                k += 1
            best = i
            least = F32(abs(F32(inc[i][0] - dec[j][0])))
            for m in range(i + 1, k):
                d = F32(abs(F32(inc[m][0] - dec[j][0])))
                if d <= least:
                    least, best = d, m
            _rec_gen_opt(inc[best], bot, inc, best + 1, ie, dec, j, de, fan)
            bot, ie, de = dec[j], best, j - 1
        gv += 1


def _bot_comp(bot, left, le, right, re, lg: Chain, rg: Chain, i2, down, fan) -> None:
    """sampleCompBot."""
    lw, li, rw, ri = down
    grid = lg.grid
    gv, gl, gr = lg.vline(i2), lg.uline[i2], rg.uline[i2]
    if lw == 1 and rw == 1:
        grid.fan_with_point(gv, gl, gr, bot, fan)
    elif lw != 0:
        end, b = (re, bot) if lw == 1 else (li - 1, right[li])
        _bot_with_grid_line(b, right, end, ri, grid, gv, gl, gr, fan, False)
    elif rw != 2:
        end, b = (le, bot) if rw == 1 else (ri - 1, left[ri])
        _bot_with_grid_line(b, left, end, li, grid, gv, gl, gr, fan, True)
    else:
        _bot_simple(bot, left, le, right, re, lg, rg, i2, down, fan)


def _bot_with_grid_line(bot, chain, end, corner, grid: Grid, gv, gl, gr, fan, left) -> None:
    """sampleBotLeftWithGridLine(Post) / sampleBotRightWithGridLine(Post)."""
    if end < corner:
        grid.fan_with_point(gv, gl, gr, bot, fan)
        return
    u = grid.u[gl] if left else grid.u[gr]
    passing = corner
    while passing <= end and not ((chain[passing][0] >= u) if left else (chain[passing][0] <= u)):
        passing += 1
    mono = 0
    if passing <= end:
        mono = passing
        while mono < end:
            a, b = chain[mono + 1][0], chain[mono][0]
            if (a <= b) if left else (a >= b):
                break
            mono += 1
    vv = grid.v[gv]
    if passing > corner:
        temp_bot = chain[passing] if passing <= end else bot
        _mono2((grid.u[gl] if left else grid.u[gr], vv), temp_bot, chain, corner, passing - 1,
               left, fan)  # fmt: skip
    if passing > end:
        grid.fan_with_point(gv, gl, gr, bot, fan)
        return
    if left:
        _strip_of_fan(chain, mono, passing, grid, gv, gl, gr, fan, True, True)
        _mono2((grid.u[gr], vv), bot, chain, mono, end, True, fan)
        return
    optimize = not bot[0] <= grid.u[gl] and not any(
        chain[i][0] <= bot[0] for i in range(mono, end + 1)
    )
    if optimize:
        mid = gl
        while grid.u[mid] <= bot[0]:
            mid += 1
            if mid > gr:
                break
        mid -= 1
        grid.fan_with_point(gv, gl, mid, bot, fan)
        _strip_of_fan(chain, mono, passing, grid, gv, mid, gr, fan, True, False)
        _mono2((grid.u[mid], vv), bot, chain, mono, end, False, fan)
    else:
        _strip_of_fan(chain, mono, passing, grid, gv, gl, gr, fan, True, False)
        _mono2((grid.u[gl], vv), bot, chain, mono, end, False, fan)


def _bot_simple(bot, left, le, right, re, lg: Chain, rg: Chain, i2, down, fan) -> None:
    """sampleCompBotSimple."""
    lw, li, rw, ri = down
    grid = lg.grid
    gv, gl, gr = lg.vline(i2), lg.uline[i2], rg.uline[i2]
    points = [(grid.u[i], grid.v[gv]) for i in range(gr, gl - 1, -1)]
    l_end = le if rw != 0 else ri - 1
    l_start = le + 1 if lw != 0 else li
    actual_left = points + (list(left[l_start : l_end + 1]) if l_end >= l_start else [])
    r_start = re + 1 if rw != 2 else ri
    r_end = re if lw != 2 else li - 1
    if rw == 2:
        actual_bot = right[li] if lw == 2 else bot
    elif rw == 1:
        actual_bot = bot
    else:
        actual_bot = left[ri]
    actual_top = points[0]
    n = len(actual_left)
    if right[r_start][1] == actual_top[1]:
        _rec_gen_opt(right[r_start], actual_bot, actual_left, 0, n - 1, right, r_start + 1, r_end,
                     fan)  # fmt: skip
    else:
        _rec_gen_opt(actual_top, actual_bot, actual_left, 1, n - 1, right, r_start, r_end, fan)
