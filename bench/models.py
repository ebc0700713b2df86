#!/usr/bin/env python3
"""Model import and render times against `glint serve` (docs/MODELS.md).

Starts the real server (1 worker, a fresh --model-dir), then for a small
model (assimp-testmodels' Wuson OBJ, 3,732 triangles) and a ~1M-triangle one
(a 708x708 height-field grid written here as binary STL and as OBJ) reports:
  - upload: POST /v1/models of a new file (hash, worker import, store write);
  - again: the same bytes (200, found by hash: no import);
  - first render: a 512x512 scene naming it (the worker reads the stored mesh);
  - cached: the same scene again (the image cache's answer);
  - another view: the same model, another camera (a render, mesh read again);
  - the store's bytes per model (file + imported mesh + description).
One run, each time the median of --repeat where repeating makes sense; quote
ratios, not absolutes (a shared machine).

  python3 bench/models.py --glint build/server/glint [--repeat 3]

--baseline OTHER_GLINT also starts that build's server on the same store
and, for each model, sends "another view" requests to the two in turn (A B
B A ...), printing both medians and their ratio: a change's effect on the
render path measured side by side in one run.
"""
import argparse
import json
import math
import os
import re
import shutil
import struct
import subprocess
import sys
import tempfile
import time
import urllib.request

WUSON = "/usr/share/assimp/models/OBJ/WusonOBJ.obj"


def grid(n):
    """(n+1)^2 vertices, 2n^2 triangles of z = sin x cos y over [-1,1]^2."""
    verts = []
    for j in range(n + 1):
        for i in range(n + 1):
            x, y = -1 + 2 * i / n, -1 + 2 * j / n
            verts.append((x, y, 0.2 * math.sin(3 * x) * math.cos(3 * y)))
    tris = []
    for j in range(n):
        for i in range(n):
            a = j * (n + 1) + i
            tris.append((a, a + 1, a + n + 2))
            tris.append((a, a + n + 2, a + n + 1))
    return verts, tris


def binary_stl(verts, tris):
    out = bytearray(b"glint bench grid".ljust(80, b" "))
    out += struct.pack("<I", len(tris))
    pack = struct.Struct("<12fH").pack
    for a, b, c in tris:
        out += pack(0, 0, 0, *verts[a], *verts[b], *verts[c], 0)
    return bytes(out)


def obj(verts, tris):
    lines = ["v %.6f %.6f %.6f" % v for v in verts]
    lines += ["f %d %d %d" % (a + 1, b + 1, c + 1) for a, b, c in tris]
    return ("\n".join(lines) + "\n").encode()


def request(url, data=None, content_type=None, method=None):
    req = urllib.request.Request(url, data=data, method=method)
    if content_type:
        req.add_header("Content-Type", content_type)
    start = time.perf_counter()
    try:
        with urllib.request.urlopen(req, timeout=600) as res:
            body, status = res.read(), res.status
    except urllib.error.HTTPError as error:
        body, status = error.read(), error.code
    return status, body, (time.perf_counter() - start) * 1000


def scene(model_id, eye):
    return json.dumps({"width": 512, "height": 512, "camera": {"eye": eye},
                       "lights": [{"position": [1, 1, 1, 0], "specular": 1}],
                       "objects": [{"shape": "model", "model": model_id,
                                    "material": {"color": [0.8, 0.6, 0.3], "specular": 0.5, "shininess": 30}}]}).encode()


def median(values):
    values = sorted(values)
    return values[len(values) // 2]


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--glint", default="build/server/glint")
    parser.add_argument("--repeat", type=int, default=3)
    parser.add_argument("--grid", type=int, default=708, help="n: 2n^2 triangles (708: 1.0M)")
    parser.add_argument("--baseline", help="another glint binary to compare another view's time with, side by side")
    args = parser.parse_args()
    work = tempfile.mkdtemp(prefix="glint-bench-models-")
    model_dir = os.path.join(work, "models")
    servers = []

    def start(glint):
        server = subprocess.Popen([glint, "serve", "--port", "0", "--workers", "1", "--model-dir", model_dir,
                                   "--max-model-bytes", str(1 << 30), "--deadline-ms", "600000"],
                                  stdout=subprocess.PIPE, stderr=subprocess.DEVNULL, text=True)
        servers.append(server)
        url = "http://127.0.0.1:%d" % int(re.search(r":(\d+) with", server.stdout.readline()).group(1))
        for _ in range(600):
            if request(url + "/readyz")[0] == 200:
                break
            time.sleep(0.1)
        return url

    try:
        base = start(args.glint)
        other = start(args.baseline) if args.baseline else None
        side_by_side = []
        verts, tris = grid(args.grid)
        files = [("Wuson OBJ", open(WUSON, "rb").read(), "model/obj")] if os.path.exists(WUSON) else []
        files += [("grid %d tris, binary STL" % len(tris), binary_stl(verts, tris), "model/stl"),
                  ("grid %d tris, OBJ" % len(tris), obj(verts, tris), "model/obj")]
        print("| model | file MB | upload ms | again ms | first render ms | cached ms | another view ms | store MB |")
        print("|---|---|---|---|---|---|---|---|")
        for name, data, kind in files:
            status, body, upload_ms = request(base + "/v1/models", data, kind)
            if status not in (200, 201):
                print(name, status, body[:300])
                continue
            info = json.loads(body)
            again = median([request(base + "/v1/models", data, kind)[2] for _ in range(args.repeat)])
            _, _, first = request(base + "/v1/render", scene(info["id"], [0, 0.5, 3]), "application/json")
            cached = median([request(base + "/v1/render", scene(info["id"], [0, 0.5, 3]), "application/json")[2]
                             for _ in range(args.repeat)])
            views = [request(base + "/v1/render", scene(info["id"], [0.1 * (k + 1), 0.5, 3]), "application/json")
                     for k in range(args.repeat)]
            if any(v[0] != 200 for v in views):
                print(name, "render failed", views[0][0], views[0][1][:300])
            hexid = info["id"].split(":")[1]
            store = sum(os.path.getsize(os.path.join(model_dir, hexid + ext)) for ext in (".orig", ".mesh", ".json"))
            print("| %s | %.1f | %.0f | %.1f | %.0f | %.1f | %.0f | %.1f |" % (
                name, len(data) / 1e6, upload_ms, again, first, cached, median([v[2] for v in views]), store / 1e6))
            if other:
                times = {base: [], other: []}
                for k in range(2 * args.repeat + 1):
                    for url in ((base, other) if k % 2 else (other, base)):
                        status, _, ms = request(url + "/v1/render", scene(info["id"], [-0.1 * (k + 1), 0.5, 3]),
                                                "application/json")
                        if status == 200:
                            times[url].append(ms)
                side_by_side.append((name, median(times[base]), median(times[other])))
        if side_by_side:
            print("\n| model | another view ms, --glint | --baseline | glint / baseline |\n|---|---|---|---|")
            for name, ours, theirs in side_by_side:
                print("| %s | %.1f | %.1f | %.2f |" % (name, ours, theirs, ours / theirs))
    finally:
        for server in servers:
            server.terminate()
            server.wait(timeout=60)
        shutil.rmtree(work, ignore_errors=True)


if __name__ == "__main__":
    sys.exit(main())
