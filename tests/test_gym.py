"""The Gymnasium environment ``msdm/ShelfMapping-v0`` (msdm_drake.gym): spaces, Gymnasium's
checker, determinism, masking, invalid actions, a vector env, and a push through it."""

from pathlib import Path

import gymnasium
import numpy as np
import pytest
from gymnasium.utils.env_checker import check_env

import msdm_drake.gym  # noqa: F401  (registers the environment)
from msdm_drake.errors import MsdmError
from msdm_drake.eval.episode import WALL_SCENE
from msdm_drake.gym.shelf_mapping_env import InvalidActionError, ShelfMappingEnv
from msdm_drake.learning.completion_model import CompletionModel
from msdm_drake.learning.push_model import PushModel
from msdm_drake.mapping.grid import VoxelGrid

GRID = VoxelGrid(0.02)
HANDCRAFTED = "experiments/scenes/handcrafted"
WALL_SCENE_FILE = "experiments/scenes/handcrafted/hc_00_wall.yaml"
V = 36  # the tall compartment's views (the code default station)


@pytest.fixture(scope="module")
def scenario_file(tmp_path_factory):
    """A scenario on the 2 cm grid with small untrained models (fast episodes)."""
    folder = tmp_path_factory.mktemp("gym")
    CompletionModel.create(GRID, base_channels=4, levels=2).save(folder / "c.pt", {})
    PushModel.create(GRID).save(folder / "p.pt", {})
    path = folder / "scenarios.yaml"
    path.write_text(f"default:\n  voxel_size: {GRID.voxel_size}\n"
                    f"  completion_weights: {folder / 'c.pt'}\n"
                    f"  push_weights: {folder / 'p.pt'}\n")
    return str(path)


@pytest.fixture
def env(scenario_file, monkeypatch, request):
    monkeypatch.chdir(request.config.rootpath)
    env = ShelfMappingEnv(scenario_file=scenario_file, scenes=HANDCRAFTED, budget=3)
    yield env
    env.close()


def test_spaces_are_documented_float32_and_bounded(env):
    k = env.config.policy.k_pushes
    assert env.action_space == gymnasium.spaces.Discrete(V + k)
    shapes = {name: space.shape for name, space in env.observation_space.spaces.items()}
    assert shapes == {"occupancy": (8, 40, 20), "uncertainty": (8, 40, 20),
                      "semantics": (15, 40, 20), "views": (V, 5), "pushes": (k, 6),
                      "joints": (6,), "step": (1,)}
    for space in env.observation_space.spaces.values():
        assert space.dtype == np.float32 and space.is_bounded()
    obs, info = env.reset(seed=0)
    assert env.observation_space.contains(obs)
    assert info["action_mask"].shape == (V + k,) and info["action_mask"][:V].all()
    assert (obs["uncertainty"] == 1.0).all() and (obs["step"] == 0).all()  # The prior.


def test_gymnasiums_checker_passes(env):
    # The checker steps one sample of the unmasked action space, drawn without a seed of its
    # own: seeded here so that it is a view (a push the belief does not offer is an error).
    env.action_space.seed(1)
    check_env(env, skip_render_check=True)


def test_the_same_seed_gives_the_same_episode(env):
    def run(seed):
        obs, info = env.reset(seed=seed)
        out, rewards = [obs], []
        for _ in range(3):
            obs, reward, terminated, truncated, info = env.step(
                int(np.flatnonzero(info["action_mask"])[0]))
            out.append(obs)
            rewards.append(reward)
        return out, rewards, terminated, truncated, info

    first, again = run(5), run(5)
    for a, b in zip(first[0], again[0]):
        for name in a:
            np.testing.assert_array_equal(a[name], b[name], err_msg=name)
    assert first[1] == again[1] and first[2:4] == (False, True)  # Truncated at the budget.
    record = first[4]["record"]
    assert record["budget"] == 3 and [s["action"] for s in record["steps"]] == ["view"] * 3
    assert first[1][0] == pytest.approx(record["steps"][0]["occ_iou"])  # IoU gain from 0.


def test_visited_views_are_masked_and_invalid_actions_are_errors(env):
    _, info = env.reset(seed=1)
    _, _, _, _, info = env.step(7)
    mask = info["action_mask"]
    assert not mask[7] and mask[:V].sum() == V - 1 and (mask == env.action_masks()).all()
    with pytest.raises(InvalidActionError, match="action 7 is not valid now.*visited"):
        env.step(7)
    with pytest.raises(InvalidActionError, match="push candidate 0 does not exist"):
        env.step(V)
    with pytest.raises(InvalidActionError, match="outside 0"):
        env.step(V + env.num_pushes)
    with pytest.raises(InvalidActionError, match="not an integer"):
        env.step("seven")
    env.step(8)  # The episode goes on after the refused actions.


def test_a_failed_simulation_truncates_the_episode_and_names_it(env, monkeypatch):
    """A simulation that raises during an action (a push's contact diverging, as SceneGraph's
    non-finite pose error) ends that episode, truncated, and training can reset."""
    obs, _ = env.reset(seed=1)
    runner = env._runner

    def diverge(until=None):
        raise RuntimeError("SceneGraph encountered a non-finite value (e.g., NaN or infinity)"
                           " on a pose input port.\nmore")

    monkeypatch.setattr(runner, "advance", diverge)
    with pytest.warns(RuntimeWarning, match="simulation failed at step 1 of scene"):
        after, reward, terminated, truncated, info = env.step(3)
    assert truncated and not terminated and reward == 0.0
    assert f"episode seed {runner.seed}, action 3" in info["error"]
    assert "non-finite value" in info["error"] and "more" not in info["error"]
    assert env.observation_space.contains(after) and not info["action_mask"].any()
    assert all((after[k] == obs[k]).all() for k in obs)
    with pytest.raises(MsdmError, match="call reset"):
        env.step(4)
    env.reset(seed=1)
    env.step(4)


def test_bad_settings_are_errors(scenario_file):
    with pytest.raises(MsdmError, match="reward must be one of"):
        ShelfMappingEnv(scenario_file=scenario_file, scenes="random", reward="score")
    with pytest.raises(MsdmError, match="neither a scene file, a folder of scene files nor one of"):
        ShelfMappingEnv(scenario_file=scenario_file, scenes="no_such_folder")


def test_entropy_reward_and_a_generated_scene(scenario_file):
    env = ShelfMappingEnv(scenario_file=scenario_file, scenes="random", budget=1,
                          reward="entropy")
    try:
        _, info = env.reset(seed=2)
        _, reward, terminated, truncated, info = env.step(0)
        assert reward > 0 and truncated and not terminated
        assert info["record"]["scene"].startswith("random")
    finally:
        env.close()


def test_a_vector_of_two_environments_steps(scenario_file, monkeypatch, request):
    monkeypatch.chdir(request.config.rootpath)
    envs = gymnasium.vector.SyncVectorEnv(
        [lambda: gymnasium.make("msdm/ShelfMapping-v0", scenario_file=scenario_file,
                                scenes=HANDCRAFTED, budget=2) for _ in range(2)])
    try:
        obs, infos = envs.reset(seed=[0, 1])
        assert obs["occupancy"].shape == (2, 8, 40, 20)
        obs, rewards, terminated, truncated, infos = envs.step(np.array([0, 1]))
        assert rewards.shape == (2,) and not truncated.any()
        _, _, _, truncated, _ = envs.step(np.array([2, 3]))
        assert truncated.all()
    finally:
        envs.close()


def test_a_push_through_the_environment(monkeypatch, request):
    """The tall compartment at 1 cm with its trained models: after three views of a wall
    scene the environment offers planned pushes; taking one executes it in the physics."""
    monkeypatch.chdir(request.config.rootpath)
    env = ShelfMappingEnv(scenario_name="tall_compartment", scenes=WALL_SCENE, budget=8)
    try:
        _, info = env.reset(seed=0)
        for view in (0, 15, 30):
            _, _, _, _, info = env.step(view)
        pushes = np.flatnonzero(info["action_mask"][V:])
        assert pushes.size, "no planned push offered after three views"
        obs, _, _, _, info = env.step(V + int(pushes[0]))
        assert info["metrics"]["action"] == "push" and "push" in info["metrics"]
        assert info["action_mask"][:V].all()  # After a push every view may be taken again.
        assert env.observation_space.contains(obs)
    finally:
        env.close()


POLICY_FILE = '''
import numpy as np

def load_policy(argument=""):
    """The first valid action (a view: no pushes are offered with untrained models)."""
    def act(observation, action_mask):
        assert observation["occupancy"].dtype == np.float32
        return int(np.flatnonzero(action_mask)[int(argument or 0)])
    return act

def not_a_policy():
    return 3
'''


def test_msdm_evaluate_runs_a_learned_policy_as_an_agent(tmp_path, scenario_file,
                                                         monkeypatch, request):
    """A batch agent from a callable (observation, action_mask) -> action: its episodes
    follow it (the second valid action is the second view not yet visited), and bad specs
    are config errors naming the problem."""
    from msdm_drake.eval.batch import run_batch
    from msdm_drake.eval.batch_config import load_batch
    from msdm_drake.eval.results import read_results

    monkeypatch.chdir(request.config.rootpath)
    (tmp_path / "policy.py").write_text(POLICY_FILE)
    folder = Path(scenario_file).parent
    weights = (f"completion_weights: {folder / 'c.pt'}, push_weights: {folder / 'p.pt'}")
    batch_file = tmp_path / "batch.yaml"

    def write(learned: str) -> None:
        batch_file.write_text(
            f"results: {tmp_path / 'results.jsonl'}\nscenario_name: tall_compartment\n"
            f"voxel_size: 0.02\nbudgets: [2]\nscene_sets:\n"
            f"  - {{name: tiny, files: [{WALL_SCENE_FILE}]}}\nagents:\n"
            f"  - {{name: first_valid, {learned}, {weights}}}\n")

    write(f"learned_policy: {tmp_path / 'policy.py'}:load_policy, "
          f"learned_policy_argument: '1'")
    summary = run_batch(load_batch(batch_file), progress=False)
    assert summary.failed_runs == 0
    (record,) = read_results(tmp_path / "results.jsonl").records
    assert (record["agent"], record["policy"]) == ("first_valid", "learned")
    assert [s["view"] for s in record["steps"]] == [1, 2]
    for learned, message in (
            (f"learned_policy: {tmp_path / 'none.py'}:load_policy", "does not exist"),
            (f"learned_policy: {tmp_path / 'policy.py'}:missing", "has no function missing"),
            (f"learned_policy: {tmp_path / 'policy.py'}:not_a_policy", "not a callable"),
            ("learned_policy: no_colon", "expected FILE.py:FUNCTION"),
            (f"agent: msm, learned_policy: {tmp_path / 'policy.py'}:load_policy",
             "agent or learned_policy, not both")):
        write(learned)
        with pytest.raises(MsdmError, match=message):
            load_batch(batch_file)
