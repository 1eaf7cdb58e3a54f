//! The emulator's `onos.topo.Topo`: `List` answers the emulated nodes and cells as onos-topo
//! objects; the rest is refused (read-only, List only).

use tokio_stream::wrappers::ReceiverStream;
use tonic::{Request, Response, Status};

use super::Svc;
use crate::e2::onos::topo;

#[tonic::async_trait]
impl topo::topo_server::Topo for Svc {
    type QueryStream = ReceiverStream<Result<topo::QueryResponse, Status>>;
    type WatchStream = ReceiverStream<Result<topo::WatchResponse, Status>>;

    async fn list(
        &self,
        request: Request<topo::ListRequest>,
    ) -> Result<Response<topo::ListResponse>, Status> {
        let kind = request
            .into_inner()
            .filters
            .and_then(|f| f.kind_filter)
            .and_then(|k| match k.filter {
                Some(topo::filter::Filter::Equal(e)) => Some(e.value),
                _ => None,
            });
        let objects = self
            .0
            .topology
            .to_objects()
            .into_iter()
            .filter(|o| {
                kind.as_ref().is_none_or(|k| match &o.obj {
                    Some(topo::object::Obj::Entity(e)) => &e.kind_id == k,
                    Some(topo::object::Obj::Relation(r)) => &r.kind_id == k,
                    _ => false,
                })
            })
            .collect();
        Ok(Response::new(topo::ListResponse { objects }))
    }

    async fn create(
        &self,
        _: Request<topo::CreateRequest>,
    ) -> Result<Response<topo::CreateResponse>, Status> {
        Err(read_only())
    }

    async fn get(
        &self,
        _: Request<topo::GetRequest>,
    ) -> Result<Response<topo::GetResponse>, Status> {
        Err(Status::unimplemented(
            "the emulator's topology answers List only",
        ))
    }

    async fn update(
        &self,
        _: Request<topo::UpdateRequest>,
    ) -> Result<Response<topo::UpdateResponse>, Status> {
        Err(read_only())
    }

    async fn delete(
        &self,
        _: Request<topo::DeleteRequest>,
    ) -> Result<Response<topo::DeleteResponse>, Status> {
        Err(read_only())
    }

    async fn query(
        &self,
        _: Request<topo::QueryRequest>,
    ) -> Result<Response<Self::QueryStream>, Status> {
        Err(Status::unimplemented(
            "the emulator's topology answers List only",
        ))
    }

    async fn watch(
        &self,
        _: Request<topo::WatchRequest>,
    ) -> Result<Response<Self::WatchStream>, Status> {
        Err(Status::unimplemented(
            "the emulator's topology answers List only",
        ))
    }
}

fn read_only() -> Status {
    Status::permission_denied("the emulator's topology is read-only")
}
