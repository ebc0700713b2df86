#!/usr/bin/env bash
# The scale-out test: three glint replicas behind nginx (run_cluster.sh, with
# docker/nginx.conf), a bounded render load through nginx, one replica
# SIGKILLed midway. Passes when every request got 200 and a valid PNG, every
# replica served renders, and it all finished in time. Loopback only; leaves
# no process behind. The last line is "scale-out: N passed, N failed".
#
#   tests/deploy/scale_out_test.sh            (GLINT_BIN, NGINX_BIN as for run_cluster.sh)
#   SCALE_OUT_REQUESTS=300 SCALE_OUT_SECOND_WAVE=100 SCALE_OUT_CONCURRENCY=8
#   SCALE_OUT_KEEP=1 (keep the logs in /tmp/glint-scaleout.*)
set -uo pipefail

here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
root=$(cd "$here/../.." && pwd)
requests=${SCALE_OUT_REQUESTS:-300}
concurrency=${SCALE_OUT_CONCURRENCY:-8}
dir=$(mktemp -d /tmp/glint-scaleout.XXXXXX)
cluster_pid=""
started=$SECONDS

finish() {
  local rc=$1 pid leftover=""
  trap - EXIT INT TERM
  if [[ -n $cluster_pid ]]; then
    kill -TERM "$cluster_pid" 2>/dev/null
    wait "$cluster_pid" 2>/dev/null
  fi
  # run_cluster.sh stops what it started; make sure, by pid, that it did.
  if [[ -r $dir/cluster.env ]]; then
    # shellcheck disable=SC1091
    source "$dir/cluster.env"
    for pid in "$NGINX_PID" "${REPLICA_PIDS[@]}" "${WORKER_PIDS[@]}"; do
      for _ in $(seq 50); do kill -0 "$pid" 2>/dev/null || break; sleep 0.1; done
      if kill -0 "$pid" 2>/dev/null; then leftover+=" $pid"; kill -KILL "$pid" 2>/dev/null; fi
    done
  fi
  if [[ -n $leftover ]]; then
    echo "scale-out: FAIL: processes left running after the cluster stopped:$leftover"
    rc=1
  fi
  if ((rc == 0)) && [[ -z ${SCALE_OUT_KEEP:-} ]]; then rm -rf "$dir"; else echo "scale-out: logs in $dir"; fi
  echo "scale-out: took $((SECONDS - started)) s"
  if ((rc == 0)); then echo "scale-out: 1 passed, 0 failed"; else echo "scale-out: 0 passed, 1 failed"; fi
  exit "$rc"
}
trap 'finish 1' EXIT
trap 'finish 130' INT
trap 'finish 143' TERM

command -v python3 >/dev/null || { echo "scale-out: needs python3"; exit 1; }
"$here/run_cluster.sh" --replicas 3 --dir "$dir" >"$dir/cluster.log" 2>&1 &
cluster_pid=$!
for _ in $(seq 600); do
  [[ -r $dir/cluster.env ]] && break
  kill -0 "$cluster_pid" 2>/dev/null || break
  sleep 0.1
done
if [[ ! -r $dir/cluster.env ]]; then
  echo "scale-out: FAIL: the cluster did not come up:"; cat "$dir/cluster.log"
  exit 1
fi
# shellcheck disable=SC1091
source "$dir/cluster.env"
echo "scale-out: nginx on 127.0.0.1:$NGINX_PORT, replicas on ${REPLICA_PORTS[*]} (pids ${REPLICA_PIDS[*]})"

# The second replica dies with SIGKILL when 40 % of the answers are in; a
# second wave follows once nginx's fail_timeout lets it try the dead one again.
revisit=$(sed -n 's/.*fail_timeout=\([0-9]*\)s.*/\1/p' "$root/docker/nginx/glint-upstreams.conf")
python3 "$here/scale_out_load.py" \
  --url "http://127.0.0.1:$NGINX_PORT" --requests "$requests" --concurrency "$concurrency" --time-limit 60 \
  --presets "$root/presets" \
  --kill-pid "${REPLICA_PIDS[1]}" --kill-metrics "http://127.0.0.1:${REPLICA_PORTS[1]}/metrics" --kill-at 0.4 \
  --second-wave "${SCALE_OUT_SECOND_WAVE:-100}" --revisit-after "${revisit:-5}" \
  --metrics "http://127.0.0.1:${REPLICA_PORTS[0]}/metrics" --metrics "http://127.0.0.1:${REPLICA_PORTS[2]}/metrics" \
  --access-log "$dir/nginx/access.log" --error-log "$dir/nginx/error.log"
finish $?
