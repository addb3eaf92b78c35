//! The D-optimality scenario's figures.

use super::*;
use crate::dopt::Scenario;

pub(super) fn d_opt_figures(model: &Model, f: &mut Vec<Figure>) -> Result<(), String> {
    let s = Scenario::run(&model.scenario).map_err(|e| e.to_string())?;
    let (push, close) = (&s.push_on, &s.close_loop);
    let (a, b) = (push.after.log_det, close.after.log_det);
    // (figure, chapter, ours, tolerance, relative?)
    let rows = [
        (
            "push on: Δ log det (nats)",
            646.0,
            push.delta_log_det,
            0.03,
            true,
        ),
        (
            "push on: Dopt moves by",
            0.0,
            push.after.d_opt - push.before.d_opt,
            0.5,
            false,
        ),
        (
            "close the loop: Δ log det (nats)",
            659.0,
            close.delta_log_det,
            0.03,
            true,
        ),
        (
            "Dopt at the decision",
            1314.0,
            close.before.d_opt,
            0.02,
            true,
        ),
        (
            "close the loop: Dopt after",
            1423.0,
            close.after.d_opt,
            0.02,
            true,
        ),
        (
            "close the loop: error dead-reckoned (m)",
            0.84,
            close.error_before_m,
            0.05,
            false,
        ),
        (
            "close the loop: error optimised (m)",
            0.34,
            close.error_after_m,
            0.05,
            false,
        ),
    ];
    f.extend(rows.map(|(n, c, o, t, rel)| {
        if rel {
            Figure::rel(n, c, o, t)
        } else {
            Figure::abs(n, c, o, t)
        }
    }));
    f.push(Figure::new(
        "log det after the branches differ by (%)",
        2.0,
        100.0 * (a - b).abs() / a.abs().max(b.abs()),
        0.0,
        2.0,
    ));
    Ok(())
}
