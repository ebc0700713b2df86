# The shared model store (docs/MODELS.md): one volume that every replica
# mounts at its --model-dir, so a model uploaded through any pod renders on
# all of them, as compose's `models` volume does. ReadWriteMany because the
# replicas (3 to 12, hpa.yaml) spread over nodes: the cluster needs a storage
# class that offers it (NFS, CephFS, EFS, Filestore, Azure Files, ...); name
# it here or patch storageClassName in an overlay. Content addressing makes
# two pods storing the same file at once harmless. Size it above
# --model-store-bytes (1 GiB by default), past which glint evicts.
apiVersion: v1
kind: PersistentVolumeClaim
metadata:
  name: glint-models
  labels:
    app.kubernetes.io/name: glint
spec:
  accessModes: [ReadWriteMany]
  # storageClassName: nfs-client
  resources:
    requests:
      storage: 2Gi
