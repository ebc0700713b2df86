"""`glint serve` as a child process, and the memory of its process tree.

Shared by the benchmark scripts in bench/ (hostile.py, http_bench.py,
compare_memory.py). Python 3 standard library only; 127.0.0.1 only; every
wait bounded.
"""
import os
import re
import subprocess
import sys
import threading
import time
import urllib.request

SOURCE = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
HOST = "127.0.0.1"
MIB = 1 << 20


class Server:
    """`glint serve` on a free loopback port (its stdout read for the port,
    then drained), stopped with SIGTERM, killed if it does not exit."""

    def __init__(self, glint, args=(), name="bench"):
        self.process = subprocess.Popen(
            [glint, "serve", "--host", HOST, "--port", "0"] + list(args),
            stdout=subprocess.PIPE, stderr=subprocess.DEVNULL, text=True)
        self.pid = self.process.pid
        self.port = None
        deadline = time.monotonic() + 30
        while time.monotonic() < deadline and self.port is None:
            line = self.process.stdout.readline()
            if not line:
                break
            match = re.search(r"listening on http://127\.0\.0\.1:(\d+)", line)
            if match:
                self.port = int(match.group(1))
        if self.port is None:
            self.stop()
            sys.exit(f"{name}: glint serve did not report its port")
        threading.Thread(target=self.process.stdout.read, daemon=True).start()

    def wait_ready(self, seconds=30):
        """Until /readyz answers 200 (every worker up); False at the deadline."""
        deadline = time.monotonic() + seconds
        while time.monotonic() < deadline:
            try:
                with urllib.request.urlopen(f"http://{HOST}:{self.port}/readyz", timeout=5) as response:
                    if response.status == 200:
                        return True
            except OSError:
                pass
            time.sleep(0.1)
        return False

    def alive(self):
        return self.process.poll() is None

    def stop(self):
        self.process.terminate()
        try:
            self.process.wait(timeout=20)
        except subprocess.TimeoutExpired:
            self.process.kill()
            self.process.wait(timeout=5)


def rss(pid):
    """VmRSS of one process in bytes (0 once it is gone)."""
    try:
        with open(f"/proc/{pid}/status") as f:
            for line in f:
                if line.startswith("VmRSS:"):
                    return int(line.split()[1]) * 1024
    except OSError:
        pass
    return 0


def descendants(root):
    """Every process under root (its render workers, theirs), from /proc."""
    children = {}
    for entry in os.listdir("/proc"):
        if not entry.isdigit():
            continue
        try:
            with open(f"/proc/{entry}/stat") as f:
                parent = int(f.read().rsplit(")", 1)[1].split()[1])
            children.setdefault(parent, []).append(int(entry))
        except (OSError, IndexError, ValueError):
            pass
    found, todo = [], list(children.get(root, []))
    while todo:
        pid = todo.pop()
        found.append(pid)
        todo.extend(children.get(pid, []))
    return found


def tree_rss(root):
    """Sum of VmRSS (bytes) over root and its descendants."""
    return rss(root) + sum(rss(pid) for pid in descendants(root))


def write_generated(path, name, text):
    """Replaces what stands between the `<!-- BEGIN GENERATED: name -->` and
    `<!-- END GENERATED: name -->` markers of `path` with `text`, headed by
    the machine it was measured on and the date."""
    begin, end = f"<!-- BEGIN GENERATED: {name} -->", f"<!-- END GENERATED: {name} -->"
    with open(path) as f:
        document = f.read()
    head, rest = document.split(begin, 1)
    _, tail = rest.split(end, 1)
    cpu = next((line.split(":", 1)[1].strip() for line in open("/proc/cpuinfo") if line.startswith("model name")), "?")
    machine = (f"Machine: {os.cpu_count()} CPUs ({cpu}), load average {os.getloadavg()[0]:.1f} at the end of the "
               f"run; {time.strftime('%Y-%m-%d %H:%M %Z')}.")
    with open(path, "w") as f:
        f.write(head + begin + "\n" + machine + "\n\n" + text.strip() + "\n" + end + tail)
