//! The xApp's metric names, written once: the name each metric is registered under (without
//! the [`PREFIX`]) and the sample name it is exported as, which the emulator, `demo`, the tests
//! and `docs/metrics.md` read. Help texts stay beside the registration in
//! [`crate::xapp::metrics`].

/// The namespace of every metric.
pub const PREFIX: &str = "uav_handover";

/// Registered name of `uav_handover_handover_commands_sent_total`.
pub const HANDOVER_COMMANDS_SENT: &str = "handover_commands_sent";
/// `uav_handover_handover_commands_sent_total`, as exported.
pub const HANDOVER_COMMANDS_SENT_TOTAL: &str = "uav_handover_handover_commands_sent_total";
/// Registered name of `uav_handover_handover_commands_acknowledged_total`.
pub const HANDOVER_COMMANDS_ACKNOWLEDGED: &str = "handover_commands_acknowledged";
/// `uav_handover_handover_commands_acknowledged_total`, as exported.
pub const HANDOVER_COMMANDS_ACKNOWLEDGED_TOTAL: &str =
    "uav_handover_handover_commands_acknowledged_total";
/// Registered name of `uav_handover_handovers_confirmed_after_restart_total`.
pub const HANDOVERS_CONFIRMED_AFTER_RESTART: &str = "handovers_confirmed_after_restart";
/// `uav_handover_handovers_confirmed_after_restart_total`, as exported.
pub const HANDOVERS_CONFIRMED_AFTER_RESTART_TOTAL: &str =
    "uav_handover_handovers_confirmed_after_restart_total";
/// Registered name of `uav_handover_handover_commands_failed_total`.
pub const HANDOVER_COMMANDS_FAILED: &str = "handover_commands_failed";
/// `uav_handover_handover_commands_failed_total`, as exported.
pub const HANDOVER_COMMANDS_FAILED_TOTAL: &str = "uav_handover_handover_commands_failed_total";
/// Registered name of `uav_handover_outage_reports_total`.
pub const OUTAGE_REPORTS: &str = "outage_reports";
/// `uav_handover_outage_reports_total`, as exported.
pub const OUTAGE_REPORTS_TOTAL: &str = "uav_handover_outage_reports_total";
/// Registered name of `uav_handover_indications_received_total`.
pub const INDICATIONS_RECEIVED: &str = "indications_received";
/// `uav_handover_indications_received_total`, as exported.
pub const INDICATIONS_RECEIVED_TOTAL: &str = "uav_handover_indications_received_total";
/// Registered name of `uav_handover_ue_reports_received_total`.
pub const UE_REPORTS_RECEIVED: &str = "ue_reports_received";
/// `uav_handover_ue_reports_received_total`, as exported.
pub const UE_REPORTS_RECEIVED_TOTAL: &str = "uav_handover_ue_reports_received_total";
/// Registered name of `uav_handover_ue_decisions_total`.
pub const UE_DECISIONS: &str = "ue_decisions";
/// `uav_handover_ue_decisions_total`, as exported.
pub const UE_DECISIONS_TOTAL: &str = "uav_handover_ue_decisions_total";
/// Registered name of `uav_handover_unknown_ue_reports_total`.
pub const UNKNOWN_UE_REPORTS: &str = "unknown_ue_reports";
/// `uav_handover_unknown_ue_reports_total`, as exported.
pub const UNKNOWN_UE_REPORTS_TOTAL: &str = "uav_handover_unknown_ue_reports_total";
/// Registered name of `uav_handover_invalid_ue_reports_total`.
pub const INVALID_UE_REPORTS: &str = "invalid_ue_reports";
/// `uav_handover_invalid_ue_reports_total`, as exported.
pub const INVALID_UE_REPORTS_TOTAL: &str = "uav_handover_invalid_ue_reports_total";
/// Registered name of `uav_handover_fallback_decisions_total`.
pub const FALLBACK_DECISIONS: &str = "fallback_decisions";
/// `uav_handover_fallback_decisions_total`, as exported.
pub const FALLBACK_DECISIONS_TOTAL: &str = "uav_handover_fallback_decisions_total";
/// Registered name of `uav_handover_handover_decisions_suppressed_total`.
pub const HANDOVER_DECISIONS_SUPPRESSED: &str = "handover_decisions_suppressed";
/// `uav_handover_handover_decisions_suppressed_total`, as exported.
pub const HANDOVER_DECISIONS_SUPPRESSED_TOTAL: &str =
    "uav_handover_handover_decisions_suppressed_total";
/// Registered name of `uav_handover_protocol_errors_total`.
pub const PROTOCOL_ERRORS: &str = "protocol_errors";
/// `uav_handover_protocol_errors_total`, as exported.
pub const PROTOCOL_ERRORS_TOTAL: &str = "uav_handover_protocol_errors_total";
/// Registered name of `uav_handover_decision_latency_seconds`.
pub const DECISION_LATENCY: &str = "decision_latency";
/// `uav_handover_decision_latency_seconds`, as exported.
pub const DECISION_LATENCY_SECONDS: &str = "uav_handover_decision_latency_seconds";
/// Registered name of `uav_handover_inference_latency_seconds`.
pub const INFERENCE_LATENCY: &str = "inference_latency";
/// `uav_handover_inference_latency_seconds`, as exported.
pub const INFERENCE_LATENCY_SECONDS: &str = "uav_handover_inference_latency_seconds";
/// Registered name of `uav_handover_active_uavs`.
pub const ACTIVE_UAVS: &str = "active_uavs";
/// `uav_handover_active_uavs`, as exported.
pub const ACTIVE_UAVS_SAMPLE: &str = "uav_handover_active_uavs";
/// Registered name of `uav_handover_connected_e2_nodes`.
pub const CONNECTED_E2_NODES: &str = "connected_e2_nodes";
/// `uav_handover_connected_e2_nodes`, as exported.
pub const CONNECTED_E2_NODES_SAMPLE: &str = "uav_handover_connected_e2_nodes";
/// Registered name of `uav_handover_flight_plans`.
pub const FLIGHT_PLANS: &str = "flight_plans";
/// `uav_handover_flight_plans`, as exported.
pub const FLIGHT_PLANS_SAMPLE: &str = "uav_handover_flight_plans";
/// Registered name of `uav_handover_session_memory_bytes`.
pub const SESSION_MEMORY_BYTES: &str = "session_memory_bytes";
/// `uav_handover_session_memory_bytes`, as exported.
pub const SESSION_MEMORY_BYTES_SAMPLE: &str = "uav_handover_session_memory_bytes";
/// Registered name of `uav_handover_plans_refused_total`.
pub const PLANS_REFUSED: &str = "plans_refused";
/// `uav_handover_plans_refused_total`, as exported.
pub const PLANS_REFUSED_TOTAL: &str = "uav_handover_plans_refused_total";
/// Registered name of `uav_handover_connections_refused_total`.
pub const CONNECTIONS_REFUSED: &str = "connections_refused";
/// `uav_handover_connections_refused_total`, as exported.
pub const CONNECTIONS_REFUSED_TOTAL: &str = "uav_handover_connections_refused_total";
/// Registered name of `uav_handover_sessions_expired_total`.
pub const SESSIONS_EXPIRED: &str = "sessions_expired";
/// `uav_handover_sessions_expired_total`, as exported.
pub const SESSIONS_EXPIRED_TOTAL: &str = "uav_handover_sessions_expired_total";
/// Registered name of `uav_handover_log_lines_suppressed_total`.
pub const LOG_LINES_SUPPRESSED: &str = "log_lines_suppressed";
/// `uav_handover_log_lines_suppressed_total`, as exported.
pub const LOG_LINES_SUPPRESSED_TOTAL: &str = "uav_handover_log_lines_suppressed_total";
/// Registered name of `uav_handover_indications_shed_total`.
pub const INDICATIONS_SHED: &str = "indications_shed";
/// `uav_handover_indications_shed_total`, as exported.
pub const INDICATIONS_SHED_TOTAL: &str = "uav_handover_indications_shed_total";
/// Registered name of `uav_handover_report_age_seconds`.
pub const REPORT_AGE: &str = "report_age";
/// `uav_handover_report_age_seconds`, as exported.
pub const REPORT_AGE_SECONDS: &str = "uav_handover_report_age_seconds";
/// Registered name of `uav_handover_map_squares`.
pub const MAP_SQUARES: &str = "map_squares";
/// `uav_handover_map_squares`, as exported.
pub const MAP_SQUARES_SAMPLE: &str = "uav_handover_map_squares";
/// Registered name of `uav_handover_map_memory_bytes`.
pub const MAP_MEMORY_BYTES: &str = "map_memory_bytes";
/// `uav_handover_map_memory_bytes`, as exported.
pub const MAP_MEMORY_BYTES_SAMPLE: &str = "uav_handover_map_memory_bytes";
/// Registered name of `uav_handover_map_reports_total`.
pub const MAP_REPORTS: &str = "map_reports";
/// `uav_handover_map_reports_total`, as exported.
pub const MAP_REPORTS_TOTAL: &str = "uav_handover_map_reports_total";
/// Registered name of `uav_handover_map_decisions_total`.
pub const MAP_DECISIONS: &str = "map_decisions";
/// `uav_handover_map_decisions_total`, as exported.
pub const MAP_DECISIONS_TOTAL: &str = "uav_handover_map_decisions_total";

/// Registered name of `uav_handover_state_write_errors_total`.
pub const STATE_WRITE_ERRORS: &str = "state_write_errors";
/// `uav_handover_state_write_errors_total`, as exported.
pub const STATE_WRITE_ERRORS_TOTAL: &str = "uav_handover_state_write_errors_total";
/// Registered name of `uav_handover_state_durable`.
pub const STATE_DURABLE: &str = "state_durable";
/// `uav_handover_state_durable`, as exported.
pub const STATE_DURABLE_SAMPLE: &str = "uav_handover_state_durable";
/// Registered name of `uav_handover_cpu_seconds_total`.
pub const CPU_SECONDS: &str = "cpu_seconds";
/// `uav_handover_cpu_seconds_total`, as exported.
pub const CPU_SECONDS_TOTAL: &str = "uav_handover_cpu_seconds_total";
/// Registered name of `uav_handover_process_cpu_seconds_total`.
pub const PROCESS_CPU_SECONDS: &str = "process_cpu_seconds";
/// `uav_handover_process_cpu_seconds_total`, as exported.
pub const PROCESS_CPU_SECONDS_TOTAL: &str = "uav_handover_process_cpu_seconds_total";

/// Registered name of `uav_handover_replica_nodes_held`.
pub const REPLICA_NODES_HELD: &str = "replica_nodes_held";
/// `uav_handover_replica_nodes_held`, as exported.
pub const REPLICA_NODES_HELD_SAMPLE: &str = "uav_handover_replica_nodes_held";
/// Registered name of `uav_handover_replicas_live`.
pub const REPLICAS_LIVE: &str = "replicas_live";
/// `uav_handover_replicas_live`, as exported.
pub const REPLICAS_LIVE_SAMPLE: &str = "uav_handover_replicas_live";
/// Registered name of `uav_handover_redis_errors_total`.
pub const REDIS_ERRORS: &str = "redis_errors";
/// `uav_handover_redis_errors_total`, as exported.
pub const REDIS_ERRORS_TOTAL: &str = "uav_handover_redis_errors_total";
/// Registered name of `uav_handover_lease_give_backs_late_total`.
pub const LEASE_GIVE_BACKS_LATE: &str = "lease_give_backs_late";
/// `uav_handover_lease_give_backs_late_total`, as exported.
pub const LEASE_GIVE_BACKS_LATE_TOTAL: &str = "uav_handover_lease_give_backs_late_total";
/// Registered name of `uav_handover_plans_from_replicas_total`.
pub const PLANS_FROM_REPLICAS: &str = "plans_from_replicas";
/// `uav_handover_plans_from_replicas_total`, as exported.
pub const PLANS_FROM_REPLICAS_TOTAL: &str = "uav_handover_plans_from_replicas_total";
/// Registered name of `uav_handover_map_reports_from_replicas_total`.
pub const MAP_REPORTS_FROM_REPLICAS: &str = "map_reports_from_replicas";
/// `uav_handover_map_reports_from_replicas_total`, as exported.
pub const MAP_REPORTS_FROM_REPLICAS_TOTAL: &str = "uav_handover_map_reports_from_replicas_total";
/// Registered name of `uav_handover_command_claims_total`.
pub const COMMAND_CLAIMS: &str = "command_claims";
/// `uav_handover_command_claims_total`, as exported.
pub const COMMAND_CLAIMS_TOTAL: &str = "uav_handover_command_claims_total";
/// Registered name of `uav_handover_session_records_total`.
pub const SESSION_RECORDS: &str = "session_records";
/// `uav_handover_session_records_total`, as exported.
pub const SESSION_RECORDS_TOTAL: &str = "uav_handover_session_records_total";
/// Registered name of `uav_handover_fleet_counts`.
pub const FLEET_COUNTS: &str = "fleet_counts";
/// `uav_handover_fleet_counts`, as exported.
pub const FLEET_COUNTS_SAMPLE: &str = "uav_handover_fleet_counts";
/// Registered name of `uav_handover_replica_info`.
pub const REPLICA: &str = "replica";
/// `uav_handover_replica_info`, as exported.
pub const REPLICA_INFO: &str = "uav_handover_replica_info";

/// Every metric: (registered name, exported name, suffix the exposition adds).
pub const EXPORTED: &[(&str, &str, &str)] = &[
    (STATE_WRITE_ERRORS, STATE_WRITE_ERRORS_TOTAL, "_total"),
    (STATE_DURABLE, STATE_DURABLE_SAMPLE, ""),
    (MAP_SQUARES, MAP_SQUARES_SAMPLE, ""),
    (MAP_MEMORY_BYTES, MAP_MEMORY_BYTES_SAMPLE, ""),
    (MAP_REPORTS, MAP_REPORTS_TOTAL, "_total"),
    (MAP_DECISIONS, MAP_DECISIONS_TOTAL, "_total"),
    (CPU_SECONDS, CPU_SECONDS_TOTAL, "_total"),
    (PROCESS_CPU_SECONDS, PROCESS_CPU_SECONDS_TOTAL, "_total"),
    (
        HANDOVER_COMMANDS_SENT,
        HANDOVER_COMMANDS_SENT_TOTAL,
        "_total",
    ),
    (
        HANDOVER_COMMANDS_ACKNOWLEDGED,
        HANDOVER_COMMANDS_ACKNOWLEDGED_TOTAL,
        "_total",
    ),
    (
        HANDOVER_COMMANDS_FAILED,
        HANDOVER_COMMANDS_FAILED_TOTAL,
        "_total",
    ),
    (OUTAGE_REPORTS, OUTAGE_REPORTS_TOTAL, "_total"),
    (INDICATIONS_RECEIVED, INDICATIONS_RECEIVED_TOTAL, "_total"),
    (UE_REPORTS_RECEIVED, UE_REPORTS_RECEIVED_TOTAL, "_total"),
    (UE_DECISIONS, UE_DECISIONS_TOTAL, "_total"),
    (UNKNOWN_UE_REPORTS, UNKNOWN_UE_REPORTS_TOTAL, "_total"),
    (INVALID_UE_REPORTS, INVALID_UE_REPORTS_TOTAL, "_total"),
    (FALLBACK_DECISIONS, FALLBACK_DECISIONS_TOTAL, "_total"),
    (
        HANDOVER_DECISIONS_SUPPRESSED,
        HANDOVER_DECISIONS_SUPPRESSED_TOTAL,
        "_total",
    ),
    (PROTOCOL_ERRORS, PROTOCOL_ERRORS_TOTAL, "_total"),
    (DECISION_LATENCY, DECISION_LATENCY_SECONDS, "_seconds"),
    (INFERENCE_LATENCY, INFERENCE_LATENCY_SECONDS, "_seconds"),
    (ACTIVE_UAVS, ACTIVE_UAVS_SAMPLE, ""),
    (CONNECTED_E2_NODES, CONNECTED_E2_NODES_SAMPLE, ""),
    (FLIGHT_PLANS, FLIGHT_PLANS_SAMPLE, ""),
    (SESSION_MEMORY_BYTES, SESSION_MEMORY_BYTES_SAMPLE, ""),
    (PLANS_REFUSED, PLANS_REFUSED_TOTAL, "_total"),
    (CONNECTIONS_REFUSED, CONNECTIONS_REFUSED_TOTAL, "_total"),
    (SESSIONS_EXPIRED, SESSIONS_EXPIRED_TOTAL, "_total"),
    (LOG_LINES_SUPPRESSED, LOG_LINES_SUPPRESSED_TOTAL, "_total"),
    (INDICATIONS_SHED, INDICATIONS_SHED_TOTAL, "_total"),
    (REPORT_AGE, REPORT_AGE_SECONDS, "_seconds"),
    (REPLICA_NODES_HELD, REPLICA_NODES_HELD_SAMPLE, ""),
    (REPLICAS_LIVE, REPLICAS_LIVE_SAMPLE, ""),
    (REDIS_ERRORS, REDIS_ERRORS_TOTAL, "_total"),
    (LEASE_GIVE_BACKS_LATE, LEASE_GIVE_BACKS_LATE_TOTAL, "_total"),
    (PLANS_FROM_REPLICAS, PLANS_FROM_REPLICAS_TOTAL, "_total"),
    (
        MAP_REPORTS_FROM_REPLICAS,
        MAP_REPORTS_FROM_REPLICAS_TOTAL,
        "_total",
    ),
    (COMMAND_CLAIMS, COMMAND_CLAIMS_TOTAL, "_total"),
    (SESSION_RECORDS, SESSION_RECORDS_TOTAL, "_total"),
    (FLEET_COUNTS, FLEET_COUNTS_SAMPLE, ""),
    (REPLICA, REPLICA_INFO, "_info"),
];
