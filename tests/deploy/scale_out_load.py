#!/usr/bin/env python3
"""Bounded render load through nginx, one replica SIGKILLed midway, and the checks.

Sends --requests POST /v1/render (small preset scenes, each one unique so that
every request is a real render, not a cache hit) from --concurrency clients on
keep-alive connections. When --kill-at of them have been answered, the replica
--kill-pid is SIGKILLed (its /metrics is read just before). nginx then skips
the dead replica for fail_timeout (--revisit-after) and tries it again: a
second wave of --second-wave requests, sent once that time is up, meets the
refused connection. Then it checks:

- every request got 200 and a valid PNG of the size asked for (chunk CRCs,
  IHDR, IDAT inflating to exactly height * (1 + width * bytes per pixel));
- every replica answered renders (its own /metrics counter, and nginx's access
  log, which also shows each retry: "$upstream_status" = "502, 200");
- with a kill, at least one request was retried on another replica (else the
  test did not test what it is for);
- it all finished within --time-limit seconds.

Prints the numbers and exits 0 on success, 1 on failure. Python stdlib only.
"""
import argparse
import http.client
import json
import os
import re
import signal
import struct
import sys
import threading
import time
import urllib.parse
import zlib
from pathlib import Path

PNG_SIGNATURE = b"\x89PNG\r\n\x1a\n"
# bytes per pixel by PNG colour type (8-bit), and the bit-depth multiplier
CHANNELS = {0: 1, 2: 3, 3: 1, 4: 2, 6: 4}
RENDER_COUNTER = re.compile(
    r'^glint_http_requests_total\{route="/v1/render",method="POST",status="(\d+)"\} (\d+)$', re.M)


def png_problem(body, width, height):
    """None if body is a complete PNG of width x height, else what is wrong."""
    if not body.startswith(PNG_SIGNATURE):
        return "no PNG signature"
    at, idat, ihdr, ended = len(PNG_SIGNATURE), [], None, False
    while at + 12 <= len(body):
        length, kind = struct.unpack(">I4s", body[at:at + 8])
        data = body[at + 8:at + 8 + length]
        crc_bytes = body[at + 8 + length:at + 12 + length]
        if len(data) != length or len(crc_bytes) != 4:
            return "truncated chunk %r" % kind
        if zlib.crc32(kind + data) != struct.unpack(">I", crc_bytes)[0]:
            return "bad CRC in chunk %r" % kind
        if kind == b"IHDR":
            ihdr = struct.unpack(">IIBBBBB", data)
        elif kind == b"IDAT":
            idat.append(data)
        elif kind == b"IEND":
            ended = True
            break
        at += 12 + length
    if ihdr is None or not ended:
        return "no IHDR or no IEND"
    w, h, depth, colour, _, _, interlace = ihdr
    if (w, h) != (width, height):
        return "image is %dx%d, asked for %dx%d" % (w, h, width, height)
    if colour not in CHANNELS or depth not in (8, 16) or interlace != 0:
        return "unexpected IHDR %r" % (ihdr,)
    try:
        pixels = zlib.decompress(b"".join(idat))
    except zlib.error as error:
        return "IDAT does not inflate: %s" % error
    expected = h * (1 + w * CHANNELS[colour] * depth // 8)
    if len(pixels) != expected:
        return "IDAT inflates to %d bytes, expected %d" % (len(pixels), expected)
    return None


def load_scenes(presets_dir, names):
    scenes = []
    for name in names:
        scene = json.loads((Path(presets_dir) / (name + ".json")).read_text())
        scene.pop("title", None)
        scene.pop("description", None)
        scenes.append((name, scene))
    return scenes


def render_counts(url, timeout=5):
    """{status: count} of POST /v1/render from a replica's /metrics."""
    parts = urllib.parse.urlsplit(url)
    connection = http.client.HTTPConnection(parts.hostname, parts.port, timeout=timeout)
    try:
        connection.request("GET", parts.path or "/metrics")
        response = connection.getresponse()
        text = response.read().decode()
        if response.status != 200:
            raise RuntimeError("%s answered %d" % (url, response.status))
    finally:
        connection.close()
    return {int(status): int(count) for status, count in RENDER_COUNTER.findall(text)}


class Load:
    def __init__(self, args):
        self.args = args
        parts = urllib.parse.urlsplit(args.url)
        self.host, self.port = parts.hostname, parts.port
        self.scenes = load_scenes(args.presets, args.preset)
        self.lock = threading.Lock()
        self.next_index = 0
        self.answered = 0
        self.failures = []  # (index, what went wrong)
        self.statuses = {}
        self.killed = threading.Event()
        self.victim_counts = None
        self.kill_time = None
        self.latencies = []
        self.total = args.requests
        self.second_wave_start = None

    def take(self):
        with self.lock:
            if self.next_index >= self.total:
                return None
            self.next_index += 1
            return self.next_index - 1

    def request(self, index):
        name, scene = self.scenes[index % len(self.scenes)]
        size = 48 + index % 17  # small, and a different size now and then
        body = dict(scene, width=size, height=size)
        # a unique background (a gray nobody will notice) makes every request a real render
        body["background"] = [0, 0, round(index / (self.args.requests + self.args.second_wave + 1), 6), 1]
        return name, size, json.dumps(body).encode()

    def client(self):
        connection = None
        while True:
            if time.monotonic() > self.deadline:
                return
            index = self.take()
            if index is None:
                break
            name, size, body = self.request(index)
            started = time.monotonic()
            problem = None
            try:
                if connection is None:
                    connection = http.client.HTTPConnection(self.host, self.port, timeout=self.args.request_timeout)
                connection.request("POST", "/v1/render", body,
                                   {"Content-Type": "application/json", "X-Request-Id": "scaleout-%d" % index})
                response = connection.getresponse()
                data = response.read()
                status = response.status
                if status != 200:
                    problem = "status %d: %s" % (status, " ".join(data[:200].decode(errors="replace").split()))
                elif response.getheader("Content-Type") != "image/png":
                    problem = "Content-Type %r" % response.getheader("Content-Type")
                else:
                    problem = png_problem(data, size, size)
                if response.getheader("Connection", "").lower() == "close":
                    connection.close()
                    connection = None
            except (OSError, http.client.HTTPException) as error:
                status = type(error).__name__
                problem = "%s: %s" % (type(error).__name__, error)
                if connection is not None:
                    connection.close()
                connection = None
            with self.lock:
                self.latencies.append(time.monotonic() - started)
                self.statuses[status] = self.statuses.get(status, 0) + 1
                self.answered += 1
                if problem:
                    self.failures.append((index, "%s (%s, %dx%d)" % (problem, name, size, size)))
                kill_now = (self.args.kill_pid and not self.killed.is_set() and
                            self.answered >= self.args.kill_at * self.args.requests)
                if kill_now:
                    self.killed.set()
            if kill_now:
                self.kill()
        if connection is not None:
            connection.close()

    def kill(self):
        try:
            self.victim_counts = render_counts(self.args.kill_metrics)
        except (OSError, RuntimeError, http.client.HTTPException) as error:
            print("scale-out: could not read the victim's metrics: %s" % error, file=sys.stderr)
        os.kill(self.args.kill_pid, signal.SIGKILL)
        self.kill_time = time.monotonic() - self.start
        print("scale-out: SIGKILL pid %d after %d of %d answers (%.2f s)" %
              (self.args.kill_pid, self.answered, self.args.requests, self.kill_time), flush=True)

    def wave(self):
        threads = [threading.Thread(target=self.client, daemon=True) for _ in range(self.args.concurrency)]
        for thread in threads:
            thread.start()
        for thread in threads:
            thread.join(max(0.0, self.deadline - time.monotonic()) + self.args.request_timeout + 1)

    def run(self):
        self.start = time.monotonic()
        self.deadline = self.start + self.args.time_limit
        self.wave()
        if self.killed.is_set() and self.args.second_wave:
            # nginx marked the dead replica failed at about the kill; once
            # fail_timeout is over it sends it one request again. nginx counts
            # in whole seconds (now - checked > fail_timeout): wait 1.2 s more.
            wait = self.start + self.kill_time + self.args.revisit_after + 1.2 - time.monotonic()
            time.sleep(max(0.0, min(wait, self.deadline - time.monotonic())))
            self.second_wave_start = time.monotonic() - self.start
            with self.lock:
                self.total += self.args.second_wave
            self.wave()
        self.elapsed = time.monotonic() - self.start


def check_body_limit(url, limit=4 << 20):
    """nginx answers a body over glint's --max-body itself, as problem+json."""
    parts = urllib.parse.urlsplit(url)
    connection = http.client.HTTPConnection(parts.hostname, parts.port, timeout=10)
    try:
        body = b'{"objects":[]' + b" " * limit + b"}"
        try:
            connection.request("POST", "/v1/render", body, {"Content-Type": "application/json"})
        except (BrokenPipeError, ConnectionResetError):
            pass  # nginx may answer and close before the whole body is sent
        response = connection.getresponse()
        data = response.read()
    finally:
        connection.close()
    if response.status != 413 or response.getheader("Content-Type") != "application/problem+json":
        return "a %d-byte body got %d %s" % (len(body), response.status, response.getheader("Content-Type"))
    if json.loads(data).get("code") != "body_too_large":
        return "the 413 body is %r" % data[:200]
    return None


def access_log_counts(path):
    """Per upstream address: attempts and 200s; and the retried requests."""
    attempts, served, retried = {}, {}, []
    pattern = re.compile(r'upstream="([^"]*)" ustatus="([^"]*)"')
    for line in Path(path).read_text().splitlines():
        if '"POST /v1/render' not in line:
            continue
        match = pattern.search(line)
        if not match or match.group(1) == "-":  # answered by nginx itself (413)
            continue
        # "a, b : c" separates tries with ", " and internal redirects with " : "
        addresses = re.split(r", | : ", match.group(1))
        statuses = re.split(r", | : ", match.group(2))
        for address, status in zip(addresses, statuses):
            attempts[address] = attempts.get(address, 0) + 1
            if status == "200":
                served[address] = served.get(address, 0) + 1
        if len(addresses) > 1:
            retried.append(match.group(1) + " -> " + match.group(2))
    return attempts, served, retried


def error_log_reasons(path):
    reasons = {}
    for line in Path(path).read_text().splitlines():
        for reason in ("Connection refused", "prematurely closed", "reset by peer", "timed out", "no live upstreams"):
            if reason in line:
                reasons[reason] = reasons.get(reason, 0) + 1
    return reasons


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--url", required=True, help="nginx, e.g. http://127.0.0.1:8080")
    parser.add_argument("--requests", type=int, default=300)
    parser.add_argument("--concurrency", type=int, default=8)
    parser.add_argument("--time-limit", type=float, default=60, help="seconds for the whole load")
    parser.add_argument("--request-timeout", type=float, default=40)
    parser.add_argument("--presets", required=True, help="the repository's presets/ folder")
    parser.add_argument("--preset", action="append", default=None)
    parser.add_argument("--kill-pid", type=int, default=0, help="the replica to SIGKILL midway")
    parser.add_argument("--kill-metrics", help="the victim's /metrics URL, read just before the kill")
    parser.add_argument("--kill-at", type=float, default=0.4, help="fraction of answers before the kill")
    parser.add_argument("--second-wave", type=int, default=0, help="requests sent after --revisit-after")
    parser.add_argument("--revisit-after", type=float, default=5, help="nginx's fail_timeout, seconds")
    parser.add_argument("--metrics", action="append", default=[], help="a surviving replica's /metrics URL")
    parser.add_argument("--access-log", help="nginx's access log (log_format glint)")
    parser.add_argument("--error-log", help="nginx's error log")
    args = parser.parse_args()
    args.preset = args.preset or ["sphere", "jewel-and-ball", "light-types", "attenuation", "two-sided-square"]

    load = Load(args)
    load.run()

    ok = True
    def fail(message):
        nonlocal ok
        ok = False
        print("scale-out: FAIL: " + message, flush=True)

    latencies = sorted(load.latencies)
    pct = lambda q: latencies[min(len(latencies) - 1, int(q * len(latencies)))] * 1000 if latencies else 0
    print("scale-out: %d requests answered of %d in %.2f s from %d clients; p50 %.1f ms, p99 %.1f ms, max %.1f ms"
          % (load.answered, load.total, load.elapsed, args.concurrency, pct(0.5), pct(0.99), pct(1.0)))
    if load.second_wave_start is not None:
        print("scale-out: second wave of %d requests at %.2f s (fail_timeout %.0f s after the kill)"
              % (args.second_wave, load.second_wave_start, args.revisit_after))
    print("scale-out: statuses %s" % json.dumps({str(k): v for k, v in sorted(load.statuses.items(), key=str)}))
    if load.answered != load.total:
        fail("%d of %d requests answered within %.0f s" % (load.answered, load.total, args.time_limit))
    for index, problem in load.failures[:10]:
        fail("request %d: %s" % (index, problem))
    if len(load.failures) > 10:
        fail("... and %d more failed requests" % (len(load.failures) - 10))
    if args.kill_pid and not load.killed.is_set():
        fail("the replica was never killed")

    problem = check_body_limit(args.url)
    print("scale-out: body over 4 MiB through nginx: %s" % (problem or "413 problem+json body_too_large"))
    if problem:
        fail(problem)

    per_replica = []
    if args.kill_metrics:
        counts = load.victim_counts or {}
        per_replica.append(("killed " + urllib.parse.urlsplit(args.kill_metrics).netloc, counts.get(200, 0)))
    for url in args.metrics:
        try:
            per_replica.append((urllib.parse.urlsplit(url).netloc, render_counts(url).get(200, 0)))
        except (OSError, RuntimeError, http.client.HTTPException) as error:
            fail("cannot read %s: %s" % (url, error))
    print("scale-out: renders answered 200 per replica (/metrics): " +
          ", ".join("%s %d" % (name, count) for name, count in per_replica))
    for name, count in per_replica:
        if count == 0:
            fail("replica %s served no renders" % name)
    if per_replica and sum(count for _, count in per_replica) < load.total:
        # the victim's counter is read just before the kill, so it may miss a few
        print("scale-out: note: the replicas count %d 200s for %d requests (the killed one's last few are uncounted)"
              % (sum(count for _, count in per_replica), load.total))

    if args.access_log:
        attempts, served, retried = access_log_counts(args.access_log)
        print("scale-out: nginx tries per replica: " + ", ".join("%s %d" % kv for kv in sorted(attempts.items())))
        print("scale-out: nginx 200s per replica: " + ", ".join("%s %d" % kv for kv in sorted(served.items())))
        print("scale-out: requests retried on another replica: %d" % len(retried))
        for line in retried[:5]:
            print("scale-out:   " + line)
        if len(served) < 1 + len(args.metrics):
            fail("nginx's log shows 200s from %d replicas, expected %d" % (len(served), 1 + len(args.metrics)))
        if args.kill_pid and not retried:
            fail("a replica was killed, yet nginx retried no request: the retry path went untested")
    if args.error_log:
        print("scale-out: nginx error log: %s" % json.dumps(error_log_reasons(args.error_log)))

    print("scale-out: %s" % ("ok" if ok else "FAILED"))
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
