# glint on NVIDIA GPU nodes: the CPU deployment with gpu-patch.yaml applied.
apiVersion: kustomize.config.k8s.io/v1beta1
kind: Kustomization
resources:
  - ..
patches:
  - path: gpu-patch.yaml
    target:
      kind: Deployment
      name: glint
