//! `uav-handover paths`: the generated flight plans as JSON and GeoJSON, a table, and maps.

use std::path::PathBuf;

use anyhow::{Context, Result};
use clap::Args;

use uav_handover::flight::{self, geojson};
use uav_handover::plot;

use super::common::{ScenarioArgs, write_file};

/// Flags of `paths`.
#[derive(Args, Debug)]
pub struct PathsArgs {
    #[command(flatten)]
    scenario: ScenarioArgs,
    /// Output directory.
    #[arg(long, value_name = "DIR", default_value = "out/paths")]
    out: PathBuf,
}

/// `uav-handover paths`.
pub fn run(a: PathsArgs) -> Result<()> {
    let scenario = a.scenario.load()?;
    let plans = flight::generate(&scenario, a.scenario.flight_seed);
    std::fs::create_dir_all(&a.out).with_context(|| format!("creating {}", a.out.display()))?;
    println!("| path | mission | length (m) | duration (s) | steps | set |");
    println!("|---:|---|---:|---:|---:|---|");
    for p in &plans {
        write_file(
            &a.out.join(format!("path-{}.json", p.id)),
            serde_json::to_string_pretty(p)?.as_bytes(),
        )?;
        let gj = geojson::plan_feature_collection(p, &scenario);
        write_file(
            &a.out.join(format!("path-{}.geojson", p.id)),
            serde_json::to_string_pretty(&gj)?.as_bytes(),
        )?;
        println!(
            "| {} | {} | {:.0} | {:.1} | {} | {} |",
            p.id,
            p.name.trim_start_matches(&format!("path-{}-", p.id)),
            p.length_m(),
            p.duration_s(),
            p.sample(scenario.uav.step_s).len(),
            if p.held_out { "held out" } else { "training" }
        );
    }
    plot::paths_map(&scenario, &plans, &a.out.join("paths.png"))?;
    plot::channel_vs_height(&scenario, &a.out.join("channel_vs_height.png"))?;
    tracing::info!(
        "wrote {} plans (JSON, GeoJSON), paths.png and channel_vs_height.png to {}",
        plans.len(),
        a.out.display()
    );
    Ok(())
}
