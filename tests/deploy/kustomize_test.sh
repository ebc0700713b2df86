#!/usr/bin/env bash
# Renders every kustomization under docker/k8s with `kubectl kustomize` (no
# cluster needed) and checks what each overlay must produce (the model
# store's shared claim: tests/deploy/k8s_models_check.py). Exit 77 (CTest's
# SKIP_RETURN_CODE) with the reason when kubectl is not installed: Debian 12
# does not package it (it comes from Kubernetes' own apt repository).
#
#   tests/deploy/kustomize_test.sh            (KUBECTL picks the binary)
set -uo pipefail

root=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
kubectl=${KUBECTL:-kubectl}
if ! command -v "$kubectl" >/dev/null 2>&1; then
  echo "kustomize: SKIP: kubectl not found (not a Debian 12 package; install it from pkgs.k8s.io to run this test)"
  exit 77
fi
# The model-store check parses the YAML: without PyYAML that is a failure, not a skip.
if ! python3 -c 'import yaml' 2>/dev/null; then
  echo "kustomize: FAIL: python3 cannot import yaml (Debian: python3-yaml; ./setup.sh test installs it)"
  exit 1
fi

failed=0 passed=0
fail() { echo "kustomize: FAIL: $1"; failed=$((failed + 1)); }

# every kustomization, found rather than listed, so a new overlay is covered
mapfile -t dirs < <(cd "$root" && find docker/k8s -name kustomization.yaml -printf '%h\n' | sort)
((${#dirs[@]} >= 3)) || fail "expected base and the cpu and gpu overlays, found: ${dirs[*]}"

out=$(mktemp -d /tmp/glint-kustomize.XXXXXX)
trap 'rm -rf "$out"' EXIT
for d in "${dirs[@]}"; do
  name=${d//\//_}
  if ! "$kubectl" kustomize "$root/$d" >"$out/$name.yaml" 2>"$out/$name.err"; then
    fail "$d: $(cat "$out/$name.err")"
    continue
  fi
  # every overlay deploys the whole base: the six kinds, once each
  for kind in Deployment Service HorizontalPodAutoscaler PodDisruptionBudget Ingress PersistentVolumeClaim; do
    n=$(grep -c "^kind: $kind\$" "$out/$name.yaml")
    [[ $n == 1 ]] || fail "$d: $n x kind $kind, expected 1"
  done
  # the base's hardening survives every patch
  grep -q 'readOnlyRootFilesystem: true' "$out/$name.yaml" || fail "$d: lost readOnlyRootFilesystem"
  grep -q '/readyz' "$out/$name.yaml" || fail "$d: lost the readiness probe"
  # the shared model store: every replica's pod template mounts one
  # ReadWriteMany claim at the directory glint is told to use (docs/MODELS.md)
  if ! problems=$(python3 "$root/tests/deploy/k8s_models_check.py" <"$out/$name.yaml" 2>&1); then
    fail "$d: model store: ${problems//$'\n'/; }"
    continue
  fi
  passed=$((passed + 1))
done

# the model-store check fails where it must: a claim that is ReadWriteOnce, a
# mount elsewhere than GLINT_MODEL_DIR, glint told another directory
cpu=$out/docker_k8s_overlays_cpu.yaml
if [[ -s $cpu ]]; then
  for mutation in 's/ReadWriteMany/ReadWriteOnce/' 's|mountPath: /var/lib/glint/models|mountPath: /var/lib/glint/other|' \
                  's|value: /var/lib/glint/models|value: /srv/models|'; do
    sed "$mutation" "$cpu" | python3 "$root/tests/deploy/k8s_models_check.py" >/dev/null 2>&1 &&
      fail "k8s_models_check.py passed the cpu overlay changed by $mutation"
  done
fi

# what only the GPU overlay adds, and the CPU one must not
gpu=$out/docker_k8s_overlays_gpu.yaml cpu=$out/docker_k8s_overlays_cpu.yaml
if [[ -s $gpu ]]; then
  grep -q 'nvidia.com/gpu: 1' "$gpu" || fail "gpu: no nvidia.com/gpu limit"
  grep -q 'runtimeClassName: nvidia' "$gpu" || fail "gpu: no runtimeClassName"
  grep -A1 'name: GLINT_EGL_PLATFORM' "$gpu" | grep -q 'value: device' || fail "gpu: GLINT_EGL_PLATFORM is not device"
  grep -A1 'name: NVIDIA_DRIVER_CAPABILITIES' "$gpu" | grep -q 'graphics' || fail "gpu: no graphics capability"
else
  fail "docker/k8s/overlays/gpu did not render"
fi
if [[ -s $cpu ]]; then
  grep -q 'nvidia' "$cpu" && fail "cpu: mentions nvidia"
else
  fail "docker/k8s/overlays/cpu did not render"
fi

echo "kustomize: ${#dirs[@]} kustomizations rendered, $passed passed, $failed failed"
((failed == 0))
