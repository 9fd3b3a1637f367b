#!/usr/bin/env python3
"""Interleaved A/B benchmark of sph_bench builds (docs/performance.md: compare builds only
interleaved, best of several runs; this machine's speed varies by up to 1.5x minute to minute).

  benchmarks/ab_compare.py --build before=/path/to/old/bin:/path/to/old/lib \
      --build after=build/bin --variant symplectic= --variant leapfrog@after=--integrator,leapfrog \
      --rounds 3 --threads 1,2 --cases water,sediment --dp 0.01 --sim-time 0.02 --out ab.md

Each round runs every (case, threads, build, variant) once, in that order, so that slow minutes
hit every column alike. A build is BIN[:LIB] (LIB goes first on LD_LIBRARY_PATH: the apps find
libsph through a RUNPATH, which it overrides). A variant is NAME[@BUILD]=extra sph_bench arguments,
comma-separated (with @BUILD, run on that build only: an option the other build lacks). Prints, and writes with --out, a Markdown table of the best run of each row
(wall time per simulated second, particle-evaluations/s, pair interactions/s) with every run's
particle-evaluations/s.
"""
import argparse
import json
import os
import subprocess
import sys


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawTextHelpFormatter)
    p.add_argument("--build", action="append", required=True, help="NAME=BIN[:LIB]")
    p.add_argument("--variant", action="append", default=[], help="NAME=arg,arg (default: one, no args)")
    p.add_argument("--rounds", type=int, default=3)
    p.add_argument("--threads", default="1,2")
    p.add_argument("--cases", default="water,sediment")
    p.add_argument("--dp", type=float, default=0.01, help="particle spacing [m]")
    p.add_argument("--sim-time", type=float, default=0.02, help="timed simulated span [s]")
    p.add_argument("--out", help="Markdown table to write")
    a = p.parse_args()
    builds = []
    for b in a.build:
        name, _, path = b.partition("=")
        bin_dir, _, lib = path.partition(":")
        builds.append((name, bin_dir, lib))
    variants = []
    for v in a.variant or ["default="]:
        name, _, args = v.partition("=")
        name, _, only = name.partition("@")
        variants.append((name, only, [x for x in args.split(",") if x]))
    runs = {}
    for r in range(a.rounds):
        for case in a.cases.split(","):
            for t in a.threads.split(","):
                for bname, bin_dir, lib in builds:
                    for vname, only, vargs in variants:
                        if only and only != bname:
                            continue
                        cmd = [os.path.join(bin_dir, "sph_bench"), "--dp", str(a.dp), "--threads", t,
                               "--sim-time", str(a.sim_time), "--json"] + vargs
                        if case == "sediment":
                            cmd.append("--sediment")
                        env = dict(os.environ)
                        if lib:
                            env["LD_LIBRARY_PATH"] = lib + ":" + env.get("LD_LIBRARY_PATH", "")
                        out = subprocess.run(cmd, env=env, capture_output=True, text=True)
                        if out.returncode != 0:
                            sys.exit(f"ab_compare: {' '.join(cmd)} failed:\n{out.stderr}")
                        j = json.loads(out.stdout[out.stdout.index("{"):])
                        runs.setdefault((case, t, bname, vname), []).append(j)
                        print(f"round {r + 1}: {case} {t} thread(s) {bname} {vname}: "
                              f"{j['wall_time_per_simulated_second_s']:.1f} s per simulated s, "
                              f"{j['particle_steps_per_second'] / 1e6:.2f} M particle-evals/s",
                              flush=True)
    lines = ["| case | threads | build | variant | wall s per simulated s (best) | "
             "particle-evals/s [M] (best) | pair interactions/s [M] | runs, particle-evals/s [M] | "
             "particles |", "|---|---|---|---|---|---|---|---|---|"]
    for (case, t, bname, vname), js in runs.items():
        best = min(js, key=lambda j: j["wall_time_per_simulated_second_s"])
        lines.append(
            f"| {case} | {t} | {bname} | {vname} | {best['wall_time_per_simulated_second_s']:.1f} | "
            f"{best['particle_steps_per_second'] / 1e6:.2f} | "
            f"{best['pair_interactions_per_second'] / 1e6:.1f} | "
            + ", ".join(f"{j['particle_steps_per_second'] / 1e6:.2f}" for j in js)
            + f" | {best['particles']} |")
    table = "\n".join(lines) + "\n"
    print(table)
    if a.out:
        with open(a.out, "w") as f:
            f.write(table)


if __name__ == "__main__":
    main()
