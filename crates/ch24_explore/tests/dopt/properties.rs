//! Property tests of the pose graph's information matrix and criteria.

use ch24_explore::dopt::Pose2;
use ch24_explore::dopt::{a_opt_from, e_opt_from, information_factor_with, FactorMethod};
use ch24_explore::dopt::{approximate_minimum_degree, factor_blocks};
use ch24_explore::dopt::{chi2, optimize, GaussNewton};
use ch24_explore::dopt::{
    criteria, envelope_entries, envelope_information_factor, factor_log_det, graph_log_det,
    log_det_with_factor, loop_closure_increment, marginal_covariances,
};
use ch24_explore::dopt::{
    information_from_sigmas, random_odometry_chain, random_tree, FactorKind, Information, PoseGraph,
};
use ch24_explore::dopt::{manhattan_world, prefers_envelope, sparse_information_factor};
use ch24_explore::dopt::{read_g2o, write_g2o};
use ch24_explore::rng::SeededRng;
use nalgebra::Matrix3;
use proptest::prelude::*;

fn random_information(rng: &mut SeededRng) -> Information {
    information_from_sigmas(
        rng.range(0.01, 0.5),
        rng.range(0.01, 0.5),
        rng.range(0.005, 0.3),
    )
    .unwrap()
}

/// A tree plus `extra` random factors, with estimates nudged off the
/// measurements so that the linearisation point is not a consistent one.
fn random_graph(seed: u64, free: usize, extra: usize) -> PoseGraph {
    let mut rng = SeededRng::new(seed);
    let omega = random_information(&mut rng);
    let mut g = random_tree(free, &omega, &mut rng).unwrap();
    for _ in 0..extra {
        let i = rng.below(g.node_count() as u64) as usize;
        let j = (i + 1 + rng.below(free as u64) as usize) % g.node_count();
        let z = Pose2::new(
            rng.range(-2.0, 2.0),
            rng.range(-2.0, 2.0),
            rng.range(-3.0, 3.0),
        );
        let info = random_information(&mut rng);
        g.add_factor(i, j, z, info, FactorKind::LoopClosure)
            .unwrap();
    }
    let nudged: Vec<Pose2> = g
        .estimates()
        .iter()
        .map(|p| {
            Pose2::new(
                p.x + rng.normal(0.1),
                p.y + rng.normal(0.1),
                p.theta + rng.normal(0.1),
            )
        })
        .collect();
    g.set_estimates(&nudged).unwrap();
    g
}

proptest! {
    #![proptest_config(crate::common::cases(32))]

    #[test]
    fn tree_identity_holds_for_random_trees(seed in any::<u64>(), free in 1usize..25) {
        let mut rng = SeededRng::new(seed);
        let omega = random_information(&mut rng);
        let g = random_tree(free, &omega, &mut rng).unwrap();
        prop_assert!(g.is_tree());
        let expected = free as f64 * factor_log_det(&omega).unwrap();
        let got = graph_log_det(&g).unwrap();
        prop_assert!((got - expected).abs() <= 1e-9 * expected.abs().max(1.0), "{} vs {}", got, expected);
    }

    #[test]
    fn tree_identity_holds_at_any_linearisation_point(seed in any::<u64>(), free in 1usize..15) {
        let g = random_graph(seed, free, 0);
        let omega = g.factors()[0].information();
        let expected = free as f64 * factor_log_det(&omega).unwrap();
        prop_assert!((graph_log_det(&g).unwrap() - expected).abs() <= 1e-9 * expected.abs().max(1.0));
    }

    #[test]
    fn adding_any_factor_never_lowers_log_det(seed in any::<u64>(), free in 1usize..15, extra in 0usize..4) {
        let g = random_graph(seed, free, extra);
        let mut rng = SeededRng::new(seed ^ 0x5eed);
        let i = rng.below(g.node_count() as u64) as usize;
        let j = (i + 1 + rng.below(free as u64) as usize) % g.node_count();
        let info = random_information(&mut rng);
        let before = graph_log_det(&g).unwrap();
        let after = log_det_with_factor(&g, i, j, &info).unwrap();
        let lemma = loop_closure_increment(&g, i, j, &info).unwrap();
        prop_assert!(after >= before - 1e-9, "{} -> {}", before, after);
        prop_assert!(lemma >= 0.0);
        prop_assert!((after - before - lemma).abs() <= 1e-7 * after.abs().max(1.0));
    }

    #[test]
    fn log_det_matches_dense_lu_determinant(seed in any::<u64>(), free in 1usize..7, extra in 0usize..4) {
        let g = random_graph(seed, free, extra);
        let dense = g.information_dense().unwrap();
        let det = dense.lu().determinant();
        prop_assert!(det > 0.0);
        let lu = libm::log(det);
        let got = graph_log_det(&g).unwrap();
        prop_assert!((got - lu).abs() <= 1e-8 * lu.abs().max(1.0), "{} vs {}", got, lu);
    }

    #[test]
    fn marginals_match_the_dense_inverse(seed in any::<u64>(), free in 1usize..7, extra in 0usize..3) {
        let g = random_graph(seed, free, extra);
        let inv = g.information_dense().unwrap().try_inverse().unwrap();
        let marginals = marginal_covariances(&g).unwrap();
        for (node, marginal) in marginals.iter().enumerate().skip(1) {
            let b = g.free_index(node).unwrap();
            let dense = inv.fixed_view::<3, 3>(3 * b, 3 * b).into_owned();
            let diff: Matrix3<f64> = dense - marginal;
            prop_assert!(diff.abs().max() <= 1e-9 * dense.abs().max().max(1e-12));
        }
    }

    #[test]
    fn the_selected_inverse_is_the_dense_inverse_inside_the_envelope(seed in any::<u64>(), free in 1usize..9, extra in 0usize..4) {
        let g = random_graph(seed, free, extra);
        let inv = g.information_dense().unwrap().try_inverse().unwrap();
        let z = envelope_information_factor(&g).unwrap().selected_inverse();
        let scale = inv.abs().max();
        let mut inside = 0;
        for i in 0..z.dim() {
            for j in 0..=i {
                if z.contains(i, j) {
                    inside += 1;
                    prop_assert!((z.get(i, j) - inv[(i, j)]).abs() <= 1e-9 * scale, "({}, {})", i, j);
                }
            }
        }
        prop_assert!(inside >= 6 * z.dim() / 3, "every diagonal block is inside");
    }

    #[test]
    fn the_ordering_is_a_permutation_and_the_symbolic_count_is_the_fill_of_eliminating_in_it(seed in any::<u64>(), n in 1usize..40, edges in 0usize..120) {
        let mut rng = SeededRng::new(seed);
        let mut adjacency = vec![Vec::new(); n];
        for _ in 0..edges {
            let (a, b) = (rng.below(n as u64) as usize, rng.below(n as u64) as usize);
            adjacency[a].push(b);
            adjacency[b].push(a);
        }
        let order = approximate_minimum_degree(&adjacency);
        let mut sorted = order.clone();
        sorted.sort_unstable();
        prop_assert_eq!(sorted, (0..n).collect::<Vec<_>>());
        // Eliminate explicitly in that order: each vertex's remaining neighbours become a clique.
        let mut neighbours: Vec<std::collections::BTreeSet<usize>> = adjacency
            .iter()
            .enumerate()
            .map(|(v, l)| l.iter().copied().filter(|&u| u != v).collect())
            .collect();
        let mut fill = 0;
        for &v in &order {
            let clique: Vec<usize> = std::mem::take(&mut neighbours[v]).into_iter().collect();
            fill += clique.len();
            for &u in &clique {
                neighbours[u].remove(&v);
                neighbours[u].extend(clique.iter().copied().filter(|&w| w != u));
            }
        }
        prop_assert_eq!(factor_blocks(&adjacency, usize::MAX), Ok(fill));
        if fill > 0 {
            prop_assert!(factor_blocks(&adjacency, fill - 1).is_err());
        }
        // Each edge listed at its smaller end only is the same graph.
        let one_sided: Vec<Vec<usize>> = adjacency
            .iter()
            .enumerate()
            .map(|(v, l)| l.iter().copied().filter(|&u| u >= v).collect())
            .collect();
        prop_assert_eq!(approximate_minimum_degree(&one_sided), order);
        prop_assert_eq!(factor_blocks(&one_sided, usize::MAX), Ok(fill));
    }

    #[test]
    fn sparse_log_det_matches_dense_lu_and_the_envelope(seed in any::<u64>(), free in 1usize..12, extra in 0usize..8) {
        let g = random_graph(seed, free, extra);
        let det = g.information_dense().unwrap().lu().determinant();
        prop_assert!(det > 0.0);
        let lu = libm::log(det);
        let sparse = sparse_information_factor(&g).unwrap().log_det();
        let envelope = envelope_information_factor(&g).unwrap().log_det();
        prop_assert!((sparse - lu).abs() <= 1e-8 * lu.abs().max(1.0), "{} vs {}", sparse, lu);
        prop_assert!((sparse - envelope).abs() <= 1e-10 * envelope.abs().max(1.0), "{} vs {}", sparse, envelope);
    }

    #[test]
    fn the_sparse_solve_inverts_omega(seed in any::<u64>(), free in 1usize..12, extra in 0usize..8) {
        let g = random_graph(seed, free, extra);
        let omega = g.information_dense().unwrap();
        let b: Vec<f64> = (0..g.dim()).map(|i| libm::sin(i as f64 + 0.5)).collect();
        let mut x = b.clone();
        sparse_information_factor(&g).unwrap().solve(&mut x);
        let back = &omega * nalgebra::DVector::from_vec(x);
        let scale = omega.abs().max();
        for (r, e) in back.iter().zip(&b) {
            prop_assert!((r - e).abs() <= 1e-9 * scale, "{} vs {}", r, e);
        }
    }

    #[test]
    fn the_sparse_selected_inverse_is_the_dense_inverse_on_the_factor_pattern(seed in any::<u64>(), free in 1usize..12, extra in 0usize..8) {
        let g = random_graph(seed, free, extra);
        let inv = g.information_dense().unwrap().try_inverse().unwrap();
        let factor = sparse_information_factor(&g).unwrap();
        let z = factor.selected_inverse();
        let scale = inv.abs().max();
        let n = g.free_node_count();
        let mut on_pattern = 0;
        for a in 0..n {
            for b in 0..n {
                if let Some(block) = z.block(&factor, a, b) {
                    on_pattern += 1;
                    let dense = inv.fixed_view::<3, 3>(3 * a, 3 * b).into_owned();
                    prop_assert!((block - dense).abs().max() <= 1e-9 * scale, "({}, {})", a, b);
                }
            }
        }
        // Every diagonal block, and both orientations of each stored block.
        prop_assert_eq!(on_pattern, n + 2 * factor.off_diagonal_blocks());
        prop_assert!((z.trace() - inv.trace()).abs() <= 1e-9 * inv.trace());
        for a in 0..n {
            prop_assert_eq!(z.marginal(a), z.block(&factor, a, a).unwrap());
        }
    }

    #[test]
    fn g2o_write_read_round_trips(seed in any::<u64>(), steps in 1usize..20, loops in 0usize..4) {
        let mut rng = SeededRng::new(seed);
        let omega = random_information(&mut rng);
        let mut g = random_odometry_chain(steps, &omega, &mut rng).unwrap();
        for _ in 0..loops {
            if steps < 2 { break; }
            let i = rng.below((steps - 1) as u64) as usize;
            let j = i + 2 + rng.below((steps - 1 - i) as u64) as usize;
            let z = g.relative_pose(i, j);
            let mut info = random_information(&mut rng);
            info[(0, 1)] = 0.1 * f64::sqrt(info[(0, 0)] * info[(1, 1)]);
            info[(1, 0)] = info[(0, 1)];
            g.add_factor(i, j, z, info, FactorKind::LoopClosure).unwrap();
        }
        let text = write_g2o(&g);
        let back = read_g2o(&text).unwrap();
        prop_assert_eq!(&back, &g);
        prop_assert_eq!(write_g2o(&back), text);
    }
}

#[test]
fn e_opt_by_subspace_iteration_matches_dense_eigenvalues() {
    // 40 free nodes = 120 dimensions: past the dense cut-off, so the
    // envelope-based subspace iteration answers.
    let g = random_graph(11, 40, 3);
    let c = criteria(&g).unwrap();
    let dense = nalgebra::SymmetricEigen::new(g.information_dense().unwrap()).eigenvalues;
    let lambda_min = dense.min();
    assert!(
        (c.e_opt - lambda_min).abs() <= 1e-8 * lambda_min,
        "{} vs {lambda_min}",
        c.e_opt
    );
    let n = dense.len() as f64;
    let a = n / dense.iter().map(|l| 1.0 / l).sum::<f64>();
    assert!((c.a_opt - a).abs() <= 1e-8 * a);
}

/// A graph with many long closures, where the envelope is nearly dense: seeded,
/// 400 free nodes and 300 random closures.
#[test]
fn sparse_log_det_matches_the_envelope_on_a_graph_with_many_long_closures() {
    for seed in [3, 17, 2026] {
        let g = random_graph(seed, 400, 300);
        let sparse = sparse_information_factor(&g).unwrap();
        let envelope = envelope_information_factor(&g).unwrap();
        let (s, e) = (sparse.log_det(), envelope.log_det());
        assert!((s - e).abs() <= 1e-10 * e.abs(), "seed {seed}: {s} vs {e}");
        assert!(sparse.entries() < envelope_entries(&g.envelope_first_blocks()));
    }
}

#[test]
fn sparse_and_envelope_selected_inverses_agree_on_every_marginal_of_a_large_graph() {
    for seed in [5, 24] {
        let g = random_graph(seed, 300, 200);
        let sparse = sparse_information_factor(&g).unwrap();
        let zs = sparse.selected_inverse();
        let ze = envelope_information_factor(&g).unwrap().selected_inverse();
        let mut trace = 0.0;
        for b in 0..g.free_node_count() {
            let e = Matrix3::from_fn(|p, q| ze.get(3 * b + p, 3 * b + q));
            let diff: Matrix3<f64> = zs.marginal(b) - e;
            assert!(
                diff.abs().max() <= 1e-9 * e.abs().max(),
                "seed {seed}, block {b}"
            );
            trace += e.trace();
        }
        assert!((zs.trace() - trace).abs() <= 1e-10 * trace);
    }
}

#[test]
fn the_manhattan_world_has_the_size_asked_for_and_a_small_factor() {
    let g = manhattan_world(3500, 5453, 1).unwrap();
    assert_eq!((g.node_count(), g.factors().len()), (3500, 5453));
    let long = g.factors().iter().filter(|f| f.to - f.from >= 500).count();
    assert!(long >= 1000, "{long} closures span 500 poses or more");
    let sparse = sparse_information_factor(&g).unwrap();
    let envelope = envelope_entries(&g.envelope_first_blocks());
    assert!(
        10 * sparse.entries() < envelope,
        "{} vs {envelope}",
        sparse.entries()
    );
    assert!(sparse.log_det().is_finite());
}

#[test]
fn the_entry_point_keeps_the_envelope_for_chains_and_goes_sparse_for_a_street_grid() {
    let omega = information_from_sigmas(0.05, 0.05, 0.03).unwrap();
    let chain = random_odometry_chain(300, &omega, &mut SeededRng::new(1)).unwrap();
    assert!(prefers_envelope(&chain));
    let grid = manhattan_world(600, 900, 3).unwrap();
    assert!(!prefers_envelope(&grid));
    let c = criteria(&grid).unwrap();
    let envelope = information_factor_with(&grid, FactorMethod::Envelope).unwrap();
    let close = |a: f64, b: f64| (a - b).abs() <= 1e-10 * b.abs();
    assert!(close(c.log_det, envelope.log_det()));
    assert!(close(c.a_opt, a_opt_from(&envelope)));
    // Subspace iteration stops at 1e-13 relative change, Lanczos at a 1e-12 residual.
    let e = e_opt_from(&grid, &envelope);
    assert!((c.e_opt - e).abs() <= 1e-9 * e, "{} vs {e}", c.e_opt);
}

#[test]
fn sparse_criteria_match_dense_eigenvalues_past_the_dense_cut_off() {
    for seed in [11, 12, 13] {
        let g = random_graph(seed, 40, 30);
        let factor = information_factor_with(&g, FactorMethod::Sparse).unwrap();
        let dense = nalgebra::SymmetricEigen::new(g.information_dense().unwrap()).eigenvalues;
        let n = dense.len() as f64;
        let a = n / dense.iter().map(|l| 1.0 / l).sum::<f64>();
        let log_det: f64 = dense.iter().map(|l| libm::log(*l)).sum();
        assert!((factor.log_det() - log_det).abs() <= 1e-9 * log_det.abs());
        assert!((a_opt_from(&factor) - a).abs() <= 1e-9 * a);
        let e = e_opt_from(&g, &factor);
        assert!(
            (e - dense.min()).abs() <= 1e-9 * dense.min(),
            "{e} vs {}",
            dense.min()
        );
    }
}

/// crates/ch24_wasm/tests/dopt/bindings.rs checks the same bits in wasm32.
#[test]
fn a_street_grid_s_sparse_criteria_are_pinned_to_their_bits() {
    let g = manhattan_world(400, 600, 2).unwrap();
    assert!(!prefers_envelope(&g));
    let c = criteria(&g).unwrap();
    assert_eq!(
        [c.log_det, c.d_opt, c.a_opt, c.e_opt],
        [
            8633.800103655254,
            1356.7746533597094,
            103.45939695547987,
            0.12396506430167178
        ]
    );
}

#[test]
fn gauss_newton_lowers_chi2_and_leaves_a_consistent_tree_alone() {
    // A chain with a consistent closure, started from nudged estimates.
    let omega = information_from_sigmas(0.05, 0.05, 0.03).unwrap();
    let mut rng = SeededRng::new(5);
    let mut g = random_odometry_chain(12, &omega, &mut rng).unwrap();
    let z = g
        .relative_pose(0, 12)
        .compose(&Pose2::new(0.05, -0.03, 0.02));
    g.add_factor(0, 12, z, omega, FactorKind::LoopClosure)
        .unwrap();
    let nudged: Vec<Pose2> = g
        .estimates()
        .iter()
        .map(|p| Pose2::new(p.x + rng.normal(0.05), p.y + rng.normal(0.05), p.theta))
        .collect();
    g.set_estimates(&nudged).unwrap();
    let r = optimize(&g, &GaussNewton::default()).unwrap();
    assert!(r.converged);
    assert!(r.final_chi2 < r.initial_chi2);
    assert!((chi2(&g, &r.estimates) - r.final_chi2).abs() < 1e-12);

    let omega = information_from_sigmas(0.05, 0.05, 0.03).unwrap();
    let tree = random_odometry_chain(10, &omega, &mut SeededRng::new(2)).unwrap();
    let r = optimize(&tree, &GaussNewton::default()).unwrap();
    for (a, b) in r.estimates.iter().zip(tree.estimates()) {
        assert!(a.distance(&b) < 1e-9);
    }
}
