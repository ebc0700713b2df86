#!/usr/bin/env bash
# Peak RSS of `glint serve` and its workers for the largest render the
# defaults allow (4096x4096 phong, samples 1 PNG: --max-framebuffer-bytes'
# 192 MiB refuses more; SAMPLES=2 EXTRA="--max-framebuffer-bytes 4294967296"
# shows what the limit prevents),
# one at a time and two at once (distinct scenes, so no single-flight and no
# cache hit), as issue 11 item 3 asks: does it fit a replica's 2 GiB
# (docker/k8s/base/deployment.yaml)? Peak per process is /proc/PID/status
# VmHWM; their sum bounds the tree's peak from above.
#   bench/largest_render_rss.sh [build-dir]   (default: build)
set -euo pipefail
build=${1:-build}
glint="$build/server/glint"
port=$((20000 + RANDOM % 20000))
"$glint" serve --port "$port" --workers 2 --cache-bytes 0 ${EXTRA:-} 2>/tmp/glint-rss.log &
server=$!
trap 'kill $server 2>/dev/null; wait $server 2>/dev/null || true' EXIT
for _ in $(seq 1 120); do curl -sf "http://127.0.0.1:$port/readyz" >/dev/null && break; sleep 0.5; done
samples=${SAMPLES:-1}
scene() {
  echo "{\"width\": 4096, \"height\": 4096, \"samples\": $samples, \"shadeModel\": \"phong\", \"format\": \"${2:-png}\",
    \"background\": $1, \"objects\": [{\"shape\": \"sphere\", \"slices\": 512, \"stacks\": 512,
    \"material\": {\"specular\": 1, \"shininess\": 30}}]}"
}
tree_hwm() {
  local total=0 pids="$server $(cat /proc/$server/task/*/children)"
  for pid in $pids; do
    local kb; kb=$(awk '/VmHWM/ {print $2}' /proc/$pid/status)
    printf '  pid %-7s %-8s peak %6d MiB\n' "$pid" "$(tr -d '\0' </proc/$pid/comm)" $((kb / 1024))
    total=$((total + kb))
  done
  echo "  sum of peaks: $((total / 1024)) MiB"
}
render() {
  curl -s -o /dev/null -w "  HTTP %{http_code}, %{size_download} bytes, %{time_total} s\n" \
    -H 'Content-Type: application/json' -d "$(scene "$1" "$2")" "http://127.0.0.1:$port/v1/render"
}
echo "samples $samples; after start-up:"; tree_hwm
for format in ${FORMATS:-png png16}; do
  echo "one $format render:"; render 0.1 "$format"; tree_hwm
  echo "two $format renders at once:"
  render 0.2 "$format" & first=$!
  render 0.3 "$format" & second=$!
  wait $first $second; tree_hwm
done
