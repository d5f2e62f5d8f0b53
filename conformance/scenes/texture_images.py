"""Texture images made in code (numpy, seeded), and the few calls the texturing scenes share."""

import numpy as np
from OpenGL.GL import *

# Distinct colors for the levels of a mipmap, level 0 first (RGBA bytes).
LEVEL_COLORS = [
    (255, 255, 255, 255),
    (255, 40, 40, 255),
    (40, 220, 40, 255),
    (60, 60, 255, 255),
    (255, 220, 0, 255),
    (0, 220, 220, 255),
    (220, 0, 220, 255),
    (128, 128, 128, 255),
    (255, 128, 0, 255),
]


def checkerboard(width, height, squares, first=(255, 255, 255, 255), second=(40, 40, 160, 255)):
    """An RGBA image (height, width, 4) of ``squares`` x ``squares`` squares (one square at
    the least), ``first`` in the corner of row 0, column 0."""
    rows = np.arange(height)[:, None] * squares // height
    columns = np.arange(width)[None, :] * squares // width
    odd = (rows + columns) % 2 == 1
    return np.where(odd[..., None], np.uint8(second), np.uint8(first)).astype(np.uint8)


def random_image(width, height, channels, seed):
    """Seeded random bytes (height, width, channels)."""
    return np.random.default_rng(seed).integers(0, 256, (height, width, channels), np.uint8)


def gradient(width, height):
    """RGBA: red grows along s, green along t, blue and alpha fall along s."""
    s = np.linspace(0, 255, width)[None, :].repeat(height, 0)
    t = np.linspace(0, 255, height)[:, None].repeat(width, 1)
    return np.stack([s, t, 255 - s, 255 - s / 2], axis=-1).round().astype(np.uint8)


def set_image(image, filters=(GL_NEAREST, GL_NEAREST), internal=GL_RGBA, fmt=GL_RGBA):
    """Level 0 of the bound 2D texture: ``image`` (height, width[, channels]) of bytes in
    the client format ``fmt``, stored as ``internal``; the minification and magnification
    filters ``filters``."""
    height, width = image.shape[:2]
    glTexImage2D(GL_TEXTURE_2D, 0, internal, width, height, 0, fmt, GL_UNSIGNED_BYTE, image)
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, filters[0])
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, filters[1])


# An image's client format by its channels.
_CLIENT_FORMATS = {1: GL_LUMINANCE, 2: GL_LUMINANCE_ALPHA, 3: GL_RGB, 4: GL_RGBA}


def unit_texture(
    unit, image, filters=(GL_NEAREST, GL_NEAREST), mode=GL_MODULATE, internal=GL_RGBA, mipmaps=False
):
    """Make texture unit ``unit`` active, with a 2D texture of its own (named unit + 1)
    holding ``image`` (bytes (height, width[, channels])) stored as ``internal``, its
    ``filters``, generated mipmaps with ``mipmaps``, environment ``mode``; enabled."""
    glActiveTexture(GL_TEXTURE0 + unit)
    glBindTexture(GL_TEXTURE_2D, unit + 1)
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1)
    glTexParameteri(GL_TEXTURE_2D, GL_GENERATE_MIPMAP, GL_TRUE if mipmaps else GL_FALSE)
    fmt = _CLIENT_FORMATS[1 if image.ndim == 2 else image.shape[2]]
    set_image(image, filters, internal, fmt)
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, mode)
    glEnable(GL_TEXTURE_2D)


def new_texture(image, filters=(GL_NEAREST, GL_NEAREST), wrap=GL_REPEAT, internal=GL_RGBA):
    """A new 2D texture object, bound, holding the RGBA ``image`` as level 0."""
    name = glGenTextures(1)
    glBindTexture(GL_TEXTURE_2D, name)
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1)
    set_image(image, filters, internal)
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, wrap)
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, wrap)
    return name


def wrap_cells(wraps, cell):
    """Set each pair of ``wraps`` as the bound 2D texture's wrap modes on s and t, in a grid
    of ``cell``-sided viewports (s's mode by column, t's by row), yielding column and row."""
    for row, wrap_t in enumerate(wraps):
        for column, wrap_s in enumerate(wraps):
            glViewport(cell * column, cell * row, cell, cell)
            glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, wrap_s)
            glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, wrap_t)
            yield column, row


def colored_mipmaps(size, checks=True):
    """Upload every level of a ``size`` x ``size`` mipmap by hand into the bound 2D texture,
    each level in its own color of LEVEL_COLORS (checkered with a darker shade of it when
    ``checks``, so that filtering shows)."""
    level = 0
    while size >= 1:
        color = np.array(LEVEL_COLORS[level % len(LEVEL_COLORS)], np.uint8)
        dark = (color * np.array([0.5, 0.5, 0.5, 1])).astype(np.uint8)
        image = checkerboard(size, size, min(size, 4), color, dark if checks else color)
        glTexImage2D(GL_TEXTURE_2D, level, GL_RGBA, size, size, 0, GL_RGBA, GL_UNSIGNED_BYTE, image)
        size //= 2
        level += 1


def box_filtered_mipmaps(image):
    """Upload every level of a mipmap by hand into the bound 2D texture: level 0 the square
    RGBA ``image``, each next level the rounded mean of 2x2 texels of the one before."""
    image = image.astype(np.float32)
    level = 0
    while True:
        size = image.shape[0]
        pixels = image.round().astype(np.uint8)
        glTexImage2D(
            GL_TEXTURE_2D, level, GL_RGBA, size, size, 0, GL_RGBA, GL_UNSIGNED_BYTE, pixels
        )
        if size == 1:
            break
        image = (image[0::2, 0::2] + image[1::2, 0::2] + image[0::2, 1::2] + image[1::2, 1::2]) / 4
        level += 1


def textured_square(s0=0.0, t0=0.0, s1=1.0, t1=1.0, z=0.0, colors=None):
    """The square [-1, 1]^2 at depth z, counter-clockwise from (-1, -1), s from s0 to s1 left
    to right, t from t0 to t1 bottom to top; each corner in its RGBA color of ``colors``
    (four) if given."""
    glBegin(GL_QUADS)
    corners = [(-1, -1, s0, t0), (1, -1, s1, t0), (1, 1, s1, t1), (-1, 1, s0, t1)]
    for k, (x, y, s, t) in enumerate(corners):
        if colors:
            glColor4f(*colors[k])
        glTexCoord2f(s, t)
        glVertex3f(x, y, z)
    glEnd()


def floor(repeats, near=1.0, far=-40.0, half_width=4.0):
    """A ground quad y = -1 from z = near to z = far, its texture repeated ``repeats``
    times across, and as often per its width along its depth."""
    depth = repeats * (near - far) / (2 * half_width)
    glBegin(GL_QUADS)
    glTexCoord2f(0, 0)
    glVertex3f(-half_width, -1, near)
    glTexCoord2f(repeats, 0)
    glVertex3f(half_width, -1, near)
    glTexCoord2f(repeats, depth)
    glVertex3f(half_width, -1, far)
    glTexCoord2f(0, depth)
    glVertex3f(-half_width, -1, far)
    glEnd()


def begin_frame(clear_color, env=None, depth=False, texture=GL_TEXTURE_2D):
    """Clear the window to ``clear_color`` (and the depth buffer, with the depth test
    enabled, when ``depth``), enable ``texture``'s target unless it is None, set the
    environment mode ``env`` if given, and unpack client images byte-aligned."""
    glClearColor(*clear_color)
    glClear(GL_COLOR_BUFFER_BIT | (GL_DEPTH_BUFFER_BIT if depth else 0))
    if depth:
        glEnable(GL_DEPTH_TEST)
    if texture is not None:
        glEnable(texture)
    if env is not None:
        glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, env)
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1)


def cell_viewport(k, columns, cell):
    """The viewport of the ``k``-th ``cell``-sided cell of a grid ``columns`` wide, filled
    row by row from the bottom left."""
    glViewport(cell * (k % columns), cell * (k // columns), cell, cell)
