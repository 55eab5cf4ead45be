//! Fewer points for a line plot without changing what it shows: a record of a long run
//! (34 400 samples per curve for the 378 km/h study, 42 support curves) would otherwise
//! write one SVG vertex per sample, megabytes for a 1000-pixel-wide picture.

/// Buckets per curve: about one per pixel column of the 1000-pixel-wide plots.
pub(super) const BUCKETS: usize = 1000;

/// The points of `points` that a line plot of at most `buckets` columns needs: in each of
/// `buckets` consecutive runs of samples the first, the lowest, the highest and the last
/// (in their order), so every extreme and the join to the next run are kept; repeated
/// points are dropped. A curve with at most `4 * buckets` points is returned as it is.
pub(super) fn decimate(points: &[(f64, f64)], buckets: usize) -> Vec<(f64, f64)> {
    let buckets = buckets.max(1);
    if points.len() <= 4 * buckets {
        return points.to_vec();
    }
    let per_bucket = points.len().div_ceil(buckets);
    let mut out: Vec<(f64, f64)> = Vec::with_capacity(4 * buckets);
    for run in points.chunks(per_bucket) {
        let (mut lo, mut hi) = (0, 0);
        for (k, p) in run.iter().enumerate() {
            if p.1 < run[lo].1 {
                lo = k;
            }
            if p.1 > run[hi].1 {
                hi = k;
            }
        }
        let mut picks = [0, lo.min(hi), lo.max(hi), run.len() - 1];
        picks.sort_unstable();
        for k in picks {
            if out.last() != Some(&run[k]) {
                out.push(run[k]);
            }
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::decimate;

    #[test]
    fn a_long_curve_keeps_its_extremes_ends_and_order_in_at_most_four_points_a_bucket() {
        // 34 400 samples of a force-like signal with one spike and one dip inside buckets.
        let mut points: Vec<(f64, f64)> = (0..34_400)
            .map(|i| {
                let x = i as f64 * 0.05;
                (x, 190.0 + 40.0 * (x * 0.7).sin() + 5.0 * (x * 13.0).sin())
            })
            .collect();
        points[12_345].1 = 512.6;
        points[20_001].1 = -18.9;
        let kept = decimate(&points, 1000);
        assert!(kept.len() <= 4000, "{} points", kept.len());
        assert!(kept.len() >= 1000);
        assert_eq!(kept.first(), points.first());
        assert_eq!(kept.last(), points.last());
        assert!(kept.contains(&points[12_345]) && kept.contains(&points[20_001]));
        assert!(kept.windows(2).all(|w| w[0].0 < w[1].0), "order kept");
        // Every sample lies within the extremes kept for its bucket.
        let per_bucket = points.len().div_ceil(1000);
        for run in points.chunks(per_bucket) {
            let (x0, x1) = (run[0].0, run[run.len() - 1].0);
            let inside: Vec<f64> = kept
                .iter()
                .filter(|p| p.0 >= x0 && p.0 <= x1)
                .map(|p| p.1)
                .collect();
            let max = inside.iter().copied().fold(f64::NEG_INFINITY, f64::max);
            let min = inside.iter().copied().fold(f64::INFINITY, f64::min);
            assert!(run.iter().all(|p| p.1 <= max && p.1 >= min));
        }
    }

    #[test]
    fn a_flat_curve_shrinks_to_its_bucket_ends_and_a_short_one_is_kept_whole() {
        let flat: Vec<(f64, f64)> = (0..100_000).map(|i| (i as f64, 0.0)).collect();
        assert!(decimate(&flat, 1000).len() <= 2000);
        let short: Vec<(f64, f64)> = (0..3000).map(|i| (i as f64, (i % 7) as f64)).collect();
        assert_eq!(decimate(&short, 1000), short);
    }
}
