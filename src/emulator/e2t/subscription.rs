//! The emulator's `onos.e2t.e2.v1beta1.SubscriptionService`: a KPM subscription to a node
//! becomes the flight loop's handle of that node (the stream of its indications).

use std::sync::Arc;
use std::sync::atomic::Ordering;

use tokio::sync::mpsc;
use tokio_stream::wrappers::ReceiverStream;
use tonic::{Request, Response, Status};

use super::{Subscribed, Svc, node_id};
use crate::e2::onos::e2t;
use crate::e2::{self, sm};

type SubscribeStream = ReceiverStream<Result<e2t::SubscribeResponse, Status>>;

#[tonic::async_trait]
impl e2t::subscription_service_server::SubscriptionService for Svc {
    type SubscribeStream = SubscribeStream;

    async fn subscribe(
        &self,
        request: Request<e2t::SubscribeRequest>,
    ) -> Result<Response<Self::SubscribeStream>, Status> {
        let settles = request.metadata().get(e2::SETTLES_HEADER).is_some();
        let req = request.into_inner();
        let node = self.node_of(req.headers.as_ref(), sm::KPM_SM)?;
        let spec = req
            .subscription
            .as_ref()
            .ok_or_else(|| Status::invalid_argument("subscription missing"))?;
        let trigger = spec
            .event_trigger
            .as_ref()
            .map(|t| t.payload.as_slice())
            .unwrap_or_default();
        let action = spec
            .actions
            .first()
            .ok_or_else(|| Status::invalid_argument("subscription.actions: none"))?;
        let kpm = sm::decode_kpm_subscription(trigger, &action.payload)
            .map_err(|e| Status::invalid_argument(e.to_string()))?;
        let (tx, rx) = mpsc::channel(1024);
        let serial = self.0.next_serial.fetch_add(1, Ordering::Relaxed);
        let ack = e2t::SubscribeResponse {
            headers: Some(e2t::ResponseHeaders::default()),
            message: Some(e2t::subscribe_response::Message::Ack(
                e2t::Acknowledgement {
                    channel_id: format!(
                        "{}:{}:{}:{}",
                        req.headers.as_ref().map_or("", |h| h.app_id.as_str()),
                        req.headers
                            .as_ref()
                            .map_or("", |h| h.app_instance_id.as_str()),
                        node_id(node),
                        req.transaction_id
                    ),
                },
            )),
        };
        let _ = tx.send(Ok(ack)).await;
        self.0
            .subscribed
            .send(Subscribed {
                node,
                serial,
                period_ms: kpm.period_ms,
                // Names one measurement per cell: the node reports in that order, nameless.
                layout: sm::MeasurementLayout::from_names(&kpm.measurements).map(Arc::new),
                stream: tx,
                settles,
            })
            .map_err(|_| Status::unavailable("the emulator has stopped"))?;
        let mut response = Response::new(ReceiverStream::new(rx));
        if self.0.pace {
            response.metadata_mut().insert(
                e2::PACING_HEADER,
                tonic::metadata::MetadataValue::from(serial),
            );
        }
        Ok(response)
    }

    async fn unsubscribe(
        &self,
        _request: Request<e2t::UnsubscribeRequest>,
    ) -> Result<Response<e2t::UnsubscribeResponse>, Status> {
        Ok(Response::new(e2t::UnsubscribeResponse {
            headers: Some(e2t::ResponseHeaders::default()),
        }))
    }
}
