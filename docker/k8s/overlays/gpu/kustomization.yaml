# glint on NVIDIA GPU nodes: the base with gpu-patch.yaml applied.
#   kubectl apply -k docker/k8s/overlays/gpu
apiVersion: kustomize.config.k8s.io/v1beta1
kind: Kustomization
resources:
  - ../../base
patches:
  - path: gpu-patch.yaml
    target:
      kind: Deployment
      name: glint
