//! Lookahead for the Disambiguation Detour: a POMCP search (Silver and Veness
//! 2010; the book's Chapter 22) over three macro-actions — detour, direct,
//! wait-and-scan — in place of the depth-1 argmax (exercise 7).
//!
//! The value of a plan is the depth-1 utility spread over a horizon. The first
//! decision earns `w_i·I(a) − w_c·C(a)` (the information of the move, measured
//! from the predicted belief as `U` measures it, and the metres it drives);
//! every later one earns `w_i·net(a) − w_c·C(a)`, with `net = H(bel) −
//! E_z[H(bel')]`, so that the smear of each later move is charged and the
//! bits of a plan telescope to `H(bel_bar₁) − E[H(bel_last)]`. (Summing `I`
//! instead would pay the robot again and again for re-finding the position its
//! own slip blurred, and the search would shuttle about the alcove.) The last
//! decision is also charged `w_t·T(a)`, the metres still owed to the goal from
//! where the MAP hypothesis says it ends: `T` is the depth-1 rule's estimate of
//! the rest of the trip, so it prices the leaf only (charged at every decision
//! it would bill the same metres again as `C` on the way back). At depth 1 a
//! macro-action's value is therefore exactly its `U`, and the two policies
//! differ only in horizon.
//!
//! The tree's nodes are action–reading histories; each keeps the exact discrete
//! belief its history implies, so the information terms are computed, not
//! sampled. A simulation draws a true cell from the root belief, then moves it
//! (seeded slip) and reads the detector (seeded) to pick the child: the
//! readings arrive with the probabilities the beliefs forecast. Actions are
//! chosen by UCB1, `Q(a) + c·sqrt(ln N / N(a))`, untried ones first in
//! [`MacroAction::ALL`]'s order. One new node is added per simulation; below
//! it a rollout drives straight to the goal under the MAP hypothesis (the
//! goal-greedy rule) to the horizon, earning the same rewards. A decision
//! takes the root action with the largest mean value (ties: the first). Once
//! the MAP hypothesis stands at the alcove the detour commands a scan
//! ([`MacroAction::command`]).

use crate::detour::candidates::{score_kind, CandidateKind};
use crate::detour::config::Model;
use crate::detour::errors::DetourError;
use crate::detour::{Belief, Corridor, Feature};
use crate::rng::SeededRng;
use serde::Serialize;

/// Default simulations per decision: a decision within 20 ms natively.
pub const DEFAULT_SIMULATIONS: usize = 1000;
/// Default horizon in decisions: the two legs out to the two-away alcove and
/// two back toward the goal.
pub const DEFAULT_DEPTH: usize = 4;
/// Default UCB1 constant, in the utility's units (metres): about the spread
/// of the root values at the start of either layout.
pub const DEFAULT_EXPLORATION: f64 = 10.0;
/// The largest budget accepted: a decision stays under a few seconds.
pub const MAX_SIMULATIONS: usize = 100_000;
/// The longest horizon accepted.
pub const MAX_DEPTH: usize = 30;

/// The search's budget and exploration.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
#[cfg_attr(test, derive(ts_rs::TS), ts(export))]
pub struct PomcpParams {
    /// Simulations per decision, 1..=[`MAX_SIMULATIONS`].
    pub simulations: usize,
    /// Horizon in decisions, 1..=[`MAX_DEPTH`].
    pub depth: usize,
    /// UCB1 exploration constant `c`, finite and ≥ 0.
    pub exploration: f64,
}

impl Default for PomcpParams {
    fn default() -> Self {
        Self {
            simulations: DEFAULT_SIMULATIONS,
            depth: DEFAULT_DEPTH,
            exploration: DEFAULT_EXPLORATION,
        }
    }
}

impl PomcpParams {
    pub fn validate(&self) -> Result<(), DetourError> {
        if !(1..=MAX_SIMULATIONS).contains(&self.simulations) {
            return Err(DetourError::PomcpSimulations(self.simulations));
        }
        if !(1..=MAX_DEPTH).contains(&self.depth) {
            return Err(DetourError::PomcpDepth(self.depth));
        }
        if !(self.exploration.is_finite() && self.exploration >= 0.0) {
            return Err(DetourError::PomcpExploration(self.exploration));
        }
        Ok(())
    }
}

/// The three macro-actions of exercise 7.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
#[cfg_attr(test, derive(ts_rs::TS), ts(export))]
pub enum MacroAction {
    Detour,
    Direct,
    WaitAndScan,
}

impl MacroAction {
    /// The order actions are tried and tie-broken in.
    pub const ALL: [MacroAction; 3] = [Self::Detour, Self::Direct, Self::WaitAndScan];

    /// The candidate motion this macro-action names (its depth-1 bar).
    pub fn candidate(self) -> CandidateKind {
        match self {
            Self::Detour => CandidateKind::AlcoveDetour,
            Self::Direct => CandidateKind::DirectToGoal,
            Self::WaitAndScan => CandidateKind::HoldAndScan,
        }
    }

    /// The candidate it commands from a belief whose MAP cell is `map_cell`:
    /// once the MAP hypothesis stands in front of the alcove there is no detour
    /// left to make, and the detour is a scan where the robot stands (a
    /// one-cell "detour" inside the alcove would buy back, as information, the
    /// position its own slip blurred, at every decision).
    pub fn command(self, corridor: &Corridor, map_cell: usize) -> CandidateKind {
        match self {
            Self::Detour if corridor.feature(map_cell) == Feature::Alcove => {
                CandidateKind::HoldAndScan
            }
            other => other.candidate(),
        }
    }

    fn index(self) -> usize {
        match self {
            Self::Detour => 0,
            Self::Direct => 1,
            Self::WaitAndScan => 2,
        }
    }
}

/// One root action's statistics after the search.
#[derive(Clone, Debug, PartialEq, Serialize)]
#[cfg_attr(test, derive(ts_rs::TS), ts(export))]
pub struct RootValue {
    pub action: MacroAction,
    pub candidate: CandidateKind,
    /// Mean return of the simulations that began with this action (utility
    /// units); 0 when unvisited.
    pub value: f64,
    pub visits: usize,
}

/// What one search decided, and why.
#[derive(Clone, Debug, PartialEq, Serialize)]
#[cfg_attr(test, derive(ts_rs::TS), ts(export))]
pub struct PomcpDecision {
    pub action: MacroAction,
    /// The candidate the chosen action commands here (see [`MacroAction::command`]).
    pub command: CandidateKind,
    pub values: Vec<RootValue>,
    pub simulations: usize,
    pub depth: usize,
    /// Nodes in the tree when the search ended.
    pub nodes: usize,
}

/// A macro-action's scored move at one node: what the depth-1 rule would say.
#[derive(Clone, Copy)]
struct Edge {
    shift: i64,
    /// `w_i·I − w_c·C`.
    reward: f64,
    /// `w_t·T`, charged only where the plan ends.
    leaf_cost: f64,
    visits: usize,
    value_sum: f64,
}

struct Node {
    belief: Belief,
    /// The MAP hypothesis is on the goal: the episode would end here.
    terminal: bool,
    visits: usize,
    edges: [Option<Edge>; 3],
    /// Child node per (action, reading).
    children: [[Option<usize>; 3]; 3],
}

struct Tree<'a> {
    model: &'a Model,
    params: PomcpParams,
    nodes: Vec<Node>,
}

/// Runs one search from `belief` with its own stream seeded by `seed`.
pub fn search(
    belief: &Belief,
    model: &Model,
    params: &PomcpParams,
    seed: u64,
) -> Result<PomcpDecision, DetourError> {
    params.validate()?;
    let mut rng = SeededRng::new(seed);
    let mut tree = Tree {
        model,
        params: *params,
        nodes: Vec::with_capacity(params.simulations + 1),
    };
    tree.nodes.push(tree.node(belief.clone()));
    for _ in 0..params.simulations {
        let cell = sample_cell(belief, rng.uniform());
        tree.simulate(0, cell, params.depth, &mut rng);
    }
    let root = &tree.nodes[0];
    let values: Vec<RootValue> = MacroAction::ALL
        .iter()
        .map(|&action| {
            let (value, visits) = root.edges[action.index()]
                .map_or((0.0, 0), |e| (e.value_sum / e.visits as f64, e.visits));
            RootValue {
                action,
                candidate: action.candidate(),
                value,
                visits,
            }
        })
        .collect();
    let mut best = 0;
    for (i, v) in values.iter().enumerate() {
        if v.visits > 0 && (values[best].visits == 0 || v.value > values[best].value) {
            best = i;
        }
    }
    Ok(PomcpDecision {
        action: values[best].action,
        command: values[best]
            .action
            .command(&model.corridor, belief.map_cell()),
        values,
        simulations: params.simulations,
        depth: params.depth,
        nodes: tree.nodes.len(),
    })
}

/// Inverse-CDF draw of a cell from the belief.
fn sample_cell(belief: &Belief, u: f64) -> usize {
    let p = belief.as_slice();
    let mut acc = 0.0;
    for (i, &v) in p.iter().enumerate() {
        acc += v;
        if u < acc {
            return i;
        }
    }
    // Roundoff in the sum: the last cell with mass.
    p.iter().rposition(|&v| v > 0.0).unwrap_or(0)
}

impl Tree<'_> {
    fn node(&self, belief: Belief) -> Node {
        let terminal = belief.map_cell() == self.model.corridor.goal_cell;
        Node {
            belief,
            terminal,
            visits: 0,
            edges: [None; 3],
            children: [[None; 3]; 3],
        }
    }

    /// `first`: the plan's first decision, whose bits are `I`; later ones earn `net`.
    fn edge(&self, belief: &Belief, action: MacroAction, first: bool) -> Edge {
        let kind = action.command(&self.model.corridor, belief.map_cell());
        let s = score_kind(belief, self.model, kind);
        let w = self.model.weights;
        let bits = if first { s.info_bits } else { s.net_bits };
        Edge {
            shift: s.displacement_cells,
            reward: w.w_i * bits - w.w_c * s.cost_m,
            leaf_cost: w.w_t * s.task_cost_m,
            visits: 0,
            value_sum: 0.0,
        }
    }

    /// UCB1 over the node's actions; untried ones first.
    fn select(&self, id: usize) -> MacroAction {
        let node = &self.nodes[id];
        if let Some(&a) = MacroAction::ALL
            .iter()
            .find(|a| node.edges[a.index()].is_none_or(|e| e.visits == 0))
        {
            return a;
        }
        let log_n = libm::log(node.visits as f64);
        let mut best = (MacroAction::ALL[0], f64::NEG_INFINITY);
        for a in MacroAction::ALL {
            let e = node.edges[a.index()].expect("every action was tried");
            let n = e.visits as f64;
            let ucb = e.value_sum / n + self.params.exploration * f64::sqrt(log_n / n);
            if ucb > best.1 {
                best = (a, ucb);
            }
        }
        best.0
    }

    /// One step of the simulated world: the true cell moves (seeded slip) and
    /// the detector reads (seeded). Returns the new cell and the reading.
    fn world_step(&self, cell: usize, shift: i64, rng: &mut SeededRng) -> (usize, usize) {
        let m = self.model;
        let slip = if shift == 0 {
            0
        } else {
            m.slip.offset_for(rng.uniform())
        };
        let to = m.corridor.shifted(cell, shift + slip);
        (to, m.detector.sample(m.corridor.feature(to), rng).index())
    }

    /// The exact Bayes update of `belief` by `shift` and reading `z`.
    fn posterior(&self, belief: &Belief, shift: i64, z: usize) -> Belief {
        let m = self.model;
        let predicted = belief.predict(shift, &m.kernel_for(shift));
        let reading = Feature::ALL[z];
        let features = &m.corridor.features;
        // The simulated cell lies in the predicted support, so the evidence is
        // positive; keeping the prediction is the fallback, as in the episode.
        match predicted.correct(|i| m.detector.likelihood(reading, features[i])) {
            Some((post, _)) => post,
            None => predicted,
        }
    }

    /// The return of one simulation from node `id` at true cell `cell`, with
    /// `depth` decisions left (≥ 1).
    fn simulate(&mut self, id: usize, cell: usize, depth: usize, rng: &mut SeededRng) -> f64 {
        let action = self.select(id);
        let a = action.index();
        let edge = match self.nodes[id].edges[a] {
            Some(e) => e,
            None => {
                let e = self.edge(&self.nodes[id].belief, action, id == 0);
                self.nodes[id].edges[a] = Some(e);
                e
            }
        };
        let (to, z) = self.world_step(cell, edge.shift, rng);
        let mut total = edge.reward;
        if depth == 1 {
            total -= edge.leaf_cost;
        } else {
            let (child, new) = match self.nodes[id].children[a][z] {
                Some(c) => (c, false),
                None => {
                    let belief = self.posterior(&self.nodes[id].belief, edge.shift, z);
                    let node = self.node(belief);
                    self.nodes.push(node);
                    let c = self.nodes.len() - 1;
                    self.nodes[id].children[a][z] = Some(c);
                    (c, true)
                }
            };
            total += if self.nodes[child].terminal {
                -edge.leaf_cost
            } else if new {
                // A new node is valued by a rollout, not searched further.
                self.rollout(child, to, depth - 1, rng)
            } else {
                self.simulate(child, to, depth - 1, rng)
            };
        }
        let node = &mut self.nodes[id];
        node.visits += 1;
        let e = node.edges[a].as_mut().expect("set above");
        e.visits += 1;
        e.value_sum += total;
        total
    }

    /// The default policy from node `id`'s belief: drive toward the goal under
    /// the MAP hypothesis for `depth` decisions, updating the belief exactly.
    fn rollout(&self, id: usize, cell: usize, depth: usize, rng: &mut SeededRng) -> f64 {
        let mut belief = self.nodes[id].belief.clone();
        let mut cell = cell;
        let mut total = 0.0;
        for left in (1..=depth).rev() {
            let e = self.edge(&belief, MacroAction::Direct, false);
            total += e.reward;
            let (to, z) = self.world_step(cell, e.shift, rng);
            cell = to;
            belief = self.posterior(&belief, e.shift, z);
            if left == 1 || belief.map_cell() == self.model.corridor.goal_cell {
                total -= e.leaf_cost;
                break;
            }
        }
        total
    }
}
