# uav-handover on SD-RAN (ONF µONOS RIC): the xApp as a client of onos-e2t's northbound API
# and of onos-topo, in the namespace where SD-RAN's Helm charts put them (`sdran` here; RIAB
# uses `riab`: change `namespace` and the addresses' suffix together).
#   kubectl apply -f deploy/sd-ran/uav-handover.yaml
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
        "state_dir": "/var/lib/uav-handover"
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
  replicas: 1 # sessions and the radio map live in this pod
  strategy: {type: Recreate}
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
            # The app instance id in E2T request headers.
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
# The xApp dials out to onos-e2t and onos-topo (5150) and takes HTTP (A1-EI, health, metrics)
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
    # DNS, to resolve onos-e2t and onos-topo.
    - to:
        - namespaceSelector: {}
      ports:
        - {port: 53, protocol: UDP}
        - {port: 53, protocol: TCP}
