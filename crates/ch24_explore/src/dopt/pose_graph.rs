//! The pose graph: SE(2) nodes joined by relative-pose factors.
//!
//! Each factor measures `Z ≈ X_i⁻¹ ∘ X_j` with information `Ω_e` (3×3, SPD).
//! Linearised with right perturbations `X ← X ∘ exp(δ)`, a factor's Jacobians
//! are `−Ad(Z⁻¹)` for its tail and `I` for its head (dropping the right-Jacobian
//! correction, as the chapter's tree derivation does). The graph's information
//! matrix `Ω = Σ A_eᵀ Ω_e A_e` is assembled over the *free* nodes: the gauge
//! node's rows and columns are deleted, because with them in, Ω is singular by
//! construction and its determinant says nothing about the map.

use std::collections::VecDeque;
use std::fmt;

use nalgebra::Matrix3;
use serde::{Deserialize, Serialize};

use crate::dopt::Pose2;

/// A factor's information matrix Ω_e.
pub type Information = Matrix3<f64>;

/// Everything that can be wrong with a graph or its inputs. Messages name the
/// node (by its id) or the factor, never just "invalid input".
#[derive(Clone, Debug, PartialEq)]
pub enum GraphError {
    /// A factor refers to a node index the graph does not have.
    UnknownNode { index: usize, nodes: usize },
    /// A factor from a node to itself constrains nothing.
    SelfLoop { node: u64 },
    /// A factor's Ω_e is not symmetric positive definite (or not finite).
    InformationNotPositiveDefinite { from: u64, to: u64 },
    /// A node no chain of factors connects to the gauge node.
    Disconnected { node: u64 },
    /// The Cholesky factorisation of Ω found a non-positive pivot at this node.
    NotPositiveDefinite { node: u64, component: &'static str },
    /// The Cholesky factor of Ω would store more entries than a browser tab can hold.
    FactorTooLarge { entries: usize, limit: usize },
    /// A standard deviation that is non-positive, NaN, infinite or out of range.
    InvalidSigma { name: &'static str, value: f64 },
    /// Every node is the gauge: there is nothing to be uncertain about.
    NoFreeNodes,
    /// Two sequences that must match node for node differ in length.
    LengthMismatch { expected: usize, got: usize },
}

impl fmt::Display for GraphError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Self::UnknownNode { index, nodes } => {
                write!(
                    f,
                    "factor refers to node #{index}, but the graph has {nodes} nodes"
                )
            }
            Self::SelfLoop { node } => write!(f, "factor joins node {node} to itself"),
            Self::InformationNotPositiveDefinite { from, to } => write!(
                f,
                "information matrix of factor {from} -> {to} is not symmetric positive definite"
            ),
            Self::Disconnected { node } => write!(
                f,
                "node {node} is not connected to the gauge node: the graph is disconnected"
            ),
            Self::NotPositiveDefinite { node, component } => write!(
                f,
                "information matrix is not positive definite at node {node} ({component} block)"
            ),
            Self::FactorTooLarge { entries, limit } => write!(
                f,
                "the graph is too large to factor here: its Cholesky factor has at least {entries} entries (at most {limit})"
            ),
            Self::InvalidSigma { name, value } => {
                write!(f, "{name} = {value} is not a valid standard deviation")
            }
            Self::NoFreeNodes => write!(f, "the graph has no free nodes besides the gauge"),
            Self::LengthMismatch { expected, got } => {
                write!(f, "expected {expected} poses, got {got}")
            }
        }
    }
}

impl std::error::Error for GraphError {}

/// What produced a factor. Only the widget's colours and the loop-closure
/// bookkeeping care; the algebra treats both alike.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[cfg_attr(test, derive(ts_rs::TS), ts(export))]
#[serde(rename_all = "snake_case")]
pub enum FactorKind {
    Odometry,
    LoopClosure,
}

/// A vertex: an external id (a g2o file's, or the index) and the current estimate.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Node {
    pub id: u64,
    pub estimate: Pose2,
}

/// A relative-pose factor between node indices `from` and `to`.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Factor {
    pub from: usize,
    pub to: usize,
    pub measurement: Pose2,
    /// Ω_e, row-major (kept as arrays so it serialises without nalgebra's serde).
    pub information: [[f64; 3]; 3],
    pub kind: FactorKind,
}

impl Factor {
    pub fn information(&self) -> Information {
        let m = &self.information;
        Matrix3::new(
            m[0][0], m[0][1], m[0][2], m[1][0], m[1][1], m[1][2], m[2][0], m[2][1], m[2][2],
        )
    }
}

fn to_rows(m: &Information) -> [[f64; 3]; 3] {
    [0, 1, 2].map(|r| [m[(r, 0)], m[(r, 1)], m[(r, 2)]])
}

/// True if `m` is finite, symmetric and positive definite.
pub fn is_spd(m: &Information) -> bool {
    let symmetric = (0..3).all(|r| (0..3).all(|c| m[(r, c)] == m[(c, r)]));
    m.iter().all(|v| v.is_finite()) && symmetric && m.cholesky().is_some()
}

/// Standard deviations of a relative-pose measurement: metres, metres, radians.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[cfg_attr(test, derive(ts_rs::TS), ts(export))]
pub struct Sigmas {
    pub x: f64,
    pub y: f64,
    pub theta: f64,
}

impl Sigmas {
    pub fn new(x: f64, y: f64, theta: f64) -> Self {
        Self { x, y, theta }
    }

    pub fn information(&self) -> Result<Information, GraphError> {
        information_from_sigmas(self.x, self.y, self.theta)
    }
}

fn check_sigma(name: &'static str, value: f64) -> Result<f64, GraphError> {
    if value.is_finite() && value > 0.0 {
        Ok(value)
    } else {
        Err(GraphError::InvalidSigma { name, value })
    }
}

/// Ω_e = diag(1/σx², 1/σy², 1/σθ²): independent noise on each component.
pub fn information_from_sigmas(
    sigma_x: f64,
    sigma_y: f64,
    sigma_theta: f64,
) -> Result<Information, GraphError> {
    let sx = check_sigma("sigma_x", sigma_x)?;
    let sy = check_sigma("sigma_y", sigma_y)?;
    let st = check_sigma("sigma_theta", sigma_theta)?;
    Ok(Matrix3::from_diagonal(&nalgebra::Vector3::new(
        1.0 / (sx * sx),
        1.0 / (sy * sy),
        1.0 / (st * st),
    )))
}

/// Nodes, factors and the gauge (the node held fixed to remove the free
/// rigid-motion of the whole graph).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct PoseGraph {
    nodes: Vec<Node>,
    factors: Vec<Factor>,
    gauge: usize,
}

impl PoseGraph {
    /// A graph holding only its gauge node, node 0 at `origin`.
    pub fn new(origin: Pose2) -> Self {
        Self {
            nodes: vec![Node {
                id: 0,
                estimate: origin,
            }],
            factors: Vec::new(),
            gauge: 0,
        }
    }

    /// An empty graph; the first node added becomes the gauge.
    pub fn empty() -> Self {
        Self {
            nodes: Vec::new(),
            factors: Vec::new(),
            gauge: 0,
        }
    }

    /// Adds a node with id = its index; returns the index.
    pub fn add_node(&mut self, estimate: Pose2) -> usize {
        let id = self.nodes.len() as u64;
        self.add_node_with_id(id, estimate)
    }

    pub fn add_node_with_id(&mut self, id: u64, estimate: Pose2) -> usize {
        self.nodes.push(Node { id, estimate });
        self.nodes.len() - 1
    }

    /// Adds a factor `Z ≈ X_from⁻¹ ∘ X_to`, refusing unknown nodes, self-loops
    /// and an Ω_e that is not SPD. Returns the factor's index.
    pub fn add_factor(
        &mut self,
        from: usize,
        to: usize,
        measurement: Pose2,
        information: Information,
        kind: FactorKind,
    ) -> Result<usize, GraphError> {
        for index in [from, to] {
            if index >= self.nodes.len() {
                return Err(GraphError::UnknownNode {
                    index,
                    nodes: self.nodes.len(),
                });
            }
        }
        if from == to {
            return Err(GraphError::SelfLoop {
                node: self.nodes[from].id,
            });
        }
        if !is_spd(&information) {
            return Err(GraphError::InformationNotPositiveDefinite {
                from: self.nodes[from].id,
                to: self.nodes[to].id,
            });
        }
        self.factors.push(Factor {
            from,
            to,
            measurement,
            information: to_rows(&information),
            kind,
        });
        Ok(self.factors.len() - 1)
    }

    /// Dead reckoning: a new node at `last ∘ Z`, joined to the last node by an
    /// odometry factor. Returns the new node's index.
    pub fn add_odometry(
        &mut self,
        measurement: Pose2,
        information: Information,
    ) -> Result<usize, GraphError> {
        let last = self
            .nodes
            .len()
            .checked_sub(1)
            .ok_or(GraphError::NoFreeNodes)?;
        let estimate = self.nodes[last].estimate.compose(&measurement);
        let next = self.add_node(estimate);
        match self.add_factor(last, next, measurement, information, FactorKind::Odometry) {
            Ok(_) => Ok(next),
            Err(e) => {
                self.nodes.pop();
                Err(e)
            }
        }
    }

    pub fn nodes(&self) -> &[Node] {
        &self.nodes
    }

    pub fn factors(&self) -> &[Factor] {
        &self.factors
    }

    pub fn node_count(&self) -> usize {
        self.nodes.len()
    }

    pub fn free_node_count(&self) -> usize {
        self.nodes.len().saturating_sub(1)
    }

    /// n = dim Ω = 3 × free nodes.
    pub fn dim(&self) -> usize {
        3 * self.free_node_count()
    }

    pub fn gauge(&self) -> usize {
        self.gauge
    }

    pub fn estimates(&self) -> Vec<Pose2> {
        self.nodes.iter().map(|n| n.estimate).collect()
    }

    pub fn set_estimates(&mut self, poses: &[Pose2]) -> Result<(), GraphError> {
        if poses.len() != self.nodes.len() {
            return Err(GraphError::LengthMismatch {
                expected: self.nodes.len(),
                got: poses.len(),
            });
        }
        for (node, pose) in self.nodes.iter_mut().zip(poses) {
            node.estimate = *pose;
        }
        Ok(())
    }

    /// `X_i⁻¹ ∘ X_j` at the current estimates: the measurement a noise-free
    /// factor between i and j would report.
    pub fn relative_pose(&self, i: usize, j: usize) -> Pose2 {
        self.nodes[i].estimate.between(&self.nodes[j].estimate)
    }

    /// The node's block in Ω (its row-block index), or `None` for the gauge.
    pub fn free_index(&self, node: usize) -> Option<usize> {
        match node.cmp(&self.gauge) {
            core::cmp::Ordering::Less => Some(node),
            core::cmp::Ordering::Equal => None,
            core::cmp::Ordering::Greater => Some(node - 1),
        }
    }

    /// The node whose block is `free` (inverse of [`Self::free_index`]).
    pub fn node_of_free(&self, free: usize) -> usize {
        if free < self.gauge {
            free
        } else {
            free + 1
        }
    }

    /// Jacobians of a factor at the linearisation point (the current
    /// estimates): `(−Ad(Z⁻¹), I)` with Z = X_i⁻¹ ∘ X_j the relative pose the
    /// estimates imply. At a consistent estimate that Z is the measurement.
    pub fn factor_jacobians(&self, factor: &Factor) -> (Matrix3<f64>, Matrix3<f64>) {
        let z = self.relative_pose(factor.from, factor.to);
        (-z.inverse().adjoint(), Matrix3::identity())
    }

    /// Every node must be reachable from the gauge; otherwise its block of Ω
    /// is decoupled from the gauge and Ω is singular. Names the first
    /// unreachable node (by index order, so the message is deterministic).
    pub fn check_connected(&self) -> Result<(), GraphError> {
        if self.nodes.is_empty() {
            return Err(GraphError::NoFreeNodes);
        }
        let reached = self.reachable_from_gauge();
        match reached.iter().position(|r| !r) {
            Some(i) => Err(GraphError::Disconnected {
                node: self.nodes[i].id,
            }),
            None => Ok(()),
        }
    }

    fn neighbours(&self) -> Vec<Vec<usize>> {
        let mut adj = vec![Vec::new(); self.nodes.len()];
        for f in &self.factors {
            adj[f.from].push(f.to);
            adj[f.to].push(f.from);
        }
        adj
    }

    fn reachable_from_gauge(&self) -> Vec<bool> {
        let adj = self.neighbours();
        let mut seen = vec![false; self.nodes.len()];
        let mut queue = VecDeque::from([self.gauge]);
        seen[self.gauge] = true;
        while let Some(i) = queue.pop_front() {
            for &j in &adj[i] {
                if !seen[j] {
                    seen[j] = true;
                    queue.push_back(j);
                }
            }
        }
        seen
    }

    /// A tree: connected, and exactly one factor per free node.
    pub fn is_tree(&self) -> bool {
        self.factors.len() == self.free_node_count() && self.check_connected().is_ok()
    }
}

#[cfg(test)]
#[path = "pose_graph_tests.rs"]
mod tests;
