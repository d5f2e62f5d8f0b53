"""``OpenGL.version``: the PyOpenGL version glemu stands in for.

4.0.0, what ``pip install PyOpenGL`` gives a new user today: where PyOpenGL 4.0 and 3.1
differ in what a program can see, glemu behaves as 4.0 (the flags it reads from
``PYOPENGL_*`` variables, ``OpenGL.dispatch``), so a program checking the version sees the
generation whose conventions it gets.
"""

__version__ = "4.0.0"
