//! A fill-reducing ordering of Ω's block graph: approximate minimum degree
//! (Amestoy, Davis and Duff's AMD), on the quotient graph.
//!
//! Each free pose is one vertex; two are adjacent when a factor joins them.
//! Eliminating a vertex p joins its neighbours into a clique. Instead of
//! storing that clique's edges, the quotient graph keeps p as an *element*: the
//! list `Lp` of the variables it joins. A variable's neighbours are then its
//! remaining original neighbours and the variables of its elements, so the
//! graph never grows beyond its input plus one list per pivot. Four habits keep
//! each step near the size of `Lp`:
//!
//! * **Elements absorb**: the elements adjacent to p are contained in `Lp` and
//!   vanish into it. So does any element whose variables all lie in `Lp`
//!   (aggressive absorption).
//! * **Approximate degree**: a variable i of `Lp` has at most
//!   `|Lp \ i| + Σ_e |Le \ Lp| + |its variables outside Lp|` neighbours (and
//!   at most `d_old + |Lp \ i|`, and at most what is left): AMD's bound, counted
//!   from one pass over the elements of `Lp`'s variables.
//! * **Supervariables**: variables with the same elements and variables are
//!   indistinguishable; they merge and are eliminated together, in one step.
//! * **Mass elimination**: a variable whose only neighbour left is p is
//!   eliminated with p.
//!
//! The next pivot is always one of smallest approximate degree, the smallest
//! index among equals; supervariables are found by comparing lists grouped by a
//! sum of indices, in index order. So the ordering is a pure function of the
//! graph: integer work only, no hashing of addresses, the same on every target.
//! How good it is shows in the factor: the symbolic analysis counts the blocks
//! of L in this order (`sparse_cholesky`).

use std::collections::BTreeSet;

const NONE: usize = usize::MAX;

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Node {
    /// A (super)variable not yet eliminated.
    Variable,
    /// An eliminated pivot, standing for the clique of its variables.
    Element,
    /// Absorbed into an element, merged into a supervariable, or eliminated with a pivot.
    Gone,
}

/// The elimination order of the graph with the given adjacency lists, whose entries
/// are vertices below `adjacency.len()` (an edge may be listed at one end or both; self
/// loops and repeats are ignored): `order[k]` is the vertex eliminated k-th.
pub fn approximate_minimum_degree(adjacency: &[Vec<usize>]) -> Vec<usize> {
    let n = adjacency.len();
    // vars[i]: original neighbours of variable i not yet joined to it by an element.
    let mut vars: Vec<Vec<usize>> = vec![Vec::new(); n];
    for (v, list) in adjacency.iter().enumerate() {
        for &u in list.iter().filter(|&&u| u != v) {
            vars[v].push(u);
            vars[u].push(v);
        }
    }
    for l in &mut vars {
        l.sort_unstable();
        l.dedup();
    }
    // elems[i]: the elements of variable i; members[e]: the variables of element e.
    let mut elems: Vec<Vec<usize>> = vec![Vec::new(); n];
    let mut members: Vec<Vec<usize>> = vec![Vec::new(); n];
    // weight[e]: the vertices element e's variables stand for (fixed while e lives).
    let mut weight = vec![0usize; n];
    // size[i]: the vertices supervariable i stands for, chained by `next` from i.
    let mut size = vec![1usize; n];
    let mut next = vec![NONE; n];
    let mut last = (0..n).collect::<Vec<_>>();
    let mut node = vec![Node::Variable; n];
    let mut degree: Vec<usize> = vars.iter().map(Vec::len).collect();
    let mut queue: BTreeSet<(usize, usize)> = (0..n).map(|v| (degree[v], v)).collect();

    // Stamps: in_lp[i] == step while i is in the current Lp; outside[e] is
    // |Le \ Lp| when outside_at[e] == step; seen[x] == probe while comparing lists.
    let mut in_lp = vec![NONE; n];
    let mut outside = vec![0usize; n];
    let mut outside_at = vec![NONE; n];
    let mut seen = vec![NONE; n];
    let mut probe = 0usize;
    let mut bound = vec![0usize; n];
    let mut hash = vec![0usize; n];

    let mut order = Vec::with_capacity(n);
    let mut left = n;
    let mut lp: Vec<usize> = Vec::new();
    let mut by_hash: Vec<(usize, usize)> = Vec::new();
    let mut step = 0usize;
    let eliminate = |v: usize, order: &mut Vec<usize>, next: &[usize]| {
        let mut m = v;
        while m != NONE {
            order.push(m);
            m = next[m];
        }
    };
    while let Some((_, p)) = queue.pop_first() {
        step += 1;
        // Lp: the live variables of p's elements and of its own list; the elements go.
        lp.clear();
        in_lp[p] = step;
        for e in std::mem::take(&mut elems[p]) {
            if node[e] != Node::Element {
                continue;
            }
            for &i in &members[e] {
                if node[i] == Node::Variable && in_lp[i] != step {
                    in_lp[i] = step;
                    lp.push(i);
                }
            }
            node[e] = Node::Gone;
            members[e] = Vec::new();
        }
        for i in std::mem::take(&mut vars[p]) {
            if node[i] == Node::Variable && in_lp[i] != step {
                in_lp[i] = step;
                lp.push(i);
            }
        }
        eliminate(p, &mut order, &next);
        left -= size[p];
        node[p] = Node::Element;
        for &i in &lp {
            queue.remove(&(degree[i], i));
        }

        // |Le \ Lp| for every other element of Lp's variables.
        for &i in &lp {
            for &e in &elems[i] {
                if node[e] != Node::Element {
                    continue;
                }
                if outside_at[e] != step {
                    outside_at[e] = step;
                    outside[e] = weight[e];
                }
                outside[e] -= size[i];
            }
        }

        // Each variable's lists lose what p now covers; the degree bound and hash.
        let mut joined = 0usize;
        for &i in &lp {
            let mut external = 0usize;
            let mut h = p;
            elems[i].retain(|&e| {
                if node[e] != Node::Element {
                    return false;
                }
                if outside[e] == 0 {
                    node[e] = Node::Gone; // Le ⊆ Lp: aggressive absorption
                    return false;
                }
                external += outside[e];
                h = h.wrapping_add(e);
                true
            });
            vars[i].retain(|&j| {
                if node[j] != Node::Variable || in_lp[j] == step {
                    return false;
                }
                external += size[j];
                h = h.wrapping_add(j);
                true
            });
            if elems[i].is_empty() && vars[i].is_empty() {
                // Its only neighbour left was p: eliminated with it.
                node[i] = Node::Gone;
                eliminate(i, &mut order, &next);
                left -= size[i];
            } else {
                elems[i].push(p);
                bound[i] = external;
                hash[i] = h;
                joined += size[i];
            }
        }
        lp.retain(|&i| node[i] == Node::Variable);

        // Supervariables: among equal hashes, equal lists merge into the first.
        by_hash.clear();
        by_hash.extend(lp.iter().map(|&i| (hash[i], i)));
        by_hash.sort_unstable();
        let mut g = 0;
        while g < by_hash.len() {
            let end = g + by_hash[g..].partition_point(|&(h, _)| h == by_hash[g].0);
            for a in g..end {
                let a = by_hash[a].1;
                if node[a] != Node::Variable || end - g < 2 {
                    continue;
                }
                probe += 1;
                for &x in elems[a].iter().chain(&vars[a]) {
                    seen[x] = probe;
                }
                for b in by_hash[g..end].iter().map(|&(_, b)| b).filter(|&b| b > a) {
                    if node[b] == Node::Variable
                        && elems[b].len() == elems[a].len()
                        && vars[b].len() == vars[a].len()
                        && elems[b].iter().chain(&vars[b]).all(|&x| seen[x] == probe)
                    {
                        size[a] += size[b];
                        size[b] = 0;
                        node[b] = Node::Gone;
                        next[last[a]] = b;
                        last[a] = last[b];
                        elems[b] = Vec::new();
                        vars[b] = Vec::new();
                    }
                }
            }
            g = end;
        }
        lp.retain(|&i| node[i] == Node::Variable);

        // p is the element of what is left of Lp; its variables re-enter the queue.
        weight[p] = joined;
        for &i in &lp {
            let d = (bound[i] + joined - size[i])
                .min(degree[i] + joined - size[i])
                .min(left - size[i]);
            degree[i] = d;
            queue.insert((d, i));
        }
        members[p] = lp.clone();
    }
    order
}

#[cfg(test)]
mod tests {
    use super::*;

    fn symmetric(n: usize, edges: &[(usize, usize)]) -> Vec<Vec<usize>> {
        let mut adj = vec![Vec::new(); n];
        for &(a, b) in edges {
            adj[a].push(b);
            adj[b].push(a);
        }
        adj
    }

    fn is_permutation(order: &[usize], n: usize) -> bool {
        let mut sorted = order.to_vec();
        sorted.sort_unstable();
        sorted == (0..n).collect::<Vec<_>>()
    }

    #[test]
    fn a_star_eliminates_its_leaves_before_the_hub() {
        let edges: Vec<_> = (1..6).map(|leaf| (0, leaf)).collect();
        let order = approximate_minimum_degree(&symmetric(6, &edges));
        assert!(is_permutation(&order, 6));
        // The hub goes with the last leaf (mass elimination), never before a leaf it still joins.
        assert!(
            order.iter().position(|&v| v == 0).unwrap() >= 4,
            "{order:?}"
        );
        assert_eq!(&order[..4], &[1, 2, 3, 4]);
    }

    #[test]
    fn a_chain_is_eliminated_from_its_ends_inward() {
        let edges: Vec<_> = (0..9).map(|i| (i, i + 1)).collect();
        let order = approximate_minimum_degree(&symmetric(10, &edges));
        assert!(is_permutation(&order, 10));
        // The two ends have degree one; every later pivot is again an end of what is left.
        assert_eq!(order[0], 0);
        let mut alive = [true; 10];
        for &v in &order {
            let ends = [v.checked_sub(1), Some(v + 1).filter(|&u| u < 10)]
                .iter()
                .flatten()
                .filter(|&&u| alive[u])
                .count();
            assert!(ends <= 1, "{v} still had two neighbours in {order:?}");
            alive[v] = false;
        }
    }

    #[test]
    fn a_complete_graph_goes_in_one_step_with_its_first_pivot_and_repeats_are_ignored() {
        let mut edges = Vec::new();
        for a in 0..20 {
            for b in 0..a {
                edges.push((a, b));
                edges.push((b, a));
            }
            edges.push((a, a));
        }
        let order = approximate_minimum_degree(&symmetric(20, &edges));
        assert_eq!(order, (0..20).collect::<Vec<_>>());
    }

    #[test]
    fn isolated_vertices_and_empty_graphs_are_ordered() {
        assert!(approximate_minimum_degree(&[]).is_empty());
        let order = approximate_minimum_degree(&symmetric(4, &[(1, 2)]));
        assert!(is_permutation(&order, 4));
        assert_eq!(order[0], 0);
    }
}
