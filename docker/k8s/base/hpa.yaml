# Rendering is CPU work on llvmpipe: scale on CPU, 3 to 12 replicas. Scale up
# fast, down slowly (a new pod costs an EGL start and cold shader caches).
apiVersion: autoscaling/v2
kind: HorizontalPodAutoscaler
metadata:
  name: glint
  labels:
    app.kubernetes.io/name: glint
spec:
  scaleTargetRef:
    apiVersion: apps/v1
    kind: Deployment
    name: glint
  minReplicas: 3
  maxReplicas: 12
  metrics:
    - type: Resource
      resource:
        name: cpu
        target:
          type: Utilization
          averageUtilization: 70
  behavior:
    scaleUp:
      stabilizationWindowSeconds: 0
      policies:
        - type: Percent
          value: 100
          periodSeconds: 30
    scaleDown:
      stabilizationWindowSeconds: 300
      policies:
        - type: Pods
          value: 1
          periodSeconds: 60
