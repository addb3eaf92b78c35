//! A fill-reducing ordering of Ω's block graph: exact minimum degree.
//!
//! Each free pose is one vertex; two are adjacent when a factor joins them. The
//! elimination graph is kept explicitly: eliminating v joins its remaining
//! neighbours into a clique (the fill) and removes v. The next vertex is always
//! one of smallest current degree, the smallest index among equals, so the
//! ordering is a pure function of the graph: integer work only, no hashing, the
//! same on every target.
//!
//! The sum of the degrees at elimination is the number of off-diagonal blocks of
//! the Cholesky factor in this ordering, so the ordering also measures the
//! factor. Graphs whose factor would be nearly dense make the explicit clique
//! updates quadratic; `budget` bounds that work and the fill, and the caller
//! refuses such a graph rather than run for minutes.

use std::collections::BTreeSet;

/// Limits on [`minimum_degree`]: the factor's off-diagonal blocks, and the
/// adjacency entries touched while forming the cliques.
#[derive(Clone, Copy, Debug)]
pub struct OrderingBudget {
    pub factor_blocks: usize,
    pub work: usize,
}

/// An elimination order: `order[k]` is the block eliminated k-th, and
/// `factor_blocks` the strictly-lower blocks of L in that order.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Ordering {
    pub order: Vec<usize>,
    pub factor_blocks: usize,
}

/// Minimum-degree order of the graph with the given adjacency lists (self
/// loops and repeats are ignored). `Err` carries the factor blocks counted when
/// a budget ran out.
pub fn minimum_degree(adjacency: &[Vec<usize>], budget: OrderingBudget) -> Result<Ordering, usize> {
    let n = adjacency.len();
    let mut adj: Vec<Vec<usize>> = adjacency
        .iter()
        .enumerate()
        .map(|(v, list)| {
            let mut l: Vec<usize> = list.iter().copied().filter(|&u| u != v).collect();
            l.sort_unstable();
            l.dedup();
            l
        })
        .collect();
    let mut queue: BTreeSet<(usize, usize)> =
        adj.iter().enumerate().map(|(v, l)| (l.len(), v)).collect();
    let mut order = Vec::with_capacity(n);
    let mut factor_blocks = 0usize;
    let mut work = 0usize;
    // mark[w] == stamp: w is already a neighbour of the vertex being updated.
    let mut mark = vec![0usize; n];
    let mut stamp = 0usize;
    while let Some((_, v)) = queue.pop_first() {
        order.push(v);
        let clique = std::mem::take(&mut adj[v]);
        factor_blocks += clique.len();
        for &u in &clique {
            // adj[u] ← (adj[u] ∪ clique) ∖ {u, v}. The lists are sets: their order
            // never reaches a degree, so it cannot change the ordering.
            stamp += 1;
            let degree = adj[u].len();
            let list = &mut adj[u];
            list.retain(|&w| w != v);
            for &w in list.iter() {
                mark[w] = stamp;
            }
            mark[u] = stamp;
            for &w in &clique {
                if mark[w] != stamp {
                    list.push(w);
                }
            }
            work += degree + clique.len();
            if list.len() != degree {
                queue.remove(&(degree, u));
                queue.insert((list.len(), u));
            }
        }
        if factor_blocks > budget.factor_blocks || work > budget.work {
            return Err(factor_blocks);
        }
    }
    Ok(Ordering {
        order,
        factor_blocks,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    const UNLIMITED: OrderingBudget = OrderingBudget {
        factor_blocks: usize::MAX,
        work: usize::MAX,
    };

    fn symmetric(n: usize, edges: &[(usize, usize)]) -> Vec<Vec<usize>> {
        let mut adj = vec![Vec::new(); n];
        for &(a, b) in edges {
            adj[a].push(b);
            adj[b].push(a);
        }
        adj
    }

    #[test]
    fn a_star_eliminates_its_leaves_before_the_hub_and_has_no_fill() {
        // With one leaf left, hub and leaf both have degree one: the smaller index goes first.
        let edges: Vec<_> = (1..6).map(|leaf| (0, leaf)).collect();
        let o = minimum_degree(&symmetric(6, &edges), UNLIMITED).unwrap();
        assert_eq!(o.order, vec![1, 2, 3, 4, 0, 5]);
        assert_eq!(o.factor_blocks, 5);
    }

    #[test]
    fn a_cycle_fills_one_chord_per_elimination_and_ties_go_to_the_smaller_index() {
        // 0-1-2-3-4-0: eliminating 0 joins 1 and 4, and so on; a cycle of n has
        // 2n - 3 lower blocks.
        let edges = [(0, 1), (1, 2), (2, 3), (3, 4), (4, 0)];
        let o = minimum_degree(&symmetric(5, &edges), UNLIMITED).unwrap();
        assert_eq!(o.order[0], 0);
        assert_eq!(o.factor_blocks, 7);
        let mut sorted = o.order.clone();
        sorted.sort_unstable();
        assert_eq!(sorted, vec![0, 1, 2, 3, 4]);
    }

    #[test]
    fn a_complete_graph_over_budget_is_refused() {
        let mut edges = Vec::new();
        for a in 0..20 {
            for b in 0..a {
                edges.push((a, b));
            }
        }
        let budget = OrderingBudget {
            factor_blocks: 100,
            work: usize::MAX,
        };
        assert!(minimum_degree(&symmetric(20, &edges), budget).is_err());
        let o = minimum_degree(&symmetric(20, &edges), UNLIMITED).unwrap();
        assert_eq!(o.factor_blocks, 20 * 19 / 2);
    }
}
