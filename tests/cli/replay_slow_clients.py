#!/usr/bin/env python3
"""The replay server under slow clients (slowloris), local and bounded.

Usage: replay_slow_clients.py HEARTLOOP RUN_DIR

Starts `HEARTLOOP replay RUN_DIR --port 0` and checks, in about 20 s:
- 20 clients that send their headers one byte every 0.4 s do not hold up a
  normal request (answered within 2 s);
- connections past the bound (32) are refused at once with 503 and a message;
- the slow clients are answered 408 and closed once their request has taken
  10 s, and a connection that sends nothing is closed after 5 s idle;
- SIGTERM with 30 slow clients connected stops the server, exit 0, within 2 s.
Prints each figure it measures.
"""
import http.client
import signal
import socket
import sys

from replay_harness import Checks, start_server
import time

BOUND = 32


def normal_request(port):
    """Seconds to answer GET / and its status."""
    started = time.monotonic()
    connection = http.client.HTTPConnection("127.0.0.1", port, timeout=10)
    connection.request("GET", "/")
    response = connection.getresponse()
    response.read()
    connection.close()
    return time.monotonic() - started, response.status


class SlowClients:
    """Connections that send a request's headers one byte at a time."""

    def __init__(self, port, n):
        self.sockets = []
        self.answers = {}  # socket -> bytes answered so far
        for _ in range(n):
            s = socket.create_connection(("127.0.0.1", port), timeout=5)
            s.setblocking(False)
            self.sockets.append(s)
            self.answers[s] = b""
        self.pending = {s: b"GET /state HTTP/1.1\r\nHost: 127.0.0.1\r\n" +
                        b"X-Slow: " + b"x" * 1000 for s in self.sockets}

    def tick(self):
        """One byte more to every open connection; collect what came back."""
        for s in list(self.pending):
            try:
                chunk = s.recv(4096)
                if chunk:
                    self.answers[s] += chunk
                else:
                    del self.pending[s]  # closed by the server
                    continue
            except BlockingIOError:
                pass
            except OSError:
                del self.pending[s]
                continue
            try:
                s.send(self.pending[s][:1])
                self.pending[s] = self.pending[s][1:]
            except OSError:
                del self.pending[s]

    def open_count(self):
        return len(self.pending)

    def answered(self, status):
        return [s for s in self.sockets
                if self.answers[s].startswith(b"HTTP/1.1 %d" % status)]

    def close(self):
        for s in self.sockets:
            s.close()


def main():
    heartloop, run_dir = sys.argv[1:3]
    server, port = start_server(heartloop, run_dir)
    check = Checks()

    clients = []
    try:
        if port is None:
            return 1
        normal_request(port)  # the first answer builds the session

        slow = SlowClients(port, 20)
        clients.append(slow)
        idle = socket.create_connection(("127.0.0.1", port), timeout=10)
        for _ in range(5):
            slow.tick()
            time.sleep(0.4)
        seconds, status = normal_request(port)
        check(status == 200 and seconds < 2.0,
              f"a normal request beside 20 slow clients: {status} in {seconds:.3f} s")

        extra = SlowClients(port, 20)
        clients.append(extra)
        time.sleep(0.5)
        slow.tick()
        extra.tick()
        refused = extra.answered(503)
        texts = [extra.answers[s] for s in refused]
        check(len(refused) >= 20 + 20 + 1 - BOUND and
              all(b"too many connections (32 open)" in t for t in texts),
              f"past the bound of {BOUND}: {len(refused)} of 20 more refused "
              "at once with 503 and a message")

        # The slow requests reach the 10 s limit: 408, closed.
        started = time.monotonic()
        while slow.open_count() > 0 and time.monotonic() - started < 15:
            slow.tick()
            extra.tick()
            time.sleep(0.4)
        timed_out = slow.answered(408)
        check(slow.open_count() == 0 and len(timed_out) == 20 and
              b"came too slowly" in slow.answers[timed_out[0]],
              f"the 20 slow clients answered 408 and closed "
              f"{time.monotonic() - started + 2.4:.1f} s after they began")
        idle.settimeout(0.1)
        try:
            closed = idle.recv(1) == b""
        except socket.timeout:
            closed = False
        check(closed, "a connection that sent nothing is closed (idle)")
        idle.close()
        seconds, status = normal_request(port)
        check(status == 200, f"a normal request afterwards: {status} in {seconds:.3f} s")

        lingering = SlowClients(port, 30)
        clients.append(lingering)
        for _ in range(3):
            lingering.tick()
            time.sleep(0.4)
        started = time.monotonic()
        server.send_signal(signal.SIGTERM)
        code = None
        while code is None and time.monotonic() - started < 10:
            lingering.tick()
            code = server.poll()
            time.sleep(0.05)
        seconds = time.monotonic() - started
        check(code == 0 and seconds < 2.0,
              f"SIGTERM with 30 slow clients connected: exit {code} in {seconds:.2f} s")
    finally:
        for c in clients:
            c.close()
        if server.poll() is None:
            server.kill()
            server.wait()
    return check.exit_code()


if __name__ == "__main__":
    sys.exit(main())
