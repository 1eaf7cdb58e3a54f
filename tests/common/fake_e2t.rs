//! A minimal fake of SD-RAN's E2T (`onos.e2t.e2.v1beta1.SubscriptionService` only) for tests
//! that must send what the emulator never would: indications faster than it can encode them,
//! undecodable or oversized ones. Each subscription's stream sender is kept, by E2 node id, for
//! the test to drive.

use std::collections::HashMap;
use std::path::{Path, PathBuf};
use std::sync::{Arc, Mutex};
use std::time::{Duration, Instant};

use tokio::sync::mpsc;
use tokio_stream::wrappers::ReceiverStream;
use tonic::{Request, Response, Status};
use uav_handover::e2::onos::e2t;

/// A subscription's stream, as the fake E2T sends on it.
pub type Tx = mpsc::Sender<Result<e2t::SubscribeResponse, Status>>;

/// The fake E2T.
#[derive(Clone)]
pub struct FakeE2t {
    /// Indications held for a subscriber that reads slowly; beyond, `try_send` fails.
    queue: usize,
    /// Per E2 node id: the latest subscription's sender and how many subscriptions came.
    subs: Arc<Mutex<HashMap<String, (Tx, usize)>>>,
}

#[tonic::async_trait]
impl e2t::subscription_service_server::SubscriptionService for FakeE2t {
    type SubscribeStream = ReceiverStream<Result<e2t::SubscribeResponse, Status>>;

    async fn subscribe(
        &self,
        request: Request<e2t::SubscribeRequest>,
    ) -> Result<Response<Self::SubscribeStream>, Status> {
        let node = request
            .get_ref()
            .headers
            .as_ref()
            .map(|h| h.e2_node_id.clone())
            .unwrap_or_default();
        let (tx, rx) = mpsc::channel(self.queue);
        let ack = e2t::SubscribeResponse {
            headers: Some(e2t::ResponseHeaders::default()),
            message: Some(e2t::subscribe_response::Message::Ack(
                e2t::Acknowledgement {
                    channel_id: "fake".into(),
                },
            )),
        };
        let _ = tx.send(Ok(ack)).await;
        let mut subs = self.subs.lock().unwrap();
        let n = subs.get(&node).map_or(0, |s| s.1);
        subs.insert(node, (tx, n + 1));
        Ok(Response::new(ReceiverStream::new(rx)))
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

impl FakeE2t {
    /// Serves a fake E2T on loopback holding `queue` indications per subscriber; its address.
    pub async fn serve(queue: usize) -> (Self, String) {
        let (fake, _topo, addr) = Self::serve_with_topo(queue).await;
        (fake, addr)
    }

    /// The latest subscription to `node` once there are at least `n` (waits up to 10 s).
    pub async fn subscription(&self, node: &str, n: usize) -> Tx {
        let deadline = Instant::now() + Duration::from_secs(10);
        loop {
            if let Some((tx, k)) = self.subs.lock().unwrap().get(node) {
                if *k >= n {
                    return tx.clone();
                }
            }
            assert!(
                Instant::now() < deadline,
                "no subscription {n} to {node} within 10 s"
            );
            tokio::time::sleep(Duration::from_millis(10)).await;
        }
    }

    /// How many subscriptions `node` has had.
    pub fn subscriptions(&self, node: &str) -> usize {
        self.subs.lock().unwrap().get(node).map_or(0, |s| s.1)
    }
}

/// A topology file in `dir` for `layout` (per node: served cells, neighbour cells), the
/// emulator's node ids.
pub fn topology_file(dir: &Path, layout: &[(Vec<usize>, Vec<usize>)]) -> PathBuf {
    let file = dir.join("topology.json");
    let json = serde_json::to_string(&uav_handover::emulator::e2t::topology(
        layout,
        &uav_handover::e2::CellTable::numbered(5),
    ))
    .unwrap();
    std::fs::write(&file, json).unwrap();
    file
}

/// A fake onos-topo (`List` only), its objects set by the test: a topology that changes while
/// the xApp runs.
#[derive(Clone, Default)]
pub struct FakeTopo {
    objects: Arc<Mutex<Vec<uav_handover::e2::onos::topo::Object>>>,
}

impl FakeTopo {
    /// Lists `topology` from now on.
    pub fn set(&self, topology: &uav_handover::e2::topology::Topology) {
        *self.objects.lock().unwrap() = topology.to_objects();
    }
}

#[tonic::async_trait]
impl uav_handover::e2::onos::topo::topo_server::Topo for FakeTopo {
    type QueryStream = ReceiverStream<Result<uav_handover::e2::onos::topo::QueryResponse, Status>>;
    type WatchStream = ReceiverStream<Result<uav_handover::e2::onos::topo::WatchResponse, Status>>;

    async fn list(
        &self,
        _: Request<uav_handover::e2::onos::topo::ListRequest>,
    ) -> Result<Response<uav_handover::e2::onos::topo::ListResponse>, Status> {
        let objects = self.objects.lock().unwrap().clone();
        Ok(Response::new(uav_handover::e2::onos::topo::ListResponse {
            objects,
        }))
    }
    async fn create(
        &self,
        _: Request<uav_handover::e2::onos::topo::CreateRequest>,
    ) -> Result<Response<uav_handover::e2::onos::topo::CreateResponse>, Status> {
        Err(Status::unimplemented("List only"))
    }
    async fn get(
        &self,
        _: Request<uav_handover::e2::onos::topo::GetRequest>,
    ) -> Result<Response<uav_handover::e2::onos::topo::GetResponse>, Status> {
        Err(Status::unimplemented("List only"))
    }
    async fn update(
        &self,
        _: Request<uav_handover::e2::onos::topo::UpdateRequest>,
    ) -> Result<Response<uav_handover::e2::onos::topo::UpdateResponse>, Status> {
        Err(Status::unimplemented("List only"))
    }
    async fn delete(
        &self,
        _: Request<uav_handover::e2::onos::topo::DeleteRequest>,
    ) -> Result<Response<uav_handover::e2::onos::topo::DeleteResponse>, Status> {
        Err(Status::unimplemented("List only"))
    }
    async fn query(
        &self,
        _: Request<uav_handover::e2::onos::topo::QueryRequest>,
    ) -> Result<Response<Self::QueryStream>, Status> {
        Err(Status::unimplemented("List only"))
    }
    async fn watch(
        &self,
        _: Request<uav_handover::e2::onos::topo::WatchRequest>,
    ) -> Result<Response<Self::WatchStream>, Status> {
        Err(Status::unimplemented("List only"))
    }
}

impl FakeE2t {
    /// [`FakeE2t::serve`] with a [`FakeTopo`] on the same address.
    pub async fn serve_with_topo(queue: usize) -> (Self, FakeTopo, String) {
        let fake = FakeE2t {
            queue,
            subs: Arc::default(),
        };
        let topo = FakeTopo::default();
        let listener = tokio::net::TcpListener::bind("127.0.0.1:0").await.unwrap();
        let addr = listener.local_addr().unwrap().to_string();
        tokio::spawn(
            tonic::transport::Server::builder()
                .add_service(
                    e2t::subscription_service_server::SubscriptionServiceServer::new(fake.clone()),
                )
                .add_service(uav_handover::e2::onos::topo::topo_server::TopoServer::new(
                    topo.clone(),
                ))
                .serve_with_incoming(tokio_stream::wrappers::TcpListenerStream::new(listener)),
        );
        (fake, topo, addr)
    }
}
