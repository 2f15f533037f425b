"""Headless Chromium (Debian's), driven through the DevTools protocol over a pipe
(--remote-debugging-pipe: JSON messages separated by NUL on fds 3 and 4), and a local HTTP
server for out/web. Standard library only: no downloaded browser, no websocket package."""
import functools
import http.server
import json
import os
import shutil
import subprocess
import tempfile
import threading
import time


class Server:
    """Serves a folder on 127.0.0.1 at a free port, from a thread, for as long as it lives."""

    def __init__(self, folder):
        handler = functools.partial(_QuietHandler, directory=folder)
        self.httpd = http.server.ThreadingHTTPServer(("127.0.0.1", 0), handler)
        self.url = "http://127.0.0.1:%d/" % self.httpd.server_address[1]
        threading.Thread(target=self.httpd.serve_forever, daemon=True).start()

    def close(self):
        self.httpd.shutdown()


class _QuietHandler(http.server.SimpleHTTPRequestHandler):
    extensions_map = {**http.server.SimpleHTTPRequestHandler.extensions_map, ".wasm": "application/wasm"}

    def log_message(self, *args):
        pass


class BrowserError(Exception):
    pass


class Browser:
    """One Chromium with one page. `console` collects what the page's console and the browser's
    log said: (level, text) pairs."""

    def __init__(self, width=1200, height=900):
        self.profile = tempfile.mkdtemp(prefix="ogl-chromium-")
        to_chrome_r, self._to_chrome = os.pipe()
        self._from_chrome, from_chrome_w = os.pipe()

        def wire_fds():  # in the child: the protocol's fds 3 (in) and 4 (out), inheritable
            a, b = os.dup(to_chrome_r), os.dup(from_chrome_w)
            os.dup2(a, 3)
            os.dup2(b, 4)

        self.log_path = os.path.join(self.profile, "chromium.log")
        # SwiftShader: Chromium's CPU WebGL, the same on every machine (no GPU in CI).
        self.proc = subprocess.Popen(
            [shutil.which("chromium") or "chromium", "--headless=new", "--no-sandbox",
             "--use-angle=swiftshader", "--enable-unsafe-swiftshader", "--remote-debugging-pipe",
             "--no-first-run", "--disable-extensions", "--mute-audio",
             "--window-size=%d,%d" % (width, height), "--user-data-dir=" + self.profile, "about:blank"],
            preexec_fn=wire_fds, close_fds=False, stdin=subprocess.DEVNULL,
            stdout=subprocess.DEVNULL, stderr=open(self.log_path, "w"))
        os.close(to_chrome_r)
        os.close(from_chrome_w)
        self._buffer = b""
        self._next_id = 0
        self.console = []
        self.events = []
        target = self.call("Target.createTarget", {"url": "about:blank"})["targetId"]
        self.session = self.call("Target.attachToTarget", {"targetId": target, "flatten": True})["sessionId"]
        for domain in ("Runtime", "Page", "Log"):
            self.call(domain + ".enable", session=True)

    def close(self):
        try:
            self.proc.kill()
            self.proc.wait(10)
        finally:
            os.close(self._to_chrome)
            os.close(self._from_chrome)
            shutil.rmtree(self.profile, ignore_errors=True)

    def _send(self, method, params, session):
        self._next_id += 1
        message = {"id": self._next_id, "method": method, "params": params or {}}
        if session:
            message["sessionId"] = self.session
        os.write(self._to_chrome, json.dumps(message).encode() + b"\0")
        return self._next_id

    def _receive(self, deadline):
        while b"\0" not in self._buffer:
            if time.time() > deadline:
                raise BrowserError("Chromium did not answer in time")
            chunk = os.read(self._from_chrome, 1 << 20)
            if not chunk:
                raise BrowserError("Chromium exited (its log: %s)" % self.log_path)
            self._buffer += chunk
        message, self._buffer = self._buffer.split(b"\0", 1)
        message = json.loads(message)
        self._note(message)
        return message

    def _note(self, m):
        method, p = m.get("method"), m.get("params", {})
        if method == "Runtime.consoleAPICalled":
            text = " ".join(str(a.get("value", a.get("description", ""))) for a in p.get("args", []))
            self.console.append((p.get("type"), text))
        elif method == "Runtime.exceptionThrown":
            d = p.get("exceptionDetails", {})
            self.console.append(("exception", d.get("exception", {}).get("description", d.get("text", "?"))))
        elif method == "Log.entryAdded":
            e = p.get("entry", {})
            self.console.append((e.get("level"), e.get("text", "")))
        elif method:
            self.events.append(m)

    def call(self, method, params=None, session=False, timeout=60):
        wanted = self._send(method, params, session)
        deadline = time.time() + timeout
        while True:
            m = self._receive(deadline)
            if m.get("id") == wanted:
                if "error" in m:
                    raise BrowserError("%s: %s" % (method, m["error"].get("message")))
                return m.get("result", {})

    def evaluate(self, expression, timeout=60):
        """The value of a JavaScript expression in the page (awaited when it is a promise)."""
        r = self.call("Runtime.evaluate", {"expression": expression, "returnByValue": True, "awaitPromise": True},
                      session=True, timeout=timeout)
        if "exceptionDetails" in r:
            raise BrowserError("%s: %s" % (expression[:80], r["exceptionDetails"].get("exception", {}).get(
                "description", r["exceptionDetails"].get("text"))))
        return r.get("result", {}).get("value")

    def before_load(self, source):
        """Runs `source` in every document before the page's own scripts."""
        self.call("Page.addScriptToEvaluateOnNewDocument", {"source": source}, session=True)

    def open(self, url):
        self.call("Page.navigate", {"url": url}, session=True)

    def wait_for(self, expression, timeout, what):
        """Polls until the expression is truthy; its value."""
        deadline = time.time() + timeout
        while True:
            # Until the page's scripts ran, its names are not there: that is "not yet" too.
            value = self.evaluate("(function () { try { return %s; } catch (e) { return null; } })()" % expression)
            if value:
                return value
            if time.time() > deadline:
                raise BrowserError("timed out after %d s waiting for %s" % (timeout, what))
            time.sleep(0.05)

    def screenshot(self, path):
        """The page as the browser shows it (PNG)."""
        import base64
        data = self.call("Page.captureScreenshot", {"format": "png"}, session=True)["data"]
        with open(path, "wb") as f:
            f.write(base64.b64decode(data))
