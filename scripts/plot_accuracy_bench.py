#!/usr/bin/env python3
"""Plot of `fsci bench accuracy` (called by the command; runs stand-alone too).

    plot_accuracy_bench.py --csv DIR/accuracy-SCENE.csv --out DIR/accuracy-SCENE.png
                           --cost "wall [s]" --keys "KEY1;KEY2" [--refine KEY] [--title T]

Reads the study's table (one row per run: the varied keys, status, dofs, wall [s], and per
quantity Q the columns Q, err(Q), ...; pareto lists the quantities for which the run is on the
Pareto front) and draws, per quantity, |error| against cost on log-log axes: one series per
combination of the varied keys other than the refinement key (its runs joined along the
refinement key), the Pareto front as a black step line through its runs (ringed). The run
that is the reference (error "reference") and failed runs are left out.
Needs matplotlib (Debian: python3-matplotlib; scripts/install-deps.sh installs it).
"""
import argparse
import csv
import math

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def number(s):
    try:
        v = float(s)
    except (TypeError, ValueError):
        return math.nan
    return v


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--csv", required=True)
    ap.add_argument("--out", required=True)
    ap.add_argument("--cost", default="wall [s]")
    ap.add_argument("--keys", default="")
    ap.add_argument("--refine", default="")
    ap.add_argument("--title", default="")
    a = ap.parse_args()
    with open(a.csv) as f:
        rows = list(csv.DictReader(f))
    keys = [k for k in a.keys.split(";") if k]
    quantities = [h[4:-1] for h in (rows[0].keys() if rows else []) if h.startswith("err(")]
    if not quantities:
        return
    n = len(quantities)
    cols = min(n, 2)
    fig, axes = plt.subplots((n + cols - 1) // cols, cols, figsize=(6.4 * cols, 4.6 * ((n + cols - 1) // cols)),
                             squeeze=False)
    series_keys = [k for k in keys if k != a.refine]
    for qi, q in enumerate(quantities):
        ax = axes[qi // cols][qi % cols]
        pts = []
        series = {}
        for r in rows:
            if r["status"] != "ok":
                continue
            e, c = abs(number(r["err(" + q + ")"])), number(r[a.cost])
            if not (math.isfinite(e) and math.isfinite(c)) or e <= 0 or c <= 0:
                continue
            label = ", ".join(f"{k.split('.')[-1]}={r[k]}" for k in series_keys) or q
            h = r[a.refine] if a.refine else ""
            series.setdefault(label, []).append((c, e, h))
            pts.append((c, e, q in r["pareto"].split()))
        for label, s in series.items():
            s.sort()
            ax.plot([p[0] for p in s], [p[1] for p in s], "o-", label=label, ms=5)
        front = sorted((c, e) for c, e, on in pts if on)
        if front:
            xs, ys = [], []
            for c, e in front:
                if xs:
                    xs.append(c)
                    ys.append(ys[-1])
                xs.append(c)
                ys.append(e)
            ax.plot(xs, ys, "k-", lw=1.2, alpha=0.7, label="Pareto front")
            ax.plot([p[0] for p in front], [p[1] for p in front], "o", ms=11, mfc="none",
                    mec="k")
        ax.set_xscale("log")
        ax.set_yscale("log")
        ax.set_xlabel("DOFs" if a.cost == "dofs" else "wall time [s]")
        ax.set_ylabel(f"|relative error| of {q}")
        ax.grid(True, which="both", alpha=0.3)
        ax.legend(fontsize=8)
    for k in range(n, axes.shape[0] * axes.shape[1]):
        axes[k // cols][k % cols].axis("off")
    if a.title:
        fig.suptitle(a.title)
    fig.tight_layout()
    fig.savefig(a.out, dpi=110)


if __name__ == "__main__":
    main()
