# uav-handover on O-RAN SC's Near-RT RIC (J/K releases) without the onboarder: the xApp in the
# `ricxapp` namespace, E2 through RMR (e2term) with subscriptions through the subscription
# manager and the nodes from the E2 manager, all in `ricplt` (docs/oran-sc/README.md).
#   kubectl apply -f deploy/oran-sc/uav-handover.yaml
# The Service names are what the platform derives: the subscription manager POSTs its
# notifications to `ClientEndpoint.Host` (service-ricxapp-uav-handover-http) and sends the
# indications to that name with `http` replaced by `rmr` (service-ricxapp-uav-handover-rmr),
# port 4560. Edit `topology.json` to name your E2 nodes (their e2mgr inventory names) and
# cells before applying. Not verified against a running cluster (none here): the names and
# ports are from the platform's Helm charts and sources (docs/oran-sc/e2-interfaces.md §6).
apiVersion: v1
kind: ConfigMap
metadata:
  name: uav-handover-config
  namespace: ricxapp
  labels: {app: ricxapp-uav-handover}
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
        "oran_sc_client_host": "service-ricxapp-uav-handover-http.ricxapp",
        "oran_sc_notify_listen": "0.0.0.0:8090",
        "rmr_listen": "0.0.0.0:4560",
        "rmr_source": "service-ricxapp-uav-handover-rmr.ricxapp:4560",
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
        "state_dir": "/var/lib/uav-handover"
      }
    }
  # One entry per E2 node to follow: its E2 manager inventory name, the NR CGIs it serves and
  # their neighbours (MCC-MNC-NCI). KPM v03.00 nodes publish no cell list the xApp could read.
  topology.json: |
    {"nodes": [
      {"id": "gnb_001_001_00000001", "cells": ["001-01-0x000004001"], "neighbours": ["001-01-0x000008001"]}
    ]}
---
apiVersion: apps/v1
kind: Deployment
metadata:
  name: ricxapp-uav-handover
  namespace: ricxapp
  labels: {app: ricxapp-uav-handover}
spec:
  replicas: 1 # sessions and the radio map live in this pod
  strategy: {type: Recreate}
  selector:
    matchLabels: {app: ricxapp-uav-handover}
  template:
    metadata:
      labels: {app: ricxapp-uav-handover}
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
            name: uav-handover-config
            items: [{key: config-file.json, path: config-file.json}]
        - name: topology
          configMap:
            name: uav-handover-config
            items: [{key: topology.json, path: topology.json}]
        - name: state
          emptyDir: {sizeLimit: 1Gi}
---
# The subscription manager's notifications (8090) and the A1/health/metrics port (8080).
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
    - {name: httpnotify, port: 8090, targetPort: 8090, protocol: TCP}
---
# RMR: e2term's indications and answers (4560), the routing manager's tables (4561).
apiVersion: v1
kind: Service
metadata:
  name: service-ricxapp-uav-handover-rmr
  namespace: ricxapp
  labels: {app: ricxapp-uav-handover}
spec:
  selector: {app: ricxapp-uav-handover}
  ports:
    - {name: rmrdata, port: 4560, targetPort: 4560, protocol: TCP}
    - {name: rmrroute, port: 4561, targetPort: 4561, protocol: TCP}
