# promtool test rules deploy/uav-handover-alerts.test.yaml (run by .ci/run): each alert fires
# when it should and not before.
rule_files:
- uav-handover-alerts.yaml
evaluation_interval: 1m
tests:
- name: no E2 node for 2 minutes pages; a node back clears it
  interval: 1m
  input_series:
  - series: uav_handover_connected_e2_nodes{instance="xapp-0"}
    values: 0 0 0 0 0 3 3 3
  - series: uav_handover_active_uavs{instance="xapp-0"}
    values: '0x7'
  alert_rule_test:
  - eval_time: 1m
    alertname: UavHandoverNoE2Nodes
    exp_alerts: []
  - eval_time: 3m
    alertname: UavHandoverNoE2Nodes
    exp_alerts:
    - exp_labels:
        severity: critical
      exp_annotations:
        summary: uav-handover has no E2 node connected
        description: 'No E2 stream has been set up for 2 minutes: no reports arrive and no handover can be commanded.'
  - eval_time: 7m
    alertname: UavHandoverNoE2Nodes
    exp_alerts: []
  - eval_time: 7m
    alertname: UavHandoverAbsent
    exp_alerts: []
- name: an xApp nobody scrapes fires the absent-target alert
  interval: 1m
  input_series:
  - series: up{job="other"}
    values: 1x10
  alert_rule_test:
  - eval_time: 3m
    alertname: UavHandoverAbsent
    exp_alerts: []
  - eval_time: 6m
    alertname: UavHandoverAbsent
    exp_alerts:
    - exp_labels:
        severity: critical
      exp_annotations:
        summary: uav-handover is not scraped
        description: 'No uav-handover metrics for 5 minutes: the pod is down, not ready, or Prometheus cannot reach /ric/v1/metrics.
          Every other uav-handover alert is silent while this fires.'
- name: sessions near their memory budget warn after 5 minutes
  interval: 1m
  input_series:
  - series: uav_handover_session_memory_bytes{instance="xapp-0"}
    values: 380000000x10
  - series: uav_handover_active_uavs{instance="xapp-0"}
    values: 1x10
  alert_rule_test:
  - eval_time: 4m
    alertname: UavHandoverPlanMemoryNearLimit
    exp_alerts: []
  - eval_time: 6m
    alertname: UavHandoverPlanMemoryNearLimit
    exp_alerts:
    - exp_labels:
        severity: warning
      exp_annotations:
        summary: uav-handover holds over 90 % of max_session_memory_bytes in sessions and their flight plans
        description: New plans will be refused with 507; delete finished jobs or raise max_session_memory_bytes (and the pod's
          memory limit).
- name: protocol errors above one a second for 10 minutes warn; below, nothing
  interval: 1m
  input_series:
  - series: uav_handover_protocol_errors_total{reason="undecodable-indication"}
    values: 0+120x30
  - series: uav_handover_protocol_errors_total{reason="receive-budget"}
    values: 0+30x30
  alert_rule_test:
  - eval_time: 8m
    alertname: UavHandoverProtocolErrors
    exp_alerts: []
  - eval_time: 20m
    alertname: UavHandoverProtocolErrors
    exp_alerts:
    - exp_labels:
        severity: warning
      exp_annotations:
        summary: E2T peers break the protocol more than once a second
        description: 'protocol_errors_total{reason}: a misbehaving or hostile E2T or E2 node (undecodable-indication, undecodable-message,
          answer-from-another-node, ...).'
- name: a failed state write for 5 minutes pages; writes resuming clear it
  interval: 1m
  input_series:
  - series: uav_handover_state_durable{instance="xapp-0"}
    values: 1 1 0 0 0 0 0 0 0 1 1
  - series: uav_handover_active_uavs{instance="xapp-0"}
    values: 1x10
  alert_rule_test:
  - eval_time: 5m
    alertname: UavHandoverStateNotDurable
    exp_alerts: []
  - eval_time: 8m
    alertname: UavHandoverStateNotDurable
    exp_alerts:
    - exp_labels:
        severity: critical
      exp_annotations:
        summary: uav-handover cannot write its state
        description: 'The last write to state_dir failed (state_write_errors_total): a full or failing volume. Plans are refused
          with 500 and commands since then would not survive a restart; writes resume by themselves once the volume does.'
  - eval_time: 10m
    alertname: UavHandoverStateNotDurable
    exp_alerts: []
