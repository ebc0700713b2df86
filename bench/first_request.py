#!/usr/bin/env python3
"""First-request latency of a cold worker process (docs/PERFORMANCE.md).

Runs build/bench/glint_first_request as a new process each time, with and
without Renderer::warm_up(), under three states of Mesa's on-disk shader
cache: disabled (MESA_SHADER_CACHE_DISABLE=true), and primed (a private
MESA_SHADER_CACHE_DIR filled by one earlier run). Prints medians over
--runs processes: start-up, warm-up, and each preset's first and second
render+encode.

  python3 bench/first_request.py --build build-perf [--runs 5]
"""
import argparse
import json
import os
import statistics
import subprocess
import tempfile

SOURCE = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
PRESETS = ("sphere", "teddy-bear", "spotlight-square")


def run(binary, warm_up, env):
    command = [binary] + (["--warm-up"] if warm_up else [])
    for p in PRESETS:
        command += ["--preset", p]
    out = subprocess.run(command, env=env, capture_output=True, text=True, timeout=300, check=True)
    return json.loads(out.stdout)


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--build", default=os.path.join(SOURCE, "build-perf"))
    parser.add_argument("--runs", type=int, default=5)
    args = parser.parse_args()
    binary = os.path.join(args.build, "bench", "glint_first_request")

    with tempfile.TemporaryDirectory(prefix="glint-shader-cache-") as cache_dir:
        disabled = dict(os.environ, MESA_SHADER_CACHE_DISABLE="true")
        primed = dict(os.environ, MESA_SHADER_CACHE_DIR=cache_dir)
        primed.pop("MESA_SHADER_CACHE_DISABLE", None)
        run(binary, True, primed)  # fills the cache with every warm-up program
        print("| shader cache | warm_up() | start-up ms | warm-up ms | " +
              " | ".join(f"{p} first ms | {p} second ms" for p in PRESETS) + " |")
        print("|---" * (4 + 2 * len(PRESETS)) + "|")
        for cache_name, env in (("disabled", disabled), ("primed", primed)):
            for warm_up in (False, True):
                runs = [run(binary, warm_up, env) for _ in range(args.runs)]
                med = lambda f: statistics.median(f(r) for r in runs)
                cells = [cache_name, "yes" if warm_up else "no", f"{med(lambda r: r['startup_ms']):.0f}",
                         f"{med(lambda r: r['warm_up_ms']):.0f}" if warm_up else "-"]
                for p in PRESETS:
                    cells += [f"{med(lambda r: r[p]['first_ms']):.1f}", f"{med(lambda r: r[p]['second_ms']):.1f}"]
                print("| " + " | ".join(cells) + " |", flush=True)


if __name__ == "__main__":
    main()
