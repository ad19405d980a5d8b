#!/usr/bin/env python3
"""What recording costs a lockstep run: `uavcov run` of a scenario without and with the
monitor's --record, alternated (so that the machine's load falls on both alike): ticks/s as the
world measured them, the CPU time of the whole run (every process, user + system: steadier than
the rate on a loaded machine), the median of each, and the recording's size.

Run it through bench/record.sh (which puts it in its own network namespace). Prints a Markdown
table for docs/benchmarks.md.
"""
import argparse
import pathlib
import resource
import statistics
import sys
import tempfile

from bench import SOURCE, run_distributed


def cpu_of_children():
    usage = resource.getrusage(resource.RUSAGE_CHILDREN)
    return usage.ru_utime + usage.ru_stime


def measured(uavcov, scenario, out, extra=()):
    """One run, with the CPU seconds of uavcov run and everything it waited for."""
    before = cpu_of_children()
    result = run_distributed(uavcov, scenario, out, extra)
    if result is not None:
        result["cpu_s"] = cpu_of_children() - before
    return result


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--build", default=str(SOURCE / "build"), help="build folder (bin/ inside)")
    parser.add_argument("--repeats", type=int, default=5, help="runs of each (median reported)")
    parser.add_argument("--scenario", default=str(SOURCE / "scenarios" / "fig9.yaml"))
    args = parser.parse_args()
    uavcov = pathlib.Path(args.build) / "bin" / "uavcov"
    work = pathlib.Path(tempfile.mkdtemp(prefix="uavcov-bench-record-"))
    plain, recorded, sizes = [], [], []
    for i in range(args.repeats):
        if (r := measured(uavcov, args.scenario, work / f"plain-{i}")) is not None:
            plain.append(r)
        file = work / f"run-{i}.mcap"
        if (r := measured(uavcov, args.scenario, work / f"record-{i}",
                          ("--record", str(file)))) is not None:
            recorded.append(r)
            sizes.append(file.stat().st_size)
        print(f"bench: run {i + 1}: {[r['ticks_per_s'] for r in plain[-1:]]} ticks/s plain, "
              f"{[r['ticks_per_s'] for r in recorded[-1:]]} recording", file=sys.stderr)
    if not plain or not recorded:
        sys.exit(f"bench: runs failed ({args.repeats - len(plain)} plain, "
                 f"{args.repeats - len(recorded)} recording)")

    def median(runs, key):
        return statistics.median(r[key] for r in runs)

    print("| run | runs | median ticks/s | min-max ticks/s | median CPU s (all processes) | recording MB |")
    print("| --- | ---: | ---: | ---: | ---: | ---: |")
    for label, runs, size in (("without --record", plain, ""),
                              ("with --record", recorded, f"{statistics.median(sizes) / 1e6:.1f}")):
        rates = [r["ticks_per_s"] for r in runs]
        print(f"| {label} | {len(runs)} | {median(runs, 'ticks_per_s'):.0f} | "
              f"{min(rates):.0f}-{max(rates):.0f} | {median(runs, 'cpu_s'):.2f} | {size} |")
    a, b = median(plain, "ticks_per_s"), median(recorded, "ticks_per_s")
    c, d = median(plain, "cpu_s"), median(recorded, "cpu_s")
    print(f"\nrecording: {100 * (a - b) / a:+.1f} % of the median lockstep rate lost, "
          f"{100 * (d - c) / c:+.1f} % CPU time")


if __name__ == "__main__":
    main()
