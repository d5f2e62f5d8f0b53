"""Every file glemu writes is written whole or not at all.

A file is written under a temporary name in its own folder and then renamed over its name
(``os.replace``, atomic within a file system), so that a process killed while writing
leaves the old file, or none, never a torn one; only the temporary file
(``.NAME.XXXXXXXX.tmp``) may stay behind. This guards against the process being stopped,
not against the machine losing power (nothing is flushed to the disk first).
"""

from __future__ import annotations

import contextlib
import os
import secrets
import tempfile
from collections.abc import Iterator
from pathlib import Path
from typing import IO, TYPE_CHECKING, Any

if TYPE_CHECKING:
    from PIL import Image


@contextlib.contextmanager
def atomic_write(path: str | os.PathLike[str], mode: str = "wb", **options: Any) -> Iterator[IO]:
    """A file opened for writing (``mode`` and ``options`` as for :func:`open`) under a
    temporary name beside ``path``, renamed to ``path`` when the block ends, removed when
    the block raises."""
    path = Path(path)
    temporary = path.with_name(f".{path.name}.{secrets.token_hex(4)}.tmp")
    # os.open with mode 0o666 leaves the permissions to the umask, as open() does
    # (tempfile.mkstemp would make the file private to its owner).
    descriptor = os.open(temporary, os.O_WRONLY | os.O_CREAT | os.O_EXCL, 0o666)
    try:
        with os.fdopen(descriptor, mode, **options) as file:
            yield file
        os.replace(temporary, path)
    except BaseException:
        with contextlib.suppress(OSError):
            os.unlink(temporary)
        raise


def write_text(path: str | os.PathLike[str], text: str) -> Path:
    """Write ``text`` as UTF-8 to ``path``, atomically; returns the path."""
    with atomic_write(path, "w", encoding="utf-8") as file:
        file.write(text)
    return Path(path)


def image_format(path: str | os.PathLike[str]) -> str:
    """The Pillow format that ``path``'s extension names (``.png``: PNG), as
    ``Image.save`` chooses it; ValueError when it names none that Pillow writes."""
    from PIL import Image

    suffix = Path(path).suffix.lower()
    format_ = Image.registered_extensions().get(suffix)
    if format_ is None or format_ not in Image.SAVE:
        raise ValueError(f"unknown image file extension: {suffix!r}")
    return format_


def save_image(image: Image.Image, path: str | os.PathLike[str]) -> Path:
    """``image.save(path)``, atomically; returns the path."""
    format_ = image_format(path)
    with atomic_write(path) as file:
        image.save(file, format=format_)
    return Path(path)


def unwritable(path: str | os.PathLike[str]) -> str | None:
    """Why a file could not be written at ``path``, its missing folders made first; None
    when it can. Tried by creating (and removing) a file in the nearest folder that exists,
    so that permissions, read-only mounts and a root without them all count."""
    path = Path(path)
    if path.is_dir():
        return f"{path} is a folder"
    folder = path.parent
    while not folder.exists() and folder != folder.parent:
        folder = folder.parent
    if not folder.is_dir():
        return f"{folder} is not a folder"
    try:
        tempfile.TemporaryFile(dir=folder).close()
    except OSError as exc:
        return f"cannot write in {folder}: {exc.strerror or exc}"
    return None
