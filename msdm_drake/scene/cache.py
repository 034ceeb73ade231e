"""Where msdm_drake keeps on-disk caches (converted meshes, IK solutions)."""

import os
from pathlib import Path


def cache_root() -> Path:
    """Root of msdm_drake's on-disk caches: ``$MSDM_CACHE_DIR`` or ``~/.cache/msdm_drake``."""
    return Path(os.environ.get("MSDM_CACHE_DIR") or Path.home() / ".cache" / "msdm_drake")
