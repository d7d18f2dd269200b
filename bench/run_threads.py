#!/usr/bin/python3
"""Threads on a busy machine: fsci's runs as shipped before `solver.threads`, with `auto`, with
one thread and with two, idle and under other work, as ratios against one thread in one run.

For every load (--loads, default: idle, cpu, mem, compile), the load's processes are started,
then every case (--cases) runs with every setting, the order of the settings rotating from round
to round; the load is stopped before the next one starts. Loads (two processes each, as many as
the machine's two cores):
  idle     nothing started (other users of the machine may still run: see the load average)
  cpu      two pure CPU loops
  mem      two processes that map 256 MiB, touch every page, unmap it, and start over
  compile  two processes that compile one of fsci's sources (core/config/Config.cpp) over and
           over with g++ -O2 (a `cmake --build -j2` without touching the build tree)
Settings:
  shipped  the fsci binary built before this change (--before), library defaults (OpenBLAS as
           many threads as cores, CHOLMOD's OpenMP regions 4)
  auto     the current binary as shipped (`solver.threads: auto`)
  one      the current binary with --set solver.threads=1
  two      the current binary with --set solver.threads=2
Every run is a child process with OPENBLAS_NUM_THREADS and OMP_NUM_THREADS removed from its
environment; its wall time is measured here, its user and system time with wait4(). The table
reports, per case and load, the mean wall time of the one-thread runs and the other settings'
mean wall times divided by it; every run is listed at the end.

Cases:
  dfg        configs/dfg-2d-1.yaml (quad9 Taylor-Hood, UMFPACK, steady Newton)
  beam-2.5k  the 3D cantilever of the FEniCSx peer's beam_3d.py (Neo-Hooke hex8, nu = 0.3,
  beam-16k   dead traction (0, 0, -2 t) on x = 10, t = 0.2 .. 1 in 5 load steps, CHOLMOD) on
  beam-50k   [32, 4, 4], [64, 8, 8] and [96, 12, 12] cells: configs/beam-3d.yaml with --set
             (no field output: the peer writes none; the checkpoint at the end is written)
  beam-112k  the same on [128, 16, 16] cells (not in the default set: for auto's threshold)

Usage:
    bench/run_threads.py --before PATH [--fsci PATH] [--out FILE] [--rounds N]
                         [--loads idle cpu mem compile] [--cases dfg beam-2.5k ...]
                         [--settings shipped auto one two]
"""

import argparse
import datetime
import os
import re
import shutil
import subprocess
import sys
import tempfile
import time

from sidebyside import cpu_model, load_average, run_measured

REPO = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
DEFAULT_FSCI = os.path.join(REPO, "build", "release", "app", "fsci")

BEAM_SETS = ["--set", "fields.structure.bodies[0].material.poisson_ratio=0.3",
             "--set", "fields.structure.bodies[0].technology=standard",
             "--set", "time.steps=5", "--set", "output.fields=false",
             "--set", 'fields.structure.neumann=[{boundary: xmax, type: dead-traction, '
                      'value: [0, 0, "-2*t"]}]']
CASES = {
    "dfg": ("DFG 2D-1, quad9, 22k DOFs", ["configs/dfg-2d-1.yaml"]),
    "beam-2.5k": ("3D cantilever [32,4,4], 2,475 DOFs",
                  ["configs/beam-3d.yaml", "--set", "fields.structure.bodies[0].mesh.cells=[32,4,4]"]
                  + BEAM_SETS),
    "beam-16k": ("3D cantilever [64,8,8], 15,795 DOFs",
                 ["configs/beam-3d.yaml", "--set", "fields.structure.bodies[0].mesh.cells=[64,8,8]"]
                 + BEAM_SETS),
    "beam-50k": ("3D cantilever [96,12,12], 49,179 DOFs",
                 ["configs/beam-3d.yaml", "--set",
                  "fields.structure.bodies[0].mesh.cells=[96,12,12]"] + BEAM_SETS),
    # Not in the default set: where two threads start to pay (auto's threshold).
    "beam-112k": ("3D cantilever [128,16,16], 111,843 DOFs",
                  ["configs/beam-3d.yaml", "--set",
                   "fields.structure.bodies[0].mesh.cells=[128,16,16]"] + BEAM_SETS),
}
DEFAULT_CASES = ["dfg", "beam-2.5k", "beam-16k", "beam-50k"]
SETTINGS = ["shipped", "auto", "one", "two"]

CPU_LOOP = "while True: pass"
MEM_TOUCH = """
import mmap
n = 256 << 20
while True:
    m = mmap.mmap(-1, n)
    for i in range(0, n, 4096):
        m[i] = 1
    m.close()
"""


def compile_loop():
    cmd = ["c++", "-std=c++20", "-O2", "-I", REPO, "-isystem", "/usr/include/eigen3", "-c",
           os.path.join(REPO, "core", "config", "Config.cpp"), "-o", os.devnull]
    return f"import subprocess\nwhile True:\n    subprocess.run({cmd!r})\n"


def start_load(kind):
    code = {"cpu": CPU_LOOP, "mem": MEM_TOUCH, "compile": compile_loop()}.get(kind)
    if code is None:
        return []
    procs = [subprocess.Popen([sys.executable, "-c", code], stdout=subprocess.DEVNULL,
                              stderr=subprocess.DEVNULL, start_new_session=True) for _ in range(2)]
    time.sleep(3)  # let the load settle (the compiler reach its hot phase, memory be mapped)
    return procs


def stop_load(procs):
    for p in procs:
        try:
            os.killpg(p.pid, 15)  # its own session: the loop and the compiler it started
        except ProcessLookupError:
            pass
    for p in procs:
        p.wait()


def child_env():
    env = dict(os.environ)
    for k in ("OPENBLAS_NUM_THREADS", "OMP_NUM_THREADS", "OMP_THREAD_LIMIT", "OMP_DYNAMIC"):
        env.pop(k, None)
    return env


def run_once(cmd, out_dir, timeout):
    """Runs cmd; returns (wall, user, sys, the BLAS threads the run logged or '')."""
    m = run_measured(cmd + ["-q", "--output", out_dir], REPO, child_env(), timeout)
    threads = ""
    log = os.path.join(out_dir, "run.log")
    if os.path.exists(log):
        with open(log) as f:
            counts = re.findall(r"factorization of \S+ flops: (\d+) BLAS thread", f.read())
        threads = "/".join(sorted(set(counts)))
    return m["wall"], m["user"], m["sys"], threads


def command(setting, args, case_args):
    if setting == "shipped":
        return [args.before] + ["run"] + case_args
    extra = {"auto": [], "one": ["--set", "solver.threads=1"],
             "two": ["--set", "solver.threads=2"]}[setting]
    return [args.fsci, "run"] + case_args + extra


def shown(path):
    """A binary's path for the results: relative to the repository, or a placeholder."""
    rel = os.path.relpath(path, REPO)
    return "FSCI" if rel.startswith("..") else rel


def mean(xs):
    return sum(xs) / len(xs) if xs else float("nan")


def main():
    ap = argparse.ArgumentParser(description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--fsci", default=DEFAULT_FSCI, help="the fsci binary to measure")
    ap.add_argument("--before", help="an fsci binary built before solver.threads existed "
                    "(the 'shipped' setting; omit it to skip that column)")
    ap.add_argument("--out", default=os.path.join(REPO, "bench", "results", "threads.md"))
    ap.add_argument("--rounds", type=int, default=2)
    ap.add_argument("--loads", nargs="+", default=["idle", "cpu", "mem", "compile"])
    ap.add_argument("--cases", nargs="+", default=DEFAULT_CASES, choices=list(CASES))
    ap.add_argument("--settings", nargs="+", default=SETTINGS)
    ap.add_argument("--timeout", type=float, default=900, help="seconds per run")
    ap.add_argument("--title", default="Threads on a busy machine: shipped defaults, `auto`, "
                    "one and two threads")
    ap.add_argument("--note", default="", help="a paragraph for the head of the table (e.g. "
                    "how the run was started)")
    args = ap.parse_args()
    settings = [s for s in args.settings if s != "shipped" or args.before]
    for b in [args.fsci] + ([args.before] if args.before else []):
        if not os.access(b, os.X_OK):
            sys.exit(f"not an executable: {b}")

    tmp = tempfile.mkdtemp(prefix="threads-bench-")
    started = datetime.datetime.now(datetime.timezone.utc).isoformat(timespec="seconds")
    load_start = load_average()
    runs = []  # (load, case, setting, round, wall, user, sys, threads, loadavg before)
    try:
        for load in args.loads:
            procs = start_load(load)
            try:
                for rnd in range(args.rounds):
                    order = settings[rnd % len(settings):] + settings[:rnd % len(settings)]
                    for case in args.cases:
                        for s in order:
                            la = load_average()
                            out = os.path.join(tmp, f"{case}-{s}")
                            r = run_once(command(s, args, CASES[case][1]), out, args.timeout)
                            shutil.rmtree(out, ignore_errors=True)
                            runs.append((load, case, s, rnd) + r + (la,))
                            print(f"{load:8s} {case:10s} {s:8s} round {rnd + 1}: wall {r[0]:7.2f} s"
                                  f" user {r[1]:6.2f} sys {r[2]:6.2f} threads {r[3] or '-'}"
                                  f"  (load {la})", flush=True)
            finally:
                stop_load(procs)
    finally:
        shutil.rmtree(tmp, ignore_errors=True)
    write_table(args, settings, runs, started, load_start, load_average())


def write_table(args, settings, runs, started, load_start, load_end):
    def pick(load, case, s, i):
        return [r[i] for r in runs if r[0] == load and r[1] == case and r[2] == s]

    others = [s for s in settings if s != "one"]
    L = [f"# {args.title}\n"]
    if args.note:
        L.append(args.note + "\n")
    L.append(f"Written by `bench/run_threads.py` on {started}: every case with every setting, "
             f"under every load, {args.rounds} rounds, in this one invocation. Command: "
             f"`bench/run_threads.py --fsci {shown(args.fsci)}"
             + (" --before BEFORE" if args.before else "")
             + f" --rounds {args.rounds} --loads {' '.join(args.loads)}"
             + f" --cases {' '.join(args.cases)} --settings {' '.join(settings)}`"
             + (" (BEFORE: `app/fsci` built from the commit before `solver.threads`)"
                if args.before else "")
             + (" (FSCI: a copy of `app/fsci` built from this commit)"
                if shown(args.fsci) == "FSCI" else "") + ".\n")
    L.append(f"* Machine: {cpu_model()}, {os.cpu_count()} hardware threads; load average (1, 5, "
             f"15 min) at the start {load_start}, at the end {load_end}. Other engineers use "
             "this machine: the idle rows are not idle (the load before every run is listed "
             "below).")
    L.append(f"* OPENBLAS_CORETYPE={os.environ.get('OPENBLAS_CORETYPE', '(unset)')} (inherited); "
             "OPENBLAS_NUM_THREADS and OMP_NUM_THREADS removed from every run's environment.")
    L.append("* Settings: shipped = the binary before `solver.threads` with the library defaults "
             "(OpenBLAS one thread per core, CHOLMOD's OpenMP regions 4 threads); auto = "
             "`solver.threads: auto` (the default); one / two = `--set solver.threads=1 / 2`. "
             "'auto's threads' is the BLAS thread count the run logged for its factorizations.")
    L.append("* Each cell: mean wall time over the rounds divided by the mean wall time of the "
             "one-thread runs of the same case under the same load, and in brackets the same "
             "ratio of CPU time (user + system), which other work disturbs far less; `auto` must "
             "stay at or below 1.5 in wall time.\n")
    L.append("| case | load | one thread: wall [s] (user, sys) | "
             + " | ".join(f"{s} / one: wall (cpu)" for s in others) + " | auto's threads |")
    L.append("|---|---|---:|" + "---:|" * len(others) + "---|")
    worst = {}
    for case in args.cases:
        for load in args.loads:
            one = mean(pick(load, case, "one", 4))
            one_cpu = mean([u + y for u, y in zip(pick(load, case, "one", 5),
                                                  pick(load, case, "one", 6))])
            cells = [CASES[case][0], load,
                     f"{one:.2f} ({mean(pick(load, case, 'one', 5)):.2f}, "
                     f"{mean(pick(load, case, 'one', 6)):.2f})"]
            for s in others:
                ratio = mean(pick(load, case, s, 4)) / one
                cpu = mean([u + y for u, y in zip(pick(load, case, s, 5),
                                                  pick(load, case, s, 6))]) / one_cpu
                cells.append(f"{ratio:.2f} ({cpu:.2f})")
                worst[s] = max(worst.get(s, 0.0), ratio)
            cells.append(", ".join(sorted(set(pick(load, case, "auto", 7)))) or "-")
            L.append("| " + " | ".join(cells) + " |")
    L.append("")
    L.append("Largest wall-time ratio over all cases and loads: "
             + ", ".join(f"{s} {worst[s]:.2f}" for s in others) + ".\n")
    L.append("## Every run\n")
    L.append("| load | case | setting | round | wall [s] | user [s] | sys [s] | BLAS threads "
             "logged | load average before |")
    L.append("|---|---|---|---:|---:|---:|---:|---|---|")
    for r in runs:
        L.append(f"| {r[0]} | {r[1]} | {r[2]} | {r[3] + 1} | {r[4]:.2f} | {r[5]:.2f} | "
                 f"{r[6]:.2f} | {r[7] or '-'} | {r[8]} |")
    L.append("")
    os.makedirs(os.path.dirname(os.path.abspath(args.out)), exist_ok=True)
    with open(args.out, "w") as f:
        f.write("\n".join(L))
    print(f"wrote {args.out}")


if __name__ == "__main__":
    main()
