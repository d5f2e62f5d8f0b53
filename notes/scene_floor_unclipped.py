G = GL
import numpy as np, os
mode = os.environ.get("ENV", "MODULATE"); fmt = os.environ.get("FMT", "RGBA"); mf = os.environ.get("MIN", "LINEAR_MIPMAP_LINEAR"); wrap = os.environ.get("WRAP", "REPEAT")
rng = np.random.default_rng(5)
G.glBindTexture(G.GL_TEXTURE_2D, 3)
size = 32; level = 0
while size >= 1:
    img = rng.integers(0, 256, (size, size, 4), dtype=np.uint8)
    G.glTexImage2D(G.GL_TEXTURE_2D, level, getattr(G, "GL_" + fmt), size, size, 0, G.GL_RGBA, G.GL_UNSIGNED_BYTE, img)
    size //= 2; level += 1
G.glTexParameteri(G.GL_TEXTURE_2D, G.GL_TEXTURE_MIN_FILTER, getattr(G, "GL_" + mf))
G.glTexParameteri(G.GL_TEXTURE_2D, G.GL_TEXTURE_WRAP_S, getattr(G, "GL_" + wrap))
G.glTexParameteri(G.GL_TEXTURE_2D, G.GL_TEXTURE_WRAP_T, getattr(G, "GL_" + wrap))
G.glTexParameterfv(G.GL_TEXTURE_2D, G.GL_TEXTURE_BORDER_COLOR, (0.2, 0.9, 0.4, 0.7))
G.glEnable(G.GL_TEXTURE_2D)
G.glTexEnvi(G.GL_TEXTURE_ENV, G.GL_TEXTURE_ENV_MODE, getattr(G, "GL_" + mode))
G.glTexEnvfv(G.GL_TEXTURE_ENV, G.GL_TEXTURE_ENV_COLOR, (0.3, 0.6, 0.9, 0.5))
G.glClearColor(0.1, 0.1, 0.2, 1); G.glClear(G.GL_COLOR_BUFFER_BIT | G.GL_DEPTH_BUFFER_BIT)
G.glEnable(G.GL_DEPTH_TEST)
G.glMatrixMode(G.GL_PROJECTION); G.glLoadIdentity(); G.glFrustum(-1, 1, -0.75, 0.75, 1, 40)
G.glMatrixMode(G.GL_MODELVIEW); G.glLoadIdentity(); pass
G.glShadeModel(G.GL_SMOOTH)
G.glBegin(G.GL_QUADS)
for (s, t), (x, z), c in zip(((-2, -2), (6, -2), (6, 30), (-2, 30)), ((-1, -1.5), (1, -1.5), (1, -36), (-1, -36)), ((1, 0.5, 0.2, 0.9), (0.2, 1, 0.5, 0.6), (0.4, 0.4, 1, 1), (1, 1, 1, 0.3))):
    G.glColor4f(*c); G.glTexCoord2f(s, t); G.glVertex3f(x, -1.0, z)
G.glEnd()
G.glMatrixMode(G.GL_TEXTURE); G.glLoadIdentity(); G.glRotatef(30, 0, 0, 1); G.glScalef(2, 1, 1)
G.glMatrixMode(G.GL_MODELVIEW); G.glLoadIdentity()
G.glBegin(G.GL_TRIANGLES)
G.glColor3f(1, 1, 1)
G.glTexCoord4f(0, 0, 0, 1); G.glVertex3f(-0.6, 0.1, -2)
G.glTexCoord4f(2, 0, 0, 2); G.glVertex3f(0.5, 0.2, -2.5)
G.glTexCoord4f(0.5, 1.5, 0, 1.5); G.glVertex3f(0, 0.7, -2)
G.glEnd()
np.save(OUT, rgba())
