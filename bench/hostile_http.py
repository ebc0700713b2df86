#!/usr/bin/env python3
"""Hostile HTTP clients against `glint serve`, measured (issue 11).

Starts the server (GLINT_BIN, default build/server/glint) on a free loopback
port with its default limits, then for each case: the peak RSS of the server
tree (the server and its workers, from /proc) and /healthz latency while the
hostile clients run, and what the hostile clients got back.

Cases so far:
  slowloris   N connections (default 300) each sending one header byte every
              INTERVAL seconds (default 2) for DURATION seconds (default 20).

    python3 bench/hostile_http.py [--clients 300] [--interval 2] [--duration 20]

Prints one JSON object per case. Numbers are from one run on a shared machine:
quote them as measured, compare only within a run.
"""
import argparse
import json
import os
import socket
import statistics
import subprocess
import sys
import time
import urllib.request


def tree_pids(root):
    """The process and its descendants, from /proc."""
    children = {}
    for entry in os.listdir("/proc"):
        if not entry.isdigit():
            continue
        try:
            with open(f"/proc/{entry}/stat") as stat:
                fields = stat.read().rsplit(")", 1)[1].split()
            children.setdefault(int(fields[1]), []).append(int(entry))
        except OSError:
            continue
    pids, todo = [], [root]
    while todo:
        pid = todo.pop()
        pids.append(pid)
        todo.extend(children.get(pid, []))
    return pids


def tree_rss(root):
    total = 0
    for pid in tree_pids(root):
        try:
            with open(f"/proc/{pid}/status") as status:
                for line in status:
                    if line.startswith("VmRSS:"):
                        total += int(line.split()[1]) * 1024
        except OSError:
            pass
    return total


def healthz_ms(port, timeout=6.0):
    start = time.perf_counter()
    try:
        with urllib.request.urlopen(f"http://127.0.0.1:{port}/healthz", timeout=timeout) as response:
            response.read()
            ok = response.status == 200
    except Exception:
        ok = False
    return (time.perf_counter() - start) * 1000, ok


def start_server(binary, extra):
    process = subprocess.Popen([binary, "serve", "--host", "127.0.0.1", "--port", "0", *extra],
                               stdout=subprocess.PIPE, stderr=subprocess.DEVNULL, text=True)
    line = process.stdout.readline()
    port = int(line.split("http://127.0.0.1:")[1].split()[0])
    for _ in range(600):
        try:
            with urllib.request.urlopen(f"http://127.0.0.1:{port}/readyz", timeout=2) as response:
                if response.status == 200:
                    break
        except Exception:
            time.sleep(0.1)
    return process, port


def percentile(values, fraction):
    ordered = sorted(values)
    return ordered[min(len(ordered) - 1, int(fraction * len(ordered)))]


def slowloris(port, server_pid, clients, interval, duration):
    head = b"GET /healthz HTTP/1.1\r\nHost: 127.0.0.1\r\nX-Slow: " + b"a" * 4096
    rss_before = tree_rss(server_pid)
    sockets = []
    for _ in range(clients):
        sock = socket.create_connection(("127.0.0.1", port))
        sock.setblocking(False)
        sockets.append(sock)
    latencies, failures, peak = [], 0, rss_before
    sent, next_byte, until = 0, time.monotonic(), time.monotonic() + duration
    while time.monotonic() < until:
        if time.monotonic() >= next_byte:
            for sock in sockets:
                try:
                    sock.send(head[sent:sent + 1])
                except OSError:
                    pass
            sent += 1
            next_byte += interval
        ms, ok = healthz_ms(port)
        latencies.append(ms)
        failures += not ok
        peak = max(peak, tree_rss(server_pid))
        time.sleep(0.05)
    # What the slow clients got: 408 request_timeout once the head deadline passed.
    answers = {}
    for sock in sockets:
        sock.setblocking(True)
        sock.settimeout(15)
        try:
            data = sock.recv(200)
            status = data[9:12].decode() if data.startswith(b"HTTP/1.1 ") else ("closed" if not data else "other")
        except OSError as error:
            status = type(error).__name__
        answers[status] = answers.get(status, 0) + 1
        sock.close()
    return {
        "case": "slowloris", "clients": clients, "byte_interval_s": interval, "duration_s": duration,
        "healthz_requests": len(latencies), "healthz_failures": failures,
        "healthz_ms_median": round(statistics.median(latencies), 2),
        "healthz_ms_p99": round(percentile(latencies, 0.99), 2),
        "healthz_ms_max": round(max(latencies), 2),
        "rss_before_mib": round(rss_before / 2**20, 1), "rss_peak_mib": round(peak / 2**20, 1),
        "slow_clients_got": answers,
    }


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--clients", type=int, default=300)
    parser.add_argument("--interval", type=float, default=2.0)
    parser.add_argument("--duration", type=float, default=20.0)
    parser.add_argument("server_args", nargs="*", help="extra glint serve flags (after --)")
    args = parser.parse_args()
    binary = os.environ.get("GLINT_BIN", os.path.join(os.path.dirname(__file__), "..", "build", "server", "glint"))
    process, port = start_server(binary, args.server_args)
    try:
        print(json.dumps(slowloris(port, process.pid, args.clients, args.interval, args.duration)))
    finally:
        process.terminate()
        process.wait(timeout=60)
    return 0


if __name__ == "__main__":
    sys.exit(main())
