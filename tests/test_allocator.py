"""keep_freed_memory: freed large blocks stay in glibc's heap for reuse, in this process and in
the processes it spawns; a user's own malloc settings win."""

import os
import subprocess
import sys
import textwrap

import pytest

glibc = pytest.mark.skipif(not sys.platform.startswith("linux") or
                           os.confstr("CS_GNU_LIBC_VERSION") is None, reason="needs glibc")

#: Allocates and frees a 100 MB array, then prints what glibc's heaps hold free (mallinfo2's
#: fordblks), before and after keep_freed_memory, and the environment for spawned processes.
_PROBE = textwrap.dedent("""
    import ctypes, os
    import numpy as np
    from msdm_drake.allocator import keep_freed_memory, malloc_settings

    class Mallinfo2(ctypes.Structure):
        _fields_ = [(n, ctypes.c_size_t) for n in
                    "arena ordblks smblks hblks hblkhd usmblks fsmblks uordblks fordblks "
                    "keepcost".split()]

    libc = ctypes.CDLL("libc.so.6")
    libc.mallinfo2.restype = Mallinfo2

    def free_in_heap_after_free():
        a = np.ones(100_000_000 // 8)
        del a
        return libc.mallinfo2().fordblks

    before = free_in_heap_after_free()
    took = keep_freed_memory()
    after = free_in_heap_after_free()
    print(before, took, after, os.environ.get("MALLOC_MMAP_MAX_"),
          ",".join(f"{k}={v}" for k, v in malloc_settings().items()) or "default")
""")


def _probe(env: dict) -> list[str]:
    done = subprocess.run([sys.executable, "-c", _PROBE], capture_output=True, text=True,
                          env=env, check=True)
    return done.stdout.split()


def _clean_env() -> dict:
    return {k: v for k, v in os.environ.items()
            if k not in ("MALLOC_MMAP_MAX_", "MALLOC_TRIM_THRESHOLD_")}


@glibc
def test_freed_large_blocks_stay_in_the_heap_and_children_inherit_it():
    before, took, after, child_env, settings = _probe(_clean_env())
    assert int(before) < 50_000_000  # glibc's default: a 100 MB block is unmapped on free
    assert took == "True"
    assert int(after) >= 100_000_000
    assert child_env == "0"
    assert settings == "MALLOC_MMAP_MAX_=0,MALLOC_TRIM_THRESHOLD_=2147483647"


@glibc
def test_a_users_own_setting_wins():
    env = _clean_env() | {"MALLOC_TRIM_THRESHOLD_": "1000"}
    before, took, after, child_env, settings = _probe(env)
    assert took == "False"
    assert int(after) < 50_000_000
    assert child_env == "None" and settings == "MALLOC_TRIM_THRESHOLD_=1000"
