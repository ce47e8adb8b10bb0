#!/usr/bin/env python3
"""Frame rate of `heartloop replay` as a browser sees it (HTTP, keep-alive).

Usage: bench/replay_frame_rate.py HEARTLOOP RUN_DIR [--size WxH] [--frames N]

Starts the server on a free port and times N POST /frame requests (event
batch -> PNG) for each kind of interaction:
  hover   mouse moves over the controls (the interface changes, the 3D view
          is the cached one)
  orbit   a drag over the 3D view (the view is drawn again every frame,
          without supersampling while the mouse is down)
  play    the timeline playing (a new saved state every frame, supersampled)
Prints frames/s and the median and 90th-percentile time per frame.
"""
import argparse
import http.client
import json
import re
import statistics
import subprocess
import time


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("heartloop")
    parser.add_argument("run_dir")
    parser.add_argument("--size", default="800x600")
    parser.add_argument("--frames", type=int, default=60)
    args = parser.parse_args()
    width, height = (int(v) for v in args.size.split("x"))

    server = subprocess.Popen([args.heartloop, "replay", args.run_dir, "--port", "0",
                               "--size", args.size], stdout=subprocess.PIPE, text=True)
    try:
        port = int(re.search(r":(\d+)/", server.stdout.readline()).group(1))
        connection = http.client.HTTPConnection("127.0.0.1", port, timeout=120)

        def frame(events):
            connection.request("POST", "/frame", body=json.dumps({"events": events}),
                               headers={"Content-Type": "application/json"})
            response = connection.getresponse()
            body = response.read()
            assert response.status == 200, body
            return json.loads(response.getheader("X-Replay-State")), len(body)

        def timed(name, batches):
            times, sizes = [], []
            for events in batches:
                started = time.perf_counter()
                _, size = frame(events)
                times.append(time.perf_counter() - started)
                sizes.append(size)
            total = sum(times)
            print(f"| {name} | {len(times) / total:.1f} | {1e3 * statistics.median(times):.0f} | "
                  f"{1e3 * sorted(times)[int(0.9 * len(times))]:.0f} | {statistics.mean(sizes) / 1024:.0f} |")

        frame([])  # the first frame reads the first state
        n = args.frames
        cx, cy = int(0.66 * width), int(0.45 * height)
        print(f"replay {args.size}, {n} frames per case, HTTP keep-alive\n")
        print("| interaction | frames/s | median [ms] | 90 % [ms] | PNG [KiB] |")
        print("|---|---|---|---|---|")
        timed("hover (interface only)",
              [[{"type": "mouse_move", "x": 20 + i % 200, "y": 60 + i % 250}] for i in range(n)])
        frame([{"type": "mouse_move", "x": cx, "y": cy},
               {"type": "mouse_down", "x": cx, "y": cy, "button": 0}])
        timed("orbit (3D view redrawn)",
              [[{"type": "mouse_move", "x": cx + 3 * (i + 1), "y": cy}] for i in range(n)])
        frame([{"type": "mouse_up", "x": cx, "y": cy, "button": 0}])
        state, _ = frame([{"type": "key_down", "key": " "}, {"type": "key_up", "key": " "}])
        timed("play (a new state per frame)", [[] for _ in range(n)])
    finally:
        server.terminate()
        server.wait(timeout=30)


if __name__ == "__main__":
    main()
