#!/usr/bin/python3
"""DFG 2D-1 side by side: fsci (bench/bench_fluid_dfg) and a peer script, one invocation.

Runs, in the same session on the same machine and alternating between the two codes, for every
OpenBLAS thread setting asked for (--threads, default 1 and 2):
  * fsci's benchmark `bench_fluid_dfg` on the meshes that matter for the accuracy targets
    (Taylor-Hood Q2/Q1 and stabilized Q2/Q2 on coarse curved meshes, see CASES below);
  * the peer's `dfg_2d_1.py` (FEniCSx / dolfinx, Taylor-Hood P2/P1 on curved triangles, MUMPS),
    run with Debian's /usr/bin/python3 as `--levels 0 1 2 --geom-order 2 --outdir <tmp>` at its
    own Newton tolerance and, as a second column, at fsci's tolerance (--atol 1e-6).
Every timed figure is the minimum over --rounds rounds (each code repeats every case three times
itself and keeps its minimum too). Then, for the c_D error thresholds 1e-3 and 1e-4, it reports
the fastest fsci configuration and the fastest peer level that reach the threshold, their wall times and the ratio, and writes everything to --out (default
bench/results/fluid-dfg-vs-peer.md).

The peer script is never copied: its path is a required argument (--peer). Its results go to a temporary directory.

Usage:
    bench/run_dfg_vs_peer.py --peer PATH [--bench PATH] [--out FILE] [--rounds N]
                             [--threads 1 2] [--no-peer-atol]
"""

import argparse
import csv
import datetime
import os
import shutil
import sys
import tempfile

from sidebyside import cpu_model, load_average, merge_min, run

REPO = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
DEFAULT_BENCH = os.path.join(REPO, "build", "release", "bench", "bench_fluid_dfg")
CD_REF = 5.57953523384
THRESHOLDS = (1e-3, 1e-4)
FSCI_TOL = 1e-6  # Newton residual tolerance of the fsci cases (bench_fluid_dfg's default)

# fsci configurations: TECH:ELEMENT:Q:MR (bench_fluid_dfg --case syntax).
CASES = ["th:quad9:5:3", "th:quad9:6:4", "th:quad9:7:4", "th:quad9:8:4", "th:quad9:8:5",
         "th:quad9:10:6", "stab:quad9:5:3", "stab:quad9:6:4", "stab:quad9:7:4"]








def run_fsci(bench, env, tmp, log):
    csv_path = os.path.join(tmp, "fsci.csv")
    cmd = [bench, "--no-solver-study", "--csv", csv_path]
    for c in CASES:
        cmd += ["--case", c]
    run(cmd, env, log)
    with open(csv_path) as f:
        rows = list(csv.DictReader(f))
    out = {}
    for r in rows:
        if r["ok"] != "1":
            continue
        key = f"{r['method']}, {r['mesh']}"
        err = float(r["rel_err_cd"])
        conv = float(r["cd_converged"])
        err_conv = abs(conv - CD_REF) / CD_REF if conv == conv else err
        out[key] = {"dofs": int(r["dofs"]), "its": int(r["newton_its"]), "err": err,
                    "err_conv": err_conv, "t_setup": float(r["t_setup_s"]),
                    "t_solve": float(r["t_solve_s"])}
    return out


def run_peer(peer, env, tmp, extra, log):
    outdir = tempfile.mkdtemp(prefix="peer-", dir=tmp)
    cmd = ["/usr/bin/python3", peer, "--levels", "0", "1", "2", "--geom-order", "2",
           "--outdir", outdir] + extra
    run(cmd, env, log)
    out = {}
    with open(os.path.join(outdir, "results-dfg.csv")) as f:
        for r in csv.DictReader(f):
            out[f"level {r['level']}"] = {
                "dofs": int(r["dofs"]), "its": int(r["newton_its"]),
                "err": abs(float(r["rel_err_cD"])), "t_mesh": float(r["t_mesh_s"]),
                "t_setup": float(r["t_setup_s"]), "t_solve": float(r["t_solve_s"])}
    return out




def first_reaching(rows, thr, robust):
    """The fastest configuration whose c_D error is below thr (robust: also when converged)."""
    ok = [(v["t_solve"], k) for k, v in rows.items()
          if v["err"] <= thr and (not robust or v["err_conv"] <= thr)]
    return min(ok)[1] if ok else None


def main():
    ap = argparse.ArgumentParser(description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--peer", required=True, help="peer script (dfg_2d_1.py)")
    ap.add_argument("--bench", default=DEFAULT_BENCH, help="fsci's bench_fluid_dfg executable")
    ap.add_argument("--out", default=os.path.join(REPO, "bench", "results",
                                                  "fluid-dfg-vs-peer.md"))
    ap.add_argument("--rounds", type=int, default=2, help="rounds; minimum times are reported")
    ap.add_argument("--threads", type=int, nargs="+", default=[1, 2],
                    help="OPENBLAS_NUM_THREADS settings to run both codes with")
    ap.add_argument("--no-peer-atol", action="store_true",
                    help="skip the peer run at fsci's Newton tolerance")
    args = ap.parse_args()
    if not os.path.isfile(args.peer):
        sys.exit(f"peer script not found: {args.peer} (pass --peer PATH)")
    if not os.access(args.bench, os.X_OK):
        sys.exit(f"fsci benchmark not found: {args.bench} (build bench_fluid_dfg with "
                 "-DFSCI_BUILD_BENCH=ON and pass --bench PATH)")

    log = []
    tmp = tempfile.mkdtemp(prefix="dfg-vs-peer-")
    load_start = load_average()
    started = datetime.datetime.now().isoformat(timespec="seconds")
    results = {}  # threads -> {"fsci": rows, "peer": rows, "peer_atol": rows}
    try:
        for rnd in range(args.rounds):
            for th in args.threads:
                env = dict(os.environ)
                env["OPENBLAS_NUM_THREADS"] = str(th)
                res = results.setdefault(th, {"fsci": {}, "peer": {}, "peer_atol": {}})
                log.append(f"# round {rnd + 1}, OPENBLAS_NUM_THREADS={th}")
                merge_min(res["fsci"], run_fsci(args.bench, env, tmp, log))
                merge_min(res["peer"], run_peer(args.peer, env, tmp, [], log))
                if not args.no_peer_atol:
                    merge_min(res["peer_atol"],
                              run_peer(args.peer, env, tmp, ["--atol", f"{FSCI_TOL:g}"], log))
                print(f"round {rnd + 1} threads {th} done (load {load_average()})", flush=True)
    finally:
        shutil.rmtree(tmp, ignore_errors=True)
    load_end = load_average()

    L = ["# DFG 2D-1: fsci against the FEniCSx peer, side by side\n"]
    L.append(f"Written by `bench/run_dfg_vs_peer.py` on {started}. Both codes ran in this one "
             "invocation on this machine, alternating, for every OpenBLAS thread setting; "
             f"{args.rounds} rounds, every time is the minimum over the rounds (and over the "
             "three repeats each code does itself).\n")
    L.append(f"* Machine: {cpu_model()}, {os.cpu_count()} hardware threads; load average (1, 5, "
             f"15 min) at the start {load_start}, at the end {load_end} (other engineers use the "
             "machine; the load of every command is in the log below)")
    L.append(f"* OPENBLAS_CORETYPE={os.environ.get('OPENBLAS_CORETYPE', '(unset)')} (inherited "
             "by both codes); OPENBLAS_NUM_THREADS as in each table; both codes link the "
             "system BLAS (/etc/alternatives/libblas.so.3)")
    L.append(f"* fsci: `{os.path.relpath(args.bench, REPO)}` (Taylor-Hood Q2/Q1 and stabilized "
             "Q2/Q2 on the curved dfg-channel meshes `Q x MR`, UMFPACK, Newton from a Stokes "
             f"guess to a residual of {FSCI_TOL:g}); t_solve: Stokes guess + Newton + forces; "
             "t_setup: config, mesh, DOF map, pattern, solver objects")
    L.append(f"* peer: `{os.path.basename(args.peer)}` run as `/usr/bin/python3 {os.path.basename(args.peer)} "
             "--levels 0 1 2 --geom-order 2 --outdir <tmp>` (its defaults: Newton to "
             "||R|| < 1e-11 from zero, MUMPS) and, column `peer @1e-6`, with `--atol 1e-6` as "
             "well; t_solve: Newton (assembly + LU); t_setup: its mesh + setup times")
    L.append("* A configuration reaches a threshold when its c_D error is below it; for fsci "
             "also with Newton converged to 1e-10 (so a Newton truncation error cannot help "
             "it). First = the one with the smallest t_solve among those reaching it, for both "
             "codes.\n")

    for th in args.threads:
        res = results[th]
        L.append(f"## OPENBLAS_NUM_THREADS={th}\n")
        L.append("| threshold | fsci first | DOFs | c_D err | t_solve [s] | t_setup+solve [s] | "
                 "peer first | DOFs | c_D err | t_solve [s] | t_setup+solve [s] | "
                 "ratio peer/fsci (solve) | ratio (setup+solve) | peer @1e-6 t_solve [s] |")
        L.append("|---:|---|---:|---:|---:|---:|---|---:|---:|---:|---:|---:|---:|---:|")
        for thr in THRESHOLDS:
            fk = first_reaching(res["fsci"], thr, robust=True)
            pk = first_reaching({k: dict(v, err_conv=v["err"]) for k, v in res["peer"].items()},
                                thr, robust=False)
            f = res["fsci"].get(fk) if fk else None
            p = res["peer"].get(pk) if pk else None
            pa = res["peer_atol"].get(pk) if pk else None
            cells = [f"{thr:.0e}"]
            if f:
                cells += [fk, str(f["dofs"]), f"{f['err']:.2e}", f"{f['t_solve']:.3f}",
                          f"{f['t_setup'] + f['t_solve']:.3f}"]
            else:
                cells += ["not reached", "", "", "", ""]
            if p:
                ptot = p["t_mesh"] + p["t_setup"] + p["t_solve"]
                cells += [pk, str(p["dofs"]), f"{p['err']:.2e}", f"{p['t_solve']:.3f}",
                          f"{ptot:.3f}"]
            else:
                cells += ["not reached", "", "", "", ""]
            if f and p:
                cells += [f"{p['t_solve'] / f['t_solve']:.2f}",
                          f"{ptot / (f['t_setup'] + f['t_solve']):.2f}"]
            else:
                cells += ["", ""]
            cells += [f"{pa['t_solve']:.3f} ({pa['err']:.1e})" if pa else ""]
            L.append("| " + " | ".join(cells) + " |")
        L.append("")
        L.append("All fsci configurations measured in this run:\n")
        L.append("| configuration | DOFs | Newton its | c_D err | c_D err converged | "
                 "t_setup [s] | t_solve [s] |")
        L.append("|---|---:|---:|---:|---:|---:|---:|")
        for k, v in sorted(res["fsci"].items(), key=lambda kv: kv[1]["t_solve"]):
            L.append(f"| {k} | {v['dofs']} | {v['its']} | {v['err']:.2e} | {v['err_conv']:.2e} "
                     f"| {v['t_setup']:.3f} | {v['t_solve']:.3f} |")
        L.append("")
        L.append("Peer levels measured in this run (geometry order 2):\n")
        L.append("| level | DOFs | Newton its | c_D err | t_mesh [s] | t_setup [s] | t_solve [s] "
                 "| at --atol 1e-6: its, c_D err, t_solve [s] |")
        L.append("|---|---:|---:|---:|---:|---:|---:|---|")
        for k, v in sorted(res["peer"].items(), key=lambda kv: kv[1]["dofs"]):
            a = res["peer_atol"].get(k)
            at = f"{a['its']}, {a['err']:.2e}, {a['t_solve']:.3f}" if a else ""
            L.append(f"| {k} | {v['dofs']} | {v['its']} | {v['err']:.2e} | {v['t_mesh']:.3f} | "
                     f"{v['t_setup']:.3f} | {v['t_solve']:.3f} | {at} |")
        L.append("")
    L.append("## Log\n")
    L.append("```")
    L.extend(log)
    L.append("```")
    os.makedirs(os.path.dirname(os.path.abspath(args.out)), exist_ok=True)
    with open(args.out, "w") as f:
        f.write("\n".join(L) + "\n")
    print(f"wrote {args.out}")


if __name__ == "__main__":
    main()
