//! UAV sessions: what the xApp holds per UAV (its flight plan, serving cell, policy state,
//! pending command, counters). The flight plan's wire format is [`crate::wire::plan`].

use std::sync::Arc;
use std::time::Instant;

use serde::Serialize;

use crate::e2::CellTable;
use crate::flight::Waypoint;
use crate::geometry::Position;
use crate::policy::{EpisodeContext, Policy, a3::A3};
use crate::radio::map::ReportFeed;
use crate::scenario::HandoverParams;
use crate::series::Series;
use crate::wire::plan::{PlanRecord, rfc3339};
use crate::wire::telemetry::Telemetry;
use crate::xapp::commands::CommandState;

/// Counters of one UAV.
#[derive(Debug, Clone, Copy, Default, PartialEq, Serialize, serde::Deserialize)]
pub struct SessionStats {
    /// UE reports received.
    pub reports: u64,
    /// Handovers acknowledged.
    pub handovers: u64,
    /// Reports with the serving SINR below the outage threshold.
    pub outage_reports: u64,
    /// Decisions taken by the A3 fallback.
    pub fallbacks: u64,
    /// Commands that failed or timed out.
    pub commands_failed: u64,
}

/// Everything the xApp holds for one UAV.
pub struct UavSession {
    /// The UE.
    pub ue_id: String,
    /// The plan, when one was received.
    pub plan: Option<Arc<PlanRecord>>,
    /// The plan sampled at the report period, with the model's prediction when the policy
    /// needs it: what the policy was reset with.
    pub ctx: EpisodeContext,
    /// The configured policy's state, reset with `ctx` (`None` without a plan, or when the
    /// policy refused the plan: A3 decides).
    pub policy: Option<Box<dyn Policy>>,
    /// A3, stepped on every report, deciding when the configured policy cannot.
    pub fallback: A3,
    /// Its serving cell, command in flight, answers awaited and counters: written only by
    /// its state machine ([`CommandState`]).
    pub cmd: CommandState,
    /// Last telemetry, overriding the plan's position while fresh.
    pub telemetry: Option<Telemetry>,
    /// Memory the held plan takes, bytes (counted against `max_session_memory_bytes`).
    pub plan_bytes: u64,
    /// Last report or plan update (idle expiry, `session_idle_expiry_s`).
    pub last_seen: Instant,
    /// Last report accepted from the node serving the UE: another node's claim of the UE is
    /// believed once that node has been silent about it for [`NODE_SILENCE`]. `None` until
    /// the first report after the session was made, its plan replaced (a new flight) or the
    /// xApp restarted: that report binds the UE to its node, whichever it is.
    pub serving_heard: Option<Instant>,
    /// Several replicas: [`crate::xapp::replicas::Replica::epoch`] when `serving_heard` was
    /// set (a change of the nodes held since unbinds the UE from its node).
    pub heard_epoch: u64,
    /// The UE's reports on their way into the radio map (de-filtering state).
    pub feed: ReportFeed,
    /// What the state file holds of its command state, as of the last snapshot that wrote
    /// it: a snapshot writes only the sessions that differ (`None`: not written yet).
    pub(crate) saved: Option<crate::xapp::store::StoredSession>,
    /// Several replicas: what the last session record this replica wrote of it to Redis held
    /// (`None`: none written since it was made or taken up here).
    pub(crate) shared: Option<SharedMark>,
    /// Several replicas: the moves between replicas its state has made
    /// ([`crate::replica::sessions::SessionRecord::generation`]).
    pub(crate) generation: u64,
    /// Several replicas: the collection time (Unix ms) of the last report this session
    /// counted ([`crate::replica::sessions::SessionRecord::heard_ms`]).
    pub(crate) counted_ms: Option<i64>,
    /// Several replicas: the collection time of the last report the record taken up here
    /// counted. The UE's first report after the take-up, if collected no later, is that
    /// report sent again (a paced E2T sends a node's step again to its new subscriber) and is
    /// not counted twice. Cleared at that report either way, so that a peer's clock stepping
    /// back cannot stop the counts.
    pub(crate) counted_before: Option<i64>,
    /// Several replicas: the target of a command another replica claimed for the UE from the
    /// cell it was reported on, found standing when this replica read the UE's session from
    /// Redis, and when. A report of the UE on that cell within `control_timeout_ms` is the
    /// command having run (its acknowledgement goes to the replica that sent it), not another
    /// node's stray report.
    pub(crate) claimed_elsewhere: Option<ClaimedElsewhere>,
}

/// A command another replica claimed for a UE, found standing when its session was read from
/// Redis ([`UavSession::claimed_elsewhere`]).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) struct ClaimedElsewhere {
    /// The cell it hands the UE from (where the UE was reported when it was found).
    pub source: crate::policy::CellId,
    /// The cell it hands the UE to.
    pub target: crate::policy::CellId,
    /// Its instance.
    pub instance: u32,
    /// Whether the UE's arrival on `target` counts its handover here: no record counts it
    /// (none was found, or the one found names another serving cell than `target`).
    pub count: bool,
    /// When it was found.
    pub at: Instant,
}

/// What a session record written to Redis held ([`crate::replica::sessions`]): the next one
/// is written when any of it but the report count changed, or that count is
/// [`crate::replica::sessions::REPORT_LAG`] further on.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) struct SharedMark {
    /// The serving cell.
    pub serving: Option<crate::policy::CellId>,
    /// Handovers counted.
    pub handovers: u64,
    /// Failed commands counted.
    pub commands_failed: u64,
    /// The A3 fallback's memory.
    pub fallback: Option<crate::policy::Memory>,
    /// The configured policy's memory.
    pub policy: Option<crate::policy::Memory>,
    /// The instance of the command in flight.
    pub pending: Option<u32>,
    /// Reports counted.
    pub reports: u64,
}

impl SharedMark {
    /// Whether a record of `now` is due, this having been the last written (`with_fallback`:
    /// whether a change of the A3 fallback's memory alone makes it due).
    pub fn due(&self, now: &SharedMark, with_fallback: bool) -> bool {
        let lag = crate::replica::sessions::REPORT_LAG;
        let kept = |m: &SharedMark| {
            (
                m.serving,
                m.handovers,
                m.commands_failed,
                m.policy,
                m.pending,
            )
        };
        kept(self) != kept(now)
            || (with_fallback && self.fallback != now.fallback)
            || now.reports >= self.reports.saturating_add(lag)
    }
}

/// How long the node serving a UE must have been silent about it before another node's
/// report of it is believed without a handover we commanded (radio link failure and
/// re-establishment on another node): ten report periods.
pub const NODE_SILENCE: std::time::Duration = std::time::Duration::from_secs(1);

/// Where a report puts the UAV on its plan: the plan step, the position then and next.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Located {
    /// Plan step of the report's collection time.
    pub step: usize,
    /// Position at that time (the plan's, or fresh telemetry's).
    pub here: Position,
    /// Planned position one step later.
    pub next: Position,
}

impl UavSession {
    /// A session for `ue_id` with `plan` (or none), its policy reset.
    pub fn new(
        ue_id: &str,
        plan: Option<Arc<PlanRecord>>,
        policy: Option<Box<dyn Policy>>,
        fallback: A3,
        ctx: EpisodeContext,
    ) -> Self {
        UavSession {
            ue_id: ue_id.to_string(),
            plan,
            ctx,
            policy,
            fallback,
            cmd: CommandState::default(),
            telemetry: None,
            plan_bytes: 0,
            last_seen: Instant::now(),
            serving_heard: None,
            heard_epoch: 0,
            feed: ReportFeed::new(0, 0),
            saved: None,
            shared: None,
            generation: 0,
            counted_ms: None,
            counted_before: None,
            claimed_elsewhere: None,
        }
    }
}

impl UavSession {
    /// The plan step and positions at collection time `report_ns` (ns since the Unix epoch),
    /// `None` outside the plan (or without one). On the step grid the sampled plan is read;
    /// off it, the plan is interpolated. Telemetry no older than `telemetry_max_age_ns`
    /// overrides the position.
    pub fn locate(
        &self,
        report_ns: i128,
        step_s: f64,
        telemetry_max_age_ns: i128,
    ) -> Option<Located> {
        let p = self.plan.as_ref()?;
        let step_ns = (step_s * 1e9).round() as i128;
        let dt_ns = report_ns - p.t0_unix_ns;
        let k = (dt_ns as f64 / step_ns as f64).round();
        if k < 0.0 || k as usize >= self.ctx.plan.len() {
            return None;
        }
        let k = k as usize;
        let on_grid = (dt_ns - k as i128 * step_ns).abs() < 1_000_000;
        let t_s = dt_ns as f64 * 1e-9;
        let (mut here, next) = if on_grid {
            let here = self.ctx.plan[k];
            (here, self.ctx.plan.get(k + 1).copied().unwrap_or(here))
        } else {
            (p.plan.position_at(t_s), p.plan.position_at(t_s + step_s))
        };
        if let Some(t) = self.telemetry {
            if (report_ns - t.unix_ns).abs() <= telemetry_max_age_ns {
                here = t.position;
            }
        }
        Some(Located {
            step: k,
            here,
            next,
        })
    }
}

/// The episode context of a received plan: sampled at the step, and the model's prediction
/// along it when `predict` is given (MOP, planner).
pub fn plan_context(
    plan: Option<&PlanRecord>,
    n_cells: usize,
    params: &HandoverParams,
    predict: Option<&crate::radio::Channel>,
) -> EpisodeContext {
    let positions: Arc<[Position]> = match plan {
        Some(p) => p.plan.sample(params.step_s).into(),
        None => Arc::from(Vec::new()),
    };
    let predicted = match predict {
        Some(ch) => ch.expected_sinr_along(&positions),
        None => Series::zeros(0, n_cells),
    };
    EpisodeContext {
        n_cells,
        params: params.clone(),
        plan: positions,
        predicted_sinr_db: Arc::new(predicted),
        realised_sinr_db: None,
    }
}

/// A session's JSON view (`GET /v1/uavs/{ue_id}`).
#[derive(Debug, Clone, Serialize)]
pub struct SessionView {
    /// The UE.
    pub ue_id: String,
    /// UTM's flight id.
    pub flight_id: Option<String>,
    /// Serving cell index and name.
    pub serving_cell: Option<usize>,
    /// Serving cell NR CGI.
    pub serving_nr_cgi: Option<String>,
    /// Target of the command in flight.
    pub pending_target: Option<usize>,
    /// Counters.
    pub stats: SessionStats,
    /// The configured policy's memory of earlier steps, if it keeps one (A3: its
    /// time-to-trigger timer, `[neighbour, since step]`): what moves with the UAV to another
    /// replica.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub policy_memory: Option<crate::policy::Memory>,
    /// Plan start, RFC 3339.
    pub plan_start: Option<String>,
    /// Plan duration, s.
    pub plan_duration_s: Option<f64>,
    /// Plan waypoints (local frame) when asked for.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub plan: Option<Vec<Waypoint>>,
}

impl UavSession {
    /// The JSON view (cells named by `cells`); with the plan's waypoints when `with_plan`.
    pub fn view(&self, with_plan: bool, cells: &CellTable) -> SessionView {
        let serving = self.cmd.serving();
        SessionView {
            ue_id: self.ue_id.clone(),
            flight_id: self.plan.as_ref().map(|p| p.flight_id.clone()),
            serving_cell: serving,
            serving_nr_cgi: serving.map(|c| cells.cgi(c).to_string()),
            pending_target: self.cmd.pending().map(|p| p.target()),
            stats: self.cmd.stats(),
            policy_memory: self.policy.as_ref().and_then(|p| p.memory()),
            plan_start: self.plan.as_ref().map(|p| rfc3339(p.t0_unix_ns)),
            plan_duration_s: self.plan.as_ref().map(|p| p.plan.duration_s()),
            plan: if with_plan {
                self.plan.as_ref().map(|p| p.plan.waypoints.clone())
            } else {
                None
            },
        }
    }
}
