"""What the replay server's tests share: a server on a free port, checks."""
import re
import subprocess


def start_server(heartloop, run_dir):
    """`heartloop replay RUN_DIR --port 0`: (process, port), port None if it
    did not print its address."""
    server = subprocess.Popen([heartloop, "replay", run_dir, "--port", "0"],
                              stdout=subprocess.PIPE, text=True)
    line = server.stdout.readline()
    match = re.match(r"^replay: http://127\.0\.0\.1:(\d+)/$", line.strip())
    if not match:
        print("FAIL the server did not print its address: " + repr(line))
        return server, None
    return server, int(match.group(1))


class Checks:
    """Prints each check; failures() tells whether any failed."""

    def __init__(self):
        self.failed = []

    def __call__(self, condition, what):
        print(("ok   " if condition else "FAIL ") + what)
        if not condition:
            self.failed.append(what)

    def exit_code(self):
        return 1 if self.failed else 0
