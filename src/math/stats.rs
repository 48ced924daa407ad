//! Summary statistics of a sampled series (a quantity at uniform samples of a cycle or
//! a period): the mean $\bar x = \frac1n \sum_{i=1}^{n} x_i$ (summed in sample order),
//! the smallest and the largest sample, the peak-to-peak $\max x - \min x$ and its
//! ratio to the mean.

/// Mean, smallest and largest sample of a series.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SeriesStats {
    pub mean: f64,
    pub min: f64,
    pub max: f64,
}

impl SeriesStats {
    /// The statistics of `values` (of none: mean NaN, min $+\infty$, max $-\infty$;
    /// NaN samples are skipped by min and max).
    pub fn of(values: &[f64]) -> Self {
        Self {
            mean: values.iter().sum::<f64>() / values.len() as f64,
            min: values.iter().copied().fold(f64::INFINITY, f64::min),
            max: values.iter().copied().fold(f64::NEG_INFINITY, f64::max),
        }
    }

    /// $\max x - \min x$.
    pub fn peak_to_peak(&self) -> f64 {
        self.max - self.min
    }

    /// $(\max x - \min x) / \bar x$.
    pub fn relative_peak_to_peak(&self) -> f64 {
        self.peak_to_peak() / self.mean
    }
}

#[cfg(test)]
mod tests {
    use super::SeriesStats;

    #[test]
    fn stats_of_a_series_and_of_none() {
        let s = SeriesStats::of(&[2.0, 4.0, 3.0]);
        assert_eq!((s.mean, s.min, s.max), (3.0, 2.0, 4.0));
        assert_eq!(s.peak_to_peak(), 2.0);
        assert_eq!(s.relative_peak_to_peak(), 2.0 / 3.0);
        let none = SeriesStats::of(&[]);
        assert!(none.mean.is_nan() && none.min == f64::INFINITY && none.max == f64::NEG_INFINITY);
    }
}
