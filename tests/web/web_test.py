#!/usr/bin/env python3
"""One web test: a lesson's page in headless Chromium (SwiftShader), through tests/web/browser.py.

  web_test.py COMMON golden NAME LESSON [FLAGS...]
      The page runs the lesson with FLAGS for one frame at the goldens' size and saves that frame
      (App's own screenshot: glReadPixels, as natively). It must exit 0 with nothing on stderr, a
      clean console, and match tests/golden/NAME.png within the web tolerance (tolerance.txt).
  web_test.py COMMON knob NAME LESSON KNOB VALUE BASE [FLAGS...]
      The page runs the lesson with its defaults (and FLAGS), standing still (--dt 0); the test
      sets the KNOB control to VALUE, as a learner does. The frame after must be the frame the
      page gives with --set KNOB=VALUE@0 (the same renderer: imgdiff --golden), must not be the
      frame before, and the two must match NAME's and BASE's llvmpipe goldens (BASE "-": none).
  web_test.py COMMON fails LESSON EXPECTED [FLAGS...]
      What the web build cannot do (not_on_web.txt): the lesson must end with a non-zero status
      and the page's first error line must say EXPECTED.
  web_test.py COMMON missing LESSON FILE
      FILE is taken out of the page's files before main(): the page must show the lesson's one
      error line naming FILE, and the lesson must end with a non-zero status.

COMMON: --web OUT_WEB --golden DIR --imgdiff PATH --out DIR
"""
import argparse
import base64
import json
import os
import subprocess
import sys
import time
import urllib.parse

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from browser import Browser, BrowserError, Server  # noqa: E402

SIZE = "512x384"  # the goldens' size (DESIGN §6)
# A page keeps the clock as a window does; a fixed --dt makes time move by frames, as headless.
DT = ["--dt", "0.016666666666666666"]
HERE = os.path.dirname(os.path.abspath(__file__))


def tolerance(case):
    """(channel tolerance, failing-pixel budget as a fraction) for a case: tests/web/tolerance.txt,
    whose `case NAME key=value...` lines override the defaults for the pictures that depend on
    the rasteriser's precision, each with its reason."""
    values, own = {}, {}
    with open(os.path.join(HERE, "tolerance.txt")) as f:
        for line in f:
            line = line.split("#")[0].strip()
            if line.startswith("case "):
                words = line.split()
                if words[1] == case:
                    own = dict(w.split("=") for w in words[2:])
            elif line:
                key, value = line.split("=")
                values[key.strip()] = value.strip()
    values.update(own)
    return values["tolerance"], values["max-fail"]


def page_url(server, lesson, flags):
    """The page with its command line: one `arg` per argument (so that one may hold spaces)."""
    return server.url + lesson + ".html?" + urllib.parse.urlencode([("arg", f) for f in flags])


def console_problems(browser, deliberate):
    """What the console said that a clean run does not: errors, exceptions, WebGL's complaints
    (but for exactly `deliberate` GL errors a lesson makes on purpose: lesson 12's --demo-errors)."""
    bad, gl = [], []
    for level, text in browser.console:
        if "WebGL:" in text or "GL_INVALID" in text:
            gl.append("%s: %s" % (level, text))
        elif level in ("error", "exception", "assert"):
            bad.append("%s: %s" % (level, text))
    if len(gl) != deliberate:
        bad += gl + ["(%d GL errors in the console, %d deliberate)" % (len(gl), deliberate)]
    return bad


def read_png(browser, path, out):
    data = browser.evaluate(
        "(function () { var d = FS.readFile(%s), s = ''; for (var i = 0; i < d.length; i++) "
        "s += String.fromCharCode(d[i]); return btoa(s); })()" % json.dumps(path))
    with open(out, "wb") as f:
        f.write(base64.b64decode(data))


def compare(args, expected, actual, diff):
    tol, max_fail = tolerance(os.path.basename(expected)[:-4])
    r = subprocess.run([args.imgdiff, expected, actual, "--tolerance", tol, "--max-fail", max_fail, "--diff", diff],
                       capture_output=True, text=True)
    return r.returncode == 0, (r.stdout + r.stderr).strip()


def fail(browser, message):
    print("FAIL:", message)
    if browser is not None:
        try:
            page = browser.evaluate("JSON.stringify({status: oglPage.status, exitCode: oglPage.exitCode, "
                                    "stdout: oglPage.stdout, stderr: oglPage.stderr})")
            print("page:", page)
        except BrowserError as e:
            print("page: (unreadable: %s)" % e)
        for level, text in browser.console:
            print("console %s: %s" % (level, text))
    sys.exit(1)


def wait_exit(browser, timeout):
    browser.wait_for("oglPage.status === 'exited'", timeout, "the lesson to end")
    return browser.evaluate("oglPage.exitCode")


def run_golden(args, browser, server):
    lesson, flags = args.rest[1], args.rest[2:]
    name = args.rest[0]
    shot = "/web-test.png"
    # A page runs until it is closed, as a window does: one frame unless the case says how many.
    frames = [] if "--frames" in flags else ["--frames", "1"]
    browser.open(page_url(server, lesson, ["--size", SIZE, "--msaa", "0", "--screenshot", shot] + DT + frames + flags))
    code = wait_exit(browser, args.timeout)
    # As natively (render_test.sh): a clean exit and no GL error; a lesson may print its own
    # warnings (lesson 12's --demo-errors prints the shader's errors on purpose).
    stderr = browser.evaluate("oglPage.stderr")
    if code != 0 or any("GL error" in line for line in stderr):
        fail(browser, "exit status %s, stderr %s" % (code, stderr))
    png = os.path.join(args.out, name + ".web.png")
    read_png(browser, shot, png)
    same, report = compare(args, os.path.join(args.golden, name + ".png"), png,
                           os.path.join(args.out, name + ".web.diff.png"))
    print("golden %s: %s" % (name, report))
    if not same:
        fail(browser, "does not match tests/golden/%s.png" % name)


def screenshot_now(browser, path, out, timeout):
    """The end of the running page's next frame, through App's screenshot, copied to `out`."""
    browser.evaluate("oglPage.screenshot(%s)" % json.dumps(path))
    browser.wait_for("oglPage.stdout.some(function (l) { return l.indexOf('wrote %s') === 0; })" % path, timeout,
                     "the screenshot " + path)
    read_png(browser, path, out)


def strict(args, expected, actual, diff):
    """The same renderer on both sides: the golden comparison of the native tests (imgdiff --golden)."""
    r = subprocess.run([args.imgdiff, expected, actual, "--golden", "--diff", diff], capture_output=True, text=True)
    return r.returncode == 0, (r.stdout + r.stderr).strip()


def run_knob(args, browser, server):
    name, lesson, knob, value, base = args.rest[:5]
    flags = args.rest[5:]
    out = lambda suffix: os.path.join(args.out, name + ".web-knob." + suffix)
    # --dt 0: the picture stands still, so any frame is comparable with another and with the
    # golden's first.
    still = ["--size", SIZE, "--msaa", "0", "--dt", "0"]
    # The same change as a flag, on this renderer: what --set (or the command line) gives.
    browser.open(page_url(server, lesson, still + ["--frames", "1", "--screenshot", "/flag.png"] + flags +
                          ["--set", "%s=%s@0" % (knob, value)]))
    if wait_exit(browser, args.timeout) != 0:
        fail(browser, "the page with --set %s=%s@0 failed" % (knob, value))
    read_png(browser, "/flag.png", out("flag.png"))
    # The page with the defaults, a frame of it, then the control changed as a learner does.
    browser.open(page_url(server, lesson, still + flags))
    browser.wait_for("oglPage.controlsReady && oglPage.frameStatus().frame >= 1", args.timeout, "the page's controls")
    screenshot_now(browser, "/before.png", out("before.png"), args.timeout)
    how = browser.evaluate("""(function () {
        var c = document.getElementById('knob-' + %s), v = %s;
        if (!c) return 'no control';
        if (c.type === 'checkbox') c.checked = v === 'on'; else c.value = v;
        if ((c.type === 'checkbox' ? (c.checked ? 'on' : 'off') : c.value) !== v) return 'the control does not take ' + v;
        c.dispatchEvent(new Event('change'));
        return c.parentNode.querySelector('.why').textContent || 'ok';
    })()""" % (json.dumps(knob), json.dumps(value)))
    if how != "ok":
        fail(browser, "--%s %s through the page's control: %s" % (knob, value, how))
    start = browser.evaluate("oglPage.frameStatus().frame")
    browser.wait_for("oglPage.frameStatus().frame >= %d" % (start + 3), args.timeout, "three more frames")
    screenshot_now(browser, "/after.png", out("after.png"), args.timeout)
    stderr = browser.evaluate("oglPage.stderr")
    if any("GL error" in line for line in stderr):
        fail(browser, "stderr %s" % stderr)
    same, report = strict(args, out("flag.png"), out("after.png"), out("flag-diff.png"))
    print("after the control's change, against the page started with --set %s=%s@0: %s" % (knob, value, report))
    if not same:
        fail(browser, "the control's change does not give the picture the flag gives")
    unchanged, report = strict(args, out("before.png"), out("after.png"), out("before-diff.png"))
    print("against the frame before the change: %s" % report)
    if unchanged:
        fail(browser, "the picture did not change")
    same, report = compare(args, os.path.join(args.golden, name + ".png"), out("after.png"), out("golden-diff.png"))
    print("against tests/golden/%s.png (llvmpipe): %s" % (name, report))
    if not same:
        fail(browser, "after the control's change the picture is not tests/golden/%s.png" % name)
    if base == "-":  # no golden shows the defaults standing still (lesson 14's is at frame 30)
        return
    same, report = compare(args, os.path.join(args.golden, base + ".png"), out("before.png"), out("base-diff.png"))
    print("before it, against tests/golden/%s.png: %s" % (base, report))
    if not same:
        fail(browser, "before the change the picture is not tests/golden/%s.png" % base)


def run_fails(args, browser, server):
    lesson, expected, flags = args.rest[0], args.rest[1], args.rest[2:]
    frames = [] if "--frames" in flags else ["--frames", "1"]
    browser.open(page_url(server, lesson, ["--size", SIZE, "--msaa", "0"] + DT + frames + flags))
    code = wait_exit(browser, args.timeout)
    shown = browser.evaluate("document.getElementById('error').textContent").strip()
    print("%s %s: exit status %s, the page shows: %s" % (lesson, " ".join(flags), code, shown))
    if code == 0:
        fail(browser, "ended with status 0; on the web it cannot")
    if not shown or expected not in shown.splitlines()[0]:
        fail(browser, "the page's first error line does not say '%s'" % expected)


def run_missing(args, browser, server):
    lesson, file = args.rest[0], args.rest[1]
    path = "/%s/%s" % (lesson, file)
    # Before main() and after the preloaded files are in: emscripten calls onRuntimeInitialized
    # between the two; the page's own handler still runs after the removal.
    browser.before_load("""(function () {
        var page;
        Object.defineProperty(window, 'Module', { configurable: true, get: function () { return page; },
            set: function (m) {
                // emscripten's script assigns Module again (the same object): wrap it once.
                if (m && !m.oglWithout) {
                    var own = m.onRuntimeInitialized;
                    m.oglWithout = true;
                    m.onRuntimeInitialized = function () { FS.unlink(%s); if (own) own(); };
                }
                page = m;
            } });
    })();""" % json.dumps(path))
    browser.open(page_url(server, lesson, ["--size", SIZE]))
    code = wait_exit(browser, args.timeout)
    shown = browser.evaluate("document.getElementById('error').textContent")
    print("without %s: exit status %s, the page shows: %s" % (file, code, shown.strip()))
    if code == 0:
        fail(browser, "the lesson ended with status 0 without %s" % file)
    lines = [l for l in shown.splitlines() if l.strip()]
    if not lines or file not in lines[0]:
        fail(browser, "the page's error does not start with a line naming %s" % file)


def main():
    p = argparse.ArgumentParser()
    p.add_argument("--web", required=True)
    p.add_argument("--golden", required=True)
    p.add_argument("--imgdiff", required=True)
    p.add_argument("--out", required=True)
    p.add_argument("--timeout", type=float, default=120)
    p.add_argument("--deliberate-gl-errors", type=int, default=0)
    p.add_argument("mode", choices=["golden", "knob", "missing", "fails"])
    p.add_argument("rest", nargs=argparse.REMAINDER)
    args = p.parse_args()
    os.makedirs(args.out, exist_ok=True)
    server, browser = Server(args.web), None
    started = time.time()
    try:
        browser = Browser()
        {"golden": run_golden, "knob": run_knob, "missing": run_missing, "fails": run_fails}[args.mode](args, browser, server)
        problems = console_problems(browser, args.deliberate_gl_errors)
        if problems:
            fail(browser, "the console: " + "; ".join(problems))
        print("PASS (%.1f s)" % (time.time() - started))
    except BrowserError as e:
        fail(browser, str(e))
    finally:
        if browser is not None:
            browser.close()
        server.close()


if __name__ == "__main__":
    main()
