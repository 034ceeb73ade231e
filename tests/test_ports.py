"""Nothing listens where it should not: a headless ``msdm run`` and ``msdm evaluate
--workers 2`` open no socket at all, and ``msdm run --meshcat`` listens on loopback only.

While the command runs, its process group's sockets (``/proc/PID/fd`` -> ``socket:[inode]``)
are looked up in ``/proc/net/{tcp,tcp6,udp,udp6}`` every 20 ms. (Ray's local
backend, an optional extra, starts its own servers; it is not tested here.)
"""

import os
import socket
import subprocess
import sys
import time
from pathlib import Path

import pytest

from msdm_drake.scene.scene_file import Scene, SceneObject, save_scene

ENV = {**os.environ, "OMP_NUM_THREADS": "1"}
LOOPBACK = {"127.0.0.1", "::1"}
pytestmark = pytest.mark.skipif(not Path("/proc/net/tcp").exists(), reason="needs Linux /proc")


def _address(hex_address: str) -> tuple[str, int]:
    """``/proc/net/tcp`` ``0100007F:1B58`` -> ("127.0.0.1", 7000) (tcp6 likewise)."""
    host, port = hex_address.split(":")
    raw = bytes.fromhex(host)
    # The kernel prints each 32-bit word in host (little-endian) order.
    raw = b"".join(raw[i:i + 4][::-1] for i in range(0, len(raw), 4))
    family = socket.AF_INET if len(raw) == 4 else socket.AF_INET6
    text = socket.inet_ntop(family, raw)
    return text.removeprefix("::ffff:"), int(port, 16)


def _group_sockets(pgid: int) -> set[str]:
    """Socket inodes held by the processes of process group ``pgid``."""
    inodes = set()
    for pid in filter(str.isdigit, os.listdir("/proc")):
        try:
            stat = Path(f"/proc/{pid}/stat").read_text()
            if int(stat.rsplit(")", 1)[1].split()[2]) != pgid:
                continue
            for fd in os.listdir(f"/proc/{pid}/fd"):
                link = os.readlink(f"/proc/{pid}/fd/{fd}")
                if link.startswith("socket:["):
                    inodes.add(link[8:-1])
        except OSError:  # The process or fd went away meanwhile.
            continue
    return inodes


def _bound(inodes: set[str]) -> set[tuple[str, str, int]]:
    """(protocol, address, port) of the TCP sockets listening and the UDP sockets bound."""
    found = set()
    for protocol in ("tcp", "tcp6", "udp", "udp6"):
        for line in Path(f"/proc/net/{protocol}").read_text().splitlines()[1:]:
            fields = line.split()
            listening = fields[3] == "0A" if protocol.startswith("tcp") else True
            if fields[9] in inodes and listening:
                found.add((protocol, *_address(fields[1])))
    return found


def _watch(args: list[str], cwd: Path) -> set[tuple[str, str, int]]:
    """Runs ``msdm args`` to its end; every socket its process group listened on."""
    process = subprocess.Popen([sys.executable, "-m", "msdm_drake.cli", *args], cwd=cwd,
                               env=ENV, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE,
                               start_new_session=True)
    seen = set()
    try:
        deadline = time.monotonic() + 300
        while process.poll() is None:
            assert time.monotonic() < deadline, "the command did not end"
            seen |= _bound(_group_sockets(process.pid))
            time.sleep(0.02)
        assert process.returncode == 0, process.stderr.read().decode()[-3000:]
    finally:
        if process.poll() is None:
            process.kill()
        process.stderr.close()
    return seen


@pytest.fixture(scope="module")
def scene(tmp_path_factory):
    root = tmp_path_factory.mktemp("ports")
    save_scene(Scene((SceneObject("master_chef_can", (0.0, 0.14, 0.0)),), "can"),
               root / "can.yaml")
    (root / "episode.yaml").write_text("default:\n  voxel_size: 0.02\n")
    return root


def _run(scene: Path, *extra: str) -> list[str]:
    return ["run", "--scene", str(scene / "can.yaml"), "--agent", "random", "--budget", "2",
            "--seed", "0", "--scenario-file", str(scene / "episode.yaml"), "--kinematic-views",
            *extra]


def test_headless_run_opens_no_socket(scene):
    assert _watch(_run(scene), scene) == set()


def test_meshcat_listens_on_loopback_only(scene):
    seen = _watch(_run(scene, "--meshcat"), scene)
    assert seen, "Meshcat's server was never seen listening"
    assert {address for _, address, _ in seen} <= LOOPBACK, seen


def test_evaluate_with_worker_processes_opens_no_socket(scene):
    config = scene / "batch.yaml"
    config.write_text(f"results: {scene / 'results.jsonl'}\nscenario_name: tall_compartment\n"
                      f"voxel_size: 0.02\nbudgets: [1]\n"
                      f"repeats: 2\nscene_sets:\n  - name: one\n    files: [{scene / 'can.yaml'}]\n"
                      "agents:\n  - name: random\n")
    assert _watch(["evaluate", "--config", str(config), "--workers", "2", "--no-progress"],
                  scene) == set()


def test_another_meshcat_host_is_passed_to_drake():
    from msdm_drake.systems.scene_viewer import localhost_meshcat

    assert localhost_meshcat("127.0.0.1").web_url().startswith("http://127.0.0.1:")
