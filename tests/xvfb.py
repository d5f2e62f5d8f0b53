"""The tests' virtual X display: :mod:`glemu.reference.xvfb`, which ``glemu conform`` uses too."""

from glemu.reference.xvfb import SCREEN, Xvfb

__all__ = ["SCREEN", "Xvfb"]
