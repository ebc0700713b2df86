# The manifests every deployment shares. Apply an overlay, not this folder:
#   kubectl apply -k docker/k8s/overlays/cpu    (CPU nodes, Mesa llvmpipe)
#   kubectl apply -k docker/k8s/overlays/gpu    (NVIDIA GPU nodes; see docs/DEPLOYMENT.md)
# An overlay may not sit inside the base it includes (kustomize refuses the
# cycle), hence base/ and overlays/ side by side.
apiVersion: kustomize.config.k8s.io/v1beta1
kind: Kustomization
resources:
  - deployment.yaml
  - service.yaml
  - hpa.yaml
  - pdb.yaml
  - ingress.yaml
  - models-pvc.yaml
