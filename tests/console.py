"""The installed ``msdm`` console script, for the tests that run it as a user would."""

import shutil
import sys
from pathlib import Path


def console_script() -> str:
    """The ``msdm`` script of the environment running the tests: next to ``sys.executable``
    (a venv's ``bin/``, whether or not that folder is on ``PATH``), else on ``PATH``."""
    found = (shutil.which("msdm", path=str(Path(sys.executable).parent))
             or shutil.which("msdm"))
    assert found, (f"no msdm console script next to {sys.executable} or on PATH: install the "
                   f"package (pip install -e .)")
    return found
