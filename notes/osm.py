"""Tiny OSMesa harness: python3 osm.py script.py [accum_bits]; script defines run(gl, W, H) using GL; read via rgba()."""
import os, sys
os.environ["PYOPENGL_PLATFORM"] = "osmesa"
import numpy as np
from OpenGL import GL, arrays
from OpenGL import osmesa
W = H = int(os.environ.get("SIZE", "32"))
accum = int(sys.argv[2]) if len(sys.argv) > 2 else 0
ctx = osmesa.OSMesaCreateContextExt(osmesa.OSMESA_RGBA, 24, 8, accum, None)
buf = arrays.GLubyteArray.zeros((H, W, 4))
assert osmesa.OSMesaMakeCurrent(ctx, buf, GL.GL_UNSIGNED_BYTE, W, H)
GL.glViewport(0, 0, W, H)
def rgba():
    return np.frombuffer(GL.glReadPixels(0, 0, W, H, GL.GL_RGBA, GL.GL_UNSIGNED_BYTE), np.uint8).reshape(H, W, 4)
g = {"GL": GL, "W": W, "H": H, "rgba": rgba, "np": np, "OUT": os.environ.get("OUT", "/tmp/out.npy")}
exec(open(sys.argv[1]).read(), g)
