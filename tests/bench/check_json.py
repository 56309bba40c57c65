#!/usr/bin/env python3
"""check_json.py - check rast-bench --json output against its schema.

    check_json.py OUT.json [--renderers rast,llvmpipe,...] [--threads N] [--scenes N]

The output must be one JSON object with every documented key (see
docs/performance.md): the run's settings, the machine, each renderer's
threads, and per scene the sizes, each renderer's times (median within
min..max), rates and, for a GL driver, the ratio to rast and the picture
check. Only the listed renderers may appear in a scene. Exit 0 when all
holds; otherwise print what does not and exit 1.
"""
import json
import sys

problems = []


def need(cond, what):
    if not cond:
        problems.append(what)
    return cond


def number(obj, key, where):
    v = obj.get(key)
    need(isinstance(v, (int, float)) and not isinstance(v, bool),
         f"{where}.{key} is not a number: {v!r}")
    return v if isinstance(v, (int, float)) else 0


def check_run(run, name, where):
    where = f"{where}.{name}"
    if not need(run.get("ok") is True, f"{where}.ok is not true ({run.get('error')})"):
        return
    frames = number(run, "frames", where)
    lo, med, hi = (number(run, k, where) for k in ("min_ms", "median_ms", "max_ms"))
    need(frames >= 1, f"{where}.frames < 1")
    need(0 <= lo <= med <= hi, f"{where}: not min <= median <= max ({lo}, {med}, {hi})")
    for k in ("cpu_median_ms", "triangles_per_s", "pixels_per_s"):
        need(number(run, k, where) >= 0, f"{where}.{k} < 0")
    if name == "rast":
        need("ratio" not in run, f"{where} has a ratio")
        return
    need(number(run, "ratio", where) > 0, f"{where}.ratio <= 0")
    pic = run.get("picture")
    if need(isinstance(pic, dict), f"{where}.picture missing"):
        for k in ("identical", "within_tolerance", "shift_accepted", "failing", "max_delta"):
            number(pic, k, f"{where}.picture")
        if name == "llvmpipe":
            need(pic.get("same") is True, f"{where}.picture.same is not true")


def main():
    args = sys.argv[1:]
    path = args.pop(0)
    renderers, threads, scenes = ["rast", "llvmpipe"], None, None
    while args:
        opt, val = args.pop(0), args.pop(0)
        if opt == "--renderers":
            renderers = val.split(",")
        elif opt == "--threads":
            threads = int(val)
        elif opt == "--scenes":
            scenes = int(val)
    with open(path) as f:
        text = f.read()
    try:
        doc = json.loads(text)
    except ValueError as e:
        print(f"not JSON: {e}")
        return 1
    need(doc.get("tool") == "rast-bench", "tool is not rast-bench")
    for k in ("version", "timed", "triangles_per_s", "pixels_per_s"):
        need(isinstance(doc.get(k), str), f"{k} is not a string")
    for k in ("frames", "warmup", "threads"):
        number(doc, k, "")
    if threads is not None:
        need(doc.get("threads") == threads, f"threads is {doc.get('threads')}, not {threads}")
    need(doc.get("ok") is True, "ok is not true")
    m = doc.get("machine", {})
    number(m, "cpus", "machine")
    number(m, "memory_mib", "machine")
    need(isinstance(m.get("cpu_model"), str), "machine.cpu_model is not a string")
    rs = doc.get("renderers", {})
    need(sorted(rs) == sorted(renderers), f"renderers are {sorted(rs)}, not {sorted(renderers)}")
    want_rast = max(threads, 1) if threads is not None else 1
    need(rs.get("rast", {}).get("threads") == want_rast,
         f"renderers.rast.threads is not {want_rast}")
    need(rs.get("rast", {}).get("simd") in ("c", "sse2", "avx2"), "renderers.rast.simd")
    if "llvmpipe" in renderers:
        lp = rs.get("llvmpipe", {})
        need(str(lp.get("gl_renderer", "")).startswith("llvmpipe"), "llvmpipe's GL_RENDERER")
        need("Mesa" in str(lp.get("gl_version", "")), "llvmpipe's GL_VERSION names no Mesa")
        if threads is not None:
            need(lp.get("lp_num_threads") == threads, "renderers.llvmpipe.lp_num_threads")
    if "softpipe" in renderers:
        need(str(rs.get("softpipe", {}).get("gl_renderer", "")).startswith("softpipe"),
             "softpipe's GL_RENDERER")
    sc = doc.get("scenes")
    if need(isinstance(sc, list) and sc, "scenes is not a non-empty list"):
        if scenes is not None:
            need(len(sc) == scenes, f"{len(sc)} scenes, not {scenes}")
        for i, s in enumerate(sc):
            where = f"scenes[{i}]"
            need(isinstance(s.get("scene"), str), f"{where}.scene is not a string")
            for k in ("width", "height", "triangles", "pixels_written", "pixels_per_frame"):
                number(s, k, where)
            need(s.get("pixels_per_frame") == s.get("width", 0) * s.get("height", 0),
                 f"{where}.pixels_per_frame is not width * height")
            keys = [k for k in ("rast", "llvmpipe", "softpipe") if k in s]
            need(keys == renderers, f"{where} has renderers {keys}, not {renderers}")
            for name in keys:
                check_run(s[name], name, where)
    for p in problems:
        print("FAIL:", p)
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
