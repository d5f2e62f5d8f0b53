#!/usr/bin/env bash
# The suite against PyOpenGL 3.1.10, the last of the 3.x series (`.ci/run` tests the 4.0 that
# `pip install PyOpenGL` gives): in a venv of its own that sees everything else installed
# (.ci/run's packages and glemu itself), so the system's PyOpenGL stays as it is.
#   bash tools/test_pyopengl31.sh [pytest arguments]
set -euo pipefail
cd "$(dirname "$0")/.."
venv="${GLEMU_PYOPENGL31_VENV:-${TMPDIR:-/tmp}/glemu-pyopengl31}"
[ -x "$venv/bin/python" ] || python3 -m venv --system-site-packages "$venv"
"$venv/bin/python" -m pip install -q 'PyOpenGL==3.1.10'
"$venv/bin/python" -c 'import OpenGL; assert OpenGL.__version__ == "3.1.10", OpenGL.__version__'
export PYTHONPATH="$PWD${PYTHONPATH:+:$PYTHONPATH}"  # this checkout's glemu, in subprocesses too
exec "$venv/bin/python" -m pytest -q "$@"
