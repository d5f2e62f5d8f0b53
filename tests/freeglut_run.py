"""Run a program under real PyOpenGL + freeglut (on Mesa) and save one frame: the reference
``glemu run`` is compared with.

    DISPLAY=... python3 tests/freeglut_run.py OUT.png FRAME PROGRAM.py [ARGS...]

The frame is read from the buffer being finished when the FRAME-th frame ends, exactly as
``glemu run`` counts frames: the back buffer at ``glutSwapBuffers`` in a double-buffered
window, the front one at ``glFlush``/``glFinish`` in a single-buffered one. The process then
exits at once (status 0); the renderer it drew with goes to stderr.
"""

from __future__ import annotations

import os
import runpy
import sys
from pathlib import Path

import numpy as np
import OpenGL.GL as gl
import OpenGL.GLUT as glut
from PIL import Image


def main() -> None:
    out, wanted, program, *args = sys.argv[1:]
    wanted = int(wanted)
    count = 0

    def capture(buffer: int) -> None:
        width = glut.glutGet(glut.GLUT_WINDOW_WIDTH)
        height = glut.glutGet(glut.GLUT_WINDOW_HEIGHT)
        gl.glReadBuffer(buffer)
        gl.glPixelStorei(gl.GL_PACK_ALIGNMENT, 1)
        data = gl.glReadPixels(0, 0, width, height, gl.GL_RGB, gl.GL_UNSIGNED_BYTE)
        image = np.frombuffer(data, np.uint8).reshape(height, width, 3)[::-1]
        Image.fromarray(image).save(out)
        renderer = gl.glGetString(gl.GL_RENDERER).decode()
        print(f"freeglut frame {wanted} by {renderer}", file=sys.stderr)
        sys.stderr.flush()
        os._exit(0)

    def frame_ended(buffer: int) -> None:
        nonlocal count
        count += 1
        if count == wanted:
            capture(buffer)

    swap = glut.glutSwapBuffers

    def glutSwapBuffers() -> None:  # noqa: N802
        if glut.glutGet(glut.GLUT_WINDOW_DOUBLEBUFFER):
            frame_ended(gl.GL_BACK)
        swap()

    def at_flush(command):
        def flushed() -> None:
            command()
            if not glut.glutGet(glut.GLUT_WINDOW_DOUBLEBUFFER):
                frame_ended(gl.GL_FRONT)

        return flushed

    glut.glutSwapBuffers = glutSwapBuffers
    gl.glFlush, gl.glFinish = at_flush(gl.glFlush), at_flush(gl.glFinish)
    sys.argv = [program, *args]
    sys.path.insert(0, str(Path(program).resolve().parent))
    runpy.run_path(program, run_name="__main__")
    print(f"the program ended before frame {wanted}", file=sys.stderr)
    sys.exit(1)


if __name__ == "__main__":
    main()
