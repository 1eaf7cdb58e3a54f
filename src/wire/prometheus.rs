//! A reader of the Prometheus text exposition (0.0.4 and OpenMetrics): one sample's value, a
//! histogram's quantile. What the emulator, `demo` and the tests read the xApp's `/metrics`
//! with; the xApp writes it with prometheus-client.

/// Reads a sample's value from Prometheus text (`name` with its label set as written, e.g.
/// `uav_handover_handover_commands_acknowledged_total`); sums every series of `name` when
/// `name` has no labels.
pub fn sample(text: &str, name: &str) -> Option<f64> {
    let mut total = None;
    for line in text.lines() {
        if line.starts_with('#') {
            continue;
        }
        let Some((key, value)) = line.rsplit_once(' ') else {
            continue;
        };
        let base = key.split('{').next().unwrap_or(key);
        if key == name || (!name.contains('{') && base == name) {
            if let Ok(v) = value.parse::<f64>() {
                *total.get_or_insert(0.0) += v;
            }
        }
    }
    total
}

/// A quantile of a Prometheus histogram in `text` (linear within the bucket, as PromQL's
/// `histogram_quantile`), in the histogram's unit.
pub fn histogram_quantile(text: &str, name: &str, q: f64) -> Option<f64> {
    let prefix = format!("{name}_bucket{{le=\"");
    let mut buckets: Vec<(f64, f64)> = Vec::new();
    for line in text.lines() {
        if let Some(rest) = line.strip_prefix(&prefix) {
            let (le, count) = rest.split_once("\"} ")?;
            let le = if le == "+Inf" {
                f64::INFINITY
            } else {
                le.parse().ok()?
            };
            buckets.push((le, count.trim().parse().ok()?));
        }
    }
    let total = buckets.last()?.1;
    if total <= 0.0 {
        return None;
    }
    let rank = q * total;
    let (mut lo, mut below) = (0.0, 0.0);
    for &(le, count) in &buckets {
        if count >= rank {
            if le.is_infinite() {
                return Some(lo);
            }
            let frac = if count > below {
                (rank - below) / (count - below)
            } else {
                0.0
            };
            return Some(lo + (le - lo) * frac);
        }
        lo = le;
        below = count;
    }
    None
}

#[cfg(test)]
mod tests {
    use super::*;

    const TEXT: &str = "# TYPE x_total counter\n\
x_total{cause=\"a\"} 2\n\
x_total{cause=\"b\"} 3\n\
y 7\n\
h_bucket{le=\"0.001\"} 0\n\
h_bucket{le=\"0.002\"} 50\n\
h_bucket{le=\"0.004\"} 100\n\
h_bucket{le=\"+Inf\"} 100\n";

    #[test]
    fn a_sample_sums_its_series_unless_labels_are_named() {
        assert_eq!(sample(TEXT, "x_total"), Some(5.0));
        assert_eq!(sample(TEXT, "x_total{cause=\"b\"}"), Some(3.0));
        assert_eq!(sample(TEXT, "y"), Some(7.0));
        assert_eq!(sample(TEXT, "z"), None);
    }

    #[test]
    fn histogram_quantiles_interpolate_within_a_bucket() {
        let p50 = histogram_quantile(TEXT, "h", 0.5).unwrap();
        assert!((p50 - 0.002).abs() < 1e-12, "{p50}");
        let p75 = histogram_quantile(TEXT, "h", 0.75).unwrap();
        assert!((p75 - 0.003).abs() < 1e-12, "{p75}");
        assert_eq!(histogram_quantile(TEXT, "nothing", 0.5), None);
    }
}
