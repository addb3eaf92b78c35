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

/// Steps between two visits of one street corner before they count as a loop closure.
const MANHATTAN_MIN_LOOP: usize = 20;

/// A Manhattan-world pose graph like Olson's M3500: a robot drives 1 m blocks on a
/// square street grid, turning at corners, with noise-free odometry between
/// consecutive poses (estimate = ground truth). Every return to a corner visited at
/// least 20 poses earlier is a candidate loop closure; `edges − (nodes − 1)` of
/// them, spread evenly over the candidates in the order they arose, are kept, so
/// most closures reach far back in time. The grid has about eight visits per corner.
/// Returns fewer edges only if the walk had too few candidates.
pub fn manhattan_world(nodes: usize, edges: usize, seed: u64) -> Result<PoseGraph, GraphError> {
    let odometry = Sigmas::new(0.05, 0.05, 0.03).information()?;
    let closure = Sigmas::new(0.05, 0.05, 0.02).information()?;
    let mut side = 4usize;
    while side * side * 8 < nodes {
        side += 1;
    }
    let mut rng = SeededRng::new(seed);
    const DIRECTIONS: [(i64, i64); 4] = [(1, 0), (0, 1), (-1, 0), (0, -1)];
    let inside = |x: i64, y: i64| x >= 0 && y >= 0 && x < side as i64 && y < side as i64;
    let (mut x, mut y, mut heading) = (0i64, 0i64, 0usize);
    let mut truth = Vec::with_capacity(nodes);
    let mut visits: Vec<Vec<usize>> = vec![Vec::new(); side * side];
    let mut candidates = Vec::new();
    for i in 0..nodes {
        let cell = (y as usize) * side + x as usize;
        for &k in &visits[cell] {
            if i - k >= MANHATTAN_MIN_LOOP {
                candidates.push((k, i));
            }
        }
        visits[cell].push(i);
        truth.push(Pose2::new(
            x as f64,
            y as f64,
            heading as f64 * core::f64::consts::FRAC_PI_2,
        ));
        // Turn at a corner three times in ten, and always at the edge of the grid.
        let draw = rng.below(10);
        if draw < 3 {
            heading = (heading + if draw < 2 { 1 } else { 3 }) % 4;
        }
        let mut turns = 0;
        while !inside(x + DIRECTIONS[heading].0, y + DIRECTIONS[heading].1) && turns < 4 {
            heading = (heading + 1) % 4;
            turns += 1;
        }
        x += DIRECTIONS[heading].0;
        y += DIRECTIONS[heading].1;
    }
    let mut g = PoseGraph::new(truth[0]);
    for pose in &truth[1..] {
        g.add_node(*pose);
    }
    for i in 1..nodes {
        g.add_factor(
            i - 1,
            i,
            truth[i - 1].between(&truth[i]),
            odometry,
            FactorKind::Odometry,
        )?;
    }
    let wanted = edges.saturating_sub(nodes.saturating_sub(1));
    let kept = wanted.min(candidates.len());
    for t in 0..kept {
        let (k, i) = candidates[t * candidates.len() / kept];
        g.add_factor(
            k,
            i,
            truth[k].between(&truth[i]),
            closure,
            FactorKind::LoopClosure,
        )?;
    }
    Ok(g)
}
