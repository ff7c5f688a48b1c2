#!/usr/bin/env python3
"""The plugin's overhead per body-tick, measured in one run of the Bullet benchmark.

Runs plain Bullet, the plugin glue alone (zero wrench), the glue with the
chains' wrenches at held deflections (no command or actuator step; not with
--settings) and the plugin with aero and actuators
(tests/bench/bullet_bench.cpp) for the given body counts, many short repetitions in random interleaved order, and reports each case's
fastest repetition (the one least disturbed by the rest of a shared machine;
the median is printed beside it) and the overheads against plain Bullet.

Usage: tests/bench/plugin_overhead.py [BENCH_BINARY] [--bodies 100,1000]
           [--repetitions 20] [--min-time 0.2] [--settings]
--settings: the *AircraftSettings cases (plugin/world_settings.h on both sides).
"""
import argparse
import json
import statistics
import subprocess
import sys


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("bench", nargs="?", default="build/tests/bench/aerobullet_bench")
    ap.add_argument("--bodies", default="100,1000")
    ap.add_argument("--repetitions", type=int, default=20)
    ap.add_argument("--min-time", type=float, default=0.2)
    ap.add_argument("--settings", action="store_true")
    a = ap.parse_args()
    bodies = [int(n) for n in a.bodies.split(",")]
    suffix = "AircraftSettings" if a.settings else ""
    cases = ["BulletPlain", "BulletPluginWrenchOnly", "BulletWithPlugin"]
    if not a.settings:  # the split of the plugin's cost (no *AircraftSettings variant)
        cases.insert(2, "BulletPluginHeldDeflections")
    pattern = "BM_(%s)%s/(%s)/" % ("|".join(cases), suffix, "|".join(str(n) for n in bodies))
    cmd = [a.bench, "--benchmark_filter=" + pattern, "--benchmark_repetitions=%d" % a.repetitions,
           "--benchmark_min_time=%g" % a.min_time, "--benchmark_enable_random_interleaving=true",
           "--benchmark_format=json"]
    out = subprocess.run(cmd, check=True, capture_output=True, text=True).stdout
    runs = {}
    for b in json.loads(out)["benchmarks"]:
        if b.get("run_type") != "iteration" or "error_occurred" in b and b["error_occurred"]:
            continue
        name = b["run_name"].split("/min_time")[0]
        runs.setdefault(name, []).append(b["per_body_tick"] * 1e9)  # s -> ns
    print("%-44s %10s %10s %9s" % ("case", "min ns", "median ns", "overhead"))
    for n in bodies:
        plain = None
        for c in cases:
            key = "BM_%s%s/%d" % (c, suffix, n)
            if key not in runs:
                sys.exit("no result for %s (did the benchmark fail?)" % key)
            t = min(runs[key])
            plain = t if plain is None else plain
            over = "" if c == "BulletPlain" else "%+8.1f%%" % (100.0 * (t / plain - 1.0))
            print("%-44s %10.1f %10.1f %9s" % (key, t, statistics.median(runs[key]), over))


if __name__ == "__main__":
    main()
