# glint on CPU nodes (Mesa llvmpipe): the base as it is.
#   kubectl apply -k docker/k8s/overlays/cpu
apiVersion: kustomize.config.k8s.io/v1beta1
kind: Kustomization
resources:
  - ../../base
