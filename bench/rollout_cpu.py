#!/usr/bin/env python3
"""CPU time of whole missions with the rollout planner against Algorithm 3 (issue 19).

    rollout_cpu.py [--uavcov build/bin/uavcov] [--scenario scenarios/team4.yaml]
                   [--seeds 1:10] [--rounds 2]

Runs `uavcov sim SCENARIO --set algorithm=A --seed S -q --no-plots` for every seed, Algorithm 3
(`voronoi`) and `rollout` alternating mission by mission, so that both see the same load, and
prints each algorithm's user+system CPU time (of the child processes, from getrusage) per
round, and the ratio rollout / voronoi of the sums. CPU time, not wall time: the machine is
shared, and a busy neighbour stretches wall time more than CPU time. Exits non-zero when a
mission fails.
"""
import argparse
import pathlib
import resource
import subprocess
import sys
import tempfile


def cpu_of_children():
    usage = resource.getrusage(resource.RUSAGE_CHILDREN)
    return usage.ru_utime + usage.ru_stime


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--uavcov", default="build/bin/uavcov")
    parser.add_argument("--scenario", default="scenarios/team4.yaml")
    parser.add_argument("--seeds", default="1:10", help="FIRST:LAST")
    parser.add_argument("--rounds", type=int, default=2)
    args = parser.parse_args()
    first, last = (int(x) for x in args.seeds.split(":"))
    algorithms = ("voronoi", "rollout")
    totals = {a: 0.0 for a in algorithms}
    with tempfile.TemporaryDirectory() as out:
        for round_ in range(1, args.rounds + 1):
            spent = {a: 0.0 for a in algorithms}
            for seed in range(first, last + 1):
                for algorithm in algorithms:
                    before = cpu_of_children()
                    run = subprocess.run(
                        [args.uavcov, "sim", args.scenario, "--set", f"algorithm={algorithm}",
                         "--seed", str(seed), "--out", str(pathlib.Path(out) / algorithm), "-q",
                         "--no-plots"], stdout=subprocess.DEVNULL, stderr=subprocess.PIPE,
                        text=True)
                    if run.returncode != 0:
                        sys.exit(f"rollout_cpu.py: {algorithm} seed {seed} failed "
                                 f"(exit {run.returncode}): {run.stderr.strip()}")
                    spent[algorithm] += cpu_of_children() - before
            for a in algorithms:
                totals[a] += spent[a]
            print(f"round {round_}: voronoi {spent['voronoi']:.2f} s, rollout "
                  f"{spent['rollout']:.2f} s, ratio {spent['rollout'] / spent['voronoi']:.2f}")
    print(f"{args.scenario}, seeds {first}-{last}, {args.rounds} rounds: voronoi "
          f"{totals['voronoi']:.2f} s, rollout {totals['rollout']:.2f} s CPU, ratio "
          f"{totals['rollout'] / totals['voronoi']:.2f}")


if __name__ == "__main__":
    main()
