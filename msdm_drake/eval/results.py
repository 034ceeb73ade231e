"""Evaluation results files: JSON lines, appended atomically, read back with a resume index.

One line per finished episode: the record of DESIGN.md (``scene``, ``agent``, ``budget``,
``seed``, ``steps``, ``final``) plus the batch's keys (``status``, ``scene_set``, ``policy``,
``models``, ...; see :mod:`~msdm_drake.eval.batch`). An episode is identified by its key
:func:`record_key` = (scene, agent name, budget, seed).

**Never lost, never torn, never duplicated.**

* :meth:`ResultsWriter.append` writes all the lines of one finished run (an episode and the
  records derived from it) with a single ``write(2)`` on a descriptor opened ``O_APPEND``,
  then ``fsync``\\ s it: once it returns, the lines are on disk. A process killed at any point
  (``kill -9`` included) leaves at most one unfinished last line without its newline.
* :meth:`ResultsWriter.open` (and so every batch start) first cuts such a torn tail off, so
  appending never glues a new line onto a broken one.
* Only one writer: the batch process holds an exclusive ``flock`` on ``RESULTS.lock`` while
  it runs; a second ``msdm evaluate`` on the same file is refused.
* :func:`read_results` skips a torn or unreadable line (counted in ``bad_lines``);
  :func:`finished_keys` is what ``--resume`` skips. A key is written once: the batch runs only
  keys not yet in the file. The one exception is ``--retry-failed``, which re-runs the keys
  whose record is a failure (``status: failed``) and appends the new record; readers keep the
  last record of a key (:func:`latest_records`).
"""

from __future__ import annotations

import fcntl
import json
import math
import os
from dataclasses import dataclass, field
from pathlib import Path

from msdm_drake.errors import MsdmError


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


def repair(path: str | Path) -> int:
    """Cuts a torn last line (no final newline) off the file; returns the bytes removed."""
    path = Path(path)
    if not path.exists():
        return 0
    with open(path, "r+b") as f:
        size = f.seek(0, os.SEEK_END)
        if size == 0:
            return 0
        f.seek(size - 1)
        if f.read(1) == b"\n":
            return 0
        # Find the last newline, reading backwards in blocks.
        end = size
        keep = 0
        while end > 0:
            start = max(0, end - 65536)
            f.seek(start)
            block = f.read(end - start)
            i = block.rfind(b"\n")
            if i >= 0:
                keep = start + i + 1
                break
            end = start
        f.truncate(keep)
        f.flush()
        os.fsync(f.fileno())
        return size - keep


class ResultsWriter:
    """The one writer of a results file (see the module docstring). Use as a context
    manager: it takes the lock, repairs a torn tail and appends lines durably."""

    def __init__(self, path: str | Path):
        self.path = Path(path)
        self._fd: int | None = None
        self._lock = None
        self.repaired_bytes = 0

    def open(self) -> ResultsWriter:
        self.path.parent.mkdir(parents=True, exist_ok=True)
        lock_path = self.path.with_name(self.path.name + ".lock")
        self._lock = open(lock_path, "a+")
        try:
            fcntl.flock(self._lock.fileno(), fcntl.LOCK_EX | fcntl.LOCK_NB)
        except BlockingIOError:
            self._lock.close()
            self._lock = None
            raise MsdmError(f"{self.path}: another process is writing this results file "
                            f"(lock {lock_path.name} is held)") from None
        created = not self.path.exists()
        self.repaired_bytes = repair(self.path)
        self._fd = os.open(self.path, os.O_WRONLY | os.O_APPEND | os.O_CREAT, 0o644)
        if created:  # Make the new directory entry durable too.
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

    def close(self) -> None:
        if self._fd is not None:
            os.close(self._fd)
            self._fd = None
        if self._lock is not None:
            fcntl.flock(self._lock.fileno(), fcntl.LOCK_UN)
            self._lock.close()
            self._lock = None

    def __enter__(self) -> ResultsWriter:
        return self.open()

    def __exit__(self, *exc) -> None:
        self.close()


def write_json_atomic(path: str | Path, data) -> None:
    """Writes ``data`` as indented JSON to ``path`` via a temporary file and a rename."""
    path = Path(path)
    tmp = path.with_name(path.name + ".tmp")
    with open(tmp, "w", encoding="utf-8") as f:
        f.write(json.dumps(_clean(data), indent=2, allow_nan=False) + "\n")
        f.flush()
        os.fsync(f.fileno())
    os.replace(tmp, path)
