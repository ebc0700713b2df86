# glint as identical replicas; their one state, the model store, is a shared
# volume (models-pvc.yaml). Each pod: one `glint serve` with
# GLINT_WORKERS render worker processes, non-root, read-only root filesystem.
apiVersion: apps/v1
kind: Deployment
metadata:
  name: glint
  labels:
    app.kubernetes.io/name: glint
spec:
  replicas: 3
  selector:
    matchLabels:
      app.kubernetes.io/name: glint
  strategy:
    type: RollingUpdate
    rollingUpdate:
      maxSurge: 1
      maxUnavailable: 0
  template:
    metadata:
      labels:
        app.kubernetes.io/name: glint
    spec:
      # Longer than glint's deadline (--deadline-ms, 30 s): on SIGTERM glint
      # stops accepting and finishes what is in flight.
      terminationGracePeriodSeconds: 45
      securityContext:
        runAsNonRoot: true
        runAsUser: 10001
        runAsGroup: 10001
        fsGroup: 10001  # the model volume writable by glint (where the volume honours it)
        seccompProfile:
          type: RuntimeDefault
      topologySpreadConstraints:
        - maxSkew: 1
          topologyKey: kubernetes.io/hostname
          whenUnsatisfiable: ScheduleAnyway
          labelSelector:
            matchLabels:
              app.kubernetes.io/name: glint
      containers:
        - name: glint
          image: glint:local  # docker build -f docker/Dockerfile -t <registry>/glint:<tag> .
          imagePullPolicy: IfNotPresent
          args: ["serve", "--host", "0.0.0.0"]
          ports:
            - name: http
              containerPort: 8080
          env:
            # Say it: inside a container glint would count the node's cores,
            # not this pod's CPU limit. One worker per CPU of the limit.
            - name: GLINT_WORKERS
              value: "2"
            - name: GLINT_PORT
              value: "8080"
            - name: GLINT_LOG_FORMAT
              value: json
            # The model store, shared by every replica: the claim mounted
            # below (models-pvc.yaml; docs/MODELS.md).
            - name: GLINT_MODEL_DIR
              value: /var/lib/glint/models
            # One import at a time may add this much (docs/MODELS.md): under
            # the 2Gi limit beside the workers. It takes binary STL/PLY/.glb
            # files of ~30 MiB and OBJ of ~25 MiB; past it, 422
            # import_memory_exceeded, never an OOM-killed replica.
            - name: GLINT_MAX_IMPORT_MEMORY
              value: "1073741824"
          resources:
            # An idle process with an llvmpipe EGL display is ~200 MB RSS, and
            # there are 1 + GLINT_WORKERS of them; a 4096x4096 float render
            # needs a few hundred MB more in its worker.
            requests:
              cpu: "1"
              memory: 768Mi
            limits:
              cpu: "2"
              memory: 2Gi
          # Ready: every render worker is up (503 until then; at SIGTERM the
          # listener closes, so the probe is refused while requests drain).
          # Alive: the HTTP server answers.
          startupProbe:
            httpGet: {path: /healthz, port: http}
            periodSeconds: 2
            failureThreshold: 30
          readinessProbe:
            httpGet: {path: /readyz, port: http}
            periodSeconds: 5
            timeoutSeconds: 2
            failureThreshold: 2
          livenessProbe:
            httpGet: {path: /healthz, port: http}
            periodSeconds: 10
            timeoutSeconds: 3
            failureThreshold: 3
          lifecycle:
            # Leave time for the Service's endpoints to drop this pod before
            # glint gets SIGTERM and stops accepting.
            preStop:
              exec:
                command: ["sleep", "5"]
          securityContext:
            allowPrivilegeEscalation: false
            readOnlyRootFilesystem: true
            capabilities:
              drop: [ALL]
          volumeMounts:
            - name: tmp  # MESA_SHADER_CACHE_DIR=/tmp/mesa-shader-cache
              mountPath: /tmp
            - name: models  # GLINT_MODEL_DIR: writable, shared by every replica
              mountPath: /var/lib/glint/models
      volumes:
        - name: tmp
          emptyDir:
            sizeLimit: 256Mi
        - name: models
          persistentVolumeClaim:
            claimName: glint-models
