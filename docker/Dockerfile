# syntax=docker/dockerfile:1
# glint's image: Debian 12, built in one stage, run from a slim one.
#
#   docker build -f docker/Dockerfile -t glint:local .          # from the repository root
#   docker run --rm -p 127.0.0.1:8080:8080 glint:local          # http://127.0.0.1:8080
#
# Stages: `build` (the -dev packages, CMake), `runtime` (the default: the
# shared libraries glint loads, curl for the health check, a non-root user),
# and `nginx` (Debian 12's nginx for docker/compose.yaml, the same 1.22.1
# that tests/deploy/run_cluster.sh runs).

ARG DEBIAN=debian:bookworm-slim

FROM ${DEBIAN} AS build
# setup.sh's build packages, less its test-only ones (GoogleTest, benchmark, GLU, freeglut).
RUN apt-get update \
 && DEBIAN_FRONTEND=noninteractive apt-get install -y --no-install-recommends \
      build-essential cmake pkg-config ca-certificates \
      libcpp-httplib-dev nlohmann-json3-dev libglm-dev libopenimageio-dev \
      libegl-dev libgl-dev libdeflate-dev libassimp-dev \
 && rm -rf /var/lib/apt/lists/*
WORKDIR /src
# Only what the build reads (docker/Dockerfile.dockerignore lets no more in).
COPY CMakeLists.txt ./
COPY cmake/ cmake/
COPY api/ api/
COPY renderer/ renderer/
COPY server/ server/
# presets/*.json and presets/models/ (the bundled models, api/bundled_models.h) are
# compiled into the binary: the image needs no model file or volume for the presets.
COPY presets/ presets/
RUN cmake -S /src -B /build -DCMAKE_BUILD_TYPE=RelWithDebInfo -DBUILD_TESTING=OFF \
 && cmake --build /build --target glint -j"$(nproc)" \
 && install -D -s -m 0755 /build/server/glint /out/glint

FROM ${DEBIAN} AS nginx
RUN apt-get update \
 && DEBIAN_FRONTEND=noninteractive apt-get install -y --no-install-recommends nginx \
 && rm -rf /var/lib/apt/lists/*
# Runs as www-data on port 8080 with everything writable under /tmp/nginx
# (the root filesystem can be read-only). docker/compose.yaml mounts
# docker/nginx.conf and its two includes into /etc/glint-nginx/.
USER www-data
EXPOSE 8080
STOPSIGNAL SIGQUIT
CMD ["/bin/sh", "-c", "mkdir -p /tmp/nginx && exec nginx -p /tmp/nginx/ -c /etc/glint-nginx/nginx.conf -e stderr -g 'daemon off; pid /tmp/nginx/nginx.pid;'"]

# The last stage, the default target: the glint image.
FROM ${DEBIAN} AS runtime
# Each is what `ldd glint` or Mesa's EGL loader needs at run time, no more:
#   libcpp-httplib0.11 libopenimageio2.4 libdeflate0  glint's own NEEDED libraries
#   libassimp5                                        (model import, docs/MODELS.md)
#   libegl1 libopengl0 libglvnd0                      GLVND: libEGL, libOpenGL, libGLdispatch
#   libegl-mesa0 libgl1-mesa-dri                      Mesa's EGL vendor and llvmpipe
#                                                     (swrast_dri.so), dlopened; on NVIDIA
#                                                     the container toolkit mounts
#                                                     libEGL_nvidia and its vendor file
#   curl                                              HEALTHCHECK
RUN apt-get update \
 && DEBIAN_FRONTEND=noninteractive apt-get install -y --no-install-recommends \
      libcpp-httplib0.11 libopenimageio2.4 libdeflate0 libassimp5 \
      libegl1 libopengl0 libglvnd0 libegl-mesa0 libgl1-mesa-dri \
      curl \
 && rm -rf /var/lib/apt/lists/* \
 && useradd --system --uid 10001 --user-group --home-dir /home/glint --create-home --shell /usr/sbin/nologin glint \
 && install -d -o glint -g glint /var/lib/glint/models
COPY --from=build /out/glint /usr/local/bin/glint
COPY web/ /usr/local/share/glint/web/
# Fail the build, not the first request, if a shared library is missing.
RUN ! ldd /usr/local/bin/glint | grep 'not found' && glint --version

USER 10001:10001
WORKDIR /home/glint
# Every `glint serve` flag is also an environment variable (--workers is
# GLINT_WORKERS, --max-body GLINT_MAX_BODY, ...); a flag given in CMD wins.
# Mesa's shader cache goes to /tmp so that the root filesystem can be read-only;
# the model store to /var/lib/glint/models, a volume every replica shares (docs/MODELS.md).
ENV GLINT_PORT=8080 \
    GLINT_WEB_ROOT=/usr/local/share/glint/web \
    GLINT_MODEL_DIR=/var/lib/glint/models \
    MESA_SHADER_CACHE_DIR=/tmp/mesa-shader-cache
EXPOSE 8080
# glint has no health-check subcommand: curl its /healthz.
HEALTHCHECK --interval=10s --timeout=3s --start-period=30s --retries=3 \
  CMD curl -fsS -o /dev/null "http://127.0.0.1:${GLINT_PORT}/healthz" || exit 1
# SIGTERM (Docker's and Kubernetes' stop signal) makes glint serve stop
# accepting, finish what is in flight and stop its workers.
ENTRYPOINT ["/usr/local/bin/glint"]
CMD ["serve", "--host", "0.0.0.0"]
