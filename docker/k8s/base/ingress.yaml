# Optional: users through ingress-nginx, with docker/nginx.conf's policy as
# annotations: retry a refused or dropped connection, a timeout or a 503 on
# another pod (POST /v1/render is safe to resend: a render has no side
# effects), at most 3 tries within 15 s; glint's body limit; read timeout
# above glint's 30 s deadline. ingress-nginx keeps upstream connections alive
# and balances per request ("ewma": it has no least_conn).
apiVersion: networking.k8s.io/v1
kind: Ingress
metadata:
  name: glint
  labels:
    app.kubernetes.io/name: glint
  annotations:
    nginx.ingress.kubernetes.io/load-balance: ewma
    nginx.ingress.kubernetes.io/proxy-next-upstream: "error timeout http_503 non_idempotent"
    nginx.ingress.kubernetes.io/proxy-next-upstream-tries: "3"
    nginx.ingress.kubernetes.io/proxy-next-upstream-timeout: "15"
    nginx.ingress.kubernetes.io/proxy-body-size: 4m
    nginx.ingress.kubernetes.io/proxy-connect-timeout: "2"
    nginx.ingress.kubernetes.io/proxy-read-timeout: "35"
    nginx.ingress.kubernetes.io/proxy-send-timeout: "35"
spec:
  ingressClassName: nginx
  rules:
    - http:
        paths:
          - path: /
            pathType: Prefix
            backend:
              service:
                name: glint
                port:
                  name: http
