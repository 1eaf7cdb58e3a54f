//! What an E2T peer can make the xApp hold while a message arrives: the bytes of messages not
//! yet complete, over every subscription stream together (`e2_receive_buffer_bytes`), and how
//! long one may stay partial (`e2_message_deadline_ms`).
//!
//! tonic buffers a streamed message until its last byte (up to `max_e2_message_bytes`), so
//! 256 streams each sending one message of 4 MiB less 16 bytes, never finished, held 1 GiB.
//! [`Bounded`] wraps the E2T channel: it reads gRPC's length-prefixed framing (a flag byte and
//! a 4-byte big-endian length before each message) as the response bytes pass, counts the
//! bytes of each stream's partial message against one [`ReceiveBudget`], and ends a stream
//! whose next bytes would pass it, or whose message stays partial past the deadline, with a
//! [`ReceiveRefused`] status: that subscription is counted and opened again after a backoff,
//! the others go on. A complete message waiting for its decode holds its bytes in the same
//! budget ([`ReceiveBudget::hold_message`]); one that finds no room is shed, counted.

use std::future::Future;
use std::pin::Pin;
use std::sync::Arc;
use std::task::{Context, Poll};
use std::time::Duration;

use axum::body::Bytes;
use axum::http;
use http_body::Frame;
use tonic::body::Body;
use tonic::codegen::Service;
use tonic::transport::Channel;

pub use crate::budget::{HeldMessage, ReceiveBudget};

/// Why a stream was ended while a message arrived.
#[derive(Debug, Clone, thiserror::Error)]
pub enum ReceiveRefused {
    /// Its next bytes would take the partial messages past the budget.
    #[error(
        "E2T messages not yet complete would pass e2_receive_buffer_bytes ({cap} bytes): this \
         stream's partial message was dropped"
    )]
    Budget {
        /// The budget.
        cap: usize,
    },
    /// Its message stayed partial past the deadline.
    #[error("an E2T message stayed partial for {} ms (e2_message_deadline_ms)", .0.as_millis())]
    Deadline(Duration),
}

impl ReceiveRefused {
    /// The status the stream ends with (the refusal as its source).
    fn status(self) -> tonic::Status {
        let mut s = match &self {
            ReceiveRefused::Budget { .. } => tonic::Status::resource_exhausted(self.to_string()),
            ReceiveRefused::Deadline(_) => tonic::Status::deadline_exceeded(self.to_string()),
        };
        s.set_source(Arc::new(self));
        s
    }

    /// The refusal a stream's status carries, if the budget ended it.
    pub fn of(status: &tonic::Status) -> Option<&ReceiveRefused> {
        std::error::Error::source(status).and_then(|e| e.downcast_ref::<ReceiveRefused>())
    }
}

/// The E2T channel, each response body counted against the budget.
#[derive(Debug, Clone)]
pub struct Bounded {
    inner: Channel,
    budget: Arc<ReceiveBudget>,
}

impl Bounded {
    /// `inner`, its responses counted against `budget`.
    pub fn new(inner: Channel, budget: Arc<ReceiveBudget>) -> Self {
        Bounded { inner, budget }
    }
}

impl Service<http::Request<Body>> for Bounded {
    type Response = http::Response<Body>;
    type Error = tonic::transport::Error;
    type Future =
        Pin<Box<dyn Future<Output = Result<http::Response<Body>, tonic::transport::Error>> + Send>>;

    fn poll_ready(&mut self, cx: &mut Context<'_>) -> Poll<Result<(), Self::Error>> {
        Service::poll_ready(&mut self.inner, cx)
    }

    fn call(&mut self, req: http::Request<Body>) -> Self::Future {
        let call = Service::call(&mut self.inner, req);
        let budget = self.budget.clone();
        Box::pin(async move {
            let r = call.await?;
            Ok(r.map(|b| Body::new(BoundedBody::new(b, budget))))
        })
    }
}

/// gRPC's message framing, read as bytes pass: how many bytes of the message now arriving
/// have come.
#[derive(Debug, Default, Clone, Copy, PartialEq)]
struct Framing {
    /// Bytes of the 5-byte prefix seen.
    prefix_seen: usize,
    /// The length being read, big-endian.
    len: u32,
    /// Bytes of the message body still to come.
    left: u64,
    /// Bytes of the current message (prefix included) seen; 0 between messages.
    current: usize,
}

impl Framing {
    /// Reads `d`; how many messages it completed.
    fn feed(&mut self, mut d: &[u8]) -> usize {
        let mut done = 0;
        while !d.is_empty() {
            if self.prefix_seen < 5 {
                let b = d[0];
                d = &d[1..];
                // Byte 0 is the compression flag, 1..5 the length.
                if self.prefix_seen > 0 {
                    self.len = (self.len << 8) | b as u32;
                }
                self.prefix_seen += 1;
                self.current += 1;
                if self.prefix_seen == 5 {
                    self.left = self.len as u64;
                } else {
                    continue;
                }
            } else {
                let take = (self.left as usize).min(d.len());
                self.left -= take as u64;
                self.current += take;
                d = &d[take..];
            }
            if self.left == 0 {
                *self = Framing::default();
                done += 1;
            }
        }
        done
    }
}

/// A response body whose partial message is counted and timed.
struct BoundedBody {
    inner: Body,
    budget: Arc<ReceiveBudget>,
    framing: Framing,
    /// Bytes this stream holds of the budget.
    held: usize,
    /// When the partial message must be complete.
    due: Option<Pin<Box<tokio::time::Sleep>>>,
}

impl BoundedBody {
    fn new(inner: Body, budget: Arc<ReceiveBudget>) -> Self {
        BoundedBody {
            inner,
            budget,
            framing: Framing::default(),
            held: 0,
            due: None,
        }
    }

    /// Counts `now` bytes held instead of `self.held`; refused past the budget (then this
    /// stream holds nothing).
    fn hold(&mut self, now: usize) -> Result<(), ReceiveRefused> {
        if now > self.held {
            let more = now - self.held;
            if !self.budget.try_add(more) {
                self.budget.release(self.held);
                self.held = 0;
                return Err(ReceiveRefused::Budget {
                    cap: self.budget.cap(),
                });
            }
        } else {
            self.budget.release(self.held - now);
        }
        self.held = now;
        Ok(())
    }

    /// Reads one data frame's bytes.
    fn account(&mut self, data: &[u8]) -> Result<(), ReceiveRefused> {
        let was_partial = self.framing.current > 0;
        let completed = self.framing.feed(data);
        self.hold(self.framing.current)?;
        if self.framing.current == 0 {
            self.due = None;
        } else if !was_partial || completed > 0 {
            // A new message started: its own deadline.
            self.due = Some(Box::pin(tokio::time::sleep(self.budget.deadline())));
        }
        Ok(())
    }
}

impl Drop for BoundedBody {
    fn drop(&mut self) {
        self.budget.release(self.held);
    }
}

impl http_body::Body for BoundedBody {
    type Data = Bytes;
    type Error = tonic::Status;

    fn poll_frame(
        self: Pin<&mut Self>,
        cx: &mut Context<'_>,
    ) -> Poll<Option<Result<Frame<Bytes>, tonic::Status>>> {
        let this = self.get_mut();
        match Pin::new(&mut this.inner).poll_frame(cx) {
            Poll::Ready(Some(Ok(frame))) => {
                if let Some(data) = frame.data_ref() {
                    if let Err(e) = this.account(data) {
                        return Poll::Ready(Some(Err(e.status())));
                    }
                }
                Poll::Ready(Some(Ok(frame)))
            }
            Poll::Pending => match this.due.as_mut().map(|d| d.as_mut().poll(cx)) {
                Some(Poll::Ready(())) => {
                    this.due = None;
                    let _ = this.hold(0);
                    let e = ReceiveRefused::Deadline(this.budget.deadline());
                    Poll::Ready(Some(Err(e.status())))
                }
                _ => Poll::Pending,
            },
            other => other,
        }
    }

    fn is_end_stream(&self) -> bool {
        self.inner.is_end_stream()
    }

    fn size_hint(&self) -> http_body::SizeHint {
        self.inner.size_hint()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A gRPC message of `n` body bytes, prefix included.
    fn message(n: usize) -> Vec<u8> {
        let mut m = vec![0u8];
        m.extend_from_slice(&(n as u32).to_be_bytes());
        m.extend(std::iter::repeat_n(7u8, n));
        m
    }

    #[test]
    fn framing_follows_messages_split_anywhere() {
        let mut wire = message(300);
        wire.extend(message(0));
        wire.extend(message(10));
        for cut in [1, 3, 5, 6, 200, 305, 306, 310, 312] {
            let mut f = Framing::default();
            let a = f.feed(&wire[..cut]);
            let b = f.feed(&wire[cut..]);
            assert_eq!(a + b, 3, "cut at {cut}");
            assert_eq!(f, Framing::default(), "cut at {cut}");
        }
        let mut f = Framing::default();
        assert_eq!(f.feed(&wire[..100]), 0);
        assert_eq!(f.current, 100);
    }

    /// A body of `chunks`, then pending for ever (`pending_after`) or ended.
    struct Chunks(std::collections::VecDeque<Vec<u8>>, bool);

    impl http_body::Body for Chunks {
        type Data = Bytes;
        type Error = tonic::Status;
        fn poll_frame(
            self: Pin<&mut Self>,
            _: &mut Context<'_>,
        ) -> Poll<Option<Result<Frame<Bytes>, tonic::Status>>> {
            let this = self.get_mut();
            match this.0.pop_front() {
                Some(c) => Poll::Ready(Some(Ok(Frame::data(Bytes::from(c))))),
                None if this.1 => Poll::Pending,
                None => Poll::Ready(None),
            }
        }
    }

    fn body_of(chunks: Vec<Vec<u8>>, pending_after: bool) -> Body {
        Body::new(Chunks(chunks.into(), pending_after))
    }

    async fn drain(mut b: BoundedBody) -> Result<usize, tonic::Status> {
        use http_body_util::BodyExt;
        let mut n = 0;
        while let Some(f) = b.frame().await {
            n += f?.into_data().map_or(0, |d| d.len());
        }
        Ok(n)
    }

    #[tokio::test]
    async fn partial_messages_past_the_budget_end_their_stream_and_free_what_they_held() {
        let budget = Arc::new(ReceiveBudget::new(1000, Duration::from_secs(60)));
        // One stream holds 600 bytes of a message never finished.
        let m = message(2000);
        let mut first = BoundedBody::new(body_of(vec![m[..600].to_vec()], true), budget.clone());
        {
            use http_body_util::BodyExt;
            first.frame().await.unwrap().unwrap();
        }
        assert_eq!(budget.held(), 600);
        // A second stream's partial 500 would pass 1000: it is ended, holding nothing.
        let second = BoundedBody::new(body_of(vec![m[..500].to_vec()], false), budget.clone());
        let e = drain(second).await.unwrap_err();
        assert_eq!(e.code(), tonic::Code::ResourceExhausted);
        assert!(matches!(
            ReceiveRefused::of(&e),
            Some(ReceiveRefused::Budget { cap: 1000 })
        ));
        assert_eq!(budget.held(), 600);
        // Whole messages pass whatever their number; only partial bytes count.
        let whole = BoundedBody::new(
            body_of((0..50).map(|_| message(900)).collect(), false),
            budget.clone(),
        );
        assert_eq!(drain(whole).await.unwrap(), 50 * 905);
        drop(first);
        assert_eq!(budget.held(), 0);
    }

    #[tokio::test]
    async fn a_message_partial_past_the_deadline_ends_its_stream() {
        let budget = Arc::new(ReceiveBudget::new(1 << 20, Duration::from_millis(200)));
        let m = message(100);
        let b = BoundedBody::new(body_of(vec![m[..50].to_vec()], true), budget.clone());
        let e = drain(b).await.unwrap_err();
        assert_eq!(e.code(), tonic::Code::DeadlineExceeded);
        assert!(matches!(
            ReceiveRefused::of(&e),
            Some(ReceiveRefused::Deadline(_))
        ));
        assert_eq!(budget.held(), 0);
        // A stream idle between messages has no deadline.
        let idle = BoundedBody::new(body_of(vec![message(10)], true), budget.clone());
        let r = tokio::time::timeout(Duration::from_secs(1), drain(idle)).await;
        assert!(r.is_err(), "an idle stream was ended");
    }
}
