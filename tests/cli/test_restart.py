#!/usr/bin/python3
"""Checkpoint and restart (issue 15): a run killed mid-way (SIGKILL) and continued from its last checkpoint
ends in the uninterrupted run's state, bitwise, with series.csv and the snapshots as if never stopped; for
the dam break (implicit Euler and holdfast's BDF2), a porous scene, and the granular scene with the
displacement and the m_c ramp. IDA restarts afresh from a checkpoint: the same result to its tolerances. SIGTERM stops
a run with a checkpoint, a non-zero exit and a message naming -holdfast_restart. A checkpoint written on 2
ranks continues on 1 and the reverse, to solver tolerance. Prints 'N passed, N failed'.
usage: test_restart.py HOLDFAST SOURCE_DIR MPIEXEC"""
import csv
import glob
import os
import shutil
import signal
import subprocess
import sys
import time

exe, src, mpiexec = sys.argv[1:4]
work = os.path.abspath("out/test_restart")
shutil.rmtree(work, ignore_errors=True)
os.makedirs(work)
os.environ.update(OMPI_ALLOW_RUN_AS_ROOT="1", OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1")
passed = failed = 0

SCENES = {
    "dam-break": f"-options_file {src}/cases/dam-break/scene.opts -dm_plex_box_faces 30,18 -holdfast_time_end 0.1 "
                 "-holdfast_output_interval 0.05",
    # holdfast's BDF2 keeps its previous level in the checkpoint: bitwise too
    "dam-break-bdf2": f"-options_file {src}/cases/dam-break/scene.opts -dm_plex_box_faces 30,18 "
                      "-holdfast_time_end 0.1 -holdfast_output_interval 0.05 -holdfast_integrator bdf2",
    "porous": f"-options_file {src}/cases/porous-dam-break/scene.opts -dm_plex_box_faces 34,22 "
              "-holdfast_time_end 0.1 -holdfast_output_interval 0.05",
    "granular": f"-options_file {src}/cases/granular-collapse/scene.opts -dm_plex_box_faces 30,10 "
                "-granular_mc_initial 1e2 -granular_mc_ramp_time 0.02 -holdfast_time_end 0.04 "
                "-holdfast_output_interval 0.02",
}


def check(name, ok, detail=""):
    global passed, failed
    print(("PASS " if ok else "FAIL ") + name + ("" if ok else "\n" + str(detail)[-2000:]), flush=True)
    passed, failed = passed + ok, failed + (not ok)


def command(scene, out, ranks=1, extra=()):
    cmd = [exe, *SCENES[scene].split(), "-holdfast_quiet", "-holdfast_output", os.path.join(work, out), *extra]
    return ([mpiexec, "-n", str(ranks), "--oversubscribe"] if ranks > 1 else []) + cmd


def run(scene, out, ranks=1, extra=()):
    p = subprocess.run(command(scene, out, ranks, extra), capture_output=True, text=True, errors="replace",
                       timeout=600)
    return p.returncode, p.stdout + p.stderr


def rows(out):
    """series.csv without the wall-time column, and whether every row is complete."""
    with open(os.path.join(work, out, "series.csv")) as f:
        table = list(csv.reader(f))
    complete = all(len(r) == len(table[0]) for r in table)
    wall = table[0].index("wall_s")
    return [r[:wall] + r[wall + 1:] for r in table], complete


def same_files(a, b, pattern):
    fa = sorted(os.path.basename(p) for p in glob.glob(os.path.join(work, a, pattern)))
    fb = sorted(os.path.basename(p) for p in glob.glob(os.path.join(work, b, pattern)))
    if fa != fb or not fa:
        return False, f"{fa} != {fb}"
    for name in fa:
        if open(os.path.join(work, a, name), "rb").read() != open(os.path.join(work, b, name), "rb").read():
            return False, name + " differs"
    return True, ""


def last_checkpoint(out):
    files = sorted(glob.glob(os.path.join(work, out, "checkpoint.*.h5")))
    return files[-1] if files else None


def killed_at_checkpoint(scene, out, count, sig):
    """Runs with checkpoints every few steps and sends sig once `count` checkpoints have been written."""
    p = subprocess.Popen(command(scene, out, 1, ["-holdfast_checkpoint_interval", "1e-9"]),
                         stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True, errors="replace")
    written = set()
    while p.poll() is None and len(written) < count:
        written |= set(glob.glob(os.path.join(work, out, "checkpoint.*.h5")))
        time.sleep(0.02)
    if p.poll() is None:
        p.send_signal(sig)
    output = p.communicate(timeout=600)[0]
    return p.returncode, output


for scene in SCENES:
    rc, log = run(scene, f"{scene}-full")
    check(f"{scene}: uninterrupted run", rc == 0, log)
    # A checkpoint after every step; killed once the third is written, so the run has gone on a little.
    rc, log = killed_at_checkpoint(scene, f"{scene}-killed", 3, signal.SIGKILL)
    check(f"{scene}: SIGKILL ends the run", rc == -signal.SIGKILL, log)
    ckpt = last_checkpoint(f"{scene}-killed")
    check(f"{scene}: the last two checkpoints are kept",
          len(glob.glob(os.path.join(work, f"{scene}-killed", "checkpoint.*.h5"))) == 2)
    rc, log = run(scene, f"{scene}-killed", extra=["-holdfast_restart", ckpt])
    check(f"{scene}: restart from {os.path.basename(ckpt)}", rc == 0 and "continuing from" in log, log)
    ok, why = same_files(f"{scene}-full", f"{scene}-killed", "cells.*.csv")
    check(f"{scene}: snapshots bitwise equal to the uninterrupted run's", ok, why)
    full, _ = rows(f"{scene}-full")
    cont, complete = rows(f"{scene}-killed")
    check(f"{scene}: series.csv as uninterrupted, no duplicate or missing row", complete and full == cont,
          f"{len(full)} rows against {len(cont)}")
    ok, why = same_files(f"{scene}-full", f"{scene}-killed", "series.xmf")
    check(f"{scene}: XDMF series equal", ok, why)

# SIGTERM: a checkpoint, a message and a non-zero exit; the restart continues as above.
rc, log = killed_at_checkpoint("dam-break", "term", 2, signal.SIGTERM)
ckpt = last_checkpoint("term")
series, complete = rows("term")
check("SIGTERM: non-zero exit naming -holdfast_restart and a complete series.csv",
      rc != 0 and "-holdfast_restart" in log and ckpt is not None and complete, log)
rc, log = run("dam-break", "term", extra=["-holdfast_restart", ckpt])
ok, why = same_files("dam-break-full", "term", "cells.*.csv")
check("SIGTERM: the restart ends bitwise as the uninterrupted run", rc == 0 and ok, why or log)

# A restart in another directory, given the checkpoint and series.csv but not the snapshots written before it:
# it runs to the end, and series.xmf lists the snapshots that are there, with a warning naming a missing one.
moved = os.path.join(work, "term-moved")
os.makedirs(moved, exist_ok=True)
for f in (ckpt, os.path.join(work, "term", "series.csv")):
    shutil.copy(f, moved)
rc, log = run("dam-break", "term-moved", extra=["-holdfast_restart", os.path.join(moved, os.path.basename(ckpt))])
xmf = open(os.path.join(moved, "series.xmf")).read() if os.path.exists(os.path.join(moved, "series.xmf")) else ""
check("a restart in another directory: exit 0, its snapshots in series.xmf, a warning naming state.0000.h5",
      rc == 0 and "state.0000.h5 and" in log and "state.0000.h5" not in xmf and xmf.count('Name="step"') >= 1
      and log.count("holdfast: warning") == 1, log)


def max_relative_difference(a, b, name):
    def load(path):
        with open(path) as f:
            table = list(csv.reader(line for line in f if not line.startswith("#")))
        return table[0], sorted(tuple(float(v) for v in r) for r in table[1:])

    head, ra = load(os.path.join(work, a, name))
    _, rb = load(os.path.join(work, b, name))
    worst = 0.0
    for j in range(len(head)):
        scale = max(abs(r[j]) for r in ra) or 1.0
        worst = max(worst, max(abs(x[j] - y[j]) for x, y in zip(ra, rb)) / scale)
    return worst


# Another number of ranks: written on 2 and continued on 1, and the reverse. The runs differ from the
# 1-rank run by the linear solver's tolerance only (measured: 1e-9 of the velocity, 1e-10 of the
# pressure, the CSV's ten digits).
for write, read in ((2, 1), (1, 2)):
    out = f"ranks-{write}-{read}"
    rc, log = run("dam-break", out, write, ["-holdfast_checkpoint_interval", "0.03"])
    ckpt = sorted(glob.glob(os.path.join(work, out, "checkpoint.*.h5")))[0]
    rc2, log2 = run("dam-break", out, read, ["-holdfast_restart", ckpt])
    diff = max_relative_difference("dam-break-full", out, "cells.0002.csv") if rc == rc2 == 0 else 1.0
    check(f"written on {write} ranks, continued on {read}: equal to 1e-8 (measured {diff:.1e})", diff < 1e-8,
          log + log2)

# IDA keeps no history in a checkpoint: it starts again from the checkpoint's state as it starts a run,
# so the steps after it differ and the restarted run is as accurate as the uninterrupted one, not equal to
# it. Both are measured against a run at ten times the relative tolerance: at rtol = atol = 1e-4 the
# uninterrupted run is 2.3e-3 of the fields' largest values from it, the run restarted at its third step
# 4.1e-3 (and 5.7e-3 from the uninterrupted run).
SCENES["ida"] = SCENES["dam-break"] + " -holdfast_integrator ida -ida_atol 1e-4"
rc0, log0 = run("ida", "ida-reference", extra=["-ida_rtol", "1e-5"])
rc, log = run("ida", "ida-full", extra=["-ida_rtol", "1e-4"])
check("ida: uninterrupted and reference runs", rc == rc0 == 0, log + log0)
rc, log = killed_at_checkpoint("ida", "ida-killed", 3, signal.SIGKILL)
ckpt = last_checkpoint("ida-killed")
rc, log = run("ida", "ida-killed", extra=["-holdfast_restart", ckpt]) if ckpt else (1, "no checkpoint")
ok = rc == 0
full = max_relative_difference("ida-reference", "ida-full", "cells.0002.csv") if ok else 1.0
restarted = max_relative_difference("ida-reference", "ida-killed", "cells.0002.csv") if ok else 1.0
check(f"ida: killed and restarted, within twice the uninterrupted run's error ({restarted:.1e} against "
      f"{full:.1e})", ok and restarted < 2 * full, log)
cont, complete = rows("ida-killed")
steps = [int(r[0]) for r in cont[1:]]
times = [float(r[1]) for r in cont[1:]]
check("ida: series.csv complete, steps consecutive and times increasing",
      complete and steps == list(range(len(steps))) and all(b > a for a, b in zip(times, times[1:])))
rc, log = killed_at_checkpoint("ida", "ida-term", 2, signal.SIGTERM)
check("ida: SIGTERM writes a checkpoint and names -holdfast_restart",
      rc != 0 and "-holdfast_restart" in log and last_checkpoint("ida-term") is not None, log)

# A finished run extended to a later end: its last checkpoint keeps the step it planned, not the end's
# clipped remainder, and series.csv's dt_s is the step each row took. 25 steps of 1e-4 s end 4e-19 s short
# of 2.5e-3 s: the checkpoint used to keep that sliver as the next step, and the extension failed with it.
fixed = ["-holdfast_cfl_max", "0", "-holdfast_dt", "1e-4", "-holdfast_checkpoint_interval", "2.5e-3"]
rc, log = run("dam-break", "extend", extra=fixed + ["-holdfast_time_end", "2.5e-3"])
rc2, log2 = run("dam-break", "extend", extra=fixed + ["-holdfast_time_end", "2.7e-3", "-holdfast_restart",
                                                       last_checkpoint("extend") or "none"])
table, _ = rows("extend")
steps = [float(r[table[0].index("dt_s")]) for r in table[2:]]
check(f"extended run: 27 steps of 1e-4 s (dt_s {steps})",
      rc == rc2 == 0 and len(steps) == 27 and all(abs(d - 1e-4) < 1e-12 for d in steps), log + log2)

# Bad restarts: a clear message and a non-zero exit.
rc, log = run("dam-break", "bad", extra=["-holdfast_restart", "/nonexistent/checkpoint.h5"])
check("missing checkpoint", rc != 0 and "cannot read the checkpoint" in log, log)
rc, log = run("dam-break", "bad", extra=["-holdfast_restart", last_checkpoint("dam-break-killed"),
                                         "-dm_plex_box_faces", "20,12"])
check("checkpoint of another mesh", rc != 0 and "restart with the options of the run" in log, log)
run("dam-break", "short", extra=["-holdfast_steps_max", "1"])
rc, log = run("dam-break", "short", extra=["-holdfast_restart", last_checkpoint("dam-break-killed")])
check("checkpoint restarted into another run's directory", rc != 0 and "is not of the run" in log, log)

print(f"{passed} passed, {failed} failed")
sys.exit(1 if failed else 0)
