# kubectl apply -k docker/k8s          (CPU nodes, Mesa llvmpipe)
# kubectl apply -k docker/k8s/gpu      (NVIDIA GPU nodes; see the README)
apiVersion: kustomize.config.k8s.io/v1beta1
kind: Kustomization
resources:
  - deployment.yaml
  - service.yaml
  - hpa.yaml
  - pdb.yaml
  - ingress.yaml
