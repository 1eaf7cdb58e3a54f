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
