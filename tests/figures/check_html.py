#!/usr/bin/env python3
"""Loads HTML pages in headless Chromium over the DevTools protocol (--remote-debugging-pipe)
and fails on any console error, uncaught exception or failed resource load; also checks that
the given CSS selectors are present in the DOM.

  check_html.py [--expect-errors] PAGE.html [--selector CSS ...] [--text CSS=TEXT ...]
                [--screenshot FILE.png]

--expect-errors inverts the verdict: the negative control that proves errors are caught.
--screenshot saves what the browser drew of the page's first image (its box on the page, as
the page lays it out) as a PNG.
Run it without network (tools/isolated): the pages must need none.
"""

import argparse
import base64
import json
import os
import select
import shutil
import subprocess
import sys
import tempfile
import time

DEADLINE_S = 90


class Browser:
    def __init__(self):
        self.profile = tempfile.mkdtemp(prefix="uavcov-chromium-")
        to_browser_r, self.to_browser = os.pipe()
        self.from_browser, from_browser_w = os.pipe()
        exe = shutil.which("chromium") or shutil.which("chromium-browser")
        if exe is None:
            sys.exit("check_html: chromium not found (tools/setup.sh installs it)")
        # Chromium reads commands on fd 3 and writes replies on fd 4; the shell puts the pipes
        # there just before exec (a preexec dup2 could clobber subprocess's own pipe).
        self.proc = subprocess.Popen(
            ["sh", "-c", f'exec "$0" "$@" 3<&{to_browser_r} 4>&{from_browser_w}',
             exe, "--headless=new", "--disable-gpu", "--no-sandbox", "--no-first-run",
             "--no-default-browser-check", "--disable-extensions", "--remote-debugging-pipe",
             f"--user-data-dir={self.profile}", "about:blank"],
            pass_fds=(to_browser_r, from_browser_w),
            stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        os.close(to_browser_r)
        os.close(from_browser_w)
        self.buffer = b""
        self.next_id = 0
        self.events = []
        self.deadline = time.monotonic() + DEADLINE_S

    def close(self):
        try:
            self.send("Browser.close")
        except (OSError, TimeoutError, RuntimeError):
            pass
        try:
            self.proc.wait(timeout=20)
        except subprocess.TimeoutExpired:
            self.proc.kill()
            self.proc.wait()
        shutil.rmtree(self.profile, ignore_errors=True)

    def _read_message(self):
        while b"\0" not in self.buffer:
            left = self.deadline - time.monotonic()
            if left <= 0:
                raise TimeoutError("chromium did not answer in time")
            ready, _, _ = select.select([self.from_browser], [], [], left)
            if ready:
                chunk = os.read(self.from_browser, 1 << 16)
                if not chunk:
                    raise RuntimeError("chromium closed the pipe")
                self.buffer += chunk
        message, self.buffer = self.buffer.split(b"\0", 1)
        return json.loads(message)

    def send(self, method, params=None, session=None):
        """Sends a command and returns its result; events that arrive meanwhile are kept."""
        self.next_id += 1
        message = {"id": self.next_id, "method": method, "params": params or {}}
        if session:
            message["sessionId"] = session
        os.write(self.to_browser, json.dumps(message).encode() + b"\0")
        while True:
            reply = self._read_message()
            if reply.get("id") == self.next_id:
                if "error" in reply:
                    raise RuntimeError(f"{method}: {reply['error']}")
                return reply.get("result", {})
            if "method" in reply:
                self.events.append(reply)

    def wait_event(self, method, session):
        for i, e in enumerate(self.events):
            if e["method"] == method and e.get("sessionId") == session:
                return self.events.pop(i)
        while True:
            e = self._read_message()
            if e.get("method") == method and e.get("sessionId") == session:
                return e
            if "method" in e:
                self.events.append(e)


def problems_of(events):
    """Console errors, exceptions and failed loads among the collected events."""
    found = []
    for e in events:
        p = e.get("params", {})
        if e["method"] == "Runtime.consoleAPICalled" and p.get("type") in ("error", "assert"):
            found.append("console." + p["type"] + ": " +
                         " ".join(str(a.get("value", a.get("description", ""))) for a in p.get("args", [])))
        elif e["method"] == "Runtime.exceptionThrown":
            found.append("exception: " + p.get("exceptionDetails", {}).get("text", "?"))
        elif e["method"] == "Log.entryAdded" and p.get("entry", {}).get("level") == "error":
            entry = p["entry"]
            found.append(f"log ({entry.get('source')}): {entry.get('text')} {entry.get('url', '')}")
    return found


def screenshot_of_first_image(browser, session, path):
    """The page as drawn, clipped to the first <img> (scrolled into view); False without one."""
    box = browser.send("Runtime.evaluate", {
        "expression": "(() => { const e = document.querySelector('img'); if (!e) return null;"
                      " e.scrollIntoView(); const r = e.getBoundingClientRect();"
                      " return [r.x + window.scrollX, r.y + window.scrollY, r.width, r.height]; })()",
        "returnByValue": True}, session=session)["result"].get("value")
    if not box or box[2] < 1 or box[3] < 1:
        return False
    shot = browser.send("Page.captureScreenshot", {
        "format": "png", "captureBeyondViewport": True,
        "clip": {"x": box[0], "y": box[1], "width": box[2], "height": box[3], "scale": 1}},
        session=session)
    with open(path, "wb") as f:
        f.write(base64.b64decode(shot["data"]))
    return True


def check(page, selectors, texts, screenshot=None):
    browser = Browser()
    try:
        target = browser.send("Target.createTarget", {"url": "about:blank"})["targetId"]
        session = browser.send("Target.attachToTarget", {"targetId": target, "flatten": True})["sessionId"]
        for domain in ("Runtime", "Log", "Page"):
            browser.send(domain + ".enable", session=session)
        browser.send("Page.navigate", {"url": "file://" + os.path.abspath(page)}, session=session)
        browser.wait_event("Page.loadEventFired", session)
        # A round trip after the load event: events emitted during the load arrive before it.
        missing = []

        def text_of(css):
            # An image counts when it decoded; any other element by its text.
            return browser.send("Runtime.evaluate", {
                "expression": f"(() => {{ const e = document.querySelector({json.dumps(css)});"
                              f" if (!e) return null; if (e.tagName === 'IMG')"
                              f" return e.complete && e.naturalWidth > 0 ? 'image' : '';"
                              f" return e.textContent.trim(); }})()",
                "returnByValue": True}, session=session)["result"].get("value")

        for css in selectors:
            if not text_of(css):
                missing.append(f"no non-empty element (or decoded image) matches {css}")
        for css, want in texts:
            got = text_of(css)
            if got is None or want not in got:
                missing.append(f"{css} reads {got!r}, expected it to contain {want!r}")
        if screenshot and not screenshot_of_first_image(browser, session, screenshot):
            missing.append("no image on the page to take a screenshot of")
        return problems_of(browser.events), missing
    finally:
        browser.close()


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("page")
    parser.add_argument("--selector", action="append", default=[])
    parser.add_argument("--text", action="append", default=[], metavar="CSS=TEXT",
                        help="the element's text must contain TEXT")
    parser.add_argument("--expect-errors", action="store_true")
    parser.add_argument("--screenshot", metavar="FILE.png")
    args = parser.parse_args()
    texts = [tuple(t.split("=", 1)) for t in args.text]
    problems, missing = check(args.page, args.selector, texts, args.screenshot)
    for p in problems:
        print(f"{args.page}: {p}")
    for m in missing:
        print(f"{args.page}: {m}")
    if args.expect_errors:
        if not problems:
            print(f"{args.page}: expected console errors, saw none: the check is blind")
            return 1
        print(f"{args.page}: {len(problems)} error(s) detected, as expected")
        return 0
    if problems or missing:
        return 1
    print(f"{args.page}: loaded without console errors; found {', '.join(args.selector) or 'nothing to look for'}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
