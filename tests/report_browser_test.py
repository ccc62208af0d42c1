#!/usr/bin/env python3
"""The conformance report in a real browser: Debian's Chromium, headless, opens
REPORT/index.html#selftest from file://, the page checks itself (every image decodes, one overview
row per case, the flicker control swaps the image, the pixel inspector shows the comparison's own
values at its worst pixel), and a screenshot of the case view is saved.

Chromium is driven over the DevTools protocol on a pipe (--remote-debugging-pipe: JSON messages
ending in NUL, commands on fd 3, answers on fd 4), which waits for the page's own promise;
--dump-dom cannot, as it dumps when the page looks idle.

usage: report_browser_test.py REPORT_DIR SCREENSHOT.png    exit 0 on SELFTEST PASS
"""
import base64
import json
import os
import shutil
import subprocess
import sys
import tempfile

FLAGS = ["--headless", "--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
         "--disable-background-networking", "--disable-component-update", "--disable-sync",
         "--remote-debugging-pipe"]


class Browser:
    def __init__(self, exe, profile):
        to_chrome_r, self.to_chrome = os.pipe()
        self.from_chrome, from_chrome_w = os.pipe()

        def wire():  # in the child: its fd 3 reads our commands, its fd 4 writes its answers
            os.dup2(to_chrome_r, 3)
            os.dup2(from_chrome_w, 4)

        self.proc = subprocess.Popen([exe, *FLAGS, "--user-data-dir=" + profile, "about:blank"],
                                     preexec_fn=wire, pass_fds=(3, 4), stdout=subprocess.DEVNULL,
                                     stderr=subprocess.DEVNULL)
        os.close(to_chrome_r)
        os.close(from_chrome_w)
        self.buffer = b""
        self.next_id = 0
        self.events = []

    def receive(self):
        while b"\0" not in self.buffer:
            chunk = os.read(self.from_chrome, 1 << 16)
            if not chunk:
                raise RuntimeError("Chromium closed the DevTools pipe")
            self.buffer += chunk
        message, self.buffer = self.buffer.split(b"\0", 1)
        return json.loads(message)

    def call(self, method, session=None, **params):
        self.next_id += 1
        message = {"id": self.next_id, "method": method, "params": params}
        if session:
            message["sessionId"] = session
        os.write(self.to_chrome, json.dumps(message).encode() + b"\0")
        while True:
            m = self.receive()
            if m.get("id") == self.next_id:
                if "error" in m:
                    raise RuntimeError(f"{method}: {m['error']}")
                return m.get("result", {})
            self.events.append(m)

    def wait_for(self, event):
        while True:
            for i, m in enumerate(self.events):
                if m.get("method") == event:
                    return self.events.pop(i)
            self.events.append(self.receive())

    def close(self):
        try:
            self.call("Browser.close")
        except RuntimeError:
            pass
        self.proc.wait(timeout=30)


def main(report_dir, screenshot):
    exe = shutil.which("chromium") or shutil.which("chromium-browser")
    if not exe:
        print("FAIL: Debian's chromium is not installed (./test installs it: apt-get install chromium)")
        return 1
    index = os.path.abspath(os.path.join(report_dir, "index.html"))
    if not os.path.exists(index):
        print(f"FAIL: {index} does not exist")
        return 1
    with tempfile.TemporaryDirectory() as profile:
        b = Browser(exe, profile)
        try:
            target = b.call("Target.createTarget", url="about:blank")["targetId"]
            session = b.call("Target.attachToTarget", targetId=target, flatten=True)["sessionId"]
            b.call("Page.enable", session)
            b.call("Emulation.setDeviceMetricsOverride", session, width=1500, height=1100, deviceScaleFactor=1,
                   mobile=False)
            b.call("Page.navigate", session, url="file://" + index + "#selftest")
            b.wait_for("Page.loadEventFired")
            result = b.call("Runtime.evaluate", session, expression="window.pcphongSelftest", awaitPromise=True,
                            returnByValue=True, timeout=120000)
            text = result.get("result", {}).get("value") or json.dumps(result)
            shots = [(screenshot, None), (screenshot.replace(".png", "-overview.png"), "location.hash = ''")]
            for path, script in shots:  # the case view the self-test left open, then the overview
                if script:
                    b.call("Runtime.evaluate", session, expression=script)
                    b.call("Runtime.evaluate", session, awaitPromise=True,
                           expression="new Promise((done) => setTimeout(done, 500))")
                png = b.call("Page.captureScreenshot", session, format="png")["data"]
                with open(path, "wb") as f:
                    f.write(base64.b64decode(png))
        finally:
            b.close()
    print(text)
    print("screenshots:", os.path.abspath(screenshot), "and", os.path.abspath(screenshot.replace(".png", "-overview.png")))
    return 0 if text.startswith("SELFTEST PASS") else 1


if __name__ == "__main__":
    sys.exit(main(sys.argv[1], sys.argv[2]))
