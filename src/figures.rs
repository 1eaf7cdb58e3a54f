//! The paper's figures that no other command draws (`uav-handover reproduce`): the RL methods
//! comparison (training reward and policy entropy, a band over seeds), the transfer-learning
//! similarity bars (paper Fig. "Transfer Learning Effectiveness Analysis") and the 3-D
//! operational environment (paper Fig. "UAV Operational Environment").

use std::path::Path;

use anyhow::Result;
use plotters::prelude::*;

use crate::flight::FlightPlan;
use crate::plot::{FONT, colour, err, init_font, legend, smooth};
use crate::scenario::Scenario;

/// One learner of the comparison: its label and, per seed, its curve `(reward, entropy)` per
/// episode.
pub struct LearnerCurves {
    /// Legend label.
    pub label: String,
    /// Per seed, per episode: `(reward, entropy)`.
    pub seeds: Vec<Vec<(f64, f64)>>,
}

/// Mean and range over seeds of one component, episode by episode, each seed smoothed over
/// `w` episodes first.
fn band(
    seeds: &[Vec<(f64, f64)>],
    pick: fn(&(f64, f64)) -> f64,
    w: usize,
) -> Vec<(f64, f64, f64, f64)> {
    let smoothed: Vec<Vec<f64>> = seeds
        .iter()
        .map(|s| smooth(&s.iter().map(pick).collect::<Vec<_>>(), w))
        .collect();
    let n = smoothed.iter().map(Vec::len).min().unwrap_or(0);
    (0..n)
        .map(|e| {
            let xs: Vec<f64> = smoothed.iter().map(|s| s[e]).collect();
            let mean = xs.iter().sum::<f64>() / xs.len() as f64;
            let lo = xs.iter().copied().fold(f64::INFINITY, f64::min);
            let hi = xs.iter().copied().fold(f64::NEG_INFINITY, f64::max);
            (e as f64, mean, lo, hi)
        })
        .collect()
}

/// Paper Fig. "RL Methods Comparison": (a) training reward, (b) policy entropy, against the
/// episode; each learner's mean over seeds (line) and range (band), 10-episode moving means;
/// in (a) the reward of the policy that never hands over (dashed), the level a learner that
/// collapses to it converges to.
pub fn rl_comparison(
    path: &Path,
    title: &str,
    learners: &[LearnerCurves],
    stay_reward: f64,
) -> Result<()> {
    init_font();
    let e = err(path);
    let root = BitMapBackend::new(path, (1500, 620)).into_drawing_area();
    root.fill(&WHITE).map_err(&e)?;
    let root = root.titled(title, (FONT, 22)).map_err(&e)?;
    let (left, right) = root.split_horizontally(750);
    type Pick = fn(&(f64, f64)) -> f64;
    let panels: [(&DrawingArea<_, _>, &str, Pick, &str); 2] = [
        (&left, "(a) training reward", |p| p.0, "episode reward"),
        (&right, "(b) policy entropy", |p| p.1, "entropy (nats)"),
    ];
    for (k, (area, caption, pick, y_desc)) in panels.into_iter().enumerate() {
        let bands: Vec<Vec<(f64, f64, f64, f64)>> =
            learners.iter().map(|l| band(&l.seeds, pick, 10)).collect();
        let mut y0 = f64::INFINITY;
        let mut y1 = f64::NEG_INFINITY;
        let mut x1: f64 = 1.0;
        for b in &bands {
            for &(x, _, lo, hi) in b {
                if lo.is_finite() && hi.is_finite() {
                    y0 = y0.min(lo);
                    y1 = y1.max(hi);
                }
                x1 = x1.max(x);
            }
        }
        if k == 0 && stay_reward.is_finite() {
            y0 = y0.min(stay_reward);
            y1 = y1.max(stay_reward);
        }
        if k == 1 {
            y0 = 0.0;
            y1 = y1.max(3f64.ln());
        }
        if !y0.is_finite() {
            (y0, y1) = (0.0, 1.0);
        }
        let pad = ((y1 - y0) * 0.05).max(1e-6);
        let mut chart = ChartBuilder::on(area)
            .caption(caption, (FONT, 18))
            .margin(12)
            .x_label_area_size(40)
            .y_label_area_size(65)
            .build_cartesian_2d(0.0..x1, (y0 - pad)..(y1 + pad))
            .map_err(&e)?;
        chart
            .configure_mesh()
            .x_desc("episode")
            .y_desc(y_desc)
            .label_style((FONT, 13))
            .draw()
            .map_err(&e)?;
        for (i, (l, b)) in learners.iter().zip(&bands).enumerate() {
            let c = colour(i);
            let mut poly: Vec<(f64, f64)> = b.iter().map(|p| (p.0, p.3)).collect();
            poly.extend(b.iter().rev().map(|p| (p.0, p.2)));
            chart
                .draw_series(std::iter::once(Polygon::new(poly, c.mix(0.18).filled())))
                .map_err(&e)?;
            chart
                .draw_series(LineSeries::new(
                    b.iter().map(|p| (p.0, p.1)).filter(|p| p.1.is_finite()),
                    c.stroke_width(2),
                ))
                .map_err(&e)?
                .label(l.label.clone())
                .legend(move |(x, y)| {
                    PathElement::new(vec![(x, y), (x + 20, y)], c.stroke_width(2))
                });
        }
        if k == 0 && stay_reward.is_finite() {
            chart
                .draw_series(DashedLineSeries::new(
                    [(0.0, stay_reward), (x1, stay_reward)],
                    8,
                    6,
                    BLACK.stroke_width(1),
                ))
                .map_err(&e)?
                .label("never hand over")
                .legend(|(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], BLACK));
        }
        legend(
            &mut chart,
            if k == 0 {
                SeriesLabelPosition::LowerRight
            } else {
                SeriesLabelPosition::UpperRight
            },
            path,
        )?;
    }
    root.present().map_err(&e)?;
    Ok(())
}

/// One algorithm's similarities: per individual model (path), before and after fine-tuning,
/// `(path, cosine before, cosine after, euclidean before, euclidean after)`.
pub struct SimilarityBars {
    /// Legend label (the algorithm).
    pub label: String,
    /// Per path.
    pub rows: Vec<(usize, f64, f64, f64, f64)>,
}

/// Paper Fig. "Transfer Learning Effectiveness Analysis": (a) cosine similarity and (b)
/// Euclidean distance of each individual model to the global model, before fine-tuning
/// (solid) and after (light), per path and algorithm.
pub fn similarity(path: &Path, title: &str, algos: &[SimilarityBars]) -> Result<()> {
    init_font();
    let e = err(path);
    let root = BitMapBackend::new(path, (1500, 600)).into_drawing_area();
    root.fill(&WHITE).map_err(&e)?;
    let root = root.titled(title, (FONT, 22)).map_err(&e)?;
    let (left, right) = root.split_horizontally(750);
    type Pick = fn(&(usize, f64, f64, f64, f64)) -> (f64, f64);
    let panels: [(&DrawingArea<_, _>, &str, Pick); 2] = [
        (&left, "(a) cosine similarity to the global model", |r| {
            (r.1, r.2)
        }),
        (&right, "(b) Euclidean distance to the global model", |r| {
            (r.3, r.4)
        }),
    ];
    let n_paths = algos.iter().map(|a| a.rows.len()).max().unwrap_or(0).max(1);
    let groups = algos.len().max(1) * 2;
    for (area, caption, pick) in panels {
        let vals: Vec<f64> = algos
            .iter()
            .flat_map(|a| a.rows.iter().flat_map(|r| [pick(r).0, pick(r).1]))
            .filter(|v| v.is_finite())
            .collect();
        let y0 = vals.iter().copied().fold(f64::INFINITY, f64::min);
        let y1 = vals.iter().copied().fold(f64::NEG_INFINITY, f64::max);
        let (y0, y1) = if y0.is_finite() { (y0, y1) } else { (0.0, 1.0) };
        let pad = ((y1 - y0) * 0.15).max(1e-4);
        let mut chart = ChartBuilder::on(area)
            .caption(caption, (FONT, 17))
            .margin(12)
            .x_label_area_size(40)
            .y_label_area_size(70)
            .build_cartesian_2d(-0.5..n_paths as f64 - 0.5, (y0 - pad)..(y1 + pad))
            .map_err(&e)?;
        let labels: Vec<usize> = algos
            .first()
            .map(|a| a.rows.iter().map(|r| r.0).collect())
            .unwrap_or_default();
        chart
            .configure_mesh()
            .x_desc("individual model (training path)")
            .x_labels(n_paths)
            .x_label_formatter(&|x| {
                // Groups are centred on the integers.
                let i = x.round();
                if i >= 0.0 && (i as usize) < labels.len() && (x - i).abs() < 0.01 {
                    format!("path {}", labels[i as usize])
                } else {
                    String::new()
                }
            })
            .label_style((FONT, 13))
            .draw()
            .map_err(&e)?;
        let w = 0.8 / groups as f64;
        for (ai, a) in algos.iter().enumerate() {
            for (phase, light) in [(0usize, false), (1, true)] {
                let c = colour(ai);
                let style = if light {
                    c.mix(0.4).filled()
                } else {
                    c.filled()
                };
                let g = ai * 2 + phase;
                let bars = a.rows.iter().enumerate().filter_map(|(i, r)| {
                    let v = if phase == 0 { pick(r).0 } else { pick(r).1 };
                    v.is_finite().then(|| {
                        let x = i as f64 - 0.4 + g as f64 * w;
                        Rectangle::new([(x, y0 - pad), (x + w * 0.9, v)], style)
                    })
                });
                chart
                    .draw_series(bars)
                    .map_err(&e)?
                    .label(format!(
                        "{} {}",
                        a.label,
                        if light { "after fine-tuning" } else { "before" }
                    ))
                    .legend(move |(x, y)| Rectangle::new([(x, y - 5), (x + 14, y + 5)], style));
            }
        }
        legend(&mut chart, SeriesLabelPosition::LowerRight, path)?;
    }
    root.present().map_err(&e)?;
    Ok(())
}

/// Paper Fig. "UAV Operational Environment": the cells (masts to their antenna height) and
/// every flight path in 3-D (east, north, height); held-out paths drawn thinner.
pub fn environment_3d(scenario: &Scenario, plans: &[FlightPlan], path: &Path) -> Result<()> {
    init_font();
    let e = err(path);
    let root = BitMapBackend::new(path, (1100, 900)).into_drawing_area();
    root.fill(&WHITE).map_err(&e)?;
    let (w, h) = (scenario.area.width_m, scenario.area.height_m);
    let bs_h = |c: &crate::scenario::Cell| c.height_m.unwrap_or(25.0);
    let z_max = plans
        .iter()
        .flat_map(|p| p.waypoints.iter().map(|w| w.z_m))
        .chain(scenario.cells.iter().map(bs_h))
        .fold(10.0f64, f64::max)
        * 1.15;
    let mut chart = ChartBuilder::on(&root)
        .caption(
            "Operational environment: cells and flight paths (height exaggerated)",
            (FONT, 22),
        )
        .margin(20)
        .build_cartesian_3d(0.0..w, 0.0..z_max, 0.0..h)
        .map_err(&e)?;
    chart.with_projection(|mut p| {
        p.pitch = 0.45;
        p.yaw = 0.6;
        p.scale = 0.85;
        p.into_matrix()
    });
    chart
        .configure_axes()
        .label_style((FONT, 12))
        .light_grid_style(BLACK.mix(0.08))
        .max_light_lines(3)
        .draw()
        .map_err(&e)?;
    for (i, c) in scenario.cells.iter().enumerate() {
        let col = colour(i);
        let top = bs_h(c);
        chart
            .draw_series(LineSeries::new(
                [(c.x_m, 0.0, c.y_m), (c.x_m, top, c.y_m)],
                BLACK.stroke_width(3),
            ))
            .map_err(&e)?;
        chart
            .draw_series(std::iter::once(Circle::new(
                (c.x_m, top, c.y_m),
                7,
                col.filled(),
            )))
            .map_err(&e)?
            .label(format!("cell {}", c.name))
            .legend(move |(x, y)| Circle::new((x + 6, y), 5, col.filled()));
    }
    for (i, p) in plans.iter().enumerate() {
        let col = colour(i + scenario.cells.len());
        let width = if p.held_out { 1 } else { 2 };
        chart
            .draw_series(LineSeries::new(
                p.waypoints.iter().map(|w| (w.x_m, w.z_m, w.y_m)),
                col.stroke_width(width),
            ))
            .map_err(&e)?
            .label(format!(
                "path {}{}",
                p.id,
                if p.held_out { " (held out)" } else { "" }
            ))
            .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], col.stroke_width(2)));
    }
    legend(&mut chart, SeriesLabelPosition::UpperLeft, path)?;
    root.present().map_err(&e)?;
    Ok(())
}
