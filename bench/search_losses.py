#!/usr/bin/env python3
"""Lost targets over seeds: never found, longest loss and median tau per scenario (issue 20).

    search_losses.py [--uavcov build/bin/uavcov] [--z 10] [--seeds 1-10] [--set KEY=VALUE ...]
                     [--scenarios unknown_fig9 random_walk roads] [--keep DIR] [--long 120]

runs `uavcov sim scenarios/X.yaml --seed S --set camera.altitude=Z [--set ...] --out DIR` for
every scenario and seed, and prints per scenario: never found / longest loss (s) / median tau (s),
where the longest loss is over every loss of losses.csv, an open one counted to the mission's end
as the report counts it, and tau is report.json's max_revisit_s. Then every loss longer than
--long seconds, with whether it was still open at the end and how long before the end it opened,
and how long before the end each loss never found opened (one that opened in the last --long
seconds cannot last longer than that, whatever would have followed).
"""
import argparse
import csv
import json
import pathlib
import statistics
import subprocess
import sys
import tempfile


def seeds_of(text):
    first, _, last = text.partition("-")
    return list(range(int(first), int(last or first) + 1))


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--uavcov", default="build/bin/uavcov")
    parser.add_argument("--z", type=float, default=10.0)
    parser.add_argument("--seeds", default="1-10")
    parser.add_argument("--set", action="append", default=[], dest="sets")
    parser.add_argument("--scenarios", nargs="+", default=["unknown_fig9", "random_walk", "roads"])
    parser.add_argument("--keep", help="keep the runs' outputs under this folder")
    parser.add_argument("--long", type=float, default=120.0)
    args = parser.parse_args()

    root = pathlib.Path(args.keep) if args.keep else pathlib.Path(tempfile.mkdtemp(prefix="losses-"))
    rows = []
    long_losses = []
    open_losses = []
    for name in args.scenarios:
        never = 0
        longest = None
        taus = []
        for seed in seeds_of(args.seeds):
            out = root / f"{name}-z{args.z:g}-s{seed}"
            command = [args.uavcov, "sim", f"scenarios/{name}.yaml", "--seed", str(seed),
                       "--set", f"camera.altitude={args.z:g}", "--out", str(out)]
            for s in args.sets:
                command += ["--set", s]
            run = subprocess.run(command, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
            if run.returncode != 0:
                sys.exit(f"{' '.join(command)} failed ({run.returncode}): {run.stderr.strip()}")
            report = json.loads((out / "report.json").read_text())
            taus.append(report["max_revisit_s"])
            end = report["duration_s"]
            with open(out / "losses.csv", newline="") as f:
                for loss in csv.DictReader(f):
                    length = float(loss["search_s"])
                    is_open = loss["found_s"] == ""
                    never += is_open
                    if is_open:
                        open_losses.append((name, seed, int(loss["target_id"]), end - float(loss["lost_s"])))
                    longest = length if longest is None else max(longest, length)
                    if length > args.long:
                        long_losses.append((name, seed, int(loss["target_id"]), float(loss["lost_s"]),
                                            length, is_open, end - float(loss["lost_s"])))
        rows.append((name, never, longest, statistics.median(taus)))

    label = " ".join(["Z", f"{args.z:g}", "seeds", args.seeds] + [f"--set {s}" for s in args.sets])
    print(f"{label}: never found / longest loss (s) / median tau (s)")
    for name, never, longest, tau in rows:
        print(f"  {name}: {never} / {'-' if longest is None else f'{longest:.1f}'} / {tau:.1f}")
    print(f"losses longer than {args.long:g} s: {len(long_losses)}")
    for name, seed, target, lost, length, is_open, left in long_losses:
        state = f"open at the end, opened {left:.1f} s before it" if is_open else "found again"
        print(f"  {name} seed {seed} target {target}: lost at {lost:.1f} s for {length:.1f} s ({state})")
    late = sum(left <= args.long for *_, left in open_losses)
    print(f"never found: {len(open_losses)}, of which {late} opened in the last {args.long:g} s")
    for name, seed, target, left in open_losses:
        print(f"  {name} seed {seed} target {target}: opened {left:.1f} s before the end")


if __name__ == "__main__":
    main()
