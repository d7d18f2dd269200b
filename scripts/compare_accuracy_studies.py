#!/usr/bin/env python3
"""Side by side: several `fsci bench accuracy` studies of one problem (e.g. the body-fitted and
the XFEM fluid on DFG 2D-1), accuracy per DOF and per second.

    compare_accuracy_studies.py --study LABEL=DIR/accuracy-A.csv [--study LABEL=...]...
        --out DIR/NAME [--target COLUMN=TOL]... [--title T]

Each study is the CSV `fsci bench accuracy` wrote (one row per run: the varied keys, status,
dofs, wall [s], and per quantity Q the columns Q, err(Q), order(Q), ...). Writes NAME.md (every
ok run of every study with its DOFs, wall time and errors; per --target the cheapest run of each
study that meets it by DOFs and by wall time, and the DOF and time ratios of each study to the
first) and NAME.png (per quantity |error| against DOFs and against wall time, log-log, one
series per study and combination of its varied keys other than the last one, which is taken to
be the refinement key). The errors must have been measured against the same reference in every
study (the scenes' `reference:` blocks or the same --reference values); the notes of each
study's .md say which.
Needs matplotlib (Debian: python3-matplotlib; scripts/install-deps.sh installs it).
"""
import argparse
import csv
import math
import os

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

FIXED = {"run", "status", "dofs", "wall [s]", "newton", "memory [MB]", "pareto", "reason",
         "coupling"}


def number(s):
    try:
        return float(s)
    except (TypeError, ValueError):
        return math.nan


def read_study(label, path):
    with open(path) as f:
        rows = list(csv.DictReader(f))
    header = list(rows[0].keys()) if rows else []
    quantities = [h[4:-1] for h in header if h.startswith("err(")]
    # The varied keys are the columns between "run" and "status".
    keys = header[1:header.index("status")] if "status" in header else []
    runs = []
    for r in rows:
        if r["status"] != "ok":
            continue
        runs.append({"study": label, "run": r["run"], "keys": {k: r[k] for k in keys},
                     "dofs": number(r["dofs"]), "wall": number(r["wall [s]"]),
                     "values": {q: r[q] for q in quantities},
                     "err": {q: number(r["err(" + q + ")"]) for q in quantities}})
    return {"label": label, "path": path, "keys": keys, "quantities": quantities, "runs": runs}


def cheapest(study, q, tol, cost):
    ok = [r for r in study["runs"] if math.isfinite(r["err"].get(q, math.nan)) and
          abs(r["err"][q]) <= tol]
    return min(ok, key=lambda r: r[cost]) if ok else None


def describe(r):
    return ", ".join(f"{k.split('.')[-1]}={v}" for k, v in r["keys"].items())


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--study", action="append", required=True, help="LABEL=path.csv")
    ap.add_argument("--out", required=True, help="DIR/NAME: writes NAME.md and NAME.png")
    ap.add_argument("--target", action="append", default=[], help="COLUMN=TOL")
    ap.add_argument("--title", default="")
    a = ap.parse_args()
    studies = []
    for s in a.study:
        label, _, path = s.partition("=")
        studies.append(read_study(label, path))
    quantities = [q for q in studies[0]["quantities"] if all(q in s["quantities"] for s in studies)]
    targets = []
    for t in a.target:
        q, _, tol = t.partition("=")
        targets.append((q, float(tol)))

    out_md, out_png = a.out + ".md", a.out + ".png"
    lines = [f"# {a.title or 'Accuracy studies side by side'}", ""]
    head = "| study | run | choices | dofs | wall [s] | " + " | ".join(
        f"{q} | err({q})" for q in quantities) + " |"
    lines += [head, "|" + "---|" * (5 + 2 * len(quantities))]
    for s in studies:
        for r in s["runs"]:
            cells = [s["label"], r["run"], describe(r), f"{r['dofs']:.0f}", f"{r['wall']:.3g}"]
            for q in quantities:
                e = r["err"][q]
                cells += [r["values"][q], f"{e:+.3e}" if math.isfinite(e) else "reference"]
            lines.append("| " + " | ".join(cells) + " |")
    lines.append("")
    for s in studies:
        lines.append(f"- study `{s['label']}`: `{os.path.basename(s['path'])}` (its .md beside it "
                     "has the orders, the Pareto front, the reference used and how it ran)")
    for q, tol in targets:
        lines.append(f"- target |err({q})| <= {tol:g}:")
        base = {c: cheapest(studies[0], q, tol, c) for c in ("dofs", "wall")}
        for s in studies:
            for c, unit in (("dofs", "DOFs"), ("wall", "s")):
                r = cheapest(s, q, tol, c)
                if r is None:
                    lines.append(f"  - {s['label']}, cheapest by {unit}: no run meets it")
                    continue
                ratio = ""
                if s is not studies[0] and base[c] is not None:
                    ratio = f", {r[c] / base[c][c]:.2f}x {studies[0]['label']}'s"
                lines.append(f"  - {s['label']}, cheapest by {unit}: run #{r['run']} ({describe(r)}):"
                             f" error {r['err'][q]:+.2e}, {r['dofs']:.0f} DOFs, {r['wall']:.3g} s"
                             f"{ratio}")
    lines.append("- wall times are whole child processes (set-up, solve, monitor) of the studies'"
                 " own runs: compare them only between studies run one after the other on the same"
                 " machine under the same load")
    with open(out_md, "w") as f:
        f.write("\n".join(lines) + "\n")

    n = len(quantities)
    fig, axes = plt.subplots(n, 2, figsize=(12.8, 4.6 * n), squeeze=False)
    markers = "os^vD<>"
    for qi, q in enumerate(quantities):
        for ci, (cost, xlabel) in enumerate((("dofs", "DOFs"), ("wall", "wall time [s]"))):
            ax = axes[qi][ci]
            for si, s in enumerate(studies):
                series = {}
                refine = s["keys"][-1] if s["keys"] else None
                for r in s["runs"]:
                    e, c = abs(r["err"][q]), r[cost]
                    if not (math.isfinite(e) and math.isfinite(c)) or e <= 0 or c <= 0:
                        continue
                    label = ", ".join(f"{k.split('.')[-1]}={v}" for k, v in r["keys"].items()
                                      if k != refine)
                    series.setdefault(s["label"] + (": " + label if label else ""), []).append(
                        (c, e))
                for label, pts in series.items():
                    pts.sort()
                    ax.plot([p[0] for p in pts], [p[1] for p in pts], markers[si % len(markers)]
                            + ("-" if si == 0 else "--"), label=label, ms=5)
            for tq, tol in targets:
                if tq == q:
                    ax.axhline(tol, color="k", lw=0.8, ls=":", label=f"target {tol:g}")
            ax.set_xscale("log")
            ax.set_yscale("log")
            ax.set_xlabel(xlabel)
            ax.set_ylabel(f"|relative error| of {q}")
            ax.grid(True, which="both", alpha=0.3)
            ax.legend(fontsize=7)
    if a.title:
        fig.suptitle(a.title)
    fig.tight_layout()
    fig.savefig(out_png, dpi=110)


if __name__ == "__main__":
    main()
