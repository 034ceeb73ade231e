"""Long runs hold: an episode's Diagram (station, belief, planner, displays) is freed when the
episode ends, and a station's old diagram when it gets a new scene (pydrake keeps Python
systems alive otherwise; see ``msdm_drake.lifetime``). ``tests/soak.py`` measures the
memory of 50 episodes; this checks the cause cheaply (2 cm grid, budget 1)."""

import gc
import weakref

import numpy as np
import pytest
from pydrake.systems.framework import DiagramBuilder, LeafSystem

from msdm_drake.eval.episode import run_episode
from msdm_drake.lifetime import release_diagram, weak_callback
from msdm_drake.scene.scene_file import Scene, SceneObject
from msdm_drake.scene.station import FramePoseSystem, ShelfStation
from msdm_drake.systems.belief_system import BeliefSystem
from msdm_drake.systems.belief_visualizer import BeliefVisualizer
from msdm_drake.systems.episode_diagram import EpisodeConfig, StatusHud
from msdm_drake.systems.planner_system import PlannerSystem

SCENE = Scene((SceneObject("master_chef_can", (0.0, 0.14, 0.0)),), "can")


@pytest.fixture()
def instances(monkeypatch):
    """Weak references to every instance of the package's LeafSystems made meanwhile."""
    made = []
    for cls in (FramePoseSystem, BeliefSystem, PlannerSystem, StatusHud, BeliefVisualizer):
        def init(self, *args, _init=cls.__init__, **kwargs):
            _init(self, *args, **kwargs)
            made.append((type(self).__name__, weakref.ref(self)))
        monkeypatch.setattr(cls, "__init__", init)
    return made


def _alive(made) -> list[str]:
    gc.collect()
    return [name for name, ref in made if ref() is not None]


def test_an_episode_frees_its_systems(instances):

    config = EpisodeConfig(voxel_size=0.02)
    record = run_episode(SCENE, "random", 1, 0, config, kinematic_views=True, print_status=True)
    assert record["final"]["steps"] == 1
    assert {name for name, _ in instances} == {"FramePoseSystem", "BeliefSystem",
                                               "PlannerSystem", "StatusHud"}
    assert _alive(instances) == []


def test_a_new_scene_frees_the_old_station_diagram(instances):
    station = ShelfStation(SCENE)
    first = list(instances)
    station.set_scene(Scene())
    assert _alive(first) == []
    assert station.camera_pose().translation().shape == (3,)  # The new diagram works.
    assert _alive(instances) == ["FramePoseSystem"]


class _Counter(LeafSystem):
    """A system whose callback is held weakly, as the package's systems do theirs."""

    def __init__(self):
        super().__init__()
        self.payload = np.zeros(10**6)
        self.DeclareVectorOutputPort("y", 1, weak_callback(self._calc))

    def _calc(self, context, output):
        output.SetFromVector([1.0])


def test_release_diagram_frees_a_python_system():
    system = _Counter()
    ref = weakref.ref(system)
    builder = DiagramBuilder()
    builder.ExportOutput(builder.AddSystem(system).get_output_port(), "y")
    diagram = builder.Build()
    assert diagram.GetOutputPort("y").Eval(diagram.CreateDefaultContext())[0] == 1.0
    assert release_diagram(diagram) >= 3  # The diagram, its builder, the system.
    del builder, diagram, system
    gc.collect()
    assert ref() is None
