#!/usr/bin/env python3
"""End-to-end benchmark of `glint serve` on loopback (docs/PERFORMANCE.md, issue 13).

Three scenes (the sphere of bench/scenes/sphere-64x32-1light.json, the torus
under 8 lights in phong of bench/scenes/torus-8lights-phong.json, and the
teddy-bear preset) at 256^2, 512^2 and 1024^2. Two servers run at once, one
with --workers 1 and one with --workers 2 (image cache off, so every request
renders), and for each scene and size, interleaved in one run:
  1. the in-process anchor: glint_bench's pipeline/<scene>/<size> (the same
     scene rendered, read back and encoded in one process, no HTTP), median;
  2. latency: POST /v1/render on one keep-alive connection to the 1-worker
     server, from wrk (a C client on epoll, bench/unique_posts.lua: every
     request its own scene), median and p90; and from Python's http.client,
     its median and the medians of the Server-Timing parts;
  3. throughput: images/s with several concurrent keep-alive connections
     (wrk, else Python threads) for a fixed time, against each server;
  4. the anchor's images/s with two glint_bench processes at once (the
     same concurrency as two workers).
in --rounds rounds (medians kept), and the anchor once more at the end.
HTTP / anchor is the median over rounds of each round's HTTP median against
the mean of the anchor runs either side of it; HTTP / its parts, of each
round's HTTP median against the median of the worker's render + readback +
encode of the same requests (their Server-Timing): the same work measured
in the same moment, so machine noise cancels.
With --pipeline 1,2 (the default) each worker count runs twice, with
--worker-pipeline 1 (a worker renders, reads back and encodes one request at
a time) and 2 (it renders request N+1 while it encodes N): four servers at
once, the throughput of each measured in turn, and the latency of the
1-worker ones.
Then cache hits: GET /v1/render?preset=sphere with wrk (if installed), every
request a hit against every request a miss (--cache-bytes 0).

Python 3 standard library only; 127.0.0.1 only; every wait bounded.

  python3 bench/http_bench.py --build build-perf [--seconds 5] [--requests 40] [--cache-only]
      [--no-cache] [--rounds 1] [--pipeline 1,2] [--scenes sphere-64x32-1light,...] [--sizes 256,512,1024]
      [--write-docs docs/PERFORMANCE.md [--docs-block NAME]]
"""
import argparse
import contextlib
import functools
import http.client
import io
import json
import math
import os
import re
import shutil
import statistics
import subprocess
import sys
import threading
import time
import urllib.request

from glint_process import SOURCE, Server, write_generated

SIZES = (256, 512, 1024)
SCENES = ("sphere-64x32-1light", "torus-8lights-phong", "teddy-bear")

_serial = iter(range(1, 1 << 62))
_serial_lock = threading.Lock()


@functools.lru_cache(maxsize=None)
def scene_json(glint, name):
    """A bench/scenes file, or a preset as `glint render --print-scene` gives it."""
    path = os.path.join(SOURCE, "bench", "scenes", name + ".json")
    if os.path.exists(path):
        with open(path) as f:
            return f.read()
    return subprocess.run([glint, "render", "--preset", name, "--print-scene"], capture_output=True, text=True,
                          timeout=30, check=True).stdout


def sized_scene(glint, name, size):
    """The scene at this size, and its background as a 4-element list."""
    scene = json.loads(scene_json(glint, name))
    scene["width"] = scene["height"] = size
    background = scene.get("background", [0, 0, 0, 1])
    if not isinstance(background, list):
        background = [background] * 3 + [1]
    return scene, background


def scene_template(glint, name, size):
    """The scene at this size with @RED@ for its background's red (for
    bench/unique_posts.lua), and that red."""
    scene, background = sized_scene(glint, name, size)
    scene["background"] = ["@RED@"] + background[1:]
    return json.dumps(scene).replace('"@RED@"', "@RED@"), background[0]


def scene_body(glint, name, size):
    """The scene at this size, made unique per call by a background red far
    below one 8-bit level (the same pixels): so neither the image cache nor
    single-flight (identical concurrent requests share one render) answers
    for the renderer."""
    scene, background = sized_scene(glint, name, size)
    with _serial_lock:
        n = next(_serial)
    scene["background"] = [background[0] + n * 1e-12] + background[1:]
    return json.dumps(scene).encode()


def post(connection, body, timings=None):
    connection.request("POST", "/v1/render", body=body, headers={"Content-Type": "application/json"})
    response = connection.getresponse()
    data = response.read()
    if timings is not None:  # Server-Timing: parse;dur=0.020, queue;dur=0.055, ...
        for name, ms in re.findall(r"(\w+);dur=([\d.]+)", response.getheader("Server-Timing", "")):
            timings.setdefault(name, []).append(float(ms))
    return response.status, data


def latency(port, body, requests):
    connection = http.client.HTTPConnection("127.0.0.1", port, timeout=60)
    for _ in range(3):  # every worker's programs, meshes and framebuffer made
        post(connection, body())
    times, timings = [], {}
    for _ in range(requests):
        data = body()
        start = time.perf_counter()
        status, _ = post(connection, data, timings)
        times.append((time.perf_counter() - start) * 1000)
        if status != 200:
            sys.exit(f"http_bench: status {status}")
    connection.close()
    times.sort()
    breakdown = {name: statistics.median(values) for name, values in timings.items()}
    return statistics.median(times), times[int(0.9 * (len(times) - 1))], breakdown


def throughput(port, body, clients, seconds):
    counts, errors = [0] * clients, [0] * clients
    stop_at = time.monotonic() + seconds

    def client(i):
        connection = http.client.HTTPConnection("127.0.0.1", port, timeout=60)
        while time.monotonic() < stop_at:
            status, _ = post(connection, body())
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


def run_wrk(arguments, seconds, connections):
    """wrk, one thread and `connections` keep-alive connections, for
    `seconds` rounded up (wrk takes whole seconds): (requests/s, median ms,
    p90 ms, errors, its output)."""
    output = subprocess.run(["wrk", "-t1", f"-c{connections}", f"-d{math.ceil(seconds)}s", "--latency",
                             "--timeout", "60s"] + arguments,
                            capture_output=True, text=True, timeout=seconds + 90, check=True).stdout

    def percentile(label):
        value, unit = re.search(label + r"%\s+([\d.]+)(us|ms|s)", output).groups()
        return float(value) * {"us": 1e-3, "ms": 1, "s": 1e3}[unit]

    rate = float(re.search(r"Requests/sec:\s+([\d.]+)", output).group(1))
    bad = re.search(r"Non-2xx or 3xx responses: (\d+)", output)
    errors = int(bad.group(1)) if bad else 0
    socket_errors = re.search(r"Socket errors: connect (\d+), read (\d+), write (\d+), timeout (\d+)", output)
    if socket_errors:
        errors += sum(int(g) for g in socket_errors.groups())
    return rate, percentile("50"), percentile("90"), errors, output


def wrk_posts(port, template, seconds, connections, parts=False):
    """wrk posting unique scenes (bench/unique_posts.lua): (requests/s,
    median ms, p90 ms, errors, and with `parts` the median of the worker's
    render + readback + encode of those same requests from their
    Server-Timing, else None); None without wrk. A C client on epoll, so the
    client's own cost on these two cores is a small part of what is measured."""
    if shutil.which("wrk") is None:
        return None
    text, red = template
    with _serial_lock:
        start = next(_serial) * 1_000_000  # no two runs post the same scene
    path = os.path.join(os.environ.get("TMPDIR", "/tmp"), f"http_bench_{os.getpid()}.json")
    with open(path, "w") as f:
        f.write(text)
    try:
        rate, median, p90, errors, output = run_wrk(
            ["-s", os.path.join(SOURCE, "bench", "unique_posts.lua"), f"http://127.0.0.1:{port}/v1/render",
             "--", path, repr(red), str(start)] + (["parts"] if parts else []), seconds, connections)
    finally:
        os.unlink(path)
    own = re.search(r"parts_median_ms ([\d.]+)", output)
    return rate, median, p90, errors, float(own.group(1)) if own else None


def wrk(url, seconds, connections):
    """wrk's requests/s and median latency (ms) for GET url, or None without wrk."""
    if shutil.which("wrk") is None:
        return None
    rate, median, _, errors, output = run_wrk([url], seconds, connections)
    if errors:
        sys.exit(f"http_bench: wrk saw errors:\n{output}")
    return rate, median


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


def in_process(bench, scene, size, processes=1):
    """glint_bench's median render+readback+encode (ms) of pipeline/<scene>/<size>,
    and the images/s (from the mean) of `processes` such runs at once."""
    # glint_bench keeps freed memory as a worker does (renderer/allocator.h),
    # so the baseline pays no page faults the worker avoids.
    command = [bench, f"--benchmark_filter=^pipeline/{scene}/{size}/", "--benchmark_format=json",
               "--benchmark_min_time=0.5"]
    runs = [subprocess.Popen(command, stdout=subprocess.PIPE, stderr=subprocess.DEVNULL, text=True)
            for _ in range(processes)]
    medians, means = [], []
    for run in runs:
        output, _ = run.communicate(timeout=300)
        if run.returncode != 0:
            sys.exit(f"http_bench: {' '.join(command)} failed")
        result = json.loads(output)["benchmarks"][0]
        medians.append(result["total_ms"])
        means.append(result["real_time"])  # images/s from the mean, as a server's count over time is
    return medians[0], sum(1000 / ms for ms in means)


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--build", default=os.path.join(SOURCE, "build-perf"), help="the CMake build folder")
    parser.add_argument("--seconds", type=float, default=5, help="throughput: seconds per measurement")
    parser.add_argument("--requests", type=int, default=40, help="latency: sequential requests per size")
    parser.add_argument("--clients", type=int, default=4, help="throughput: concurrent connections")
    parser.add_argument("--cache-only", action="store_true", help="only the cache hit against miss (wrk)")
    parser.add_argument("--rounds", type=int, default=1,
                        help="throughput: rounds over the servers in turn, --seconds each; the median is kept")
    parser.add_argument("--no-cache", action="store_true", help="skip the cache hit against miss")
    parser.add_argument("--pipeline", default="1,2", help="--worker-pipeline values to compare (default 1,2)")
    parser.add_argument("--scenes", default=",".join(SCENES), help="comma-separated (default all three)")
    parser.add_argument("--sizes", default=",".join(map(str, SIZES)), help="comma-separated (default 256,512,1024)")
    parser.add_argument("--write-docs", metavar="FILE",
                        help="also write the tables between FILE's GENERATED: http_bench markers (docs/PERFORMANCE.md)")
    parser.add_argument("--docs-block", default="http_bench",
                        help="the GENERATED markers' name that --write-docs fills (default http_bench)")
    args = parser.parse_args()
    if args.write_docs:
        printed = io.StringIO()
        with contextlib.redirect_stdout(Tee(sys.stdout, printed)):
            measure(args)
        tables = "\n".join(line for line in printed.getvalue().splitlines() if line.startswith("|") or not line)
        # An environment that changes what is measured (llvmpipe's threads) is part of the command.
        env = "".join(f"{key}={os.environ[key]} " for key in ("LP_NUM_THREADS",) if key in os.environ)
        write_generated(args.write_docs, args.docs_block, f"`{env}python3 bench/http_bench.py " + " ".join(sys.argv[1:]) +
                        "`\n" + re.sub(r"\n{3,}", "\n\n", tables))
    else:
        measure(args)


class Tee:
    """Writes to each of its streams."""

    def __init__(self, *streams):
        self.streams = streams

    def write(self, text):
        for stream in self.streams:
            stream.write(text)

    def flush(self):
        for stream in self.streams:
            stream.flush()


def measure(args):
    pipelines = [int(p) for p in args.pipeline.split(",")]
    scenes = args.scenes.split(",")
    sizes = [int(size) for size in args.sizes.split(",")]
    glint = os.path.join(args.build, "server", "glint")
    if not args.no_cache:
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
    use_wrk = shutil.which("wrk") is not None
    client = "wrk, 1 connection" if use_wrk else "Python http.client (wrk is not installed)"
    print(f"End to end: {client}; throughput: {args.clients} keep-alive connections "
          f"({'wrk' if use_wrk else 'Python threads'}); Server-Timing parts: Python http.client, "
          f"{args.requests} sequential requests.")

    servers = {}  # (workers, pipeline) -> Server
    try:
        for pipeline in pipelines:
            for workers in (1, 2):
                servers[workers, pipeline] = Server(
                    glint, ["--workers", str(workers), "--worker-pipeline", str(pipeline), "--cache-bytes", "0",
                            "--queue", "256"], "http_bench")
        for server in servers.values():
            server.wait_ready()
        rows = []
        for name in scenes:
            for size in sizes:
                body = functools.partial(scene_body, glint, name, size)
                template = scene_template(glint, name, size)
                latencies = {p: latency(servers[1, p].port, body, args.requests) for p in pipelines}
                anchors, anchor_rates1, anchor_rates2 = [], [], []
                ends, samples, errors = {p: [] for p in pipelines}, {key: [] for key in servers}, 0
                # In rounds, each the anchor, then every server, then the
                # anchor at two processes: a noisy moment hits them all.
                for _ in range(args.rounds):
                    ms, rate = in_process(bench, name, size)
                    anchors.append(ms)
                    anchor_rates1.append(rate)
                    for p in pipelines if use_wrk else []:  # end to end from a C client, one connection
                        _, med, p90, failed, parts = wrk_posts(servers[1, p].port, template, args.seconds, 1, True)
                        ends[p].append((med, p90, parts))
                        errors += failed
                    for key, server in servers.items():
                        if use_wrk:
                            rate, _, _, failed, _ = wrk_posts(server.port, template, args.seconds, args.clients)
                        else:
                            rate, failed = throughput(server.port, body, args.clients, args.seconds)
                        samples[key].append(rate)
                        errors += failed
                    anchor_rates2.append(in_process(bench, name, size, processes=2)[1])
                anchors.append(in_process(bench, name, size)[0])  # and once after the last round
                if errors:
                    sys.exit(f"http_bench: {errors} requests failed for {name} {size}^2")
                anchor = statistics.median(anchors)
                anchor_rate1, anchor_rate2 = statistics.median(anchor_rates1), statistics.median(anchor_rates2)
                rates = {key: statistics.median(values) for key, values in samples.items()}
                for p in pipelines:  # the wrk medians, else the Python client's
                    if use_wrk:
                        wall = statistics.median(med for med, _, _ in ends[p])
                        p90 = statistics.median(p90 for _, p90, _ in ends[p])
                        # Each round's HTTP median against the anchor runs either side of it,
                        # and against the worker's own parts of the same requests.
                        ratio = statistics.median(med / ((anchors[r] + anchors[r + 1]) / 2)
                                                  for r, (med, _, _) in enumerate(ends[p]))
                        own = statistics.median(med / parts for med, _, parts in ends[p])
                    else:
                        wall, p90 = latencies[p][0], latencies[p][1]
                        ratio = wall / anchor
                        t = latencies[p][2]
                        own = latencies[p][0] / (t["render"] + t["readback"] + t["encode"])
                    latencies[p] = (wall, p90, ratio, own) + latencies[p]
                rows.append((name, size, anchor, latencies, rates, anchor_rate1, anchor_rate2))
                med, _, ratio = latencies[pipelines[-1]][:3]
                print(f"{name} {size}^2: anchor {'/'.join(f'{a:.2f}' for a in anchors)} ms, HTTP median {med:.2f} ms "
                      f"({ratio:.2f}x), images/s " +
                      ", ".join(f"{w}w p{p} {rate:.1f}" for (w, p), rate in rates.items()) + f" ({errors} errors)",
                      file=sys.stderr, flush=True)
    finally:
        for server in servers.values():
            server.stop()

    print("\n| scene | size | pipeline | in-process ms (anchor) | HTTP median ms | HTTP / anchor |"
          " HTTP / its parts | HTTP p90 ms | Python client median ms |")
    print("|---|---|---|---|---|---|---|---|---|")
    for name, size, anchor, latencies, *_ in rows:
        for p, (med, p90, ratio, own, python_med, *_) in latencies.items():
            print(f"| {name} | {size}² | {p} | {anchor:.2f} | {med:.2f} | {ratio:.2f} | {own:.2f} | {p90:.2f} | "
                  f"{python_med:.2f} |")

    print("\n| scene | size | pipeline | images/s 1 worker | 2 workers | 2w / 1w | anchor 1 process |"
          " anchor 2 processes | anchor 2 / 1 | 1w / anchor | 2w / anchor 2 |")
    print("|---|---|---|---|---|---|---|---|---|---|---|")
    for name, size, _, _, rates, a1, a2 in rows:
        for p in pipelines:
            rate1, rate2 = rates[1, p], rates[2, p]
            print(f"| {name} | {size}² | {p} | {rate1:.1f} | {rate2:.1f} | {rate2 / rate1:.2f} | {a1:.1f} | "
                  f"{a2:.1f} | {a2 / a1:.2f} | {rate1 / a1:.2f} | {rate2 / a2:.2f} |")
    if len(pipelines) > 1:
        first, last = pipelines[0], pipelines[-1]
        print(f"\n| scene | size | 1 worker: pipeline {last} / {first} | 2 workers: pipeline {last} / {first} |"
              f" 2 workers pipeline {last} / 1 worker pipeline {first} |")
        print("|---|---|---|---|---|")
        for name, size, _, _, rates, *_ in rows:
            print(f"| {name} | {size}² | {rates[1, last] / rates[1, first]:.2f} | "
                  f"{rates[2, last] / rates[2, first]:.2f} | {rates[2, last] / rates[1, first]:.2f} |")

    # Where a request's time goes (1 worker, medians of each Server-Timing
    # part; the rest of the server's total is the worker round trip: the job
    # and the PNG through the socketpair, and the wake-ups; the rest of the
    # client's time is HTTP on loopback and this client, the Python one).
    print("\n| scene | size | pipeline | parse | queue | render + readback + encode | worker round trip |"
          " HTTP + client | client total |")
    print("|---|---|---|---|---|---|---|---|---|")
    for name, size, _, latencies, *_ in rows:
        for p, (_, _, _, _, wall, _, t) in latencies.items():
            work = t["render"] + t["readback"] + t["encode"]
            trip = t["total"] - t["parse"] - t["queue"] - work
            print(f"| {name} | {size}² | {p} | {t['parse']:.3f} | {t['queue']:.3f} | {work:.3f} | {trip:.3f} | "
                  f"{wall - t['total']:.3f} | {wall:.3f} |")


if __name__ == "__main__":
    main()
