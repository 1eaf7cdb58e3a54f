//! One UAV's handover-command state machine: its serving cell, the command in flight, the
//! answers still awaited, and its counters. [`CommandState::apply`] is the only writer of the
//! serving cell, the pending command and the command counters for every event the journal
//! records ([`Event`]); the control loop applies each event after journalling it, and restore
//! applies the journal's records after the snapshot with the same function, so live and
//! replayed state cannot drift (a property test in [`crate::xapp::durable`] holds them equal
//! on random histories). The transitions that are not journalled (a report naming the serving cell, an
//! answer to a command already counted) are methods here too, and say why they need no record.
//!
//! ```text
//!            Sent (live)              Acked / Failed / TimedOut
//!   none ───────────────► Sent ──────────────────────────────► none
//!     │                    │ report shows the UE on the target
//!     │ Sent (replay)      ▼
//!     └──────────► Restored      Awaiting{seen}  ── Acked / Failed / expiry ──► gone
//!     settled by the first report collected after it (or the third report)
//! ```

use std::time::{Duration, Instant};

use crate::policy::CellId;
use crate::xapp::journal::Event;
use crate::xapp::sessions::SessionStats;
use crate::xapp::store::{StoredPending, StoredSession};

/// The command in flight.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Pending {
    /// Sent by this process to `node` (the key of its E2 node id): only that node's answers
    /// count (on this subscription or the node's next), and it times out.
    Sent {
        /// Target cell.
        target: CellId,
        /// The command's instance id.
        instance: u32,
        /// The node it went to.
        node: u32,
        /// When it was sent.
        sent: Instant,
        /// Collection time of the indication it answers, Unix ms.
        after_ms: i64,
    },
    /// Restored from the state directory: its answer died with the process that sent it, so no
    /// node may answer it and it does not time out; the first report collected after
    /// `after_ms` settles it (acknowledged when the UE is on the target, else failed with
    /// `xapp/restart`), or the third report since the restart whatever its time (a peer's
    /// clock cannot keep it pending).
    Restored {
        /// Target cell.
        target: CellId,
        /// The command's instance id.
        instance: u32,
        /// Collection time of the indication it answered, Unix ms.
        after_ms: i64,
        /// Reports of the UE since it was restored.
        reports: u32,
    },
}

impl Pending {
    /// Its target cell.
    pub fn target(&self) -> CellId {
        match *self {
            Pending::Sent { target, .. } | Pending::Restored { target, .. } => target,
        }
    }

    /// Its instance id.
    pub fn instance(&self) -> u32 {
        match *self {
            Pending::Sent { instance, .. } | Pending::Restored { instance, .. } => instance,
        }
    }

    /// Collection time of the indication it answers, Unix ms.
    pub fn after_ms(&self) -> i64 {
        match *self {
            Pending::Sent { after_ms, .. } | Pending::Restored { after_ms, .. } => after_ms,
        }
    }
}

/// Why a command out of flight still waits for an answer.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum AwaitingWhy {
    /// A report showed the UE on the target before the acknowledgement came: the handover
    /// happened, and is counted when the answer comes (or at restore, or on expiry).
    Seen,
    /// It timed out (counted failed); a late acknowledgement still means the handover
    /// happened.
    TimedOut,
}

/// A command out of flight whose answer may still come.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Awaiting {
    /// Target cell.
    pub target: CellId,
    /// Instance id.
    pub instance: u32,
    /// The node that may answer it (`None`: restored, none may).
    pub node: Option<u32>,
    /// Collection time of the indication it answered, Unix ms.
    pub after_ms: i64,
    /// When it was sent (or restored).
    pub since: Instant,
    /// Why it waits.
    pub why: AwaitingWhy,
}

/// Where an event comes from: the live control loop (after journalling it), or the journal at
/// restore. The only difference: a live `Sent` names its node and time, a replayed one is
/// restored (no node may answer it).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Origin {
    /// The control loop, for a command to `node` at `now`.
    Live {
        /// The node's key.
        node: u32,
        /// Now.
        now: Instant,
    },
    /// The journal, at restore.
    Replay,
}

/// The time of `origin` (a replayed event is dated at its replay).
fn origin_now(origin: Origin) -> Instant {
    match origin {
        Origin::Live { now, .. } => now,
        Origin::Replay => Instant::now(),
    }
}

/// How an answer from `node` for `instance` matches the session's commands.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum AnswerMatch {
    /// The command in flight, to `target`.
    Pending {
        /// Its target.
        target: CellId,
    },
    /// A command out of flight to `target` that still waits (`why`).
    Awaiting {
        /// Its target.
        target: CellId,
        /// Why it waits.
        why: AwaitingWhy,
    },
    /// A command of this session, sent to another node: a peer answering for a node it is not.
    OtherNode,
    /// No command of this session.
    Unknown,
}

/// One UAV's command state and counters (see the module docs).
#[derive(Debug, Clone, Default)]
pub struct CommandState {
    serving: Option<CellId>,
    pending: Option<Pending>,
    awaiting: Vec<Awaiting>,
    stats: SessionStats,
    journal_seq: u64,
}

impl CommandState {
    /// The serving cell as last reported (or moved by an acknowledgement).
    pub fn serving(&self) -> Option<CellId> {
        self.serving
    }

    /// The command in flight.
    pub fn pending(&self) -> Option<Pending> {
        self.pending
    }

    /// Commands out of flight still waiting for an answer.
    pub fn awaiting(&self) -> &[Awaiting] {
        &self.awaiting
    }

    /// The counters.
    pub fn stats(&self) -> SessionStats {
        self.stats
    }

    /// The counters as another replica must go on from them: with the handovers a report
    /// showed done whose acknowledgement has not come yet (each is counted here when it comes,
    /// on expiry or at restore, so it is a handover already). A replica's nodes answer and
    /// report on separate streams, so a UE may be decided on, and leave for another
    /// replica's node, before the acknowledgement of the handover that brought it is read.
    pub fn stats_for_record(&self) -> SessionStats {
        let seen = self.seen() as u64;
        SessionStats {
            handovers: self.stats.handovers.saturating_add(seen),
            ..self.stats
        }
    }

    /// The last journal record applied.
    pub fn journal_seq(&self) -> u64 {
        self.journal_seq
    }

    /// Applies journal record `seq` (0: no journal) carrying `event`: the only writer of the
    /// serving cell, the pending command and the command counters.
    pub fn apply(&mut self, seq: u64, event: &Event, origin: Origin) {
        if seq != 0 {
            self.journal_seq = seq;
        }
        let is_pending = |p: &Option<Pending>, i: u32| p.is_some_and(|p| p.instance() == i);
        match *event {
            Event::Sent {
                target,
                instance,
                after_ms,
            } => {
                self.pending = Some(match origin {
                    Origin::Live { node, now } => Pending::Sent {
                        target,
                        instance,
                        node,
                        sent: now,
                        after_ms,
                    },
                    Origin::Replay => Pending::Restored {
                        target,
                        instance,
                        after_ms,
                        reports: 0,
                    },
                });
            }
            Event::Acked {
                target, instance, ..
            } => {
                self.stats.handovers += 1;
                if is_pending(&self.pending, instance) {
                    self.serving = Some(target);
                    self.pending = None;
                }
                self.awaiting.retain(|a| a.instance != instance);
            }
            Event::Failed { instance } => {
                self.stats.commands_failed += 1;
                if is_pending(&self.pending, instance) {
                    self.pending = None;
                }
                self.awaiting.retain(|a| a.instance != instance);
            }
            Event::TimedOut { instance } => {
                self.stats.commands_failed += 1;
                if let Some(p) = self.pending.filter(|p| p.instance() == instance) {
                    self.pending = None;
                    if let Pending::Sent {
                        target,
                        node,
                        sent,
                        after_ms,
                        ..
                    } = p
                    {
                        self.awaiting.push(Awaiting {
                            target,
                            instance,
                            node: Some(node),
                            after_ms,
                            since: sent,
                            why: AwaitingWhy::TimedOut,
                        });
                    }
                }
            }
            Event::Serving { cell } => {
                // A command to that cell is done: it waits for its acknowledgement.
                if let Some(p) = self.pending.filter(|p| p.target() == cell) {
                    let (node, since) = match p {
                        Pending::Sent { node, sent, .. } => (Some(node), sent),
                        Pending::Restored { .. } => (None, origin_now(origin)),
                    };
                    self.awaiting.push(Awaiting {
                        target: cell,
                        instance: p.instance(),
                        node,
                        after_ms: p.after_ms(),
                        since,
                        why: AwaitingWhy::Seen,
                    });
                    self.pending = None;
                }
                self.serving = Some(cell);
            }
            Event::Started => {
                let seq = self.journal_seq;
                *self = CommandState {
                    journal_seq: seq,
                    ..CommandState::default()
                };
            }
        }
    }

    /// Passes over journal record `seq` without applying it (a record naming a cell the
    /// scenario lacks).
    pub fn skip(&mut self, seq: u64) {
        self.journal_seq = self.journal_seq.max(seq);
    }

    /// A report of the UE collected at `collection_time_ms` on `serving`, for a command
    /// restored after a restart: the event that settles it, if this report does (the caller
    /// journals and applies it): acknowledged (`confirmed`) when the UE is on the target,
    /// failed otherwise. Counts the report towards the third-report bound.
    pub fn settle_restored(&mut self, serving: CellId, collection_time_ms: i64) -> Option<Event> {
        let Some(Pending::Restored {
            target,
            instance,
            after_ms,
            reports,
        }) = self.pending.as_mut()
        else {
            return None;
        };
        *reports += 1;
        if collection_time_ms <= *after_ms && *reports < 3 {
            return None;
        }
        Some(if serving == *target {
            Event::Acked {
                target: *target,
                instance: *instance,
                confirmed: true,
            }
        } else {
            Event::Failed {
                instance: *instance,
            }
        })
    }

    /// The event a report naming `serving` as the UE's cell brings, if the cell changed (the
    /// caller journals and applies it: [`Event::Serving`]).
    pub fn serving_event(&self, serving: CellId) -> Option<Event> {
        (self.serving != Some(serving)).then_some(Event::Serving { cell: serving })
    }

    /// The events time brings at `now` (the caller journals and applies each, then calls
    /// [`CommandState::prune`]): the command in flight timed out after `timeout`; a seen
    /// command whose acknowledgement has not come in ten timeouts is counted acknowledged (the
    /// report showed it done; `confirmed` when no node may answer it, as after a restart).
    pub fn expiries(&self, timeout: Duration, now: Instant) -> Vec<Event> {
        let mut out = Vec::new();
        if let Some(Pending::Sent { instance, sent, .. }) = self.pending {
            if now.saturating_duration_since(sent) > timeout {
                out.push(Event::TimedOut { instance });
            }
        }
        for a in self.awaiting.iter().filter(|a| Self::old(a, timeout, now)) {
            if a.why == AwaitingWhy::Seen {
                out.push(Event::Acked {
                    target: a.target,
                    instance: a.instance,
                    confirmed: a.node.is_none(),
                });
            }
        }
        out
    }

    /// Forgets timed-out commands whose late answer has not come in ten timeouts (they are
    /// counted already; an answer after that is a stray). Not journalled: a restore never
    /// holds timed-out commands (no node may answer a restored one).
    pub fn prune(&mut self, timeout: Duration, now: Instant) {
        self.awaiting
            .retain(|a| !(a.why == AwaitingWhy::TimedOut && Self::old(a, timeout, now)));
    }

    fn old(a: &Awaiting, timeout: Duration, now: Instant) -> bool {
        now.saturating_duration_since(a.since) >= timeout * 10
    }

    /// The events that settle, at restore, every seen command whose acknowledgement died with
    /// the process (counted acknowledged, `confirmed`).
    pub fn settle_seen(&self) -> Vec<Event> {
        self.awaiting
            .iter()
            .filter(|a| a.why == AwaitingWhy::Seen)
            .map(|a| Event::Acked {
                target: a.target,
                instance: a.instance,
                confirmed: true,
            })
            .collect()
    }

    /// How an answer from `node` for `instance` matches.
    pub fn match_answer(&self, instance: u32, node: u32) -> AnswerMatch {
        match self.pending {
            Some(Pending::Sent {
                instance: i,
                node: n,
                target,
                ..
            }) if i == instance && n == node => return AnswerMatch::Pending { target },
            _ => {}
        }
        if let Some(a) = self
            .awaiting
            .iter()
            .find(|a| a.instance == instance && a.node == Some(node))
        {
            return AnswerMatch::Awaiting {
                target: a.target,
                why: a.why,
            };
        }
        let named = self.pending.is_some_and(|p| p.instance() == instance)
            || self.awaiting.iter().any(|a| a.instance == instance);
        if named {
            AnswerMatch::OtherNode
        } else {
            AnswerMatch::Unknown
        }
    }

    /// The command in flight, if it was sent to `node`, becomes one no node may answer, as
    /// after a restart ([`Pending::Restored`]): this replica gave the node up (its lease went
    /// to another), and with it the calls its answer would come on. The first report collected
    /// after it settles it. True if one was.
    pub fn orphan(&mut self, node: u32) -> bool {
        match self.pending {
            Some(Pending::Sent {
                target,
                instance,
                node: n,
                after_ms,
                ..
            }) if n == node => {
                self.pending = Some(Pending::Restored {
                    target,
                    instance,
                    after_ms,
                    reports: 0,
                });
                true
            }
            _ => false,
        }
    }

    /// Forgets timed-out command `instance` on its node's failure: it was counted failed
    /// when it timed out, so the answer only settles it (no record).
    pub fn forget_timed_out(&mut self, instance: u32) {
        self.awaiting
            .retain(|a| !(a.instance == instance && a.why == AwaitingWhy::TimedOut));
    }

    /// Counts a report (and whether its serving SINR was below the outage threshold). Not
    /// journalled: report counters are as fresh as the last snapshot.
    pub fn count_report(&mut self, outage: bool) {
        self.stats.reports += 1;
        if outage {
            self.stats.outage_reports += 1;
        }
    }

    /// Takes up the counters another replica wrote of the UE's session (several replicas,
    /// [`crate::replica::sessions`]): they count every replica's reports and handovers, this
    /// one's earlier ones included. Not journalled, as the report counts are not: as fresh as
    /// the last snapshot here, and as the record in Redis.
    pub fn adopt_stats(&mut self, stats: SessionStats) {
        self.stats = stats;
    }

    /// [`CommandState::adopt_stats`] for a record another replica wrote on from this session's
    /// own: that one counted the handovers seen done here ([`CommandState::stats_for_record`]),
    /// which are still counted here when their answers come (or on expiry), so they are left
    /// out of the counters taken up. A UE that left this replica's nodes and came back while
    /// an acknowledgement was late is not counted twice.
    pub fn take_up_stats(&mut self, stats: SessionStats) {
        let seen = self.seen() as u64;
        self.stats = SessionStats {
            handovers: stats.handovers.saturating_sub(seen),
            ..stats
        };
    }

    /// Commands a report showed done whose answer has not come.
    fn seen(&self) -> usize {
        self.awaiting
            .iter()
            .filter(|a| a.why == AwaitingWhy::Seen)
            .count()
    }

    /// Counts a decision the A3 fallback took (as fresh as the last snapshot).
    pub fn count_fallback(&mut self) {
        self.stats.fallbacks += 1;
    }

    /// What a snapshot keeps.
    pub fn to_stored(&self) -> StoredSession {
        let stored = |target, instance, after_ms| StoredPending {
            target,
            instance,
            after_ms,
        };
        StoredSession {
            serving: self.serving,
            stats: self.stats,
            pending: self
                .pending
                .map(|p| stored(p.target(), p.instance(), p.after_ms())),
            seen: self
                .awaiting
                .iter()
                .filter(|a| a.why == AwaitingWhy::Seen)
                .map(|a| stored(a.target, a.instance, a.after_ms))
                .collect(),
            journal_seq: self.journal_seq,
        }
    }

    /// The state a snapshot kept, its commands restored (no node may answer them); records
    /// naming cells beyond `n_cells` are dropped.
    pub fn from_stored(st: &StoredSession, n_cells: usize, now: Instant) -> Self {
        CommandState {
            serving: st.serving.filter(|&c| c < n_cells),
            stats: st.stats,
            pending: st
                .pending
                .filter(|p| p.target < n_cells)
                .map(|p| Pending::Restored {
                    target: p.target,
                    instance: p.instance,
                    after_ms: p.after_ms,
                    reports: 0,
                }),
            awaiting: st
                .seen
                .iter()
                .filter(|p| p.target < n_cells)
                .map(|p| Awaiting {
                    target: p.target,
                    instance: p.instance,
                    node: None,
                    after_ms: p.after_ms,
                    since: now,
                    why: AwaitingWhy::Seen,
                })
                .collect(),
            journal_seq: st.journal_seq,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const NODE: u32 = 4;
    const T: Duration = Duration::from_millis(100);

    fn sent(target: CellId, instance: u32) -> Event {
        Event::Sent {
            target,
            instance,
            after_ms: 1000,
        }
    }

    fn acked(target: CellId, instance: u32) -> Event {
        Event::Acked {
            target,
            instance,
            confirmed: false,
        }
    }

    /// A report of the UE on `cell`: its serving event, if any, applied.
    fn serve(s: &mut CommandState, cell: CellId) {
        if let Some(ev) = s.serving_event(cell) {
            s.apply(0, &ev, Origin::Replay);
        }
    }

    /// A session on cell 0 with command 7 to cell 1 sent live at `now`.
    fn commanded(now: Instant) -> CommandState {
        let mut s = CommandState::default();
        serve(&mut s, 0);
        s.apply(1, &sent(1, 7), Origin::Live { node: NODE, now });
        s
    }

    #[test]
    fn a_live_command_is_pending_for_its_node_only() {
        let s = commanded(Instant::now());
        assert!(matches!(
            s.pending(),
            Some(Pending::Sent { node: NODE, .. })
        ));
        assert_eq!(s.match_answer(7, NODE), AnswerMatch::Pending { target: 1 });
        assert_eq!(s.match_answer(7, NODE + 1), AnswerMatch::OtherNode);
        assert_eq!(s.match_answer(8, NODE), AnswerMatch::Unknown);
        assert_eq!(s.journal_seq(), 1);
    }

    #[test]
    fn an_ack_moves_the_serving_cell_and_counts_a_handover() {
        let mut s = commanded(Instant::now());
        s.apply(
            2,
            &acked(1, 7),
            Origin::Live {
                node: NODE,
                now: Instant::now(),
            },
        );
        assert_eq!(
            (s.serving(), s.pending(), s.stats().handovers),
            (Some(1), None, 1)
        );
    }

    #[test]
    fn a_failure_clears_the_command_and_counts_it() {
        let mut s = commanded(Instant::now());
        s.apply(2, &Event::Failed { instance: 7 }, Origin::Replay);
        assert_eq!(
            (s.serving(), s.pending(), s.stats().commands_failed),
            (Some(0), None, 1)
        );
    }

    #[test]
    fn a_report_on_the_target_makes_the_command_seen_and_its_ack_counts_once() {
        let now = Instant::now();
        let mut s = commanded(now);
        serve(&mut s, 1);
        assert_eq!(s.serving_event(1), None, "the same cell again: no event");
        assert_eq!(s.pending(), None);
        assert_eq!(
            s.match_answer(7, NODE),
            AnswerMatch::Awaiting {
                target: 1,
                why: AwaitingWhy::Seen
            }
        );
        assert_eq!(s.to_stored().seen.len(), 1);
        assert_eq!(s.serving(), Some(1));
        s.apply(2, &acked(1, 7), Origin::Live { node: NODE, now });
        assert_eq!((s.serving(), s.stats().handovers), (Some(1), 1));
        assert!(s.awaiting().is_empty());
    }

    #[test]
    fn a_command_times_out_once_and_a_late_ack_still_counts_the_handover() {
        let now = Instant::now();
        let mut s = commanded(now);
        assert!(s.expiries(T, now).is_empty(), "not yet");
        let later = now + 2 * T;
        let ev = s.expiries(T, later);
        assert_eq!(ev, [Event::TimedOut { instance: 7 }]);
        s.apply(
            2,
            &ev[0],
            Origin::Live {
                node: NODE,
                now: later,
            },
        );
        assert_eq!((s.pending(), s.stats().commands_failed), (None, 1));
        assert_eq!(
            s.match_answer(7, NODE),
            AnswerMatch::Awaiting {
                target: 1,
                why: AwaitingWhy::TimedOut
            }
        );
        // A late failure only settles it; a late ack counts the handover.
        let mut f = s.clone();
        f.forget_timed_out(7);
        assert_eq!(f.match_answer(7, NODE), AnswerMatch::Unknown);
        s.apply(
            3,
            &acked(1, 7),
            Origin::Live {
                node: NODE,
                now: later,
            },
        );
        assert_eq!(s.stats().handovers, 1);
        assert_eq!(s.match_answer(7, NODE), AnswerMatch::Unknown);
    }

    #[test]
    fn timed_out_commands_are_forgotten_after_ten_timeouts_and_seen_ones_counted() {
        let now = Instant::now();
        let mut s = commanded(now);
        let ev = s.expiries(T, now + 2 * T);
        s.apply(2, &ev[0], Origin::Replay);
        s.prune(T, now + 2 * T);
        assert_eq!(s.awaiting().len(), 1, "a late answer may still come");
        assert!(s.expiries(T, now + 11 * T).is_empty());
        s.prune(T, now + 11 * T);
        assert!(s.awaiting().is_empty());

        let mut s = commanded(now);
        serve(&mut s, 1);
        let ev = s.expiries(T, now + 11 * T);
        assert_eq!(
            ev,
            [Event::Acked {
                target: 1,
                instance: 7,
                confirmed: false
            }]
        );
        s.apply(2, &ev[0], Origin::Replay);
        assert_eq!((s.stats().handovers, s.awaiting().len()), (1, 0));
    }

    #[test]
    fn a_replayed_command_is_restored_and_settled_by_a_later_report() {
        for (serving, expect_ack) in [(1, true), (0, false)] {
            let mut s = CommandState::default();
            serve(&mut s, 0);
            s.apply(1, &sent(1, 7), Origin::Replay);
            assert!(matches!(s.pending(), Some(Pending::Restored { .. })));
            assert_eq!(
                s.match_answer(7, NODE),
                AnswerMatch::OtherNode,
                "no node may answer"
            );
            assert!(
                s.expiries(T, Instant::now() + 100 * T).is_empty(),
                "no timeout"
            );
            // A report collected at the command's time says nothing; a later one settles it.
            assert_eq!(s.settle_restored(serving, 1000), None);
            let ev = s.settle_restored(serving, 1100).unwrap();
            assert_eq!(
                matches!(
                    ev,
                    Event::Acked {
                        confirmed: true,
                        ..
                    }
                ),
                expect_ack
            );
            s.apply(2, &ev, Origin::Replay);
            assert_eq!(s.pending(), None);
        }
    }

    #[test]
    fn the_third_report_settles_a_restored_command_whatever_its_time() {
        let mut s = CommandState::default();
        s.apply(1, &sent(1, 7), Origin::Replay);
        assert_eq!(s.settle_restored(0, 0), None);
        assert_eq!(s.settle_restored(0, 0), None);
        assert_eq!(s.settle_restored(0, 0), Some(Event::Failed { instance: 7 }));
    }

    #[test]
    fn a_report_on_a_restored_commands_target_makes_it_seen_with_no_node_to_answer() {
        let mut s = CommandState::default();
        s.apply(1, &sent(1, 7), Origin::Replay);
        serve(&mut s, 1);
        assert_eq!(s.match_answer(7, NODE), AnswerMatch::OtherNode);
        let later = Instant::now() + 11 * T;
        assert_eq!(
            s.expiries(T, later),
            [Event::Acked {
                target: 1,
                instance: 7,
                confirmed: true
            }]
        );
    }

    #[test]
    fn a_replayed_late_ack_does_not_clear_a_newer_command() {
        let mut s = CommandState::default();
        s.apply(1, &sent(1, 7), Origin::Replay);
        s.apply(2, &sent(2, 8), Origin::Replay);
        s.apply(3, &acked(1, 7), Origin::Replay);
        assert_eq!(s.pending().map(|p| p.instance()), Some(8));
        assert_eq!(s.stats().handovers, 1);
    }

    #[test]
    fn started_resets_everything_but_the_journal_position() {
        let mut s = commanded(Instant::now());
        s.apply(5, &Event::Started, Origin::Replay);
        assert_eq!(
            (s.serving(), s.pending(), s.stats()),
            (None, None, SessionStats::default())
        );
        assert_eq!(s.journal_seq(), 5);
    }

    #[test]
    fn the_stored_form_round_trips_with_commands_restored() {
        let now = Instant::now();
        let mut s = commanded(now);
        serve(&mut s, 1);
        s.apply(2, &sent(2, 9), Origin::Live { node: NODE, now });
        let st = s.to_stored();
        let r = CommandState::from_stored(&st, 5, now);
        assert_eq!(r.to_stored(), st);
        assert!(matches!(
            r.pending(),
            Some(Pending::Restored { instance: 9, .. })
        ));
        assert_eq!(r.settle_seen().len(), 1);
        // Cells the scenario lacks are dropped.
        let small = CommandState::from_stored(&st, 2, now);
        assert_eq!((small.pending(), small.serving()), (None, Some(1)));
    }
}
