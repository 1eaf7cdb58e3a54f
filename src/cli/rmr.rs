//! `uav-handover rmr`: the RMR endpoint (`uav_handover::rmr`) on its own, for checking a RIC's
//! message routing by hand and against librmr (`scripts/check_rmr_interop.sh`).
//!
//! - `rmr listen --listen ADDR [--seed-route-table F] [--route-listen ADDR] [--answer IN:OUT]`
//!   prints every message received as one JSON line (`mtype`, `sub_id`, `meid`, `src`,
//!   `xid`, `payload` as text when it is, else `payload_hex`), answers health checks, and
//!   with `--answer 12050:12040` answers each type-12050 message with a type-12040 one
//!   carrying the same payload, to its sender.
//! - `rmr send --to HOST:PORT --mtype N [--payload TEXT] [--wait-for N]` sends one message
//!   (from its own listener, where answers come) and prints the answer it waits for.
//! - `rmr health HOST:PORT` sends a health check (type 100) and prints the answer (101).

use std::net::SocketAddr;
use std::path::PathBuf;
use std::time::Duration;

use anyhow::{Context, Result, bail};
use clap::{Args, Subcommand};
use serde_json::json;
use uav_handover::rmr::{Message, Received, Rmr, RmrConfig, mtype};

/// Flags of `rmr`.
#[derive(Args, Debug)]
pub struct RmrArgs {
    #[command(subcommand)]
    command: RmrCommand,
}

#[derive(Subcommand, Debug)]
enum RmrCommand {
    /// Listen, print every message as a JSON line, answer health checks.
    Listen {
        /// The data port's address.
        #[arg(long, default_value = "0.0.0.0:4560")]
        listen: SocketAddr,
        /// This endpoint's name as peers reach it (`host:port`); default: the listen address.
        #[arg(long)]
        source: Option<String>,
        /// A static route table (librmr's RMR_SEED_RT format).
        #[arg(long, value_name = "FILE")]
        seed_route_table: Option<PathBuf>,
        /// Listen for the routing manager's tables here (its route port, usually :4561).
        #[arg(long)]
        route_listen: Option<SocketAddr>,
        /// Answer each message of type IN with one of type OUT carrying the same payload, to
        /// its sender (`12050:12040`); repeatable.
        #[arg(long, value_name = "IN:OUT", value_parser = parse_pair)]
        answer: Vec<(i32, i32)>,
        /// Stop after this many messages (health checks not counted); default: never.
        #[arg(long)]
        count: Option<u64>,
    },
    /// Send one message to an endpoint; optionally wait for an answer of a type.
    Send {
        /// The endpoint, `host:port`.
        #[arg(long)]
        to: String,
        /// The message type.
        #[arg(long)]
        mtype: i32,
        /// The payload, as text.
        #[arg(long, default_value = "")]
        payload: String,
        /// The MEID (E2 node inventory name).
        #[arg(long, default_value = "")]
        meid: String,
        /// The subscription id (-1: none).
        #[arg(long, default_value_t = -1, allow_hyphen_values = true)]
        sub_id: i32,
        /// Wait for a message of this type and print it.
        #[arg(long)]
        wait_for: Option<i32>,
        /// Where this end listens for the answer.
        #[arg(long, default_value = "127.0.0.1:0")]
        listen: SocketAddr,
        /// How long to wait, seconds.
        #[arg(long, default_value_t = 5.0)]
        timeout_s: f64,
    },
    /// Send a health check (type 100) and print the answer (type 101).
    Health {
        /// The endpoint, `host:port`.
        to: String,
        /// Where this end listens for the answer.
        #[arg(long, default_value = "127.0.0.1:0")]
        listen: SocketAddr,
        /// How long to wait, seconds.
        #[arg(long, default_value_t = 5.0)]
        timeout_s: f64,
    },
}

fn parse_pair(s: &str) -> Result<(i32, i32), String> {
    let (a, b) = s
        .split_once(':')
        .ok_or_else(|| format!("{s:?}: expected IN:OUT, e.g. 12050:12040"))?;
    let n = |x: &str| {
        x.trim()
            .parse::<i32>()
            .map_err(|_| format!("{x:?} is not a message type"))
    };
    Ok((n(a)?, n(b)?))
}

/// One message as a JSON line.
fn line(m: &Message) -> serde_json::Value {
    let mut v = json!({
        "mtype": m.mtype,
        "sub_id": m.sub_id,
        "meid": m.meid,
        "src": m.src,
        "xid": m.xid_text(),
        "bytes": m.payload.len(),
    });
    match std::str::from_utf8(&m.payload) {
        Ok(t) => v["payload"] = json!(t),
        Err(_) => {
            v["payload_hex"] = json!(
                m.payload
                    .iter()
                    .map(|b| format!("{b:02x}"))
                    .collect::<String>()
            )
        }
    }
    v
}

/// Runs `rmr`.
pub fn run(a: RmrArgs) -> Result<()> {
    let rt = tokio::runtime::Builder::new_multi_thread()
        .worker_threads(2)
        .enable_all()
        .build()
        .context("tokio runtime")?;
    rt.block_on(async move {
        match a.command {
            RmrCommand::Listen {
                listen,
                source,
                seed_route_table,
                route_listen,
                answer,
                count,
            } => {
                let (rmr, mut rx) = Rmr::start(RmrConfig {
                    listen,
                    source: source.unwrap_or_default(),
                    route_listen,
                    seed: seed_route_table,
                    ..RmrConfig::default()
                })
                .await?;
                eprintln!(
                    "rmr: listening on {} as {}{}",
                    rmr.local_addr(),
                    rmr.source(),
                    rmr.route_addr()
                        .map(|a| format!(", route port {a}"))
                        .unwrap_or_default()
                );
                let mut seen = 0u64;
                while let Some(got) = rx.recv().await {
                    println!("{}", line(&got.msg));
                    if let Some(&(_, out)) = answer.iter().find(|(i, _)| *i == got.msg.mtype) {
                        let mut m = Message::new(out, got.msg.payload.clone());
                        m.meid.clone_from(&got.msg.meid);
                        m.sub_id = got.msg.sub_id;
                        m.xid = got.msg.xid;
                        if let Err(e) = rmr.rts(&got, m).await {
                            eprintln!("rmr: answer to {} lost: {e}", got.msg.src);
                        }
                    }
                    seen += 1;
                    if count.is_some_and(|c| seen >= c) {
                        break;
                    }
                }
                Ok(())
            }
            RmrCommand::Send {
                to,
                mtype,
                payload,
                meid,
                sub_id,
                wait_for,
                listen,
                timeout_s,
            } => {
                let mut m = Message::new(mtype, payload.into_bytes());
                m.meid = meid;
                m.sub_id = sub_id;
                exchange(&to, m, wait_for, listen, timeout_s).await
            }
            RmrCommand::Health {
                to,
                listen,
                timeout_s,
            } => {
                let mut m = Message::new(mtype::RIC_HEALTH_CHECK_REQ, b"ping".to_vec());
                m.set_xid("uav-handover-health");
                exchange(
                    &to,
                    m,
                    Some(mtype::RIC_HEALTH_CHECK_RESP),
                    listen,
                    timeout_s,
                )
                .await
            }
        }
    })
}

async fn exchange(
    to: &str,
    m: Message,
    wait_for: Option<i32>,
    listen: SocketAddr,
    timeout_s: f64,
) -> Result<()> {
    let (rmr, mut rx) = Rmr::start(RmrConfig {
        listen,
        answer_health_checks: wait_for != Some(mtype::RIC_HEALTH_CHECK_REQ),
        ..RmrConfig::default()
    })
    .await?;
    let sent_type = m.mtype;
    rmr.send_to(to, m).await?;
    eprintln!("rmr: sent type {sent_type} to {to} from {}", rmr.source());
    let Some(want) = wait_for else {
        // Let the frame leave before the process ends.
        tokio::time::sleep(Duration::from_millis(100)).await;
        return Ok(());
    };
    let deadline = Duration::from_secs_f64(timeout_s.max(0.0));
    let wait = async {
        while let Some(Received { msg, .. }) = rx.recv().await {
            if msg.mtype == want {
                return Some(msg);
            }
            println!("{}", line(&msg));
        }
        None
    };
    match tokio::time::timeout(deadline, wait).await {
        Ok(Some(msg)) => {
            println!("{}", line(&msg));
            Ok(())
        }
        Ok(None) => bail!("the RMR endpoint stopped before a type-{want} message came"),
        Err(_) => bail!("no type-{want} answer from {to} within {timeout_s} s"),
    }
}
