#!/usr/bin/env python3
"""CPU time and context switches per lockstep tick of a whole `uavcov run` while it flies.

Runs `perf stat -I` (task-clock, context-switches, every process of the run, start-up and the
discovery server included) around `tools/isolated uavcov run SCENARIO`, and counts only the
intervals between the world's "flying" line and its "N ticks in S s" line, so that start-up and
shutdown do not blur the per-tick cost. Prints one line per run; builds given as several --build
are run alternately (A B A B ...), the way docs/benchmarks.md compares two builds on a shared
machine. Needs root (perf, tools/isolated).

  bench/tick_cost.py --build /work/bld/main --build build --repeats 2 SCENARIO [--discovery-server]
"""
import argparse
import pathlib
import re
import subprocess
import sys
import tempfile
import threading
import time

HERE = pathlib.Path(__file__).resolve().parent
SOURCE = HERE.parent
WORLD_RATE = re.compile(r"\[world\]: (\d+) ticks in ([\d.]+) s \(([\d.]+) ticks/s\)")
INTERVAL_S = 0.1


def one_run(build, scenario, extra):
    out = pathlib.Path(tempfile.mkdtemp(prefix="uavcov-tick-cost-"))
    stat = out / "perf.csv"
    command = ["perf", "stat", "-x,", "-I", str(int(INTERVAL_S * 1000)), "-e",
               "task-clock,context-switches", "-o", str(stat), "--",
               str(SOURCE / "tools" / "isolated"), str(pathlib.Path(build) / "bin" / "uavcov"),
               "run", str(scenario), "--seed", "3", "--out", str(out / "report"), "--no-plots",
               *extra]
    started = time.monotonic()
    process = subprocess.Popen(command, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
    flying = ended = None
    ticks = rate = None
    for line in process.stderr:
        now = time.monotonic() - started
        if flying is None and "flying" in line and "[world]" in line:
            flying = now
        if match := WORLD_RATE.search(line):
            ended = now
            ticks, rate = int(match.group(1)), float(match.group(3))
    code = process.wait()
    if code != 0 or flying is None or ticks is None:
        print(f"tick_cost: the run of {build} failed ({code})", file=sys.stderr)
        return None
    cpu_ms = switches = 0.0
    for row in stat.read_text().splitlines():
        fields = row.split(",")
        if len(fields) < 4 or row.startswith("#"):
            continue
        try:
            at, value = float(fields[0]), float(fields[1])
        except ValueError:
            continue
        # An interval counts what happened in the INTERVAL_S before its stamp.
        if flying + INTERVAL_S <= at <= ended:
            if fields[3] == "task-clock":
                cpu_ms += value
            elif fields[3] == "context-switches":
                switches += value
    # The intervals summed cover the window to within one interval; the world's rate says how
    # many ticks fell in it.
    window = ended - flying
    counted_ticks = min(float(ticks), rate * window)
    return {"ticks_per_s": rate, "cpu_ms_per_tick": cpu_ms / counted_ticks,
            "switches_per_tick": switches / counted_ticks, "cpus": cpu_ms / 1000.0 / window}


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("scenario")
    parser.add_argument("--build", action="append", required=True, help="build folder (bin/ inside)")
    parser.add_argument("--repeats", type=int, default=2)
    args, extra = parser.parse_known_args()
    for repeat in range(args.repeats):
        for build in args.build:
            load = open("/proc/loadavg").read().split()[0]
            r = one_run(build, args.scenario, extra)
            if r:
                print(f"{build}: {r['ticks_per_s']:.0f} ticks/s, {r['cpu_ms_per_tick']:.2f} CPU ms/tick, "
                      f"{r['switches_per_tick']:.0f} context switches/tick, {r['cpus']:.2f} CPUs busy "
                      f"(load {load} at the start)", flush=True)


if __name__ == "__main__":
    main()
