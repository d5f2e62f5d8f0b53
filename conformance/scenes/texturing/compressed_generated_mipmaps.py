"""GL_GENERATE_MIPMAP of a GL_COMPRESSED_RGBA texture, minified; a glCopyTexImage2D into DXT1."""

from OpenGL.GL import *
from OpenGL.GL.EXT.texture_compression_s3tc import GL_COMPRESSED_RGB_S3TC_DXT1_EXT

from texture_images import begin_frame, gradient, random_image, textured_square

WIDTH, HEIGHT = 192, 96


def draw():
    begin_frame((0.1, 0.1, 0.3, 1), GL_REPLACE)
    image = gradient(64, 64)
    image[16:48, 16:48] = random_image(32, 32, 4, seed=8)
    glTexParameteri(GL_TEXTURE_2D, GL_GENERATE_MIPMAP, GL_TRUE)
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAX_LEVEL, 3)  # (narrower levels vary in Mesa)
    glTexImage2D(GL_TEXTURE_2D, 0, GL_COMPRESSED_RGBA, 64, 64, 0, GL_RGBA, GL_UNSIGNED_BYTE, image)
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR)
    glMatrixMode(GL_PROJECTION)
    glFrustum(-1, 1, -1, 1, 1, 20)
    glMatrixMode(GL_MODELVIEW)
    glViewport(0, 0, 96, 96)
    glBegin(GL_QUADS)
    for s, t, x, z in ((0, 0, -1, -1.2), (4, 0, 1, -1.2), (4, 6, 1, -16), (0, 6, -1, -16)):
        glTexCoord2f(s, t)
        glVertex3f(x * 2, -1, z)
    glEnd()
    # The picture drawn so far, copied into a DXT1 texture and drawn magnified.
    glBindTexture(GL_TEXTURE_2D, 2)
    glCopyTexImage2D(GL_TEXTURE_2D, 0, GL_COMPRESSED_RGB_S3TC_DXT1_EXT, 24, 8, 48, 32, 0)
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    glMatrixMode(GL_MODELVIEW)
    glViewport(96, 0, 96, 96)
    textured_square()
