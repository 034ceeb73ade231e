"""Scenes as one push left them: the ``pushed`` kind of ``msdm generate maps``.

v_o learns its shapes from the scenes it is trained on. Settled, sampled scenes show objects
standing where the sampler put them; a push shoves a row together and tips bottles over, and
v_o completes such a scene worse than the scene before the push (while the naive map of it is
as good; the archived ``experiments/pushed_scene_maps.py``, git tag
``archive/research-log``). A ``pushed`` scene for seed ``s`` is the settled random (even
``s``) or structured (odd ``s``) scene of seed ``s`` after one push made as the push dataset
makes its pushes (``generate_pushes``): candidates sampled from the naive
belief of 3 random views, planned in the sampler's order from the arm at the last of them,
the first whose execution completes executed in the simulated station. Objects it pushes off
the shelf are left out of the scene. A seed whose scene is empty or has no executable push
moves on to the seed ``s + generate_pushes.RETRY_SEED_STRIDE`` (at most ``ATTEMPTS`` seeds).
"""

from __future__ import annotations

from dataclasses import asdict

import numpy as np

from msdm_drake.data.generate_pushes import (
    RETRY_SEED_STRIDE,
    PushWorker,
    execute_first,
    prepare_pushes,
)
from msdm_drake.data.push_execution import ExecutionConfig
from msdm_drake.errors import MsdmError
from msdm_drake.planning.push_sampler import DEFAULT_PUSH_CANDIDATES, PushSamplerConfig
from msdm_drake.scene.scene_file import Scene
from msdm_drake.scene.settle import sample_settled_scene
from msdm_drake.scene.station import StationConfig

#: Views of the naive belief the push is sampled from.
VIEWS_BEFORE = 3
#: Seeds tried per pushed scene.
ATTEMPTS = 3


def pushed_generation() -> dict:
    """The settings every pushed scene shares, for a dataset manifest's ``generation``: the
    retry stride, attempts, belief views, the station's plant step and the sampling and
    execution settings (as ``generate_pushes.generation_record`` records them)."""
    return {"retry_seed_stride": RETRY_SEED_STRIDE, "attempts": ATTEMPTS,
            "views_before": VIEWS_BEFORE, "time_step": StationConfig().plant.time_step,
            "sampler": {**asdict(PushSamplerConfig()), "k": DEFAULT_PUSH_CANDIDATES},
            "execution": {k: v for k, v in asdict(ExecutionConfig()).items()
                          if k != "realtime_rate"}}


class PushedScenes:
    """Makes pushed scenes with one push dataset worker's station and planner (one per
    process)."""

    def __init__(self, voxel_size: float = 0.01, station: StationConfig | None = None):
        self.worker = PushWorker(voxel_size, station)

    def scene(self, seed: int) -> Scene:
        """The pushed scene of ``seed`` (module docstring).

        Raises:
            MsdmError: when none of the ``ATTEMPTS`` seeds gave an executed push.
        """
        reasons = []
        for attempt in range(ATTEMPTS):
            scene_seed = seed + attempt * RETRY_SEED_STRIDE
            pushed, reason = self._try(scene_seed)
            if pushed is not None:
                return pushed
            reasons.append(f"seed {scene_seed}: {reason}")
        raise MsdmError(f"pushed scene {seed}: no push could be executed ({'; '.join(reasons)})")

    def _try(self, seed: int) -> tuple[Scene | None, str]:
        scene = sample_settled_scene(("random", "structured")[seed % 2], seed,
                                     clear_height=self.worker.station.config.clear_height).scene
        if not scene.objects:
            return None, "the settled scene is empty"
        worker = self.worker
        worker.station.set_scene(scene)
        rng = np.random.default_rng([seed, 1])
        _, _, candidates = prepare_pushes(worker.station, worker.grid, rng, VIEWS_BEFORE,
                                          PushSamplerConfig())
        if not candidates:
            return None, "no push candidates in the belief"
        chosen, outcome, _ = execute_first(worker.station, worker.planner, candidates,
                                           ExecutionConfig())
        if chosen is None:
            return None, f"none of {len(candidates)} candidates was executed"
        return outcome.scene, ""
