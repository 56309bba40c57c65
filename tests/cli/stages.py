#!/usr/bin/env python3
"""rast render --stages DIR: the stage scenes and pictures.

usage: stages.py RAST SCENES WORK

It checks that the six files are written; that world.png and cube.png are
what rast renders from world.scene and cube.scene; that every vertex of a
cube scene lies in the notes' cube, also for a scene with triangles
crossing the eye's plane (scenes/behind-eye.scene); that window.png
outlines the viewport; that depth.png gives a quad's distance from the eye
between the near and far planes; and that a --stages that names a file is
refused before anything is written.
"""
import os
import re
import subprocess
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from pixel_history import read_png  # noqa: E402

RAST, SCENES, WORK = sys.argv[1], sys.argv[2], sys.argv[3]
os.makedirs(WORK, exist_ok=True)
failures = []
FILES = ["world.scene", "world.png", "cube.scene", "cube.png", "window.png", "depth.png"]


def check(ok, what):
    if not ok:
        failures.append(what)


def rast(*args):
    return subprocess.run([RAST, *args], capture_output=True, text=True)


def stages(scene, name):
    out = os.path.join(WORK, name)
    r = rast("render", scene, "-o", out + ".png", "--stages", out, "-q")
    check(r.returncode == 0, "%s: --stages renders (%s)" % (name, r.stderr.strip()))
    for f in FILES:
        check(os.path.isfile(os.path.join(out, f)), "%s: %s written" % (name, f))
    return out


def pixel(rows, w, h, x, y):
    """(r, g, b, a) at window pixel (x, y), y up."""
    row = rows[h - 1 - y]
    return tuple(row[4 * x:4 * x + 4])


# 1. The derived scenes are scenes, and their pictures are rast's of them.
for name in ("clip-all-six", "behind-eye"):
    out = stages(os.path.join(SCENES, name + ".scene"), name)
    for kind in ("world", "cube"):
        again = os.path.join(WORK, "%s-%s-again.png" % (name, kind))
        r = rast("render", os.path.join(out, kind + ".scene"), "-o", again, "-q")
        check(r.returncode == 0, "%s: %s.scene renders" % (name, kind))
        if r.returncode == 0:
            check(open(again, "rb").read() == open(os.path.join(out, kind + ".png"), "rb").read(),
                  "%s: %s.png is rast's picture of %s.scene" % (name, kind, kind))
    # 2. After clipping, every vertex is inside the cube |x|, |y|, |z| <= 1.
    if not os.path.isfile(os.path.join(out, "cube.scene")):
        continue  # already a failure above
    coords = [float(v) for line in open(os.path.join(out, "cube.scene"))
              if line.strip().startswith("vertex") for v in line.split()[1:4]]
    check(len(coords) > 24 * 3, "%s: the cube scene holds the clipped geometry" % name)
    check(all(abs(c) <= 1.0 + 1e-9 for c in coords),
          "%s: every vertex of cube.scene is in the cube" % name)

# 3. The viewport's outline and the depth as distance.
quad = os.path.join(WORK, "quad.scene")
with open(quad, "w") as f:
    f.write("""size 64 48
background 0 0 0
viewport 32 24 40 30
camera {
    near 1
    far 11
}
object quad {
    color 1 1 1
    scale 40 40 1
    translate -20 -20 -6
}
""")
out = stages(quad, "quad")
w, h, rows = read_png(os.path.join(out, "window.png"))
yellow = (255, 220, 50, 255)
# The viewport spans x 12..51, y 9..38 (centre 32, 24; 40 by 30 pixels).
for x, y in ((12, 9), (51, 9), (12, 38), (51, 38), (30, 9), (12, 20)):
    check(pixel(rows, w, h, x, y) == yellow, "window.png outlines the viewport at (%d, %d)" % (x, y))
check(pixel(rows, w, h, 30, 20) != yellow, "window.png keeps the picture inside the outline")
w, h, rows = read_png(os.path.join(out, "depth.png"))
# At distance 6 between near 1 and far 11: half way, grey 128 (0.5 * 255 rounded).
g = pixel(rows, w, h, 32, 24)
check(abs(g[0] - 128) <= 1 and g[0] == g[1] == g[2], "depth.png: distance 6 is grey 128, got %s" % (g,))
check(pixel(rows, w, h, 2, 2)[:3] == (0, 0, 0), "depth.png: nothing drawn is black")

# 4. A --stages that is a file: refused, nothing written.
blocker = os.path.join(WORK, "a-file")
open(blocker, "w").write("x")
target = os.path.join(WORK, "refused.png")
r = rast("render", quad, "-o", target, "--stages", blocker)
check(r.returncode != 0 and "is not a folder" in r.stderr, "--stages on a file is refused: %r"
      % r.stderr)
check(not os.path.exists(target), "nothing is written when --stages is refused")

for f in failures:
    print("FAIL:", f)
sys.exit(1 if failures else 0)
