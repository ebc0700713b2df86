#!/usr/bin/env python3
"""Peak memory of POST /v1/compare at the largest size (issue 11, item 3).

Starts `glint serve` (default limits, 2 workers) on loopback and sends, one
case after another:
  1x cold  one compare of two 4096x4096 scenes with a heat map (both rendered)
  1x warm  the same again (both images in the cache: the compare alone)
  2x cold  two concurrent compares of two other pairs
  2x warm  the same two again
For each it reports the peak RSS growth over the RSS just before, sampled
from /proc every 5 ms, of the server process alone (where compare decodes,
measures and encodes the heat map) and of the whole tree (plus its render
workers), with the statuses and the wall time.

Python 3 standard library only; 127.0.0.1 only.

  python3 bench/compare_memory.py --glint build/server/glint [-- --deadline-ms 300000]
"""
import argparse
import http.client
import json
import threading
import time

from glint_process import MIB, Server, descendants, rss


def scene(size, shininess, diffuse=1.0):
    return {"width": size, "height": size,
            "lights": [{"position": [1, 2, 3, 0], "diffuse": diffuse, "specular": 1}],
            "objects": [{"shape": "sphere", "material": {"color": [0.8, 0.3, 0.2], "specular": 1,
                                                         "shininess": shininess}}]}


class Sampler(threading.Thread):
    def __init__(self, pid):
        super().__init__(daemon=True)
        self.pid, self.done = pid, threading.Event()
        self.workers = descendants(pid)
        self.base_server, self.base_tree = rss(pid), self.tree()
        self.peak_server, self.peak_tree = self.base_server, self.base_tree

    def tree(self):
        return rss(self.pid) + sum(rss(worker) for worker in self.workers)

    def run(self):
        while not self.done.is_set():
            self.peak_server = max(self.peak_server, rss(self.pid))
            self.peak_tree = max(self.peak_tree, self.tree())
            time.sleep(0.005)


def compare(port, body, out, i):
    connection = http.client.HTTPConnection("127.0.0.1", port, timeout=120)
    connection.request("POST", "/v1/compare", body, {"Content-Type": "application/json"})
    response = connection.getresponse()
    data = response.read()
    out[i] = (response.status, len(data))
    connection.close()


def run_case(pid, port, bodies):
    time.sleep(0.5)
    sampler = Sampler(pid)
    sampler.start()
    out = [None] * len(bodies)
    start = time.monotonic()
    threads = [threading.Thread(target=compare, args=(port, body, out, i)) for i, body in enumerate(bodies)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    seconds = time.monotonic() - start
    time.sleep(0.2)
    sampler.done.set()
    sampler.join()
    return {"answers": out, "seconds": round(seconds, 2),
            "server_growth_mib": round((sampler.peak_server - sampler.base_server) / MIB),
            "tree_growth_mib": round((sampler.peak_tree - sampler.base_tree) / MIB),
            "server_rss_before_mib": round(sampler.base_server / MIB)}


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--glint", default="build/server/glint")
    parser.add_argument("--size", type=int, default=4096)
    parser.add_argument("serve_args", nargs="*", help="extra glint serve flags (after --), e.g. --deadline-ms 300000 "
                        "on a loaded machine, where a 4096x4096 render can take longer than the default 30 s")
    args = parser.parse_args()
    server = Server(args.glint, ["--workers", "2"] + args.serve_args, "compare_memory")
    try:
        server.wait_ready()
        body = lambda s1, s2: json.dumps({"a": scene(args.size, s1), "b": scene(args.size, s2), "heatmap": True})
        one = [body(40, 10)]
        two = [body(30, 20), body(50, 5)]
        for name, bodies in [("1x cold", one), ("1x warm", one), ("2x cold", two), ("2x warm", two)]:
            row = run_case(server.pid, server.port, bodies)
            print(json.dumps({"case": name, **row}), flush=True)
    finally:
        server.stop()


if __name__ == "__main__":
    main()
