#!/usr/bin/python3
"""The 3D cantilever side by side: fsci (`fsci run configs/beam-3d.yaml`) and a peer script,
one invocation.

The problem is the peer's (beam_3d.py, FEniCSx / dolfinx, MUMPS Cholesky): box [0,10] x [0,1] x
[0,1], [8n, n, n] hex8 cells with 2x2x2 Gauss points, compressible Neo-Hooke E = 1000, nu = 0.3,
clamped at x = 0, dead traction (0, 0, -2 t) on x = 10, t = 0.2 ... 1 in 5 load steps, Newton
from the last converged state to ||R|| < 1e-9. fsci runs the teaching scene configs/beam-3d.yaml
with the overrides in BEAM_SETS, which make it exactly that problem (the scene itself is a
follower-pressure F-bar beam), and the peer's convergence test (residual only, 1e-9, no relative
test). Each --option adds a column of fsci runs with extra `--set`s (e.g. a Newton method).

In every round, for the meshes n = --n (default 4 8 12: [32,4,4], [64,8,8], [96,12,12]), the peer
runs once (all meshes in one process, after its JIT warm-up), then fsci with the shipped defaults
and with each option, one mesh per process; every time is the minimum over --rounds rounds (load
from other processes only adds time). The load average before and after every command is in the
log. Solve time = the 5 load steps: the peer's t_solve, fsci's wall time of its time loop (the
last step's `wall` in its log). user/sys: the CPU time of the whole process (the peer's covers
its JIT warm-up, its set-up and all meshes; fsci's one mesh).

The peer script is never copied: its path is a required argument (--peer).

Usage:
    bench/run_beam3d_vs_peer.py --peer PATH [--fsci PATH] [--n 4 8 12] [--rounds 2]
        [--option "NAME=KEY=VALUE[,KEY=VALUE...]" ...] [--out FILE]
"""

import argparse
import datetime
import os
import re
import shutil
import sys
import tempfile

from sidebyside import cpu_model, load_average, run_with_usage

REPO = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
DEFAULT_FSCI = os.path.join(REPO, "build", "release", "app", "fsci")
SCENE = "configs/beam-3d.yaml"
BEAM_SETS = ["fields.structure.bodies[0].material.poisson_ratio=0.3",
             "fields.structure.bodies[0].technology=standard",
             "time.steps=5", "output.fields=false",
             'fields.structure.neumann=[{boundary: xmax, type: dead-traction, '
             'value: [0, 0, "-2*t"]}]',
             # the peer's convergence test: ||R|| < 1e-9, nothing else
             "solver.newton.convergence=residual", "solver.newton.residual_tolerance=1e-9",
             "solver.newton.relative_tolerance=0"]
UZ_AGREE = 1e-7  # relative: options must give the defaults' u_z to this (Newton tolerance)


def parse_option(text):
    name, _, sets = text.partition("=")
    if not sets:
        sys.exit(f"--option needs NAME=KEY=VALUE[,KEY=VALUE...], got '{text}'")
    return name, sets.split(",")


def run_fsci(binary, n, extra, tmp, log):
    out_dir = os.path.join(tmp, "fsci-out")
    cmd = [binary, "run", SCENE, "--output", out_dir,
           "--set", f"fields.structure.bodies[0].mesh.cells=[{8 * n},{n},{n}]"]
    for s in BEAM_SETS + extra:
        cmd += ["--set", s]
    text, usage = run_with_usage(cmd, dict(os.environ), log, cwd=REPO)
    shutil.rmtree(out_dir, ignore_errors=True)
    steps = re.findall(r"step\s+\d+\s+t = \S+\s+iterations\s+(\d+)\s+wall ([0-9.e+-]+) (ms|s)",
                       text)
    uz = re.search(r"uz_tip = (\S+?),", text)
    eq = re.search(r"(\d+) equations", text)
    if len(steps) != 5 or not uz:
        sys.stderr.write(text)
        sys.exit("could not read the fsci run's steps and u_z")
    last = float(steps[-1][1]) * (1e-3 if steps[-1][2] == "ms" else 1.0)
    return {"t_solve": last, "its": "+".join(s[0] for s in steps),
            "nits": sum(int(s[0]) for s in steps), "uz": float(uz.group(1)),
            "equations": int(eq.group(1)) if eq else 0, "user": usage["user"],
            "sys": usage["sys"], "wall": usage["wall"]}


def run_peer(peer, ns, log):
    cmd = ["/usr/bin/python3", peer, "--n"] + [str(n) for n in ns]
    text, usage = run_with_usage(cmd, dict(os.environ), log)
    rows = {}
    for line in text.splitlines():
        parts = line.strip().split(",")
        if len(parts) == 7 and parts[0].isdigit():
            n = int(parts[0])
            rows[n] = {"dofs": int(parts[2]), "uz": float(parts[3]), "its": parts[4],
                       "nits": sum(int(x) for x in parts[4].split("+")),
                       "t_setup": float(parts[5]), "t_solve": float(parts[6])}
    if set(rows) != set(ns):
        sys.stderr.write(text)
        sys.exit("could not read the peer's results")
    return rows, usage


def keep_min(acc, key, row):
    if key not in acc or row["t_solve"] < acc[key]["t_solve"]:
        acc[key] = row


def main():
    ap = argparse.ArgumentParser(description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--peer", required=True, help="the peer script (beam_3d.py)")
    ap.add_argument("--fsci", default=DEFAULT_FSCI, help="the fsci executable")
    ap.add_argument("--n", type=int, nargs="+", default=[4, 8, 12])
    ap.add_argument("--rounds", type=int, default=2)
    ap.add_argument("--option", action="append", default=[],
                    help="NAME=KEY=VALUE[,KEY=VALUE...]: fsci with these --set overrides")
    ap.add_argument("--out", default=os.path.join(REPO, "bench", "results",
                                                  "structure-3d-vs-peer.md"))
    args = ap.parse_args()
    if not os.path.isfile(args.peer):
        sys.exit(f"peer script not found: {args.peer} (pass --peer PATH)")
    if not os.access(args.fsci, os.X_OK):
        sys.exit(f"fsci not found: {args.fsci} (build it and pass --fsci PATH)")
    options = [("defaults", [])] + [parse_option(o) for o in args.option]

    log = []
    tmp = tempfile.mkdtemp(prefix="beam3d-vs-peer-")
    started = datetime.datetime.now(datetime.timezone.utc).isoformat(timespec="seconds")
    load_start = load_average()
    peer, fsci, peer_usage = {}, {}, None
    try:
        for rnd in range(args.rounds):
            log.append(f"# round {rnd + 1}")
            rows, usage = run_peer(args.peer, args.n, log)
            for n, r in rows.items():
                keep_min(peer, n, r)
            if peer_usage is None or usage["wall"] < peer_usage["wall"]:
                peer_usage = usage
            for n in args.n:
                for name, sets in options:
                    keep_min(fsci, (name, n), run_fsci(args.fsci, n, sets, tmp, log))
            print(f"round {rnd + 1} done (load {load_average()})", flush=True)
    finally:
        shutil.rmtree(tmp, ignore_errors=True)
    load_end = load_average()

    # The best option per mesh: the fastest whose u_z agrees with the defaults'.
    def agrees(name, n):
        d, o = fsci[("defaults", n)]["uz"], fsci[(name, n)]["uz"]
        return abs(o - d) <= UZ_AGREE * abs(d)

    L = ["# 3D cantilever: fsci against the FEniCSx peer, side by side\n"]
    L.append(f"Written by `bench/run_beam3d_vs_peer.py` on {started}. Both codes ran in this one "
             f"invocation on this machine, alternating; {args.rounds} rounds, every time the "
             "minimum over them. Command: `bench/run_beam3d_vs_peer.py --peer beam_3d.py --fsci "
             f"{os.path.relpath(args.fsci, REPO) if not os.path.relpath(args.fsci, REPO).startswith('..') else 'FSCI'}"
             f" --n {' '.join(map(str, args.n))} --rounds {args.rounds}"
             + "".join(f" --option \"{o}\"" for o in args.option) + "`.\n")
    L.append(f"* Machine: {cpu_model()}, {os.cpu_count()} hardware threads; load average (1, 5, "
             f"15 min) at the start {load_start}, at the end {load_end}. Other engineers use "
             "this machine: their load only adds time, which the minimum over rounds reduces "
             "but does not remove (the load before and after every command is in the log).")
    L.append(f"* OPENBLAS_CORETYPE={os.environ.get('OPENBLAS_CORETYPE', '(unset)')}, "
             f"OPENBLAS_NUM_THREADS={os.environ.get('OPENBLAS_NUM_THREADS', '(unset)')}, "
             f"OMP_NUM_THREADS={os.environ.get('OMP_NUM_THREADS', '(unset)')} (inherited by "
             "both codes).")
    L.append("* Problem (both): the peer's — [8n, n, n] hex8, Neo-Hooke E = 1000, nu = 0.3, dead "
             "traction (0, 0, -2 t) at x = 10, 5 load steps, Newton to ||R|| < 1e-9; u_z at "
             "(10, 0.5, 0.5). fsci: `fsci run " + SCENE + "` with `--set` "
             + ", ".join(f"`{s}`" for s in BEAM_SETS) + ".")
    L.append("* peer: `/usr/bin/python3 beam_3d.py --n ...` (MUMPS Cholesky, its JIT warm-up "
             "before the timed runs). Solve = the 5 load steps.")
    L.append("* fsci columns: `defaults` = the shipped solver settings (CHOLMOD, ordering "
             "`auto`, `solver.threads: auto`, full Newton); each option adds its overrides: "
             + "; ".join(f"`{n}`: " + ", ".join(f"`{s}`" for s in sets)
                         for n, sets in options[1:]) + ".\n")

    L.append("| mesh | DOFs | peer solve [s] | fsci defaults solve [s] | ratio peer / fsci "
             "| best option | its solve [s] | ratio | Newton its peer / defaults / best | "
             "u_z peer | u_z fsci (defaults) |")
    L.append("|---|---:|---:|---:|---:|---|---:|---:|---|---:|---:|")
    for n in args.n:
        p, d = peer[n], fsci[("defaults", n)]
        best = min((fsci[(name, n)]["t_solve"], name) for name, _ in options if agrees(name, n))
        b = fsci[(best[1], n)]
        L.append(f"| [{8 * n}, {n}, {n}] | {p['dofs']} | {p['t_solve']:.3f} | {d['t_solve']:.3f} "
                 f"| {p['t_solve'] / d['t_solve']:.2f} | {best[1]} | {b['t_solve']:.3f} | "
                 f"{p['t_solve'] / b['t_solve']:.2f} | {p['nits']} / {d['nits']} / {b['nits']} | "
                 f"{p['uz']:.10g} | {d['uz']:.10g} |")
    L.append("")
    L.append("Every fsci run (the fastest round): solve time, Newton iterations per load step, "
             "u_z, and the process's wall, user and system time; sys / wall is the kernel's "
             "share:\n")
    L.append("| mesh | setting | solve [s] | Newton its | u_z | wall [s] | user [s] | sys [s] | "
             "sys / wall | u_z agrees with defaults |")
    L.append("|---|---|---:|---|---:|---:|---:|---:|---:|---|")
    for n in args.n:
        for name, _ in options:
            r = fsci[(name, n)]
            L.append(f"| [{8 * n}, {n}, {n}] | {name} | {r['t_solve']:.3f} | {r['its']} "
                     f"({r['nits']}) | {r['uz']:.10g} | {r['wall']:.2f} | {r['user']:.2f} | "
                     f"{r['sys']:.2f} | {100 * r['sys'] / r['wall']:.1f} % | "
                     f"{'yes' if agrees(name, n) else 'NO'} |")
    L.append("")
    L.append("The peer per mesh (fastest round): "
             + "; ".join(f"n = {n}: solve {peer[n]['t_solve']:.3f} s, set-up "
                         f"{peer[n]['t_setup']:.3f} s, Newton its {peer[n]['its']}"
                         for n in args.n)
             + f". Its process (all meshes, JIT warm-up, fastest round): wall "
               f"{peer_usage['wall']:.1f} s, user {peer_usage['user']:.1f} s, sys "
               f"{peer_usage['sys']:.1f} s.\n")
    L.append("## Log\n")
    L.append("```")
    L.extend(log)
    L.append("```")
    with open(args.out, "w") as f:
        f.write("\n".join(L) + "\n")
    print(f"wrote {args.out}")


if __name__ == "__main__":
    main()
