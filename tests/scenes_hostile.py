"""Hostile geometry: non-finite and enormous coordinates, degenerate triangles, w near
and below zero. Each scene is drawn by glemu and by Mesa; glemu must not crash, hang or
write out of bounds, and must draw what Mesa draws."""

from __future__ import annotations

from scenekit import scene_registry

SCENES, scene = scene_registry(48, 48)

INF = float("inf")
NAN = float("nan")


def _triangles(gl, vertices, colors=((1, 0, 0), (0, 1, 0), (0, 0, 1))):
    gl.glClearColor(0.1, 0.1, 0.1, 1)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)
    gl.glBegin(gl.GL_TRIANGLES)
    for i, vertex in enumerate(vertices):
        gl.glColor3f(*colors[i % 3])
        gl.glVertex4f(*vertex)
    gl.glEnd()


# A well-behaved triangle drawn after the hostile ones, so the scene is never empty.
_WITNESS = [(-0.5, -0.5, 0, 1), (0.5, -0.5, 0, 1), (0, 0.5, 0, 1)]


@scene()
def nan_coordinates(gl):
    _triangles(
        gl,
        [
            (NAN, 0, 0, 1),
            (1, -1, 0, 1),
            (0, 1, 0, 1),
            (-1, -1, NAN, 1),
            (1, -1, 0, 1),
            (0, 1, 0, 1),
            (-1, -1, 0, NAN),
            (1, -1, 0, 1),
            (0, 1, 0, 1),
        ]
        + _WITNESS,
    )


@scene()
def infinite_coordinates(gl):
    _triangles(
        gl,
        [
            (INF, 0, 0, 1),
            (1, -1, 0, 1),
            (0, 1, 0, 1),
            (-INF, -INF, 0, 1),
            (1, -1, 0, 1),
            (0, 1, 0, 1),
            (0, 0, 0, INF),
            (1, -1, 0, 1),
            (0, 1, 0, 1),
        ]
        + _WITNESS,
    )


@scene()
def huge_coordinates(gl):
    _triangles(
        gl,
        [
            (-1e30, -1e30, 0, 1),
            (1e30, -1e30, 0, 1),
            (0, 1e30, 0, 1),
            (1e30, 1e30, 0, 1),
            (-0.3, 0.2, 0, 1),
            (0.4, 0.6, 0, 1),
            (3e38, 0, 0, 1),
            (0, 3e38, 0, 1),
            (-0.9, -0.9, 0, 1),
        ],
    )


@scene()
def tiny_and_degenerate(gl):
    _triangles(
        gl,
        [
            (0.1, 0.1, 0, 1),
            (0.1, 0.1, 0, 1),
            (0.1, 0.1, 0, 1),  # a point
            (-0.9, -0.9, 0, 1),
            (0, 0, 0, 1),
            (0.9, 0.9, 0, 1),  # collinear
            (0.2, -0.8, 0, 1),
            (0.2 + 1e-7, -0.8, 0, 1),
            (0.2, -0.8 + 1e-7, 0, 1),
            (-0.8, 0.5, 0, 1),
            (0.8, 0.5, 0, 1),
            (0.8, 0.5 + 1e-4, 0, 1),
        ]
        + _WITNESS,
    )


@scene()
def w_near_and_below_zero(gl):
    _triangles(
        gl,
        [
            (0, 0, 0, 0),
            (1, -1, 0, 1),
            (0, 1, 0, 1),
            (0.5, 0.5, 0, -1),
            (-1, -1, 0, 1),
            (0, 1, 0, 1),
            (-0.5, -0.5, 0, 1e-30),
            (0.6, -0.4, 0, 1e-30),
            (0.1, 0.7, 0, 1e-30),
            (-2, -2, -2, -1),
            (2, -2, -2, -1),
            (0, 2, -2, -1),
        ]
        + _WITNESS,
    )


@scene()
def zero_viewport(gl):
    gl.glViewport(10, 10, 0, 0)
    _triangles(gl, _WITNESS)
    gl.glViewport(0, 0, 48, 0)
    _triangles(gl, _WITNESS)


@scene()
def viewport_far_outside(gl):
    gl.glViewport(-30000, -30000, 16384, 16384)
    _triangles(gl, [(-1, -1, 0, 1), (1, -1, 0, 1), (1, 1, 0, 1)])
    gl.glViewport(20, 20, 16384, 16384)
    gl.glBegin(gl.GL_TRIANGLES)
    gl.glVertex2f(-1, -1)
    gl.glVertex2f(1, -1)
    gl.glVertex2f(-1, 1)
    gl.glEnd()
