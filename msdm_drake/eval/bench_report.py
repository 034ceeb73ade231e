"""Writes a ``msdm bench`` result: ``bench.json``, ``bench.md`` (tables) and ``bench.png``.

``bench.png`` plots how each cost grows with the voxel count (2 cm / 1 cm / 5 mm: 10 k /
128 k / 1 M voxels) and the information gain with |V|, on log axes, seconds.
"""

from __future__ import annotations

import json
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt


def _ms(seconds) -> str:
    return "–" if seconds is None else f"{seconds * 1e3:.1f}"


def markdown(result: dict) -> str:
    """The headline figures, the targets and the scaling tables as Markdown."""
    head = result["headline"]
    m = result["machine"]
    integration, ig = head["integration"], head["information_gain"]
    lines = [f"# msdm bench ({result['scene']}, frames from views {result['frames']})", "",
             (f"{m['cores']} cores, load average {m['load_average_1min']} at the start, "
             f"device {m['device']}, torch {m['torch']} ({m['torch_threads']} threads, "
             f"OMP_NUM_THREADS={m['omp_num_threads']}), drake {m['drake']}; "
             f"whole run {result['wall_s']:.0f} s. Median wall times, warm-up excluded."), "",
             (f"## Headline: {head['voxel_size'] * 1000:g} mm, |V| = {head['views']}, "
             f"K = {head['k']}"), "",
             "| Target | Value | Limit | Met |", "|---|---|---|---|"]
    for t in head["targets"]:
        value = "–" if t["value"] is None else f"{t['value']:.3g}"
        lines.append(f"| {t['target']} | {value} | {t['kind']} {t['limit']:g} | "
                     f"{'yes' if t['met'] else 'no'} |")
    occ = integration.get("occupied", {})
    band = integration.get("occupied_surface_band", {})
    nan = float("nan")
    lines += ["", "| What | ms |", "|---|---|",
              (f"| naive integration of one {integration['pixels']}-pixel frame (default "
              f"surface_band rule) | {_ms(integration['naive_s'])} |"),
              (f"| naive integration, end_point rule (OctoMap's) | "
              f"{_ms(integration.get('naive_end_point_s'))} |"),
              (f"| OctoMap insertPointCloud, same {integration.get('octomap_rays', '–')} rays "
              f"(ratio {integration.get('ratio', nan):.0f}x and occupied IoU "
              f"{occ.get('iou', nan):.2f} against end_point; "
              f"{integration.get('ratio_surface_band', nan):.0f}x and IoU "
              f"{band.get('iou', nan):.2f}, within one voxel "
              f"{band.get('within_one_voxel', nan):.2f}, against surface_band) | "
              f"{_ms(integration.get('octomap_s'))} |"),
              f"| OIG precomputation ({ig['steps']} ray steps) | {_ms(ig['build_s'])} |",
              f"| OIG all {ig['views']} views | {_ms(ig['views_s'])} |",
              f"| OIG all view pairs | {_ms(ig['pairs_s'])} |",
              f"| OIG all views on K = {ig['batch_k']} beliefs | {_ms(ig['batch_s'])} |"]
    ref = ig.get("reference")
    if ref:
        lines += [(f"| per-ray Python reference, all views (ratio {ref['views_ratio']:.0f}x) | "
                  f"{_ms(ref['views_s'])} |"),
                  (f"| reference, all pairs (from {ref['pairs_measured']} measured; ratio "
                  f"{ref['pairs_ratio']:.0f}x; largest relative difference "
                  f"{ref['max_rel_diff']:.1e}) | {_ms(ref['pairs_all_s'])} |")]
    net, push, decision = head["networks"], head["pushes"], head["decision"]
    lines += [f"| v_o inference ({net['weights'].split(' (')[0]} weights) | {_ms(net['v_o_s'])} |",
              f"| v_a inference, K = {net['v_a_k']} | {_ms(net['v_a_s'])} |",
              f"| push sampling, K = {push['k']} | {_ms(push['sampling_s'])} |",
              (f"| push planning of {push['candidates']:g} candidates ({push['planned']:g} "
              f"planned) | {_ms(push['planning_s'])} |"),
              (f"| one msdm decision ({decision['views']} views, K = {decision['k']}, at step "
               f"{decision.get('step', 1)}) | {_ms(decision['total_s'])} |")]
    for stage, seconds in decision["stages_s"].items():
        if stage != "total":
            lines.append(f"| &nbsp;&nbsp;{stage} | {_ms(seconds)} |")
    execution = head.get("push_execution", {})
    for r in execution.get("runs", []):
        lines.append(f"| one simulated push: {r['sim_s']:.1f} s simulated, "
                     f"{r['simulated_objects']} of {r['objects']} objects awake | "
                     f"{_ms(r['wall_s'])} |")
    if "episode" in head:
        e = head["episode"]
        lines.append(f"| msdm episode on {e['scene']}: {e['steps']} "
                     f"steps, {e['pushes']} pushes, stop {e['stop']} | {_ms(e['wall_s'])} |")
    lines += ["", "## Scaling (ms)", "",
              ("| voxel | naive | OctoMap | v_o | v_a (K) | sampling | planning | decision | "
              "weights |"), "|---|---|---|---|---|---|---|---|---|"]
    for row in result["scaling"]:
        i, n, p, d = row["integration"], row["networks"], row["pushes"], row["decision"]
        lines.append(f"| {row['voxel_size'] * 1000:g} mm | {_ms(i['naive_s'])} | "
                     f"{_ms(i.get('octomap_s'))} | {_ms(n['v_o_s'])} | {_ms(n['v_a_s'])} | "
                     f"{_ms(p['sampling_s'])} | {_ms(p['planning_s'])} | {_ms(d['total_s'])} | "
                     f"{n['weights'].split(' (')[0]} |")
    lines += ["", ("| voxel | \\|V\\| | ray steps | precompute | all views | all pairs | "
              "K beliefs |"), "|---|---|---|---|---|---|---|"]
    for row in result["scaling"]:
        for g in row["information_gain"]:
            lines.append(f"| {row['voxel_size'] * 1000:g} mm | {g['views']} | {g['steps']} | "
                         f"{_ms(g['build_s'])} | {_ms(g['views_s'])} | {_ms(g['pairs_s'])} | "
                         f"{_ms(g['batch_s'])} |")
    lines += ["", "Peak resident memory (MiB) after each part: "
              + ", ".join(f"{k} {v:.0f}" for k, v in result["peak_memory_mb"].items()), ""]
    return "\n".join(lines)


def plot(result: dict, path: Path) -> None:
    """``bench.png``: cost against voxel count, and information gain against |V|."""
    rows = sorted(result["scaling"], key=lambda r: -r["voxel_size"])
    voxels = [0.8 * 0.4 * 0.4 / r["voxel_size"] ** 3 for r in rows]
    fig, (left, right) = plt.subplots(1, 2, figsize=(11, 4.2))
    series = {"naive integration": [r["integration"]["naive_s"] for r in rows],
              "OctoMap insertPointCloud": [r["integration"].get("octomap_s") for r in rows],
              "v_o": [r["networks"]["v_o_s"] for r in rows],
              "v_a (K)": [r["networks"]["v_a_s"] for r in rows],
              "push planning (K)": [r["pushes"]["planning_s"] for r in rows],
              "msdm decision": [r["decision"]["total_s"] for r in rows]}
    for name, values in series.items():
        if all(v is not None for v in values):
            left.plot(voxels, values, "o-", label=name)
    left.set(xscale="log", yscale="log", xlabel="voxels (2 cm, 1 cm, 5 mm)", ylabel="seconds",
             title="Cost per frame / decision")
    left.legend(fontsize=8)
    for row in rows:
        ig = sorted(row["information_gain"], key=lambda g: g["views"])
        label = f"{row['voxel_size'] * 1000:g} mm"
        right.plot([g["views"] for g in ig], [g["views_s"] for g in ig], "o-",
                   label=f"all views, {label}")
        right.plot([g["views"] for g in ig], [g["pairs_s"] for g in ig], "s--",
                   label=f"all pairs, {label}")
    right.set(xscale="log", yscale="log", xlabel="|V|", ylabel="seconds",
              title="Occlusion-aware information gain")
    right.legend(fontsize=7, ncol=2)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def write_bench(result: dict, out: str | Path) -> dict[str, Path]:
    """Writes ``bench.json``, ``bench.md`` and ``bench.png`` into ``out`` (made if needed)."""
    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    files = {"json": out / "bench.json", "markdown": out / "bench.md", "plot": out / "bench.png"}
    files["json"].write_text(json.dumps(result, indent=1) + "\n")
    files["markdown"].write_text(markdown(result))
    plot(result, files["plot"])
    return files
