"""Keeping freed memory for reuse: glibc's ``malloc`` tuned for large, short-lived tensors.

Every network pass and information-gain evaluation allocates and frees tensors of tens of
megabytes (at 5 mm the Beta of one v_a batch of K = 10 is 20 million float32, 82 MB).
glibc serves an allocation above its mmap threshold (at most 32 MB) with a fresh ``mmap`` and
returns it to the system on ``free``, so the next tensor of that size pays a page fault for
every 4 KiB it touches: on this 2-core CPU an elementwise op over 20 million float32 took
70 ms in fresh memory and 12 ms in reused memory. PyTorch's CPU allocator has no cache of its
own; its tuning guide points to jemalloc or tcmalloc, which are system packages that must be
preloaded (``LD_PRELOAD``) before the process starts, out of reach of a pip-installed command.

:func:`keep_freed_memory` makes glibc serve every allocation from its heaps and keep what is
freed there (``M_MMAP_MAX`` = 0, ``M_TRIM_THRESHOLD`` = 2 GiB), in this process through
``mallopt`` and in the processes it spawns through the environment variables glibc reads at
start-up (``MALLOC_MMAP_MAX_``, ``MALLOC_TRIM_THRESHOLD_``). The price is that the process
keeps its peak heap: memory freed after a peak is reused, not returned to the system. The
``msdm`` command line calls it first; code that embeds the systems may call it too. Where
either variable is set already, the user's own choice stands and nothing is changed.
Results do not change, only where the memory comes from.
"""

from __future__ import annotations

import ctypes
import ctypes.util
import os

#: ``mallopt`` parameters (glibc's malloc.h).
M_TRIM_THRESHOLD = -1
M_MMAP_MAX = -4

#: Free memory at the top of a heap that glibc keeps rather than returns, bytes (2 GiB - 1).
TRIM_THRESHOLD = 2**31 - 1

#: What spawned processes read (glibc's environment tunables).
ENVIRONMENT = {"MALLOC_MMAP_MAX_": "0", "MALLOC_TRIM_THRESHOLD_": str(TRIM_THRESHOLD)}


def keep_freed_memory() -> bool:
    """Tunes glibc's ``malloc`` as the module docstring says; True where it took effect,
    False (nothing changed) where the C library is not glibc or the environment already
    sets either variable."""
    if any(name in os.environ for name in ENVIRONMENT):
        return False
    path = ctypes.util.find_library("c")
    try:
        libc = ctypes.CDLL(path)
        mallopt = libc.mallopt
    except (OSError, AttributeError, TypeError):
        return False
    mallopt.argtypes = (ctypes.c_int, ctypes.c_int)
    mallopt.restype = ctypes.c_int
    if not (mallopt(M_MMAP_MAX, 0) and mallopt(M_TRIM_THRESHOLD, TRIM_THRESHOLD)):
        return False
    for name, value in ENVIRONMENT.items():
        os.environ[name] = value
    return True


def malloc_settings() -> dict[str, str]:
    """The glibc malloc variables of :data:`ENVIRONMENT` that this process's environment sets,
    for benchmark records (``{}``: glibc's defaults). :func:`keep_freed_memory` sets them
    together with its ``mallopt`` calls, and glibc applies a user's own at start-up, so the
    environment says what is in effect."""
    return {name: os.environ[name] for name in ENVIRONMENT if name in os.environ}
