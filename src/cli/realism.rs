//! `uav-handover realism`: how rough the scenario's world is along the paths (LoS flips per cell
//! per 100 m, how they cluster, the per-step SINR change), to set beside TR 38.901 and
//! measurement campaigns (docs/simulator.md, "Realism of the world").

use std::path::PathBuf;

use anyhow::Result;
use clap::Args;

use uav_handover::flight;
use uav_handover::radio::Channel;
use uav_handover::radio::realism::RealismTally;

use super::common::{ScenarioArgs, parse_paths, write_file};

/// Flags of `realism`.
#[derive(Args, Debug)]
pub struct RealismArgs {
    #[command(flatten)]
    scenario: ScenarioArgs,
    /// First world seed; default: the scenario's `seeds.world_seed`.
    #[arg(long)]
    world_seed: Option<u64>,
    /// Number of worlds pooled.
    #[arg(long, default_value_t = 1)]
    worlds: u64,
    /// Paths: `all`, `8,9`, `0-7`.
    #[arg(long, default_value = "all")]
    paths: String,
    /// Write the figures as JSON here.
    #[arg(long, value_name = "FILE")]
    json: Option<PathBuf>,
}

/// `uav-handover realism`.
pub fn run(a: RealismArgs) -> Result<()> {
    let s = a.scenario.load()?;
    let plans = flight::generate(&s, a.scenario.flight_seed);
    let paths = parse_paths(&a.paths)?;
    let first = a.world_seed.unwrap_or(s.seeds.world_seed);
    let mut tally = RealismTally::default();
    for w in first..first + a.worlds {
        let ch = Channel::new(&s, w);
        for &p in paths.iter().filter(|&&p| p < plans.len()) {
            let pos = plans[p].sample(s.uav.step_s);
            tally.add(&ch.world_along(&pos), &pos, ch.noise_dbm());
        }
    }
    let r = tally.finish();
    println!(
        "preset {} | worlds {first}..{} | paths {:?} | LoS field min wavelength {} m | shadowing min wavelength {} m",
        s.radio.preset,
        first + a.worlds - 1,
        paths,
        s.radio.los_min_wavelength_m,
        s.radio.shadow_min_wavelength_m
    );
    println!(
        "{:.0} m of path: {:.2} LoS flips per cell per 100 m; gap between two flips of a cell: median {:.1} m, {:.0} % <= 1 m, {:.0} % <= 3 m; SINR step rms {:.1} dB; {:.1} % of steps flip some cell",
        r.metres,
        r.flips_per_cell_per_100m,
        r.median_gap_m,
        100.0 * r.gaps_within_1m,
        100.0 * r.gaps_within_3m,
        r.sinr_step_rms_db,
        100.0 * r.steps_with_a_flip
    );
    if let Some(p) = &a.json {
        write_file(p, serde_json::to_string_pretty(&r)?.as_bytes())?;
    }
    Ok(())
}
