# uav-handover on SD-RAN as three replicas sharing one Redis (docs/replicas.md): each E2 node's
# subscription is held by one live replica (a lease in Redis, 3 s), the nodes spread evenly,
# a dead replica's taken over within 4 s; a flight plan posted to any replica (through the
# Service) is seen by all within 100 ms. SD-RAN has no shared store, so a Redis comes with it
# (O-RAN SC's dbaas would be `redis://service-ricplt-dbaas-tcp.ricplt:6379`).
#   kubectl apply -f deploy/sd-ran/uav-handover-replicas.yaml
# Each replica decides on the UAVs its nodes report; a replica's counters are its own:
# sum them over pods (`sum(uav_handover_handover_commands_acknowledged_total)`).
# Before applying, the two Secrets named below (commands beside their volumes).
apiVersion: v1
kind: ConfigMap
metadata:
  name: uav-handover-config
  namespace: sdran
  labels: {app: uav-handover}
data:
  config-file.json: |
    {
      "name": "uav-handover",
      "version": "0.1.0",
      "controls": {
        "policy": "auto",
        "grpc_listen": "127.0.0.1:50051",
        "http_listen": "0.0.0.0:8080",
        "e2t_address": "onos-e2t:5150",
        "topo_address": "onos-topo:5150",
        "e2t_ca_file": "/etc/uav-handover/e2t/ca.crt",
        "e2t_cert_file": "/etc/uav-handover/e2t/tls.crt",
        "e2t_key_file": "/etc/uav-handover/e2t/tls.key",
        "report_period_ms": 100,
        "control_timeout_ms": 2000,
        "max_e2_message_bytes": 1048576,
        "max_e2_streams": 256,
        "tls_cert_file": "/etc/uav-handover/http/tls.crt",
        "tls_key_file": "/etc/uav-handover/http/tls.key",
        "api_token_file": "/etc/uav-handover/api/token",
        "state_dir": "/var/lib/uav-handover",
        "redis_address": "redis://uav-handover-redis:6379",
        "lease_ttl_ms": 3000,
        "lease_margin_ms": 500,
        "lease_round_ms": 1000,
        "plan_sync_ms": 100,
        "map_sync_ms": 1000,
        "map_base_ms": 30000
      }
    }
---
apiVersion: apps/v1
kind: Deployment
metadata:
  name: uav-handover
  namespace: sdran
  labels: {app: uav-handover}
spec:
  replicas: 3
  # One pod at a time: the others take its nodes while it restarts.
  strategy:
    type: RollingUpdate
    rollingUpdate: {maxUnavailable: 1, maxSurge: 0}
  selector:
    matchLabels: {app: uav-handover}
  template:
    metadata:
      labels: {app: uav-handover}
      annotations:
        prometheus.io/scrape: "true"
        prometheus.io/path: /metrics
        prometheus.io/port: "8080"
        prometheus.io/scheme: https
    spec:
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
      enableServiceLinks: false
      # One replica per node: a node's failure takes one replica's E2 nodes, which the others
      # take over.
      affinity:
        podAntiAffinity:
          preferredDuringSchedulingIgnoredDuringExecution:
            - weight: 100
              podAffinityTerm:
                topologyKey: kubernetes.io/hostname
                labelSelector:
                  matchLabels: {app: uav-handover}
      # Leases are given back at shutdown (SIGTERM); the grace covers the 5 s drain.
      terminationGracePeriodSeconds: 15
      containers:
        - name: uav-handover
          image: ghcr.io/uav-handover/uav-handover:0.1.0
          args: ["serve"]
          securityContext:
            allowPrivilegeEscalation: false
            readOnlyRootFilesystem: true
            capabilities: {drop: [ALL]}
          env:
            - {name: CONFIG_FILE, value: /etc/uav-handover/config/config-file.json}
            - {name: RUST_LOG, value: info}
            # The app instance id in E2T request headers, and the replica's id in Redis.
            - name: HOSTNAME
              valueFrom: {fieldRef: {fieldPath: metadata.name}}
          ports:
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
            requests: {cpu: 500m, memory: 256Mi}
            limits: {cpu: "2", memory: 1Gi}
          volumeMounts:
            - {name: config, mountPath: /etc/uav-handover/config, readOnly: true}
            - {name: e2t-tls, mountPath: /etc/uav-handover/e2t, readOnly: true}
            - {name: http-tls, mountPath: /etc/uav-handover/http, readOnly: true}
            - {name: api-token, mountPath: /etc/uav-handover/api, readOnly: true}
            - {name: state, mountPath: /var/lib/uav-handover}
      volumes:
        - name: config
          configMap: {name: uav-handover-config}
        # Mutual TLS toward onos-e2t and onos-topo: ca.crt signs their server certificates
        # (SANs onos-e2t, onos-topo), tls.crt/tls.key is the xApp's client certificate:
        #   kubectl -n sdran create secret generic uav-handover-e2t-tls \
        #     --from-file=ca.crt --from-file=tls.crt --from-file=tls.key
        - name: e2t-tls
          secret: {secretName: uav-handover-e2t-tls, defaultMode: 0440}
        # TLS of the xApp's own HTTP side (A1-EI, health, metrics).
        - name: http-tls
          secret: {secretName: uav-handover-tls, defaultMode: 0440}
        - name: api-token
          secret: {secretName: uav-handover-api-token, defaultMode: 0440}
        - name: state
          emptyDir: {sizeLimit: 1Gi}
---
apiVersion: v1
kind: Service
metadata:
  name: uav-handover-http
  namespace: sdran
  labels: {app: uav-handover}
spec:
  selector: {app: uav-handover}
  ports:
    - {name: http, port: 8080, targetPort: 8080, protocol: TCP}
---
# The xApp dials out to onos-e2t and onos-topo (5150) and its Redis (6379) and takes HTTP (A1-EI, health, metrics)
# from SD-RAN's namespace and from monitoring only.
apiVersion: networking.k8s.io/v1
kind: NetworkPolicy
metadata:
  name: uav-handover
  namespace: sdran
  labels: {app: uav-handover}
spec:
  podSelector:
    matchLabels: {app: uav-handover}
  policyTypes: [Ingress, Egress]
  ingress:
    - from:
        - namespaceSelector:
            matchLabels: {kubernetes.io/metadata.name: sdran}
        - namespaceSelector:
            matchLabels: {kubernetes.io/metadata.name: monitoring}
      ports:
        - {port: 8080, protocol: TCP}
  egress:
    - to:
        - podSelector:
            matchLabels: {name: onos-e2t}
        - podSelector:
            matchLabels: {name: onos-topo}
      ports:
        - {port: 5150, protocol: TCP}
    - to:
        - podSelector:
            matchLabels: {app: uav-handover-redis}
      ports:
        - {port: 6379, protocol: TCP}
    # DNS, to resolve onos-e2t and onos-topo.
    - to:
        - namespaceSelector: {}
      ports:
        - {port: 53, protocol: UDP}
        - {port: 53, protocol: TCP}
---
# At most one replica down at a time by choice (a drain, an upgrade): the other two hold
# every node meanwhile.
apiVersion: policy/v1
kind: PodDisruptionBudget
metadata:
  name: uav-handover
  namespace: sdran
  labels: {app: uav-handover}
spec:
  minAvailable: 2
  selector:
    matchLabels: {app: uav-handover}
---
# The replicas' Redis: leases, heartbeats, flight plans. One instance (a failover to a Redis
# replica that missed the last writes could hand a lease to two xApp replicas; docs/replicas.md).
# Without persistence: restarted empty, it gives no lease for ttl + 1 s, by which time every
# earlier holder has stopped; the plans are posted again by UTM or survive in each replica.
apiVersion: apps/v1
kind: Deployment
metadata:
  name: uav-handover-redis
  namespace: sdran
  labels: {app: uav-handover-redis}
spec:
  replicas: 1
  strategy: {type: Recreate}
  selector:
    matchLabels: {app: uav-handover-redis}
  template:
    metadata:
      labels: {app: uav-handover-redis}
    spec:
      automountServiceAccountToken: false
      securityContext:
        runAsNonRoot: true
        runAsUser: 999
        runAsGroup: 999
        fsGroup: 999
        seccompProfile: {type: RuntimeDefault}
      enableServiceLinks: false
      containers:
        - name: redis
          image: redis:7.0
          args: ["--save", "", "--appendonly", "no", "--protected-mode", "no"]
          securityContext:
            allowPrivilegeEscalation: false
            readOnlyRootFilesystem: true
            capabilities: {drop: [ALL]}
          ports:
            - {name: redis, containerPort: 6379, protocol: TCP}
          readinessProbe:
            tcpSocket: {port: 6379}
            periodSeconds: 5
          resources:
            requests: {cpu: 100m, memory: 128Mi}
            limits: {cpu: "1", memory: 512Mi}
          volumeMounts:
            - {name: data, mountPath: /data}
      volumes:
        - name: data
          emptyDir: {sizeLimit: 1Gi}
---
apiVersion: v1
kind: Service
metadata:
  name: uav-handover-redis
  namespace: sdran
  labels: {app: uav-handover-redis}
spec:
  selector: {app: uav-handover-redis}
  ports:
    - {name: redis, port: 6379, targetPort: 6379, protocol: TCP}
---
# Only the xApp's replicas reach their Redis.
apiVersion: networking.k8s.io/v1
kind: NetworkPolicy
metadata:
  name: uav-handover-redis
  namespace: sdran
  labels: {app: uav-handover-redis}
spec:
  podSelector:
    matchLabels: {app: uav-handover-redis}
  policyTypes: [Ingress, Egress]
  ingress:
    - from:
        - podSelector:
            matchLabels: {app: uav-handover}
      ports:
        - {port: 6379, protocol: TCP}
  egress: []
