#!/usr/bin/env python3
"""rast render --pixel X,Y: the pixel history tells what the PNG holds.

usage: pixel_history.py RAST SCENE WORK

For tests/cli/pixel-history.scene it checks the history of three pixels
(three primitives with a failed and an untested depth test, two, none),
that each pixel's final colour is the PNG's pixel and the colour of the
last primitive that passed, that asking for a history changes no byte of
the PNG (whatever the kernel and the threads), that the history goes to
standard error when the PNG goes to standard output, and the errors for
a pixel outside the image or a malformed X,Y.
"""
import os
import re
import struct
import subprocess
import sys
import zlib


def read_png(path):
    """(width, height, rows top-down of RGBA bytes) of an 8-bit RGBA PNG."""
    data = open(path, "rb").read()
    i, idat = 8, b""
    while i < len(data):
        n = struct.unpack(">I", data[i:i + 4])[0]
        kind, body = data[i + 4:i + 8], data[i + 8:i + 8 + n]
        if kind == b"IHDR":
            w, h, depth, colour = struct.unpack(">IIBB", body[:10])
            assert depth == 8 and colour == 6, "an 8-bit RGBA PNG"
        elif kind == b"IDAT":
            idat += body
        i += 12 + n
    raw, stride, rows, prev, k = zlib.decompress(idat), 4 * w, [], bytearray(4 * w), 0
    for _ in range(h):
        f, line = raw[k], bytearray(raw[k + 1:k + 1 + stride])
        k += 1 + stride
        for x in range(stride):
            a = line[x - 4] if x >= 4 else 0
            b = prev[x]
            c = prev[x - 4] if x >= 4 else 0
            if f == 1:
                line[x] = (line[x] + a) & 255
            elif f == 2:
                line[x] = (line[x] + b) & 255
            elif f == 3:
                line[x] = (line[x] + (a + b) // 2) & 255
            elif f == 4:
                p = a + b - c
                pa, pb, pc = abs(p - a), abs(p - b), abs(p - c)
                line[x] = (line[x] + (a if pa <= pb and pa <= pc else b if pb <= pc else c)) & 255
        rows.append(bytes(line))
        prev = line
    return w, h, rows


def parse(text):
    """{(x, y): {"events": [...], "final": (r, g, b, a)}} from the history."""
    out, cur = {}, None
    for line in text.splitlines():
        m = re.match(r"pixel \((\d+), (\d+)\): (\d+) primitives? covered it", line)
        if m:
            cur = {"count": int(m.group(3)), "events": [], "final": None}
            out[(int(m.group(1)), int(m.group(2)))] = cur
            continue
        m = re.match(r"\s+\d+\. object (\d+) .*, triangle (\d+)$", line)
        if m:
            cur["events"].append({"object": int(m.group(1)), "depth": None, "rgba": None})
            continue
        m = re.match(r"\s+depth .* rounded to (\d+); (.*)$", line)
        if m:
            cur["events"][-1]["depth"] = int(m.group(1))
            cur["events"][-1]["test"] = m.group(2)
            continue
        m = re.match(r"\s+colour .* -> \((\d+), (\d+), (\d+), (\d+)\): written$", line)
        if m:
            cur["events"][-1]["rgba"] = tuple(int(v) for v in m.groups())
            continue
        m = re.match(r"\s+final\s+colour \((\d+), (\d+), (\d+), (\d+)\), depth (\d+)", line)
        if m:
            cur["final"] = tuple(int(v) for v in m.groups()[:4])
    return out


def run(cmd, env=None, code=0):
    r = subprocess.run(cmd, capture_output=True, env=env)
    if r.returncode != code:
        sys.exit(f"{cmd}: exit {r.returncode}, not {code}\n{r.stderr.decode()}")
    return r


def main():
    rast, scene, work = sys.argv[1:4]
    os.makedirs(work, exist_ok=True)
    plain, probed = os.path.join(work, "plain.png"), os.path.join(work, "probed.png")
    run([rast, "render", scene, "-o", plain, "-q"])
    pixels = [(6, 6), (8, 8), (0, 15)]
    args = [a for p in pixels for a in ("--pixel", f"{p[0]},{p[1]}")]
    r = run([rast, "render", scene, "-o", probed, "-q"] + args)
    hist = parse(r.stdout.decode())
    assert open(plain, "rb").read() == open(probed, "rb").read(), "--pixel changed the PNG"
    w, h, rows = read_png(probed)
    for (x, y) in pixels:
        p = hist[(x, y)]
        assert p["count"] == len(p["events"]), (x, y, p)
        at = 4 * x
        png = tuple(rows[h - 1 - y][at:at + 4])  # window y is up; PNG rows go down
        assert p["final"] == png, f"pixel ({x}, {y}): history says {p['final']}, PNG has {png}"
        written = [e["rgba"] for e in p["events"] if e["rgba"] is not None]
        if written:
            assert written[-1] == png, f"pixel ({x}, {y}): the last colour written is not the PNG's"
    six = hist[(6, 6)]["events"]
    assert len(six) == 3, six
    assert six[0]["test"].startswith("the buffer held 0: passes"), six[0]
    assert "fails: nothing written" in six[1]["test"] and six[1]["rgba"] is None, six[1]
    assert six[2]["test"].startswith("no depth test: passes"), six[2]
    assert hist[(6, 6)]["final"] == (255, 255, 0, 255)
    assert len(hist[(8, 8)]["events"]) == 2 and hist[(0, 15)]["events"] == []

    # The same history and bytes whatever draws them.
    for extra in ({"RAST_SIMD": "c", "RAST_THREADS": "1"}, {"RAST_THREADS": "3"}):
        env = dict(os.environ, **extra)
        again = run([rast, "render", scene, "-o", probed, "-q"] + args, env=env)
        assert again.stdout == r.stdout, f"{extra}: another history"
        assert open(plain, "rb").read() == open(probed, "rb").read(), f"{extra}: another PNG"

    # With the PNG on standard output the history moves to standard error.
    piped = run([rast, "render", scene, "-o", "-", "-q", "--pixel", "6,6"])
    assert piped.stdout[:8] == b"\x89PNG\r\n\x1a\n" and b"pixel (6, 6)" not in piped.stdout
    assert b"pixel (6, 6): 3 primitives" in piped.stderr

    bad = run([rast, "render", scene, "-o", probed, "--pixel", "16,0"], code=1)
    assert b"pixel (16, 0) is outside the 16x16 image" in bad.stderr, bad.stderr
    bad = run([rast, "render", scene, "-o", probed, "--pixel", "3"], code=2)
    assert b"--pixel wants X,Y" in bad.stderr, bad.stderr
    print("pixel history: 3 pixels, same bytes with C, 1 and 3 threads, errors located")


if __name__ == "__main__":
    main()
