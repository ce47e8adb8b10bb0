#!/usr/bin/env python3
"""Browser test of the `heartloop replay` web server.

Usage: replay_browser_test.py HEARTLOOP RUN_DIR ARTIFACT_DIR

Starts `HEARTLOOP replay RUN_DIR --port 0`, opens its page in headless
Chromium and drives it through the Chrome DevTools Protocol (CDP) with
synthetic mouse events, like a user would:

  1. load the page and wait for the first server-rendered frame;
  2. drag the timeline slider to about 60 % and check that the frame index
     in the image's `data-state` changes and the picture changes;
  3. click a different field radio button and check that the field in
     `data-state` changes and the picture changes.

The widget rectangles come from GET /state. "The picture changes" means the
PNG screenshots of the frame image differ byte for byte. The screenshots are
kept in ARTIFACT_DIR as replay_initial.png, replay_slider.png and
replay_field.png. Exit status 0 on success, 1 on failure (the reason goes to
stderr as "browser: FAILED: ...").

Only the Python standard library is used; the CDP websocket client below is a
minimal RFC 6455 client.
"""

import base64
import json
import os
import re
import signal
import socket
import subprocess
import sys
import tempfile
import time
import urllib.parse
import urllib.request

CHROMIUM = os.environ.get("CHROMIUM", "/usr/bin/chromium")
TOTAL_TIMEOUT_S = 240  # the whole test; a backstop against any hang
START_TIMEOUT_S = 60   # server URL line, DevTools line, first frame
CHANGE_TIMEOUT_S = 30  # a frame reacting to an interaction


class TestFailure(Exception):
    """A check failed; the message says which and why."""


class WebSocket:
    """Minimal websocket client (RFC 6455): text messages, client-side masking."""

    def __init__(self, url, timeout=30):
        """Connect to a ws://host:port/path URL and do the opening handshake."""
        parts = urllib.parse.urlsplit(url)
        self.sock = socket.create_connection((parts.hostname, parts.port or 80), timeout=timeout)
        key = base64.b64encode(os.urandom(16)).decode()
        request = (f"GET {parts.path or '/'} HTTP/1.1\r\n"
                   f"Host: {parts.hostname}:{parts.port}\r\n"
                   "Upgrade: websocket\r\nConnection: Upgrade\r\n"
                   f"Sec-WebSocket-Key: {key}\r\nSec-WebSocket-Version: 13\r\n\r\n")
        self.sock.sendall(request.encode())
        self.buffer = b""
        while b"\r\n\r\n" not in self.buffer:
            self.buffer += self._recv_some()
        header, self.buffer = self.buffer.split(b"\r\n\r\n", 1)
        status_line = header.split(b"\r\n", 1)[0].decode(errors="replace")
        if status_line.split()[1:2] != ["101"]:
            raise TestFailure(f"websocket handshake with {url} refused: {status_line}")

    def _recv_some(self):
        """Read whatever the socket has (at least one byte)."""
        data = self.sock.recv(65536)
        if not data:
            raise TestFailure("websocket connection closed by the browser")
        return data

    def _recv_exact(self, n):
        """Read exactly n bytes."""
        while len(self.buffer) < n:
            self.buffer += self._recv_some()
        data, self.buffer = self.buffer[:n], self.buffer[n:]
        return data

    def _send_frame(self, opcode, payload):
        """Send one final (FIN) frame, masked as clients must."""
        header = bytes([0x80 | opcode])
        n = len(payload)
        if n < 126:
            header += bytes([0x80 | n])
        elif n < 1 << 16:
            header += bytes([0x80 | 126]) + n.to_bytes(2, "big")
        else:
            header += bytes([0x80 | 127]) + n.to_bytes(8, "big")
        mask = os.urandom(4)
        masked = bytes(b ^ mask[i % 4] for i, b in enumerate(payload))
        self.sock.sendall(header + mask + masked)

    def _recv_frame(self):
        """Read one frame; return (fin, opcode, payload)."""
        b0, b1 = self._recv_exact(2)
        n = b1 & 0x7F
        if n == 126:
            n = int.from_bytes(self._recv_exact(2), "big")
        elif n == 127:
            n = int.from_bytes(self._recv_exact(8), "big")
        mask = self._recv_exact(4) if b1 & 0x80 else None
        payload = self._recv_exact(n)
        if mask:
            payload = bytes(b ^ mask[i % 4] for i, b in enumerate(payload))
        return bool(b0 & 0x80), b0 & 0x0F, payload

    def send_text(self, text):
        """Send one text message."""
        self._send_frame(0x1, text.encode())

    def recv_text(self):
        """Return the next data message as text, answering pings on the way."""
        parts = []
        while True:
            fin, opcode, payload = self._recv_frame()
            if opcode == 0x8:  # close
                self._send_frame(0x8, payload[:2])
                raise TestFailure("websocket closed by the browser")
            if opcode == 0x9:  # ping
                self._send_frame(0xA, payload)
                continue
            if opcode == 0xA:  # pong
                continue
            parts.append(payload)  # text (1), binary (2) or continuation (0)
            if fin:
                return b"".join(parts).decode()

    def close(self):
        """Close the connection without waiting for the browser's answer."""
        try:
            self._send_frame(0x8, (1000).to_bytes(2, "big"))
        except OSError:
            pass
        self.sock.close()


class DevTools:
    """Chrome DevTools Protocol session on one page target."""

    def __init__(self, ws_url):
        """Connect to the page target's webSocketDebuggerUrl."""
        self.ws = WebSocket(ws_url)
        self.next_id = 0

    def call(self, method, **params):
        """Send a command and return its result; events in between are ignored."""
        self.next_id += 1
        self.ws.send_text(json.dumps({"id": self.next_id, "method": method, "params": params}))
        while True:
            message = json.loads(self.ws.recv_text())
            if message.get("id") == self.next_id:
                if "error" in message:
                    raise TestFailure(f"CDP {method} failed: {message['error']}")
                return message.get("result", {})

    def evaluate(self, expression):
        """Evaluate a JavaScript expression in the page and return its value."""
        result = self.call("Runtime.evaluate", expression=expression, returnByValue=True)
        if "exceptionDetails" in result:
            raise TestFailure(f"JavaScript {expression!r} threw: {result['exceptionDetails']}")
        return result["result"].get("value")

    def mouse(self, kind, x, y, pressed=False, button="left"):
        """Dispatch one mouse event at page CSS pixel (x, y) with the left (or right) button."""
        mask = {"left": 1, "right": 2}[button]
        params = {"type": kind, "x": x, "y": y, "buttons": mask if pressed else 0}
        if kind in ("mousePressed", "mouseReleased"):
            params.update(button=button, clickCount=1)
        elif pressed:
            params["button"] = button
        self.call("Input.dispatchMouseEvent", **params)

    def screenshot(self, clip):
        """Return a PNG screenshot (bytes) of the page area clip = {x, y, width, height}."""
        result = self.call("Page.captureScreenshot", format="png", clip=dict(clip, scale=1))
        return base64.b64decode(result["data"])


def wait_for_line(path, pattern, process, what, timeout):
    """Poll a log file until a line matches pattern; return the match."""
    deadline = time.monotonic() + timeout
    while time.monotonic() < deadline:
        with open(path, errors="replace") as f:
            match = re.search(pattern, f.read(), re.MULTILINE)
        if match:
            return match
        if process.poll() is not None:
            raise TestFailure(f"{what} exited with code {process.returncode} before printing "
                              f"the expected line; its output:\n{tail(path)}")
        time.sleep(0.1)
    raise TestFailure(f"{what} did not print the expected line within {timeout} s; "
                      f"its output:\n{tail(path)}")


def tail(path, lines=20):
    """The last lines of a log file, for failure messages."""
    with open(path, errors="replace") as f:
        return "".join(f.readlines()[-lines:])


def get_json(url, timeout=10):
    """GET a URL and decode its JSON body."""
    with urllib.request.urlopen(url, timeout=timeout) as response:
        return json.loads(response.read())


def find_page_target(devtools_port):
    """Return the webSocketDebuggerUrl of the browser's first page target."""
    deadline = time.monotonic() + START_TIMEOUT_S
    while time.monotonic() < deadline:
        for target in get_json(f"http://127.0.0.1:{devtools_port}/json/list"):
            if target.get("type") == "page" and "webSocketDebuggerUrl" in target:
                return target["webSocketDebuggerUrl"]
        time.sleep(0.2)
    raise TestFailure("chromium has no page target in /json/list")


def frame_status(cdp):
    """Return (count, state) from the frame image's dataset; (0, None) before a frame."""
    value = cdp.evaluate("(() => { const img = document.getElementById('frame');"
                         " return img ? [img.dataset.count || '0', img.dataset.state || ''] : null; })()")
    if not value or not value[1]:
        return 0, None
    return int(value[0]), json.loads(value[1])


def wait_for_frame(cdp, condition, description, timeout, settle=True):
    """Poll until condition(count, state) holds (and, if settle, no new frame came for 0.5 s).

    Waiting for the frames to settle makes the screenshot show the final
    frame of an interaction, not one in between. Returns (count, state).
    """
    deadline = time.monotonic() + timeout
    last = None
    last_change = time.monotonic()
    while time.monotonic() < deadline:
        count, state = frame_status(cdp)
        if (count, state) != last:
            last, last_change = (count, state), time.monotonic()
        if state is not None and condition(count, state) and (
                not settle or time.monotonic() - last_change >= 0.5):
            return count, state
        time.sleep(0.1)
    raise TestFailure(f"{description} (waited {timeout} s; last data-count={last[0] if last else None}, "
                      f"data-state={last[1] if last else None})")


class FrameGeometry:
    """Maps frame pixels to page CSS pixels using the image's layout box."""

    def __init__(self, cdp):
        """Read the image's bounding box and natural size from the page."""
        box = cdp.evaluate("(() => { const img = document.getElementById('frame');"
                           " const r = img.getBoundingClientRect();"
                           " return [r.left, r.top, r.width, r.height, img.naturalWidth, img.naturalHeight]; })()")
        self.left, self.top, self.width, self.height, natural_w, natural_h = box
        if not (natural_w and natural_h and self.width and self.height):
            raise TestFailure(f"frame image has no size (box and natural size {box})")
        self.scale_x = self.width / natural_w
        self.scale_y = self.height / natural_h

    def clip(self):
        """The image's area for Page.captureScreenshot."""
        return {"x": self.left, "y": self.top, "width": self.width, "height": self.height}

    def point(self, fx, fy):
        """Page CSS pixel of frame pixel (fx, fy)."""
        return self.left + fx * self.scale_x, self.top + fy * self.scale_y


def widget(widgets, name):
    """Return the [x, y, w, h] rectangle of a widget, failing clearly if it is missing."""
    if name not in widgets:
        raise TestFailure(f"/state has no widget {name!r}; widgets: {sorted(widgets)}")
    return widgets[name]


def click(cdp, geometry, rect):
    """Click the left button at the centre of a widget rectangle (frame pixels)."""
    x, y = geometry.point(rect[0] + rect[2] / 2, rect[1] + rect[3] / 2)
    cdp.mouse("mouseMoved", x, y)
    cdp.mouse("mousePressed", x, y, pressed=True)
    cdp.mouse("mouseReleased", x, y)


def pause_if_playing(cdp, geometry, server_url, count, state):
    """If the replay plays on its own, press "play" so that the frame stands still."""
    if not state.get("playing"):
        return count, state
    click(cdp, geometry, widget(get_json(server_url + "state")["widgets"], "play"))
    return wait_for_frame(cdp, lambda c, s: c > count and not s.get("playing"),
                          "clicking 'play' did not pause the playing replay", CHANGE_TIMEOUT_S)


def move_slider(cdp, geometry, widgets, count, state):
    """Drag the timeline from its left end to about 60 % and wait for the new frame."""
    x, y, w, h = widget(widgets, "timeline")
    n_frames = state["n_frames"]
    fraction = 0.6
    if n_frames > 1 and abs(state["frame"] / (n_frames - 1) - fraction) < 0.15:
        fraction = 0.2  # the replay already stands near 60 %
    start = geometry.point(x + 3, y + h / 2)
    end_x = x + fraction * w
    cdp.mouse("mouseMoved", *start)
    cdp.mouse("mousePressed", *start, pressed=True)
    steps = 6
    for i in range(1, steps + 1):
        cdp.mouse("mouseMoved", *geometry.point(x + 3 + (end_x - x - 3) * i / steps, y + h / 2),
                  pressed=True)
        time.sleep(0.05)
    cdp.mouse("mouseReleased", *geometry.point(end_x, y + h / 2))
    # "Proportionally": within 0.75 of a state for rounding and the knob's width
    # (the neighbouring states are off by 1 or more).
    expected = fraction * (n_frames - 1)
    tolerance = 0.75
    return wait_for_frame(
        cdp, lambda c, s: c > count and s["frame"] != state["frame"]
        and abs(s["frame"] - expected) <= tolerance,
        f"dragging the timeline from its left end to {fraction:.0%} did not move the frame from "
        f"{state['frame']} to about {expected:.0f} (if it moved a little and stopped, the browser "
        "may have started a native drag of the image: the page should preventDefault mousedown)",
        CHANGE_TIMEOUT_S)


def switch_field(cdp, geometry, widgets, count, state):
    """Click a field radio button other than the current field; wait for the new frame."""
    fields = [name.split(":", 1)[1] for name in widgets if name.startswith("field:")]
    others = [f for f in fields if f != state["field"]]
    if not others:
        raise TestFailure(f"no field to switch to from {state['field']!r}; widgets: {sorted(widgets)}")
    target = "displacement" if "displacement" in others else others[0]
    click(cdp, geometry, widget(widgets, "field:" + target))
    count, new_state = wait_for_frame(
        cdp, lambda c, s: c > count and s["field"] == target,
        f"clicking 'field:{target}' did not switch the field from {state['field']!r}",
        CHANGE_TIMEOUT_S)
    return target, count, new_state


def pan_with_right_drag(cdp, geometry, widgets, count, state):
    """Right-drag over the 3D view (right of the controls, above the timeline): the camera pans."""
    x, y, w, h = widget(widgets, "timeline")
    start = (x + 0.5 * w, 0.5 * y)
    cdp.mouse("mouseMoved", *geometry.point(*start))
    cdp.mouse("mousePressed", *geometry.point(*start), pressed=True, button="right")
    for i in range(1, 7):
        cdp.mouse("mouseMoved", *geometry.point(start[0] + 8 * i, start[1] + 4 * i),
                  pressed=True, button="right")
        time.sleep(0.05)
    cdp.mouse("mouseReleased", *geometry.point(start[0] + 48, start[1] + 24), button="right")
    return wait_for_frame(
        cdp, lambda c, s: c > count and s["camera"]["pan"] != state["camera"]["pan"]
        and s["camera"]["azimuth"] == state["camera"]["azimuth"],
        "a right-drag over the 3D view did not pan the camera (or it orbited: the page must "
        "map the browser's buttons 0 left, 1 middle, 2 right to ImGui's 0 left, 1 right, 2 middle)",
        CHANGE_TIMEOUT_S)


def run_checks(server_url, devtools_port, shots):
    """Drive the page; store screenshots in shots as they are taken."""
    cdp = DevTools(find_page_target(devtools_port))
    try:
        cdp.call("Page.enable")
        cdp.call("Page.navigate", url=server_url)
        count, s0 = wait_for_frame(cdp, lambda c, s: c >= 1, f"the page at {server_url} showed no frame",
                                   START_TIMEOUT_S, settle=False)  # a playing replay never settles
        geometry = FrameGeometry(cdp)
        count, s0 = pause_if_playing(cdp, geometry, server_url, count, s0)
        widgets = get_json(server_url + "state")["widgets"]
        shots["replay_initial.png"] = cdp.screenshot(geometry.clip())

        count, s1 = move_slider(cdp, geometry, widgets, count, s0)
        shots["replay_slider.png"] = cdp.screenshot(geometry.clip())
        if shots["replay_slider.png"] == shots["replay_initial.png"]:
            raise TestFailure(f"frame {s0['frame']} -> {s1['frame']} but the picture did not change")
        print(f"browser: slider moved frame {s0['frame']} -> {s1['frame']}")

        widgets = get_json(server_url + "state")["widgets"]
        target, count, s2 = switch_field(cdp, geometry, widgets, count, s1)
        shots["replay_field.png"] = cdp.screenshot(geometry.clip())
        if shots["replay_field.png"] == shots["replay_slider.png"]:
            raise TestFailure(f"field {s1['field']} -> {target} but the picture did not change")
        print(f"browser: field {s1['field']} -> {s2['field']}")

        count, s3 = pan_with_right_drag(cdp, geometry, widgets, count, s2)
        print(f"browser: right drag panned the camera to {s3['camera']['pan']}")
    finally:
        cdp.ws.close()


def stop(process, name, group=False):
    """SIGTERM a process (or its process group), SIGKILL after 10 s; return its exit code."""
    if process is None:
        return None
    if process.poll() is None:
        try:
            if group:
                os.killpg(process.pid, signal.SIGTERM)
            else:
                process.terminate()
            return process.wait(timeout=10)
        except subprocess.TimeoutExpired:
            print(f"browser: {name} ignored SIGTERM, killing it", file=sys.stderr)
        except ProcessLookupError:
            pass
        try:
            if group:
                os.killpg(process.pid, signal.SIGKILL)
            else:
                process.kill()
        except ProcessLookupError:
            pass
    return process.wait()


def on_alarm(signum, frame):
    """Turn the overall timeout into a test failure."""
    raise TestFailure(f"overall timeout of {TOTAL_TIMEOUT_S} s exceeded")


def main():
    """Run the test; return the exit status."""
    if len(sys.argv) != 4:
        print(__doc__.split("\n\n")[1], file=sys.stderr)
        return 2
    heartloop, run_dir, artifact_dir = sys.argv[1:]
    os.makedirs(artifact_dir, exist_ok=True)
    signal.signal(signal.SIGALRM, on_alarm)
    signal.alarm(TOTAL_TIMEOUT_S)

    shots = {}
    server = browser = None
    failure = None
    with tempfile.TemporaryDirectory(prefix="replay_browser_", ignore_cleanup_errors=True) as tmp:
        server_log = os.path.join(tmp, "server.log")
        browser_log = os.path.join(tmp, "chromium.log")
        try:
            with open(server_log, "w") as log:
                server = subprocess.Popen([heartloop, "replay", run_dir, "--port", "0"],
                                          stdout=log, stderr=subprocess.STDOUT)
            url = wait_for_line(server_log, r"^replay: (http://127\.0\.0\.1:\d+/)\s*$", server,
                                "the replay server", START_TIMEOUT_S).group(1)

            with open(browser_log, "w") as log:
                browser = subprocess.Popen(
                    [CHROMIUM, "--headless=new", "--no-sandbox", "--disable-gpu",
                     "--remote-debugging-port=0", "--user-data-dir=" + os.path.join(tmp, "profile"),
                     "--window-size=1000,800", "--force-device-scale-factor=1", "about:blank"],
                    stdout=log, stderr=subprocess.STDOUT, start_new_session=True)
            devtools_port = int(wait_for_line(browser_log, r"DevTools listening on ws://[^:]+:(\d+)/",
                                              browser, "chromium", START_TIMEOUT_S).group(1))

            run_checks(url, devtools_port, shots)
        except Exception as error:  # any failure: report it, still save the screenshots
            failure = str(error) if isinstance(error, TestFailure) else f"{type(error).__name__}: {error}"
        finally:
            signal.alarm(0)
            stop(browser, "chromium", group=True)
            server_status = stop(server, "the replay server")
        if failure is None and server_status != 0:
            failure = (f"the replay server exited with code {server_status} after SIGTERM "
                       f"(expected 0); its output:\n{tail(server_log)}")

    for name, data in shots.items():
        with open(os.path.join(artifact_dir, name), "wb") as f:
            f.write(data)
    print(f"browser: screenshots in {artifact_dir}: {', '.join(shots) or 'none'}")
    if failure:
        print(f"browser: FAILED: {failure}", file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
