//! What the subcommands share: the scenario flags, progress bars, file writing, model loading,
//! and the parsers of path lists and sweep ranges.

use std::path::{Path, PathBuf};

use anyhow::{Context, Result, bail};
use clap::Args;
use indicatif::{ProgressBar, ProgressDrawTarget, ProgressStyle};

use uav_handover::flight;
use uav_handover::policy::ddqn::QModel;
use uav_handover::scenario::{Preset, Scenario};

/// Scenario selection shared by the subcommands.
#[derive(Args, Debug, Clone)]
pub struct ScenarioArgs {
    /// Scenario TOML overriding the embedded `config/default.toml` key by key.
    #[arg(long, value_name = "FILE")]
    pub scenario: Option<PathBuf>,
    /// Channel preset: paper (deterministic, the paper's equations), 3gpp-umi (default) or
    /// 3gpp-uma.
    #[arg(long)]
    pub preset: Option<Preset>,
    /// Seed of the flight-plan generator.
    #[arg(long, default_value_t = 0)]
    pub flight_seed: u64,
}

impl ScenarioArgs {
    /// The scenario: the file (or the embedded default) with the preset applied.
    pub fn load(&self) -> Result<Scenario> {
        let mut s = match &self.scenario {
            Some(p) => Scenario::load(p)?,
            None => Scenario::default_scenario(),
        };
        if let Some(p) = self.preset {
            s.radio.preset = p;
        }
        Ok(s)
    }
}

/// A progress bar on stderr for `total` steps (hidden with `--quiet` or off a terminal).
pub fn progress_bar(total: u64, quiet: bool, template: &str) -> ProgressBar {
    let bar = if quiet {
        ProgressBar::hidden()
    } else {
        ProgressBar::with_draw_target(Some(total), ProgressDrawTarget::stderr())
    };
    bar.set_style(
        ProgressStyle::with_template(template).unwrap_or_else(|_| ProgressStyle::default_bar()),
    );
    bar
}

/// Reads an ONNX model file and loads it for `scenario`.
pub fn load_model(path: &Path, scenario: &Scenario) -> Result<QModel> {
    let bytes = std::fs::read(path).with_context(|| format!("reading {}", path.display()))?;
    Ok(QModel::from_bytes(
        &bytes,
        scenario,
        &path.display().to_string(),
    )?)
}

/// Writes `bytes` to `path`, creating its directory; errors name the file.
pub fn write_file(path: &Path, bytes: &[u8]) -> Result<()> {
    if let Some(dir) = path.parent().filter(|d| !d.as_os_str().is_empty()) {
        std::fs::create_dir_all(dir).with_context(|| format!("creating {}", dir.display()))?;
    }
    std::fs::write(path, bytes).with_context(|| format!("writing {}", path.display()))
}

/// `all`, `8,9`, `0-7`, `0-3,8` -> path indices (sorted, unique).
pub fn parse_paths(s: &str) -> Result<Vec<usize>> {
    if s.trim() == "all" {
        return Ok((0..flight::N_PATHS).collect());
    }
    let mut out = Vec::new();
    for part in s.split(',').map(str::trim).filter(|p| !p.is_empty()) {
        if let Some((a, b)) = part.split_once('-') {
            let (a, b): (usize, usize) = (
                a.trim()
                    .parse()
                    .with_context(|| format!("`{part}`: not a range like 0-7"))?,
                b.trim()
                    .parse()
                    .with_context(|| format!("`{part}`: not a range like 0-7"))?,
            );
            if a > b {
                bail!("`{part}`: range runs backwards");
            }
            out.extend(a..=b);
        } else {
            out.push(
                part.parse()
                    .with_context(|| format!("`{part}`: not a path index"))?,
            );
        }
    }
    out.sort_unstable();
    out.dedup();
    if out.is_empty() {
        bail!("no paths given (use `all`, `8,9` or `0-7`)");
    }
    if let Some(bad) = out.iter().find(|&&p| p >= flight::N_PATHS) {
        bail!(
            "path {bad} does not exist: paths are 0..{}",
            flight::N_PATHS - 1
        );
    }
    Ok(out)
}

/// `FROM:TO:STEP` -> the inclusive arithmetic sequence.
pub fn parse_range(s: &str) -> Result<Vec<f64>> {
    let parts: Vec<&str> = s.split(':').collect();
    let [a, b, step] = parts.as_slice() else {
        bail!("`{s}`: expected FROM:TO:STEP, e.g. -10:5:1");
    };
    let (a, b, step): (f64, f64, f64) = (
        a.trim()
            .parse()
            .with_context(|| format!("`{s}`: FROM is not a number"))?,
        b.trim()
            .parse()
            .with_context(|| format!("`{s}`: TO is not a number"))?,
        step.trim()
            .parse()
            .with_context(|| format!("`{s}`: STEP is not a number"))?,
    );
    if step.is_nan() || step <= 0.0 || !a.is_finite() || !b.is_finite() || b < a {
        bail!("`{s}`: need FROM <= TO and STEP > 0");
    }
    let n = ((b - a) / step + 1e-9).floor() as usize;
    if n > 1000 {
        bail!("`{s}`: more than 1000 values");
    }
    Ok((0..=n).map(|i| a + i as f64 * step).collect())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn path_lists_and_ranges_parse() {
        assert_eq!(parse_paths("all").unwrap().len(), 10);
        assert_eq!(parse_paths("8,9").unwrap(), vec![8, 9]);
        assert_eq!(parse_paths("0-3,8").unwrap(), vec![0, 1, 2, 3, 8]);
        assert!(parse_paths("12").is_err());
        assert!(parse_paths("5-2").is_err());
    }

    #[test]
    fn sweep_ranges_are_inclusive() {
        assert_eq!(parse_range("-10:5:1").unwrap().len(), 16);
        assert_eq!(
            parse_range("0:6:1").unwrap(),
            vec![0.0, 1.0, 2.0, 3.0, 4.0, 5.0, 6.0]
        );
        assert!(parse_range("3:1:1").is_err());
        assert!(parse_range("0:1").is_err());
    }
}
