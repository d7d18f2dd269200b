"""Shared pieces of the side-by-side runs against a peer code (run_*_vs_peer.py): the machine
description, running a command with the load recorded before and after, and keeping the
minimum time of every case over rounds (load from other processes only ever adds time)."""

import platform
import subprocess
import sys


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


def run(cmd, env, log):
    """Runs cmd, appends it and the load before/after to log; exits on failure."""
    log.append(f"$ {' '.join(cmd)}   [load before: {load_average()}]")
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
