# uav-handover on a Near-RT RIC's Kubernetes cluster (namespace ricxapp, as O-RAN SC deploys
# xApps). Without the onboarder: kubectl apply -f deploy/uav-handover.yaml
# With it: dms_cli onboard xapp-descriptor.json deploy/controls-schema.json (see deploy/README.md).
apiVersion: v1
kind: ConfigMap
metadata:
  name: configmap-ricxapp-uav-handover-appconfig
  namespace: ricxapp
data:
  # The O-RAN SC platform mounts the descriptor here and sets CONFIG_FILE; the xApp reads
  # `controls` from it.
  config-file.json: |
    {
      "name": "uav-handover",
      "version": "0.1.0",
      "controls": {
        "policy": "ddqn",
        "e2_listen": "0.0.0.0:36421",
        "http_listen": "0.0.0.0:8080",
        "report_period_ms": 100,
        "control_timeout_ms": 2000,
        "unplanned_ues": "ignore"
      }
    }
---
apiVersion: apps/v1
kind: Deployment
metadata:
  name: ricxapp-uav-handover
  namespace: ricxapp
  labels: {app: ricxapp-uav-handover}
spec:
  replicas: 1 # sessions live in memory: one replica per set of E2 nodes
  selector:
    matchLabels: {app: ricxapp-uav-handover}
  template:
    metadata:
      labels: {app: ricxapp-uav-handover}
      annotations:
        prometheus.io/scrape: "true"
        prometheus.io/path: /ric/v1/metrics
        prometheus.io/port: "8080"
    spec:
      securityContext: {runAsNonRoot: true, runAsUser: 10001}
      # Service links would add UAV_HANDOVER_*-like variables; the xApp refuses unknown
      # UAV_HANDOVER_<KEY> variables (a typo must not pass silently), so keep them out.
      enableServiceLinks: false
      containers:
        - name: uav-handover
          image: ghcr.io/uav-handover/uav-handover:0.1.0
          args: ["serve"]
          env:
            - {name: CONFIG_FILE, value: /opt/ric/config/config-file.json}
            - {name: RUST_LOG, value: info}
          ports:
            - {name: e2-grpc, containerPort: 36421, protocol: TCP}
            - {name: http, containerPort: 8080, protocol: TCP}
          livenessProbe:
            httpGet: {path: /ric/v1/health/alive, port: 8080}
            initialDelaySeconds: 5
            periodSeconds: 15
          readinessProbe:
            httpGet: {path: /ric/v1/health/ready, port: 8080}
            initialDelaySeconds: 5
            periodSeconds: 15
          resources:
            requests: {cpu: 500m, memory: 256Mi}
            limits: {cpu: "2", memory: 1Gi}
          volumeMounts:
            - {name: config, mountPath: /opt/ric/config, readOnly: true}
      volumes:
        - name: config
          configMap: {name: configmap-ricxapp-uav-handover-appconfig}
---
apiVersion: v1
kind: Service
metadata:
  name: service-ricxapp-uav-handover-grpc
  namespace: ricxapp
spec:
  selector: {app: ricxapp-uav-handover}
  ports:
    - {name: e2-grpc, port: 36421, targetPort: 36421, protocol: TCP, appProtocol: grpc}
---
apiVersion: v1
kind: Service
metadata:
  name: service-ricxapp-uav-handover-http
  namespace: ricxapp
spec:
  selector: {app: ricxapp-uav-handover}
  ports:
    - {name: http, port: 8080, targetPort: 8080, protocol: TCP}
