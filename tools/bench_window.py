"""What showing a frame in a ``glemu run --window`` window costs, at 640 x 480 by default.

    python3 tools/bench_window.py [--size 640x480] [--frames 200]

Draws the frames of a lit teapot offscreen, then the same frames each shown in a desktop
window (glemu.GLUT's Tk window: Pillow's ImageTk copy, then Tk's event processing, which
puts it on screen), and prints the milliseconds per frame of both and the difference (which
includes the X server's work, on the same cores as the renderer's threads), then what the
showing itself takes in glemu's process; then the ways of putting a frame into a Tk photo
image that were weighed (Pillow's ImageTk, and Tk's own PPM reader through ``data=`` and
``put``), each alone. Without a DISPLAY it starts
an Xvfb (Debian's xvfb). Run it on an idle machine: it times wall clock.
"""

from __future__ import annotations

import argparse
import os
import statistics
import sys
import time
from contextlib import ExitStack
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

import numpy as np  # noqa: E402

import glemu  # noqa: E402
from glemu import GL, GLUT  # noqa: E402


def draw(angle: float) -> None:
    GL.glClear(GL.GL_COLOR_BUFFER_BIT | GL.GL_DEPTH_BUFFER_BIT)
    GL.glLoadIdentity()
    GL.glRotatef(angle, 0.3, 1.0, 0.0)
    GLUT.glutSolidTeapot(0.5)


def per_frame(frames: int, step) -> float:
    """Milliseconds per call of ``step(i)``: the median of five runs of ``frames`` calls."""
    runs = []
    for _ in range(5):
        start = time.perf_counter()
        for i in range(frames):
            step(i)
        runs.append((time.perf_counter() - start) * 1000.0 / frames)
    return statistics.median(runs)


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--size", default="640x480")
    parser.add_argument("--frames", type=int, default=200)
    args = parser.parse_args()
    width, height = (int(v) for v in args.size.split("x"))
    with ExitStack() as stack:
        if not os.environ.get("DISPLAY"):
            from glemu.reference.xvfb import Xvfb

            os.environ["DISPLAY"] = stack.enter_context(Xvfb()).display
        desktop = GLUT.open_desktop()
        GLUT.glutInit()  # for the teapot
        context = glemu.Context(width, height, double_buffer=True)
        GL.glEnable(GL.GL_LIGHTING)
        GL.glEnable(GL.GL_LIGHT0)
        GL.glEnable(GL.GL_DEPTH_TEST)
        desktop.open(1, "bench", (0, 0, width, height), placed=True)
        desktop.pump(50)

        def offscreen(i: int) -> None:
            draw(i)
            context.shown()  # every batch drawn

        def shown(i: int) -> None:
            draw(i)
            desktop.show(1, context.shown())
            desktop.pump()

        offscreen(0), shown(0)  # compiled and the window mapped
        alone = per_frame(args.frames, offscreen)
        with_window = per_frame(args.frames, shown)
        parts: dict[str, list[float]] = {"copy into Tk": [], "Tk's events and redraw": []}
        for i in range(args.frames):
            offscreen(i)  # drawn (the waiting batches too)
            start = time.perf_counter()
            desktop.show(1, context.shown())
            copied = time.perf_counter()
            desktop.pump()
            parts["copy into Tk"].append(copied - start)
            parts["Tk's events and redraw"].append(time.perf_counter() - copied)
        print(f"{width}x{height}, {args.frames} frames, median of 5 runs")
        print(f"  offscreen        {alone:7.2f} ms/frame")
        print(f"  in the window    {with_window:7.2f} ms/frame")
        print(f"  difference       {with_window - alone:7.2f} ms (the X server's work included)")
        for name, times in parts.items():
            print(f"    {name:24s} {statistics.median(times) * 1000:6.2f} ms (median)")

        frame = context.shown()
        label = desktop.surfaces[1].label
        import tkinter

        photo = tkinter.PhotoImage(width=width, height=height)
        header = f"P6 {width} {height} 255 ".encode()

        def ppm_data(i: int) -> None:
            photo.configure(data=header + np.ascontiguousarray(frame[:, :, :3]).tobytes())

        def ppm_put(i: int) -> None:
            photo.put(header + np.ascontiguousarray(frame[:, :, :3]).tobytes())

        print("  into a Tk photo image, alone:")
        pillow = per_frame(20, lambda i: desktop.show(1, frame))
        print(f"    Pillow ImageTk (used)  {pillow:6.2f} ms")
        label.configure(image=photo)
        print(f"    Tk PPM, data=          {per_frame(20, ppm_data):6.2f} ms")
        print(f"    Tk PPM, put            {per_frame(20, ppm_put):6.2f} ms")
        desktop.destroy()
    return 0


if __name__ == "__main__":
    sys.exit(main())
