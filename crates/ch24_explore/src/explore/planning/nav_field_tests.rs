//! Tests of the navigation field against its definition and against
//! Bellman–Ford relaxation over every path.

use super::*;
use crate::explore::CellClass;

use crate::explore::map::sketch::{random_sketch, sketch as grid_from};

#[test]
fn cost_goes_round_the_wall_not_through_it() {
    let g = grid_from(&["fffff", "f###f", "fffff"]);
    let th = ClassThresholds::default();
    let nav = NavField::new(&g, g.index(2, 0), &th, 0);
    let c = nav.cost(g.index(2, 2));
    // Straight line would be 2 cells (0.30 m). The way round is six axis
    // steps: diagonals would clip the wall's corners.
    let expected = 0.15 * 6.0;
    assert!((c - expected).abs() < 1e-12, "{c}");
    let path = nav.path_to(g.index(2, 2));
    assert_eq!(path.first(), Some(&g.index(2, 0)));
    assert_eq!(path.last(), Some(&g.index(2, 2)));
}

#[test]
fn an_inflation_wider_than_the_map_neither_panics_nor_strands_the_source() {
    let g = grid_from(&["fff", "f#f", "fff"]);
    let th = ClassThresholds::default();
    let nav = NavField::new(&g, 0, &th, usize::MAX);
    assert_eq!(nav.cost(0), 0.0);
}

#[test]
fn unknown_cells_are_not_entered() {
    let g = grid_from(&["ff?ff"]);
    let nav = NavField::new(&g, 0, &ClassThresholds::default(), 0);
    assert!(!nav.is_reachable(4));
    assert!(nav.path_to(4).is_empty());
    assert_eq!(nav.nearest_reachable((4, 0), 3), Some((1, 0.15)));
    assert_eq!(nav.nearest_reachable((4, 0), 2), None);
}

#[test]
fn cheapest_reachable_is_the_robots_own_cell_when_it_is_in_range() {
    // Robot at x = 0; the goal at x = 3 is reachable, but within radius 3
    // of it the cheapest cell is where the robot stands: C = 0.
    let g = grid_from(&["fffff"]);
    let nav = NavField::new(&g, 0, &ClassThresholds::default(), 0);
    assert_eq!(nav.cheapest_reachable((3, 0), 3), Some((0, 0.0)));
    assert_eq!(nav.nearest_reachable((3, 0), 3).map(|t| t.0), Some(3));
    let (i, c) = nav.cheapest_reachable((3, 0), 1).unwrap();
    assert_eq!(i, 2);
    assert!((c - 0.3).abs() < 1e-12);
    let g = grid_from(&["ff?ff"]);
    let nav = NavField::new(&g, 0, &ClassThresholds::default(), 0);
    assert_eq!(nav.cheapest_reachable((4, 0), 2), None);
}

/// A goal past the grid's edge still finds the cells within its radius: the
/// disc reaches back across the gap (and a goal farther than its radius from
/// every cell finds none).
#[test]
fn a_goal_off_the_grid_finds_the_cells_within_its_radius() {
    let g = grid_from(&["f"]);
    let nav = NavField::new(&g, 0, &ClassThresholds::default(), 0);
    assert_eq!(nav.cheapest_reachable((0, 3), 4), Some((0, 0.0)));
    assert_eq!(nav.cheapest_reachable((0, 3), 3), Some((0, 0.0)));
    assert_eq!(nav.cheapest_reachable((0, 3), 2), None);
    let g = grid_from(&["fffff", "fffff", "fffff", "fffff"]);
    let nav = NavField::new(&g, 0, &ClassThresholds::default(), 0);
    let (i, c) = nav.nearest_reachable((20, 0), 17).unwrap();
    assert_eq!(i, 4);
    assert!((c - 0.6).abs() < 1e-12);
    assert_eq!(nav.nearest_reachable((20, 0), 15), None);
    // The farthest goal and radius there are: the corner (MAX, MAX) is √2·MAX
    // from every cell, out of reach; (MAX, 0) reaches the row's cells.
    assert_eq!(
        nav.nearest_reachable((usize::MAX, usize::MAX), usize::MAX),
        None
    );
    assert_eq!(
        nav.nearest_reachable((usize::MAX, 0), usize::MAX)
            .map(|t| t.0),
        Some(4)
    );
    assert_eq!(
        nav.cheapest_reachable((usize::MAX, 0), usize::MAX),
        Some((0, 0.0))
    );
}

#[test]
fn inflation_never_strands_the_robot() {
    // The robot stands right against a wall: every neighbour is inflated.
    let g = grid_from(&["#######", "fffffff", "fffffff", "fffffff", "fffffff"]);
    let th = ClassThresholds::default();
    let nav = NavField::new(&g, g.index(3, 1), &th, 1);
    assert!(nav.is_reachable(g.index(3, 4)));
    // Without escape the field would be a single cell.
    assert!(nav.costs().filter(|c| c.is_finite()).count() > 10);
}

#[test]
fn a_doorway_closed_by_inflation_stays_closed_unless_the_robot_stands_in_it() {
    // A wall across the room with a one-cell doorway at x = 3: with
    // inflation 1 every cell of the doorway and beside the wall is
    // inflated, so the band along the wall must not lead through it.
    let g = grid_from(&[
        "fffffff", "fffffff", "fffffff", "###f###", "fffffff", "fffffff", "fffffff",
    ]);
    let th = ClassThresholds::default();
    let far = NavField::new(&g, g.index(0, 0), &th, 1);
    assert!(!far.is_reachable(g.index(3, 6)));
    // From beside the wall (inflated), the robot still gets out, and no further.
    let beside = NavField::new(&g, g.index(0, 2), &th, 1);
    assert!(beside.is_reachable(g.index(6, 0)));
    assert!(!beside.is_reachable(g.index(3, 6)));
    // Standing in the doorway, it may leave by either side.
    let inside = NavField::new(&g, g.index(3, 3), &th, 1);
    assert!(inside.is_reachable(g.index(3, 6)));
    assert!(inside.is_reachable(g.index(3, 0)));
}

#[test]
fn no_corner_cutting() {
    let g = grid_from(&["f#", "#f"]);
    let nav = NavField::new(&g, 0, &ClassThresholds::default(), 0);
    assert!(!nav.is_reachable(3));
}

/// Every cell's cost by relaxing every move again and again until none
/// lowers a cost (Bellman–Ford, with the same sums as the search): the
/// field's definition, with no queue and no order.
fn relaxed_costs(g: &OccGrid, source: usize, th: &ClassThresholds, r: usize) -> Vec<f64> {
    let (w, h) = (g.width() as i64, g.height() as i64);
    let class = |x: i64, y: i64| {
        (x >= 0 && y >= 0 && x < w && y < h)
            .then(|| g.classify(g.index(x as usize, y as usize), th))
    };
    let free = |x: i64, y: i64| class(x, y) == Some(CellClass::Free);
    let (sx, sy) = (source as i64 % w, source as i64 / w);
    let near = |x: i64, y: i64, cx: i64, cy: i64| {
        let r = r.min(1 << 20) as i64;
        (x - cx).abs() <= r && (y - cy).abs() <= r
    };
    let inflated = |x: i64, y: i64| {
        (0..h).any(|oy| {
            (0..w).any(|ox| class(ox, oy) == Some(CellClass::Occupied) && near(x, y, ox, oy))
        })
    };
    let enterable: Vec<bool> = (0..w * h)
        .map(|i| {
            let (x, y) = (i % w, i / w);
            free(x, y) && (!inflated(x, y) || near(x, y, sx, sy))
        })
        .collect();
    let mut cost = vec![f64::INFINITY; (w * h) as usize];
    cost[source] = 0.0;
    let res = g.resolution();
    let diag = res * core::f64::consts::SQRT_2;
    loop {
        let mut lowered = false;
        for i in 0..w * h {
            let (x, y) = (i % w, i / w);
            for (dx, dy) in crate::explore::NEIGHBOURS8 {
                let (nx, ny) = (x + dx, y + dy);
                let diagonal = dx != 0 && dy != 0;
                if class(nx, ny).is_none()
                    || !enterable[(ny * w + nx) as usize]
                    || (diagonal && !(free(nx, y) && free(x, ny)))
                {
                    continue;
                }
                let next = cost[i as usize] + if diagonal { diag } else { res };
                let j = (ny * w + nx) as usize;
                if next < cost[j] {
                    cost[j] = next;
                    lowered = true;
                }
            }
        }
        if !lowered {
            return cost;
        }
    }
}

#[test]
fn the_costs_are_the_least_sums_over_every_path() {
    // Seeded random grids, sources on every kind of cell, inflation from
    // none to past the map: the queue's costs equal the relaxed ones bit
    // for bit, are never negative (the search marks a cell it has taken
    // by negating its cost), and every path adds up to its cell's cost.
    let mut rng = crate::rng::SeededRng::new(7);
    let th = ClassThresholds::default();
    for _ in 0..150 {
        let (rows, sketched) = random_sketch(&mut rng, 14, 14, &['#', '?', 'f', 'f', 'f', 'f']);
        let (w, h) = (sketched.width(), sketched.height());
        // At the chapter's resolution and others, whose bucket edges fall
        // elsewhere among the sums.
        let res = [0.15, 0.1, 1.0 / 3.0, 0.05, 2.5][rng.below(5) as usize];
        let mut g = OccGrid::new(w, h, res);
        for (i, &l) in sketched.log_odds().iter().enumerate() {
            g.set_log_odds(i, l);
        }
        let source = rng.below((w * h) as u64) as usize;
        for r in [0, 1, 2, usize::MAX] {
            let nav = NavField::new(&g, source, &th, r);
            let expected = relaxed_costs(&g, source, &th, r);
            for (i, (c, e)) in nav.costs().zip(&expected).enumerate() {
                assert_eq!(
                    c.to_bits(),
                    e.to_bits(),
                    "{rows:?}, source {source}, r {r}, cell {i}"
                );
                let path = nav.path_to(i);
                assert_eq!(path.is_empty(), c.is_infinite());
                if let Some(&first) = path.first() {
                    assert_eq!((first, path.last()), (source, Some(&i)));
                }
                // The steps, summed from the source in order (as the
                // search summed them), give the cell's cost exactly.
                let steps = path.windows(2).map(|p| {
                    let diagonal = p[0] % w != p[1] % w && p[0] / w != p[1] / w;
                    if diagonal {
                        g.resolution() * core::f64::consts::SQRT_2
                    } else {
                        g.resolution()
                    }
                });
                if !path.is_empty() {
                    assert_eq!(
                        steps.fold(0.0, |sum, s| sum + s).to_bits(),
                        c.to_bits(),
                        "cell {i}"
                    );
                }
            }
        }
    }
}

#[test]
fn the_best_cell_within_a_radius_is_the_best_of_every_cell_in_the_disc() {
    // Against every cell of the grid, tested for the disc one by one, on
    // seeded random grids, goals anywhere on them, radii from none to
    // past the grid's far corner.
    let mut rng = crate::rng::SeededRng::new(11);
    let th = ClassThresholds::default();
    for _ in 0..200 {
        let (rows, g) = random_sketch(&mut rng, 12, 12, &['#', '?', 'f', 'f']);
        let (w, h) = (g.width(), g.height());
        let nav = NavField::new(&g, rng.below((w * h) as u64) as usize, &th, 0);
        let goal = (rng.below(w as u64) as usize, rng.below(h as u64) as usize);
        for radius in [0, 1, 2, 3, 4, 7, 30, usize::MAX] {
            let disc: Vec<(usize, f64, i64)> = (0..w * h)
                .filter_map(|i| {
                    let (dx, dy) = ((i % w).abs_diff(goal.0), (i / w).abs_diff(goal.1));
                    let d2 = (dx * dx + dy * dy) as u128;
                    let inside = d2 <= (radius as u128) * (radius as u128);
                    (inside && nav.is_reachable(i)).then(|| (i, nav.cost(i), d2 as i64))
                })
                .collect();
            let cheapest = disc
                .iter()
                .min_by(|a, b| a.1.total_cmp(&b.1).then(a.2.cmp(&b.2)).then(a.0.cmp(&b.0)));
            let nearest = disc
                .iter()
                .min_by(|a, b| a.2.cmp(&b.2).then(a.1.total_cmp(&b.1)).then(a.0.cmp(&b.0)));
            let found = |b: Option<&(usize, f64, i64)>| b.map(|&(i, c, _)| (i, c));
            assert_eq!(
                nav.cheapest_reachable(goal, radius),
                found(cheapest),
                "{rows:?} {goal:?} {radius}"
            );
            assert_eq!(
                nav.nearest_reachable(goal, radius),
                found(nearest),
                "{rows:?} {goal:?} {radius}"
            );
        }
    }
}
