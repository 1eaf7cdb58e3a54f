# uav-handover on a Near-RT RIC's Kubernetes cluster (namespace ricxapp, as O-RAN SC deploys
# xApps). Without the onboarder: kubectl apply -f deploy/uav-handover.yaml
# With it: dms_cli onboard xapp-descriptor.json deploy/controls-schema.json (see deploy/README.md).
# E2: the xApp's only E2 path is SD-RAN's E2T northbound API (`e2t_address`, `topo_address`);
# it speaks no RMR, so on an O-RAN SC RIC alone no E2 node reports to it (A1, REST and metrics
# work; a warning at start-up says so). On SD-RAN use deploy/sd-ran/uav-handover.yaml.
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
        "policy": "auto",
        "grpc_listen": "0.0.0.0:50051",
        "http_listen": "0.0.0.0:8080",
        "report_period_ms": 100,
        "control_timeout_ms": 2000,
        "unplanned_ues": "ignore",
        "max_plan_duration_s": 7200.0,
        "max_plans_per_request": 1000,
        "max_session_memory_bytes": 335544320,
        "max_e2_message_bytes": 1048576,
        "memory_limit_bytes": 1073741824,
        "tls_cert_file": "/opt/ric/tls/tls.crt",
        "tls_key_file": "/opt/ric/tls/tls.key",
        "grpc_client_ca_file": "/opt/ric/tls/ca.crt",
        "api_token_file": "/opt/ric/api/token",
        "state_dir": "/var/lib/uav-handover"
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
  # Never two pods at once: a rolling update would split the UAV sessions between them.
  strategy: {type: Recreate}
  selector:
    matchLabels: {app: ricxapp-uav-handover}
  template:
    metadata:
      labels: {app: ricxapp-uav-handover}
      annotations:
        prometheus.io/scrape: "true"
        prometheus.io/path: /ric/v1/metrics
        prometheus.io/port: "8080"
        prometheus.io/scheme: https
    spec:
      # Pod Security "restricted": non-root, no privilege escalation, no capabilities, the
      # runtime's seccomp profile, a read-only root filesystem (the xApp writes nothing), no
      # service-account token (it calls no Kubernetes API).
      automountServiceAccountToken: false
      securityContext:
        runAsNonRoot: true
        runAsUser: 10001
        runAsGroup: 10001
        # Kubelet mounts Secrets root-owned: with fsGroup their group is 10001, so the 0440
        # modes below let the xApp read its TLS key and token (without it: Permission denied,
        # a crash loop on a standard cluster).
        fsGroup: 10001
        seccompProfile: {type: RuntimeDefault}
      # Service links would add UAV_HANDOVER_*-like variables; the xApp refuses unknown
      # UAV_HANDOVER_<KEY> variables (a typo must not pass silently), so keep them out.
      enableServiceLinks: false
      containers:
        - name: uav-handover
          image: ghcr.io/uav-handover/uav-handover:0.1.0
          args: ["serve"]
          securityContext:
            allowPrivilegeEscalation: false
            readOnlyRootFilesystem: true
            capabilities: {drop: [ALL]}
          env:
            - {name: CONFIG_FILE, value: /opt/ric/config/config-file.json}
            - {name: RUST_LOG, value: info}
          ports:
            - {name: grpc, containerPort: 50051, protocol: TCP}
            - {name: http, containerPort: 8080, protocol: TCP}
          livenessProbe:
            httpGet: {path: /ric/v1/health/alive, port: 8080, scheme: HTTPS}
            initialDelaySeconds: 5
            periodSeconds: 15
          readinessProbe:
            httpGet: {path: /ric/v1/health/ready, port: 8080, scheme: HTTPS}
            initialDelaySeconds: 5
            periodSeconds: 15
          resources:
            # 1 GiB = memory_limit_bytes: the budgets (sessions 320 MiB, E2 receive and decode,
            # topology, bodies, redb cache, the radio map, the process) add up within 90 % of it.
            requests: {cpu: 500m, memory: 256Mi}
            limits: {cpu: "2", memory: 1Gi}
          volumeMounts:
            - {name: config, mountPath: /opt/ric/config, readOnly: true}
            - {name: tls, mountPath: /opt/ric/tls, readOnly: true}
            - {name: api-token, mountPath: /opt/ric/api, readOnly: true}
            - {name: state, mountPath: /var/lib/uav-handover}
      volumes:
        - name: config
          configMap: {name: configmap-ricxapp-uav-handover-appconfig}
        # TLS on gRPC and HTTP, mTLS for the gRPC listener's clients (ca.crt: the CA that signs
        # their client certificates), e.g. from cert-manager:
        #   kubectl -n ricxapp create secret generic uav-handover-tls \
        #     --from-file=tls.crt --from-file=tls.key --from-file=ca.crt
        - name: tls
          secret: {secretName: uav-handover-tls, defaultMode: 0440}
        # The bearer token UTM / the Non-RT RIC present on A1-EI writes:
        #   kubectl -n ricxapp create secret generic uav-handover-api-token --from-file=token
        - name: api-token
          secret: {secretName: uav-handover-api-token, defaultMode: 0440}
        # Durable state (plans, sessions, counters): survives container restarts (kill, OOM)
        # in this pod; replace with a PersistentVolumeClaim to survive rescheduling. 2Gi: the
        # sessions and plans it holds are bounded by max_session_memory_bytes (waypoints counted
        # at their size on disk), twice over for redb's copy-on-write pages.
        - name: state
          emptyDir: {sizeLimit: 2Gi}
---
apiVersion: v1
kind: Service
metadata:
  name: service-ricxapp-uav-handover-grpc
  namespace: ricxapp
  labels: {app: ricxapp-uav-handover}
spec:
  selector: {app: ricxapp-uav-handover}
  ports:
    - {name: grpc, port: 50051, targetPort: 50051, protocol: TCP, appProtocol: grpc}
---
apiVersion: v1
kind: Service
metadata:
  name: service-ricxapp-uav-handover-http
  namespace: ricxapp
  labels: {app: ricxapp-uav-handover}
spec:
  selector: {app: ricxapp-uav-handover}
  ports:
    - {name: http, port: 8080, targetPort: 8080, protocol: TCP}
---
# Only the RIC platform reaches the xApp: gRPC (health, reflection) and HTTP (A1-EI, health,
# metrics) from the platform namespace, HTTP from monitoring. Everything else, other xApps
# included, is refused.
apiVersion: networking.k8s.io/v1
kind: NetworkPolicy
metadata:
  name: ricxapp-uav-handover
  namespace: ricxapp
  labels: {app: ricxapp-uav-handover}
spec:
  podSelector:
    matchLabels: {app: ricxapp-uav-handover}
  policyTypes: [Ingress]
  ingress:
    - from:
        - namespaceSelector:
            matchLabels: {kubernetes.io/metadata.name: ricplt}
      ports:
        - {port: 50051, protocol: TCP}
        - {port: 8080, protocol: TCP}
    - from:
        - namespaceSelector:
            matchLabels: {kubernetes.io/metadata.name: monitoring}
      ports:
        - {port: 8080, protocol: TCP}
