# uav-handover on O-RAN SC's Near-RT RIC as three replicas sharing the platform's SDL Redis
# (dbaas), docs/replicas.md "Over O-RAN SC": each connected E2 node is followed by one live
# replica (a lease in Redis, 3 s), which subscribes to it through the subscription manager;
# the nodes spread evenly, a dead replica's are taken over within 4 s; a flight plan posted to
# any replica (through the Service) is seen by all within 100 ms.
#   kubectl apply -f deploy/oran-sc/uav-handover-replicas.yaml
# Each replica names its own endpoint in its subscriptions: its pod IP (the Downward API) as
# `ClientEndpoint.Host`, so that the manager's notification and e2term's indications reach
# the replica that asked (a Service in front of three pods would hand them to any). A pod IP
# holds no "http", so the RMR endpoint the manager derives is POD_IP:4560, which is also the
# replica's `rmr_source`. Each replica counts what it decides: sum over pods, or read
# `max(uav_handover_fleet_counts)` (the fleet's counters in Redis).
# Edit `topology.json` to name your E2 nodes (their e2mgr inventory names) and cells before
# applying. Not verified against a running cluster (none here): the names and ports are from
# the platform's Helm charts and sources (docs/oran-sc/e2-interfaces.md §6); that rtmgr routes
# to the pod-IP endpoint depends on the instance appmgr lists for each pod.
apiVersion: v1
kind: ConfigMap
metadata:
  name: uav-handover-replicas-config
  namespace: ricxapp
  labels: {app: ricxapp-uav-handover-replicas}
data:
  config-file.json: |
    {
      "name": "uav-handover",
      "version": "0.1.0",
      "controls": {
        "policy": "auto",
        "ric": "oran-sc",
        "grpc_listen": "127.0.0.1:50051",
        "http_listen": "0.0.0.0:8080",
        "oran_sc_submgr": "service-ricplt-submgr-http.ricplt:8088",
        "oran_sc_e2mgr": "service-ricplt-e2mgr-http.ricplt:3800",
        "oran_sc_notify_listen": "0.0.0.0:8090",
        "rmr_listen": "0.0.0.0:4560",
        "rmr_route_listen": "0.0.0.0:4561",
        "rmr_e2term": "service-ricplt-e2term-rmr-alpha.ricplt:38000",
        "rmr_max_message_bytes": 2097152,
        "rmr_max_connections": 64,
        "topology_file": "/etc/uav-handover/topology/topology.json",
        "topology_refresh_ms": 30000,
        "report_period_ms": 100,
        "control_timeout_ms": 2000,
        "max_e2_message_bytes": 1048576,
        "max_e2_streams": 256,
        "state_dir": "/var/lib/uav-handover",
        "redis_address": "redis://service-ricplt-dbaas-tcp.ricplt:6379",
        "lease_ttl_ms": 3000,
        "lease_margin_ms": 500,
        "lease_round_ms": 1000,
        "plan_sync_ms": 100,
        "map_sync_ms": 1000,
        "map_base_ms": 30000
      }
    }
  # One entry per E2 node to follow: its E2 manager inventory name, the NR CGIs it serves and
  # their neighbours (MCC-MNC-NCI). KPM v03.00 nodes publish no cell list the xApp could read.
  topology.json: |
    {"nodes": [
      {"id": "gnb_001_001_00000001", "cells": ["001-01-0x000004001"], "neighbours": ["001-01-0x000008001"]},
      {"id": "gnb_001_001_00000002", "cells": ["001-01-0x000008001"], "neighbours": ["001-01-0x000004001"]}
    ]}
---
apiVersion: apps/v1
kind: Deployment
metadata:
  name: ricxapp-uav-handover-replicas
  namespace: ricxapp
  labels: {app: ricxapp-uav-handover-replicas}
spec:
  replicas: 3
  # One pod at a time: the others take its nodes while it restarts.
  strategy:
    type: RollingUpdate
    rollingUpdate: {maxUnavailable: 1, maxSurge: 0}
  selector:
    matchLabels: {app: ricxapp-uav-handover-replicas}
  template:
    metadata:
      labels: {app: ricxapp-uav-handover-replicas}
      annotations:
        prometheus.io/scrape: "true"
        prometheus.io/path: /metrics
        prometheus.io/port: "8080"
    spec:
      automountServiceAccountToken: false
      securityContext:
        runAsNonRoot: true
        runAsUser: 10001
        runAsGroup: 10001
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
                  matchLabels: {app: ricxapp-uav-handover-replicas}
      # Leases are given back at shutdown (SIGTERM); each node's task then writes its last
      # session records (they land if written within the lease margin: docs/replicas.md) and
      # deletes its subscription. The grace covers the 5 s drain.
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
            # The replica's id in Redis.
            - name: HOSTNAME
              valueFrom: {fieldRef: {fieldPath: metadata.name}}
            # The replica's own endpoint for the subscription manager and e2term.
            - name: POD_IP
              valueFrom: {fieldRef: {fieldPath: status.podIP}}
            - {name: UAV_HANDOVER_ORAN_SC_CLIENT_HOST, value: "$(POD_IP)"}
            - {name: UAV_HANDOVER_RMR_SOURCE, value: "$(POD_IP):4560"}
          ports:
            - {name: http, containerPort: 8080, protocol: TCP}
            - {name: httpnotify, containerPort: 8090, protocol: TCP}
            - {name: rmrdata, containerPort: 4560, protocol: TCP}
            - {name: rmrroute, containerPort: 4561, protocol: TCP}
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
            - {name: config, mountPath: /etc/uav-handover/config, readOnly: true}
            - {name: topology, mountPath: /etc/uav-handover/topology, readOnly: true}
            - {name: state, mountPath: /var/lib/uav-handover}
      volumes:
        - name: config
          configMap:
            name: uav-handover-replicas-config
            items: [{key: config-file.json, path: config-file.json}]
        - name: topology
          configMap:
            name: uav-handover-replicas-config
            items: [{key: topology.json, path: topology.json}]
        - name: state
          emptyDir: {sizeLimit: 1Gi}
---
# A1-EI flight plans, health and metrics: any replica (a plan posted to one is seen by all).
apiVersion: v1
kind: Service
metadata:
  name: service-ricxapp-uav-handover-replicas-http
  namespace: ricxapp
  labels: {app: ricxapp-uav-handover-replicas}
spec:
  selector: {app: ricxapp-uav-handover-replicas}
  ports:
    - {name: http, port: 8080, targetPort: 8080, protocol: TCP}
---
# At most one replica down at a time by choice (a drain, an upgrade): the other two hold
# every node meanwhile.
apiVersion: policy/v1
kind: PodDisruptionBudget
metadata:
  name: ricxapp-uav-handover-replicas
  namespace: ricxapp
  labels: {app: ricxapp-uav-handover-replicas}
spec:
  minAvailable: 2
  selector:
    matchLabels: {app: ricxapp-uav-handover-replicas}
