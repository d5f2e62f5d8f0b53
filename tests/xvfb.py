"""The tests' virtual X display: :mod:`glemu.xvfb`, which ``glemu conform`` uses too."""

from glemu.xvfb import SCREEN, Xvfb

__all__ = ["SCREEN", "Xvfb"]
