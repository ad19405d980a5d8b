#!/usr/bin/env python3
"""Before and after in one sitting: two build folders, their runs alternating, medians.

  compare_builds.py --before B1 --after B2 [--runs 7] -- uavcov figure 9 --out {out} -q
      runs the command with B/bin/uavcov for 'uavcov' (and {out} a folder of its own per build),
      before and after in turn, and prints the median wall and CPU time of each.
  compare_builds.py --before B1 --after B2 [--runs 3] --kernels FILTER
      runs B/bin/uavcov_kernels_bench --benchmark_filter=FILTER in turn and prints the median CPU
      time (and ticks/s) of every benchmark for both.

Alternating, rather than all runs of one then all of the other, lets both see the same load
on a shared machine. The load average is printed with the results.
"""

import argparse
import json
import os
import resource
import statistics
import subprocess
import sys
import time


def timed(argv):
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    start = time.perf_counter()
    subprocess.run(argv, stdout=subprocess.DEVNULL, check=True)
    wall = time.perf_counter() - start
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    return wall, (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)


def compare_command(builds, runs, command):
    times = {name: [] for name in builds}
    for _ in range(runs):
        for name, folder in builds.items():
            argv = [os.path.join(folder, "bin", "uavcov") if a == "uavcov" else a for a in command]
            argv = [a.replace("{out}", f"/tmp/compare-builds-{name}") for a in argv]
            times[name].append(timed(argv))
    for name, t in times.items():
        walls = [w for w, _ in t]
        print(f"{name:6s} wall median {statistics.median(walls):.2f} s "
              f"(min {min(walls):.2f}, max {max(walls):.2f}), "
              f"CPU median {statistics.median(c for _, c in t):.2f} s, {runs} runs")


def compare_kernels(builds, runs, pattern):
    results = {name: {} for name in builds}
    labels = {}
    for _ in range(runs):
        for name, folder in builds.items():
            out = subprocess.run([os.path.join(folder, "bin", "uavcov_kernels_bench"),
                                  f"--benchmark_filter={pattern}", "--benchmark_format=json"],
                                 capture_output=True, text=True, check=True).stdout
            for b in json.loads(out)["benchmarks"]:
                results[name].setdefault(b["name"], []).append(
                    (b["cpu_time"], b["time_unit"], b.get("ticks_per_s")))
                labels[b["name"]] = b.get("label", "")

    def cell(name, bench):
        rows = results[name].get(bench)
        if not rows:
            return "-"
        text = f"{statistics.median(r[0] for r in rows):.4g} {rows[0][1]}"
        rates = [r[2] for r in rows if r[2]]
        return text + (f" ({statistics.median(rates) / 1e3:.0f}k ticks/s)" if rates else "")

    names = list(builds)
    for bench in dict.fromkeys(b for n in names[::-1] for b in results[n]):
        print(f"{bench:36s} {labels[bench]:16s} " +
              "  ".join(f"{n} {cell(n, bench):30s}" for n in names))


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--before", required=True, help="build folder of the old code")
    parser.add_argument("--after", required=True, help="build folder of the new code")
    parser.add_argument("--runs", type=int, default=0, help="runs (rounds) of each (default 7; 3)")
    parser.add_argument("--kernels", metavar="FILTER", help="compare the kernel benchmarks")
    parser.add_argument("command", nargs="*", help="the command, after --")
    args = parser.parse_args()
    builds = {"before": args.before, "after": args.after}
    if args.kernels:
        compare_kernels(builds, args.runs or 3, args.kernels)
    elif args.command:
        compare_command(builds, args.runs or 7, args.command)
    else:
        parser.error("give a command after -- or --kernels FILTER")
    print("load average %.1f %.1f %.1f" % os.getloadavg())
    return 0


if __name__ == "__main__":
    sys.exit(main())
