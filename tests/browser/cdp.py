"""Headless Chromium driven over the DevTools protocol on a pipe (--remote-debugging-pipe:
JSON messages ending in NUL, commands on fd 3, replies and events on fd 4).

One browser serves several page loads (its start-up is most of a test's time) and waits
for the page's own ready flag in real time, not a guessed virtual-time budget.

    with Browser(work_dir, (1280, 720)) as b:
        b.load(url)                 # until body[data-ready="1"]; raises on data-error
        b.dom()                     # document.documentElement.outerHTML
        b.screenshot(png_path)
"""
import base64
import json
import os
import select
import shutil
import subprocess
import time

# /work/shared/notes/platform.md: these flags give headless Chromium a WebGL context.
FLAGS = ["--headless=new", "--no-sandbox", "--use-angle=swiftshader", "--enable-unsafe-swiftshader",
         "--hide-scrollbars", "--mute-audio", "--no-first-run", "--disable-extensions",
         "--remote-debugging-pipe"]
LOAD_TIMEOUT_S = 60


class BrowserError(RuntimeError):
    pass


class Browser:
    def __init__(self, work, window):
        self.profile = os.path.join(work, "chromium-profile")
        shutil.rmtree(self.profile, ignore_errors=True)
        self.window = window
        self.log = open(os.path.join(work, "chromium.log"), "w")
        to_child, self._out = os.pipe()
        self._in, from_child = os.pipe()

        def fds():  # the child's fd 3 reads our commands, fd 4 writes its replies
            a, b = os.dup(to_child), os.dup(from_child)  # above 4: the dup2s cannot clobber each other
            os.dup2(a, 3)
            os.dup2(b, 4)

        self.proc = subprocess.Popen(
            ["chromium", *FLAGS, f"--user-data-dir={self.profile}",
             f"--window-size={window[0]},{window[1]}", "about:blank"],
            pass_fds=(3, 4), preexec_fn=fds, stdin=subprocess.DEVNULL, stdout=self.log,
            stderr=subprocess.STDOUT)
        os.close(to_child)
        os.close(from_child)
        self._buf, self._id, self.session = b"", 0, None

    def __enter__(self):
        targets = self.call("Target.getTargets")["targetInfos"]
        page = next((t for t in targets if t["type"] == "page"), None)
        if page is None:
            raise BrowserError("chromium opened no page")
        self.session = self.call("Target.attachToTarget", targetId=page["targetId"], flatten=True)["sessionId"]
        w, h = self.window
        self.call("Emulation.setDeviceMetricsOverride", width=w, height=h, deviceScaleFactor=1, mobile=False)
        return self

    def __exit__(self, *exc):
        try:
            self._send("Browser.close", {}, None)
            self.proc.wait(timeout=20)
        except (OSError, subprocess.TimeoutExpired):
            self.proc.kill()
            self.proc.wait()
        os.close(self._out)
        os.close(self._in)
        self.log.close()
        shutil.rmtree(self.profile, ignore_errors=True)

    def _send(self, method, params, session):
        self._id += 1
        msg = {"id": self._id, "method": method, "params": params}
        if session:
            msg["sessionId"] = session
        os.write(self._out, json.dumps(msg).encode() + b"\0")
        return self._id

    def call(self, method, timeout=LOAD_TIMEOUT_S, **params):
        """One command (on the page's session once attached); its result, or BrowserError."""
        want = self._send(method, params, self.session)
        end = time.monotonic() + timeout
        while True:
            while b"\0" in self._buf:
                raw, self._buf = self._buf.split(b"\0", 1)
                msg = json.loads(raw)
                if msg.get("id") == want:
                    if "error" in msg:
                        raise BrowserError(f"{method}: {msg['error']}")
                    return msg.get("result", {})
            ready, _, _ = select.select([self._in], [], [], max(0.0, end - time.monotonic()))
            if not ready:
                raise BrowserError(f"chromium did not answer {method} in {timeout} s (log: {self.log.name})")
            data = os.read(self._in, 1 << 20)
            if not data:
                raise BrowserError(f"chromium exited (code {self.proc.poll()}; log: {self.log.name})")
            self._buf += data

    def evaluate(self, expression):
        r = self.call("Runtime.evaluate", expression=expression, returnByValue=True)
        if "exceptionDetails" in r:
            raise BrowserError(f"{expression}: {r['exceptionDetails'].get('text')}")
        return r["result"].get("value")

    def load(self, url):
        """Navigates and waits until the page has drawn its first frame."""
        self.call("Page.navigate", url=url)
        end = time.monotonic() + LOAD_TIMEOUT_S
        probe = "document.body ? [document.body.dataset.ready || '', document.body.dataset.error || ''] : ['', '']"
        while time.monotonic() < end:
            ready, error = self.evaluate(probe)
            if error:
                raise BrowserError(f"the page failed: {error}")
            if ready == "1":
                return
            time.sleep(0.05)
        status = self.evaluate("(document.getElementById('status') || {}).textContent")
        raise BrowserError(f"{url} drew no frame in {LOAD_TIMEOUT_S} s (status: {status})")

    def dom(self):
        return self.evaluate("document.documentElement.outerHTML")

    def screenshot(self, png):
        data = self.call("Page.captureScreenshot", format="png")["data"]
        with open(png, "wb") as f:
            f.write(base64.b64decode(data))
