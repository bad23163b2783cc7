//! Values read off a row of a study file (a front's row, a point, W in the summary) by
//! column: the column itself, or a bare weighted sum SNC/SNS from the row's six bare peak
//! metrics and the run's scales (the paper's eqs. for SNC and SNS, [`Weighting`]).

use ride::{Metric, RideMetrics};

use crate::objectives::{At, Objective, Quantity, Weighting};

/// The value of `o` in a row of values of `columns`: the column itself, or for a bare
/// SNC/SNS the weighted sum of the row's bare peak metrics (NaN without a weighting); NaN
/// if neither.
pub fn column_value(
    o: &Objective,
    columns: &[Objective],
    values: &[f64],
    w: Option<&Weighting>,
) -> f64 {
    if let Some(k) = columns.iter().position(|c| c == o) {
        return values.get(k).copied().unwrap_or(f64::NAN);
    }
    match (o.quantity, &o.at, peak_metrics(columns, values), w) {
        (Quantity::Snc, At::Only, Some(m), Some(w)) => w.snc(|q| m.get(q)),
        (Quantity::Sns, At::Only, Some(m), Some(w)) => w.sns(|q| m.get(q)),
        _ => f64::NAN,
    }
}

/// The six bare peak metrics of a row of values of `columns`, if it has them all.
pub fn peak_metrics(columns: &[Objective], values: &[f64]) -> Option<RideMetrics> {
    let mut m = RideMetrics::splat(f64::NAN);
    for q in Metric::ALL {
        let k = columns.iter().position(|c| *c == Objective::metric(q))?;
        m.set(q, *values.get(k)?);
    }
    Some(m)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_bare_weighted_sum_is_read_from_the_peak_metrics() {
        let columns: Vec<Objective> = Metric::ALL.into_iter().map(Objective::metric).collect();
        let values = [1.0, 2.0, 3.0, 4.0, 5.0, 6.0];
        let m = peak_metrics(&columns, &values).unwrap();
        assert_eq!(m.to_array(), values);
        let w = Weighting { scales: RideMetrics::splat(2.0), weights: RideMetrics::splat(1.0) };
        let snc: Objective = "SNC".parse().unwrap();
        assert_eq!(column_value(&snc, &columns, &values, Some(&w)), w.snc(|q| m.get(q)));
        assert!(column_value(&snc, &columns, &values, None).is_nan());
        let tf: Objective = "TF".parse().unwrap();
        assert_eq!(column_value(&tf, &columns, &values, None), 4.0);
        assert!(peak_metrics(&columns[..5], &values[..5]).is_none());
    }
}
