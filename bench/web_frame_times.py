#!/usr/bin/env python3
"""Frame times of a lesson's page in headless Chromium (SwiftShader) beside the same lesson run
natively on llvmpipe (headless EGL), both with --benchmark (vsync off, the frame timed to the end
of its GPU work): one table row per run, interleaved, and the medians.

  bench/web_frame_times.py [--runs N] [--size WxH] LESSON [FLAGS...]
  (scripts/bench-web.sh runs it for lessons 16 and 18)
"""
import argparse
import json
import os
import subprocess
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, os.path.join(ROOT, "tests", "web"))
from browser import Browser, Server  # noqa: E402
import urllib.parse  # noqa: E402


def web_run(server, lesson, flags, timeout):
    browser = Browser()
    try:
        query = urllib.parse.urlencode([("arg", f) for f in ["--benchmark"] + flags])
        browser.open(server.url + lesson + ".html?" + query)
        browser.wait_for("oglPage.status === 'exited'", timeout, "the benchmark to end")
        lines = browser.evaluate("oglPage.stdout")
        code = browser.evaluate("oglPage.exitCode")
    finally:
        browser.close()
    if code != 0:
        raise SystemExit("%s on the web: exit status %s" % (lesson, code))
    return json.loads(lines[-1])


def native_run(lesson, flags):
    env = dict(os.environ, LIBGL_ALWAYS_SOFTWARE="1", GALLIUM_DRIVER="llvmpipe")
    exe = os.path.join(ROOT, "build", lesson, lesson)
    out = subprocess.run([exe, "--backend", "egl", "--benchmark"] + flags, env=env, capture_output=True, text=True,
                         check=True).stdout
    return json.loads(out.strip().splitlines()[-1])


def main():
    p = argparse.ArgumentParser()
    p.add_argument("--runs", type=int, default=2)
    p.add_argument("--size", default="1024x768")
    p.add_argument("--timeout", type=float, default=600)
    p.add_argument("lesson")
    p.add_argument("flags", nargs=argparse.REMAINDER)
    a = p.parse_args()
    flags = ["--size", a.size, "--msaa", "0"] + a.flags
    server = Server(os.path.join(ROOT, "out", "web"))
    rows = {"web": [], "native": []}
    try:
        print("| run | where | renderer | frames | median ms | p95 ms |")
        print("|---|---|---|---:|---:|---:|")
        for run in range(1, a.runs + 1):
            for where in ("native", "web"):
                r = native_run(a.lesson, flags) if where == "native" else web_run(server, a.lesson, flags, a.timeout)
                rows[where].append(r["frame_ms"]["median"])
                renderer = "llvmpipe (EGL)" if where == "native" else "Chromium, SwiftShader (WebGL 2)"
                print("| %d | %s | %s | %d | %.2f | %.2f |" % (run, where, renderer, r["frames"],
                                                            r["frame_ms"]["median"], r["frame_ms"]["p95"]), flush=True)
    finally:
        server.close()
    native, web = sorted(rows["native"])[len(rows["native"]) // 2], sorted(rows["web"])[len(rows["web"]) // 2]
    print("%s %s: native %.2f ms, web %.2f ms, web / native %.2f" % (a.lesson, " ".join(a.flags), native, web,
                                                                      web / native))


if __name__ == "__main__":
    main()
