"""Shared pieces of the side-by-side runs against a peer code (run_*_vs_peer.py) and the thread
benchmarks (run_threads.py, run_dfg_kernel_time.py): the machine description, running a command
with the load recorded before and after or with its resource usage, and keeping the minimum time
of every case over rounds (load from other processes only ever adds time)."""

import os
import platform
import subprocess
import sys
import tempfile
import time


def load_average():
    with open("/proc/loadavg") as f:
        return " ".join(f.read().split()[:3])


def cpu_model():
    try:
        with open("/proc/cpuinfo") as f:
            for line in f:
                if line.startswith("model name"):
                    return line.split(":", 1)[1].strip()
    except OSError:
        pass
    return platform.processor() or "unknown"


REPO = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def shown_arg(arg):
    """An argument as the results show it: paths inside the repository relative to it, the
    temporary directory as <tmp>, any other absolute path by its file name (the results are read
    on other machines, where this machine's paths mean nothing)."""
    if not os.path.isabs(arg):
        return arg
    rel = os.path.relpath(arg, REPO)
    if not rel.startswith(".."):
        return rel
    tmp = tempfile.gettempdir()
    if arg.startswith(tmp + os.sep):
        first = arg[len(tmp) + 1:].split(os.sep, 1)
        return "<tmp>" + (os.sep + first[1] if len(first) > 1 else "")
    if arg.startswith("/usr/"):
        return arg
    return os.path.basename(arg)


def run(cmd, env, log):
    """Runs cmd, appends it (paths as shown_arg shows them) and the load before/after to log;
    exits on failure."""
    log.append(f"$ {' '.join(shown_arg(a) for a in cmd)}   [load before: {load_average()}]")
    p = subprocess.run(cmd, env=env, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    log.append(f"  exit {p.returncode}, load after: {load_average()}")
    if p.returncode != 0:
        sys.stderr.write(p.stdout)
        sys.exit(f"command failed: {' '.join(cmd)}")
    return p.stdout


def merge_min(acc, new, times=("t_setup", "t_solve", "t_mesh")):
    """Keeps the minimum of every time over rounds (the accuracy figures are identical)."""
    for k, v in new.items():
        if k not in acc:
            acc[k] = dict(v)
        else:
            for t in times:
                if t in v:
                    acc[k][t] = min(acc[k][t], v[t])


def run_measured(cmd, cwd, env, timeout):
    """Runs cmd (output discarded, stderr kept for errors); returns its wall time measured here
    and, from wait4(), user and system time, minor and major page faults, voluntary and
    involuntary context switches. Exits on failure or timeout."""
    t0 = time.perf_counter()
    p = subprocess.Popen(cmd, cwd=cwd, env=env, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE)
    while True:
        pid, status, ru = os.wait4(p.pid, os.WNOHANG)
        if pid:
            break
        if time.perf_counter() - t0 > timeout:
            p.kill()
            os.wait4(p.pid, 0)
            sys.exit(f"timed out after {timeout} s: {' '.join(cmd)}")
        time.sleep(0.01)
    wall = time.perf_counter() - t0
    p.returncode = os.waitstatus_to_exitcode(status)
    err = p.stderr.read().decode(errors="replace")
    if p.returncode != 0:
        sys.exit(f"command failed ({p.returncode}): {' '.join(cmd)}\n{err}")
    return {"wall": wall, "user": ru.ru_utime, "sys": ru.ru_stime, "minflt": ru.ru_minflt,
            "majflt": ru.ru_majflt, "nvcsw": ru.ru_nvcsw, "nivcsw": ru.ru_nivcsw}


def run_with_usage(cmd, env, log, cwd=None):
    """As run(), and returns (output, usage): the command's stdout and stderr together, and its
    wall time (measured here), user and system CPU time and minor page faults (wait4)."""
    log.append(f"$ {' '.join(shown_arg(a) for a in cmd)}   [load before: {load_average()}]")
    t0 = time.perf_counter()
    p = subprocess.Popen(cmd, cwd=cwd, env=env, stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                         text=True)
    out = p.stdout.read()
    _, status, ru = os.wait4(p.pid, 0)
    wall = time.perf_counter() - t0
    code = os.waitstatus_to_exitcode(status)
    log.append(f"  exit {code}, load after: {load_average()}")
    if code != 0:
        sys.stderr.write(out)
        sys.exit(f"command failed: {' '.join(cmd)}")
    return out, {"wall": wall, "user": ru.ru_utime, "sys": ru.ru_stime, "minflt": ru.ru_minflt}
