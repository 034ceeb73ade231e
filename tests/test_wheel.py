"""The wheel carries what the package needs at run time: every module, the shipped weights and
their model cards, the scenario file and the demo scenes (``pip install .``, not editable,
then ``msdm demo`` from any folder)."""

import subprocess
import sys
import zipfile
from pathlib import Path

REPO = Path(__file__).resolve().parents[1]


def test_the_wheel_holds_the_modules_weights_scenarios_and_demo_scenes(tmp_path):
    subprocess.run([sys.executable, "-m", "pip", "wheel", "-q", "--no-deps", "-w",
                    str(tmp_path), str(REPO)], check=True, capture_output=True, timeout=600)
    (wheel,) = tmp_path.glob("msdm_drake-*.whl")
    names = set(zipfile.ZipFile(wheel).namelist())
    modules = {str(p.relative_to(REPO)) for p in (REPO / "msdm_drake").rglob("*.py")}
    assert modules <= names, sorted(modules - names)[:5]
    shipped = {p.name for p in (REPO / "models").iterdir() if p.suffix in (".pt", ".json")}
    assert {"completion.pt", "completion_plain.pt", "completion_pushed.pt", "push.pt"} <= shipped
    assert {f"msdm_drake/models/{n}" for n in shipped} <= names
    assert {"msdm_drake/scenarios/episode.scenarios.yaml", "msdm_drake/scenarios/hc_16_corner.yaml",
            "msdm_drake/scenarios/hc_00_wall.yaml"} <= names
    with zipfile.ZipFile(wheel) as z:  # The files themselves, not links to the checkout.
        assert z.read("msdm_drake/scenarios/hc_16_corner.yaml") == (
            REPO / "experiments/scenes/handcrafted/hc_16_corner.yaml").read_bytes()
        assert z.read("msdm_drake/models/push.pt") == (REPO / "models/push.pt").read_bytes()
