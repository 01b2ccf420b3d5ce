"""A headless Chromium driven over the DevTools protocol, for the page tests: load a file,
collect console errors, evaluate JavaScript, click at a point as a mouse does, take a
screenshot. Debian's chromium and python3-websocket; the browser gets a fresh empty profile,
no network services, and listens on 127.0.0.1 only, on a port it chooses itself."""

import base64
import json
import os
import shutil
import subprocess
import tempfile
import time
import urllib.request

CHROMIUM_NAMES = ("chromium", "chromium-browser", "google-chrome")


def find_chromium():
    """The browser executable ($ESTBENCH_CHROMIUM, else the first of CHROMIUM_NAMES on PATH,
    else /usr/bin/chromium), or None."""
    named = os.environ.get("ESTBENCH_CHROMIUM")
    if named:
        return named if os.access(named, os.X_OK) else None
    for name in CHROMIUM_NAMES:
        found = shutil.which(name)
        if found:
            return found
    return "/usr/bin/chromium" if os.access("/usr/bin/chromium", os.X_OK) else None


class BrowserError(Exception):
    pass


class HeadlessChromium:
    def __init__(self, executable, width=1280, height=900, timeout_s=60.0):
        import websocket  # python3-websocket; the caller checks that it imports

        self.timeout_s = timeout_s
        self.profile = tempfile.mkdtemp(prefix="estbench_chromium_")
        arguments = [executable, "--headless", "--disable-gpu", "--disable-quic", "--no-first-run",
                     "--disable-background-networking", "--disable-component-update",
                     "--disable-sync", "--disable-extensions", "--mute-audio",
                     f"--user-data-dir={self.profile}", f"--window-size={width},{height}",
                     "--remote-debugging-address=127.0.0.1", "--remote-debugging-port=0",
                     "about:blank"]
        if os.geteuid() == 0:
            arguments.insert(1, "--no-sandbox")  # Chromium refuses its sandbox as root
        self.log_path = os.path.join(self.profile, "chromium.log")
        self._log = open(self.log_path, "wb")
        self.process = subprocess.Popen(arguments, stdout=self._log, stderr=subprocess.STDOUT,
                                        stdin=subprocess.DEVNULL)
        try:
            port = self._wait_for_port()
            target = self._page_target(port)
            # No Origin header: Chromium refuses DevTools connections from unlisted origins.
            self.socket = websocket.create_connection(target, timeout=timeout_s,
                                                      suppress_origin=True)
        except Exception:
            self.close()
            raise
        self.next_id = 0
        self.events = []

    def _wait_for_port(self):
        # Chromium writes the port it chose into DevToolsActivePort in the profile.
        active = os.path.join(self.profile, "DevToolsActivePort")
        deadline = time.monotonic() + self.timeout_s
        while time.monotonic() < deadline:
            if self.process.poll() is not None:
                raise BrowserError(f"chromium exited with status {self.process.returncode} "
                                   f"before listening; its output: {self.output_tail()}")
            if os.path.isfile(active):
                with open(active, encoding="utf-8") as stream:
                    first = stream.readline().strip()
                if first.isdigit():
                    return int(first)
            time.sleep(0.1)
        raise BrowserError(f"chromium did not open its DevTools port within {self.timeout_s} s")

    def _page_target(self, port):
        deadline = time.monotonic() + self.timeout_s
        while time.monotonic() < deadline:
            with urllib.request.urlopen(f"http://127.0.0.1:{port}/json/list", timeout=10) as r:
                targets = json.load(r)
            pages = [t for t in targets if t.get("type") == "page"]
            if pages:
                return pages[0]["webSocketDebuggerUrl"]
            time.sleep(0.1)
        raise BrowserError("chromium shows no page target")

    def output_tail(self, lines=15):
        try:
            with open(self.log_path, encoding="utf-8", errors="replace") as stream:
                return "".join(stream.readlines()[-lines:])
        except OSError:
            return ""

    def call(self, method, **params):
        """Sends one command and returns its result; events that arrive meanwhile are kept."""
        self.next_id += 1
        ident = self.next_id
        self.socket.send(json.dumps({"id": ident, "method": method, "params": params}))
        while True:
            message = json.loads(self.socket.recv())
            if message.get("id") == ident:
                if "error" in message:
                    raise BrowserError(f"{method}: {message['error']}")
                return message.get("result", {})
            if "method" in message:
                self.events.append(message)

    def wait_for_event(self, method):
        """Waits (at most timeout_s) for an event named `method`, kept or new."""
        for event in self.events:
            if event["method"] == method:
                return event
        deadline = time.monotonic() + self.timeout_s
        while time.monotonic() < deadline:
            message = json.loads(self.socket.recv())
            if "method" in message:
                self.events.append(message)
                if message["method"] == method:
                    return message
        raise BrowserError(f"no {method} event within {self.timeout_s} s")

    def load(self, path):
        """Opens a local file and waits until it and everything it loads eagerly are loaded."""
        for domain in ("Page", "Runtime", "Log"):
            self.call(f"{domain}.enable")
        self.events = [e for e in self.events if e["method"] != "Page.loadEventFired"]
        self.call("Page.navigate", url="file://" + os.path.abspath(path))
        self.wait_for_event("Page.loadEventFired")

    def evaluate(self, expression):
        """The value of a JavaScript expression (JSON-serializable)."""
        result = self.call("Runtime.evaluate", expression=expression, returnByValue=True,
                           awaitPromise=True)
        if "exceptionDetails" in result:
            raise BrowserError(f"{expression!r} threw: {result['exceptionDetails']}")
        return result["result"].get("value")

    def click(self, x, y):
        """A left click at the viewport point (x, y) in CSS pixels, as a mouse makes it."""
        for kind in ("mouseMoved", "mousePressed", "mouseReleased"):
            self.call("Input.dispatchMouseEvent", type=kind, x=x, y=y, button="left",
                      clickCount=0 if kind == "mouseMoved" else 1)

    def screenshot_png(self):
        return base64.b64decode(self.call("Page.captureScreenshot", format="png")["data"])

    def console_errors(self):
        """Every error the page reported: uncaught exceptions, console.error calls and
        browser log entries of level error (a resource that failed to load, for one)."""
        errors = []
        for event in self.events:
            method, params = event["method"], event.get("params", {})
            if method == "Runtime.exceptionThrown":
                details = params.get("exceptionDetails", {})
                errors.append("exception: " + str(details.get("exception", {}).get(
                    "description", details.get("text"))))
            elif method == "Runtime.consoleAPICalled" and params.get("type") in ("error", "assert"):
                errors.append("console.error: " + " ".join(
                    str(a.get("value", a.get("description"))) for a in params.get("args", [])))
            elif method == "Log.entryAdded" and params.get("entry", {}).get("level") == "error":
                entry = params["entry"]
                errors.append(f"log: {entry.get('text')} {entry.get('url', '')}".strip())
        return errors

    def close(self):
        socket = getattr(self, "socket", None)
        if socket is not None:
            try:
                socket.send(json.dumps({"id": 0, "method": "Browser.close", "params": {}}))
            except Exception:  # the browser may be gone already
                pass
            socket.close()
        if self.process.poll() is None:
            try:
                self.process.wait(timeout=10)
            except subprocess.TimeoutExpired:
                self.process.kill()
                self.process.wait()
        self._log.close()
        shutil.rmtree(self.profile, ignore_errors=True)

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()
