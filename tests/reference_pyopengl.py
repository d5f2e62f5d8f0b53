"""Which PyOpenGL the Mesa worker runs: the suite runs under 4.0 (CI) and 3.1.10
(tools/test_pyopengl31.sh), and glemu does as 4.0 does where they differ."""

from __future__ import annotations


def version(gl) -> str:
    """The worker's PyOpenGL version (run there: ``mesa.run("reference_pyopengl:version")``)."""
    import OpenGL

    return OpenGL.__version__


def is_3(mesa) -> bool:
    """Whether the Mesa worker's PyOpenGL is a 3.x."""
    return mesa.run("reference_pyopengl:version").startswith("3.")
