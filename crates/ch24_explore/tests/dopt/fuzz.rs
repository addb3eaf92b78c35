//! Structured fuzzing of the D-optimality widget's entry points that take user
//! input: g2o text and the scenario's σ sliders. A generator builds a *valid*
//! input, which must be accepted with finite criteria; then each mutation
//! kind breaks one thing in it, and the input must be refused with the error
//! that names it (for g2o, the line and the vertex or field). Each test counts
//! the inputs that took each path and asserts that both paths were reached.

use crate::common::{check, Tally};
use ch24_explore::dopt::{criteria, read_g2o, Criteria, GraphError, PoseGraph};
use ch24_explore::dopt::{Scenario, ScenarioConfig, Sigmas};
use ch24_explore::dopt::{
    LOOP_SIGMA_THETA_MAX, LOOP_SIGMA_XY_MAX, ODOMETRY_SIGMA_THETA_MAX, ODOMETRY_SIGMA_XY_MAX,
};
use ch24_explore::rng::SeededRng;
use proptest::prelude::*;

/// One line of a g2o file: a record, or a comment or blank line.
#[derive(Clone, Debug)]
enum Line {
    Record { tag: String, fields: Vec<String> },
    Other(String),
}

/// A g2o file as lines, so that a mutation knows the line it breaks.
#[derive(Clone, Debug)]
struct G2o {
    lines: Vec<Line>,
    ids: Vec<u64>,
}

impl G2o {
    /// `n` vertices with distinct ids in a shuffled order (the first is the
    /// gauge), a random spanning tree of edges and `extra` more, each with
    /// an information matrix `L Lᵀ` (L lower triangular, positive diagonal),
    /// and comment or blank lines here and there.
    fn valid(n: usize, extra: usize, seed: u64) -> Self {
        let mut rng = SeededRng::new(seed);
        let start = rng.below(1_000_000);
        let stride = 1 + rng.below(3);
        let mut ids: Vec<u64> = (0..n as u64).map(|k| start + k * stride).collect();
        for k in (1..n).rev() {
            ids.swap(k, rng.below(k as u64 + 1) as usize);
        }
        let mut lines = vec![Line::Other("# generated".into())];
        let aside = |lines: &mut Vec<Line>, rng: &mut SeededRng| {
            if rng.below(6) == 0 {
                lines.push(Line::Other(
                    if rng.below(2) == 0 { "" } else { "  # x" }.into(),
                ));
            }
        };
        for &id in &ids {
            let pose = [
                rng.range(-20.0, 20.0),
                rng.range(-20.0, 20.0),
                rng.range(-3.1, 3.1),
            ];
            let mut fields = vec![id.to_string()];
            fields.extend(pose.iter().map(|v| v.to_string()));
            lines.push(record("VERTEX_SE2", fields));
            aside(&mut lines, &mut rng);
        }
        let tree = (1..n).map(|k| (rng.below(k as u64) as usize, k));
        let pairs: Vec<(usize, usize)> = tree.collect();
        let more: Vec<(usize, usize)> = (0..extra)
            .map(|_| {
                let i = rng.below(n as u64) as usize;
                (i, (i + 1 + rng.below(n as u64 - 1) as usize) % n)
            })
            .collect();
        for (i, j) in pairs.into_iter().chain(more) {
            let (a, b) = if rng.below(2) == 0 { (i, j) } else { (j, i) };
            let mut fields = vec![ids[a].to_string(), ids[b].to_string()];
            let z = [
                rng.range(-3.0, 3.0),
                rng.range(-3.0, 3.0),
                rng.range(-3.1, 3.1),
            ];
            fields.extend(z.iter().map(|v| v.to_string()));
            fields.extend(random_information(&mut rng).iter().map(|v| v.to_string()));
            lines.push(record("EDGE_SE2", fields));
            aside(&mut lines, &mut rng);
        }
        Self { lines, ids }
    }

    fn text(&self) -> String {
        let mut out = String::new();
        for line in &self.lines {
            match line {
                Line::Record { tag, fields } => {
                    out.push_str(tag);
                    for f in fields {
                        out.push(' ');
                        out.push_str(f);
                    }
                }
                Line::Other(text) => out.push_str(text),
            }
            out.push('\n');
        }
        out
    }

    /// The 0-based indices of the lines holding records with `tag`.
    fn records(&self, tag: &str) -> Vec<usize> {
        (0..self.lines.len())
            .filter(|&i| matches!(&self.lines[i], Line::Record { tag: t, .. } if t == tag))
            .collect()
    }

    fn fields(&mut self, line: usize) -> (&mut String, &mut Vec<String>) {
        match &mut self.lines[line] {
            Line::Record { tag, fields } => (tag, fields),
            Line::Other(_) => unreachable!("line {line} is not a record"),
        }
    }
}

fn record(tag: &str, fields: Vec<String>) -> Line {
    Line::Record {
        tag: tag.into(),
        fields,
    }
}

/// The upper triangle (I11 I12 I13 I22 I23 I33) of `L Lᵀ`, information
/// between 1 and 900 per component, correlated.
fn random_information(rng: &mut SeededRng) -> [f64; 6] {
    let d = [
        rng.range(1.0, 30.0),
        rng.range(1.0, 30.0),
        rng.range(1.0, 30.0),
    ];
    let (l21, l31, l32) = (
        rng.range(-1.0, 1.0),
        rng.range(-1.0, 1.0),
        rng.range(-1.0, 1.0),
    );
    let l = [[d[0], 0.0, 0.0], [l21, d[1], 0.0], [l31, l32, d[2]]];
    let m = |i: usize, j: usize| (0..3).map(|k| l[i][k] * l[j][k]).sum::<f64>();
    [m(0, 0), m(0, 1), m(0, 2), m(1, 1), m(1, 2), m(2, 2)]
}

/// A valid file: 2–11 vertices, up to 5 extra edges, and the seed of the rest.
fn valid_g2o() -> impl Strategy<Value = (G2o, u64)> {
    (2usize..12, 0usize..6, any::<u64>(), any::<u64>())
        .prop_map(|(n, extra, seed, mutation_seed)| (G2o::valid(n, extra, seed), mutation_seed))
}

/// What an accepted graph must give: finite criteria in the chapter's order.
fn finite_criteria(graph: &PoseGraph) -> Result<Criteria, TestCaseError> {
    let c = criteria(graph).map_err(|e| TestCaseError::fail(format!("criteria: {e}")))?;
    prop_assert!(c.log_det.is_finite() && c.d_opt.is_finite(), "{c:?}");
    prop_assert!(c.e_opt > 0.0 && c.e_opt <= c.a_opt * (1.0 + 1e-9), "{c:?}");
    prop_assert!(c.a_opt <= c.d_opt * (1.0 + 1e-9), "{c:?}");
    Ok(c)
}

/// The ways a mutation breaks one line of a valid file, each with the error
/// the reader must answer: the 1-based line and the exact message.
const G2O_MUTATIONS: [&str; 8] = [
    "a field dropped",
    "a number not finite",
    "an id out of range",
    "information not positive definite",
    "a duplicate vertex id",
    "an edge to an unknown vertex",
    "an edge from a vertex to itself",
    "an unknown tag",
];

/// Applies mutation `kind` to `file`; returns the line and message expected.
fn mutate(file: &mut G2o, kind: &str, rng: &mut SeededRng) -> (usize, String) {
    let pick = |rng: &mut SeededRng, v: &[usize]| v[rng.below(v.len() as u64) as usize];
    let vertices = file.records("VERTEX_SE2");
    let edges = file.records("EDGE_SE2");
    let any_record: Vec<usize> = vertices.iter().chain(&edges).copied().collect();
    let absent = file.ids.iter().max().unwrap() + 1 + rng.below(10);
    let id_of = |file: &mut G2o, line: usize, k: usize| file.fields(line).1[k].clone();
    match kind {
        "a field dropped" => {
            let line = pick(rng, &any_record);
            let (tag, fields) = file.fields(line);
            let n = fields.len();
            fields.remove(rng.below(n as u64) as usize);
            (line + 1, format!("{tag} needs {n} fields, found {}", n - 1))
        }
        "a number not finite" => {
            let line = pick(rng, &any_record);
            let (tag, fields) = file.fields(line);
            let first = if tag == "VERTEX_SE2" { 1 } else { 2 };
            let k = first + rng.below((fields.len() - first) as u64) as usize;
            let bad = ["nan", "NaN", "inf", "-inf", "1e400", "-1e999"][rng.below(6) as usize];
            fields[k] = bad.into();
            (
                line + 1,
                format!("field {} ({bad:?}) is not a finite number", k + 1),
            )
        }
        "an id out of range" => {
            let line = pick(rng, &any_record);
            let (tag, fields) = file.fields(line);
            let k = if tag == "VERTEX_SE2" {
                0
            } else {
                rng.below(2) as usize
            };
            let bad = ["-1", "-42", "1.5", "18446744073709551616"][rng.below(4) as usize];
            fields[k] = bad.into();
            (
                line + 1,
                format!("field {} ({bad:?}) is not a vertex id", k + 1),
            )
        }
        "information not positive definite" => {
            let line = pick(rng, &edges);
            let (a, b) = (id_of(file, line, 0), id_of(file, line, 1));
            // I11, I22 or I33 (fields 6, 9 and 11) at zero or below.
            let k = [5, 8, 10][rng.below(3) as usize];
            let fields = file.fields(line).1;
            fields[k] = if rng.below(2) == 0 {
                "0".into()
            } else {
                format!("-{}", fields[k])
            };
            (
                line + 1,
                format!("information of edge {a} -> {b} is not positive definite"),
            )
        }
        "a duplicate vertex id" => {
            // A later vertex takes an earlier one's id: the later line is named.
            let later = 1 + rng.below(vertices.len() as u64 - 1) as usize;
            let earlier = rng.below(later as u64) as usize;
            let id = id_of(file, vertices[earlier], 0);
            file.fields(vertices[later]).1[0] = id.clone();
            (vertices[later] + 1, format!("vertex {id} is defined twice"))
        }
        "an edge to an unknown vertex" => {
            let line = pick(rng, &edges);
            file.fields(line).1[rng.below(2) as usize] = absent.to_string();
            (line + 1, format!("edge refers to unknown vertex {absent}"))
        }
        "an edge from a vertex to itself" => {
            let line = pick(rng, &edges);
            let id = id_of(file, line, 0);
            file.fields(line).1[1] = id.clone();
            (line + 1, format!("factor joins node {id} to itself"))
        }
        "an unknown tag" => {
            // Vertices precede edges, so an earlier line cannot fail first.
            let line = pick(rng, &any_record);
            let bad = ["VERTEX_XY", "EDGE_SE3:QUAT", "FIX", "vertex_se2"][rng.below(4) as usize];
            *file.fields(line).0 = bad.into();
            (line + 1, format!("unsupported record {bad:?}"))
        }
        other => unreachable!("no mutation {other}"),
    }
}

#[test]
fn g2o_files_are_accepted_when_valid_and_refused_at_the_broken_line() {
    let tally = Tally::default();
    check(128, valid_g2o(), |(file, mutation_seed)| {
        let graph = read_g2o(&file.text());
        let accepted = tally.count("valid", graph.is_ok());
        prop_assert!(accepted, "{:?}", graph.err());
        let graph = graph.unwrap();
        prop_assert_eq!(graph.node_count(), file.ids.len());
        prop_assert_eq!(
            graph.nodes()[0].id,
            file.ids[0],
            "the gauge is the first vertex"
        );
        finite_criteria(&graph)?;
        let mut rng = SeededRng::new(mutation_seed);
        for kind in G2O_MUTATIONS {
            let mut broken = file.clone();
            let (line, message) = mutate(&mut broken, kind, &mut rng);
            let text = broken.text();
            let e = tally.refused(kind, read_g2o(&text), &text)?;
            prop_assert_eq!(
                (e.line, e.message.as_str()),
                (line, message.as_str()),
                "{}\n{}",
                kind,
                text
            );
        }
        Ok(())
    });
    tally.assert_paths(&G2O_MUTATIONS);
}

#[test]
fn a_truncated_g2o_file_is_refused_at_the_cut_line_or_read_as_what_is_left() {
    let tally = Tally::default();
    check(128, valid_g2o(), |(file, cut_seed)| {
        let text = file.text();
        let cut = SeededRng::new(cut_seed).below(text.len() as u64) as usize;
        let kept = &text[..cut];
        let cut_line = kept.matches('\n').count() + 1;
        match read_g2o(kept) {
            Ok(graph) => {
                tally.count("truncated", true);
                prop_assert!(graph.node_count() <= file.ids.len());
                // What is left may no longer be connected: that is the error then.
                match criteria(&graph) {
                    Ok(_) => {
                        finite_criteria(&graph)?;
                    }
                    Err(GraphError::Disconnected { node }) => {
                        prop_assert!(graph.nodes().iter().any(|n| n.id == node));
                    }
                    Err(GraphError::NoFreeNodes) => prop_assert_eq!(graph.node_count(), 1),
                    Err(e) => prop_assert!(false, "{}\n{}", e, kept),
                }
            }
            Err(e) => {
                tally.count("truncated", false);
                if e.line == 0 {
                    prop_assert_eq!(e.message.as_str(), "the file has no VERTEX_SE2 records");
                } else {
                    prop_assert_eq!(e.line, cut_line, "{}\n{}", e, kept);
                }
            }
        }
        Ok(())
    });
    println!("{}", tally.report());
    let [accepted, refused] = tally.of("truncated");
    assert!(
        accepted > 0 && refused > 0,
        "{accepted} accepted, {refused} refused"
    );
}

/// The six σ of a scenario, named as the errors name them, with the largest
/// value each slider accepts.
const SIGMAS: [(&str, f64); 6] = [
    ("odometry.sigma_x", ODOMETRY_SIGMA_XY_MAX),
    ("odometry.sigma_y", ODOMETRY_SIGMA_XY_MAX),
    ("odometry.sigma_theta", ODOMETRY_SIGMA_THETA_MAX),
    ("loop_closure.sigma_x", LOOP_SIGMA_XY_MAX),
    ("loop_closure.sigma_y", LOOP_SIGMA_XY_MAX),
    ("loop_closure.sigma_theta", LOOP_SIGMA_THETA_MAX),
];

fn scenario(seed: u64, s: [f64; 6]) -> ScenarioConfig {
    ScenarioConfig {
        seed,
        odometry: Sigmas::new(s[0], s[1], s[2]),
        loop_closure: Sigmas::new(s[3], s[4], s[5]),
    }
}

#[test]
fn scenario_sigmas_are_accepted_in_range_and_refused_by_name_outside_it() {
    let tally = Tally::default();
    // Each σ as a share of its slider's range, (0, 1].
    let shares = prop::array::uniform6(0.001f64..=1.0);
    let bad = prop_oneof![
        Just(0.0),
        Just(-0.0),
        Just(f64::NAN),
        Just(f64::INFINITY),
        Just(f64::NEG_INFINITY),
        -1e3f64..0.0,
        1.000001f64..1e3,
    ];
    let bad = prop::array::uniform6(bad);
    check(32, (any::<u64>(), shares, bad), |(seed, shares, bad)| {
        let sigmas: [f64; 6] = std::array::from_fn(|k| shares[k] * SIGMAS[k].1);
        let s = Scenario::run(&scenario(seed, sigmas));
        prop_assert!(tally.count("valid", s.is_ok()), "{:?}", s.err());
        let s = s.unwrap();
        for b in [&s.push_on, &s.close_loop] {
            let sum = b.summary();
            prop_assert!(
                sum.d_opt_after.is_finite() && sum.e_opt_after > 0.0,
                "{sum:?}"
            );
            prop_assert!(sum.delta_log_det.is_finite() && sum.error_after_m.is_finite());
        }
        // Each σ in turn out of range, the others valid: a bad value as drawn,
        // a large one times the slider's maximum.
        for (k, (name, max)) in SIGMAS.into_iter().enumerate() {
            let value = if bad[k] > 1.0 { bad[k] * max } else { bad[k] };
            let mut broken = sigmas;
            broken[k] = value;
            let e = Scenario::run(&scenario(seed, broken)).err();
            tally.count(name, e.is_none());
            match e {
                Some(GraphError::InvalidSigma { name: n, value: v }) => {
                    prop_assert_eq!(n, name);
                    prop_assert_eq!(v.to_bits(), value.to_bits());
                }
                other => prop_assert!(false, "{name} = {value}: {other:?}"),
            }
        }
        Ok(())
    });
    tally.assert_paths(&SIGMAS.map(|(name, _)| name));
}
