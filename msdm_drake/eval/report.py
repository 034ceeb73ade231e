"""``msdm report RESULTS... --out DIR``: Markdown and PNG figures from evaluation results.

Reads one or more results files (:mod:`~msdm_drake.eval.results`; the last record of a key
wins, failed records are listed, not averaged) and writes to ``DIR``:

* ``report.md``: what was read (files, records, failures, sessions with command, wall time
  and cores from each file's ``.meta.json``), the tables below, the paper comparison (the paper's
  figures each marked *met* or *MISSED* with ours), and the figures;
* ``fig3.png``: the Fig. 3 analogue: occupancy IoU, semantic mIoU, occupancy ECE and
  semantic mECE per agent, one row per scene set, budgets side by side, mean ± std over
  the episodes (scenes x repeats);
* ``table1.png`` and a table: the Table I analogue: ``msm`` with the evidential vs the
  plain completion model (agents whose ``policy`` is ``msm``, told apart by the
  ``evidential`` flag of their completion model's card), pooled over the scene sets, the
  paper's published numbers beside ours;
* ``reliability.png``: reliability diagrams of the final beliefs at each agent's largest
  budget (pooled per-bin sums of ``final.reliability``), occupancy and semantics per scene
  set;
* ``steps.png``: occupancy IoU and semantic mIoU versus step (mean ± std over the
  episodes run at the largest budget; an episode that stopped early keeps its last value);
* a table of paired differences (:mod:`~msdm_drake.eval.paired`): per scene set and
  budget, msdm − msm, msdm − vpp and msm − rmc, and Table I's evidential − plain msm, per
  metric the mean over the scenes of the per-scene difference with its 95 % bootstrap
  interval and the scenes won / lost, which says whether a difference between two agents'
  means is more than the scenes' noise;
* a table of the pushes (:func:`push_effects`): per pushing agent the share of episodes
  with a push, pushes per episode and the occupancy IoU before and after each push;
* ``summary.json``: every number of the tables.

The paper's Fig. 3 is a plot whose values are not in its text; the report sets beside ours
what the text states (msdm above 0.90 occupancy IoU after five steps; msdm best on accuracy
and calibration) and Table I's numbers, which are in the text.
"""

from __future__ import annotations

import json
import math
from collections import defaultdict
from contextlib import contextmanager
from pathlib import Path

import numpy as np

from msdm_drake.errors import MsdmError
from msdm_drake.eval.paired import paired_difference, scene_means
from msdm_drake.eval.results import (
    failed,
    latest_records,
    read_results,
    write_json_atomic,
)
from msdm_drake.mapping.metrics import LOWER_IS_BETTER, MAP_METRICS, pooled_occupancy_iou
from msdm_drake.planning.agents import AGENTS

METRICS = MAP_METRICS
LABELS = {"occ_iou": "Occ. IoU ↑", "sem_miou": "Sem. mIoU ↑", "occ_ece": "Occ. ECE ↓",
          "sem_mece": "Sem. mECE ↓"}
#: Table I of the paper (Information Gain + map completion agent, i.e. msm):
#: (kind, budget) -> (occ IoU, sem mIoU, occ ECE, sem mECE).
PAPER_TABLE1 = {
    ("plain", 5): (0.8570, 0.6104, 0.0370, 0.3411),
    ("evidential", 5): (0.8750, 0.6968, 0.0109, 0.2470),
    ("plain", 10): (0.8927, 0.6899, 0.0257, 0.2683),
    ("evidential", 10): (0.8859, 0.7423, 0.0074, 0.2062),
}
#: The paper's claim on Fig. 3 (Sec. III-C): msdm's occupancy IoU after five steps.
PAPER_MSDM_IOU_AT_5 = 0.90
#: The paper's protocol (experiments/fig3.yaml): scenes and repeats of random and rmc.
FULL_PROTOCOL_SCENES = 126
FULL_PROTOCOL_REPEATS = 4
#: The paired comparisons of the report, (first, second) agent: the full agent against its
#: ablation without pushes and against the other pushing agent, and view selection against
#: random views (both with v_o).
PAIRED = (("msdm", "msm"), ("msdm", "vpp"), ("msm", "rmc"))


def _side_meta(path: Path) -> dict | None:
    stem = path.name.removesuffix(".jsonl")
    meta = path.with_name(stem + ".meta.json")
    try:
        return json.loads(meta.read_text())
    except (OSError, ValueError):
        return None


def load(paths: list[str | Path]) -> dict:
    """Reads the results files: ``ok`` and ``failed`` records (last per key), ``bad_lines``
    per file and each file's meta (or None)."""
    records, bad, metas = [], {}, {}
    for p in paths:
        p = Path(p)
        if not p.is_file():
            raise MsdmError(f"{p}: no such results file")
        r = read_results(p)
        records.extend(r.records)
        if r.bad_lines:
            bad[str(p)] = r.bad_lines
        metas[str(p)] = _side_meta(p)
    latest = latest_records(records)
    ok = [r for r in latest if not failed(r)]
    if not latest:
        raise MsdmError(f"{', '.join(map(str, paths))}: no episode records")
    return {"ok": ok, "failed": [r for r in latest if failed(r)], "bad_lines": bad,
            "meta": metas}


def _order_agents(names) -> list[str]:
    names = list(dict.fromkeys(names))
    known = [a for a in AGENTS if a in names]
    return known + sorted(n for n in names if n not in known)


def _stats(values) -> dict:
    v = np.array([x for x in values if x is not None and math.isfinite(x)], float)
    if v.size == 0:
        return {"mean": None, "std": None, "n": 0}
    return {"mean": float(v.mean()), "std": float(v.std(ddof=1)) if v.size > 1 else 0.0,
            "n": int(v.size)}


def aggregate(records: list[dict]) -> dict:
    """``{scene_set: {agent: {budget: {metric: {"mean", "std", "n"}}}}}`` of the finals."""
    groups = defaultdict(list)
    for r in records:
        groups[(r.get("scene_set", "all"), r["agent"], int(r["budget"]))].append(r)
    out: dict = {}
    for (s, a, b), rs in sorted(groups.items(), key=lambda kv: (kv[0][0], kv[0][2])):
        out.setdefault(s, {}).setdefault(a, {})[b] = {
            m: _stats([r["final"].get(m) for r in rs]) for m in METRICS}
        out[s][a][b]["episodes"] = len(rs)
        out[s][a][b]["ended_on_error"] = sum(bool(r["final"].get("error")) for r in rs)
    return out


def authors_metrics(records: list[dict]) -> dict:
    """``{scene_set: {agent: {budget: {...}}}}`` of the authors' figures, from the records
    that carry them: ``occ_iou_pooled`` (:func:`~msdm_drake.mapping.metrics.
    pooled_occupancy_iou` over the finals' ``occ_confusion``, with ``n``), and the mean
    hidden-object recalls (``hidden_occ_recall``, ``hidden_sem_recall``: mean, std, n over the
    episodes that had hidden objects; ``hidden_objects``: mean count per episode)."""
    groups = defaultdict(list)
    for r in records:
        if "occ_confusion" in r["final"]:
            groups[(r.get("scene_set", "all"), r["agent"], int(r["budget"]))].append(r)
    out: dict = {}
    for (s, a, b), rs in sorted(groups.items()):
        out.setdefault(s, {}).setdefault(a, {})[b] = {
            "occ_iou_pooled": pooled_occupancy_iou([r["final"]["occ_confusion"] for r in rs]),
            "n": len(rs),
            "hidden_objects": float(np.mean([len(r["final"].get("hidden_objects", []))
                                             for r in rs])),
            **{m: _stats([r["final"].get(m) for r in rs])
               for m in ("hidden_occ_recall", "hidden_sem_recall")}}
    return out


def push_effects(records: list[dict]) -> dict:
    """``{scene_set: {agent: {budget: {...}}}}`` of the pushing agents (policy msdm or vpp, or
    any episode with a push): ``episodes``, ``push_rate`` (the share of episodes with at
    least one push), ``pushes_per_episode``, ``pushes`` (n), and over the pushes the mean
    occupancy IoU change across the push's step (``iou_change_push``: the map after the push
    minus the map before it) and across the push and the step after it
    (``iou_change_push_and_next``), each ``{"mean", "std", "n"}``."""
    groups = defaultdict(list)
    for r in records:
        pushes = [i for i, st in enumerate(r["steps"]) if st.get("action") == "push"]
        if pushes or r.get("policy", r["agent"]) in ("msdm", "vpp"):
            groups[(r.get("scene_set", "all"), r["agent"], int(r["budget"]))].append(
                (r, pushes))
    out: dict = {}
    for (s, a, b), rs in sorted(groups.items()):
        one, two = [], []
        for r, pushes in rs:
            iou = [st.get("occ_iou") for st in r["steps"]]
            for i in pushes:
                before = iou[i - 1] if i > 0 else None
                if before is None or iou[i] is None:
                    continue
                one.append(iou[i] - before)
                if i + 1 < len(iou) and iou[i + 1] is not None:
                    two.append(iou[i + 1] - before)
        counts = [len(p) for _, p in rs]
        out.setdefault(s, {}).setdefault(a, {})[b] = {
            "episodes": len(rs), "push_rate": float(np.mean([c > 0 for c in counts])),
            "pushes_per_episode": float(np.mean(counts)), "pushes": int(sum(counts)),
            "iou_change_push": _stats(one), "iou_change_push_and_next": _stats(two)}
    return out


def _fmt(stat: dict | None, digits: int = 3) -> str:
    if not stat or stat.get("mean") is None:
        return "–"
    return f"{stat['mean']:.{digits}f} ± {stat['std']:.{digits}f}"


def _mean(summary, s, a, b, m):
    try:
        return summary[s][a][b][m]["mean"]
    except KeyError:
        return None


# Table I.


def table1_agents(records: list[dict]) -> dict:
    """``{"evidential": name, "plain": name}`` of the msm agents, by their completion model's
    evidential flag (an agent named ``msm`` preferred for the evidential one)."""
    kinds: dict[str, list[str]] = {"evidential": [], "plain": []}
    for r in records:
        if r.get("policy", r["agent"]) != "msm":
            continue
        flag = (r.get("models") or {}).get("completion", {}).get("evidential")
        if flag is None:
            continue
        names = kinds["evidential" if flag else "plain"]
        if r["agent"] not in names:
            names.append(r["agent"])
    out = {}
    for kind, names in kinds.items():
        if names:
            out[kind] = "msm" if "msm" in names else names[0]
    return out


def table1(records: list[dict]) -> dict:
    """The Table I analogue: ``{(kind, budget): {metric: stats}}`` pooled over scene sets,
    and the agent names used."""
    agents = table1_agents(records)
    rows = {}
    for kind, name in agents.items():
        by_budget = defaultdict(list)
        for r in records:
            if r["agent"] == name:
                by_budget[int(r["budget"])].append(r)
        for b, rs in by_budget.items():
            rows[(kind, b)] = {m: _stats([r["final"].get(m) for r in rs]) for m in METRICS}
            rows[(kind, b)]["episodes"] = len(rs)
    return {"agents": agents, "rows": rows}


# The paper comparison.


def paper_comparison(summary: dict, t1: dict) -> list[dict]:
    """The paper's figures against ours: ``[{"target", "status": met|MISSED|n/a, "detail"}]``."""
    out = []

    def add(target, ok, detail):
        out.append({"target": target, "status": "n/a" if ok is None else
                    ("met" if ok else "MISSED"), "detail": detail})

    for s in summary:
        chain = ("msdm", "msm", "rmc", "random")
        values = [_mean(summary, s, a, 10, "occ_iou") for a in chain]
        target = f"{s}, budget 10: occ IoU msdm ≥ msm > rmc > random"
        if any(v is None for v in values):
            add(target, None, "not all four agents at budget 10 on this set")
        else:
            ok = values[0] >= values[1] > values[2] > values[3]
            add(target, ok, ", ".join(f"{a} {v:.3f}" for a, v in zip(chain, values)))
    for s in summary:
        a, b = _mean(summary, s, "msdm", 10, "occ_iou"), _mean(summary, s, "vpp", 10, "occ_iou")
        if None not in (a, b):
            add(f"{s}, budget 10: occ IoU msdm ≥ vpp", a >= b, f"msdm {a:.3f}, vpp {b:.3f}")
    for s in summary:
        v = _mean(summary, s, "msdm", 5, "occ_iou")
        if v is not None:
            add(f"{s}, budget 5: msdm occ IoU ≥ {PAPER_MSDM_IOU_AT_5:.2f} (paper's claim)",
                v >= PAPER_MSDM_IOU_AT_5, f"msdm {v:.3f}")
    rows = t1["rows"]
    for b in sorted({b for _, b in rows}):
        e, p = rows.get(("evidential", b)), rows.get(("plain", b))
        target = f"budget {b}: evidential msm lower occ ECE and sem mECE than plain (Table I)"
        if not e or not p or None in (e["occ_ece"]["mean"], p["occ_ece"]["mean"],
                                      e["sem_mece"]["mean"], p["sem_mece"]["mean"]):
            add(target, None, "need both msm variants")
            continue
        ok = (e["occ_ece"]["mean"] < p["occ_ece"]["mean"]
              and e["sem_mece"]["mean"] < p["sem_mece"]["mean"])
        add(target, ok, f"occ ECE {e['occ_ece']['mean']:.4f} vs {p['occ_ece']['mean']:.4f}, "
                        f"sem mECE {e['sem_mece']['mean']:.4f} vs {p['sem_mece']['mean']:.4f}")
    if not rows:
        add("evidential msm better calibrated than plain (Table I)", None,
            "no msm runs with both an evidential and a plain completion model")
    return out


# Paired differences.


def _scene_key(r: dict) -> tuple:
    return (r.get("scene_set", "all"), r["scene"])


def _paired_row(first: list[dict], second: list[dict]) -> dict:
    out = {}
    for m in METRICS:
        a = scene_means(first, lambda r: r["final"].get(m), _scene_key)
        b = scene_means(second, lambda r: r["final"].get(m), _scene_key)
        if set(a) & set(b):
            out[m] = paired_difference(a, b, higher_is_better=m not in LOWER_IS_BETTER
                                       ).to_dict()
    return out


def paired(records: list[dict], t1: dict) -> list[dict]:
    """The paired differences of :data:`PAIRED` per scene set and budget, and of Table I's
    evidential against plain msm per budget (pooled over the sets): ``[{"scene_set",
    "budget", "first", "second", metric: PairedDifference dict}]``, rows whose agents share
    no scene left out."""
    groups = defaultdict(list)
    for r in records:
        groups[(r.get("scene_set", "all"), r["agent"], int(r["budget"]))].append(r)
    sets = list(dict.fromkeys(s for s, _, _ in groups))
    budgets = sorted({b for _, _, b in groups})
    rows = []
    for s in sets:
        for b in budgets:
            for first, second in PAIRED:
                row = _paired_row(groups.get((s, first, b), []), groups.get((s, second, b), []))
                if row:
                    rows.append({"scene_set": s, "budget": b, "first": first,
                                 "second": second, **row})
    names = t1["agents"]
    if "evidential" in names and "plain" in names:
        for b in budgets:
            pooled = {k: [r for s in sets for r in groups.get((s, names[k], b), [])]
                      for k in ("evidential", "plain")}
            row = _paired_row(pooled["evidential"], pooled["plain"])
            if row:
                rows.append({"scene_set": "pooled", "budget": b, "first": names["evidential"],
                             "second": names["plain"], **row})
    return rows


def _fmt_diff(d: dict | None) -> str:
    if not d:
        return "–"
    digits = 3 if abs(d["mean"]) >= 0.01 or d["high"] - d["low"] >= 0.01 else 4
    return (f"{d['mean']:+.{digits}f} [{d['low']:+.{digits}f}, {d['high']:+.{digits}f}] "
            f"{d['better']}/{d['worse']}")


# Reliability and steps.


def reliability(records: list[dict]) -> dict:
    """``{scene_set: {agent: {"budget", "occ": bins, "sem": bins}}}`` pooled over the
    episodes at each agent's largest budget; bins ``{"mean_p", "accuracy", "count", "ece"}``."""
    pooled: dict = {}
    largest = defaultdict(int)
    for r in records:
        if r["final"].get("reliability"):
            key = (r.get("scene_set", "all"), r["agent"])
            largest[key] = max(largest[key], int(r["budget"]))
    for r in records:
        rel = r["final"].get("reliability")
        key = (r.get("scene_set", "all"), r["agent"])
        if not rel or int(r["budget"]) != largest[key]:
            continue
        slot = pooled.setdefault(key[0], {}).setdefault(key[1], {"budget": largest[key]})
        for part in ("occ", "sem"):
            sums = slot.setdefault(part, {k: np.zeros(rel["bins"]) for k in
                                          ("count", "sum_p", "sum_y")})
            for k in sums:
                sums[k] += np.asarray(rel[part][k], float)
    out: dict = {}
    for s, agents in pooled.items():
        for a, slot in agents.items():
            entry = {"budget": slot["budget"]}
            for part in ("occ", "sem"):
                c, sp, sy = slot[part]["count"], slot[part]["sum_p"], slot[part]["sum_y"]
                with np.errstate(invalid="ignore", divide="ignore"):
                    mean_p = np.where(c > 0, sp / c, np.nan)
                    acc = np.where(c > 0, sy / c, np.nan)
                used = c > 0
                ece = float(np.sum(c[used] * np.abs(mean_p[used] - acc[used])) / c.sum()) \
                    if c.sum() else None
                entry[part] = {"count": c.astype(int).tolist(),
                               "mean_p": [None if np.isnan(x) else float(x) for x in mean_p],
                               "accuracy": [None if np.isnan(x) else float(x) for x in acc],
                               "ece": ece}
            out.setdefault(s, {})[a] = entry
    return out


def step_curves(records: list[dict], metric: str) -> dict:
    """``{scene_set: {agent: {"budget", "mean": [...], "std": [...], "n"}}}``: ``metric``
    after steps 1..budget of the episodes run at each agent's largest budget."""
    largest = defaultdict(int)
    for r in records:
        if "derived_from" not in r:
            key = (r.get("scene_set", "all"), r["agent"])
            largest[key] = max(largest[key], int(r["budget"]))
    rows = defaultdict(list)
    for r in records:
        key = (r.get("scene_set", "all"), r["agent"])
        if "derived_from" in r or int(r["budget"]) != largest[key] or not r["steps"]:
            continue
        values = [s.get(metric) for s in r["steps"]][:largest[key]]
        values = [np.nan if v is None else float(v) for v in values]
        values += [values[-1]] * (largest[key] - len(values))
        rows[key].append(values)
    out: dict = {}
    for (s, a), vs in rows.items():
        v = np.array(vs, float)
        out.setdefault(s, {})[a] = {"budget": largest[(s, a)],
                                    "mean": np.nanmean(v, axis=0).tolist(),
                                    "std": (np.nanstd(v, axis=0, ddof=1) if len(v) > 1
                                            else np.zeros(v.shape[1])).tolist(),
                                    "n": len(vs)}
    return out


# Figures.


def _plt():
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    return plt


@contextmanager
def _figure(path: Path, rows: int, cols: int, figsize: tuple[float, float],
            title: str | None = None):
    """A figure of ``rows`` x ``cols`` panels (size in inches): yields ``(plt, axes)``, axes
    indexed ``[row][col]``, then writes the PNG to ``path`` (110 dpi, ``title`` above)."""
    plt = _plt()
    fig, axes = plt.subplots(rows, cols, figsize=figsize, squeeze=False)
    try:
        yield plt, axes
        if title:
            fig.suptitle(title, fontsize=10)
        fig.tight_layout()
        fig.savefig(path, dpi=110)
    finally:
        plt.close(fig)


def _panel(ax, title: str, *, legend: bool = True, grid_axis: str = "both",
           xlabel: str | None = None, ylabel: str | None = None,
           unit_x: bool = False, unit_y: bool = False) -> None:
    """Title (font size 9), axis labels, [0, 1] limits, a light grid and a legend."""
    if unit_x:
        ax.set_xlim(0, 1)
    if unit_y:
        ax.set_ylim(0, 1)
    if xlabel:
        ax.set_xlabel(xlabel)
    if ylabel:
        ax.set_ylabel(ylabel)
    ax.set_title(title, fontsize=9)
    ax.grid(axis=grid_axis, alpha=0.3)
    if legend:
        ax.legend(fontsize=7)


def _mean_std(stat: dict) -> tuple[float, float]:
    """A ``_stats`` entry's mean (NaN without one) and std (0 without one), for a bar."""
    return (np.nan if stat.get("mean") is None else stat["mean"],
            0.0 if stat.get("std") is None else stat["std"])


def _agent_lines(per_agent: dict, agents: list[str], cmap):
    """``(agent, entry, colour)`` for each of ``agents`` with an entry in ``per_agent``; the
    colour is fixed by the agent's place in ``agents``."""
    for k, a in enumerate(agents):
        entry = per_agent.get(a)
        if entry:
            yield a, entry, cmap(k % 10)


def _fig3(summary: dict, sets: list[str], agents: list[str], budgets: list[int],
          path: Path) -> None:
    with _figure(path, len(sets), len(METRICS), (4.2 * len(METRICS), 3.2 * len(sets)),
                 "Fig. 3 analogue: mean ± std over episodes") as (plt, axes):
        width = 0.8 / max(1, len(budgets))
        colors = plt.get_cmap("Blues")(np.linspace(0.45, 0.9, max(1, len(budgets))))
        for i, s in enumerate(sets):
            for j, m in enumerate(METRICS):
                ax = axes[i][j]
                for k, b in enumerate(budgets):
                    means, stds = zip(*(_mean_std(summary.get(s, {}).get(a, {}).get(b, {})
                                                  .get(m, {})) for a in agents))
                    x = np.arange(len(agents)) + (k - (len(budgets) - 1) / 2) * width
                    ax.bar(x, list(means), width, yerr=list(stds), capsize=2, color=colors[k],
                           label=f"budget {b}")
                if m == "occ_iou" and s == "random":
                    ax.axhline(PAPER_MSDM_IOU_AT_5, color="tab:red", ls="--", lw=1,
                               label="paper: msdm > 0.90 at 5")
                ax.set_xticks(np.arange(len(agents)), agents, rotation=30, fontsize=8)
                _panel(ax, f"{s}: {LABELS[m]}", legend=i == 0 and j == 0, grid_axis="y",
                       unit_y=m in ("occ_iou", "sem_miou"))


def _table1_fig(t1: dict, path: Path) -> None:
    budgets = sorted({b for _, b in t1["rows"]} | {b for _, b in PAPER_TABLE1})
    series = [("ours evidential", "evidential", False, "tab:blue"),
              ("ours plain", "plain", False, "tab:orange"),
              ("paper evidential", "evidential", True, "tab:blue"),
              ("paper plain", "plain", True, "tab:orange")]
    width = 0.2
    with _figure(path, 1, len(METRICS), (3.6 * len(METRICS), 3.0),
                 "Table I analogue: msm with evidential vs plain completion") as (_, axes):
        for j, m in enumerate(METRICS):
            ax = axes[0][j]
            for k, (label, kind, paper, color) in enumerate(series):
                vals, errs = [], []
                for b in budgets:
                    if paper:
                        v = PAPER_TABLE1.get((kind, b))
                        vals.append(np.nan if v is None else v[METRICS.index(m)])
                        errs.append(0.0)
                    else:
                        mean, std = _mean_std(t1["rows"].get((kind, b), {}).get(m, {}))
                        vals.append(mean)
                        errs.append(std)
                x = np.arange(len(budgets)) + (k - 1.5) * width
                ax.bar(x, vals, width, yerr=None if paper else errs, capsize=2, color=color,
                       alpha=0.5 if paper
                       else 0.95, hatch="//" if paper else None, label=label)
            ax.set_xticks(np.arange(len(budgets)), [f"budget {b}" for b in budgets], fontsize=8)
            _panel(ax, LABELS[m], legend=j == 0, grid_axis="y")


def _reliability_fig(rel: dict, sets: list[str], agents: list[str], path: Path) -> None:
    with _figure(path, len(sets), 2, (9, 3.8 * len(sets))) as (plt, axes):
        cmap = plt.get_cmap("tab10")
        for i, s in enumerate(sets):
            for j, (part, title) in enumerate((("occ", "occupancy"), ("sem", "semantics"))):
                ax = axes[i][j]
                ax.plot([0, 1], [0, 1], color="gray", ls=":", lw=1)
                for a, entry, color in _agent_lines(rel.get(s, {}), agents, cmap):
                    d = entry[part]
                    x = [np.nan if v is None else v for v in d["mean_p"]]
                    y = [np.nan if v is None else v for v in d["accuracy"]]
                    ece = "–" if d["ece"] is None else f"{d['ece']:.3f}"
                    ax.plot(x, y, "o-", ms=3, color=color,
                            label=f"{a} (b{entry['budget']}, ECE {ece})")
                _panel(ax, f"{s}: {title}, final belief", xlabel="mean predicted probability",
                       ylabel="fraction positive", unit_x=True, unit_y=True)


def _steps_fig(curves: dict, sets: list[str], agents: list[str], path: Path) -> None:
    with _figure(path, len(sets), 2, (10, 3.4 * len(sets))) as (plt, axes):
        cmap = plt.get_cmap("tab10")
        for i, s in enumerate(sets):
            for j, metric in enumerate(("occ_iou", "sem_miou")):
                ax = axes[i][j]
                for a, c, color in _agent_lines(curves[metric].get(s, {}), agents, cmap):
                    t = np.arange(1, len(c["mean"]) + 1)
                    mean, std = np.array(c["mean"]), np.array(c["std"])
                    ax.plot(t, mean, "o-", ms=3, color=color, label=f"{a} (n={c['n']})")
                    ax.fill_between(t, mean - std, mean + std, color=color, alpha=0.15)
                if metric == "occ_iou" and s == "random":
                    ax.axhline(PAPER_MSDM_IOU_AT_5, color="tab:red", ls="--", lw=1)
                _panel(ax, f"{s}: {LABELS[metric]} vs step", xlabel="step", unit_y=True)


# The report.


def _cost(records: list[dict]) -> dict:
    """Mean and total wall seconds of the runs (not the derived records) per agent."""
    per = defaultdict(list)
    for r in records:
        if "derived_from" not in r and r["final"].get("wall_s") is not None:
            per[r["agent"]].append(float(r["final"]["wall_s"]))
    return {a: {"runs": len(v), "mean_s": float(np.mean(v)), "total_s": float(np.sum(v))}
            for a, v in per.items()}


def make_report(paths: list[str | Path], out: str | Path) -> dict:
    """Writes the report (module docstring) to ``out``; returns ``summary.json``'s content.

    Raises:
        MsdmError: a missing results file, or no records at all.
    """
    data = load(paths)
    ok = data["ok"]
    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    sets = list(dict.fromkeys(r.get("scene_set", "all") for r in ok))
    agents = _order_agents(r["agent"] for r in ok)
    budgets = sorted({int(r["budget"]) for r in ok})
    summary = aggregate(ok)
    authors = authors_metrics(ok)
    t1 = table1(ok)
    goals = paper_comparison(summary, t1)
    pairs = paired(ok, t1)
    rel = reliability(ok)
    curves = {m: step_curves(ok, m) for m in ("occ_iou", "sem_miou")}
    cost = _cost(ok)
    pushes = push_effects(ok)

    figures = {}
    if ok:
        _fig3(summary, sets, agents, budgets, out / "fig3.png")
        figures["fig3"] = "fig3.png"
        if t1["rows"]:
            _table1_fig(t1, out / "table1.png")
            figures["table1"] = "table1.png"
        if rel:
            _reliability_fig(rel, [s for s in sets if s in rel], agents,
                             out / "reliability.png")
            figures["reliability"] = "reliability.png"
        if any(curves[m] for m in curves):
            _steps_fig(curves, sets, agents, out / "steps.png")
            figures["steps"] = "steps.png"

    md = _markdown(paths, data, sets, agents, budgets, summary, t1, goals, pairs, rel, cost,
                   figures, authors, pushes)
    (out / "report.md").write_text(md, encoding="utf-8")
    result = {"results": [str(p) for p in paths], "records": len(ok),
              "failed": len(data["failed"]), "scene_sets": sets, "agents": agents,
              "budgets": budgets, "fig3": summary, "authors_metrics": authors,
              "table1": {"agents": t1["agents"],
                         "rows": {f"{k}_{b}": v for (k, b), v in t1["rows"].items()},
                         "paper": {f"{k}_{b}": dict(zip(METRICS, v))
                                   for (k, b), v in PAPER_TABLE1.items()}},
              "paper_comparison": goals, "paired": pairs, "reliability": rel, "steps": curves,
              "pushes": pushes, "cost": cost, "figures": figures}
    write_json_atomic(out / "summary.json", result)
    return result


def _markdown(paths, data, sets, agents, budgets, summary, t1, goals, pairs, rel, cost,
              figures, authors, pushes) -> str:
    ok, bad = data["ok"], data["failed"]
    lines = ["# Evaluation report", ""]
    lines.append(f"Results: {', '.join(f'`{p}`' for p in paths)}: {len(ok)} episode records "
                 f"({sum('derived_from' not in r for r in ok)} run, "
                 f"{sum('derived_from' in r for r in ok)} read from the first steps of a "
                 f"longer episode), {len(bad)} failed.")
    errors = sum(bool(r["final"].get("error")) for r in ok)
    if errors:
        lines.append(f"{errors} episodes ended on an error (no motion to a view, time "
                     f"limit) and count with the metrics they had then.")
    for p, lines_bad in data["bad_lines"].items():
        lines.append(f"`{p}`: skipped unreadable lines {lines_bad}.")
    lines.append("")
    sessions = [(p, s) for p, m in data["meta"].items() if m for s in m.get("sessions", [])]
    if sessions:
        lines += ["## Runs", "", "| results | command | backend | workers | cores | runs | "
                  "wall | interrupted |", "|---|---|---|---|---|---|---|---|"]
        for p, s in sessions:
            lines.append(f"| `{Path(p).name}` | `{s.get('command', '')}` | {s.get('backend')} "
                         f"| {s.get('workers') or 1} | {s.get('cores')} | {s.get('runs')} | "
                         f"{_duration(s.get('wall_s'))} | {s.get('interrupted')} |")
        total = sum(s.get("wall_s") or 0.0 for _, s in sessions)
        lines += ["", f"Wall time over all sessions: {_duration(total)}.", ""]

    lines += ["## Fig. 3 analogue", "",
              "Mean ± std over the episodes of each scene set (scenes × repeats; `n` episodes)."
              " The paper's Fig. 3 values are not in its text; it states that msdm beats "
              "every baseline on accuracy and calibration on both scene sets and budgets, "
              f"and that msdm reaches over {PAPER_MSDM_IOU_AT_5:.0%} occupancy IoU after "
              "five steps (dashed line).", ""]
    if "fig3" in figures:
        lines += [f"![Fig. 3 analogue]({figures['fig3']})", ""]
    for s in sets:
        lines += [f"### {s}", "", "| agent | budget | n | " + " | ".join(
            LABELS[m] for m in METRICS) + " |", "|---|---|---|" + "---|" * len(METRICS)]
        for a in agents:
            for b in budgets:
                row = summary.get(s, {}).get(a, {}).get(b)
                if not row:
                    continue
                lines.append(f"| {a} | {b} | {row['episodes']} | " + " | ".join(
                    _fmt(row[m], 3) for m in METRICS) + " |")
        lines.append("")

    lines += ["## The authors' figures", ""]
    if authors:
        lines += ["The authors' occupancy figure (the mean of the occupied and the free class "
                  "IoU, each pooled over every voxel of the scene set's final maps) and the "
                  "hidden-object recall: of the objects no candidate view saw at the start, "
                  "the share of their voxels mapped occupied and of their top-down columns "
                  "labelled with their class (mean ± std over the episodes that had hidden "
                  "objects).", "",
                  "| scene set | agent | budget | n | occ. IoU (pooled) | hidden objects | "
                  "hidden occ. recall | hidden sem. recall |", "|---|---|---|---|---|---|---|---|"]
        for s, a, b, row in _cells(authors, sets, agents, budgets):
            lines.append(f"| {s} | {a} | {b} | {row['n']} | {row['occ_iou_pooled']:.3f} | "
                         f"{row['hidden_objects']:.1f} | {_fmt(row['hidden_occ_recall'])} | "
                         f"{_fmt(row['hidden_sem_recall'])} |")
        lines.append("")
    else:
        lines += ["No records with the authors' figures (records made before they were "
                  "added).", ""]

    lines += ["## Table I analogue", ""]
    if t1["rows"]:
        names = ", ".join(f"{k}: `{v}`" for k, v in t1["agents"].items())
        lines += [f"msm with the evidential and the plain completion model ({names}), pooled "
                  f"over the scene sets; ours mean ± std, the paper's published value in "
                  f"brackets.", "",
                  "| Model (budget) | n | " + " | ".join(LABELS[m] for m in METRICS) + " |",
                  "|---|---|" + "---|" * len(METRICS)]
        for b in sorted({b for _, b in t1["rows"]} | {b for _, b in PAPER_TABLE1}):
            for kind, label in (("plain", "Non-Evidential"), ("evidential", "Evidential")):
                row = t1["rows"].get((kind, b))
                paper = PAPER_TABLE1.get((kind, b))
                cells = []
                for i, m in enumerate(METRICS):
                    ours = _fmt(row[m], 4) if row else "–"
                    cells.append(f"{ours} ({paper[i]:.4f})" if paper else ours)
                lines.append(f"| {label} ({b}) | {row['episodes'] if row else 0} | "
                             + " | ".join(cells) + " |")
        lines.append("")
        if "table1" in figures:
            lines += [f"![Table I analogue]({figures['table1']})", ""]
    else:
        lines += ["No msm episodes with both an evidential and a plain completion model "
                  "(run `experiments/table1.yaml`).", ""]

    lines += ["## Paper comparison", ""]
    for g in goals:
        lines.append(f"- **{g['status']}**: {g['target']} ({g['detail']})")
    missed = [g for g in goals if g["status"] == "MISSED"]
    checked = sum(g["status"] != "n/a" for g in goals)
    lines += ["", f"{len(missed)} of {checked} checked figures of the paper missed." if missed
              else "Every checked figure of the paper met.", ""]

    lines += ["## Paired differences", ""]
    if pairs:
        lines += ["First agent minus second over the scenes both ran (each scene's repeats "
                  "averaged first): mean difference [95 % bootstrap interval over the scenes] "
                  "and scenes won / lost by the first agent (higher IoU, lower ECE). An "
                  "interval that contains 0 means the two agents' means differ by less than "
                  "these scenes can tell apart.", "",
                  "| scene set | budget | first − second | n | " + " | ".join(
                      LABELS[m] for m in METRICS) + " |", "|---|---|---|---|" + "---|" * len(
                      METRICS)]
        for row in pairs:
            n = max(row[m]["n"] for m in METRICS if m in row)
            lines.append(f"| {row['scene_set']} | {row['budget']} | {row['first']} − "
                         f"{row['second']} | {n} | " + " | ".join(
                             _fmt_diff(row.get(m)) for m in METRICS) + " |")
        lines.append("")
    else:
        lines += ["No two compared agents ran the same scenes.", ""]

    lines += ["## Pushes", ""]
    if pushes:
        lines += ["The pushing agents' episodes: the share with at least one push, pushes per "
                  "episode, and over the pushes the occupancy IoU change across the push's "
                  "step (after minus before) and across the push and the step after it "
                  "(mean ± std, n pushes).", "",
                  "| scene set | agent | budget | episodes | push rate | pushes / episode | "
                  "ΔIoU push | ΔIoU push + next | n |", "|---|---|---|---|---|---|---|---|---|"]
        for s, a, b, row in _cells(pushes, sets, agents, budgets):
            lines.append(f"| {s} | {a} | {b} | {row['episodes']} | {row['push_rate']:.2f} | "
                         f"{row['pushes_per_episode']:.2f} | {_fmt(row['iou_change_push'])} | "
                         f"{_fmt(row['iou_change_push_and_next'])} | {row['pushes']} |")
        lines.append("")
    else:
        lines += ["No pushing agent.", ""]

    lines += ["## Reliability diagrams", ""]
    if rel:
        lines += ["Final beliefs at each agent's largest budget, per-bin sums pooled over the "
                  "episodes (occupancy: every voxel; semantics: one-vs-rest probability of each "
                  "class present in the ground truth, every column). Budget-5 records read from "
                  "longer episodes carry no belief and are not in these diagrams.", "",
                  f"![reliability diagrams]({figures['reliability']})", ""]
    else:
        lines += ["No records with `final.reliability`.", ""]
    lines += ["## IoU versus step", ""]
    if "steps" in figures:
        lines += ["Mean ± std over the episodes run at the largest budget; an episode that "
                  "stopped early (belief complete) keeps its last value.", "",
                  f"![IoU versus step]({figures['steps']})", ""]
    if cost:
        lines += ["## Cost", "", "| agent | runs | mean wall per run | total |",
                  "|---|---|---|---|"]
        for a in agents:
            if a in cost:
                c = cost[a]
                lines.append(f"| {a} | {c['runs']} | {c['mean_s']:.1f} s | "
                             f"{_duration(c['total_s'])} |")
        lines.append("")
        runs = {a: FULL_PROTOCOL_SCENES * (FULL_PROTOCOL_REPEATS if a in ("random", "rmc")
                                           else 1) for a in AGENTS}
        if all(a in cost for a in runs):
            seconds = sum(cost[a]["mean_s"] * n for a, n in runs.items())
            lines += [f"The full Fig. 3 protocol (`experiments/fig3.yaml`: "
                      f"{FULL_PROTOCOL_SCENES} scenes, {sum(runs.values())} runs at budget "
                      f"10, budget 5 read from them) at these mean wall times per run: about "
                      f"{seconds / 3600:.1f} core-hours (one run per core, as with `--workers` "
                      f"= cores), i.e. {_duration(seconds / 2)} on 2 cores.", ""]
    if bad:
        lines += ["## Failed episodes", ""]
        for r in bad[:50]:
            lines.append(f"- {r['scene']} {r['agent']} budget {r['budget']} seed {r['seed']}: "
                         f"{r.get('error')}")
        if len(bad) > 50:
            lines.append(f"- … and {len(bad) - 50} more")
        lines.append("")
    return "\n".join(lines)


def _cells(table: dict, sets, agents, budgets):
    """``(scene_set, agent, budget, row)`` of a ``{set: {agent: {budget: row}}}`` table, in
    the report's order, the missing ones left out."""
    for s in sets:
        for a in agents:
            for b in budgets:
                row = table.get(s, {}).get(a, {}).get(b)
                if row:
                    yield s, a, b, row


def _duration(seconds) -> str:
    if seconds is None:
        return "–"
    seconds = float(seconds)
    if seconds < 120:
        return f"{seconds:.0f} s"
    if seconds < 7200:
        return f"{seconds / 60:.1f} min"
    return f"{seconds / 3600:.2f} h"
