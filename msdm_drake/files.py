"""Output files and folders: checked before work starts, written atomically.

Every file the package writes goes through :func:`atomic_write`: the bytes go to a temporary
file in the target's folder, are ``fsync``\\ ed, and are renamed over the target. A reader sees
the old file or the new one, never a torn one, and a failed write (an exception, a full disk,
a target that is a folder) removes its temporary file, so it leaves nothing behind.

A command checks each output path with :func:`check_output_file` or
:func:`check_output_folder` *before* it simulates, trains or samples anything, so that a bad
path costs a one-line error (:class:`~msdm_drake.errors.MsdmError`), not an hour of work.
"""

from __future__ import annotations

import contextlib
import errno
import os
import tempfile
from collections.abc import Iterator
from pathlib import Path
from typing import IO

from msdm_drake.errors import MsdmError

#: What each errno means for a path the user gave, and what to do about it.
_ERRNO_ADVICE = {
    errno.EEXIST: "exists and is not a folder",
    errno.EISDIR: "is a folder; expected a file",
    errno.ENOTDIR: "has a file where a folder was expected in its path",
    errno.EACCES: "is not writable (permission denied); choose a path you can write",
    errno.EPERM: "is not writable (operation not permitted); choose a path you can write",
    errno.EROFS: "is on a read-only file system; choose a writable path",
    errno.ENOSPC: "could not be written: the disk is full",
    errno.ENOENT: "does not exist",
    errno.ENAMETOOLONG: "is too long a name",
}


def describe_os_error(e: OSError) -> str:
    """A one-line message for an ``OSError`` that names the path and what was wrong with it,
    instead of the raw ``[Errno 17] File exists: 'C.log'``."""
    path = e.filename if e.filename is not None else "a file"
    advice = _ERRNO_ADVICE.get(e.errno, e.strerror or type(e).__name__)
    second = f" (while renaming to {e.filename2})" if e.filename2 is not None else ""
    return f"{path}: {advice}{second}"


def _existing_ancestor(path: Path) -> Path:
    """The nearest ancestor of ``path`` (or ``path`` itself) that exists."""
    path = Path(os.path.abspath(path))
    while not os.path.lexists(path):
        path = path.parent
    return path


def _check_folder_creatable(folder: Path, path: Path, what: str) -> None:
    """``folder`` is a folder, or can be made: ``MsdmError`` naming ``path`` and ``what``.
    Writability is probed by making (and removing) a temporary file in ``folder`` or its
    nearest existing ancestor, since permission bits do not tell (root, read-only mounts)."""
    ancestor = _existing_ancestor(folder)
    if not ancestor.is_dir():
        raise MsdmError(f"{path}: {ancestor} is a file, not a folder, so the {what} cannot be "
                        f"written there")
    try:
        fd, probe = tempfile.mkstemp(prefix=".msdm-probe.", dir=ancestor)
    except OSError as e:
        reason = _ERRNO_ADVICE.get(e.errno, e.strerror)
        raise MsdmError(f"{path}: cannot write in {ancestor} ({reason}); choose another path "
                        f"for the {what}") from None
    os.close(fd)
    os.unlink(probe)


def check_output_file(path: str | os.PathLike, what: str) -> Path:
    """Checks that ``path`` can be written as a file (the ``what``, e.g. "scene file"): not a
    folder, not read-only, and its folder exists or can be made. Returns it as a ``Path``.

    Raises:
        MsdmError: naming the path and what is wrong with it.
    """
    path = Path(path)
    if path.is_dir():
        raise MsdmError(f"{path} is a folder; expected a file path for the {what}")
    if path.exists() and not os.access(path, os.W_OK):
        raise MsdmError(f"{path}: the {what} exists and is read-only")
    _check_folder_creatable(path.parent, path, what)
    return path


def check_output_folder(path: str | os.PathLike, what: str) -> Path:
    """Checks that ``path`` is a folder or can be made one (for the ``what``, e.g. "report").
    Returns it as a ``Path``.

    Raises:
        MsdmError: naming the path and what is wrong with it.
    """
    path = Path(path)
    if os.path.lexists(path) and not path.is_dir():
        raise MsdmError(f"{path} is a file; expected a folder for the {what}")
    _check_folder_creatable(path, path, what)
    return path


@contextlib.contextmanager
def atomic_write(path: str | os.PathLike, mode: str = "w") -> Iterator[IO]:
    """Opens a temporary file beside ``path`` for writing (``mode`` ``"w"`` or ``"wb"``);
    on a clean exit it is flushed, ``fsync``\\ ed and renamed to ``path``. On any error the
    temporary file is removed and ``path`` is left as it was.

    Raises:
        MsdmError: ``path`` is a folder, or its folder cannot be made.
    """
    if mode not in ("w", "wb"):
        raise ValueError(f"mode must be 'w' or 'wb', not {mode!r}")
    path = Path(path)
    if path.is_dir():
        raise MsdmError(f"{path} is a folder; expected a file path")
    try:
        path.parent.mkdir(parents=True, exist_ok=True)
    except OSError as e:
        raise MsdmError(f"cannot write {path}: {describe_os_error(e)}") from None
    fd, tmp = tempfile.mkstemp(prefix=f".{path.name}.", suffix=".tmp", dir=path.parent)
    try:
        with os.fdopen(fd, mode, **({"encoding": "utf-8"} if mode == "w" else {})) as f:
            yield f
            f.flush()
            os.fsync(f.fileno())
        os.replace(tmp, path)
    except BaseException:
        with contextlib.suppress(OSError):
            os.unlink(tmp)
        raise


def write_text_atomic(path: str | os.PathLike, text: str) -> Path:
    """Writes ``text`` (UTF-8) to ``path`` atomically; returns ``path``."""
    with atomic_write(path) as f:
        f.write(text)
    return Path(path)


__all__ = [
    "atomic_write",
    "check_output_file",
    "check_output_folder",
    "describe_os_error",
    "write_text_atomic",
]
