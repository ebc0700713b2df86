#!/usr/bin/env python3
"""Hostile requests against `glint serve` on loopback (docs/RELIABILITY.md).

Starts the real server with its default limits (2 workers), then sends each
hostile request of issue 11 and of the audit, one at a time, and for each
reports:
  - what the client got (status line, or how the connection ended) and the
    time to that answer;
  - the peak RSS growth of the server's whole process tree (the server and
    its render workers; /proc sampled every 10 ms) over its RSS just before;
  - /healthz latency meanwhile: a probe opens a NEW connection every 50 ms
    (6 s timeout each), median, max and failures.
Then it measures normal load (sequential POST /v1/render of the sphere at
256², the median) before and after the hostile cases, so a bound that costs
ordinary requests shows.

Targets (issue 11): each hostile request answered (4xx, 503 or a correct 2xx)
within 5 s; tree RSS growth < 512 MiB; /healthz < 100 ms meanwhile.

Python 3 standard library only; 127.0.0.1 only; every wait bounded.

  python3 bench/hostile.py --glint build/server/glint [--only NAME,...] [--markdown]
"""
import argparse
import functools
import hashlib
import json
import math
import multiprocessing
import os
import re
import socket
import statistics
import struct
import subprocess
import sys
import tempfile
import threading
import time
import urllib.parse
import zlib

from glint_process import HOST, MIB, SOURCE, Server, tree_rss, write_generated

SPHERE = os.path.join(SOURCE, "bench", "scenes", "sphere-64x32-1light.json")
GLINT, MODEL_DIR = None, None  # the binary and the server's model store (main)


# ---------------------------------------------------------------- the server

class Sampler(threading.Thread):
    """Peak tree RSS, sampled every 10 ms."""

    def __init__(self, pid):
        super().__init__(daemon=True)
        self.pid, self.peak, self.done = pid, 0, threading.Event()

    def run(self):
        while not self.done.is_set():
            self.peak = max(self.peak, tree_rss(self.pid))
            time.sleep(0.01)


def probe_health(port, done, results):
    """GET /healthz on a new connection every 50 ms until `done` is set;
    sends [latencies ms], failures through `results`."""
    latencies, failures = [], 0
    while not done.is_set():
        start = time.monotonic()
        try:
            status, _, _ = exchange(port, b"GET /healthz HTTP/1.1\r\nHost: x\r\nConnection: close\r\n\r\n",
                                    timeout=6)
            if status == 200:
                latencies.append((time.monotonic() - start) * 1000)
            else:
                failures += 1
        except OSError:
            failures += 1
        time.sleep(0.05)
    results.send((latencies, failures))


class HealthProbe:
    """probe_health in a process of its own, so that the hostile client's
    own work (reading a 64 MiB answer) cannot delay it behind Python's GIL."""

    def __init__(self, port):
        self.done = multiprocessing.Event()
        self.receiver, sender = multiprocessing.Pipe(duplex=False)
        self.process = multiprocessing.Process(target=probe_health, args=(port, self.done, sender), daemon=True)
        self.latencies, self.failures = [], 0

    def start(self):
        self.process.start()

    def stop(self):
        self.done.set()
        if self.receiver.poll(15):
            self.latencies, self.failures = self.receiver.recv()
        self.process.join(5)


# ---------------------------------------------------------------- raw HTTP

def connect(port, timeout):
    sock = socket.create_connection((HOST, port), timeout=timeout)
    sock.setsockopt(socket.IPPROTO_TCP, socket.TCP_NODELAY, 1)
    return sock


ANSWERS = []  # when each response's status line arrived (time.monotonic()), for the case's time to answer
_unique = iter(range(1, 1 << 62))


def read_response(sock, limit):
    """(status or None, bytes read, how it ended): reads until the server
    closes, the declared length is read, or `limit` bytes; keeps only the
    head (a 64 MiB body is counted, not held)."""
    head = bytearray()
    total, status, length, ended = 0, None, None, "closed"
    try:
        while total < limit:
            chunk = sock.recv(1 << 20)
            if not chunk:
                break
            total += len(chunk)
            if status is None:
                head += chunk
                if b"\r\n\r\n" in head:
                    text, rest = bytes(head).split(b"\r\n\r\n", 1)
                    text = text.decode("latin-1")
                    match = re.match(r"HTTP/1\.[01] (\d{3})", text)
                    status = int(match.group(1)) if match else None
                    ANSWERS.append(time.monotonic())
                    if status == 100:  # an interim answer: the real one follows
                        head, status, total = bytearray(rest), None, len(rest)
                        continue
                    cl = re.search(r"(?im)^content-length:\s*(\d+)", text)
                    length = int(cl.group(1)) + len(text) + 4 if cl else None
            if length is not None and total >= length:
                ended = "complete"
                break
        else:
            ended = f"cut at {limit} bytes"
    except ConnectionResetError:
        ended = "reset"
    except socket.timeout:
        ended = "timeout"
    return status, total, ended


def exchange(port, request, timeout=60, limit=1 << 62):
    """Sends while reading, as curl does: a server may answer (and stop
    reading) before the request is all sent."""
    sock = connect(port, timeout)

    def send():
        try:
            sock.sendall(request)
        except OSError:
            pass  # answered and closed first

    sender = threading.Thread(target=send, daemon=True)
    sender.start()
    try:
        return read_response(sock, limit)
    finally:
        sender.join(timeout)
        sock.close()


def post_json(path, body, extra=b""):
    return (b"POST " + path.encode() + b" HTTP/1.1\r\nHost: x\r\nContent-Type: application/json\r\n" + extra +
            b"Content-Length: " + str(len(body)).encode() + b"\r\nConnection: close\r\n\r\n" + body)


# ---------------------------------------------------------------- scenes

def sphere(size=256, **fields):
    with open(SPHERE) as f:
        scene = json.load(f)
    scene["width"] = scene["height"] = size
    scene.update(fields)
    return scene


def dumps(value):
    return json.dumps(value, separators=(",", ":")).encode()


# ---------------------------------------------------------------- the cases
# Each returns (status or None, answer in words); the harness times it.

def big_png_query():
    return "/v1/render?scene=" + urllib.parse.quote(dumps(sphere(4096, pngCompression=0)))


def prepare_range64(port):
    """Renders and caches the image first, outside the measurement."""
    exchange(port, f"GET {big_png_query()} HTTP/1.1\r\nHost: x\r\nConnection: close\r\n\r\n".encode(),
             limit=256 * MIB)


def case_range64(port):
    """GET of a cached 4096² PNG (pngCompression 0: 64 MiB) with 64 ranges."""
    ranges = ",".join(["0-"] * 64)
    status, got, ended = exchange(
        port, f"GET {big_png_query()} HTTP/1.1\r\nHost: x\r\nRange: bytes={ranges}\r\nConnection: close\r\n\r\n".encode(),
        limit=512 * MIB)
    return status, f"{got / MIB:.0f} MiB back, {ended}"


case_range64.prepare = prepare_range64


_bombs = {}


def gzip_bomb(megabytes_inflated):
    """Made once (compressing 1 GiB takes seconds): outside the measurement."""
    if megabytes_inflated not in _bombs:
        compressor = zlib.compressobj(9, zlib.DEFLATED, 31)  # 31: a gzip stream
        zeros = b"\0" * MIB
        _bombs[megabytes_inflated] = (b"".join(compressor.compress(zeros) for _ in range(megabytes_inflated)) +
                                      compressor.flush())
    return _bombs[megabytes_inflated]


def case_gzip_unknown_path(port):
    """1 MB of gzip (inflating to 1 GiB), no Content-Length, to an unknown path."""
    bomb = gzip_bomb(1024)
    sock = connect(port, 30)
    try:
        sock.sendall(b"POST /nowhere HTTP/1.1\r\nHost: x\r\nContent-Encoding: gzip\r\nConnection: close\r\n\r\n")
        try:
            sock.sendall(bomb)
            sock.shutdown(socket.SHUT_WR)
        except OSError:
            pass  # the server answered and closed first
        status, got, ended = read_response(sock, MIB)
    finally:
        sock.close()
    return status, f"{len(bomb) / 1e6:.1f} MB sent, {ended}"


def prepare_bomb(port):
    gzip_bomb(1024)


def case_gzip_render(port):
    """The same bomb with a Content-Length (1 MB, under --max-body) to /v1/render."""
    bomb = gzip_bomb(1024)
    status, _, ended = exchange(port, post_json("/v1/render", bomb, b"Content-Encoding: gzip\r\n"), limit=MIB)
    return status, ended


def compare_body():
    a = sphere(4096)
    b = sphere(4096)
    b["lights"][0]["diffuse"] = 0.5
    return dumps({"a": a, "b": b, "heatmap": True})


def case_compare2(port):
    """Two concurrent /v1/compare of 4096² images with a heat map."""
    body = compare_body()
    results = [None, None]

    def one(i):
        results[i] = exchange(port, post_json("/v1/compare", body), limit=256 * MIB)

    threads = [threading.Thread(target=one, args=(i,)) for i in range(2)]
    for t in threads:
        t.start()
    for t in threads:
        t.join(120)
    statuses = [r[0] if r else None for r in results]
    return statuses[0], f"statuses {statuses}"


@functools.cache
def cubes_body():
    return dumps(sphere(256, objects=[{"shape": "cube"}] * 230_000))


def case_cubes(port):
    """230,000 cubes (~3.7 MiB, within the triangle limit)."""
    body = cubes_body()
    status, _, ended = exchange(port, post_json("/v1/render", body), limit=64 * MIB)
    return status, f"{len(body) / MIB:.1f} MiB body, {ended}"


@functools.cache
def keys_body(count):
    scene = sphere(256)
    scene.update({f"k{i:06d}": 0 for i in range(count)})
    return dumps(scene)


def case_keys(count):
    def run(port):
        body = keys_body(count)
        status, _, ended = exchange(port, post_json("/v1/render", body), limit=MIB)
        return status, f"{len(body) / 1e3:.0f} KB body, {ended}"
    run.__doc__ = f"A scene whose top-level object has {count:,} unknown keys."
    run.prepare = lambda port: keys_body(count)
    return run


@functools.cache
def materials_body():
    scene = sphere(256)
    scene["materials"] = {f"m{i:05d}": {"diffuse": 0.5} for i in range(20_000)}
    scene["objects"] = [{"shape": "sphere", "material": "missing"}] * 2_000
    return dumps(scene)


def case_materials(port):
    """20,000 named materials, 2,000 objects naming a missing one."""
    body = materials_body()
    status, got, ended = exchange(port, post_json("/v1/render", body), limit=64 * MIB)
    return status, f"{len(body) / 1e3:.0f} KB body, {got / 1e3:.0f} KB answer, {ended}"


def case_reference4096(port):
    """A 4096² "renderer": "reference" request."""
    status, _, ended = exchange(port, post_json("/v1/render", dumps(sphere(4096, renderer="reference"))),
                                timeout=90, limit=256 * MIB)
    return status, ended


# ---------------------------------------------------------------- models

def grid_triangles(n):
    """A height field of n x n quads: its vertices and 2n^2 triangles."""
    verts = [(-1 + 2 * i / n, -1 + 2 * j / n, 0.2 * math.sin(6 * i / n) * math.cos(6 * j / n))
             for j in range(n + 1) for i in range(n + 1)]
    tris = []
    for j in range(n):
        for i in range(n):
            a = j * (n + 1) + i
            tris += [(a, a + 1, a + n + 2), (a, a + n + 2, a + n + 1)]
    return verts, tris


@functools.cache
def obj_64mib():
    """An OBJ text just under --max-model-bytes' default (64 MiB): 1.8M triangles."""
    verts, tris = grid_triangles(935)
    text = "".join("v %.6f %.6f %.6f\n" % v for v in verts)
    text += "".join("f %d %d %d\n" % (a + 1, b + 1, c + 1) for a, b, c in tris)
    assert len(text) < 64 * MIB, len(text)
    return text.encode()


def stl_64mib():
    """A binary STL just under 64 MiB: 1.34M triangles, its vertices shared."""
    return stl_grid(818)


@functools.cache
def stl_grid(n):
    verts, tris = grid_triangles(n)
    pack = struct.Struct("<12fH").pack
    out = bytearray(b"glint hostile grid".ljust(80, b" ")) + struct.pack("<I", len(tris))
    for a, b, c in tris:
        out += pack(0, 0, 0, *verts[a], *verts[b], *verts[c], 0)
    assert len(out) < 64 * MIB, len(out)
    return bytes(out)


def explain_stl():
    """Another grid than the upload case's (that one must be a new file)."""
    return stl_grid(816)


def post_model(body, content_type):
    return (b"POST /v1/models HTTP/1.1\r\nHost: x\r\nContent-Type: " + content_type.encode() +
            b"\r\nContent-Length: " + str(len(body)).encode() + b"\r\nConnection: close\r\n\r\n" + body)


def case_model(make, content_type, what):
    def run(port):
        body = make()
        status, _, ended = exchange(port, post_model(body, content_type), timeout=120, limit=MIB)
        return status, f"{len(body) / MIB:.1f} MiB file, {ended}"
    run.__doc__ = what
    run.prepare = lambda port: make()
    return run


def case_explain_model(port):
    """/v1/explain of a 1.33M-triangle STL drawn twice (2.7M of the 4M triangles allowed)."""
    model = "sha256:" + hashlib.sha256(explain_stl()).hexdigest()
    scene = sphere(256, objects=[{"shape": "model", "model": model},
                                 {"shape": "model", "model": model, "transform": [{"translate": [0, 0, -0.5]}]}])
    body = dumps({"scene": scene, "x": 128, "y": 128})
    status, got, ended = exchange(port, post_json("/v1/explain", body), timeout=120, limit=4 * MIB)
    return status, f"{got / 1e3:.0f} KB answer, {ended}"


def prepare_explain_model(port):
    """Stored by the CLI straight into the server's store: no upload, whose
    buffers the server would keep, runs before the explanation is measured."""
    path = os.path.join(MODEL_DIR.name, "explain-grid.stl")
    with open(path, "wb") as f:
        f.write(explain_stl())
    subprocess.run([GLINT, "models", "add", path, "--model-dir", MODEL_DIR.name], check=True,
                   stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, timeout=300)
    os.remove(path)


case_explain_model.prepare = prepare_explain_model


def answered(socks, wait=0.2):
    """How many of the sockets have something to read (an answer); closes them."""
    count = 0
    for sock in socks:
        sock.settimeout(wait)
        try:
            if sock.recv(1 << 16):
                count += 1
        except OSError:
            pass
        sock.close()
    return count


def slow_clients(port, count, seconds, interval, payload):
    """`count` connections each sending one byte of `payload` every `interval` s."""
    socks = []
    for _ in range(count):
        try:
            socks.append(connect(port, 5))
        except OSError:
            break
    end = time.monotonic() + seconds
    position = 0
    while time.monotonic() < end:
        for sock in socks:
            try:
                sock.send(payload[position % len(payload):position % len(payload) + 1])
            except OSError:
                pass
        position += 1
        time.sleep(interval)
    return len(socks), answered(socks)


def case_slowloris(port):
    """300 connections each sending one header byte every 2 s, for 12 s."""
    opened, got = slow_clients(port, 300, 12, 2.0, b"GET /healthz HTTP/1.1\r\nHost: x\r\nX-Slow: " + b"a" * 4096)
    return None, f"{opened} opened, {got} answered (e.g. 408) within 12 s"


def case_slow_body(port):
    """A 4 MB Content-Length body sent one byte every 100 ms, 50 connections, 32 s (past the 30 s body deadline)."""
    head = (b"POST /v1/render HTTP/1.1\r\nHost: x\r\nContent-Type: application/json\r\n"
            b"Content-Length: 4000000\r\n\r\n")
    socks = []
    for _ in range(50):
        sock = connect(port, 5)
        sock.sendall(head)
        socks.append(sock)
    end = time.monotonic() + 32
    while time.monotonic() < end:
        for sock in socks:
            try:
                sock.send(b" ")
            except OSError:
                pass
        time.sleep(0.1)
    opened = len(socks)
    return None, f"{opened} opened, {answered(socks)} answered (408) within 32 s"


def case_many_headers(port):
    """10,000 headers of 100 bytes (a 1 MB request head)."""
    head = b"GET /healthz HTTP/1.1\r\nHost: x\r\n" + b"".join(
        b"X-H%05d: " % i + b"v" * 88 + b"\r\n" for i in range(10_000)) + b"\r\n"
    status, _, ended = exchange(port, head, limit=MIB)
    return status, ended


def case_long_line(port):
    """A 1 MiB request line, never terminated."""
    sock = connect(port, 30)
    try:
        try:
            sock.sendall(b"GET /" + b"a" * MIB)
        except OSError:
            pass
        status, _, ended = read_response(sock, MIB)
    finally:
        sock.close()
    return status, ended


def case_chunked(port):
    """A chunked POST /v1/render of 64 MiB (no Content-Length)."""
    sock = connect(port, 30)
    try:
        sock.sendall(b"POST /v1/render HTTP/1.1\r\nHost: x\r\nContent-Type: application/json\r\n"
                     b"Transfer-Encoding: chunked\r\nConnection: close\r\n\r\n")
        chunk = b"100000\r\n" + b" " * MIB + b"\r\n"
        try:
            for _ in range(64):
                sock.sendall(chunk)
            sock.sendall(b"0\r\n\r\n")
        except OSError:
            pass
        status, _, ended = read_response(sock, MIB)
    finally:
        sock.close()
    return status, ended


def case_deep(port):
    """4 MB of '[' (JSON nested 4 million deep)."""
    body = b"[" * (4_000_000)
    status, _, ended = exchange(port, post_json("/v1/render", body), limit=MIB)
    return status, ended


@functools.cache
def problems_body():
    return dumps(sphere(256, objects=[{"shape": "sphere", "radius": -1}] * 60_000))


def case_many_problems(port):
    """60,000 objects, each with a bad value (a problem per object)."""
    body = problems_body()
    status, got, ended = exchange(port, post_json("/v1/render", body), limit=64 * MIB)
    return status, f"{len(body) / MIB:.1f} MiB body, {got / 1e3:.1f} KB answer, {ended}"


def case_connections(port):
    """3,000 idle connections held open at once."""
    socks = []
    for _ in range(3000):
        try:
            socks.append(connect(port, 2))
        except OSError:
            break
    time.sleep(3)
    opened = len(socks)
    return None, f"{opened} opened, {answered(socks, 0.05)} answered at once (e.g. 503 too_many_connections)"


def case_long_url_query(port):
    """GET /v1/render?scene= with a 64 KiB query (over the URI limit)."""
    query = "/v1/render?scene=" + "a" * (64 * 1024)
    status, _, ended = exchange(port, f"GET {query} HTTP/1.1\r\nHost: x\r\nConnection: close\r\n\r\n".encode(),
                                limit=MIB)
    return status, ended


# Bodies made before the measurement (building them takes the client seconds).
case_gzip_unknown_path.prepare = case_gzip_render.prepare = prepare_bomb
case_cubes.prepare = lambda port: cubes_body()
case_materials.prepare = lambda port: materials_body()
case_many_problems.prepare = lambda port: problems_body()

CASES = {
    "range64": case_range64,
    "gzip-unknown-path": case_gzip_unknown_path,
    "gzip-render": case_gzip_render,
    "compare-4096-x2": case_compare2,
    "cubes-230k": case_cubes,
    "keys-40k": case_keys(40_000),
    "keys-330k": case_keys(330_000),
    "materials-20k": case_materials,
    "reference-4096": case_reference4096,
    "slowloris-300": case_slowloris,
    "slow-body-50": case_slow_body,
    "headers-10k": case_many_headers,
    "request-line-1MiB": case_long_line,
    "chunked-64MiB": case_chunked,
    "nesting-4M": case_deep,
    "problems-60k": case_many_problems,
    "connections-3000": case_connections,
    "uri-64KiB": case_long_url_query,
    "explain-2.7M-triangles": case_explain_model,
    "model-obj-64MiB": case_model(obj_64mib, "model/obj", "POST /v1/models of a 64 MiB OBJ (1.8M triangles)."),
    "model-stl-64MiB": case_model(stl_64mib, "model/stl", "POST /v1/models of a 64 MiB binary STL (1.34M triangles)."),
}


def normal_load(port, requests=40):
    """Median ms of sequential POST /v1/render (sphere 256², a new scene each time)."""
    times = []
    for i in range(requests):
        body = dumps(sphere(256, background=[next(_unique) * 1e-12, 0, 0, 1]))  # never a cache hit
        start = time.monotonic()
        status, _, _ = exchange(port, post_json("/v1/render", body), limit=64 * MIB)
        if status == 200:
            times.append((time.monotonic() - start) * 1000)
    return statistics.median(times) if times else float("nan")


def run_case(server, name, case):
    if hasattr(case, "prepare"):
        case.prepare(server.port)
    time.sleep(0.5)  # let the last case's connections close
    baseline = tree_rss(server.process.pid)
    sampler, probe = Sampler(server.process.pid), HealthProbe(server.port)
    sampler.start()
    probe.start()
    ANSWERS.clear()
    start = time.monotonic()
    try:
        status, words = case(server.port)
    except OSError as error:
        status, words = None, f"client error: {error}"
    seconds = time.monotonic() - start
    # Time to the (last) answer's status line, where the case had one: the
    # client may go on sending or reading after it.
    answered = [t for t in ANSWERS if t >= start]
    to_answer = max(answered) - start if answered and status is not None else None
    time.sleep(0.3)
    sampler.done.set()
    probe.stop()
    sampler.join()
    health = probe.latencies
    return {
        "case": name,
        "what": case.__doc__.strip(),
        "status": status,
        "answer": words,
        "seconds": round(seconds, 2),
        "answer_s": round(to_answer, 2) if to_answer is not None else None,
        "rss_growth_mib": round(max(0, sampler.peak - baseline) / MIB),
        "healthz_median_ms": round(statistics.median(health), 1) if health else None,
        "healthz_max_ms": round(max(health), 1) if health else None,
        "healthz_failures": probe.failures,
        "server_alive": server.alive(),
    }


def markdown(rows, before, after):
    lines = ["| case | what | status | answer | s to the answer (case total) | RSS growth MiB | "
             "/healthz median / max ms (failures) |",
             "|---|---|---|---|---|---|---|"]
    for r in rows:
        health = (f"{r['healthz_median_ms']} / {r['healthz_max_ms']} ({r['healthz_failures']})"
                  if r["healthz_median_ms"] is not None else f"none answered ({r['healthz_failures']})")
        took = f"{r['answer_s']} ({r['seconds']})" if r["answer_s"] is not None else f"- ({r['seconds']})"
        lines.append(f"| {r['case']} | {r['what']} | {r['status'] or '-'} | {r['answer']} | {took} | "
                     f"{r['rss_growth_mib']} | {health} |")
    lines.append("")
    lines.append(f"Normal load (sequential POST /v1/render, sphere 256², median): {before:.2f} ms before the "
                 f"hostile cases, {after:.2f} ms after ({after / before:.2f}×).")
    return "\n".join(lines)


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--glint", default=os.path.join(SOURCE, "build", "server", "glint"))
    parser.add_argument("--only", help="comma-separated case names")
    parser.add_argument("--markdown", action="store_true", help="print a Markdown table")
    parser.add_argument("--json", help="also write the rows to this file")
    parser.add_argument("--write-docs", metavar="FILE",
                        help="replace the table between the GENERATED: hostile markers of FILE (docs/RELIABILITY.md)")
    parser.add_argument("serve_args", nargs="*", help="extra glint serve flags (after --)")
    args = parser.parse_args()
    names = args.only.split(",") if args.only else list(CASES)
    global GLINT, MODEL_DIR
    GLINT, MODEL_DIR = args.glint, tempfile.TemporaryDirectory(prefix="glint-hostile-models-")
    server = Server(args.glint, ["--workers", "2", "--model-dir", MODEL_DIR.name] + args.serve_args, "hostile")
    rows = []
    try:
        before = normal_load(server.port)
        for name in names:
            if not server.alive():
                print(f"hostile: the server died before {name}", file=sys.stderr)
                break
            row = run_case(server, name, CASES[name])
            rows.append(row)
            print(json.dumps(row), file=sys.stderr, flush=True)
        after = normal_load(server.port) if server.alive() else float("nan")
    finally:
        server.stop()
    if args.json:
        with open(args.json, "w") as f:
            json.dump({"rows": rows, "normal_before_ms": before, "normal_after_ms": after}, f, indent=1)
    table = markdown(rows, before, after)
    if args.markdown:
        print(table)
    if args.write_docs:
        write_generated(args.write_docs, "hostile",
                        f"`python3 bench/hostile.py --write-docs docs/RELIABILITY.md`\n\n{table}")
    failed = [r for r in rows if not r["server_alive"]]
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
