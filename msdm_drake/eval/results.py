"""Evaluation results files: JSON lines, appended atomically, read back with a resume index.

One line per finished episode: the record of docs/design.md (``scene``, ``agent``, ``budget``,
``seed``, ``steps``, ``final``) plus the batch's keys (``status``, ``scene_set``, ``policy``,
``models``, ...; see :mod:`~msdm_drake.eval.batch`). An episode is identified by its key
:func:`record_key` = (scene, agent name, budget, seed).

**Never lost, never torn, never duplicated.**

* :meth:`ResultsWriter.append` writes all the lines of one finished run (an episode and the
  records derived from it) with a single ``write(2)`` on a descriptor opened ``O_APPEND``,
  then ``fsync``\\ s it: once it returns, the lines are on disk. A process killed at any point
  (``kill -9`` included) leaves at most one unfinished last line without its newline.
* :meth:`ResultsWriter.open` (and so every batch start) first repairs the last line: a
  complete record that lost only its final newline (an editor, ``head -c``) is kept and the
  newline added; a line that is not a complete record is torn and cut off, so appending never
  glues a new line onto a broken one, and the episode it held runs again on ``--resume``.
* Only one writer: the batch process holds an exclusive ``flock`` on the results file itself
  while it runs, so a second ``msdm evaluate`` on the same file is refused through any of its
  names (a symlink, a hard link, another relative path).
* :func:`read_results` skips a torn or unreadable line (counted in ``bad_lines``);
  :func:`finished_keys` is what ``--resume`` skips. A key is written once: the batch runs only
  keys not yet in the file. The one exception is ``--retry-failed``, which re-runs the keys
  whose record is a failure (``status: failed``) and appends the new record; readers keep the
  last record of a key (:func:`latest_records`).
"""

from __future__ import annotations

import contextlib
import fcntl
import json
import math
import os
from dataclasses import dataclass, field
from pathlib import Path

from msdm_drake.errors import MsdmError
from msdm_drake.files import describe_os_error, write_text_atomic


def record_key(record: dict) -> tuple[str, str, int, int]:
    """(scene, agent name, budget, seed) of a record."""
    return (str(record["scene"]), str(record["agent"]), int(record["budget"]),
            int(record["seed"]))


def executed_pushes(steps: list[dict]) -> list[int]:
    """The indices of the executed pushes among an episode record's ``steps``: the push steps
    without a ``failed_push`` (an aborted push's step keeps one)."""
    return [i for i, s in enumerate(steps) if s["action"] == "push" and "failed_push" not in s]


def failed(record: dict) -> bool:
    """True for the record of an episode that raised (``status: failed``)."""
    return record.get("status") == "failed"


def _clean(value):
    """JSON-safe: NaN and infinities become None (strict JSON has neither)."""
    if isinstance(value, float):
        return value if math.isfinite(value) else None
    if isinstance(value, dict):
        return {k: _clean(v) for k, v in value.items()}
    if isinstance(value, (list, tuple)):
        return [_clean(v) for v in value]
    return value


def _plain(value):
    """numpy scalars and arrays, paths: as JSON values (``json.dumps`` ``default``)."""
    if hasattr(value, "tolist"):
        return _clean(value.tolist())
    if isinstance(value, os.PathLike):
        return os.fspath(value)
    raise TypeError(f"{type(value).__name__} is not JSON serialisable")


def dumps(record: dict) -> str:
    """One record as one line of strict JSON (no newline inside)."""
    return json.dumps(_clean(record), allow_nan=False, separators=(",", ":"), default=_plain)


@dataclass
class Results:
    """What a results file holds.

    Attributes:
        records: every readable record, in file order.
        bad_lines: line numbers (1-based) that were not a JSON record (a torn last line).
    """

    records: list[dict] = field(default_factory=list)
    bad_lines: list[int] = field(default_factory=list)


def read_results(path: str | Path) -> Results:
    """Reads a results file (missing file: no records)."""
    path = Path(path)
    out = Results()
    if not path.exists():
        return out
    with open(path, "rb") as f:
        for number, raw in enumerate(f, start=1):
            if not raw.strip():
                continue
            try:
                record = json.loads(raw)
                record_key(record)
            except (ValueError, KeyError, TypeError):
                out.bad_lines.append(number)
                continue
            out.records.append(record)
    return out


def latest_records(records: list[dict]) -> list[dict]:
    """One record per key, the last one written, in the order keys first appeared."""
    latest: dict[tuple, dict] = {}
    for record in records:
        latest[record_key(record)] = record
    return list(latest.values())


def finished_keys(records: list[dict], retry_failed: bool = False) -> set[tuple]:
    """The keys a resumed batch skips: every key with a record, less the failed ones when
    ``retry_failed`` (judged on each key's last record)."""
    return {record_key(r) for r in latest_records(records)
            if not (retry_failed and failed(r))}


def _is_record(raw: bytes) -> bool:
    """True if ``raw`` (one line, without its newline) is a complete JSON record."""
    try:
        record_key(json.loads(raw))
    except (ValueError, KeyError, TypeError):
        return False
    return True


@dataclass
class TailRepair:
    """What :func:`repair_tail` did to the end of a results file.

    Attributes:
        newline_added: the last line was a complete record without its final newline; the
            newline was added and the record kept.
        cut_bytes: bytes of a torn last line (one that is not a complete record) cut off.
    """

    newline_added: bool = False
    cut_bytes: int = 0


def repair_tail(fd: int) -> TailRepair:
    """Ends the file open on ``fd`` (read-write) with a newline: a last line without one is
    kept (newline added) if it is a complete record, else cut off as torn."""
    size = os.fstat(fd).st_size
    if size == 0 or os.pread(fd, 1, size - 1) == b"\n":
        return TailRepair()
    end, keep = size, 0  # Find the last newline, reading backwards in blocks.
    while end > 0:
        start = max(0, end - 65536)
        i = os.pread(fd, end - start, start).rfind(b"\n")
        if i >= 0:
            keep = start + i + 1
            break
        end = start
    if _is_record(os.pread(fd, size - keep, keep)):
        os.lseek(fd, 0, os.SEEK_END)
        os.write(fd, b"\n")
        os.fsync(fd)
        return TailRepair(newline_added=True)
    os.ftruncate(fd, keep)
    os.fsync(fd)
    return TailRepair(cut_bytes=size - keep)


class ResultsWriter:
    """The one writer of a results file (see the module docstring). Use as a context
    manager: it takes the lock, repairs the tail and appends lines durably.

    The lock is an exclusive ``flock`` on the results file itself, so every name of the file
    (a symlink, a hard link, a relative path) is excluded, not only the path given.

    Attributes:
        tail: what opening did to the file's last line (:class:`TailRepair`).
        created: the file did not exist before :meth:`open`.
    """

    def __init__(self, path: str | Path):
        self.path = Path(path)
        self._fd: int | None = None
        self.tail = TailRepair()
        self.created = False
        self._appended = False

    def open(self) -> ResultsWriter:
        try:
            self.path.parent.mkdir(parents=True, exist_ok=True)
            self.created = not self.path.exists()
            fd = os.open(self.path, os.O_RDWR | os.O_APPEND | os.O_CREAT, 0o644)
        except OSError as e:
            raise MsdmError(f"cannot open the results file: {describe_os_error(e)}") from None
        try:
            fcntl.flock(fd, fcntl.LOCK_EX | fcntl.LOCK_NB)
        except BlockingIOError:
            os.close(fd)
            raise MsdmError(f"{self.path}: another process is writing this results file "
                            f"(it is locked)") from None
        self._fd = fd
        self.tail = repair_tail(fd)
        if self.created:  # Make the new directory entry durable too.
            dir_fd = os.open(self.path.parent, os.O_RDONLY)
            try:
                os.fsync(dir_fd)
            finally:
                os.close(dir_fd)
        return self

    def append(self, records: list[dict]) -> None:
        """Appends ``records`` (one line each) in one write and fsyncs."""
        if self._fd is None:
            raise RuntimeError("ResultsWriter is not open")
        if not records:
            return
        data = "".join(dumps(r) + "\n" for r in records).encode("utf-8")
        view = memoryview(data)
        while view:  # A regular file takes it all in one write; loop for the exotic case.
            written = os.write(self._fd, view)
            view = view[written:]
        os.fsync(self._fd)
        self._appended = True

    def close(self) -> None:
        """Releases the lock. A file this writer created and never wrote to is removed, so a
        batch refused before its first episode leaves no empty results file behind."""
        if self._fd is None:
            return
        if self.created and not self._appended and os.fstat(self._fd).st_size == 0:
            with contextlib.suppress(OSError):
                os.unlink(self.path)
        os.close(self._fd)  # Closing the descriptor releases its flock.
        self._fd = None

    def __enter__(self) -> ResultsWriter:
        return self.open()

    def __exit__(self, *exc) -> None:
        self.close()


def write_json_atomic(path: str | Path, data) -> None:
    """Writes ``data`` as indented JSON to ``path`` via a temporary file and a rename."""
    write_text_atomic(path, json.dumps(_clean(data), indent=2, allow_nan=False) + "\n")
