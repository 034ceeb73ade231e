"""Screenshot of a live episode in Meshcat, taken by headless Chromium (the README's picture).

    python tools/screenshot_demo.py --out diagrams/demo_meshcat.png   # from the repository root

It builds the episode Diagram (as ``msdm run --scene experiments/scenes/handcrafted/
hc_16_corner.yaml --agent msdm --budget 10 --seed 0 --meshcat --kinematic-views`` does) with
Meshcat on localhost, simulates it until ``--steps`` actions have been taken and drawn (shelf,
objects, the arm at its last view, the belief's voxels, the status line in the controls
panel), waits until the Meshcat page is served and then, with the episode paused mid-way and
this process keeping Meshcat alive, opens the page in headless Chromium and saves a
screenshot. The rest of the episode is not run.

Chromium is driven over its DevTools pipe (``--remote-debugging-pipe``), not with
``--screenshot --virtual-time-budget``: virtual time does not wait for Meshcat's websocket,
so that shot caught a half-drawn robot. Here the shot is taken once the page is connected and
``--settle`` real seconds have passed. The camera and the see-through objects are set after
the browser connects (Meshcat replays its scene tree to a new client, but not the camera
target, and an opacity set before the meshes arrive would miss them).

Needs Chromium (Debian: ``apt-get install chromium``; ``--chromium PATH`` for another
Chrome-like browser). WebGL runs on Chromium's software renderer (SwiftShader): no GPU and no X
display needed. Any agent works (``--agent msdm``, the default, needs the shipped weights). On
a loaded machine the page takes longer to draw: raise ``--settle`` if the shot is empty.
"""

from __future__ import annotations

import argparse
import base64
import dataclasses
import json
import os
import shutil
import subprocess
import sys
import tempfile
import time
import urllib.request
from pathlib import Path

import numpy as np
from pydrake.systems.analysis import Simulator

from msdm_drake.errors import MsdmError
from msdm_drake.eval.episode import DEMO_SCENE, locate, make_agent
from msdm_drake.scene.scene_file import load_scene
from msdm_drake.systems.episode_diagram import (
    build_episode_diagram,
    load_episode_config,
)
from msdm_drake.systems.scene_viewer import localhost_meshcat

#: Browsers tried in this order when ``--chromium`` is not given.
BROWSERS = ("chromium", "chromium-browser", "google-chrome", "google-chrome-stable")
#: Meshcat camera position and target in the shelf frame S (m): in front of the robot, to its
#: right and above, looking into the shelf.
CAMERA_S = (0.65, -0.8, 0.6)
TARGET_S = (-0.1, 0.0, 0.12)
#: Chromium's flags (headless, no sandbox, no GPU: WebGL on SwiftShader, nothing online).
CHROMIUM_FLAGS = ("--headless", "--no-sandbox", "--disable-gpu", "--disable-quic",
                  "--no-first-run", "--disable-background-networking",
                  "--disable-component-update", "--disable-sync", "--hide-scrollbars",
                  "--use-angle=swiftshader", "--enable-unsafe-swiftshader")


def find_browser(path: str | None) -> str:
    for name in ([path] if path else BROWSERS):
        found = shutil.which(name)
        if found:
            return found
    raise MsdmError(f"no Chromium found ({path or ', '.join(BROWSERS)}); install it "
                    f"(Debian: `apt-get install chromium`) or pass --chromium PATH")


def wait_served(url: str, timeout: float = 30.0) -> None:
    """Returns once ``url`` answers an HTTP GET with status 200."""
    deadline = time.monotonic() + timeout
    while True:
        try:
            with urllib.request.urlopen(url, timeout=2.0) as response:
                if response.status == 200 and response.read(64):
                    return
        except OSError:
            pass
        if time.monotonic() > deadline:
            raise MsdmError(f"Meshcat page {url} not served after {timeout:.0f} s")
        time.sleep(0.2)


class DevTools:
    """Chromium's DevTools protocol over ``--remote-debugging-pipe`` (JSON messages ending in
    NUL on the child's fds 3 (in) and 4 (out))."""

    def __init__(self, browser: str, flags: list[str], timeout: float):
        to_child, self._write = os.pipe()
        self._read, from_child = os.pipe()
        self._log = tempfile.TemporaryFile("w+")  # noqa: SIM115 (closed in close())
        # bash (dash takes one-digit fds only) puts the two pipe ends on fds 3 and 4, then
        # becomes the browser.
        script = f'exec "$0" "$@" 3<&{to_child} 4>&{from_child} {to_child}<&- {from_child}>&-'
        self.process = subprocess.Popen(
            ["/bin/bash", "-c", script, browser, *flags, "--remote-debugging-pipe"],
            pass_fds=(to_child, from_child), stdin=subprocess.DEVNULL, stdout=self._log,
            stderr=self._log)
        os.close(to_child)
        os.close(from_child)
        self._buffer, self._next_id = b"", 0
        self._deadline = time.monotonic() + timeout
        self.browser = browser

    def call(self, method: str, session: str | None = None, **params) -> dict:
        """Sends one command and returns its result (events in between are dropped)."""
        self._next_id += 1
        message = {"id": self._next_id, "method": method, "params": params}
        if session:
            message["sessionId"] = session
        os.write(self._write, json.dumps(message).encode() + b"\0")
        while True:
            while b"\0" not in self._buffer:
                if time.monotonic() > self._deadline:
                    raise MsdmError(f"{self.browser}: no answer to {method} in time")
                chunk = os.read(self._read, 1 << 20)
                if not chunk:
                    raise MsdmError(f"{self.browser} exited during {method}: {self.log_tail()}")
                self._buffer += chunk
            raw, self._buffer = self._buffer.split(b"\0", 1)
            reply = json.loads(raw)
            if reply.get("id") == self._next_id:
                if "error" in reply:
                    raise MsdmError(f"{self.browser}: {method} failed: "
                                    f"{reply['error'].get('message')}")
                return reply.get("result", {})

    def log_tail(self) -> str:
        self._log.seek(0)
        return (self._log.read().strip().splitlines() or ["no output"])[-1]

    def close(self) -> None:
        if self.process.poll() is None:
            try:
                self.call("Browser.close")
            except (MsdmError, OSError):
                pass
            try:
                self.process.wait(timeout=10)
            except subprocess.TimeoutExpired:
                self.process.kill()
                self.process.wait()
        for fd in (self._write, self._read):
            os.close(fd)
        self._log.close()


def screenshot(browser: str, url: str, out: Path, size: tuple[int, int], meshcat,
               on_connect, settle: float, timeout: float = 120.0) -> None:
    """Opens ``url`` in headless Chromium, waits until ``meshcat`` has it as a client and
    ``settle`` s more, runs ``on_connect()``, waits a second and saves a PNG of the page."""
    width, height = size
    with tempfile.TemporaryDirectory(prefix="msdm-chromium-") as profile:
        tools = DevTools(browser, [*CHROMIUM_FLAGS, f"--user-data-dir={profile}",
                                   f"--window-size={width},{height}"], timeout)
        try:
            target = tools.call("Target.createTarget", url="about:blank")["targetId"]
            session = tools.call("Target.attachToTarget", targetId=target,
                                 flatten=True)["sessionId"]
            tools.call("Emulation.setDeviceMetricsOverride", session, width=width,
                       height=height, deviceScaleFactor=1, mobile=False)
            before = meshcat.GetNumActiveConnections()
            tools.call("Page.navigate", session, url=url)
            deadline = time.monotonic() + timeout
            while meshcat.GetNumActiveConnections() <= before:
                if time.monotonic() > deadline:
                    raise MsdmError(f"{browser} never connected to Meshcat at {url}")
                time.sleep(0.1)
            time.sleep(settle)  # The scene tree and meshes arrive and are drawn.
            on_connect()
            # Open the controls panel (it holds the status line), folders closed; harmless if
            # it fails.
            tools.call("Runtime.evaluate", session, expression=(
                "try { viewer.gui.open(); Object.values(viewer.gui.__folders)"
                ".forEach(f => f.close()); } catch (e) {}"))
            time.sleep(1.0)
            data = tools.call("Page.captureScreenshot", session, format="png")["data"]
        finally:
            tools.close()
    out.parent.mkdir(parents=True, exist_ok=True)
    out.write_bytes(base64.b64decode(data))


def style(meshcat, episode, object_opacity: float) -> None:
    """No floor grid or world axes; the objects see-through, so the voxels show."""
    meshcat.SetProperty("/Grid", "visible", False)
    meshcat.SetProperty("/Axes", "visible", False)
    plant = episode.station.plant
    for body in episode.station.object_bodies:
        name = plant.GetModelInstanceName(plant.get_body(body).model_instance())
        meshcat.SetProperty(f"/drake/illustration/{name}", "modulated_opacity", object_opacity)


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--scene", default=DEMO_SCENE, help="scene file (default: the demo's)")
    parser.add_argument("--agent", default="msdm",
                        choices=["random", "rmc", "msm", "msdm", "vpp"])
    parser.add_argument("--budget", type=int, default=10)
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--steps", type=int, default=4,
                        help="take the screenshot once this many actions are done")
    parser.add_argument("--simulated-views", action="store_true",
                        help="move the arm between views in simulation (default: kinematic)")
    parser.add_argument("--config", help="episode scenario YAML (default: diagrams/episode.yaml)")
    parser.add_argument("--out", default="diagrams/demo_meshcat.png")
    parser.add_argument("--size", default="1280x800", help="browser window, WIDTHxHEIGHT")
    parser.add_argument("--settle", type=float, default=15.0,
                        help="seconds between the browser connecting and the shot")
    parser.add_argument("--object-opacity", type=float, default=0.3,
                        help="opacity of the objects (1: opaque; lower shows the voxels)")
    parser.add_argument("--chromium", help="browser executable (default: chromium)")
    args = parser.parse_args(argv)
    try:
        size = tuple(int(v) for v in args.size.lower().split("x"))
        if len(size) != 2 or min(size) < 1:
            raise MsdmError(f"--size must be WIDTHxHEIGHT, got {args.size!r}")
        if args.steps < 1 or args.steps > args.budget:
            raise MsdmError(f"--steps must be in 1..--budget, got {args.steps}")
        browser = find_browser(args.chromium)
        config = load_episode_config(args.config)
        config = dataclasses.replace(config, budget=args.budget, meshcat=True)
        config.planner = dataclasses.replace(config.planner,
                                             kinematic_views=not args.simulated_views)
        scene = load_scene(locate(args.scene, "scene file"))
        policy, completion = make_agent(args.agent, config)
        policy.reset(args.seed)

        meshcat = localhost_meshcat()
        X_WS = config.station.placement.X_WS
        episode = build_episode_diagram(scene, policy, config, meshcat, completion)
        simulator = Simulator(episode.diagram)
        context = simulator.get_mutable_context()
        planner_context = episode.planner.GetMyContextFromRoot(context)
        simulator.Initialize()
        started = time.perf_counter()
        while True:
            state = episode.planner.get_state(planner_context)
            if len(state.records) >= args.steps or state.phase == "done":
                break
            if context.get_time() >= config.max_sim_time:
                raise MsdmError(f"episode still at {len(state.records)} steps at the "
                                f"simulated-time limit {config.max_sim_time} s")
            simulator.AdvanceTo(context.get_time() + 0.25)
        episode.diagram.ForcedPublish(context)  # Draw the belief and status of this instant.
        print(f"{len(state.records)} of {args.budget} actions after {context.get_time():.1f} s "
              f"simulated ({time.perf_counter() - started:.1f} s wall); phase {state.phase}",
              flush=True)

        def on_connect():
            meshcat.SetCameraPose(X_WS.multiply(np.array(CAMERA_S)),
                                  X_WS.multiply(np.array(TARGET_S)))
            style(meshcat, episode, args.object_opacity)
            meshcat.Flush()

        url = meshcat.web_url()
        wait_served(url)
        out = Path(args.out)
        screenshot(browser, url, out, size, meshcat, on_connect, args.settle)
        print(f"{out}: screenshot of {url} ({size[0]}x{size[1]})", flush=True)
    except MsdmError as e:
        print(f"screenshot_demo: error: {e}", file=sys.stderr)
        return 2
    return 0


if __name__ == "__main__":
    sys.exit(main())
