#!/usr/bin/env python3
"""alloc_sweep.py RAST_FAILALLOC RAST_DIFF_FAILALLOC SOURCE_DIR WORK_DIR

Fail every memory request of a few renders and comparisons, one at a time.

The two programs are `rast` and `rast-diff` linked with fail_alloc.c. For
each case below, a first run fails nothing and counts the K memory requests
it makes (malloc, calloc, realloc, aligned_alloc, strdup, mmap,
pthread_create, ...; K > 0 is asserted and printed) and keeps what it
wrote. Then the case runs K more times, with request 1, 2, ..., K failing in
turn, each in a fresh folder where the outputs already hold an earlier
picture. Each run must either

  - fail cleanly: the program's error exit (rast 1, rast-diff 2), an error
    on standard error (its first line says "error:"), the earlier pictures
    untouched and no other file left; or
  - go on: the first run's exit code, standard output and pictures (rast
    falls back, say, from huge pages to calloc, or the C library does
    without a stream buffer),

and never crash, abort, hang or (in the sanitizer build) report a leak or
any other error. The cases: the default scene on one worker thread, and on
two with --depth-out; an OBJ model; a lit OBJ model with normals and an MTL
material; a lit OBJ model in several materials, split into parts whose
normals are computed together; a scene of includes and groups; lines
and points; a mesh of 51 200 triangles, set up by parallel tasks;
rast-diff comparing two of those pictures, one read from standard input,
with --diff. Small images keep it quick; the runs go two
at a time.
"""
import collections
import concurrent.futures
import os
import re
import shutil
import subprocess
import sys

OLD = b"an earlier picture that a failed run must leave as it was\n"
SIZE = ["--size", "64x48"]
TIMEOUT = 60
JOBS = 2
SANITIZER = re.compile(rb"Sanitizer|runtime error:|Assertion .* failed")

# program: "rast" or "rast-diff"; args: {OUT} and {DEPTH} stand for the
# outputs in each run's folder; stdin: a file fed to standard input or None.
Case = collections.namedtuple("Case", "name program args stdin error_exit")


def cases(src, work):
    scenes = os.path.join(src, "scenes")
    one = ["-q", "--threads", "1"] + SIZE + ["-o", "{OUT}"]
    default = os.path.join(work, "default.png")
    obj = os.path.join(work, "obj.png")
    return [
        Case("default", "rast", ["render"] + one, None, 1),
        Case("default-2-threads-depth", "rast",
             ["render", "-q", "--threads", "2"] + SIZE + ["-o", "{OUT}", "--depth-out", "{DEPTH}"],
             None, 1),
        Case("obj", "rast", ["render", os.path.join(scenes, "obj-house.scene")] + one, None, 1),
        Case("lit-obj", "rast", ["render", os.path.join(scenes, "lit-mesh-vn.scene")] + one,
             None, 1),
        Case("lit-obj-parts", "rast",
             ["render", os.path.join(scenes, "lit-obj-materials.scene")] + one, None, 1),
        Case("includes", "rast", ["render", os.path.join(scenes, "include-demo.scene")] + one,
             None, 1),
        Case("lines-points", "rast", ["render", os.path.join(scenes, "lines-points.scene")] + one,
             None, 1),
        # 51 200 triangles: set up by parallel tasks, whose requests fail on
        # the worker threads too.
        Case("setup-tasks", "rast",
             ["render", os.path.join(scenes, "torus-knot.scene"), "-q", "--threads", "2"] + SIZE
             + ["-o", "{OUT}"], None, 1),
        # The pictures of the first two cases, kept by keep_picture.
        Case("diff", "rast-diff", ["-", obj, "--diff", "{OUT}"], default, 2),
    ]


Result = collections.namedtuple("Result", "code out err log files others")


def read_log(path):
    """The counts fail_alloc.c wrote at exit: {"calls": K, "malloc": ...,
    "failed": "N KIND CALLER"}; empty when the program did not get there."""
    log = {}
    try:
        with open(path) as f:
            for line in f:
                key, _, value = line.rstrip("\n").partition(" ")
                log[key] = value if key == "failed" else int(value)
    except OSError:
        pass
    return log


def run(program, case, folder, fail_at):
    """Run once in a fresh folder whose outputs hold OLD, then remove it."""
    shutil.rmtree(folder, ignore_errors=True)
    os.makedirs(folder)
    paths = {"{OUT}": os.path.join(folder, "out.png"), "{DEPTH}": os.path.join(folder, "depth.png")}
    argv = [program] + [paths.get(a, a) for a in case.args]
    outputs = [os.path.basename(paths[a]) for a in case.args if a in paths]
    for name in outputs:
        with open(os.path.join(folder, name), "wb") as f:
            f.write(OLD)
    log_path = folder + ".log"
    env = dict(os.environ, RAST_FAIL_ALLOC=str(fail_at), RAST_ALLOC_LOG=log_path)
    env.pop("RAST_THREADS", None)
    stdin = open(case.stdin, "rb") if case.stdin else subprocess.DEVNULL
    try:
        proc = subprocess.run(argv, env=env, stdin=stdin, capture_output=True, timeout=TIMEOUT)
        code, out, err = proc.returncode, proc.stdout, proc.stderr
    except subprocess.TimeoutExpired as e:
        code, out, err = "timeout", b"", (e.stderr or b"")
    finally:
        if case.stdin:
            stdin.close()
    files = {}
    for name in outputs:
        with open(os.path.join(folder, name), "rb") as f:
            files[name] = f.read()
    others = sorted(set(os.listdir(folder)) - set(outputs))
    shutil.rmtree(folder)
    log = read_log(log_path)
    if os.path.exists(log_path):
        os.remove(log_path)
    return Result(code, out, err, log, files, others)


def judge(case, r, reference):
    """None when the run is one of the two allowed outcomes, else why not."""
    if r.code not in (reference.code, case.error_exit) or SANITIZER.search(r.err):
        return f"exit {r.code}"
    if r.others:
        return f"left {r.others} behind"
    if r.code == case.error_exit:
        first = r.err.decode(errors="replace").split("\n", 1)[0]
        if "error:" not in first:
            return f"exit {r.code} without an error message"
        if any(data != OLD for data in r.files.values()):
            return "a failed run changed an output"
        return None
    if r.files != reference.files or r.out != reference.out:
        return f"exit {r.code} but not what the run that failed nothing wrote"
    return None


def keep_picture(work, case, reference):
    """The first two cases' pictures are the rast-diff case's inputs."""
    names = {"default": "default.png", "obj": "obj.png"}
    if case.name in names:
        with open(os.path.join(work, names[case.name]), "wb") as f:
            f.write(reference.files["out.png"])


def sweep(programs, work, case):
    """Count, then fail each request in turn; return the number of bad runs."""
    program = programs[case.program]
    base = os.path.join(work, case.name)
    reference = run(program, case, base + "-count", 0)
    k = reference.log.get("calls", 0)
    if (reference.code == case.error_exit or not isinstance(reference.code, int)
            or reference.code < 0 or reference.others or k <= 0):
        print(f"FAIL {case.name}: the run that fails nothing: exit {reference.code}, {k} "
              f"requests, left {reference.others}\n{reference.err.decode(errors='replace')}")
        return 1
    keep_picture(work, case, reference)
    kinds = ", ".join(f"{key} {v}" for key, v in reference.log.items()
                      if key not in ("calls", "failed") and v)
    print(f"{case.name}: K = {k} requests ({kinds})", flush=True)

    def one(n):
        return n, run(program, case, f"{base}-{n}", n)

    bad = went_on = clean = 0
    with concurrent.futures.ThreadPoolExecutor(max_workers=JOBS) as pool:
        for n, r in pool.map(one, range(1, k + 1)):
            why = judge(case, r, reference)
            failed = r.log.get("failed", "(none: this run made fewer requests)")
            if why is not None:
                bad += 1
                print(f"FAIL {case.name}: request {n} failing ({failed}): {why}\n"
                      f"  RAST_FAIL_ALLOC={n} {case.program} {' '.join(case.args)}"
                      + (f" <{case.stdin}" if case.stdin else "") + "\n"
                      + r.err.decode(errors="replace")[:4000])
            elif r.code == case.error_exit:
                clean += 1
            else:
                went_on += 1
                print(f"  {case.name}: request {n} failed and the run went on: {failed}")
    print(f"{case.name}: {clean} clean errors, {went_on} runs that went on to the same "
          f"result, {bad} bad", flush=True)
    return bad


def main():
    if len(sys.argv) != 5:
        print(__doc__, file=sys.stderr)
        return 2
    rast, diff, src, work = sys.argv[1:]
    shutil.rmtree(work, ignore_errors=True)
    os.makedirs(work)
    programs = {"rast": rast, "rast-diff": diff}
    bad = sum(sweep(programs, work, case) for case in cases(src, work))
    if bad:
        print(f"FAIL: {bad} runs did not end cleanly")
        return 1
    print("every request failed once, and every run ended cleanly")
    return 0


if __name__ == "__main__":
    sys.exit(main())
