# Three glint replicas behind nginx, one port for users:
#
#   docker compose -f docker/compose.yaml up --build     # then http://127.0.0.1:8080
#
# nginx runs docker/nginx.conf (least_conn, keepalive, retries on error,
# timeout and 503), the same file tests/deploy/run_cluster.sh runs without
# Docker. The replicas publish no port: only nginx is reachable from outside.
name: glint

services:
  glint:
    build:
      context: ..
      dockerfile: docker/Dockerfile
      target: runtime
    image: glint:local
    deploy:
      replicas: 3
      resources:
        limits:
          cpus: "2"
          memory: 2g
    environment:
      # One render worker per replica: on one host, three replicas with one
      # worker per core each would only fight over the same cores.
      GLINT_WORKERS: ${GLINT_WORKERS:-1}
      GLINT_LOG_FORMAT: json
      # Every replica reads and writes one model store (docs/MODELS.md): a
      # model uploaded through any replica renders on all of them.
      GLINT_MODEL_DIR: /var/lib/glint/models
      # GLINT_EGL_PLATFORM: device      # on a GPU host; see docs/DEPLOYMENT.md, GPU nodes
    init: true
    read_only: true
    tmpfs:
      - /tmp
    volumes:
      - models:/var/lib/glint/models
    cap_drop: [ALL]
    security_opt: ["no-new-privileges:true"]
    restart: unless-stopped
    # The image's HEALTHCHECK (curl /healthz) decides "healthy".
    expose: ["8080"]

  nginx:
    build:
      context: ..
      dockerfile: docker/Dockerfile
      target: nginx
    image: glint-nginx:local
    ports:
      - "${GLINT_PUBLISH:-127.0.0.1:8080}:8080"
    volumes:
      - ./nginx.conf:/etc/glint-nginx/nginx.conf:ro
      - ./nginx/glint-upstreams.conf:/etc/glint-nginx/glint-upstreams.conf:ro
      - ./nginx/glint-listen.conf:/etc/glint-nginx/glint-listen.conf:ro
    # nginx resolves `glint` to the replicas' addresses once, when it starts:
    # start it after all three are healthy, and restart it after scaling
    # (docker compose up --scale glint=5 ... && docker compose restart nginx).
    depends_on:
      glint:
        condition: service_healthy
    read_only: true
    tmpfs:
      - /tmp
    cap_drop: [ALL]
    security_opt: ["no-new-privileges:true"]
    restart: unless-stopped

volumes:
  # The shared model store; the image's /var/lib/glint/models (owned by the
  # glint user) seeds its ownership. On several hosts: a network volume.
  models:
