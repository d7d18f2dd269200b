#!/usr/bin/python3
"""Where a long unsteady run spends its time in the kernel: DFG 2D-2 (configs/dfg-2d-2.yaml,
quad9 Taylor-Hood on the level-0 channel, Crank-Nicolson, UMFPACK) for --steps steps with the
current fsci binary (--fsci) and, if given, a binary built before `solver.threads` (--before,
library default threads), one after the other in this invocation. Without --before, the table
shows the figures issue 8 recorded for the old binary (800 steps) as the baseline.

For every run: wall time (measured here), user and system time, minor and major page faults,
voluntary and involuntary context switches (wait4). Then, to name the cause, a short run of each
binary (--strace-steps steps) under `strace -f -c`, which counts the system calls of all its
threads: the calls that dominate the system time are listed.

Usage:
    bench/run_dfg_kernel_time.py [--before PATH] [--fsci PATH] [--steps 800] [--rounds 1]
                                 [--strace-steps 20] [--out FILE]
"""

import argparse
import datetime
import os
import shutil
import subprocess
import sys
import tempfile

from sidebyside import cpu_model, load_average, run_measured

REPO = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
DEFAULT_FSCI = os.path.join(REPO, "build", "release", "app", "fsci")
SCENE = "configs/dfg-2d-2.yaml"
DT = 0.01  # the scene's time step
# Issue 8 ("Must measure"): the binary before `solver.threads`, 800 steps of this scene, as the
# issue states them (wall 4 min 5 s, user 4 min 50 s, system 2 min 6 s; nothing else recorded).
ISSUE_BEFORE = {"steps": 800, "wall": 245.0, "user": 290.0, "sys": 126.0}


def shown(path):
    """A binary's path for the results: relative to the repository, or a placeholder."""
    rel = os.path.relpath(path, REPO)
    return "FSCI" if rel.startswith("..") else rel


def child_env():
    env = dict(os.environ)
    for k in ("OPENBLAS_NUM_THREADS", "OMP_NUM_THREADS"):
        env.pop(k, None)
    return env


def scene_args(binary, steps, out):
    return [binary, "run", SCENE, "-q", "--output", out, "--set", f"time.end={steps * DT:.6g}"]


def strace_top(binary, steps, tmp, n=4):
    """The n system calls with the most time under strace -f -c, as (name, calls, seconds)."""
    summary = os.path.join(tmp, "strace.txt")
    out = os.path.join(tmp, "strace-run")
    cmd = ["strace", "-f", "-c", "-o", summary] + scene_args(binary, steps, out)
    subprocess.run(cmd, cwd=REPO, env=child_env(), stdout=subprocess.DEVNULL,
                   stderr=subprocess.DEVNULL, check=True)
    rows = []
    with open(summary) as f:
        for line in f:
            parts = line.split()
            # "% time  seconds  usecs/call  calls  [errors]  syscall"
            if len(parts) >= 5 and parts[0].replace(".", "").isdigit() and parts[-1] != "total":
                rows.append((parts[-1], int(parts[3]), float(parts[1])))
    shutil.rmtree(out, ignore_errors=True)
    return sorted(rows, key=lambda r: -r[2])[:n]


def main():
    ap = argparse.ArgumentParser(description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--fsci", default=DEFAULT_FSCI)
    ap.add_argument("--before", default=None,
                    help="an fsci binary built before solver.threads existed (default: the "
                    "figures recorded in issue 8)")
    ap.add_argument("--steps", type=int, default=800)
    ap.add_argument("--rounds", type=int, default=1)
    ap.add_argument("--strace-steps", type=int, default=20,
                    help="steps of the strace runs (0: none)")
    ap.add_argument("--out", default=os.path.join(REPO, "bench", "results",
                                                  "dfg-kernel-time.md"))
    args = ap.parse_args()
    binaries = [("after (`auto`)", args.fsci)]
    if args.before:
        binaries.insert(0, ("before (library defaults)", args.before))
    for _, b in binaries:
        if not os.access(b, os.X_OK):
            sys.exit(f"not an executable: {b}")

    tmp = tempfile.mkdtemp(prefix="dfg-kernel-")
    started = datetime.datetime.now(datetime.timezone.utc).isoformat(timespec="seconds")
    runs, straces = [], {}
    try:
        for rnd in range(args.rounds):
            for name, b in binaries:
                la = load_average()
                out = os.path.join(tmp, "run")
                m = run_measured(scene_args(b, args.steps, out), REPO, child_env(), 7200)
                shutil.rmtree(out, ignore_errors=True)
                runs.append((name, rnd, m, la))
                print(f"{name}: wall {m['wall']:.1f} s, user {m['user']:.1f} s, "
                      f"sys {m['sys']:.1f} s (load {la})", flush=True)
        if args.strace_steps > 0 and shutil.which("strace"):
            for name, b in binaries:
                straces[name] = strace_top(b, args.strace_steps, tmp)
    finally:
        shutil.rmtree(tmp, ignore_errors=True)

    L = ["# DFG 2D-2, a long unsteady run: user, system and wall time before and after "
         "`solver.threads`\n"]
    before_text = ("BEFORE: `app/fsci` built from the commit before `solver.threads`"
                   if args.before else
                   "no --before: the first row is the old binary's run as issue 8 recorded it")
    L.append(f"Written by `bench/run_dfg_kernel_time.py` on {started}: `{SCENE}` for "
             f"{args.steps} Crank-Nicolson steps (`--set time.end={args.steps * DT:.6g}`), "
             f"{args.rounds} round(s)" + (", the two binaries one after the other" if args.before
                                          else "") + ". Command: "
             f"`bench/run_dfg_kernel_time.py " + ("--before BEFORE " if args.before else "") +
             f"--fsci {shown(args.fsci)} --steps {args.steps} --rounds {args.rounds}"
             f"` ({before_text}"
             + ("; FSCI: a copy of `app/fsci` built from this commit" if shown(args.fsci) == "FSCI"
                else "") + ").\n")
    L.append(f"* Machine: {cpu_model()}, {os.cpu_count()} hardware threads; load average before "
             "each run in the table (other engineers use this machine).")
    L.append(f"* OPENBLAS_CORETYPE={os.environ.get('OPENBLAS_CORETYPE', '(unset)')}; "
             "OPENBLAS_NUM_THREADS and OMP_NUM_THREADS removed from the runs' environment.\n")
    L.append("| binary | round | wall [s] | user [s] | sys [s] | (user + sys) / wall | minor "
             "faults | major faults | voluntary / involuntary context switches | load before |")
    L.append("|---|---:|---:|---:|---:|---:|---:|---:|---|---|")
    if not args.before:
        b = ISSUE_BEFORE
        L.append(f"| before (issue 8, {b['steps']} steps, as recorded) | - | {b['wall']:.1f} | "
                 f"{b['user']:.1f} | {b['sys']:.1f} | {(b['user'] + b['sys']) / b['wall']:.2f} | "
                 "- | - | - | - |")
    for name, rnd, m, la in runs:
        L.append(f"| {name} | {rnd + 1} | {m['wall']:.1f} | {m['user']:.1f} | {m['sys']:.1f} | "
                 f"{(m['user'] + m['sys']) / m['wall']:.2f} | {m['minflt']} | {m['majflt']} | "
                 f"{m['nvcsw']} / {m['nivcsw']} | {la} |")
    L.append("")
    if straces:
        L.append(f"System calls with the most time, `strace -f -c` over {args.strace_steps} "
                 "steps (all threads; strace slows every call, so only the counts and the "
                 "ranking matter):\n")
        L.append("| binary | system call | calls | seconds |")
        L.append("|---|---|---:|---:|")
        for name, rows in straces.items():
            for call, calls, sec in rows:
                L.append(f"| {name} | {call} | {calls} | {sec:.3f} |")
        L.append("")
    with open(args.out, "w") as f:
        f.write("\n".join(L))
    print(f"wrote {args.out}")


if __name__ == "__main__":
    main()
