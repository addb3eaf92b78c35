//! Seeded graphs and noise for the tests, the benches and the scenario: random
//! chains and trees of noise-free factors, and noisy odometry along a true path.

use crate::dopt::{FactorKind, GraphError, Information, Pose2, PoseGraph, Sigmas};
use crate::rng::SeededRng;

/// A random step for a chain or tree: forward 0.2–1.5 m, a little sideways,
/// a turn of up to ±90°, so that shapes differ wildly between draws.
fn random_step(rng: &mut SeededRng) -> Pose2 {
    let forward = rng.range(0.2, 1.5);
    let lateral = rng.range(-0.2, 0.2);
    let turn = rng.range(-core::f64::consts::FRAC_PI_2, core::f64::consts::FRAC_PI_2);
    Pose2::new(forward, lateral, turn)
}

/// A chain of `steps` odometry factors of information `omega` in a random
/// shape, with noise-free measurements (estimate = ground truth).
pub fn random_odometry_chain(
    steps: usize,
    omega: &Information,
    rng: &mut SeededRng,
) -> Result<PoseGraph, GraphError> {
    let mut g = PoseGraph::new(Pose2::identity());
    for _ in 0..steps {
        g.add_odometry(random_step(rng), *omega)?;
    }
    Ok(g)
}

/// A random tree on `free_nodes + 1` nodes: each new node hangs off a
/// uniformly chosen earlier node. A chain is the special case the chapter's
/// table uses; the tree identity holds for every tree.
pub fn random_tree(
    free_nodes: usize,
    omega: &Information,
    rng: &mut SeededRng,
) -> Result<PoseGraph, GraphError> {
    let mut g = PoseGraph::new(Pose2::identity());
    for k in 1..=free_nodes {
        let parent = rng.below(k as u64) as usize;
        let z = random_step(rng);
        let pose = g.nodes()[parent].estimate.compose(&z);
        let child = g.add_node(pose);
        g.add_factor(parent, child, z, *omega, FactorKind::Odometry)?;
    }
    Ok(g)
}

/// Perturbs a true relative motion by seeded noise: `Z̃ = Z ∘ (n_x, n_y, n_θ)`
/// with `n ~ N(0, σ²)` per component, the model Ω_e = diag(1/σ²) describes.
pub fn noisy_measurement(truth: &Pose2, sigmas: &Sigmas, rng: &mut SeededRng) -> Pose2 {
    let noise = Pose2::new(
        rng.normal(sigmas.x),
        rng.normal(sigmas.y),
        rng.normal(sigmas.theta),
    );
    truth.compose(&noise)
}

/// Simulated odometry along a true trajectory: one noisy relative pose per
/// consecutive pair.
pub fn simulate_odometry(truth: &[Pose2], sigmas: &Sigmas, rng: &mut SeededRng) -> Vec<Pose2> {
    truth
        .windows(2)
        .map(|w| noisy_measurement(&w[0].between(&w[1]), sigmas, rng))
        .collect()
}
