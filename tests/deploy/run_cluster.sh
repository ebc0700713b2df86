#!/usr/bin/env bash
# docker/compose.yaml's topology without Docker: N `glint serve` replicas on
# loopback ports behind a private nginx that runs docker/nginx.conf itself.
#
#   tests/deploy/run_cluster.sh [--replicas N] [--port P] [--dir DIR] [-- glint serve flags...]
#
# Everything lives in DIR (default: a new /tmp/glint-cluster.XXXXXX): nginx's
# prefix, config, pid file and logs, and each replica's output. When all are
# up it writes DIR/cluster.env (NGINX_PORT, NGINX_PID, REPLICA_PORTS,
# REPLICA_PIDS, WORKER_PIDS, READY=1), prints the URL, and waits. SIGINT or
# SIGTERM stops everything it started; a replica that dies meanwhile (the
# scale-out test kills one) does not stop the others.
#
# GLINT_BIN: the glint binary (default build/server/glint; relative to the
# repository root). NGINX_BIN: nginx (default: nginx on PATH, else /usr/sbin/nginx;
# Debian package `nginx`). Loopback only: nothing listens beyond 127.0.0.1.
set -euo pipefail

root=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
replicas=3
port=0
dir=""
serve_flags=()
while (($#)); do
  case "$1" in
    --replicas) replicas=$2; shift 2 ;;
    --port) port=$2; shift 2 ;;
    --dir) dir=$2; shift 2 ;;
    --) shift; serve_flags=("$@"); break ;;
    -h|--help) sed -n '2,18p' "$0" | sed 's/^# \{0,1\}//'; exit 0 ;;
    *) echo "run_cluster: unknown argument $1 (see --help)" >&2; exit 2 ;;
  esac
done

glint=${GLINT_BIN:-build/server/glint}
[[ $glint = /* ]] || glint=$root/$glint
nginx=${NGINX_BIN:-$(command -v nginx || echo /usr/sbin/nginx)}
[[ -x $glint ]] || { echo "run_cluster: no glint binary at $glint (build it, or set GLINT_BIN)" >&2; exit 2; }
[[ -x $nginx ]] || { echo "run_cluster: no nginx at $nginx (apt-get install -y nginx, or set NGINX_BIN)" >&2; exit 2; }
command -v curl >/dev/null || { echo "run_cluster: needs curl" >&2; exit 2; }
[[ -n $dir ]] || dir=$(mktemp -d /tmp/glint-cluster.XXXXXX)
mkdir -p "$dir/nginx"
dir=$(cd "$dir" && pwd)
rm -f "$dir/cluster.env"

replica_pids=()
replica_ports=()
worker_pids=()
nginx_pid=""
sleep_pid=""

log() { echo "run_cluster: $*" >&2; }

# A pid still running the program we started (not a reused pid).
ours() { [[ -r /proc/$1/cmdline ]] && tr '\0' ' ' <"/proc/$1/cmdline" | grep -q -- "$2"; }

stop_all() {
  trap - EXIT INT TERM
  local pid deadline
  if [[ -n $sleep_pid ]]; then kill "$sleep_pid" 2>/dev/null || true; fi
  if [[ -n $nginx_pid ]]; then kill -TERM "$nginx_pid" 2>/dev/null || true; fi
  for pid in "${replica_pids[@]}"; do kill -TERM "$pid" 2>/dev/null || true; done
  # glint serve finishes in-flight requests, then its workers exit on EOF.
  deadline=$((SECONDS + 10))
  for pid in $nginx_pid "${replica_pids[@]}" "${worker_pids[@]}"; do
    while kill -0 "$pid" 2>/dev/null && ((SECONDS < deadline)); do sleep 0.1; done
  done
  for pid in $nginx_pid "${replica_pids[@]}"; do kill -KILL "$pid" 2>/dev/null || true; done
  for pid in "${worker_pids[@]}"; do
    if ours "$pid" "glint worker"; then kill -KILL "$pid" 2>/dev/null || true; fi
  done
  wait 2>/dev/null || true
  log "stopped (logs in $dir)"
}
trap stop_all EXIT
trap 'exit 130' INT
trap 'exit 143' TERM

# Waits for the line "listening on http://127.0.0.1:PORT" and echoes PORT.
wait_for_port() {
  local pid=$1 out=$2 deadline=$((SECONDS + 60)) found
  while ((SECONDS < deadline)); do
    found=$(sed -n 's|^glint serve: listening on http://127\.0\.0\.1:\([0-9]*\) .*|\1|p' "$out")
    [[ -n $found ]] && { echo "$found"; return 0; }
    kill -0 "$pid" 2>/dev/null || return 1
    sleep 0.05
  done
  return 1
}

wait_for_200() {
  local url=$1 deadline=$((SECONDS + ${2:-60}))
  while ((SECONDS < deadline)); do
    [[ $(curl -s -o /dev/null -w '%{http_code}' --max-time 2 "$url") == 200 ]] && return 0
    sleep 0.1
  done
  return 1
}

# 1. The replicas: --port 0 lets each take a free port (no race), --workers 1
#    each as in compose.
for ((i = 1; i <= replicas; i++)); do
  "$glint" serve --host 127.0.0.1 --port 0 --workers 1 "${serve_flags[@]}" \
    >"$dir/replica-$i.out" 2>"$dir/replica-$i.log" &
  replica_pids+=($!)
done
for ((i = 1; i <= replicas; i++)); do
  pid=${replica_pids[i - 1]}
  if ! p=$(wait_for_port "$pid" "$dir/replica-$i.out"); then
    log "replica $i did not start:"; cat "$dir/replica-$i.out" "$dir/replica-$i.log" >&2; exit 1
  fi
  replica_ports+=("$p")
done
for ((i = 1; i <= replicas; i++)); do
  wait_for_200 "http://127.0.0.1:${replica_ports[i - 1]}/readyz" || {
    log "replica $i never became ready:"; tail -20 "$dir/replica-$i.log" >&2; exit 1; }
  for pid in $(pgrep -P "${replica_pids[i - 1]}" || true); do worker_pids+=("$pid"); done
done

# 2. nginx: docker/nginx.conf as it is, with this deployment's two includes.
#    The server-line parameters (max_fails, fail_timeout) are copied from the
#    compose deployment's upstream file so that both use one policy.
conf=$dir/nginx
cp "$root/docker/nginx.conf" "$conf/nginx.conf"
params=$(sed -n 's/^server glint:8080 \(.*\);$/\1/p' "$root/docker/nginx/glint-upstreams.conf")
[[ -n $params ]] || { log "cannot read the server parameters from docker/nginx/glint-upstreams.conf"; exit 1; }
: >"$conf/glint-upstreams.conf"
for p in "${replica_ports[@]}"; do echo "server 127.0.0.1:$p $params;" >>"$conf/glint-upstreams.conf"; done

free_port() { python3 -c 'import socket; s=socket.socket(); s.bind(("127.0.0.1",0)); print(s.getsockname()[1])'; }
nginx_args=(-p "$conf/" -c "$conf/nginx.conf" -e "$conf/error.log" -g "daemon off; pid $conf/nginx.pid;")
for attempt in 1 2 3 4 5; do
  listen_port=$port
  ((listen_port != 0)) || listen_port=$(free_port)
  printf 'listen 127.0.0.1:%s;\naccess_log %s glint;\n' "$listen_port" "$conf/access.log" >"$conf/glint-listen.conf"
  "$nginx" -t -q "${nginx_args[@]}" 2>>"$conf/error.log" || {
    log "nginx -t rejected the configuration:"; cat "$conf/error.log" >&2; exit 1; }
  "$nginx" "${nginx_args[@]}" 2>>"$conf/error.log" &
  nginx_pid=$!
  if wait_for_200 "http://127.0.0.1:$listen_port/readyz" 10; then break; fi
  kill -TERM "$nginx_pid" 2>/dev/null || true
  wait "$nginx_pid" 2>/dev/null || true
  nginx_pid=""
  if ((port != 0 || attempt == 5)); then log "nginx did not start:"; tail -5 "$conf/error.log" >&2; exit 1; fi
done

{
  echo "CLUSTER_DIR=$dir"
  echo "NGINX_PORT=$listen_port"
  echo "NGINX_PID=$nginx_pid"
  echo "REPLICA_PORTS=(${replica_ports[*]})"
  echo "REPLICA_PIDS=(${replica_pids[*]})"
  echo "WORKER_PIDS=(${worker_pids[*]})"
  echo "READY=1"
} >"$dir/cluster.env.tmp"
mv "$dir/cluster.env.tmp" "$dir/cluster.env"
log "ready: http://127.0.0.1:$listen_port -> replicas on ports ${replica_ports[*]} (state in $dir/cluster.env)"

# 3. Wait for a signal; `sleep & wait` lets the traps run at once.
while true; do
  sleep 3600 &
  sleep_pid=$!
  wait "$sleep_pid" || true
done
