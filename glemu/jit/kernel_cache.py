"""Where Numba keeps glemu's compiled kernels (``glemu compile``, glemu/cli/compile.py, fills it).

Numba looks for a cache of each ``cache=True`` function, at import, in this order:
``NUMBA_CACHE_DIR``, the ``__pycache__`` folder beside the source, ``~/.cache/numba``. It
takes the ``__pycache__`` folder only if it can write there (it creates a file to see), even
to read; so a kernel cache filled when glemu was installed is ignored by every user who
cannot write to the install, who then compiles again into ``~/.cache/numba`` (24-70 s), and
without a writable home no place is left at all: ``import glemu`` failed with "cannot cache
function ...: no locator available".

:func:`install`, called by ``import glemu`` before any kernel is defined, puts a locator of
its own first, for glemu's source files only. ``NUMBA_CACHE_DIR``, when set, and a writable
``__pycache__`` (a development checkout, a user's own install) stay Numba's business, as
before. Otherwise the kernels are cached in ``$XDG_CACHE_HOME/glemu`` (``~/.cache/glemu``),
or failing that in a temporary folder that lives as long as the process; in both, each
kernel found in the install's own ``__pycache__`` and not yet in the user's folder is
linked to from there (:func:`_link_shared`), so a cache filled at install time by
``glemu compile`` is read by every user and nothing is compiled. A kernel compiled anyway
(another CPU, a new signature) is saved into the user's folder: Numba writes a file under a
temporary name and renames it over the link, so the shared file is never written. With
only the temporary folder, the first compilation prints one warning saying where to point
``NUMBA_CACHE_DIR``.
"""

from __future__ import annotations

import atexit
import contextlib
import functools
import hashlib
import os
import shutil
import sys
import tempfile
from collections import defaultdict
from pathlib import Path
from types import ModuleType
from typing import Any, NamedTuple

import numba as nb
from numba.core import caching, config, event

PACKAGE = Path(__file__).resolve().parents[1]  # glemu: the sources whose kernels are cached here
# Numba's own __pycache__ locator (_InTreeCacheLocator in older Numba, such as 0.59)
IN_TREE = getattr(caching, "InTreeCacheLocator", None) or caching._InTreeCacheLocator

COMPILING = (
    "glemu: compiling its kernels for this machine, once: later runs load them from {folder}"
)
WARNING = (
    "glemu: no writable folder for Numba's cache of glemu's kernels (the install is "
    "read-only and so is the home folder), so they are compiled again in every process; "
    "set NUMBA_CACHE_DIR to a writable folder, or run `glemu compile` as the installer to "
    "fill the install's own cache"
)


class _Place:
    """The folder the locator caches into, chosen once per process."""

    root: Path | None = None
    temporary = False
    linked: set[Path] = set()  # the cache folders already linked to the shared ones


def _usable(folder: Path) -> bool:
    """Whether ``folder`` exists or can be made, and a file can be written in it."""
    try:
        folder.mkdir(parents=True, exist_ok=True)
        tempfile.TemporaryFile(dir=folder).close()
    except OSError:
        return False
    return True


def _user_folder() -> Path | None:
    """``$XDG_CACHE_HOME/glemu``, else ``~/.cache/glemu``; None without an absolute home."""
    base = os.environ.get("XDG_CACHE_HOME") or os.path.join(os.path.expanduser("~"), ".cache")
    return Path(base, "glemu") if os.path.isabs(base) else None


def _root() -> Path | None:
    if _Place.root is None:
        user = _user_folder()
        if user is not None and _usable(user):
            _Place.root = user
        else:
            try:
                _Place.root = Path(tempfile.mkdtemp(prefix="glemu-kernels-"))
            except OSError:
                print(WARNING, file=sys.stderr)  # Numba's own error follows
                return None
            _Place.temporary = True
            atexit.register(shutil.rmtree, _Place.root, ignore_errors=True)
    return _Place.root


def _link_shared(shared: Path, own: Path) -> None:
    """Link the files of each kernel cached in ``shared`` into ``own`` where ``own`` has no
    index of its own for that kernel (an index, ``NAME.nbi``, names its overloads' data
    files, ``NAME.N.nbc``: the group is linked together, replacing any stray data file, so
    that an index never names another's data)."""
    try:
        names = os.listdir(shared)
    except OSError:
        return
    data: dict[str, list[str]] = defaultdict(list)
    for name in names:
        if name.endswith(".nbc"):
            data[name.rsplit(".", 2)[0]].append(name)
    for index in (name for name in names if name.endswith(".nbi")):
        mine = own / index
        if os.path.lexists(mine) and not mine.is_symlink():
            continue  # compiled by this user: theirs stands
        relink = not os.path.lexists(mine)
        for name in [*data[index[: -len(".nbi")]], index]:  # the index last
            if not relink and os.path.lexists(own / name):
                continue
            temporary = own / f".{name}.{os.getpid()}.link"
            with contextlib.suppress(OSError):  # another process links the same
                os.symlink(shared / name, temporary)
                os.replace(temporary, own / name)


def _say_at_first_compilation() -> None:
    """One line on stderr when a process first compiles one of glemu's kernels: that it
    compiles for this machine, once, and where the kernels are kept (WARNING instead when
    that is a temporary folder). A process that loads every kernel from the cache says
    nothing."""

    class Say(event.Listener):
        said = False

        def on_start(self, ev: event.Event) -> None:
            dispatcher = ev.data.get("dispatcher")
            module = getattr(getattr(dispatcher, "py_func", None), "__module__", "") or ""
            if self.said or not module.startswith("glemu."):
                return
            self.said = True
            if _Place.temporary:
                print(WARNING, file=sys.stderr, flush=True)
                return
            folder = getattr(getattr(dispatcher, "_cache", None), "cache_path", "") or ""
            for root in (_Place.root, os.environ.get("NUMBA_CACHE_DIR")):
                if root and folder.startswith(str(root)):
                    folder = str(root)  # the cache, not the module's folder in it
            print(COMPILING.format(folder=folder), file=sys.stderr, flush=True)

        def on_end(self, ev: event.Event) -> None:
            pass

    event.register("numba:compile", Say())


class GlemuLocator(caching._SourceFileBackedLocatorMixin, caching._CacheLocator):
    """glemu's kernels, where Numba would cache them in a read-only ``__pycache__`` or
    nowhere: the user's (or a temporary) folder, linked to the shared cache."""

    def __init__(self, py_func: Any, py_file: str, root: Path) -> None:
        self._py_file = py_file
        self._lineno = py_func.__code__.co_firstlineno
        self._cache_path = str(root / self.get_suitable_cache_subpath(py_file))

    def get_cache_path(self) -> str:
        return self._cache_path

    @classmethod
    def from_function(cls, py_func: Any, py_file: str) -> GlemuLocator | None:
        if config.CACHE_DIR or not Path(py_file).resolve().is_relative_to(PACKAGE):
            return None
        if IN_TREE.from_function(py_func, py_file) is not None:
            return None  # __pycache__ is writable: Numba's own place, as before
        root = _root()
        if root is None:
            return None
        self = cls(py_func, py_file, root)
        own = Path(self._cache_path)
        if own not in _Place.linked:
            if not _usable(own):
                return None
            _Place.linked.add(own)
            _link_shared(Path(py_file).parent / "__pycache__", own)
        return self


def uses_temporary_folder() -> bool:
    """Whether this process caches the kernels in a temporary folder (nowhere lasting)."""
    return _Place.temporary


def _save_by_key(self: caching.IndexDataCacheFile, key: tuple, data: Any) -> None:
    """Numba's ``IndexDataCacheFile.save``, with each overload's data file named after
    its index key instead of the first number free in the index: two processes compiling
    two signatures of one function at once (``_channel``'s literal channels, on an empty
    cache) read the same index, both took data file 5, and the index then named the other
    signature's code, which a third process loaded ("Invalid use of ... _channel"). Named
    by key, a lost race loses an index entry (compiled again later), never pairs an entry
    with other code. The data is written before the index names it."""
    digest = hashlib.sha256(repr(key).encode()).hexdigest()[:16]
    name = f"{self._index_name[: -len('.nbi')]}.{digest}.nbc"
    self._save_data(name, data)
    overloads = self._load_index()
    if overloads.get(key) != name:
        overloads[key] = name
        self._save_index(overloads)


def install() -> None:
    """Put glemu's locator first in Numba's list, name cached overloads by their keys,
    and listen for compilations (once)."""
    if GlemuLocator not in caching.CacheImpl._locator_classes:
        caching.CacheImpl._locator_classes.insert(0, GlemuLocator)
        caching.IndexDataCacheFile.save = _save_by_key
        _say_at_first_compilation()


def sources_stamp(*modules: ModuleType) -> str:
    """A short hash of the modules' source files. Numba checks a cached function against
    its own source file only: a kernel whose code comes from other modules' functions
    (inlined or called) would otherwise keep running their old code after they change."""
    digest = hashlib.sha256()
    for module in modules:
        digest.update(Path(module.__file__).read_bytes())  # type: ignore[arg-type]
    return digest.hexdigest()[:10]


def compile_variant(function: Any, **options: Any) -> Any:
    """``function`` (a closure named after all its closure holds: ``name_variant``)
    compiled by Numba into its cache (``options`` are ``numba.njit``'s), indexed by its
    name and code and not by its closure. Numba's own index key hashes the pickled closure,
    and a compiled function in it (a sampler row's ``sample``) pickles with an id of its
    process: every process would miss the cache and compile it again."""
    dispatcher = nb.njit(cache=True, **options)(function)
    dispatcher._cache._index_key = functools.partial(_named_index_key, function)
    return dispatcher


def _named_index_key(function: Any, signature: Any, codegen: Any) -> tuple:
    """What ``Cache._index_key`` gives, the closure's hash replaced by the name."""
    code = hashlib.sha256(function.__code__.co_code).hexdigest()
    return signature, codegen.magic_tuple(), (code, function.__qualname__)


def name_variant(function: Any, key: NamedTuple, stamp: str = "") -> Any:
    """``function``, a kernel variant about to be compiled for ``key``, named after the
    key, so that Numba caches each variant under an index file of its own (one index for
    every variant, rewritten whole by each process that adds one without a lock, would
    lose entries whenever two compile at once). Each field is named by its words'
    initials (``blend_src_rgb=6``: ``bsr6``): with whole names the files' names passed the
    file system's 255 bytes. ``stamp``
    (``sources_stamp``) names the code the variant is compiled from."""
    fields = key._asdict()
    initials = ["".join(word[0] for word in field.split("_")) for field in fields]
    assert len(set(initials)) == len(initials), f"fields of {type(key).__name__} share initials"
    choices = "_".join(
        f"{short}{int(value)}" for short, value in zip(initials, fields.values(), strict=True)
    )
    suffix = f"__{stamp}" if stamp else ""
    function.__qualname__ = f"{function.__qualname__}__{choices}{suffix}"
    return function
