#!/usr/bin/env python3
"""Checks a rendered kustomization (`kubectl kustomize DIR`, on stdin) for the
shared model store (docs/MODELS.md, "More than one replica"): every glint
container of every workload's pod template mounts, at the directory glint is
told to use (--model-dir, else GLINT_MODEL_DIR), a PersistentVolumeClaim of
the same output whose accessModes include ReadWriteMany, writable.
Prints one line per problem and exits 1 if there is any; needs PyYAML
(Debian: python3-yaml, installed by ./setup.sh test)."""
import sys

import yaml

WORKLOADS = {"Deployment", "StatefulSet", "DaemonSet", "ReplicaSet", "Job"}


def model_dir(container):
    args = list(container.get("command", [])) + list(container.get("args", []))
    for i, arg in enumerate(args):
        if arg == "--model-dir" and i + 1 < len(args):
            return args[i + 1], "--model-dir"
        if arg.startswith("--model-dir="):
            return arg.split("=", 1)[1], "--model-dir"
    for env in container.get("env", []):
        if env.get("name") == "GLINT_MODEL_DIR" and "value" in env:
            return env["value"], "GLINT_MODEL_DIR"
    return None, None


def main():
    docs = [d for d in yaml.safe_load_all(sys.stdin) if d]
    claims = {d["metadata"]["name"]: d for d in docs if d.get("kind") == "PersistentVolumeClaim"}
    problems, checked = [], 0
    for doc in docs:
        if doc.get("kind") not in WORKLOADS:
            continue
        name = f'{doc["kind"]}/{doc["metadata"]["name"]}'
        pod = doc["spec"]["template"]["spec"]
        volumes = {v["name"]: v for v in pod.get("volumes", [])}
        for container in pod.get("containers", []):
            if "glint" not in container.get("image", ""):
                continue
            checked += 1
            where = f'{name} container {container["name"]}'
            directory, source = model_dir(container)
            if directory is None:
                problems.append(f"{where}: glint is not told its model directory (--model-dir or GLINT_MODEL_DIR)")
                continue
            mounts = [m for m in container.get("volumeMounts", []) if m.get("mountPath", "").rstrip("/") == directory.rstrip("/")]
            if len(mounts) != 1:
                problems.append(f"{where}: {len(mounts)} volumes mounted at {directory} ({source}), expected 1")
                continue
            mount = mounts[0]
            if mount.get("readOnly") or mount.get("subPath"):
                problems.append(f"{where}: the model volume at {directory} is read-only or a subPath")
            volume = volumes.get(mount["name"], {})
            claim_name = volume.get("persistentVolumeClaim", {}).get("claimName")
            if claim_name is None:
                problems.append(f"{where}: {directory} is volume {mount['name']!r}, not a PersistentVolumeClaim")
                continue
            claim = claims.get(claim_name)
            if claim is None:
                problems.append(f"{where}: claim {claim_name!r} is not in the kustomization")
                continue
            modes = claim.get("spec", {}).get("accessModes", [])
            if "ReadWriteMany" not in modes:
                problems.append(f"{where}: claim {claim_name!r} has accessModes {modes}, expected ReadWriteMany "
                                "(replicas on several nodes share it)")
    if checked == 0:
        problems.append("no glint container in any workload")
    for problem in problems:
        print(problem)
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
