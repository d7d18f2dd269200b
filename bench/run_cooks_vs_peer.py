#!/usr/bin/python3
"""Cook's membrane side by side: fsci (bench/bench_structure) and a peer script, one invocation.

Runs, in the same session on the same machine and alternating between the two codes, for every
OpenBLAS thread setting asked for (--threads, default 1 and 2):
  * fsci's `bench_structure --case E:N ... --csv FILE` on the meshes that matter for the accuracy
    levels (Q2 on N = 6 ... 20, Q1 on N = 16 ... 64; see FSCI_CASES), 10 load steps, Newton to
    ||R|| < 1e-10 N, CHOLMOD;
  * the peer's `cooks_membrane.py` (FEniCSx / dolfinx 0.5, MUMPS LU, Newton to ||R|| < 1e-10 N),
    run with Debian's /usr/bin/python3 as `--N ... --degrees 2 --ref-N 0 --outdir <tmp>` and
    `--N ... --degrees 1 ...` on the same meshes.
Every time is the minimum over --rounds rounds (each code also repeats short cases three times
itself and keeps its minimum). Then, for each accuracy level, it reports the fastest fsci
configuration and the fastest peer configuration reaching it (|u_y - 14.74| / 14.74 at or below
the level), their errors, wall times and the ratios, and writes everything to --out (default
bench/results/structure-vs-peer.md).

Accuracy levels: the errors of the peer's three reference configurations (Q2 8x8, Q2 16x16,
Q1 64x64, as measured by the peer in this run), and the rounded values named in the issue
(0.18 %, 0.06 %, 0.14 %) as a second, stricter-or-equal set.

The peer script is never copied: its path is a required argument (--peer). Its results go to a temporary directory.

Usage:
    bench/run_cooks_vs_peer.py --peer PATH [--bench PATH] [--out FILE] [--rounds N]
                               [--threads 1 2]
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
DEFAULT_BENCH = os.path.join(REPO, "build", "release", "bench", "bench_structure")
U_REF = 14.74  # mm, the converged value the errors refer to
Q2_N = [6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 20]
Q1_N = [16, 32, 48, 64]
FSCI_CASES = [f"Q2:{n}" for n in Q2_N] + [f"Q1:{n}" for n in Q1_N]
PEER_Q2_N = [6, 8, 10, 12, 14, 16, 18, 20]
PEER_Q1_N = Q1_N
# The peer's reference configurations (issue 3) and the levels as the issue rounds them.
REFERENCE_CONFIGS = [("Q2", 8, 0.0018), ("Q2", 16, 0.0006), ("Q1", 64, 0.0014)]








def run_fsci(bench, env, tmp, log):
    csv_path = os.path.join(tmp, "fsci.csv")
    cmd = [bench, "--csv", csv_path]
    for c in FSCI_CASES:
        cmd += ["--case", c]
    run(cmd, env, log)
    out = {}
    with open(csv_path) as f:
        for r in csv.DictReader(f):
            uy = float(r["uy_mm"])
            out[f"{r['element']} {r['N']}x{r['N']}"] = {
                "element": r["element"], "N": int(r["N"]), "dofs": int(r["dofs"]),
                "its": int(r["newton_its"]), "per_step": r["its_per_step"], "uy": uy,
                "err": abs(uy - U_REF) / U_REF, "t_setup": float(r["t_setup_s"]),
                "t_solve": float(r["t_solve_s"])}
    return out


def run_peer(peer, env, tmp, degree, ns, log):
    outdir = tempfile.mkdtemp(prefix="peer-", dir=tmp)
    cmd = ["/usr/bin/python3", peer, "--N"] + [str(n) for n in ns] + [
        "--degrees", str(degree), "--ref-N", "0", "--outdir", outdir]
    run(cmd, env, log)
    out = {}
    with open(os.path.join(outdir, "results-cooks.csv")) as f:
        for r in csv.DictReader(f):
            uy = float(r["uy_mm"])
            out[f"{r['element']} {r['N']}x{r['N']}"] = {
                "element": r["element"], "N": int(r["N"]), "dofs": int(r["dofs"]),
                "its": int(r["newton_its_total"]), "per_step": r["newton_its_per_step"],
                "uy": uy, "err": abs(uy - U_REF) / U_REF, "t_setup": float(r["t_setup_s"]),
                "t_solve": float(r["t_solve_s"])}
    return out




def fastest_reaching(rows, level, key):
    """The configuration with the smallest `key` time whose error is at or below `level`."""
    def t(v):
        return v["t_solve"] if key == "solve" else v["t_setup"] + v["t_solve"]
    ok = [(t(v), k) for k, v in rows.items() if v["err"] <= level * (1 + 1e-4)]
    return min(ok)[1] if ok else None


def level_table(L, fsci, peer, levels):
    L.append("| level (rel. error) | fsci fastest | DOFs | error | t_solve [s] | "
             "t_setup+solve [s] | peer fastest | DOFs | error | t_solve [s] | "
             "t_setup+solve [s] | ratio peer/fsci (solve) | ratio (setup+solve) |")
    L.append("|---|---|---:|---:|---:|---:|---|---:|---:|---:|---:|---:|---:|")
    for name, level in levels:
        cells = [name]
        # the fastest by solve time; setup+solve ratio uses the fastest by total time
        fk, pk = fastest_reaching(fsci, level, "solve"), fastest_reaching(peer, level, "solve")
        fkt, pkt = fastest_reaching(fsci, level, "total"), fastest_reaching(peer, level, "total")
        for k, rows in ((fk, fsci), (pk, peer)):
            if k:
                v = rows[k]
                cells += [k, str(v["dofs"]), f"{v['err']:.3e}", f"{v['t_solve']:.4f}",
                          f"{v['t_setup'] + v['t_solve']:.4f}"]
            else:
                cells += ["not reached", "", "", "", ""]
        if fk and pk:
            f, p = fsci[fk], peer[pk]
            ft, pt = fsci[fkt], peer[pkt]
            cells += [f"{p['t_solve'] / f['t_solve']:.2f}",
                      f"{(pt['t_setup'] + pt['t_solve']) / (ft['t_setup'] + ft['t_solve']):.2f}"
                      + ("" if (fkt, pkt) == (fk, pk) else f" ({fkt} vs {pkt})")]
        else:
            cells += ["", ""]
        L.append("| " + " | ".join(cells) + " |")
    L.append("")


def all_rows_table(L, title, rows):
    L.append(title + "\n")
    L.append("| configuration | DOFs | Newton its (per step) | u_y [mm] | rel. error | "
             "t_setup [s] | t_solve [s] | t_solve / it [ms] |")
    L.append("|---|---:|---|---:|---:|---:|---:|---:|")
    for k, v in sorted(rows.items(), key=lambda kv: (kv[1]["element"], kv[1]["N"])):
        L.append(f"| {k} | {v['dofs']} | {v['its']} ({v['per_step']}) | {v['uy']:.5f} | "
                 f"{v['err']:.3e} | {v['t_setup']:.4f} | {v['t_solve']:.4f} | "
                 f"{1e3 * v['t_solve'] / v['its']:.2f} |")
    L.append("")


def main():
    ap = argparse.ArgumentParser(description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--peer", required=True, help="peer script (cooks_membrane.py)")
    ap.add_argument("--bench", default=DEFAULT_BENCH, help="fsci's bench_structure executable")
    ap.add_argument("--out", default=os.path.join(REPO, "bench", "results",
                                                  "structure-vs-peer.md"))
    ap.add_argument("--rounds", type=int, default=2, help="rounds; minimum times are reported")
    ap.add_argument("--threads", type=int, nargs="+", default=[1, 2],
                    help="OPENBLAS_NUM_THREADS settings to run both codes with")
    args = ap.parse_args()
    if not os.path.isfile(args.peer):
        sys.exit(f"peer script not found: {args.peer} (pass --peer PATH)")
    if not os.access(args.bench, os.X_OK):
        sys.exit(f"fsci benchmark not found: {args.bench} (build bench_structure with "
                 "-DFSCI_BUILD_BENCH=ON and pass --bench PATH)")

    log = []
    tmp = tempfile.mkdtemp(prefix="cooks-vs-peer-")
    load_start = load_average()
    started = datetime.datetime.now(datetime.timezone.utc).isoformat(timespec="seconds")
    results = {}  # threads -> {"fsci": rows, "peer": rows}
    try:
        for rnd in range(args.rounds):
            for th in args.threads:
                env = dict(os.environ)
                env["OPENBLAS_NUM_THREADS"] = str(th)
                res = results.setdefault(th, {"fsci": {}, "peer": {}})
                log.append(f"# round {rnd + 1}, OPENBLAS_NUM_THREADS={th}")
                merge_min(res["fsci"], run_fsci(args.bench, env, tmp, log))
                merge_min(res["peer"], run_peer(args.peer, env, tmp, 2, PEER_Q2_N, log))
                merge_min(res["peer"], run_peer(args.peer, env, tmp, 1, PEER_Q1_N, log))
                print(f"round {rnd + 1} threads {th} done (load {load_average()})", flush=True)
    finally:
        shutil.rmtree(tmp, ignore_errors=True)
    load_end = load_average()

    L = ["# Cook's membrane: fsci against the FEniCSx peer, side by side\n"]
    L.append(f"Written by `bench/run_cooks_vs_peer.py` on {started}. Both codes ran in this one "
             "invocation on this machine, alternating, for every OpenBLAS thread setting; "
             f"{args.rounds} rounds, every time is the minimum over the rounds (and over the "
             "repeats each code does itself: three runs of every case below 10 s for the peer, "
             "of every N <= 16 for fsci). Command: `bench/run_cooks_vs_peer.py --bench "
             f"{os.path.relpath(args.bench, REPO)} --rounds {args.rounds} --threads "
             f"{' '.join(map(str, args.threads))}`.\n")
    L.append(f"* Machine: {cpu_model()}, {os.cpu_count()} hardware threads; load average (1, 5, "
             f"15 min) at the start {load_start}, at the end {load_end} (other engineers use the "
             "machine: load only adds time; the load before and after every command is in the "
             "log below)")
    L.append(f"* OPENBLAS_CORETYPE={os.environ.get('OPENBLAS_CORETYPE', '(unset)')} (inherited "
             "by both codes); OPENBLAS_NUM_THREADS as in each section; both codes link the "
             "system BLAS (/etc/alternatives/libblas.so.3)")
    L.append("* Problem (both): compressible Neo-Hooke, E = 1.0985 MPa, nu = 0.3 (the gallery's "
             "mu = 0.4225 MPa), plane strain, 1/16 N/mm^2 shear traction on the right edge in 10 "
             "equal load steps, u_y at (48, 52) mm; error = |u_y - 14.74| / 14.74")
    L.append(f"* fsci: `{os.path.relpath(args.bench, REPO)} --case E:N ... --csv` (Q1 = quad4 "
             "2x2 Gauss, Q2 = quad9 3x3 Gauss; Newton to ||R||_2 < 1e-10 N as the peer, CHOLMOD; "
             "static steps after the first start from the load predictor, the linearized "
             "response to the load increment solved with the last factorization); t_solve: the "
             "10 load steps; t_setup: mesh + field (DOF map, pattern, solver objects)")
    L.append(f"* peer: `{os.path.basename(args.peer)}` run as `/usr/bin/python3 {os.path.basename(args.peer)} "
             f"--N {' '.join(map(str, PEER_Q2_N))} --degrees 2 --ref-N 0 --outdir <tmp>` and "
             f"`--N {' '.join(map(str, PEER_Q1_N))} --degrees 1 ...` (its defaults: Newton to "
             "||R|| < 1e-10 from the last converged step, MUMPS LU, a JIT warm-up before the "
             "timed runs); t_solve: the 10 load steps; t_setup: mesh, spaces, forms, solver")
    L.append("* Fastest = the configuration with the smallest t_solve among those whose error is "
             "at or below the level (to 1e-4 of it, i.e. equal to the printed digits; both "
             "codes chose from their own measured meshes); the "
             "setup+solve ratio compares the fastest by setup+solve (named when they differ).\n")

    for th in args.threads:
        res = results[th]
        fsci, peer = res["fsci"], res["peer"]
        L.append(f"## OPENBLAS_NUM_THREADS={th}\n")
        levels = []
        for e, n, _ in REFERENCE_CONFIGS:
            k = f"{e} {n}x{n}"
            if k in peer:
                levels.append((f"{peer[k]['err']:.3e} (peer {k})", peer[k]["err"]))
        L.append("Levels = the errors of the peer's reference configurations in this run:\n")
        level_table(L, fsci, peer, levels)
        L.append("Levels as rounded in the issue (0.18 %, 0.06 %, 0.14 %):\n")
        level_table(L, fsci, peer, [(f"{100 * lv:.2f} %", lv) for _, _, lv in REFERENCE_CONFIGS])
        all_rows_table(L, "All fsci configurations measured in this run:", fsci)
        all_rows_table(L, "All peer configurations measured in this run:", peer)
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
