#! /usr/bin/env python
#
# Load a texture from an image file and map it to a quad.
#
# Copyright (C) 2007  "Peter Roesch" <Peter.Roesch@fh-augsburg.de>
#
# This code is licensed under the PyOpenGL License.
# Details are given in the file license.txt included in this distribution.

from __future__ import absolute_import
from __future__ import print_function
import sys
import array
from PIL import Image
import random
from six.moves import range

try:
    from OpenGL.GLUT import *
    from OpenGL.GL import *
    from OpenGL.GLU import *
except:
    print(""" Error PyOpenGL not installed properly !!""")
    sys.exit()


def image_as_bytes(im, *args, **named):
    return (
        im.tobytes(*args, **named)
        if hasattr(im, "tobytes")
        else im.tostring(*args, **named)
    )


class Texture(object):
    """Texture either loaded from a file or initialised with random colors."""

    def __init__(self):
        self.xSize, self.ySize = 0, 0
        self.rawRefence = None


class RandomTexture(Texture):
    """Image with random RGB values."""

    def __init__(self, xSizeP, ySizeP):
        self.xSize, self.ySize = xSizeP, ySizeP
        tmpList = [random.randint(0, 255) for i in range(3 * self.xSize * self.ySize)]
        self.textureArray = array.array("B", tmpList)
        self.rawReference = image_as_bytes(self.textureArray)


class FileTexture(Texture):
    """Texture loaded from a file."""

    def __init__(self, fileName):
        im = Image.open(fileName)
        self.xSize = im.size[0]
        self.ySize = im.size[1]
        self.rawReference = im.tobytes("raw", "RGB", 0, -1)


def display():
    """Glut display function."""
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    glColor3f(1, 1, 1)
    glBegin(GL_QUADS)
    glTexCoord2f(0, 1)
    glVertex3f(-0.5, 0.5, 0)
    glTexCoord2f(0, 0)
    glVertex3f(-0.5, -0.5, 0)
    glTexCoord2f(1, 0)
    glVertex3f(0.5, -0.5, 0)
    glTexCoord2f(1, 1)
    glVertex3f(0.5, 0.5, 0)
    glEnd()
    glutSwapBuffers()


def init(fileName):
    """Glut init function."""
    try:
        texture = FileTexture(fileName)
    except:
        print("could not open ", fileName, "; using random texture")
        texture = RandomTexture(256, 256)
    glClearColor(0, 0, 0, 0)
    glShadeModel(GL_SMOOTH)
    glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_REPEAT)
    glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_REPEAT)
    glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR)
    glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR)
    glTexImage2D(
        GL_TEXTURE_2D,
        0,
        3,
        texture.xSize,
        texture.ySize,
        0,
        GL_RGB,
        GL_UNSIGNED_BYTE,
        texture.rawReference,
    )
    glEnable(GL_TEXTURE_2D)


glutInit(sys.argv)
glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB)
glutInitWindowSize(250, 250)
glutInitWindowPosition(100, 100)
glutCreateWindow(sys.argv[0])
if len(sys.argv) > 1:
    init(sys.argv[1])
else:
    init(None)
glutDisplayFunc(display)
glutMainLoop()
