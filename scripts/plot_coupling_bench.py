#!/usr/bin/env python3
"""Plots of `fsci bench coupling` (called by the command; runs stand-alone too).

    plot_coupling_bench.py --out bench/results/coupling-SCENE --run NAME=DIR ... [--sweep KEY]

Reads each run's monitor.csv (one row per step) and coupling.csv (step, time, iteration,
residual: every coupling iteration) and writes
  OUT-residuals.png   relative interface residual against iteration, in one time step (the
                      last step every run reached), per algorithm (log scale)
  OUT-iterations.png  coupling iterations per step over time, per algorithm
  OUT-sweep.png       (with --sweep) mean iterations per step against the swept value; runs
                      are named ALGORITHM@VALUE
Needs matplotlib (Debian: python3-matplotlib; scripts/install-deps.sh installs it).
"""
import argparse
import csv
import math
import os

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def read(path):
    if not os.path.exists(path):
        return []
    with open(path) as f:
        rows = list(csv.DictReader(f))
    out = []
    for r in rows:
        d = {}
        for k, v in r.items():
            try:
                d[k] = float(v) if v not in ("", None) else math.nan
            except ValueError:
                d[k] = math.nan
        out.append(d)
    return out


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--out", required=True)
    ap.add_argument("--run", action="append", default=[], help="NAME=DIR")
    ap.add_argument("--sweep", default="")
    a = ap.parse_args()
    runs = []
    for r in a.run:
        name, _, d = r.partition("=")
        runs.append((name, read(os.path.join(d, "monitor.csv")), read(os.path.join(d, "coupling.csv"))))
    if not runs:
        return

    # Residual against iteration in one step: the last step all runs with data reached.
    steps = [max((int(x["step"]) for x in c), default=0) for _, _, c in runs if c]
    step = min(steps) if steps else 0
    fig, ax = plt.subplots(figsize=(7, 4.5))
    for name, _, c in runs:
        rs = [x["residual"] for x in c if int(x["step"]) == step]
        if rs:
            ax.semilogy(range(1, len(rs) + 1), rs, marker="o", ms=3, label=name)
    ax.set_xlabel("coupling iteration")
    ax.set_ylabel("relative interface residual")
    ax.set_title(f"convergence in step {step}")
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize=7, ncol=2)
    fig.tight_layout()
    fig.savefig(a.out + "-residuals.png", dpi=120)

    fig, ax = plt.subplots(figsize=(7, 4.5))
    for name, m, _ in runs:
        if m:
            ax.plot([x["time"] for x in m], [x["coupling_iterations"] for x in m], label=name, lw=1)
    ax.set_xlabel("time")
    ax.set_ylabel("coupling iterations per step")
    ax.grid(True, alpha=0.3)
    ax.legend(fontsize=7, ncol=2)
    fig.tight_layout()
    fig.savefig(a.out + "-iterations.png", dpi=120)

    if a.sweep:
        by_alg = {}
        for name, m, _ in runs:
            alg, _, val = name.partition("@")
            try:
                v = float(val)
            except ValueError:
                continue
            its = [x["coupling_iterations"] for x in m]
            ok = m and len(m) == max((len(mm) for n2, mm, _ in runs if n2.partition("@")[0] == alg), default=0)
            by_alg.setdefault(alg, []).append((v, sum(its) / len(its) if its else math.nan, ok))
        fig, ax = plt.subplots(figsize=(7, 4.5))
        for alg, pts in by_alg.items():
            pts.sort()
            line, = ax.semilogx([p[0] for p in pts], [p[1] for p in pts], marker="o", label=alg)
            bad = [p for p in pts if not p[2]]
            if bad:
                ax.semilogx([p[0] for p in bad], [p[1] for p in bad], "x", color=line.get_color(), ms=10)
        ax.set_xlabel(a.sweep)
        ax.set_ylabel("mean coupling iterations per step (x: the run failed)")
        ax.grid(True, which="both", alpha=0.3)
        ax.legend(fontsize=7, ncol=2)
        fig.tight_layout()
        fig.savefig(a.out + "-sweep.png", dpi=120)


if __name__ == "__main__":
    main()
