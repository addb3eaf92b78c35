//! g2o text files: `VERTEX_SE2 id x y θ` and
//! `EDGE_SE2 i j dx dy dθ I11 I12 I13 I22 I23 I33` (upper triangle of Ω_e).
//!
//! Vertices are read first, whatever their position in the file, so an edge
//! may precede its vertices; the gauge is the first vertex in the file. g2o
//! has no notion of factor kind: an edge between consecutive vertex ids is read
//! as odometry and any other as a loop closure. Numbers are written with Rust's
//! shortest round-trip formatting, so write → read returns the same bits.

use std::collections::BTreeMap;
use std::fmt;
use std::fmt::Write as _;

use nalgebra::Matrix3;

use crate::dopt::Pose2;
use crate::dopt::{is_spd, FactorKind, PoseGraph};

/// A g2o file that cannot be read, with the 1-based line it failed on.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct G2oError {
    pub line: usize,
    pub message: String,
}

impl fmt::Display for G2oError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "g2o line {}: {}", self.line, self.message)
    }
}

impl std::error::Error for G2oError {}

fn err(line: usize, message: impl Into<String>) -> G2oError {
    G2oError {
        line,
        message: message.into(),
    }
}

/// One non-blank, non-comment line, split into its tag and fields.
struct Record<'a> {
    line: usize,
    tag: &'a str,
    fields: Vec<&'a str>,
}

fn records(text: &str) -> Vec<Record<'_>> {
    text.lines()
        .enumerate()
        .filter_map(|(i, raw)| {
            let content = raw.split('#').next().unwrap_or("").trim();
            let mut parts = content.split_whitespace();
            let tag = parts.next()?;
            Some(Record {
                line: i + 1,
                tag,
                fields: parts.collect(),
            })
        })
        .collect()
}

impl Record<'_> {
    fn expect_fields(&self, n: usize) -> Result<(), G2oError> {
        if self.fields.len() == n {
            Ok(())
        } else {
            Err(err(
                self.line,
                format!("{} needs {n} fields, found {}", self.tag, self.fields.len()),
            ))
        }
    }

    fn id(&self, k: usize) -> Result<u64, G2oError> {
        self.fields[k].parse().map_err(|_| {
            err(
                self.line,
                format!("field {} ({:?}) is not a vertex id", k + 1, self.fields[k]),
            )
        })
    }

    fn number(&self, k: usize) -> Result<f64, G2oError> {
        match self.fields[k].parse::<f64>() {
            Ok(v) if v.is_finite() => Ok(v),
            _ => Err(err(
                self.line,
                format!(
                    "field {} ({:?}) is not a finite number",
                    k + 1,
                    self.fields[k]
                ),
            )),
        }
    }
}

/// Parses a g2o file into a pose graph. Every failure names its line: a
/// malformed record, an unsupported tag, a duplicate or unknown vertex, or an
/// information matrix that is not positive definite.
pub fn read_g2o(text: &str) -> Result<PoseGraph, G2oError> {
    let recs = records(text);
    let mut graph = PoseGraph::empty();
    let mut index_of = BTreeMap::new();
    for r in recs.iter().filter(|r| r.tag == "VERTEX_SE2") {
        r.expect_fields(4)?;
        let id = r.id(0)?;
        let pose = Pose2::new(r.number(1)?, r.number(2)?, r.number(3)?);
        if index_of
            .insert(id, graph.add_node_with_id(id, pose))
            .is_some()
        {
            return Err(err(r.line, format!("vertex {id} is defined twice")));
        }
    }
    for r in &recs {
        match r.tag {
            "VERTEX_SE2" => {}
            "EDGE_SE2" => add_edge(&mut graph, &index_of, r)?,
            other => return Err(err(r.line, format!("unsupported record {other:?}"))),
        }
    }
    if graph.node_count() == 0 {
        return Err(err(0, "the file has no VERTEX_SE2 records"));
    }
    // Refuse a graph whose factor would not fit in a browser tab rather than run out of
    // memory halfway through it (the profile or the ordering tells, without numeric work).
    crate::dopt::factor_entries(&graph).map_err(|e| err(0, e.to_string()))?;
    Ok(graph)
}

fn add_edge(
    graph: &mut PoseGraph,
    index_of: &BTreeMap<u64, usize>,
    r: &Record<'_>,
) -> Result<(), G2oError> {
    r.expect_fields(11)?;
    let (a, b) = (r.id(0)?, r.id(1)?);
    let lookup = |id: u64| {
        index_of
            .get(&id)
            .copied()
            .ok_or_else(|| err(r.line, format!("edge refers to unknown vertex {id}")))
    };
    let (from, to) = (lookup(a)?, lookup(b)?);
    let z = Pose2::new(r.number(2)?, r.number(3)?, r.number(4)?);
    let u: Vec<f64> = (5..11).map(|k| r.number(k)).collect::<Result<_, _>>()?;
    let info = Matrix3::new(u[0], u[1], u[2], u[1], u[3], u[4], u[2], u[4], u[5]);
    if !is_spd(&info) {
        return Err(err(
            r.line,
            format!("information of edge {a} -> {b} is not positive definite"),
        ));
    }
    let kind = if b == a.wrapping_add(1) {
        FactorKind::Odometry
    } else {
        FactorKind::LoopClosure
    };
    graph
        .add_factor(from, to, z, info, kind)
        .map_err(|e| err(r.line, e.to_string()))?;
    Ok(())
}

/// Writes the graph as g2o text: vertices in node order, then edges.
pub fn write_g2o(graph: &PoseGraph) -> String {
    let mut out = String::new();
    for n in graph.nodes() {
        let p = n.estimate;
        let _ = writeln!(out, "VERTEX_SE2 {} {} {} {}", n.id, p.x, p.y, p.theta);
    }
    for f in graph.factors() {
        let (a, b) = (graph.nodes()[f.from].id, graph.nodes()[f.to].id);
        let z = f.measurement;
        let m = f.information;
        let _ = writeln!(
            out,
            "EDGE_SE2 {a} {b} {} {} {} {} {} {} {} {} {}",
            z.x, z.y, z.theta, m[0][0], m[0][1], m[0][2], m[1][1], m[1][2], m[2][2]
        );
    }
    out
}
