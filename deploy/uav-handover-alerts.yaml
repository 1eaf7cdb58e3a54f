# Prometheus alert rules for the uav-handover xApp (promtool check rules deploy/uav-handover-alerts.yaml).
groups:
  - name: uav-handover
    rules:
      - alert: UavHandoverAbsent
        expr: absent(uav_handover_active_uavs)
        for: 5m
        labels: {severity: critical}
        annotations:
          summary: "uav-handover is not scraped"
          description: "No uav-handover metrics for 5 minutes: the pod is down, not ready, or Prometheus cannot reach /ric/v1/metrics. Every other uav-handover alert is silent while this fires."
      - alert: UavHandoverNoE2Nodes
        expr: max(uav_handover_connected_e2_nodes) == 0
        for: 2m
        labels: {severity: critical}
        annotations:
          summary: "uav-handover has no E2 node connected"
          description: "No E2 stream has been set up for 2 minutes: no reports arrive and no handover can be commanded."
      - alert: UavHandoverDecisionLatencyHigh
        expr: histogram_quantile(0.99, sum by (le) (rate(uav_handover_decision_latency_seconds_bucket[5m]))) > 0.05
        for: 10m
        labels: {severity: warning}
        annotations:
          summary: "uav-handover p99 decision latency above 50 ms"
          description: "The control loop's p99 (indication in to last control out) is {{ $value }} s; the Near-RT loop budget is 10 ms - 1 s."
      - alert: UavHandoverFallbacksHigh
        expr: sum(rate(uav_handover_fallback_decisions_total[5m])) / clamp_min(sum(rate(uav_handover_ue_decisions_total[5m])), 1) > 0.05
        for: 10m
        labels: {severity: warning}
        annotations:
          summary: "more than 5 % of uav-handover decisions fell back to A3"
          description: "Reasons in fallback_decisions_total{reason}: inference errors, reports outside their plan, missing plans."
      - alert: UavHandoverCommandsFailing
        expr: sum(rate(uav_handover_handover_commands_failed_total[5m])) / clamp_min(sum(rate(uav_handover_handover_commands_sent_total[5m])), 1e-9) > 0.2
        for: 10m
        labels: {severity: warning}
        annotations:
          summary: "more than 20 % of uav-handover's handover commands fail"
          description: "See handover_commands_failed_total{cause}: E2 node overload, unknown UEs, timeouts."
      - alert: UavHandoverPlanMemoryNearLimit
        expr: max(uav_handover_session_memory_bytes) > 0.9 * 335544320
        for: 5m
        labels: {severity: warning}
        annotations:
          summary: "uav-handover holds over 90 % of max_session_memory_bytes in sessions and their flight plans"
          description: "New plans will be refused with 507; delete finished jobs or raise max_session_memory_bytes (and the pod's memory limit)."
      - alert: UavHandoverStateNotDurable
        expr: min(uav_handover_state_durable) == 0
        for: 5m
        labels: {severity: critical}
        annotations:
          summary: "uav-handover cannot write its state"
          description: "The last write to state_dir failed (state_write_errors_total): a full or failing volume. Plans are refused with 500 and commands since then would not survive a restart; writes resume by themselves once the volume does."
      - alert: UavHandoverProtocolErrors
        expr: sum(rate(uav_handover_protocol_errors_total[5m])) > 1
        for: 10m
        labels: {severity: warning}
        annotations:
          summary: "E2T peers break the protocol more than once a second"
          description: "protocol_errors_total{reason}: a misbehaving or hostile E2T or E2 node (undecodable-indication, undecodable-message, answer-from-another-node, ...)."
