"""PyOpenGL's module tree under glemu: each module programs import resolves and holds what
the real PyOpenGL's does, the star imports bind the modules PyOpenGL's leak (sys, os,
ctypes, ...), the OpenGL package's flags are read and carried as PyOpenGL 4.0 reads them,
and small legacy programs that rely on these conventions draw what PyOpenGL + freeglut
draws on Mesa.

glemu.install() replaces entries of sys.modules, so everything runs in subprocesses: the
real PyOpenGL in one (tests/pyopengl_tree.py describes its modules), glemu's in another.
"""

from __future__ import annotations

import json
import os
import subprocess
import sys
from pathlib import Path

import pytest
from test_run import PROGRAMS, TIMEOUT, compare_with_freeglut, display  # noqa: F401 - a fixture

HERE = Path(__file__).resolve().parent


def _env(**extra: str) -> dict[str, str]:
    env = {k: v for k, v in os.environ.items() if not k.startswith("PYOPENGL_")}
    return {**env, **extra}


def tree(mode: str, request: list, tmp_path: Path) -> list:
    """tests/pyopengl_tree.py's descriptions, under the real PyOpenGL or under glemu."""
    path = tmp_path / f"request-{mode}.json"
    path.write_text(json.dumps(request))
    done = subprocess.run(
        [sys.executable, str(HERE / "pyopengl_tree.py"), mode, str(path)],
        env=_env(),
        capture_output=True,
        text=True,
        timeout=TIMEOUT,
    )
    assert done.returncode == 0, done.stderr
    return json.loads(done.stdout)


def python(code: str, installed: bool = True, **env: str) -> subprocess.CompletedProcess:
    """Run code in a fresh interpreter, after glemu.install() when ``installed``."""
    prologue = "import glemu\nglemu.install()\n" if installed else ""
    return subprocess.run(
        [sys.executable, "-c", prologue + code],
        env=_env(**env),
        capture_output=True,
        text=True,
        timeout=TIMEOUT,
    )


def result_of(code: str, installed: bool = True, **env: str):
    """The value the code leaves in ``result``, passed back as JSON."""
    done = python(f"{code}\nimport json\nprint(json.dumps(result))", installed, **env)
    assert done.returncode == 0, done.stderr
    return json.loads(done.stdout.splitlines()[-1])


@pytest.fixture(scope="session")  # once, whatever the order (conftest.py)
def real_version() -> str:
    return result_of("import OpenGL\nresult = OpenGL.__version__", installed=False)


# -- the modules resolve and hold PyOpenGL's names --------------------------------------

# Modules compared name by name: every public name of the real module that is data (a
# number, a ctypes type, a table, a class) or a module is in glemu's, described alike;
# an entry point need only be there and be callable. Names of the real module glemu leaves
# out are listed with why.
MODULES = {
    "OpenGL.constants": set(),
    "OpenGL.raw.GL._types": set(),
    "OpenGL._bytes": set(),
    "OpenGL.version": set(),
    "OpenGL.GLE": {"arrays", "exceptional", "raw", "wrapper"},  # PyOpenGL's own machinery
    "OpenGL.error": {  # 4.0's glBegin bookkeeping, and GLUT's error under another check
        "end_abandoned_block",
        "inside_begin_block",
        "note_lookup_inside_block",
        "take_lookup_inside_block",
        "logging",
        "platform",
        "acceleratesupport",
    },
    "OpenGL.extensions": {"LateBind", "VERSION_EXTENSIONS", "logging", "re", "root", "sys"},
    "OpenGL.dispatch": {"AUDIT_INTERVAL", "Callable", "Optional", "ctypes", "threading"}
    | {"offer_on_first_check", "as_8_bit"},  # the checker's hook and its import
    "OpenGL.GL.shaders": {"Any", "Sequence", "Union", "log", "logging", "GL", "base", "found"},
}
# the loop variables and the ARB modules PyOpenGL's shaders module leaves in its namespace
MODULES["OpenGL.GL.shaders"] |= {"module", "name", "suffix", "get_program_binary"} | {
    "shader_objects",
    "fragment_shader",
    "vertex_shader",
    "vertex_program",
    "geometry_shader4",
    "separate_shader_objects",
}
# Of the ArrayDatatype helpers, the ones glemu has (its arrays are numpy arrays).
ARRAY_NAMES = {
    "ArrayDatatype",
    "GL_CONSTANT_TO_ARRAY_TYPE",
    "buffer_offset",
    *(f"GL{kind}Array" for kind in ("float", "double", "byte", "ubyte", "short", "ushort")),
    *(f"GL{kind}Array" for kind in ("int", "uint", "enum", "sizei", "boolean", "char")),
}
# What glemu's extensions, dispatch and platform modules answer for glemu, not for a driver.
OWN_ANSWERS = {"PLATFORM"}
# The real PyOpenGL 4.0 modules bind these where 3.1's do not, or the other way round.
VERSION_ONLY = {"ctypes_version", "short_repr", "short_repr_tuple", "ARGUMENT_REPR_LIMIT"}
# What PyOpenGL 3.1 has otherwise: glemu has 4.0's (GL_INT64 among the type sizes, 4.0's
# two's-complement GL_TIMEOUT_IGNORED, the pointer-sized array types).
CHANGED_IN_4 = {"BYTE_SIZES", "GL_TIMEOUT_IGNORED", "GL_CONSTANT_TO_ARRAY_TYPE", "GLint64Array"}


def _data(description: list) -> bool:
    return description[0] not in ("callable",)


def _alike(theirs: list, mine: list, name: str, real_version: str) -> bool:
    """The same data, or a name whose value PyOpenGL changed in 4.0 (glemu has 4.0's)."""
    return mine == theirs or (name in CHANGED_IN_4 and real_version.startswith("3."))


def test_the_modules_hold_what_pyopengl_s_hold(tmp_path, real_version):
    others = ("OpenGL.arrays", "OpenGL.platform", "OpenGL.raw.GLUT.constants")
    request = [["module", name] for name in (*MODULES, *others)]
    real, ours = tree("real", request, tmp_path), tree("glemu", request, tmp_path)
    for (_, name), theirs, mine in zip(request, real, ours, strict=True):
        assert "!missing" not in mine, mine
        if "!missing" in theirs:  # OpenGL.dispatch, new in PyOpenGL 4.0
            assert name == "OpenGL.dispatch" and real_version.startswith("3."), theirs
            continue
        if name == "OpenGL.arrays":
            wanted = ARRAY_NAMES & set(theirs)
        elif name == "OpenGL.platform":
            wanted = {"PLATFORM", "GetCurrentContext", "CurrentContextIsValid"}
        elif name == "OpenGL.raw.GLUT.constants":  # and all of ctypes, star-imported
            wanted = {n for n in theirs if n.startswith("GLUT_")}
        else:
            wanted = set(theirs) - MODULES[name] - VERSION_ONLY
        assert not wanted - set(mine), f"{name} lacks {sorted(wanted - set(mine))}"
        for item in sorted(wanted - OWN_ANSWERS):
            if _data(theirs[item]):
                assert _alike(theirs[item], mine[item], item, real_version), f"{name}.{item}"
            else:
                assert mine[item][0] in ("callable", "class", "cfunction"), f"{name}.{item}"


# PyOpenGL's modules under OpenGL.GL.<VENDOR> that are no GL version or extension of the
# registry glemu's table comes from, or a part of a version module glemu folds into it.
NOT_FEATURES = {
    "OpenGL.GL.ARB.vboimplementation",  # PyOpenGL's VBO machinery
    "OpenGL.GL.MESA.texture_const_bandwidth",  # newer than glemu's gl.xml (glad2 2.0.8)
    "OpenGL.GL.VERSION.GL_1_2_images",  # GL_1_2's imaging half: GL_1_2 holds it
}


def test_every_version_and_extension_module_resolves_with_pyopengl_s_names(tmp_path, real_version):
    """All 600-odd of PyOpenGL's version and extension modules, friendly and (for the
    versions) raw: every GL_ constant with PyOpenGL's value, every command and glInit...
    present."""
    (modules,) = tree("real", [["features", None]], tmp_path)
    assert len(modules) > 600
    friendly = [name for name in modules if name not in NOT_FEATURES]
    raw = [name.replace("OpenGL.GL.", "OpenGL.raw.GL.") for name in friendly if "VERSION" in name]
    request = [["module", name] for name in friendly + raw + sorted(NOT_FEATURES)]
    real, ours = tree("real", request, tmp_path), tree("glemu", request, tmp_path)
    for (_, name), theirs, mine in zip(request, real, ours, strict=True):
        if name in NOT_FEATURES:
            assert "!missing" in mine and f"{name} is not served by glemu" in mine["!missing"]
            continue
        assert "!missing" not in mine, mine["!missing"]
        if "!broken" in theirs:  # 3.1's ARB.vertex_array_object, fixed in 4.0
            assert real_version.startswith("3."), theirs
            continue
        gl_names = {
            n for n, d in theirs.items() if n.startswith(("gl", "GL_")) and d[0] != "module"
        }
        assert not gl_names - set(mine), f"{name} lacks {sorted(gl_names - set(mine))[:10]}"
        for item in gl_names:
            if _data(theirs[item]):
                assert _alike(theirs[item], mine[item], item, real_version), f"{name}.{item}"
            else:
                assert mine[item] == ["callable"], f"{name}.{item}"


def test_a_module_outside_the_tree_is_named():
    done = python("import OpenGL.GL.exceptional")
    assert done.returncode == 1
    assert "ModuleNotFoundError: OpenGL.GL.exceptional is not served by glemu" in done.stderr
    done = python("import OpenGL.GL.ARB.no_such_extension")
    assert "OpenGL.GL.ARB.no_such_extension is not served by glemu" in done.stderr


def test_from_package_import_submodule():
    """The submodule forms programs use: `from OpenGL.GL import shaders` and the like."""
    result = result_of(
        "from OpenGL.GL import shaders, VERSION, ARB\n"
        "from OpenGL.GL.ARB import multitexture\n"
        "from OpenGL.arrays import vbo, numpymodule\n"
        "from OpenGL.GLUT import freeglut\n"
        "from OpenGL import GLE, constants, error, extensions, platform, dispatch, _bytes\n"
        "from OpenGL.raw import GL, GLU, GLUT\n"
        "from OpenGL.raw.GL import _types\n"
        "import OpenGL\n"
        "result = [shaders.__name__, multitexture.__name__, OpenGL.error is error,\n"
        "          hasattr(OpenGL.GL, 'NOPE'), hasattr(OpenGL.GL, 'glNope')]"
    )
    assert result == ["glemu.pyopengl.shaders", "OpenGL.GL.ARB.multitexture", True, False, False]


# -- what the modules answer -------------------------------------------------------------


def test_extension_queries_answer_for_glemu():
    """OpenGL 1.5 and GL_WIN_phong_shading in a glemu context, nothing without one; the
    glInit... functions agree."""
    result = result_of(
        "from OpenGL.extensions import hasGLExtension, hasExtension, alternate\n"
        "from OpenGL.GL.VERSION.GL_1_1 import glInitGl11VERSION\n"
        "from OpenGL.GL.VERSION.GL_1_5 import glInitGl15VERSION, glBindBuffer\n"
        "from OpenGL.GL.VERSION.GL_2_0 import glInitGl20VERSION, glCreateShader\n"
        "from OpenGL.GL.WIN.phong_shading import glInitPhongShadingWIN, GL_PHONG_WIN\n"
        "from OpenGL.GL.ARB.multitexture import glInitMultitextureARB, glActiveTextureARB\n"
        "from OpenGL.GL.ARB.vertex_program import glGenProgramsARB\n"
        "from OpenGL.GL.VERSION.GL_1_1 import glVertexPointer\n"
        "from OpenGL import GL\n"
        "names = ('GL_VERSION_GL_1_1', 'GL_VERSION_GL_1_5', 'GL_VERSION_GL_2_0', \n"
        "         'GL_WIN_phong_shading', 'GL_ARB_multitexture', 'GL_EXT_vertex_array')\n"
        "inits = (glInitGl11VERSION, glInitGl15VERSION, glInitGl20VERSION,\n"
        "         glInitPhongShadingWIN, glInitMultitextureARB)\n"
        "def answers():\n"
        "    return [bool(hasGLExtension(n)) for n in names] + [i() for i in inits]\n"
        "before = answers()\n"
        "import glemu\n"
        "glemu.Context(4, 4).make_current()\n"
        "either = alternate(glActiveTextureARB, glVertexPointer)\n"
        "neither = alternate('glNothing', glGenProgramsARB, glCreateShader)\n"
        "result = [before, answers(), hasExtension(b'GL_WIN_phong_shading'),\n"
        "          glVertexPointer is GL.glVertexPointer, bool(glBindBuffer),\n"
        "          GL_PHONG_WIN, bool(either), bool(neither), neither.__name__]"
    )
    assert result == [
        [True, False, False, False, False, False, True, False, False, False, False],
        [True, True, False, True, True, False, True, True, False, True, True],
        True,
        True,  # what glemu implements is glemu's entry point
        True,  # glBindBuffer: GL 1.5's, glemu's
        0x80EA,
        True,
        False,
        "glNothing",
    ]


def test_unavailable_commands_are_false_and_raise_null_function_error():
    """Shaders, GLE and commands of versions and extensions glemu lacks: present, false,
    and a NullFunctionError naming them when called; compileShader fails the same way."""
    result = result_of(
        "from OpenGL.GL import shaders\n"
        "import OpenGL.GLE as gle\n"
        "from OpenGL.GL.VERSION.GL_2_0 import glCreateShader\n"
        "from OpenGL.error import NullFunctionError\n"
        "import glemu\n"
        "glemu.Context(4, 4).make_current()\n"
        "calls = [(shaders.glCreateShader, (0x8B31,)), (shaders.glUseProgram, (0,)),\n"
        "         (gle.gleExtrusion, ()), (gle.gleSetNumSides, (8,)),\n"
        "         (glCreateShader, (0x8B31,)), (shaders.compileShader, ('void main(){}', 1))]\n"
        "result = []\n"
        "for command, args in calls:\n"
        "    try:\n"
        "        command(*args)\n"
        "    except NullFunctionError as exc:\n"
        "        result.append([bool(command), str(exc)])\n"
        "names = [n for n in shaders.__all__ if n.startswith('gl')]\n"
        "result.append(any(getattr(shaders, n) for n in names))\n"
        "result.append(gle.TUBE_JN_ROUND)"
    )
    messages = [message for _, message in result[:6]]
    assert [truth for truth, _ in result[:6]] == [False] * 5 + [True]
    assert "glCreateShader" in messages[0] and "glCreateShaderObjectARB" in messages[0]
    assert (
        messages[2] == "gleExtrusion is not implemented by glemu (the GLE library is not available)"
    )
    assert messages[4] == "glCreateShader is not implemented by glemu (OpenGL 2.0 is not available)"
    assert "glCreateShader" in messages[5]
    assert result[6:] == [False, 4]


def test_raw_queries_write_into_the_array_given():
    result = result_of(
        "import ctypes, numpy as np\n"
        "from OpenGL.raw.GL.VERSION.GL_1_0 import glGetFloatv, glGetLightfv, glColor4f\n"
        "from OpenGL.constants import GLfloat\n"
        "from OpenGL.GL import GL_CURRENT_COLOR, GL_LIGHT0, GL_DIFFUSE\n"
        "import glemu\n"
        "glemu.Context(4, 4).make_current()\n"
        "glColor4f(0.25, 0.5, 0.75, 1.0)\n"
        "color = (GLfloat * 4)()\n"
        "glGetFloatv(GL_CURRENT_COLOR, color)\n"
        "light = np.zeros(4, np.float32)\n"
        "glGetLightfv(GL_LIGHT0, GL_DIFFUSE, light)\n"
        "result = [list(color), light.tolist()]"
    )
    assert result == [[0.25, 0.5, 0.75, 1.0], [1.0, 1.0, 1.0, 1.0]]


def test_dispatch_and_platform_answer_for_glemu():
    result = result_of(
        "from OpenGL import dispatch, platform\n"
        "import glemu\n"
        "first = [dispatch.context_identity(), platform.PLATFORM.GetCurrentContext(),\n"
        "         platform.PLATFORM.CurrentContextIsValid()]\n"
        "one, two = glemu.Context(4, 4), glemu.Context(4, 4)\n"
        "one.make_current()\n"
        "a = dispatch.context_identity()\n"
        "dispatch.make_current(platform.PLATFORM.GetCurrentContext())\n"
        "two.make_current()\n"
        "b = dispatch.context_identity()\n"
        "one.make_current()\n"
        "try:\n"
        "    dispatch.make_current(None, api='Vulkan')\n"
        "except ValueError:\n"
        "    refused = True\n"
        "import OpenGL.GL\n"
        "status = dispatch.status()\n"
        "result = [first, a is dispatch.context_identity(), a is b, refused,\n"
        "          status.active, status.available, dispatch.error_checking_mode(),\n"
        "          dispatch.context_api(), dispatch.use_debug_output(), bool(status.reason)]"
    )
    assert result == [
        [None, None, False],
        True,
        False,
        True,
        "ctypes",
        False,
        "get-error",
        "GL",
        False,
        True,
    ]
    checking_off = result_of(
        "from OpenGL import dispatch\nimport OpenGL.GL\nresult = dispatch.error_checking_mode()",
        PYOPENGL_ERROR_CHECKING="0",
    )
    assert checking_off == "off"


# -- what the star imports bind ----------------------------------------------------------

# The names PyOpenGL's namespaces bind that glemu's do not: its own machinery, and GLUT's
# error in the GL and GLU namespaces (glemu's GLUT imports GL, so GL cannot import it).
NOT_LEAKED = {
    "OpenGL.GL": {
        *("ARB", "KHR", "OpenGL", "VERSION", "constant", "contextdata", "converters"),
        *("exceptional", "images", "imaging", "pointers", "vboimplementation", "wrapper"),
        *("GLUError", "GLUerror", "GLUTError", "GLUTerror"),
    },
    "OpenGL.GLU": {"glunurbs", "glustruct", "projection", "quadrics", "tess"}
    | {"GLUTError", "GLUTerror"},
    "OpenGL.GLUT": {"constant", "contextdata", "logs", "osx", "lazy", "FUNCTION_TYPE"}
    | {"GLUT", "GLUTCallback", "GLUTMenuCallback", "GLUTTimerCallback", "HAVE_FREEGLUT"}
    | {"INITIALIZED", "cleanupWindowContext", "fgDeinitialize", "available"},
}


@pytest.mark.parametrize("namespace", sorted(NOT_LEAKED))
def test_star_imports_bind_the_modules_pyopengl_s_leak(tmp_path, real_version, namespace):
    """`from OpenGL.GLUT import *` binds sys, os, ctypes, logging and traceback as
    PyOpenGL's does (programs call glutInit(sys.argv) without importing sys), GL and GLU
    ctypes; the helpers and served modules PyOpenGL's bind are the same objects' kinds."""
    (theirs,), (mine,) = (tree(mode, [["star", namespace]], tmp_path) for mode in ("real", "glemu"))

    def stdlib(names: dict) -> dict:
        return {n: d for n, d in names.items() if d[0] == "module" and d[1] != "OpenGL"}

    assert stdlib(mine) == stdlib(theirs)
    assert "ctypes" in stdlib(mine) and (namespace != "OpenGL.GLUT" or "sys" in stdlib(mine))
    leaked = {n for n in theirs if not n.startswith(("gl", "glu", "glut", "GL_", "GLU_", "GLUT_"))}
    missing = leaked - set(mine) - VERSION_ONLY
    assert missing <= NOT_LEAKED[namespace] | {"as_int", "buffer_offset"}, sorted(missing)
    for name in sorted(leaked & set(mine) - OWN_ANSWERS - {"GLUquadric", "GLUquadricObj"}):
        if _data(theirs[name]):
            assert _alike(theirs[name], mine[name], name, real_version), name


# -- the OpenGL package and its flags ----------------------------------------------------

FLAGS_READ_BY_31 = {  # PyOpenGL 3.1 reads these from the environment; 4.0 reads them all
    "ERROR_CHECKING",
    "ERROR_LOGGING",
    "ERROR_ON_COPY",
    "ARRAY_SIZE_CHECKING",
    "STORE_POINTERS",
    "USE_ACCELERATE",
    "CONTEXT_CHECKING",
    "FULL_LOGGING",
    "ALLOW_NUMPY_SCALARS",
    "UNSIGNED_BYTE_IMAGES_AS_STRING",
}


@pytest.mark.parametrize("setting", ["1", "0", "true", "False", "yes"])
def test_flags_are_read_from_the_environment_as_pyopengl_4_reads_them(real_version, setting):
    from glemu.pyopengl_hook import FLAGS

    env = {f"PYOPENGL_{flag}": setting for flag in FLAGS}
    code = f"import OpenGL\nresult = {{f: getattr(OpenGL, f, None) for f in {sorted(FLAGS)!r}}}"
    theirs, mine = result_of(code, False, **env), result_of(code, True, **env)
    assert set(mine.values()) == {setting.lower() in ("1", "true")}  # 4.0's rule, every flag
    for flag in FLAGS:
        if real_version.startswith("4") or flag in FLAGS_READ_BY_31:
            assert mine[flag] == theirs[flag], flag


def test_error_checking_off_from_the_environment():
    result = result_of(
        "from OpenGL.GL import *\n"
        "import glemu\n"
        "glemu.Context(4, 4).make_current()\n"
        "glEnable(0x1234)\n"
        "result = glGetError()",
        PYOPENGL_ERROR_CHECKING="0",
    )
    assert result == 0x0500


def test_install_takes_over_a_bare_import_of_pyopengl():
    """A program that sets OpenGL.ERROR_CHECKING before importing OpenGL.GL, with
    glemu.install() after its `import OpenGL`: the same package, glemu's, with the flag."""
    result = result_of(
        "import sys\n"
        "import OpenGL\n"
        "real = OpenGL.__file__\n"
        "OpenGL.ERROR_CHECKING = False\n"
        "import glemu\n"
        "glemu.install()\n"
        "from OpenGL.GL import *\n"
        "import OpenGL.GL, OpenGL.version\n"
        "glemu.Context(4, 4).make_current()\n"
        "glEnable(0x1234)\n"
        "result = [sys.modules['OpenGL'] is OpenGL, OpenGL.GL is glemu.GL, OpenGL.__version__,\n"
        "          OpenGL.version.__version__, OpenGL.ERROR_CHECKING, glGetError(),\n"
        "          OpenGL.__file__ == real,\n"
        "          [m for m in sys.modules if m.startswith('OpenGL.') and 'glemu' not in\n"
        "           getattr(sys.modules[m], '__name__', 'glemu') and m != 'OpenGL']]",
        installed=False,
    )
    assert result == [True, True, "4.0.0", "4.0.0", False, 0x0500, True, []]


def test_install_refuses_an_imported_pyopengl_gl():
    done = python("import OpenGL.GL\nimport glemu\nglemu.install()", installed=False)
    assert done.returncode == 1
    assert "RuntimeError: PyOpenGL's OpenGL.GL is already imported" in done.stderr
    assert "call glemu.install() before importing OpenGL.GL" in done.stderr


def test_a_flag_set_after_it_was_read_warns(real_version):
    """As PyOpenGL 4.0: the flags are read at the first import that uses them; a later
    change has no effect and says so."""
    code = (
        "import warnings\n"
        "warnings.simplefilter('error')\n"
        "import OpenGL\n"
        "OpenGL.ERROR_ON_COPY = True\n"  # before: taken
        "import OpenGL.GL\n"
        "OpenGL.ERROR_CHECKING = True\n"  # the value read: nothing to say
        "try:\n"
        "    OpenGL.ERROR_CHECKING = False\n"
        "    result = None\n"
        "except RuntimeWarning as warning:\n"
        "    result = str(warning).split(',')[0]\n"
    )
    mine = result_of(code)
    assert mine == "OpenGL.ERROR_CHECKING was set after PyOpenGL had already read its configuration"
    if real_version.startswith("4"):
        assert result_of(code, installed=False) == mine


# -- programs relying on these conventions, against PyOpenGL + freeglut on Mesa ----------

CONVENTION_PROGRAMS = (
    "glut_leaks_sys",  # sys, os and ctypes from `from OpenGL.GLUT import *`
    "constants_and_bytes",  # OpenGL.constants and OpenGL._bytes
    "raw_gle_shaders",  # OpenGL.raw.GL/GLU/GLUT, OpenGL.GLE and OpenGL.GL.shaders imported
    "error_checking_off",  # OpenGL.ERROR_CHECKING set before OpenGL.GL is imported
)


@pytest.mark.parametrize("name", CONVENTION_PROGRAMS)
def test_convention_program_matches_freeglut_on_mesa(display, tmp_path, name):  # noqa: F811
    compare_with_freeglut(display, tmp_path, PROGRAMS / f"{name}.py", (1,))
