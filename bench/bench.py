#!/usr/bin/env python3
"""Whole-run benchmark: lockstep ticks per second of uavcov, distributed and in-process, beside
the bare lockstep floor of ../shared/probes/barrier measured in the same run.

Run it through bench/run.sh (which puts it in its own network namespace). Prints a Markdown
table for docs/benchmarks.md; --json FILE also writes the raw numbers.
"""
import argparse
import json
import pathlib
import re
import statistics
import subprocess
import sys
import tempfile
import threading
import time

HERE = pathlib.Path(__file__).resolve().parent
SOURCE = HERE.parent
# ../shared/probes beside the checkout, or beside the folder of worktrees (/work/wt/NAME).
PROBE = next((d / "shared" / "probes" / "barrier" / "run.sh" for d in SOURCE.parents
              if (d / "shared" / "probes" / "barrier" / "run.sh").is_file()),
             SOURCE.parent / "shared" / "probes" / "barrier" / "run.sh")

# Fast DDS gives a participant whose ports are taken at most 100 more tries.
PROBE_PARTICIPANTS = 100
WORLD_RATE = re.compile(r"\[world\]: (\d+) ticks in ([\d.]+) s \(([\d.]+) ticks/s\), (\d+) barrier timeouts")


def resident_mb(launcher_pid):
    """VmRSS in MB of each UAV process the launcher started, and of its world."""
    uavs, world = [], None
    for stat in pathlib.Path("/proc").glob("[0-9]*/stat"):
        try:
            fields = stat.read_text().rsplit(")", 1)[1].split()
            if int(fields[1]) != launcher_pid:
                continue
            status = (stat.parent / "status").read_text()
        except (OSError, IndexError, ValueError):
            continue  # gone meanwhile
        name = re.search(r"^Name:\s*(\S+)", status, re.M)
        rss = re.search(r"^VmRSS:\s*(\d+) kB", status, re.M)
        if not name or not rss:
            continue
        if name.group(1) == "uavcov-uav":
            uavs.append(int(rss.group(1)) / 1024)
        elif name.group(1) == "uavcov-world":
            world = int(rss.group(1)) / 1024
    return uavs, world


def run_distributed(uavcov, scenario, out, extra=()):
    """One `uavcov run`: ticks/s as the world measured it, start-up time (launch to the world's
    first tick), and the largest resident memory of a UAV process while flying (read from /proc
    every half second)."""
    started = time.monotonic()
    process = subprocess.Popen([str(uavcov), "run", str(scenario), "--seed", "3", "--out", str(out),
                                "--no-plots", *extra], stdout=subprocess.DEVNULL, stderr=subprocess.PIPE,
                               text=True)
    flying = None
    rate = None
    lines = []
    peak = {"uav_mb": 0.0, "world_mb": 0.0}

    def sample_memory():
        while process.poll() is None:
            if flying is not None:
                uavs, world = resident_mb(process.pid)
                peak["uav_mb"] = max([peak["uav_mb"], *uavs])
                peak["world_mb"] = max(peak["world_mb"], world or 0.0)
            time.sleep(0.5)

    sampler = threading.Thread(target=sample_memory, daemon=True)
    sampler.start()
    for line in process.stderr:
        lines.append(line)
        if flying is None and "flying" in line:
            flying = time.monotonic() - started
        if match := WORLD_RATE.search(line):
            rate = float(match.group(3))
            timeouts = int(match.group(4))
    code = process.wait(timeout=600)
    sampler.join()
    if code != 0 or rate is None:
        print(f"bench: uavcov run {scenario} failed ({code}):\n{''.join(lines[-8:])}", file=sys.stderr)
        return None
    return {"ticks_per_s": rate, "startup_s": flying, "barrier_timeouts": timeouts,
            "wall_s": time.monotonic() - started, **peak}


def run_in_process(uavcov, scenario, out):
    """Ticks per second of `uavcov sim`'s mission loop (its report's wall_time_s, which times
    run_in_process to the microsecond: fig9's 5001 ticks take a few ms, which whole ms made read
    357 214 ticks/s in every sitting)."""
    subprocess.run([str(uavcov), "sim", str(scenario), "--seed", "3", "--out", str(out), "-q",
                    "--no-plots"],
                   check=True, stdout=subprocess.DEVNULL)
    report = json.loads((out / "report.json").read_text())
    ticks = report["ticks_recorded"]
    return {"ticks_per_s": ticks / report["counters"]["wall_time_s"]}


def run_probe(agents, ticks):
    result = subprocess.run(["bash", str(PROBE), str(agents), str(ticks)], capture_output=True,
                            text=True, timeout=300)
    match = re.search(r"ticks/s=([\d.]+).*discovery=([\d.]+)s", result.stdout)
    if not match:
        # Beyond 100 processes on a host the probe's own participants, which all let Fast DDS
        # pick their ports from 0, run out of tries (idl/dds/participant.hpp): no floor there.
        # Below, a run that did not finish within its 120 s (a loaded machine) is left out of
        # the median, and said so.
        if agents + 1 <= PROBE_PARTICIPANTS:
            print(f"bench: a barrier probe run with {agents} agents failed:\n"
                  f"{result.stdout}{result.stderr}", file=sys.stderr)
        return None
    return {"ticks_per_s": float(match.group(1)), "discovery_s": float(match.group(2))}


def median_of(runs, key):
    return statistics.median(r[key] for r in runs)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--build", default=str(SOURCE / "build"), help="build folder (bin/ inside)")
    parser.add_argument("--repeats", type=int, default=3, help="runs per row (median reported)")
    parser.add_argument("--teams", default="2,8,32", help="team sizes N (M = 10 N targets)")
    parser.add_argument("--json", help="also write the raw numbers here")
    parser.add_argument("--extra", action="append", default=[],
                        help="extra argument for every `uavcov run` (e.g. --extra=--secure)")
    args = parser.parse_args()
    uavcov = pathlib.Path(args.build) / "bin" / "uavcov"
    work = pathlib.Path(tempfile.mkdtemp(prefix="uavcov-bench-"))
    load_at_start = open("/proc/loadavg").read().split()[0]
    rows = []

    def measure(label, scenario, agents, probe_ticks, extra=tuple(args.extra)):
        attempts = [run_distributed(uavcov, scenario, work / f"{label}-{i}", extra)
                    for i in range(args.repeats)]
        dist = [r for r in attempts if r is not None]
        if not dist:
            rows.append({"case": label, "uavs": agents, "failed": len(attempts)})
            return
        local = [run_in_process(uavcov, scenario, work / f"{label}-sim-{i}") for i in range(args.repeats)]
        probe = [p for p in (run_probe(agents, probe_ticks) for _ in range(args.repeats)) if p]
        row = {"case": label, "uavs": agents, "failed": len(attempts) - len(dist),
               "distributed_ticks_per_s": median_of(dist, "ticks_per_s"),
               "startup_s": median_of(dist, "startup_s"),
               "uav_mb": max(r["uav_mb"] for r in dist),
               "world_mb": max(r["world_mb"] for r in dist),
               "barrier_timeouts": max(r["barrier_timeouts"] for r in dist),
               "in_process_ticks_per_s": median_of(local, "ticks_per_s")}
        row["probe_runs"] = len(probe)
        if probe:
            row["probe_ticks_per_s"] = median_of(probe, "ticks_per_s")
            row["probe_discovery_s"] = median_of(probe, "discovery_s")
            row["uavcov_over_probe"] = row["distributed_ticks_per_s"] / row["probe_ticks_per_s"]
        rows.append(row)
        print(f"bench: {label}: {row['distributed_ticks_per_s']:.0f} ticks/s distributed, "
              f"probe {row.get('probe_ticks_per_s', 0):.0f}", file=sys.stderr)

    measure("fig9", SOURCE / "scenarios" / "fig9.yaml", 2, 5000)
    for n in (int(x) for x in args.teams.split(",")):
        scenario = work / f"team-{n}.yaml"
        duration = {2: 300, 8: 100}.get(n, 30 if n <= 32 else 20)
        scenario.write_text(subprocess.run(
            [sys.executable, str(HERE / "team_scenario.py"), str(n), str(10 * n),
             "--duration", str(duration)], capture_output=True, text=True, check=True).stdout)
        # Beyond 32 participants, discovery goes through a server (DESIGN.md: large teams).
        extra = tuple(args.extra) + (("--discovery-server",) if n > 32 else ())
        measure(f"N={n}, M={10 * n}", scenario, n, int(duration * 10), extra)

    print("| case | UAVs | distributed ticks/s | start-up s | UAV RSS MB | in-process ticks/s | bare barrier ticks/s | uavcov / barrier |")
    print("| --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: |")
    for r in rows:
        if "distributed_ticks_per_s" not in r:
            print(f"| {r['case']} | {r['uavs']} | failed ({r['failed']} runs) | | | | | |")
            continue
        probe = (f"{r['probe_ticks_per_s']:.0f} | {r['uavcov_over_probe']:.2f}" if "probe_ticks_per_s" in r
                 else "n/a (probe cannot start) | n/a")
        print(f"| {r['case']} | {r['uavs']} | {r['distributed_ticks_per_s']:.0f} | {r['startup_s']:.2f} | "
              f"{r['uav_mb']:.1f} | {r['in_process_ticks_per_s']:.0f} | {probe} |")
    print(f"\nLoad average {load_at_start} at the start, {open('/proc/loadavg').read().split()[0]} at the end.")
    if args.json:
        pathlib.Path(args.json).write_text(json.dumps(rows, indent=2))


if __name__ == "__main__":
    main()
