#!/usr/bin/env python3
"""The replay server's safety and protocol, without a browser.

Usage: replay_server.py HEARTLOOP RUN_DIR

Starts `HEARTLOOP replay RUN_DIR --port 0` and checks: the page, /state and
a frame (PNG with its X-Replay-State) are served; a malformed body, an
unknown event, an out-of-range coordinate and an oversized body are refused
(400/413) and the server keeps serving; a foreign Host (DNS rebinding) is
refused (403); no file of the run folder or beyond is served (404); a second
server on the same port says so (exit 1); SIGTERM stops it with exit 0.
"""
import http.client
import json
import signal
import subprocess
import sys

from replay_harness import Checks, start_server


def request(port, method, path, body=None, host=None):
    connection = http.client.HTTPConnection("127.0.0.1", port, timeout=60)
    headers = {"Content-Type": "application/json"}
    if host:
        headers["Host"] = host
    connection.request(method, path, body=body, headers=headers)
    response = connection.getresponse()
    return response.status, dict(response.getheaders()), response.read()


def main():
    heartloop, run_dir = sys.argv[1:3]
    server, port = start_server(heartloop, run_dir)
    check = Checks()

    try:
        if port is None:
            return 1

        status, headers, body = request(port, "GET", "/")
        check(status == 200 and b'id="frame"' in body, "GET / serves the page")
        status, headers, body = request(port, "POST", "/frame", b'{"events": []}')
        check(status == 200 and body[:8] == b"\x89PNG\r\n\x1a\n", "POST /frame answers a PNG")
        state = json.loads(headers.get("X-Replay-State", "{}"))
        check(state.get("frame") == 0 and state.get("n_frames", 0) >= 2,
              "X-Replay-State names the frame and the number of states")
        status, headers, body = request(port, "GET", "/state")
        check(status == 200 and "timeline" in json.loads(body).get("widgets", {}),
              "GET /state has the widgets' rectangles")

        for body, what in [(b"not json", "a malformed body"),
                           (b'{"frames": []}', "a body without events"),
                           (b'{"events": [{"type": "explode"}]}', "an unknown event"),
                           (b'{"events": [{"type": "mouse_move", "x": 1e9, "y": 0}]}',
                            "an out-of-range coordinate"),
                           (b'{"events": [{"type": "key_down", "key": "' + b"k" * 100 + b'"}]}',
                            "an overlong key"),
                           (b'{"events": [{"type": "mouse_move", "x": 1, "y": 2, "z": 3}]}',
                            "an unknown entry of an event"),
                           (b'{"events": [{"type": "mouse_down", "x": 1, "y": 2, "button": 1.5}]}',
                            "a fractional button")]:
            status, _, answer = request(port, "POST", "/frame", body)
            check(status == 400 and b"bad request" in answer, "400 for " + what)
        status, _, _ = request(port, "POST", "/frame", b" " * (512 * 1024))
        check(status == 413, "413 for a body over 256 KiB")
        status, _, _ = request(port, "GET", "/state", host="attacker.example:80")
        check(status == 403, "403 for a foreign Host (DNS rebinding)")
        status, _, _ = request(port, "GET", "/state", host="localhost")
        check(status == 200, "200 for Host: localhost")
        for path in ["/scene.resolved.prm", "/vtu/mechanics_surface_0000.vtu",
                     "/../../etc/passwd", "/%2e%2e/%2e%2e/etc/passwd", "/index.html?x=../.."]:
            status, _, _ = request(port, "GET", path)
            check(status == 404, "404 for " + path)
        status, _, body = request(port, "POST", "/frame", b'{"events": []}')
        check(status == 200, "still serving after the refusals")
        second = subprocess.run([heartloop, "replay", run_dir, "--port", str(port)],
                                capture_output=True, text=True, timeout=60)
        check(second.returncode == 1 and
              f"cannot listen on 127.0.0.1:{port}" in second.stderr,
              "a second server on the same port: exit 1, a clear message")
    finally:
        server.send_signal(signal.SIGTERM)
        code = server.wait(timeout=30)
    check(code == 0, "SIGTERM stops the server with exit code 0")
    return check.exit_code()


if __name__ == "__main__":
    sys.exit(main())
