"""glemu's version, which GL_VERSION names too."""

__version__ = "0.1.0"
