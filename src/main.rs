//! `uav-handover`: the command-line entry point. Parses arguments and dispatches to one file per
//! subcommand under `cli/`; no simulation logic lives here.

use std::process::ExitCode;

use clap::{Parser, Subcommand};

mod cli;

/// Proactive UAV handover management for O-RAN: the offline simulator, baselines and evaluator.
#[derive(Parser, Debug)]
#[command(name = "uav-handover", version, about, long_about = None)]
struct Cli {
    /// Log lines as text (default) or one JSON object per line, for log collectors.
    #[arg(long, global = true, value_enum, default_value_t = LogFormat::Text)]
    log_format: LogFormat,
    #[command(subcommand)]
    command: Command,
}

/// How log lines are written (to stderr).
#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
enum LogFormat {
    /// Human-readable lines.
    Text,
    /// One JSON object per line (`timestamp`, `level`, `message` and the event's fields at the
    /// top level).
    Json,
}

#[derive(Subcommand, Debug)]
enum Command {
    /// Evaluate handover policies over paths x episodes (the paper's "Performance Summary").
    Evaluate(Box<cli::evaluate::EvaluateArgs>),
    /// Write the generated flight plans as JSON and GeoJSON, and a PNG map.
    Paths(cli::paths::PathsArgs),
    /// Measure how rough the world is along the paths: LoS flips per 100 m, their clustering,
    /// the per-step SINR change.
    Realism(cli::realism::RealismArgs),
    /// Train DQN/DDQN or PPO/A2C agents per path, average them, fine-tune on held-out paths,
    /// export ONNX.
    Train(Box<cli::train::TrainArgs>),
    /// Regenerate every table and figure of the paper this project can, with `paper.md`
    /// setting ours beside the paper's (resumable; `--quick` for minutes).
    Reproduce(Box<cli::reproduce::ReproduceArgs>),
    /// Show a model's metadata; optionally its Q-values on random states (for cross-checks).
    Inspect(cli::inspect::InspectArgs),
    /// Run the xApp: a client of SD-RAN's E2T (--e2t), HTTP for A1-EI flight plans, REST and
    /// /metrics, gRPC health.
    Serve(Box<cli::serve::ServeArgs>),
    /// Play onos-e2t/onos-topo with E2 nodes behind them, and UTM, for an xApp, flying UAVs
    /// through the channel simulator.
    Emulate(Box<cli::emulate::EmulateArgs>),
    /// The closed loop in one process on loopback: xApp + emulator, once per policy.
    Demo(Box<cli::demo::DemoArgs>),
    /// Load benchmark: many UAVs through xApp + emulator in one process; decisions/s, latency.
    Bench(Box<cli::demo::BenchArgs>),
    /// E2SM-KPM payloads as files: write a sample indication, decode one (cross-checks).
    E2sm(cli::e2sm::E2smArgs),
    /// An RMR endpoint on its own (O-RAN SC's message router): listen, send, health check.
    Rmr(cli::rmr::RmrArgs),
}

fn main() -> ExitCode {
    let cli = Cli::parse();
    let quiet = match &cli.command {
        Command::Evaluate(a) => a.quiet,
        Command::Train(a) => a.quiet,
        Command::Reproduce(a) => a.quiet,
        Command::Emulate(a) => a.flight.quiet,
        Command::Demo(a) => a.flight.quiet,
        Command::Bench(a) => a.flight.quiet,
        Command::Paths(_)
        | Command::Inspect(_)
        | Command::Serve(_)
        | Command::Realism(_)
        | Command::E2sm(_)
        | Command::Rmr(_) => false,
    };
    let format = cli.log_format;
    init_logging(quiet, format);
    let result = match cli.command {
        Command::Evaluate(a) => cli::evaluate::run(*a),
        Command::Paths(a) => cli::paths::run(a),
        Command::Realism(a) => cli::realism::run(a),
        Command::Train(a) => cli::train::run(*a),
        Command::Reproduce(a) => cli::reproduce::run(*a),
        Command::Inspect(a) => cli::inspect::run(a),
        Command::Serve(a) => cli::serve::run(*a),
        Command::Emulate(a) => cli::emulate::run(*a),
        Command::Demo(a) => cli::demo::demo(*a),
        Command::Bench(a) => cli::demo::bench(*a),
        Command::E2sm(a) => cli::e2sm::run(a),
        Command::Rmr(a) => cli::rmr::run(a),
    };
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            match format {
                LogFormat::Text => eprintln!("error: {e:#}"),
                // One JSON line as the log's, so that a collector reads the reason a pod
                // stopped with the rest of its log.
                LogFormat::Json => eprintln!(
                    "{}",
                    serde_json::json!({
                        "timestamp": humantime_now(),
                        "level": "ERROR",
                        "message": format!("{e:#}"),
                    })
                ),
            }
            ExitCode::FAILURE
        }
    }
}

/// Now as RFC 3339 UTC (what the JSON log lines carry).
fn humantime_now() -> String {
    let ns = std::time::SystemTime::now()
        .duration_since(std::time::UNIX_EPOCH)
        .map_or(0, |d| d.as_nanos() as i128);
    uav_handover::wire::plan::rfc3339(ns)
}

fn init_logging(quiet: bool, format: LogFormat) {
    let filter = tracing_subscriber::EnvFilter::try_from_default_env().unwrap_or_else(|_| {
        tracing_subscriber::EnvFilter::new(if quiet { "warn" } else { "info" })
    });
    let fmt = tracing_subscriber::fmt()
        .with_env_filter(filter)
        .with_writer(std::io::stderr)
        .with_target(false);
    match format {
        LogFormat::Text => fmt
            .with_ansi(std::io::IsTerminal::is_terminal(&std::io::stderr()))
            .init(),
        // JSON escapes every field, so peer text cannot forge a line.
        // The message at the top level (`message`), where log collectors look, with the
        // event's fields beside it rather than under `fields`.
        LogFormat::Json => fmt.json().flatten_event(true).with_ansi(false).init(),
    }
}
