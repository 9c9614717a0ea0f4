"""A minimal W3C WebDriver client (Python's standard library only) for headless Chromium through
chromedriver, and a PNG decoder to check screenshots. Used by test_view_browser.py."""

import base64
import json
import os
import shutil
import socket
import subprocess
import tempfile
import time
import urllib.error
import urllib.request
import zlib


class DriverUnavailable(Exception):
    """Chromium or chromedriver cannot run here: the browser tests skip."""


def _free_port():
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


class Browser:
    """One chromedriver process and one headless Chromium session."""

    def __init__(self, width=1280, height=800):
        driver = os.environ.get("KUKA_KDL_CHROMEDRIVER") or shutil.which("chromedriver")
        chrome = os.environ.get("KUKA_KDL_CHROMIUM") or shutil.which("chromium") or shutil.which("chromium-browser")
        if not driver or not chrome or not all(os.access(p, os.X_OK) for p in (driver, chrome)):
            raise DriverUnavailable("chromium or chromedriver not found (Debian: chromium chromium-driver)")
        self.port = _free_port()
        self.profile = tempfile.mkdtemp(prefix="kuka-kdl-chromium-")
        try:
            self.proc = subprocess.Popen([driver, "--port=%d" % self.port], stdout=subprocess.DEVNULL,
                                         stderr=subprocess.DEVNULL)
        except OSError as e:
            shutil.rmtree(self.profile, ignore_errors=True)
            raise DriverUnavailable("chromedriver does not start: %s" % e)
        self.base = "http://127.0.0.1:%d" % self.port
        self.session = None
        try:
            self._wait_driver()
            args = ["--headless=new", "--no-sandbox", "--disable-dev-shm-usage", "--disable-gpu-sandbox",
                    "--use-angle=swiftshader", "--enable-unsafe-swiftshader", "--ignore-gpu-blocklist",
                    "--window-size=%d,%d" % (width, height), "--user-data-dir=" + self.profile,
                    "--no-first-run", "--disable-extensions"]
            caps = {"capabilities": {"alwaysMatch": {
                "browserName": "chrome",
                "goog:chromeOptions": {"binary": chrome, "args": args},
                "goog:loggingPrefs": {"browser": "ALL"}}}}
            try:
                value = self._call("POST", "/session", caps, timeout=60)
            except RuntimeError as e:
                raise DriverUnavailable("chromium does not start: %s" % e)
            self.session = value["sessionId"]
        except BaseException:
            self.close()
            raise

    def _wait_driver(self):
        deadline = time.time() + 15
        while time.time() < deadline:
            if self.proc.poll() is not None:
                raise DriverUnavailable("chromedriver exited with %s" % self.proc.returncode)
            try:
                with urllib.request.urlopen(self.base + "/status", timeout=2) as r:
                    if json.load(r)["value"].get("ready"):
                        return
            except (urllib.error.URLError, OSError, ValueError):
                pass
            time.sleep(0.1)
        raise DriverUnavailable("chromedriver did not answer within 15 s")

    def _call(self, method, path, body=None, timeout=60):
        data = json.dumps(body if body is not None else {}).encode() if method == "POST" else None
        req = urllib.request.Request(self.base + path, data=data, method=method,
                                     headers={"Content-Type": "application/json"})
        try:
            with urllib.request.urlopen(req, timeout=timeout) as r:
                return json.load(r)["value"]
        except urllib.error.HTTPError as e:
            try:
                value = json.load(e)["value"]
                raise RuntimeError("%s: %s" % (value.get("error"), value.get("message", "")[:500]))
            except ValueError:
                raise RuntimeError("HTTP %d" % e.code)

    def _s(self, path):
        return "/session/%s%s" % (self.session, path)

    def open(self, path):
        self._call("POST", self._s("/url"), {"url": "file://" + os.path.abspath(path)})

    def js(self, script, *args):
        return self._call("POST", self._s("/execute/sync"), {"script": script, "args": list(args)})

    def wait_for(self, expression, timeout=30):
        deadline = time.time() + timeout
        while time.time() < deadline:
            if self.js("return !!(" + expression + ");"):
                return True
            time.sleep(0.1)
        return False

    def logs(self):
        """The browser console since the last call (chromedriver's goog:loggingPrefs)."""
        try:
            return self._call("POST", self._s("/se/log"), {"type": "browser"})
        except RuntimeError:
            return []

    def click(self, css):
        el = self._call("POST", self._s("/element"), {"using": "css selector", "value": css})
        key = next(iter(el))
        self._call("POST", self._s("/element/%s/click" % el[key]))

    def screenshot(self):
        return base64.b64decode(self._call("GET", self._s("/screenshot")))

    def close(self):
        if self.session:
            try:
                self._call("DELETE", self._s(""), timeout=20)
            except (RuntimeError, OSError):
                pass
            self.session = None
        if self.proc.poll() is None:
            self.proc.terminate()
            try:
                self.proc.wait(10)
            except subprocess.TimeoutExpired:
                self.proc.kill()
        shutil.rmtree(self.profile, ignore_errors=True)


def decode_png(data):
    """(width, height, rows of RGB(A) byte tuples) of an 8-bit RGB or RGBA, non-interlaced PNG."""
    assert data[:8] == b"\x89PNG\r\n\x1a\n", "not a PNG"
    pos, idat, width = 8, b"", None
    while pos < len(data):
        n = int.from_bytes(data[pos:pos + 4], "big")
        kind, body = data[pos + 4:pos + 8], data[pos + 8:pos + 8 + n]
        if kind == b"IHDR":
            width, height = int.from_bytes(body[0:4], "big"), int.from_bytes(body[4:8], "big")
            depth, colour, interlace = body[8], body[9], body[12]
            assert depth == 8 and colour in (2, 6) and interlace == 0, "unsupported PNG"
            bpp = 3 if colour == 2 else 4
        elif kind == b"IDAT":
            idat += body
        pos += 12 + n
    raw = zlib.decompress(idat)
    stride = width * bpp
    rows, prev = [], bytearray(stride)
    for y in range(height):
        f, line = raw[y * (stride + 1)], bytearray(raw[y * (stride + 1) + 1:(y + 1) * (stride + 1)])
        for i in range(stride):
            a = line[i - bpp] if i >= bpp else 0
            b, c = prev[i], prev[i - bpp] if i >= bpp else 0
            if f == 1:
                line[i] = (line[i] + a) & 255
            elif f == 2:
                line[i] = (line[i] + b) & 255
            elif f == 3:
                line[i] = (line[i] + (a + b) // 2) & 255
            elif f == 4:
                p = a + b - c
                pa, pb, pc = abs(p - a), abs(p - b), abs(p - c)
                line[i] = (line[i] + (a if pa <= pb and pa <= pc else b if pb <= pc else c)) & 255
        rows.append(bytes(line))
        prev = line
    return width, height, rows, bpp
