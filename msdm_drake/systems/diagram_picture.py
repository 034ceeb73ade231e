"""``msdm diagram``: the episode Diagram's system graph as a picture (Graphviz).

:func:`episode_graphviz` builds the episode Diagram
(:func:`~msdm_drake.systems.episode_diagram.build_episode_diagram`) and returns Drake's
Graphviz (DOT) description of it, ``Diagram.GetGraphvizString(max_depth=...)``: depth 1 shows
``shelf_station``, ``belief`` and ``planner`` (and, built with a Meshcat, the visualizers and
the status display) with their ports and connections; depth 2 also opens the station (plant,
scene graph, wrist camera, camera pose). :func:`render_graphviz` turns DOT into SVG (or PNG,
PDF) with Graphviz's ``dot`` program, which is not a Python package: on Debian,
``apt-get install graphviz``. The committed picture is ``diagrams/episode_diagram.svg``.
"""

from __future__ import annotations

import shutil
import subprocess
from pathlib import Path

from pydrake.geometry import Meshcat

from msdm_drake.errors import MsdmError
from msdm_drake.files import atomic_write, describe_os_error, write_text_atomic
from msdm_drake.learning.completion_model import CompletionModel
from msdm_drake.planning.actions import Policy
from msdm_drake.scene.scene_file import Scene
from msdm_drake.systems.episode_diagram import EpisodeConfig, build_episode_diagram

#: The budget of the episode Diagram drawn (it changes no system or port).
DIAGRAM_BUDGET = 10
#: Output formats :func:`render_graphviz` writes, by file suffix (``.dot``: the DOT text).
FORMATS = ("svg", "png", "pdf", "dot")
#: Seconds ``dot`` may take.
DOT_TIMEOUT = 60.0


def dot_executable() -> str:
    """The path of Graphviz's ``dot``; :class:`MsdmError` saying how to install it if absent."""
    dot = shutil.which("dot")
    if dot is None:
        raise MsdmError("Graphviz's `dot` program was not found on PATH; install graphviz "
                        "(Debian/Ubuntu: `apt-get install graphviz`, macOS: `brew install "
                        "graphviz`)")
    return dot


def output_format(out: str | Path) -> str:
    """The format named by ``out``'s suffix (one of :data:`FORMATS`), else :class:`MsdmError`."""
    suffix = Path(out).suffix.lower().lstrip(".")
    if suffix not in FORMATS:
        raise MsdmError(f"{out}: unknown picture format {suffix!r}; use a file ending in "
                        f"{', '.join('.' + f for f in FORMATS)}")
    return suffix


def episode_graphviz(scene: Scene, policy: Policy, config: EpisodeConfig,
                     completion_model: CompletionModel | None = None, max_depth: int = 1,
                     meshcat: Meshcat | None = None) -> str:
    """The Graphviz (DOT) text of the episode Diagram of ``scene`` for ``policy``.

    Args:
        config, completion_model, meshcat: as for
            :func:`~msdm_drake.systems.episode_diagram.build_episode_diagram` (with a Meshcat
            the graph includes ``BeliefVisualizer`` and ``StatusHud``, and the station Drake's
            visualizers).
        max_depth: levels of nested Diagrams to open (1: the station is one box).
    """
    if max_depth < 1:
        raise MsdmError(f"diagram depth must be >= 1, got {max_depth}")
    episode = build_episode_diagram(scene, policy, config, DIAGRAM_BUDGET, meshcat,
                                    completion_model)
    return episode.diagram.GetGraphvizString(max_depth=max_depth)


def render_graphviz(dot_source: str, out: str | Path) -> Path:
    """Writes ``dot_source`` to ``out`` in the format of its suffix (:data:`FORMATS`; ``.dot``
    writes the text itself, the others run Graphviz's ``dot``); returns ``out``.

    Raises:
        MsdmError: unknown suffix, ``dot`` missing (the message says to install graphviz),
            ``dot`` failing, or ``out`` not writable.
    """
    out = Path(out)
    fmt = output_format(out)
    try:
        if fmt == "dot":
            write_text_atomic(out, dot_source)
            return out
        dot = dot_executable()
        result = subprocess.run([dot, f"-T{fmt}"], input=dot_source.encode(),
                                capture_output=True, timeout=DOT_TIMEOUT, check=False)
        if result.returncode != 0:
            lines = result.stderr.decode(errors="replace").strip().splitlines() or ["no output"]
            raise MsdmError(f"graphviz `dot -T{fmt}` failed (exit {result.returncode}): "
                            f"{lines[0]}")
        with atomic_write(out, "wb") as f:
            f.write(result.stdout)
    except subprocess.TimeoutExpired:
        raise MsdmError(f"graphviz `dot -T{fmt}` took longer than {DOT_TIMEOUT:.0f} s") from None
    except OSError as e:
        raise MsdmError(f"cannot write the picture: {describe_os_error(e)}") from None
    return out
