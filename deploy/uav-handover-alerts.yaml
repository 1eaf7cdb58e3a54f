# Prometheus alert rules for the uav-handover xApp (promtool check rules deploy/uav-handover-alerts.yaml).
groups:
  - name: uav-handover
    rules:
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
        expr: max(uav_handover_plan_memory_bytes) > 0.9 * 805306368
        for: 5m
        labels: {severity: warning}
        annotations:
          summary: "uav-handover holds over 90 % of max_plan_memory_bytes in flight plans"
          description: "New plans will be refused with 507; delete finished jobs or raise max_plan_memory_bytes (and the pod's memory limit)."
      - alert: UavHandoverProtocolErrors
        expr: sum(rate(uav_handover_protocol_errors_total[5m])) > 1
        for: 10m
        labels: {severity: warning}
        annotations:
          summary: "E2T peers break the protocol more than once a second"
          description: "protocol_errors_total{reason}: a misbehaving or hostile E2T or E2 node (undecodable-indication, undecodable-message, answer-from-another-node, ...)."
