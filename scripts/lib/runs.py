"""Running holdfast from the experiment scripts: one run under a wall-clock limit, its outcome kept in
<output>/status as "<ok | rc N> <wall seconds>", so that a script can analyse earlier runs again."""
import os
import subprocess
import time


def run(cmd, d, limit):
    """Runs cmd (whose output directory is d) with its output discarded, for at most limit seconds.
    Writes d/status; returns (rc, wall seconds), rc = -1 at the limit."""
    t0 = time.time()
    try:
        rc = subprocess.run(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.STDOUT, timeout=limit).returncode
    except subprocess.TimeoutExpired:
        rc = -1
    wall = time.time() - t0
    os.makedirs(d, exist_ok=True)
    with open(os.path.join(d, "status"), "w") as f:
        f.write(f"{'ok' if rc == 0 else f'rc {rc}'} {wall:.0f}\n")
    return rc, wall


def status(d):
    """(status, wall seconds as text) of the run in d, or None when it has no status (never run, or
    still running)."""
    path = os.path.join(d, "status")
    if not os.path.exists(path):
        return None
    words = open(path).read().split()
    return " ".join(words[:-1]), words[-1]
