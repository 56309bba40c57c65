#!/usr/bin/env python3
"""alloc_sweep.py RAST_FAILALLOC SOURCE_DIR WORK_DIR - fail every allocation.

RAST_FAILALLOC is `rast` linked with fail_alloc.c. For each render below, a
first run fails nothing and counts the K memory requests it makes (malloc,
calloc, realloc, aligned_alloc, strdup, mmap, pthread_create, ...; K > 0 is
asserted and printed) and keeps its pictures. Then the render runs K more
times, with request 1, 2, ..., K failing in turn, each in a fresh folder
where the outputs already hold an earlier picture. Each run must either

  - fail cleanly: exit 1, an error on standard error (its first line says
    "error:"), the earlier pictures untouched and no other file left; or
  - recover: exit 0 with the same pictures as the first run (rast falls
    back, say, from huge pages to calloc, or the C library does without a
    buffer),

and never crash, abort, hang or (in the sanitizer build) report a leak or
any other error. The renders: the default scene on one worker thread, and
on two with --depth-out; an OBJ model; a scene of includes and groups; lines
and points. Small images keep it quick; the runs go two at a time.
"""
import concurrent.futures
import os
import re
import shutil
import subprocess
import sys

OLD = b"an earlier picture that a failed render must leave as it was\n"
SIZE = ["--size", "64x48"]
TIMEOUT = 60
SANITIZER = re.compile(rb"Sanitizer|runtime error:|Assertion .* failed")


def cases(src):
    """(name, arguments after the program): {OUT} and {DEPTH} stand for
    the files in each run's folder."""
    scenes = os.path.join(src, "scenes")
    one = ["-q", "--threads", "1"] + SIZE + ["-o", "{OUT}"]
    return [
        ("default", ["render"] + one),
        ("default-2-threads-depth",
         ["render", "-q", "--threads", "2"] + SIZE + ["-o", "{OUT}", "--depth-out", "{DEPTH}"]),
        ("obj", ["render", os.path.join(scenes, "obj-house.scene")] + one),
        ("includes", ["render", os.path.join(scenes, "include-demo.scene")] + one),
        ("lines-points", ["render", os.path.join(scenes, "lines-points.scene")] + one),
    ]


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


def run(program, args, folder, fail_at):
    """Run once in a fresh folder whose outputs hold OLD, then remove it;
    return (exit code, standard output and error, the log, {output: its
    bytes}, the other files the folder held)."""
    shutil.rmtree(folder, ignore_errors=True)
    os.makedirs(folder)
    paths = {"{OUT}": os.path.join(folder, "out.png"), "{DEPTH}": os.path.join(folder, "depth.png")}
    argv = [program] + [paths.get(a, a) for a in args]
    env = dict(os.environ, RAST_FAIL_ALLOC=str(fail_at), RAST_ALLOC_LOG=folder + ".log")
    env.pop("RAST_THREADS", None)
    outputs = [os.path.basename(p) for p in paths.values() if p in argv]
    for name in outputs:
        with open(os.path.join(folder, name), "wb") as f:
            f.write(OLD)
    try:
        proc = subprocess.run(argv, env=env, stdin=subprocess.DEVNULL, stdout=subprocess.PIPE,
                              stderr=subprocess.PIPE, timeout=TIMEOUT)
        code, err = proc.returncode, proc.stdout + proc.stderr
    except subprocess.TimeoutExpired as e:
        code, err = "timeout", (e.stderr or b"")
    log = read_log(env["RAST_ALLOC_LOG"])
    files = {}
    for name in outputs:
        with open(os.path.join(folder, name), "rb") as f:
            files[name] = f.read()
    others = sorted(set(os.listdir(folder)) - set(outputs))
    shutil.rmtree(folder)
    if os.path.exists(env["RAST_ALLOC_LOG"]):
        os.remove(env["RAST_ALLOC_LOG"])
    return code, err, log, files, others


def judge(result, reference):
    """None when the run is one of the two allowed outcomes, else why not."""
    code, err, log, files, others = result
    if code not in (0, 1) or SANITIZER.search(err):
        return f"exit {code}"
    if others:
        return f"left {others} behind"
    if code == 1:
        first = err.decode(errors="replace").split("\n", 1)[0]
        if "error:" not in first:
            return "exit 1 without an error message"
        if any(data != OLD for data in files.values()):
            return "a failed render changed an output"
        return None
    if files != reference:
        return "exit 0 but the pictures differ from the run that failed nothing"
    return None


def sweep(program, work, name, args, jobs):
    """Count, then fail each request in turn; return the number of bad runs."""
    base = os.path.join(work, name)
    code, err, log, reference, others = run(program, args, base + "-count", 0)
    k = log.get("calls", 0)
    if code != 0 or others or k <= 0:
        print(f"FAIL {name}: the run that fails nothing: exit {code}, {k} requests, "
              f"left {others}\n{err.decode(errors='replace')}")
        return 1
    kinds = ", ".join(f"{key} {v}" for key, v in log.items()
                      if key not in ("calls", "failed") and v)
    print(f"{name}: K = {k} requests ({kinds})", flush=True)

    def one(n):
        return n, run(program, args, f"{base}-{n}", n)

    bad = recovered = clean = 0
    with concurrent.futures.ThreadPoolExecutor(max_workers=jobs) as pool:
        for n, result in pool.map(one, range(1, k + 1)):
            why = judge(result, reference)
            failed = result[2].get("failed", "(none: the run made fewer requests)")
            if why is not None:
                bad += 1
                print(f"FAIL {name}: request {n} failing ({failed}): {why}\n"
                      f"  {' '.join(args)}\n  RAST_FAIL_ALLOC={n}\n"
                      + result[1].decode(errors="replace")[:4000])
            elif result[0] == 1:
                clean += 1
            else:
                recovered += 1
                print(f"  {name}: request {n} failed and rast went on: {failed}")
    print(f"{name}: {clean} clean errors, {recovered} runs that went on with the same "
          f"pictures, {bad} bad", flush=True)
    return bad


def main():
    if len(sys.argv) != 4:
        print(__doc__, file=sys.stderr)
        return 2
    program, src, work = sys.argv[1:]
    os.makedirs(work, exist_ok=True)
    jobs = 2
    bad = sum(sweep(program, work, name, args, jobs) for name, args in cases(src))
    if bad:
        print(f"FAIL: {bad} runs did not end cleanly")
        return 1
    print("every request failed once, and every run ended cleanly")
    return 0


if __name__ == "__main__":
    sys.exit(main())
