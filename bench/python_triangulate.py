#!/usr/bin/python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""hodt.triangulate against `hodt triangulate` on the same uniform points: time (file reading
excluded on both sides) and peak memory. Each side runs in its own process.

    PYTHONPATH=BUILD/python /usr/bin/python3 bench/python_triangulate.py BUILD/hodt [N] [K]

The module's process makes the same points with the same generator (the file holds them
exactly) rather than reading the file. Times are CPU seconds (the machine is shared). The CLI's stage times come from its progress lines (shown on a terminal only: it runs under
`script`); its solve time is the sum of its stages but "read" and "write". Peak memory: the
maximum resident set (getrusage of the child) of each process; the Python one includes the
interpreter, numpy and the (n, 2) input array.
"""
import os
import re
import subprocess
import sys
import tempfile
import time

import numpy as np

cli = sys.argv[1]
n = int(sys.argv[2]) if len(sys.argv) > 2 else 1_000_000
k = int(sys.argv[3]) if len(sys.argv) > 3 else 3
measure = "min-weight"

CHILD = r"""
import sys, time
import numpy as np
import hodt
# The points of the file, made again (the file holds them exactly: %.17g).
pts = np.random.default_rng(20261221).random((int(sys.argv[1]), 2))
t0 = time.process_time()  # CPU seconds of the process, every thread
d = hodt.Domain(pts)
t1 = time.process_time()
tin = hodt.triangulate(d, k=int(sys.argv[2]), measure=sys.argv[3])
t2 = time.process_time()
print(f"{t1 - t0:.3f} {t2 - t1:.3f} {len(tin.triangles)} {tin.value!r}")
"""

def peak(args, **kw):
    # wait4 on the child: its rusage, descendants it waited for included.
    t0 = time.perf_counter()
    proc = subprocess.Popen(args, stdout=subprocess.PIPE, stderr=subprocess.PIPE, **kw)
    out = proc.stdout.read().decode()
    err = proc.stderr.read().decode()
    _, status, usage = os.wait4(proc.pid, 0)
    proc.returncode = os.waitstatus_to_exitcode(status)
    return (proc.returncode, out, err, usage.ru_maxrss, time.perf_counter() - t0,
            usage.ru_utime + usage.ru_stime)


with tempfile.TemporaryDirectory() as tmp:
    path = os.path.join(tmp, f"uniform-{n}.xyz")
    pts = np.random.default_rng(20261221).random((n, 2))
    np.savetxt(path, pts, fmt="%.17g")
    del pts

    # The CLI under `script` (a terminal: stage lines with their times).
    out_json = os.path.join(tmp, "out.json")
    cmd = f"{cli} triangulate {path} --k {k} --measure {measure} -o {out_json}"
    code, out, err, cli_rss, cli_wall, cli_cpu = peak(["script", "-qec", cmd, "/dev/null"])
    if code != 0:
        sys.exit(f"hodt failed: {out}{err}")
    text = out.replace("\r", "\n").replace("\033[K", "")
    # "hodt: read N vertices (X s)", then "hodt: STAGE ... X s" or "hodt: STAGE done X s"
    stages = {}
    for m in re.finditer(r"hodt: (read [0-9]+ vertices) \(([0-9.]+) s\)", text):
        stages["read"] = float(m.group(2))
    for m in re.finditer(r"hodt: (.+?)(?: \.\.\.| done) ([0-9.]+) s", text):
        stages[m.group(1).strip()] = float(m.group(2))
    read = stages.get("read", 0.0)
    write = stages.get("write", 0.0)
    cli_solve = sum(stages.values()) - read - write
    import json
    with open(out_json) as f:
        cli_out = json.load(f)

    # The module in a fresh process (its own peak memory).
    code, out, err, py_rss, py_wall, py_cpu = peak([sys.executable, "-c", CHILD, str(n), str(k), measure])
    if code != 0:
        sys.exit(f"python failed: {err}")
    validate, py_solve, tris, value = out.split()
    same = int(tris) == len(cli_out["triangles"]) and float(value) == cli_out["value"]

print(f"n = {n}, k = {k}, {measure}; CLI stages: {stages}")
# On a loaded machine wall times measure the load: compare CPU seconds. The CLI's reading and
# writing are single-threaded, so their CPU is at most their wall time: the CLI's solve CPU is
# at least its total CPU minus the read and write wall times.
cli_solve_cpu = cli_cpu - read - write
print(f"CLI: CPU {cli_cpu:.2f} s in all, read {read:.2f} s and write {write:.2f} s wall, "
      f"stages (wall) but read/write {cli_solve:.2f} s")
print(f"module: triangulate(Domain) CPU {float(py_solve):.2f} s (+ Domain validation "
      f"{float(validate):.2f} s)")
print(f"CPU ratio module / CLI solve: at most {float(py_solve) / cli_solve_cpu:.3f}, at least "
      f"{float(py_solve) / cli_cpu:.3f}; with the validation at most "
      f"{(float(py_solve) + float(validate)) / cli_solve_cpu:.3f}")
print(f"peak RSS: CLI {cli_rss / 1024:.0f} MiB, module process {py_rss / 1024:.0f} MiB, "
      f"ratio {py_rss / cli_rss:.3f}; wall: CLI {cli_wall:.1f} s, module process {py_wall:.1f} s")
print(f"same triangle count and value: {same}")
