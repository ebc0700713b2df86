# One GPU per pod through the NVIDIA device plugin; the NVIDIA container
# runtime mounts the driver's libEGL_nvidia and its GLVND vendor file only
# when the "graphics" capability is asked for (EGL needs it; "utility" adds
# nvidia-smi). GLINT_EGL_PLATFORM=device makes a pod that got no hardware
# EGL device fail its readiness instead of quietly rendering on llvmpipe.
apiVersion: apps/v1
kind: Deployment
metadata:
  name: glint
spec:
  template:
    spec:
      # The RuntimeClass the NVIDIA GPU Operator / container toolkit installs;
      # drop this line where nvidia is the node's default runtime.
      runtimeClassName: nvidia
      tolerations:
        - key: nvidia.com/gpu
          operator: Exists
          effect: NoSchedule
      containers:
        - name: glint
          env:
            - name: NVIDIA_DRIVER_CAPABILITIES
              value: graphics,utility
            - name: GLINT_EGL_PLATFORM
              value: device
            # Workers share the one GPU; the CPU still encodes the PNGs.
            - name: GLINT_WORKERS
              value: "2"
          resources:
            limits:
              nvidia.com/gpu: 1
