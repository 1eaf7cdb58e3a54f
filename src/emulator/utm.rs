//! The UTM feeder and the emulator's HTTP client of the xApp: flight plans posted as A1-EI job
//! results before take-off (the same message types the xApp reads, [`crate::wire::plan`]), and
//! `/metrics` read back for the ground-truth check.

use http_body_util::{BodyExt, Full};
use hyper::body::Bytes;

use crate::flight::FlightPlan;
use crate::scenario::Scenario;
use crate::wire::plan::{FlightPlanMessage, PlanFrame};

use super::EmulatorError;
use super::fleet::Assignment;

/// The EI job the emulator's UTM posts its plans under.
pub const EI_JOB: &str = "utm-emulator";
/// Plans per POST: well below the xApp's default body limit.
pub const PLANS_PER_POST: usize = 100;

/// A minimal HTTP/1.1 client for the xApp's REST side.
pub struct Http {
    addr: String,
    client: hyper_util::client::legacy::Client<
        hyper_util::client::legacy::connect::HttpConnector,
        Full<Bytes>,
    >,
}

impl Http {
    /// A client of the xApp at `addr`.
    pub fn new(addr: &str) -> Self {
        let client =
            hyper_util::client::legacy::Client::builder(hyper_util::rt::TokioExecutor::new())
                .build_http();
        Http {
            addr: addr.to_string(),
            client,
        }
    }

    /// One request; the status and the body as text.
    pub async fn request(
        &self,
        method: hyper::Method,
        path: &str,
        body: Vec<u8>,
    ) -> Result<(u16, String), EmulatorError> {
        let err = |d: String| EmulatorError::Http {
            addr: self.addr.clone(),
            detail: d,
        };
        let req = hyper::Request::builder()
            .method(method)
            .uri(format!("http://{}{path}", self.addr))
            .header("content-type", "application/json")
            .body(Full::new(Bytes::from(body)))
            .map_err(|e| err(e.to_string()))?;
        let resp = self.client.request(req).await.map_err(|e| {
            err(format!(
                "{path}: {e} (is the xApp running? start it with `uav-handover serve`, \
                     or run both with `uav-handover demo`)"
            ))
        })?;
        let status = resp.status().as_u16();
        let bytes = resp
            .into_body()
            .collect()
            .await
            .map_err(|e| err(e.to_string()))?
            .to_bytes();
        Ok((status, String::from_utf8_lossy(&bytes).into_owned()))
    }

    /// The xApp's `/metrics` text.
    pub async fn metrics(&self) -> Result<String, EmulatorError> {
        let (code, text) = self
            .request(hyper::Method::GET, "/metrics", Vec::new())
            .await?;
        if code != 200 {
            return Err(EmulatorError::Http {
                addr: self.addr.clone(),
                detail: format!("/metrics answered {code}"),
            });
        }
        Ok(text)
    }
}

/// Posts every UAV's plan (`plans[a.path]` for UE `a.ue_id`), its first waypoint at
/// `t0_unix_ns`, in chunks of [`PLANS_PER_POST`].
pub async fn post_plans(
    http: &Http,
    fleet: &[Assignment],
    plans: &[FlightPlan],
    t0_unix_ns: i128,
    frame: PlanFrame,
    scenario: &Scenario,
) -> Result<(), EmulatorError> {
    for chunk in fleet.chunks(PLANS_PER_POST) {
        let body: Vec<FlightPlanMessage> = chunk
            .iter()
            .map(|a| {
                FlightPlanMessage::from_plan(&plans[a.path], &a.ue_id, t0_unix_ns, frame, scenario)
            })
            .collect();
        let bytes = serde_json::to_vec(&body).map_err(|e| EmulatorError::Http {
            addr: http.addr.clone(),
            detail: format!("encoding flight plans: {e}"),
        })?;
        let (code, text) = http
            .request(
                hyper::Method::POST,
                &format!("/a1-ei/v1/ei-jobs/{EI_JOB}/results"),
                bytes,
            )
            .await?;
        if code != 204 {
            return Err(EmulatorError::Http {
                addr: http.addr.clone(),
                detail: format!("flight plans answered {code}: {text}"),
            });
        }
    }
    Ok(())
}

/// Waits until every replica in `replicas` holds the plan of every UAV in `fleet` (`GET
/// /v1/uavs/{ue_id}` answers 200), at most `within`; how long it took.
pub async fn wait_seen_by_all(
    replicas: &[Http],
    fleet: &[Assignment],
    within: std::time::Duration,
) -> Result<std::time::Duration, EmulatorError> {
    let start = std::time::Instant::now();
    for r in replicas {
        for a in fleet {
            loop {
                let (code, _) = r
                    .request(
                        hyper::Method::GET,
                        &format!("/v1/uavs/{}", a.ue_id),
                        Vec::new(),
                    )
                    .await?;
                if code == 200 {
                    break;
                }
                if start.elapsed() > within {
                    return Err(EmulatorError::Http {
                        addr: r.addr.clone(),
                        detail: format!(
                            "the plan of UE {} is not held there {} s after it was posted to \
                             another replica (is redis_address the same on every replica?)",
                            a.ue_id,
                            within.as_secs()
                        ),
                    });
                }
                tokio::time::sleep(std::time::Duration::from_millis(10)).await;
            }
        }
    }
    Ok(start.elapsed())
}

/// Every replica's counters summed, and the first answering one's `/metrics` text. With
/// several replicas, one that does not answer (it died) is left out, said at debug; an error
/// only when none answers.
pub async fn counters(
    replicas: &[Http],
) -> Result<(String, crate::emulator::report::Counters), EmulatorError> {
    let mut first = None;
    let mut last_error = None;
    let mut sum = crate::emulator::report::Counters::default();
    for r in replicas {
        match r.metrics().await {
            Ok(text) => {
                sum = sum.plus(crate::emulator::report::Counters::read(&text));
                first.get_or_insert(text);
            }
            Err(e) if replicas.len() > 1 => {
                tracing::debug!("a replica's counters left out: {e}");
                last_error = Some(e);
            }
            Err(e) => return Err(e),
        }
    }
    match (first, last_error) {
        (Some(text), _) => Ok((text, sum)),
        (None, Some(e)) => Err(e),
        (None, None) => Ok((String::new(), sum)),
    }
}
