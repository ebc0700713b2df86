#!/usr/bin/env python3
"""End-to-end benchmark of `glint serve` on loopback (docs/PERFORMANCE.md).

Starts the real server binary with --workers 1 and 2 (image cache off, so
every request renders), and measures, for 256^2, 512^2 and 1024^2 images of
bench/scenes/sphere-64x32-1light.json:
  - latency: sequential POST /v1/render on one keep-alive connection, median
    and p90, against the same scene rendered and encoded in-process
    (glint_bench's pipeline/sphere-64x32-1light/<size>, run in this same
    invocation): overhead = HTTP median / in-process median;
  - throughput: images/s with several concurrent keep-alive clients for a
    fixed time, 1 and 2 workers, and their ratio;
  - cache hits: GET /v1/render?preset=sphere with wrk (if installed), every
    request a hit against every request a miss (--cache-bytes 0);
  - where a request's time goes: the medians of its Server-Timing parts, the
    worker round trip (the rest of the server's total) and HTTP + client (the
    rest of the client's time).

Python 3 standard library only; 127.0.0.1 only; every wait bounded.

  python3 bench/http_bench.py --build build-perf [--seconds 5] [--requests 40]
"""
import argparse
import http.client
import json
import os
import re
import shutil
import statistics
import subprocess
import sys
import threading
import time
import urllib.request

from glint_process import SOURCE, Server

SCENE_FILE = os.path.join(SOURCE, "bench", "scenes", "sphere-64x32-1light.json")
SIZES = (256, 512, 1024)


_serial = iter(range(1, 1 << 62))
_serial_lock = threading.Lock()


def scene_body(size):
    """The scene at this size, made unique per call by a background red far
    below one 8-bit level (the same pixels): so neither the image cache nor
    single-flight (identical concurrent requests share one render) answers
    for the renderer."""
    with open(SCENE_FILE) as f:
        scene = json.load(f)
    scene["width"] = scene["height"] = size
    with _serial_lock:
        n = next(_serial)
    scene["background"] = [n * 1e-12, 0, 0, 1]
    return json.dumps(scene).encode()


def post(connection, body, timings=None):
    connection.request("POST", "/v1/render", body=body, headers={"Content-Type": "application/json"})
    response = connection.getresponse()
    data = response.read()
    if timings is not None:  # Server-Timing: parse;dur=0.020, queue;dur=0.055, ...
        for name, ms in re.findall(r"(\w+);dur=([\d.]+)", response.getheader("Server-Timing", "")):
            timings.setdefault(name, []).append(float(ms))
    return response.status, data


def wait_ready(port, body):
    """Until a render succeeds (the workers are up), at most 60 s."""
    deadline = time.monotonic() + 60
    while time.monotonic() < deadline:
        try:
            connection = http.client.HTTPConnection("127.0.0.1", port, timeout=30)
            status, _ = post(connection, body)
            connection.close()
            if status == 200:
                return
        except OSError:
            pass
        time.sleep(0.2)
    sys.exit("http_bench: the server never answered 200")


def latency(port, size, requests):
    connection = http.client.HTTPConnection("127.0.0.1", port, timeout=60)
    for _ in range(3):  # every worker's programs, meshes and framebuffer made
        post(connection, scene_body(size))
    times, timings = [], {}
    for _ in range(requests):
        body = scene_body(size)
        start = time.perf_counter()
        status, _ = post(connection, body, timings)
        times.append((time.perf_counter() - start) * 1000)
        if status != 200:
            sys.exit(f"http_bench: status {status}")
    connection.close()
    times.sort()
    breakdown = {name: statistics.median(values) for name, values in timings.items()}
    return statistics.median(times), times[int(0.9 * (len(times) - 1))], breakdown


def throughput(port, size, clients, seconds):
    counts, errors = [0] * clients, [0] * clients
    stop_at = time.monotonic() + seconds

    def client(i):
        connection = http.client.HTTPConnection("127.0.0.1", port, timeout=60)
        while time.monotonic() < stop_at:
            status, _ = post(connection, scene_body(size))
            if status == 200:
                counts[i] += 1
            else:
                errors[i] += 1
        connection.close()

    threads = [threading.Thread(target=client, args=(i,)) for i in range(clients)]
    start = time.monotonic()
    for t in threads:
        t.start()
    for t in threads:
        t.join(timeout=seconds + 120)
    elapsed = time.monotonic() - start
    return sum(counts) / elapsed, sum(errors)


def wrk(url, seconds, connections):
    """wrk's requests/s and median latency (ms) for GET url, or None without wrk."""
    if shutil.which("wrk") is None:
        return None
    output = subprocess.run(["wrk", "-t1", f"-c{connections}", f"-d{seconds:g}s", "--latency", url],
                            capture_output=True, text=True, timeout=seconds + 60, check=True).stdout
    rate = float(re.search(r"Requests/sec:\s+([\d.]+)", output).group(1))
    value, unit = re.search(r"50%\s+([\d.]+)(us|ms|s)", output).groups()
    median_ms = float(value) * {"us": 1e-3, "ms": 1, "s": 1e3}[unit]
    if re.search(r"Non-2xx or 3xx responses", output):
        sys.exit(f"http_bench: wrk saw errors:\n{output}")
    return rate, median_ms


def cache_hits(glint, seconds):
    """GET /v1/render?preset=sphere (512², its PNG) with wrk on one
    connection: every request a hit (the default cache, warmed) against
    every request a miss (--cache-bytes 0), 1 worker each, in one run."""
    rows = {}
    for name, args in (("hit", []), ("miss", ["--cache-bytes", "0"])):
        server = Server(glint, ["--workers", "1"] + args, "http_bench")
        try:
            server.wait_ready()
            url = f"http://127.0.0.1:{server.port}/v1/render?preset=sphere"
            with urllib.request.urlopen(url, timeout=60) as response:  # rendered, and cached where it may be
                response.read()
            rows[name] = wrk(url, seconds, 1)
        finally:
            server.stop()
    return rows


def in_process(bench):
    """Median render+readback+encode of the same scenes, from glint_bench."""
    # glint_bench keeps freed memory as a worker does (renderer/allocator.h),
    # so the baseline pays no page faults the worker avoids.
    output = subprocess.run(
        [bench, "--benchmark_filter=^pipeline/sphere-64x32-1light/", "--benchmark_format=json",
         "--benchmark_min_time=1"], capture_output=True, text=True, timeout=300, check=True).stdout
    results = {}
    for b in json.loads(output)["benchmarks"]:
        results[int(b["name"].split("/")[2])] = b["total_ms"]
    return results


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--build", default=os.path.join(SOURCE, "build-perf"), help="the CMake build folder")
    parser.add_argument("--seconds", type=float, default=5, help="throughput: seconds per measurement")
    parser.add_argument("--requests", type=int, default=40, help="latency: sequential requests per size")
    parser.add_argument("--clients", type=int, default=4, help="throughput: concurrent connections")
    parser.add_argument("--cache-only", action="store_true", help="only the cache hit against miss (wrk)")
    args = parser.parse_args()
    glint = os.path.join(args.build, "server", "glint")
    hits = cache_hits(glint, args.seconds)
    if hits["hit"] is None:
        print("cache hits: wrk is not installed (apt-get install -y wrk): not measured")
    else:
        (hit_rate, hit_ms), (miss_rate, miss_ms) = hits["hit"], hits["miss"]
        print("\n| GET /v1/render?preset=sphere, 1 connection | requests/s | median ms |")
        print("|---|---|---|")
        print(f"| cache hit | {hit_rate:.0f} | {hit_ms:.3f} |")
        print(f"| miss (--cache-bytes 0) | {miss_rate:.0f} | {miss_ms:.3f} |")
        print(f"| hit / miss | {hit_rate / miss_rate:.1f}x | {miss_ms / hit_ms:.1f}x faster |")
    if args.cache_only:
        return
    bench = os.path.join(args.build, "bench", "glint_bench")

    results, breakdowns = {}, {}
    for workers in (1, 2):
        server = Server(glint, ["--workers", str(workers), "--cache-bytes", "0", "--queue", "256"], "http_bench")
        try:
            wait_ready(server.port, scene_body(256))
            for size in SIZES:
                med, p90, breakdown = latency(server.port, size, args.requests)
                rate, errors = throughput(server.port, size, args.clients, args.seconds)
                results[(workers, size)] = (med, p90, rate, errors)
                if workers == 1:
                    breakdowns[size] = (med, breakdown)
                print(f"workers={workers} {size}^2: latency median {med:.2f} ms p90 {p90:.2f} ms, "
                      f"{rate:.1f} images/s ({errors} errors)", flush=True)
        finally:
            server.stop()
    local = in_process(bench)

    print("\n| size | in-process render+encode ms | HTTP latency ms (1 worker) | overhead | "
          "images/s, 1 worker | images/s, 2 workers | 2w / 1w |")
    print("|---|---|---|---|---|---|---|")
    for size in SIZES:
        med1, _, rate1, _ = results[(1, size)]
        _, _, rate2, _ = results[(2, size)]
        print(f"| {size}² | {local[size]:.2f} | {med1:.2f} | {med1 / local[size]:.2f} | "
              f"{rate1:.1f} | {rate2:.1f} | {rate2 / rate1:.2f} |")

    # Where a request's time goes (1 worker, medians of each Server-Timing
    # part; the rest of the server's total is the worker round trip: the job
    # and the PNG through the socketpair, and the wake-ups; the rest of the
    # client's time is HTTP on loopback and this client).
    print("\n| size | parse | queue | render + readback + encode | worker round trip | HTTP + client | client total |")
    print("|---|---|---|---|---|---|---|")
    for size in SIZES:
        wall, t = breakdowns[size]
        work = t["render"] + t["readback"] + t["encode"]
        trip = t["total"] - t["parse"] - t["queue"] - work
        print(f"| {size}² | {t['parse']:.3f} | {t['queue']:.3f} | {work:.3f} | {trip:.3f} | "
              f"{wall - t['total']:.3f} | {wall:.3f} |")


if __name__ == "__main__":
    main()
