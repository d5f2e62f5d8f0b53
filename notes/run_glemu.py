import sys
sys.path.insert(0, sys.argv[2] if len(sys.argv) > 2 else "/work/wt/textures")
import numpy as np
import glemu
from glemu import GL
W = H = int(__import__("os").environ.get("SIZE", "32"))
ctx = glemu.Context(W, H); ctx.make_current()
def rgba():
    return np.frombuffer(GL.glReadPixels(0, 0, W, H, GL.GL_RGBA, GL.GL_UNSIGNED_BYTE), np.uint8).reshape(H, W, 4)
import os
exec(open(sys.argv[1]).read(), {"GL": GL, "W": W, "H": H, "rgba": rgba, "np": np, "OUT": os.environ.get("OUT", "/tmp/out.npy")})
