#!/usr/bin/env python3
"""Every lesson and variant with --benchmark at one size, in one go: a table of the median frame
time and each pass's CPU/GPU time, and lesson 16's full/simple ratio. With --baseline, the same
runs of another build (an older commit built beside this one) interleaved with ours, and the
ratio of the two. With --window, each in a window (the X display of scripts/bench-lessons.sh's
Xvfb) with --ui off --vsync off --msaa 0, interleaved with the text's bare loop of the same
lesson where bench/bare_loops has one (lessons 1-4, 18's billboards), and the ratio to it. It
asserts nothing; scripts/bench-lessons.sh runs it.
"""
import argparse
import json
import os
import statistics
import subprocess
import sys
import time

# name, lesson, flags. Lesson 16 as the speed issue compares it with the original: the start pose
# with the original's settings (poisson4, fixed bias, back faces culled), and simple; lesson 18's
# fountain timed over frames 331-480, when about 48,000 particles are alive (with --dt 1/60, the
# headless default, also in a window, whose clock is otherwise the real one: a frame of ~100 ms
# would spawn 16 ms worth of particles, and a third as many would be alive). Lesson 16 draws its
# map every frame as the original does (and once, its default for the static room, in a row of its
# own); a build without --shadow-update draws it every frame anyway (flags a lesson lacks are left out).
CASES = [
    ("playground", "playground", []),
    ("01 window", "tutorial01_window", []),
    ("02 red triangle", "tutorial02_red_triangle", []),
    ("03 matrices", "tutorial03_matrices", []),
    ("04 colored cube", "tutorial04_colored_cube", []),
    ("05 textured cube (bmp)", "tutorial05_textured_cube", []),
    ("05 textured cube (dds)", "tutorial05_textured_cube", ["--format", "dds"]),
    ("06 keyboard and mouse", "tutorial06_keyboard_and_mouse", []),
    ("07 model loading", "tutorial07_model_loading", []),
    ("08 basic shading", "tutorial08_basic_shading", []),
    ("09 vbo indexing", "tutorial09_vbo_indexing", []),
    ("10 transparency", "tutorial10_transparency", []),
    ("11 2d text", "tutorial11_2d_text", []),
    ("12 extensions", "tutorial12_extensions", []),
    ("13 normal mapping", "tutorial13_normal_mapping", []),
    ("14 render to texture", "tutorial14_render_to_texture", []),
    ("14 depth", "tutorial14_render_to_texture", ["--variant", "depth"]),
    ("14 msaa", "tutorial14_render_to_texture", ["--variant", "msaa"]),
    ("14 mrt", "tutorial14_render_to_texture", ["--variant", "mrt"]),
    ("15 lightmaps", "tutorial15_lightmaps", []),
    ("16 shadows (full)", "tutorial16_shadowmaps",
     ["--filter", "poisson4", "--bias", "fixed", "--cull", "back", "--shadow-update", "every-frame"]),
    ("16 shadows (simple)", "tutorial16_shadowmaps", ["--variant", "simple", "--shadow-update", "every-frame"]),
    ("16 shadows (full, map on change)", "tutorial16_shadowmaps", ["--filter", "poisson4", "--bias", "fixed", "--cull", "back"]),
    ("17 rotations", "tutorial17_rotations", []),
    ("18 billboards", "tutorial18_particles", ["--variant", "billboards"]),
    ("18 particles (frames 331-480)", "tutorial18_particles",
     ["--frames", "480", "--warmup", "330", "--dt", "0.016666666666666666"]),
]


# The floor of a case in a window: bench/bare_loops' --loop, the text's loop without ogl::App.
FLOORS = {"01 window": "01", "02 red triangle": "02", "03 matrices": "03", "04 colored cube": "04",
          "18 billboards": "18"}

_help = {}


def takes(exe, flag):
    """Whether the lesson's --help lists the flag (an older build may lack it)."""
    if exe not in _help:
        _help[exe] = subprocess.run([exe, "--help"], capture_output=True, text=True).stdout
    return flag + " " in _help[exe]


def samples_textures(exe):
    """Whether the lesson takes --texture-filter (it samples a texture)."""
    return takes(exe, "--texture-filter")


def known_flags(exe, flags):
    """The flags (each with its value) that the lesson takes."""
    kept = []
    for i in range(0, len(flags), 2):
        if takes(exe, flags[i]):
            kept += flags[i:i + 2]
    return kept


def run(build, lesson, flags, args, ours):
    exe = os.path.join(build, lesson, lesson)
    cmd = [exe, "--backend", "window" if args.window else args.backend, "--benchmark", "--size", args.size]
    cmd += known_flags(exe, flags)
    if args.window:
        cmd += ["--ui", "off", "--vsync", "off", "--msaa", "0"]
    if not any(f == "--frames" for f in flags):
        cmd += ["--frames", str(args.frames), "--warmup", str(args.warmup)]
    if args.original_filter and ours and samples_textures(exe):
        cmd += ["--texture-filter", "nearest-mipmap-linear"]
    env = dict(os.environ, LIBGL_ALWAYS_SOFTWARE="1") if args.software else dict(os.environ)
    return run_json(cmd, env)


def run_floor(build, loop, args):
    cmd = [os.path.join(build, "bench", "bare_loops"), "--loop", loop, "--size", args.size,
           "--frames", str(args.frames), "--warmup", str(args.warmup), "--msaa", "0"]
    return run_json(cmd, dict(os.environ))


def run_json(cmd, env):
    """The program's last stdout line, its --benchmark JSON."""
    out = subprocess.run(cmd, capture_output=True, text=True, env=env)
    line = out.stdout.strip().splitlines()[-1] if out.returncode == 0 and out.stdout.strip() else ""
    if not line.startswith("{"):
        sys.exit(f"bench-lessons: {' '.join(cmd)} failed ({out.returncode}):\n{out.stderr[-2000:]}")
    return json.loads(line)


def main():
    p = argparse.ArgumentParser(description=__doc__)
    p.add_argument("--build", default="build")
    p.add_argument("--baseline", help="another build folder to time beside ours (same flags)")
    p.add_argument("--size", default="1024x768")
    p.add_argument("--frames", type=int, help="frames a run (default 330; 1030 with --window, whose small "
                   "lessons take under a millisecond a frame and are compared within a few percent)")
    p.add_argument("--warmup", type=int, default=30)
    p.add_argument("--runs", type=int, default=1, help="runs of each case (the median is kept)")
    p.add_argument("--backend", default="egl")
    p.add_argument("--software", action="store_true", help="LIBGL_ALWAYS_SOFTWARE=1 (llvmpipe)")
    p.add_argument("--original-filter", action="store_true",
                   help="ours with --texture-filter nearest-mipmap-linear, the original's (the baseline as built)")
    p.add_argument("--window", action="store_true",
                   help="in a window (needs DISPLAY), with the bare loops' floors beside lessons 1-4 and 18's billboards")
    p.add_argument("--only", help="comma-separated case names (substrings)")
    p.add_argument("--out", default="out/bench", help="folder for lessons.md and lessons.json")
    args = p.parse_args()

    if args.frames is None:
        args.frames = 1030 if args.window else 330
    if args.window and not os.environ.get("DISPLAY"):
        sys.exit("bench-lessons: --window needs an X display (scripts/bench-lessons.sh starts Xvfb)")
    cases = [c for c in CASES if not args.only or any(o in c[0] for o in args.only.split(","))]
    rows = []
    started = time.time()
    for name, lesson, flags in cases:
        ours, base, floor = [], [], []
        loop = FLOORS.get(name) if args.window else None
        for i in range(args.runs):  # interleaved, so all see the same machine; each first in turn
            runs = [lambda: ours.append(run(args.build, lesson, flags, args, True))]
            if args.baseline:
                runs.append(lambda: base.append(run(args.baseline, lesson, flags, args, False)))
            if loop:
                runs.append(lambda: floor.append(run_floor(args.build, loop, args)))
            for k in range(len(runs)):
                runs[(i + k) % len(runs)]()
        pick = lambda results: sorted(results, key=lambda d: d["frame_ms"]["median"])[len(results) // 2]
        row = {"name": name, "ours": pick(ours), "base": pick(base) if base else None,
               "floor": pick(floor) if floor else None}
        rows.append(row)
        ratio = f", baseline {row['base']['frame_ms']['median']:.2f} ms" if base else ""
        ratio += f", bare loop {row['floor']['frame_ms']['median']:.3f} ms" if floor else ""
        print(f"bench-lessons: {name}: {row['ours']['frame_ms']['median']:.2f} ms{ratio} "
              f"({time.time() - started:.0f} s)", flush=True)

    renderer = rows[0]["ours"]["renderer"] if rows else "?"
    where = "in a window (--ui off --vsync off --msaa 0)" if args.window else f"backend {args.backend}"
    lines = [f"Renderer: {renderer}; {args.size}, {where}, median frame time (glFinish each frame) "
             f"of {args.frames - args.warmup} frames after {args.warmup} (lesson 18's fountain: frames 331-480)"
             + (", ours with --texture-filter nearest-mipmap-linear" if args.original_filter else "") + ".", ""]
    header = ("| lesson | ms/frame |" + (" baseline ms | ours / baseline |" if args.baseline else "")
              + (" bare loop ms | ours / bare loop |" if args.window else "") + " passes (cpu/gpu ms) |")
    lines += [header, "|" + "---|" * (header.count("|") - 1)]
    for r in rows:
        o = r["ours"]
        passes = ", ".join(f"{k} {v['cpu_ms']:.2f}/{'-' if v['gpu_ms'] is None else format(v['gpu_ms'], '.2f')}"
                           + (f" ({v['fragments']:,} fragments)" if "fragments" in v else "")
                           for k, v in o["passes"].items())
        ms = o['frame_ms']['median']
        cells = [r["name"], f"{ms:.3f}" if ms < 10 else f"{ms:.2f}"]
        if args.baseline:
            b = r["base"]["frame_ms"]["median"]
            cells += [f"{b:.2f}", f"{o['frame_ms']['median'] / b:.2f}"]
        if args.window:
            f = r["floor"]["frame_ms"]["median"] if r["floor"] else None
            cells += [f"{f:.3f}", f"{o['frame_ms']['median'] / f:.3f}"] if f else ["", ""]
        cells.append(passes)
        lines.append("| " + " | ".join(cells) + " |")
    full = next((r for r in rows if r["name"] == "16 shadows (full)"), None)
    simple = next((r for r in rows if r["name"] == "16 shadows (simple)"), None)
    if full and simple:
        lines += ["", f"Lesson 16 full / simple: {full['ours']['frame_ms']['median'] / simple['ours']['frame_ms']['median']:.2f}"
                  + (f" (baseline {full['base']['frame_ms']['median'] / simple['base']['frame_ms']['median']:.2f})"
                     if args.baseline else "")]
    os.makedirs(args.out, exist_ok=True)
    with open(os.path.join(args.out, "lessons.md"), "w") as f:
        f.write("\n".join(lines) + "\n")
    with open(os.path.join(args.out, "lessons.json"), "w") as f:
        json.dump(rows, f, indent=1)
    print("\n".join(lines))
    print(f"bench-lessons: wrote {args.out}/lessons.md and lessons.json ({time.time() - started:.0f} s)")


if __name__ == "__main__":
    main()
