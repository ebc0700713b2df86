# One stable address for the replicas. A Service balances connections, not
# requests: put a request-level balancer in front for users (ingress.yaml, or
# nginx with docker/nginx.conf), or keep-alive clients stick to one pod.
apiVersion: v1
kind: Service
metadata:
  name: glint
  labels:
    app.kubernetes.io/name: glint
spec:
  type: ClusterIP
  selector:
    app.kubernetes.io/name: glint
  ports:
    - name: http
      port: 80
      targetPort: http
