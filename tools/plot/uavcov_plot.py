#!/usr/bin/env python3
"""Plots of uavcov report folders and sweeps, in the style of the paper's figures 6-12.

`uavcov figure`, `uavcov sweep` and `uavcov report` call this script; it can also be run by
hand. Every plot is written as PNG and SVG.

  uavcov_plot.py [--wait] COMMAND ...   (--wait: import, then wait for "go" on stdin)

  uavcov_plot.py run DIR
      snapshots.{png,svg} in a report folder: panels (a)-(e) trajectory snapshots, (f) gaps.
  uavcov_plot.py figure --out STEM --title TEXT RUN_DIR...
      figures 6, 8-11: snapshots from the first run, (f) revisit gaps pooled over all runs.
  uavcov_plot.py coverage --out STEM --baseline-label TEXT --baseline RUN_DIR... -- RUN_DIR...
      figure 7: (a) the coverage path, (b) its revisit gaps beside the baseline's.
  uavcov_plot.py sweep --out STEM CSV [--title TEXT]
      tau against the first swept parameter (median, quartiles, range; one line per value of
      the second parameter when there is one).
  uavcov_plot.py tau-pair --out STEM --title TEXT CSV_A CSV_B
      figure 12: tau against Vmax and tau against Umax on the same tau axis.
  uavcov_plot.py boxes --out STEM [--title TEXT] [--label TEXT ...] [--reference S ...] CSV...
      tau against the first swept parameter as box plots, one panel per CSV (the loss curves
      of docs/reliability.md), with a dashed line at --reference (one per CSV; default the median at
      the parameter's first value).

Input files are those of common/report_files.cpp: report.json, gaps.csv, trajectories.csv,
and the sweep CSV of tools/sweep_command.cpp.
"""

import argparse
import csv
import json
import math
import os
import sys
from collections import defaultdict

import matplotlib

matplotlib.use("Agg")  # files only, never a window
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

# Reproducible SVGs: no date, fixed ids.
plt.rcParams["svg.hashsalt"] = "uavcov"
plt.rcParams["font.size"] = 9

UAV_COLOURS = ["#d62728", "#1f77b4", "#2ca02c", "#9467bd", "#ff7f0e", "#8c564b"]
TARGET_COLOUR = "#17becf"  # the paper's cyan dots
SNAPSHOTS = 5


# ---------------------------------------------------------------- reading report folders


class Run:
    """One report folder, loaded. The trajectories (the largest file, and only the snapshot
    panels need them) are read on first use: a figure of ten seeds reads one run's."""

    def __init__(self, folder):
        self.folder = folder
        with open(os.path.join(folder, "report.json"), encoding="utf-8") as f:
            self.report = json.load(f)
        self.gaps = defaultdict(list)  # target id -> [gap length, s]
        with open(os.path.join(folder, "gaps.csv"), encoding="utf-8") as f:
            for row in csv.DictReader(f):
                self.gaps[int(row["target_id"])].append(float(row["length_s"]))
        self._tracks = None

    @property
    def uavs(self):
        """UAV id -> array of rows (t, x, y, z, pursuit target id or 0), by id."""
        return self._load_tracks()[0]

    @property
    def targets(self):
        """Target id -> array of rows (t, x, y, z, 0), by id."""
        return self._load_tracks()[1]

    def _load_tracks(self):
        if self._tracks is None:
            uavs = defaultdict(list)
            targets = defaultdict(list)
            path = os.path.join(self.folder, "trajectories.csv")
            if os.path.exists(path):
                with open(path, encoding="utf-8") as f:
                    header = f.readline().rstrip("\n").split(",")
                    # Split by hand rather than csv.DictReader: the writer never quotes, and a
                    # run has a row per UAV and target per tick (five times faster).
                    t, e, i, x, y, z, g = (header.index(c) for c in
                                           ("time_s", "entity", "id", "x_m", "y_m", "z_m",
                                            "pursuit_target"))
                    for line in f:
                        p = line.split(",")
                        is_uav = p[e] == "uav"
                        (uavs if is_uav else targets)[int(p[i])].append(
                            (float(p[t]), float(p[x]), float(p[y]), float(p[z]),
                             float(p[g] or 0) if is_uav else 0.0))
            self._tracks = ({k: np.array(v) for k, v in sorted(uavs.items())},
                            {k: np.array(v) for k, v in sorted(targets.items())})
        return self._tracks

    @property
    def tau(self):
        return self.report["max_revisit_s"]

    def target_ids(self):
        return [t["id"] for t in self.report["targets"]]

    def region(self):
        r = self.report.get("region", {})
        return r.get("width_m", 100.0) or 100.0, r.get("height_m", 100.0) or 100.0

    def footprint_radius(self, ground_height=0.0):
        """(Z - z) tan(alpha / 2): the ground circle a UAV sees (section 3)."""
        cam = self.report.get("camera", {})
        altitude = cam.get("altitude_m", 20.0) or 20.0
        fov = cam.get("fov_rad", math.pi / 2) or math.pi / 2
        return max(altitude - ground_height, 0.0) * math.tan(fov / 2)


def save(fig, stem):
    """Writes stem.png and stem.svg. The caller has laid the figure out (tight_layout or fixed margins), so no
    bbox_inches="tight" here: that draws the whole figure once more per file."""
    os.makedirs(os.path.dirname(os.path.abspath(stem)), exist_ok=True)
    # Each file is a whole draw of the figure by its own renderer: a forked child draws the SVG
    # while this process draws the PNG, so that two cores halve the wait.
    child = os.fork() if hasattr(os, "fork") else -1
    if child == 0:
        code = 1
        try:
            fig.savefig(stem + ".svg", metadata={"Date": None})
            code = 0
        except Exception as e:  # noqa: BLE001 - reported by the parent's exit status
            print(f"uavcov_plot: {stem}.svg: {e}", file=sys.stderr)
        finally:
            os._exit(code)  # never the parent's cleanup (or its buffered output) twice
    # zlib level 1: a third of the encoding time, for a file about a fifth larger.
    fig.savefig(stem + ".png", dpi=130, pil_kwargs={"compress_level": 1})
    if child < 0:
        fig.savefig(stem + ".svg", metadata={"Date": None})
    else:
        _, status = os.waitpid(child, 0)
        if status != 0:
            raise OSError(f"could not write {stem}.svg")
    plt.close(fig)


# ---------------------------------------------------------------- panels


def at_time(rows, t):
    """The last row at or before time t (rows sorted by time)."""
    i = np.searchsorted(rows[:, 0], t, side="right") - 1
    return rows[max(i, 0)]


def clip_half_plane(polygon, point, normal, offset):
    """The part of a convex polygon where normal . p <= offset (Sutherland-Hodgman, one edge)."""
    out = []
    for k, a in enumerate(polygon):
        b = polygon[(k + 1) % len(polygon)]
        da, db = np.dot(normal, a) - offset, np.dot(normal, b) - offset
        if da <= 0:
            out.append(a)
        if da * db < 0:
            out.append(a + (b - a) * (da / (da - db)))
    return out


def voronoi_cells(points, width, height):
    """The Voronoi cell (20) of every point inside the region: the set of places nearer to it than
    to any other point, each the region clipped by one half-plane per other point."""
    cells = []
    for i, p in enumerate(points):
        cell = [np.array(c, dtype=float) for c in ((0, 0), (width, 0), (width, height), (0, height))]
        for j, q in enumerate(points):
            if i == j or not len(cell):
                continue
            normal = q - p  # nearer to p than to q: normal . x <= normal . (p + q) / 2
            if not normal.any():
                continue
            cell = clip_half_plane(cell, p, normal, np.dot(normal, (p + q) / 2))
        cells.append(cell)
    return cells


def snapshot_panel(ax, run, t_from, t_to, letter):
    """The paper's panels (a)-(e): each UAV's track over (t_from, t_to] (solid), its position and
    vision circle at t_to (dashed), a dotted line to its pursuit target, and the targets at t_to
    (cyan dots) with their recent tracks. Under Algorithm 3 the UAVs' Voronoi cells (20) at t_to
    are tinted in their colours."""
    width, height = run.region()
    ax.set_xlim(0, width)
    ax.set_ylim(0, height)
    ax.set_aspect("equal")
    ax.set_title(f"({letter}) t = {t_to:.0f} s", fontsize=9)
    ax.set_xlabel("x (m)", fontsize=7)
    ax.set_ylabel("y (m)", fontsize=7)
    ax.tick_params(labelsize=7)
    uav_now = {uid: at_time(rows, t_to) for uid, rows in run.uavs.items()}
    if run.report.get("algorithm") == "voronoi" and len(uav_now) > 1:
        points = [now[1:3] for now in uav_now.values()]
        for i, cell in enumerate(voronoi_cells(points, width, height)):
            if len(cell) >= 3:
                ax.add_patch(plt.Polygon(cell, closed=True, fc=UAV_COLOURS[i % len(UAV_COLOURS)],
                                         alpha=0.08, ec="0.45", lw=0.6, ls=":"))
    target_now = {tid: at_time(rows, t_to) for tid, rows in run.targets.items()}
    for tid, rows in run.targets.items():
        window = rows[(rows[:, 0] > t_from) & (rows[:, 0] <= t_to)]
        if len(window):
            ax.plot(window[:, 1], window[:, 2], color=TARGET_COLOUR, lw=0.8, alpha=0.45)
        now = target_now[tid]
        ax.plot(now[1], now[2], "o", color=TARGET_COLOUR, ms=5, mec="k", mew=0.4)
        ax.annotate(str(tid), (now[1], now[2]), xytext=(3, 3), textcoords="offset points",
                    fontsize=7)
    for i, (uid, rows) in enumerate(run.uavs.items()):
        colour = UAV_COLOURS[i % len(UAV_COLOURS)]
        window = rows[(rows[:, 0] > t_from) & (rows[:, 0] <= t_to)]
        if len(window):
            ax.plot(window[:, 1], window[:, 2], color=colour, lw=1.0,
                    label=f"UAV {uid}")
        now = uav_now[uid]
        ax.plot(now[1], now[2], "^", color=colour, ms=5)
        pursued = target_now.get(int(now[4]))
        if pursued is not None:
            ax.plot([now[1], pursued[1]], [now[2], pursued[2]], ":", color=colour, lw=0.9)
        # Footprint on flat ground under the UAV; with terrain the circle for a target at height
        # z is smaller, which the report's coverage accounts for.
        ax.add_patch(plt.Circle((now[1], now[2]), run.footprint_radius(), fill=False,
                                ls="--", lw=0.9, color=colour))


def gap_box_panel(ax, runs_by_label, title):
    """Revisit gaps per target as box plots, pooled over the runs (seeds) of each label. The
    whiskers reach the smallest and largest gap, so the top of each whisker is that target's
    worst revisit time over all seeds; the dots are each seed's tau_j."""
    labels = list(runs_by_label)
    ids = sorted({tid for runs in runs_by_label.values() for r in runs for tid in r.target_ids()})
    n = len(labels)
    width = 0.7 / n
    for k, label in enumerate(labels):
        runs = runs_by_label[label]
        data = [[g for r in runs for g in r.gaps.get(tid, [])] or [0.0] for tid in ids]
        pos = [i + 1 + (k - (n - 1) / 2) * width for i in range(len(ids))]
        colour = UAV_COLOURS[k % len(UAV_COLOURS)] if n > 1 else "#1f77b4"
        bp = ax.boxplot(data, positions=pos, widths=width * 0.85, whis=(0, 100), patch_artist=True,
                        showfliers=False, manage_ticks=False)
        for box in bp["boxes"]:
            box.set(facecolor=colour, alpha=0.35, edgecolor=colour)
        for part in ("whiskers", "caps", "medians"):
            for line in bp[part]:
                line.set(color=colour if part != "medians" else "k")
        per_seed = [[max(r.gaps.get(tid, [0.0])) for r in runs] for tid in ids]
        for p, values in zip(pos, per_seed):
            ax.plot([p] * len(values), values, ".", color=colour, ms=3, alpha=0.8)
        ax.plot([], [], "s", color=colour, alpha=0.5, label=label)
    ax.set_xticks(range(1, len(ids) + 1))
    ax.set_xticklabels([f"T{tid}" for tid in ids])
    ax.set_xlabel("target")
    ax.set_ylabel("revisit time (s)")
    ax.set_title(title, fontsize=9)
    ax.grid(axis="y", alpha=0.3)
    if n > 1:
        ax.legend(fontsize=7, loc="upper left")


def snapshots_figure(runs, title, stem):
    """Panels (a)-(e) from the first run, (f) gaps pooled over all runs."""
    first = runs[0]
    duration = first.report.get("observed_to_s", 500.0)
    start = first.report.get("observed_from_s", 0.0)
    fig, axes = plt.subplots(2, 3, figsize=(12, 8))
    if not first.uavs:
        for ax in axes.flat[:SNAPSHOTS]:
            ax.text(0.5, 0.5, "no trajectories.csv", ha="center", transform=ax.transAxes)
    else:
        instants = [start + (duration - start) * (k + 1) / SNAPSHOTS for k in range(SNAPSHOTS)]
        previous = start
        for k, (ax, t) in enumerate(zip(axes.flat, instants)):
            snapshot_panel(ax, first, previous, t, "abcde"[k])
            previous = t
        legend_panel = axes.flat[0]
        legend_panel.plot([], [], ":", color="0.3", lw=0.9, label="to its pursuit target")
        if first.report.get("algorithm") == "voronoi" and len(first.uavs) > 1:
            legend_panel.fill([], [], fc="0.5", alpha=0.15, ec="0.45", lw=0.6, ls=":",
                              label="Voronoi cell (20)")
        legend_panel.legend(fontsize=7, loc="lower left")
    taus = [r.tau for r in runs]
    if len(runs) == 1:
        gap_title = f"(f) revisit gaps, 1 seed\ntau {taus[0]:.1f} s"
    else:
        gap_title = (f"(f) revisit gaps, {len(runs)} seeds\ntau median {np.median(taus):.1f} s, "
                     f"range {min(taus):.1f}-{max(taus):.1f} s")
    gap_box_panel(axes.flat[5], {"": runs}, gap_title)
    fig.suptitle(f"{title}  (snapshots: seed {first.report.get('seed')})")
    # The margins tight_layout finds for this grid (fixed fonts, region panels, 3-4 digit gap
    # ticks), set directly: measuring every label for it was a sixth of drawing the figure.
    fig.subplots_adjust(left=0.035, right=0.981, bottom=0.069, top=0.929, wspace=0.2, hspace=0.203)
    save(fig, stem)


def coverage_figure(runs, baseline, baseline_label, title, stem):
    """Figure 7: (a) the UAV's whole path on the coverage path, (b) gaps against the baseline."""
    first = runs[0]
    fig, (ax_a, ax_b) = plt.subplots(1, 2, figsize=(12, 5.2),
                                     gridspec_kw={"width_ratios": [1, 1.4]})
    width, height = first.region()
    ax_a.set_xlim(0, width)
    ax_a.set_ylim(0, height)
    ax_a.set_aspect("equal")
    for tid, rows in first.targets.items():
        ax_a.plot(rows[:, 1], rows[:, 2], color=TARGET_COLOUR, lw=0.7, alpha=0.5)
        ax_a.annotate(f"T{tid}", (rows[0, 1], rows[0, 2]), fontsize=7)
    for i, (uid, rows) in enumerate(first.uavs.items()):
        ax_a.plot(rows[:, 1], rows[:, 2], color=UAV_COLOURS[i % len(UAV_COLOURS)], lw=1.0,
                  label=f"UAV {uid} path")
    ax_a.set_title("(a) the UAV on the complete coverage path (cyan: target tracks)", fontsize=9)
    ax_a.set_xlabel("x (m)")
    ax_a.set_ylabel("y (m)")
    ax_a.legend(fontsize=7, loc="lower left")
    label = "coverage path"
    taus = [r.tau for r in runs]
    base_taus = [r.tau for r in baseline]
    gap_box_panel(ax_b, {f"{label} (tau median {np.median(taus):.0f} s)": runs,
                         f"{baseline_label} (tau median {np.median(base_taus):.0f} s)": baseline},
                  f"(b) revisit gaps per target, {len(runs)} seeds each")
    fig.suptitle(title)
    fig.tight_layout()
    save(fig, stem)


# ---------------------------------------------------------------- sweeps


def read_sweep(path):
    """Rows of a sweep CSV; the swept parameters are the columns before 'seed'."""
    with open(path, encoding="utf-8") as f:
        reader = csv.DictReader(f)
        rows = list(reader)
        fields = reader.fieldnames or []
    if "seed" not in fields or "tau_s" not in fields:
        sys.exit(f"uavcov_plot: {path} is not a sweep CSV (no seed or tau_s column)")
    params = fields[1:fields.index("seed")]  # column 0 is the run number
    if not params:
        sys.exit(f"uavcov_plot: {path} names no swept parameter")
    return params, rows


# Axis labels with units for the keys the figures sweep; any other key is shown as typed.
AXIS_LABELS = {"uav.vmax": "Vmax (m/s)", "uav.umax": "Umax (rad/s)", "camera.altitude": "Z (m)",
               "duration": "mission duration (s)",
               "comm.loss": "independent loss probability p",
               "comm.burst.mean_length": "mean burst length L (ticks)",
               "comm.burst.bad_fraction": "bursty loss fraction",
               "comm.range.radius": "radio range (m)"}


def as_number(text):
    try:
        return float(text)
    except ValueError:
        return None


def tau_against(ax, params, rows, colour_offset=0):
    """Median (line), quartiles (dark band), range (light band) and every run (dots) of tau
    against params[0]; one series per value of params[1] when a second parameter was swept."""
    x_name = params[0]
    group_name = params[1] if len(params) > 1 else None
    groups = defaultdict(list)
    for row in rows:
        groups[row[group_name] if group_name else ""].append(row)
    xs_all = [row[x_name] for row in rows]
    numeric = all(as_number(x) is not None for x in xs_all)
    categories = list(dict.fromkeys(xs_all))
    for k, (group, members) in enumerate(groups.items()):
        colour = UAV_COLOURS[(k + colour_offset) % len(UAV_COLOURS)]
        by_x = defaultdict(list)
        for row in members:
            by_x[row[x_name]].append(float(row["tau_s"]))
        keys = sorted(by_x, key=lambda v: as_number(v) if numeric else categories.index(v))
        x = np.array([as_number(v) if numeric else categories.index(v) for v in keys])
        values = [np.array(by_x[v]) for v in keys]
        med = np.array([np.median(v) for v in values])
        ax.fill_between(x, [v.min() for v in values], [v.max() for v in values], color=colour,
                        alpha=0.12, lw=0)
        ax.fill_between(x, [np.percentile(v, 25) for v in values],
                        [np.percentile(v, 75) for v in values], color=colour, alpha=0.25, lw=0)
        label = f"{group_name} = {group}" if group_name else "median"
        ax.plot(x, med, "-o", color=colour, ms=4, label=label)
        for xi, v in zip(x, values):
            ax.plot([xi] * len(v), v, ".", color=colour, ms=3, alpha=0.6)
    if not numeric:
        ax.set_xticks(range(len(categories)))
        ax.set_xticklabels(categories)
    ax.set_xlabel(AXIS_LABELS.get(x_name, x_name))
    ax.set_ylabel("max revisit time tau (s)")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=7, title="line: median; bands: quartiles, range", title_fontsize=7)


def sweep_figure(csv_path, title, stem):
    params, rows = read_sweep(csv_path)
    fig, ax = plt.subplots(figsize=(7, 4.5))
    tau_against(ax, params, rows)
    seeds = len({row["seed"] for row in rows})
    ax.set_title(title or f"tau against {params[0]} ({seeds} seeds per point)", fontsize=10)
    fig.tight_layout()
    save(fig, stem)


def tau_pair_figure(csv_a, csv_b, title, stem):
    """Figure 12: tau against Vmax and against Umax, sharing the tau axis so the two effects
    can be compared by eye."""
    fig, axes = plt.subplots(1, 2, figsize=(12, 4.5), sharey=True)
    for k, (ax, path) in enumerate(zip(axes, (csv_a, csv_b))):
        params, rows = read_sweep(path)
        tau_against(ax, params, rows, colour_offset=k)
        ax.set_title(f"({'ab'[k]}) tau against {AXIS_LABELS.get(params[0], params[0])}", fontsize=9)
    fig.suptitle(title)
    fig.tight_layout()
    save(fig, stem)


def tau_boxes(ax, params, rows, colour, reference=None):
    """Box plots of tau at every value of params[0] (whiskers to the range, every run a dot),
    a dashed reference line: `reference` seconds (the lossless median of a loss curve) if
    given, else the first value's median."""
    x_name = params[0]
    by_x = defaultdict(list)
    for row in rows:
        if row.get("error"):
            continue
        by_x[row[x_name]].append(float(row["tau_s"]))
    numeric = all(as_number(x) is not None for x in by_x)
    keys = sorted(by_x, key=lambda v: as_number(v) if numeric else v)
    data = [np.array(by_x[k]) for k in keys]
    pos = np.arange(len(keys))
    bp = ax.boxplot(data, positions=pos, widths=0.6, whis=(0, 100), patch_artist=True,
                    medianprops={"color": "black"})
    for box in bp["boxes"]:
        box.set(facecolor=colour, alpha=0.35, edgecolor=colour)
    for xi, v in zip(pos, data):
        ax.plot([xi] * len(v), v, ".", color=colour, ms=3, alpha=0.6)
    if reference is not None:
        ax.axhline(reference, color="grey", ls="--", lw=0.8,
                   label=f"lossless median: {reference:.0f} s")
        ax.legend(fontsize=7)
    elif data:
        ref = float(np.median(data[0]))
        ax.axhline(ref, color="grey", ls="--", lw=0.8, label=f"median at {keys[0]}: {ref:.0f} s")
        ax.legend(fontsize=7)
    ax.set_xticks(pos)
    ax.set_xticklabels(keys, fontsize=7)
    ax.set_xlabel(AXIS_LABELS.get(x_name, x_name))
    ax.set_ylabel("max revisit time tau (s)")
    ax.grid(alpha=0.3, axis="y")


def boxes_figure(csv_paths, labels, title, stem, references=()):
    fig, axes = plt.subplots(1, len(csv_paths), figsize=(5.5 * len(csv_paths), 4.2), squeeze=False)
    for k, (ax, path) in enumerate(zip(axes.flat, csv_paths)):
        params, rows = read_sweep(path)
        reference = references[k] if k < len(references) else None
        tau_boxes(ax, params, rows, UAV_COLOURS[k % len(UAV_COLOURS)], reference)
        seeds = len({row["seed"] for row in rows})
        label = labels[k] if k < len(labels) else os.path.basename(os.path.dirname(path))
        ax.set_title(f"{label} ({seeds} seeds per box)", fontsize=9)
    if title:
        fig.suptitle(title)
    fig.tight_layout()
    save(fig, stem)


# ---------------------------------------------------------------- command line


def main(argv):
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--wait", action="store_true",
                        help="read no file until 'go' arrives on stdin (anything else: exit "
                             "without drawing); uavcov starts the script so, before its runs end")
    sub = parser.add_subparsers(dest="command", required=True)
    p = sub.add_parser("run", help="plots of one report folder")
    p.add_argument("folder")
    p = sub.add_parser("figure", help="figures 6, 8-11")
    p.add_argument("--out", required=True, help="output path without extension")
    p.add_argument("--title", default="")
    p.add_argument("runs", nargs="+")
    p = sub.add_parser("coverage", help="figure 7")
    p.add_argument("--out", required=True)
    p.add_argument("--title", default="")
    p.add_argument("--baseline-label", default="baseline")
    p.add_argument("--baseline", nargs="+", required=True)
    p.add_argument("runs", nargs="+")
    p = sub.add_parser("sweep", help="tau against a swept parameter")
    p.add_argument("--out", required=True)
    p.add_argument("--title", default="")
    p.add_argument("csv")
    p = sub.add_parser("tau-pair", help="figure 12")
    p.add_argument("--out", required=True)
    p.add_argument("--title", default="")
    p.add_argument("csv_a")
    p.add_argument("csv_b")
    p = sub.add_parser("boxes", help="box plots of tau against a swept parameter")
    p.add_argument("--out", required=True)
    p.add_argument("--title", default="")
    p.add_argument("--label", action="append", default=[], help="panel title, one per CSV")
    p.add_argument("--reference", action="append", default=[], type=float,
                   help="tau (s) of the dashed line, one per CSV (default: the first box's median)")
    p.add_argument("csvs", nargs="+")
    args = parser.parse_args(argv)
    if args.wait and sys.stdin.readline().strip() != "go":
        return 0

    try:
        if args.command == "run":
            run = Run(args.folder)
            title = f"{run.report.get('scenario')} ({run.report.get('algorithm')}), tau = {run.tau:.1f} s"
            snapshots_figure([run], title, os.path.join(args.folder, "snapshots"))
        elif args.command == "figure":
            snapshots_figure([Run(d) for d in args.runs], args.title, args.out)
        elif args.command == "coverage":
            coverage_figure([Run(d) for d in args.runs], [Run(d) for d in args.baseline],
                            args.baseline_label, args.title, args.out)
        elif args.command == "sweep":
            sweep_figure(args.csv, args.title, args.out)
        elif args.command == "boxes":
            boxes_figure(args.csvs, args.label, args.title, args.out, args.reference)
        else:
            tau_pair_figure(args.csv_a, args.csv_b, args.title, args.out)
    except (OSError, KeyError, ValueError, json.JSONDecodeError) as e:
        print(f"uavcov_plot: {e}", file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
