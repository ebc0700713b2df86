# Node drains and upgrades take at most one replica away at a time.
apiVersion: policy/v1
kind: PodDisruptionBudget
metadata:
  name: glint
  labels:
    app.kubernetes.io/name: glint
spec:
  maxUnavailable: 1
  selector:
    matchLabels:
      app.kubernetes.io/name: glint
