//! HTTP (axum): A1-EI flight plans and telemetry, the UAV/cell REST views, O-RAN SC health and
//! config, Prometheus metrics. Handlers are thin; errors map to status codes in one place
//! ([`ApiError`]).
//!
//! | route | |
//! |---|---|
//! | `POST /a1-ei/v1/ei-jobs/{ei_job_id}/results` | `utm.flightplan.v1` plan(s): 204, 400 naming the field, 413 above `max_plan_bytes`, 507 above `max_session_memory_bytes` |
//! | `DELETE /a1-ei/v1/ei-jobs/{ei_job_id}` | forget the job's plans and their UAVs' sessions: 204, 404 |
//! | `POST /a1-ei/v1/ei-jobs/{ei_job_id}/telemetry` | `{ue_id, time, lat/lng/alt_m or x/y/z}`: 204, 400, 404 unknown UE |
//! | `GET /v1/uavs?offset=&limit=` | the sessions, a page at a time (default 1000, at most 10,000; `X-Total-Count`) |
//! | `GET /v1/uavs/{ue_id}`, `/v1/cells` | JSON views |
//! | `DELETE /v1/uavs/{ue_id}` | forget one UAV: 204, 404 |
//!
//! Every error, the body limit's and a bad path's included, answers `{"error", "field"}`. A
//! POST must say `Content-Type: application/json` (415 otherwise).
//! | `GET /ric/v1/health/alive`, `/ric/v1/health/ready` | 200 / 503 |
//! | `GET /ric/v1/config` | the effective configuration |
//! | `GET /metrics`, `/ric/v1/metrics` | Prometheus text |

use std::sync::Arc;
use std::sync::atomic::{AtomicBool, Ordering};

use axum::Router;
use axum::body::Bytes;
use axum::extract::rejection::{BytesRejection, PathRejection};
use axum::extract::{DefaultBodyLimit, Path, State};
use axum::http::{StatusCode, header};
use axum::response::{IntoResponse, Response};
use axum::routing::{delete, get, post};
use serde_json::json;

use crate::wire::plan::{PlanFieldError, PlanLimits, parse_plans_limited};
use crate::wire::telemetry::parse_telemetry;
use crate::xapp::metrics::{ConnectionRefused, Metrics, PlanRefused};
use crate::xapp::state::{Shared, StoreError};

/// The HTTP side's state.
#[derive(Debug, Clone)]
pub struct AppState {
    /// The xApp.
    pub shared: Arc<Shared>,
    /// Set once the listeners are serving.
    pub ready: Arc<AtomicBool>,
    /// The bearer token writes need (`api_token_file`), if any.
    pub api_token: Option<Arc<str>>,
}

/// The body of every 500: the detail is in the xApp's log.
pub const INTERNAL_ERROR: &str =
    "internal error: the request was not completed (the xApp's log has the detail); retry later";

/// Errors, each with its status code and a stable JSON body `{"error", "field"}`.
#[derive(Debug, thiserror::Error)]
pub enum ApiError {
    /// A bad field in the request.
    #[error(transparent)]
    BadField(#[from] PlanFieldError),
    /// The named UE has no session.
    #[error("no UAV `{0}`: post its flight plan first")]
    UnknownUe(String),
    /// The xApp failed while handling a valid request (the detail is logged, not answered).
    #[error("{what}: {source}")]
    Internal {
        /// What it was doing.
        what: &'static str,
        /// Why it failed.
        #[source]
        source: Box<dyn std::error::Error + Send + Sync>,
    },
    /// The body is larger than `max_plan_bytes`.
    #[error("the body is larger than {0} bytes (max_plan_bytes): post fewer plans at a time")]
    TooLarge(usize),
    /// The plans would exceed the memory the xApp holds plans in.
    #[error(transparent)]
    Capacity(#[from] StoreError),
    /// A write without the bearer token `api_token_file` holds.
    #[error("this write needs `Authorization: Bearer <token>` (api_token_file)")]
    Unauthorized,
    /// The request body is not declared JSON.
    #[error("Content-Type must be application/json, got `{}`", .0.escape_debug())]
    NotJson(String),
    /// No EI job by that id holds plans.
    #[error("no plans were posted under EI job `{0}`")]
    UnknownJob(String),
    /// A change held (or refused) by this replica could not be shared with the others.
    #[error(
        "not shared with the other replicas (Redis: {0}): a post is held by this replica only, \
         a UAV's deletion was not made, a job's was made here only; send it again"
    )]
    NotShared(String),
    /// The body did not arrive within `http_body_read_timeout_ms`.
    #[error("the body did not arrive within {0} ms (http_body_read_timeout_ms): send it at once")]
    BodyTimeout(u64),
}

impl IntoResponse for ApiError {
    fn into_response(self) -> Response {
        let (code, field) = match &self {
            ApiError::BadField(e) => (StatusCode::BAD_REQUEST, Some(e.field.clone())),
            ApiError::UnknownUe(_) => (StatusCode::NOT_FOUND, None),
            ApiError::Internal { .. } => (StatusCode::INTERNAL_SERVER_ERROR, None),
            ApiError::TooLarge(_) => (StatusCode::PAYLOAD_TOO_LARGE, Some("$".to_string())),
            ApiError::Capacity(StoreError::Durable(_)) => (StatusCode::INTERNAL_SERVER_ERROR, None),
            ApiError::Capacity(_) => (StatusCode::INSUFFICIENT_STORAGE, None),
            ApiError::UnknownJob(_) => (StatusCode::NOT_FOUND, Some("ei_job_id".to_string())),
            ApiError::BodyTimeout(_) => (StatusCode::REQUEST_TIMEOUT, Some("$".to_string())),
            ApiError::NotShared(_) => (StatusCode::SERVICE_UNAVAILABLE, None),
            ApiError::Unauthorized => (StatusCode::UNAUTHORIZED, Some("Authorization".to_string())),
            ApiError::NotJson(_) => (
                StatusCode::UNSUPPORTED_MEDIA_TYPE,
                Some("Content-Type".to_string()),
            ),
        };
        // A 500's detail (a task's panic, the state file's error) is for the operator's log,
        // not for the client: it answers a stable message.
        let error = if code == StatusCode::INTERNAL_SERVER_ERROR {
            tracing::error!("{code}: {self}");
            INTERNAL_ERROR.to_string()
        } else {
            tracing::debug!("{code}: {self}");
            self.to_string()
        };
        (code, axum::Json(json!({"error": error, "field": field}))).into_response()
    }
}

/// The router. Separate from serving so that tests can call it without a socket.
pub fn app(state: AppState) -> Router {
    let limit = state.shared.config.max_plan_bytes;
    Router::new()
        .route("/a1-ei/v1/ei-jobs/{ei_job_id}/results", post(post_results))
        .route("/a1-ei/v1/ei-jobs/{ei_job_id}", delete(delete_job))
        .route(
            "/a1-ei/v1/ei-jobs/{ei_job_id}/telemetry",
            post(post_telemetry),
        )
        .route("/v1/uavs", get(get_uavs))
        .route("/v1/uavs/{ue_id}", get(get_uav).delete(delete_uav))
        .route("/v1/cells", get(get_cells))
        .route(
            "/ric/v1/health/alive",
            get(|| async { (StatusCode::OK, "alive\n") }),
        )
        .route("/ric/v1/health/ready", get(ready))
        .route("/ric/v1/config", get(get_config))
        .route("/metrics", get(metrics))
        .route("/ric/v1/metrics", get(metrics))
        .layer(DefaultBodyLimit::max(limit))
        .layer(axum::middleware::from_fn_with_state(
            state.clone(),
            read_body,
        ))
        .layer(axum::middleware::from_fn_with_state(
            state.clone(),
            authorise,
        ))
        .with_state(state)
}

/// Request bodies being read or parsed at once, each up to `max_plan_bytes`: the memory
/// budget counts this many bodies (and their parse) whatever the number of connections.
pub const PLAN_POSTS_AT_ONCE: usize = 8;

/// Reads a request's body before its handler runs, within `http_body_read_timeout_ms` (else
/// 408, and the connection closes: a client dripping its body cannot hold a connection slot
/// for long) and within the xApp's body budget (`PLAN_POSTS_AT_ONCE` x `max_plan_bytes` bytes
/// of bodies held at once, reserved as the bytes arrive and held until the handler answered).
async fn read_body(
    State(st): State<AppState>,
    req: axum::extract::Request,
    next: axum::middleware::Next,
) -> Response {
    use http_body_util::BodyExt;
    let c = &st.shared.config;
    let (limit, ms) = (c.max_plan_bytes, c.http_body_read_timeout_ms);
    let (parts, mut body) = req.into_parts();
    let deadline = tokio::time::Instant::now() + std::time::Duration::from_millis(ms);
    let budget = st.shared.body_budget.clone();
    let mut held: Option<tokio::sync::OwnedSemaphorePermit> = None;
    let mut buf: Vec<u8> = Vec::new();
    // A body that timed out closes its connection (the client may still be dripping it).
    let closing = |e: ApiError| {
        let timed_out = matches!(e, ApiError::BodyTimeout(_));
        let mut r = e.into_response();
        if timed_out {
            Metrics::reason(
                &st.shared.metrics.connections_refused,
                ConnectionRefused::HttpBodyTimeout,
            );
            r.headers_mut().insert(
                header::CONNECTION,
                header::HeaderValue::from_static("close"),
            );
        }
        r
    };
    // A declared length is reserved at once (no body holds part of the budget while it
    // waits for the rest); a chunked body reserves as its bytes arrive.
    let declared = parts
        .headers
        .get(header::CONTENT_LENGTH)
        .and_then(|v| v.to_str().ok())
        .and_then(|v| v.parse::<usize>().ok());
    // (A declared length over the limit reserves the limit: the body is read up to it and
    // refused there, as the client expects an answer after sending it.)
    let declared = declared.map(|n| n.min(limit));
    if let Some(n) = declared {
        if n > 0 {
            match tokio::time::timeout_at(deadline, budget.clone().acquire_many_owned(n as u32))
                .await
            {
                Err(_) => return closing(ApiError::BodyTimeout(ms)),
                Ok(Err(_)) => return closing(ApiError::TooLarge(limit)),
                Ok(Ok(p)) => held = Some(p),
            }
        }
    }
    let mut reserved = declared.unwrap_or(0);
    loop {
        let frame = match tokio::time::timeout_at(deadline, body.frame()).await {
            Err(_) => return closing(ApiError::BodyTimeout(ms)),
            Ok(None) => break,
            Ok(Some(Err(_))) => return closing(ApiError::TooLarge(limit)),
            Ok(Some(Ok(f))) => f,
        };
        let Ok(data) = frame.into_data() else {
            continue;
        };
        if buf.len() + data.len() > limit {
            return closing(ApiError::TooLarge(limit));
        }
        // Beyond what is reserved (all of it for a declared length); `limit` <= the budget,
        // so one body always fits once the others are done.
        let more = (buf.len() + data.len()).saturating_sub(reserved);
        if more > 0 {
            let n = more.min(u32::MAX as usize) as u32;
            let permit =
                tokio::time::timeout_at(deadline, budget.clone().acquire_many_owned(n)).await;
            match permit {
                Err(_) => return closing(ApiError::BodyTimeout(ms)),
                Ok(Err(_)) => return closing(ApiError::TooLarge(limit)),
                Ok(Ok(p)) => match held.as_mut() {
                    Some(h) => h.merge(p),
                    None => held = Some(p),
                },
            }
            reserved += more;
        }
        buf.extend_from_slice(&data);
    }
    let req = axum::extract::Request::from_parts(parts, axum::body::Body::from(buf));
    let response = next.run(req).await;
    drop(held);
    response
}

/// Writes (POST, DELETE) need the bearer token when one is configured; reads, health and
/// metrics stay open to probes and scrapers.
async fn authorise(
    State(st): State<AppState>,
    req: axum::extract::Request,
    next: axum::middleware::Next,
) -> Response {
    let write = matches!(
        *req.method(),
        axum::http::Method::POST | axum::http::Method::DELETE
    );
    if let (true, Some(token)) = (write, &st.api_token) {
        let presented = req
            .headers()
            .get(header::AUTHORIZATION)
            .and_then(|v| v.to_str().ok())
            .and_then(|v| v.strip_prefix("Bearer "))
            .unwrap_or("");
        if !crate::xapp::security::token_matches(presented.as_bytes(), token.as_bytes()) {
            let mut r = ApiError::Unauthorized.into_response();
            r.headers_mut().insert(
                header::WWW_AUTHENTICATE,
                axum::http::HeaderValue::from_static("Bearer"),
            );
            return r;
        }
    }
    next.run(req).await
}

/// A path segment, or the 400 naming it.
fn segment(p: Result<Path<String>, PathRejection>, field: &str) -> Result<String, ApiError> {
    p.map(|Path(v)| v).map_err(|e| {
        ApiError::BadField(PlanFieldError {
            field: field.into(),
            message: e.body_text(),
        })
    })
}

/// The body, or the 413 (or 400) saying why not.
fn body_bytes(b: Result<Bytes, BytesRejection>, limit: usize) -> Result<Bytes, ApiError> {
    b.map_err(|e| match e.status() {
        StatusCode::PAYLOAD_TOO_LARGE => ApiError::TooLarge(limit),
        _ => ApiError::BadField(PlanFieldError {
            field: "$".into(),
            message: e.body_text(),
        }),
    })
}

async fn post_results(
    State(st): State<AppState>,
    job: Result<Path<String>, PathRejection>,
    headers: axum::http::HeaderMap,
    body: Result<Bytes, BytesRejection>,
) -> Result<StatusCode, ApiError> {
    require_json(&headers)?;
    let c = &st.shared.config;
    let job = segment(job, "ei_job_id")?;
    let body = body_bytes(body, c.max_plan_bytes)?;
    let limits = PlanLimits {
        max_duration_s: c.max_plan_duration_s,
        max_plans: c.max_plans_per_request,
    };
    let plans =
        parse_plans_limited(&body, &st.shared.scenario, &job, &limits).inspect_err(|_| {
            Metrics::reason(&st.shared.metrics.plans_refused, PlanRefused::Invalid);
        })?;
    tracing::debug!(job, n = plans.len(), "flight plans received");
    // Over E2T a UE is reported by its AMF UE NGAP ID (40 bits) in canonical decimal: a plan
    // naming it otherwise is stored (the id is valid) but no report will ever match it. Said
    // once per stored post, within the peer log budget.
    let e2t_id = |id: &str| {
        id.parse::<u64>()
            .is_ok_and(|v| v < 1 << 40 && v.to_string() == id)
    };
    let over_e2t = st.shared.config.e2t_address.is_some();
    let unmatchable = if over_e2t {
        plans.iter().filter(|p| !e2t_id(&p.ue_id)).count()
    } else {
        0
    };
    let first = (unmatchable > 0)
        .then(|| plans.iter().find(|p| !e2t_id(&p.ue_id)))
        .flatten()
        .map(|p| p.ue_id.clone())
        .unwrap_or_default();
    // Sampling a plan and predicting the SINR along it (MOP, the planners, a model on the
    // predicted observation) is ~1 ms of CPU per plan: off the async workers, which carry the
    // E2T subscriptions.
    let shared = st.shared.clone();
    // Several replicas: the plans go to Redis once held here, for the others to take.
    let to_share = st.shared.replica.as_ref().map(|_| plans.clone());
    tokio::task::spawn_blocking(move || shared.store_plans(plans))
        .await
        .map_err(|e| ApiError::Internal {
            what: "storing flight plans",
            source: Box::new(e),
        })??;
    if let (Some(r), Some(plans)) = (&st.shared.replica, to_share) {
        r.share_plans(&plans, &st.shared.config)
            .await
            .map_err(|e| ApiError::NotShared(e.to_string()))?;
    }
    if unmatchable > 0 && st.shared.peer_log() {
        tracing::warn!(
            job,
            plans = unmatchable,
            "flight plans whose ue_id is not an AMF UE NGAP ID in decimal (first: {:?}): E2T \
             reports UEs by that id, so these UAVs will not be matched",
            first
        );
    }
    Ok(StatusCode::NO_CONTENT)
}

async fn delete_job(
    State(st): State<AppState>,
    job: Result<Path<String>, PathRejection>,
) -> Result<StatusCode, ApiError> {
    let job = segment(job, "ei_job_id")?;
    let removed = st.shared.remove_job_ues(&job);
    if removed.is_empty() {
        return Err(ApiError::UnknownJob(job));
    }
    if let Some(r) = &st.shared.replica {
        r.plans
            .remove(&removed)
            .await
            .map_err(|e| ApiError::NotShared(e.to_string()))?;
    }
    Ok(StatusCode::NO_CONTENT)
}

async fn delete_uav(
    State(st): State<AppState>,
    ue: Result<Path<String>, PathRejection>,
) -> Result<StatusCode, ApiError> {
    let ue = segment(ue, "ue_id")?;
    if st.shared.session_view(&ue).is_none() {
        return Err(ApiError::UnknownUe(ue));
    }
    // Several replicas: announced before it is removed here, so that a Redis away leaves it
    // everywhere (503: delete again) rather than gone here only.
    if let Some(r) = &st.shared.replica {
        r.plans
            .remove(std::slice::from_ref(&ue))
            .await
            .map_err(|e| ApiError::NotShared(e.to_string()))?;
    }
    if !st.shared.remove_uav(&ue) {
        return Err(ApiError::UnknownUe(ue));
    }
    Ok(StatusCode::NO_CONTENT)
}

async fn post_telemetry(
    State(st): State<AppState>,
    job: Result<Path<String>, PathRejection>,
    headers: axum::http::HeaderMap,
    body: Result<Bytes, BytesRejection>,
) -> Result<StatusCode, ApiError> {
    require_json(&headers)?;
    segment(job, "ei_job_id")?;
    let body = body_bytes(body, st.shared.config.max_plan_bytes)?;
    let (ue, fix) = parse_telemetry(&body, &st.shared.scenario).map_err(ApiError::BadField)?;
    if st.shared.store_telemetry(&ue, fix) {
        Ok(StatusCode::NO_CONTENT)
    } else {
        Err(ApiError::UnknownUe(ue))
    }
}

/// `GET /v1/uavs` paging: `?offset=N&limit=M` (UE id order).
#[derive(Debug, serde::Deserialize)]
struct Page {
    #[serde(default)]
    offset: usize,
    #[serde(default = "default_limit")]
    limit: usize,
}

/// Sessions per page by default; at most [`MAX_PAGE`].
fn default_limit() -> usize {
    1000
}

/// Largest page of `GET /v1/uavs`.
const MAX_PAGE: usize = 10_000;

async fn get_uavs(
    State(st): State<AppState>,
    page: Result<axum::extract::Query<Page>, axum::extract::rejection::QueryRejection>,
) -> Result<Response, ApiError> {
    let axum::extract::Query(page) = page.map_err(|e| {
        ApiError::BadField(PlanFieldError {
            field: "query".into(),
            message: e.body_text(),
        })
    })?;
    if page.limit == 0 || page.limit > MAX_PAGE {
        return Err(ApiError::BadField(PlanFieldError {
            field: "limit".into(),
            message: format!("must be in 1..={MAX_PAGE}"),
        }));
    }
    // The page's ids first, then only its views (100,000 views built and sorted for a page
    // of one took 250-300 ms on the async worker); off the async workers all the same.
    let shared = st.shared.clone();
    let (total, items) =
        tokio::task::spawn_blocking(move || shared.session_page(page.offset, page.limit))
            .await
            .map_err(|e| ApiError::Internal {
                what: "listing UAVs",
                source: Box::new(e),
            })?;
    Ok(([("x-total-count", total.to_string())], axum::Json(items)).into_response())
}

/// Refuses a body that does not say it is JSON (a cross-site form post says
/// `application/x-www-form-urlencoded` or `text/plain`).
fn require_json(headers: &axum::http::HeaderMap) -> Result<(), ApiError> {
    let ct = headers
        .get(header::CONTENT_TYPE)
        .and_then(|v| v.to_str().ok())
        .unwrap_or("");
    let essence = ct.split(';').next().unwrap_or("").trim();
    if essence.eq_ignore_ascii_case("application/json") {
        Ok(())
    } else {
        Err(ApiError::NotJson(ct.to_string()))
    }
}

async fn get_uav(
    State(st): State<AppState>,
    Path(ue): Path<String>,
) -> Result<impl IntoResponse, ApiError> {
    st.shared
        .session_view(&ue)
        .map(axum::Json)
        .ok_or(ApiError::UnknownUe(ue))
}

async fn get_cells(State(st): State<AppState>) -> impl IntoResponse {
    let nodes = st.shared.nodes();
    let cells: Vec<_> = st
        .shared
        .scenario
        .cells
        .iter()
        .enumerate()
        .map(|(i, c)| {
            let node = nodes.iter().find(|n| n.served.contains(&i));
            json!({
                "index": i,
                "name": c.name,
                "nr_cgi": st.shared.cells.cgi(i).to_string(),
                "x_m": c.x_m,
                "y_m": c.y_m,
                "tx_power_dbm": c.tx_power_dbm,
                "served_by": node.map(|n| n.global_e2_node_id.clone()),
                "connected": node.is_some(),
            })
        })
        .collect();
    axum::Json(json!({"cells": cells, "e2_nodes": nodes}))
}

/// Ready once the listeners serve. Not gated on E2 (the topology read, a node subscribed):
/// A1 must take a UAV's plan while E2 comes up or is down (plans are filed before take-off,
/// and a RIC restarts independently of its xApps), and readiness gates exactly that traffic.
/// The body says where E2 stands, `connected_e2_nodes` shows it and `UavHandoverNoE2Nodes`
/// alerts on no node for 2 minutes.
async fn ready(State(st): State<AppState>) -> impl IntoResponse {
    let sh = &st.shared;
    if !st.ready.load(Ordering::Acquire) {
        return (StatusCode::SERVICE_UNAVAILABLE, "starting\n".to_string());
    }
    if sh.config.e2t_address.is_none() {
        return (
            StatusCode::OK,
            "ready; no E2 (e2t_address unset)\n".to_string(),
        );
    }
    match sh.nodes.listed() {
        None => (
            StatusCode::OK,
            "ready (A1 open); E2: the topology has not been read yet (topo_address or \
             topology_file), no node subscribed\n"
                .to_string(),
        ),
        Some(listed) => (
            StatusCode::OK,
            format!(
                "ready; E2: {} of {listed} nodes subscribed{}\n",
                sh.nodes.subscribed(),
                if sh.metrics.state_durable.get() == 0 {
                    "; state_dir: the last write failed (state_write_errors_total)"
                } else {
                    ""
                }
            ),
        ),
    }
}

async fn get_config(State(st): State<AppState>) -> impl IntoResponse {
    let sh = &st.shared;
    axum::Json(json!({
        "xapp": sh.config,
        "policy": sh.policy.as_str(),
        "model": sh.model().map(|m| json!({"label": m.label(), "algo": m.algo()})),
        "scenario": {
            "preset": sh.scenario.radio.preset,
            "network_hash": sh.scenario.network_hash(),
            "cells": sh.scenario.cells.len(),
            "sinr_threshold_db": sh.params.sinr_threshold_db,
        },
    }))
}

/// Prometheus text 0.0.4 by default; OpenMetrics when the scraper asks for it.
async fn metrics(State(st): State<AppState>, headers: axum::http::HeaderMap) -> impl IntoResponse {
    let openmetrics = headers
        .get(header::ACCEPT)
        .and_then(|v| v.to_str().ok())
        .is_some_and(|a| a.contains("application/openmetrics-text"));
    st.shared.metrics.sync_cpu();
    let r = &st.shared.registry;
    if openmetrics {
        (
            [(
                header::CONTENT_TYPE,
                "application/openmetrics-text; version=1.0.0; charset=utf-8",
            )],
            crate::xapp::metrics::render(r),
        )
    } else {
        (
            [(
                header::CONTENT_TYPE,
                "text/plain; version=0.0.4; charset=utf-8",
            )],
            crate::xapp::metrics::render_prometheus(r),
        )
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[tokio::test]
    async fn a_500_answers_a_stable_message_and_keeps_the_detail_for_the_log() {
        let detail = "redb: page 17 is corrupt at /var/lib/uav-handover";
        let e = ApiError::Internal {
            what: "storing flight plans",
            source: detail.into(),
        };
        let r = e.into_response();
        assert_eq!(r.status(), StatusCode::INTERNAL_SERVER_ERROR);
        let body = axum::body::to_bytes(r.into_body(), 1 << 16).await.unwrap();
        let v: serde_json::Value = serde_json::from_slice(&body).unwrap();
        assert_eq!(v["error"], INTERNAL_ERROR);
        assert!(!String::from_utf8_lossy(&body).contains("redb"));
        let durable = ApiError::Capacity(StoreError::Durable(
            crate::xapp::store::StateFileError::Io(detail.into()),
        ));
        let body = axum::body::to_bytes(durable.into_response().into_body(), 1 << 16)
            .await
            .unwrap();
        assert!(!String::from_utf8_lossy(&body).contains("corrupt"));
    }
    use axum::body::Body;
    use axum::http::Request;
    use http_body_util::BodyExt;
    use tower::ServiceExt;

    fn state(ready: bool) -> AppState {
        let config = crate::xapp::XappConfig {
            policy: "a3".into(),
            ..Default::default()
        };
        AppState {
            shared: Shared::new(config, crate::scenario::Scenario::default_scenario(), None)
                .unwrap(),
            ready: Arc::new(AtomicBool::new(ready)),
            api_token: None,
        }
    }

    async fn call(st: &AppState, req: Request<Body>) -> (StatusCode, String, String) {
        let r = app(st.clone()).oneshot(req).await.unwrap();
        let status = r.status();
        let ct = r
            .headers()
            .get(header::CONTENT_TYPE)
            .map(|v| v.to_str().unwrap_or("").to_string())
            .unwrap_or_default();
        let body = r.into_body().collect().await.unwrap().to_bytes();
        (status, ct, String::from_utf8_lossy(&body).into_owned())
    }

    fn get(uri: &str) -> Request<Body> {
        Request::get(uri).body(Body::empty()).unwrap()
    }

    #[tokio::test]
    async fn readiness_follows_the_e2_endpoint() {
        let (code, _, _) = call(&state(false), get("/ric/v1/health/ready")).await;
        assert_eq!(code, StatusCode::SERVICE_UNAVAILABLE);
        let (code, _, _) = call(&state(true), get("/ric/v1/health/ready")).await;
        assert_eq!(code, StatusCode::OK);
        let (code, _, _) = call(&state(false), get("/ric/v1/health/alive")).await;
        assert_eq!(code, StatusCode::OK);
    }

    #[tokio::test]
    async fn a_post_not_declared_json_is_refused_with_415() {
        let st = state(true);
        for ct in ["application/x-www-form-urlencoded", "text/plain"] {
            let req = Request::post("/a1-ei/v1/ei-jobs/j/results")
                .header("content-type", ct)
                .body(Body::from("{}"))
                .unwrap();
            let (code, _, body) = call(&st, req).await;
            assert_eq!(code, StatusCode::UNSUPPORTED_MEDIA_TYPE, "{ct}: {body}");
            assert!(body.contains(r#""field":"Content-Type""#), "{body}");
        }
        let req = Request::post("/a1-ei/v1/ei-jobs/j/telemetry")
            .body(Body::from("{}"))
            .unwrap();
        assert_eq!(call(&st, req).await.0, StatusCode::UNSUPPORTED_MEDIA_TYPE);
    }

    #[tokio::test]
    async fn the_uav_list_is_paged_with_its_total() {
        let st = state(true);
        let plans: Vec<_> = (0..5)
            .map(|i| {
                crate::wire::plan::parse_plans(
                    format!(
                        r#"{{"ue_id": "u{i}", "waypoints": [
                        {{"x": 1, "y": 1, "z": 30, "time": "2026-12-13T21:00:00Z"}},
                        {{"x": 9, "y": 1, "z": 30, "time": "2026-12-13T21:00:10Z"}}]}}"#
                    )
                    .as_bytes(),
                    &st.shared.scenario,
                    "j",
                )
                .unwrap()
                .remove(0)
            })
            .collect();
        st.shared.store_plans(plans).unwrap();
        let req = Request::get("/v1/uavs?offset=1&limit=2")
            .body(Body::empty())
            .unwrap();
        let resp = app(st.clone()).oneshot(req).await.unwrap();
        assert_eq!(resp.headers()["x-total-count"], "5");
        let bytes = axum::body::to_bytes(resp.into_body(), 1 << 20)
            .await
            .unwrap();
        let v: serde_json::Value = serde_json::from_slice(&bytes).unwrap();
        let ids: Vec<&str> = v
            .as_array()
            .unwrap()
            .iter()
            .map(|s| s["ue_id"].as_str().unwrap())
            .collect();
        assert_eq!(ids, ["u1", "u2"]);
        let (code, _, _) = call(&st, get("/v1/uavs?limit=0")).await;
        assert_eq!(code, StatusCode::BAD_REQUEST);
    }

    #[tokio::test]
    async fn telemetry_for_an_unknown_uav_is_404_and_a_bad_one_400() {
        let st = state(true);
        let post = |body: &str| {
            Request::post("/a1-ei/v1/ei-jobs/j/telemetry")
                .header("content-type", "application/json")
                .body(Body::from(body.to_string()))
                .unwrap()
        };
        let (code, _, body) = call(
            &st,
            post(r#"{"ue_id": "nobody", "time": "2026-12-13T21:00:00Z", "x": 1, "y": 2, "z": 30}"#),
        )
        .await;
        assert_eq!(code, StatusCode::NOT_FOUND, "{body}");
        let (code, _, body) = call(
            &st,
            post(r#"{"ue_id": "u", "time": "2026-12-13T21:00:00Z", "x": 1}"#),
        )
        .await;
        assert_eq!(code, StatusCode::BAD_REQUEST, "{body}");
        let (code, _, body) = call(
            &st,
            post(r#"{"ue_id": "u", "time": "noon", "x": 1, "y": 2, "z": 3}"#),
        )
        .await;
        assert_eq!(code, StatusCode::BAD_REQUEST);
        assert!(body.contains(r#""field":"time""#), "{body}");
    }

    #[tokio::test]
    async fn metrics_are_prometheus_text_unless_openmetrics_is_asked_for() {
        let st = state(true);
        let (code, ct, body) = call(&st, get("/metrics")).await;
        assert_eq!(code, StatusCode::OK);
        assert!(ct.starts_with("text/plain; version=0.0.4"), "{ct}");
        assert!(!body.contains("# EOF"));
        let req = Request::get("/ric/v1/metrics")
            .header(
                header::ACCEPT,
                "application/openmetrics-text; version=1.0.0",
            )
            .body(Body::empty())
            .unwrap();
        let (_, ct, body) = call(&st, req).await;
        assert!(ct.starts_with("application/openmetrics-text"), "{ct}");
        assert!(body.ends_with("# EOF\n"));
    }

    #[tokio::test]
    async fn config_and_views_are_json() {
        let st = state(true);
        let (_, _, body) = call(&st, get("/ric/v1/config")).await;
        let v: serde_json::Value = serde_json::from_str(&body).unwrap();
        assert_eq!(v["policy"], "a3");
        assert_eq!(v["scenario"]["cells"], 5);
        let (_, _, body) = call(&st, get("/v1/cells")).await;
        let v: serde_json::Value = serde_json::from_str(&body).unwrap();
        assert_eq!(v["cells"][0]["nr_cgi"], "001-01-0x000004001");
        let (code, _, _) = call(&st, get("/v1/uavs/nobody")).await;
        assert_eq!(code, StatusCode::NOT_FOUND);
    }
}
