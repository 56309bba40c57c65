#!/usr/bin/env python3
"""killed_write.py RAST WORKDIR - a render killed while it writes leaves no file.

`rast render --size 4096x4096 -o OUT --depth-out DEPTH`, with OUT an existing
file, is killed while it writes OUT's PNG: the test watches /proc/PID/fd until
the process holds its temporary file open in WORKDIR (so the kill lands in
the writing phase, not in the rendering before it), then sends the signal.
Afterwards the process must have died of that signal, OUT must hold its old
bytes, and WORKDIR must hold nothing else: no hidden `.OUT.XXXXXX`, no DEPTH.

Both ways of staging are tried: the unnamed temporary file (O_TMPFILE, when
WORKDIR's filesystem has it) with SIGINT, SIGTERM, SIGHUP and SIGKILL, and the
named one (RAST_TEST_NAMED_TEMP=1, as on a filesystem without O_TMPFILE) with
SIGINT, SIGTERM and SIGHUP, whose handler removes the name.
"""
import os
import shutil
import signal
import subprocess
import sys
import time

OLD = b"an earlier picture that a killed render must not touch\n"


def has_o_tmpfile(folder):
    flag = getattr(os, "O_TMPFILE", None)
    if flag is None:
        return False
    try:
        os.close(os.open(folder, flag | os.O_WRONLY, 0o600))
        return True
    except OSError:
        return False


def temp_in(pid, folder):
    """The path of a temporary file in folder that pid has open, or None."""
    try:
        fds = os.listdir(f"/proc/{pid}/fd")
    except OSError:
        return None
    for fd in fds:
        try:
            target = os.readlink(f"/proc/{pid}/fd/{fd}")
        except OSError:
            continue
        if target.startswith(folder + "/.out.png.") or target.startswith(folder + "/#"):
            return target
    return None


def default_signals():
    """Run in the child: the signals under test take their default action,
    whatever the test runner ignores."""
    for sig in (signal.SIGINT, signal.SIGTERM, signal.SIGHUP, signal.SIGPIPE):
        signal.signal(sig, signal.SIG_DFL)


def kill_while_writing(rast, work, sig, named):
    shutil.rmtree(work, ignore_errors=True)
    os.makedirs(work)
    out, depth = os.path.join(work, "out.png"), os.path.join(work, "depth.png")
    with open(out, "wb") as f:
        f.write(OLD)
    env = dict(os.environ)
    env.pop("RAST_TEST_NAMED_TEMP", None)
    if named:
        env["RAST_TEST_NAMED_TEMP"] = "1"
    cmd = [rast, "render", "-q", "--size", "4096x4096", "-o", out, "--depth-out", depth]
    proc = subprocess.Popen(cmd, env=env, preexec_fn=default_signals, stderr=subprocess.PIPE)
    what = f"{sig.name} ({'named' if named else 'unnamed'} temporary file)"
    seen, deadline = None, time.monotonic() + 300
    while seen is None and proc.poll() is None and time.monotonic() < deadline:
        seen = temp_in(proc.pid, work)
        time.sleep(0.002)
    if seen is None:
        proc.kill()
        proc.communicate()
        return [f"{what}: the temporary file never showed (exit {proc.returncode})"]
    proc.send_signal(sig)
    _, err = proc.communicate()
    problems = []
    if proc.returncode != -sig:
        problems.append(f"{what}: exit {proc.returncode}, expected death by the signal "
                        f"(the write ended before the kill? stderr: {err.decode()!r})")
    if named != ("/.out.png." in seen):
        problems.append(f"{what}: staged as {seen}")
    with open(out, "rb") as f:
        if f.read() != OLD:
            problems.append(f"{what}: {out} changed")
    left = sorted(set(os.listdir(work)) - {"out.png"})
    if left:
        problems.append(f"{what}: left behind in {work}: {left}")
    return problems


def main():
    rast, work = sys.argv[1], os.path.join(sys.argv[2], "killed-write")
    os.makedirs(work, exist_ok=True)
    runs = [(signal.SIGINT, True), (signal.SIGTERM, True), (signal.SIGHUP, True)]
    if has_o_tmpfile(work):
        runs += [(s, False) for s in (signal.SIGINT, signal.SIGTERM, signal.SIGHUP,
                                      signal.SIGKILL)]
    else:
        print(f"note: {work} has no O_TMPFILE; only named temporary files are tried")
    problems = []
    for sig, named in runs:
        problems += kill_while_writing(rast, work, sig, named)
    for p in problems:
        print("FAIL:", p)
    if not problems:
        shutil.rmtree(work, ignore_errors=True)
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
