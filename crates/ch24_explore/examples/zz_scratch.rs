use ch24_explore::dopt::{
    criteria, information_factor_with, manhattan_world, FactorMethod, InformationFactor,
};
fn main() {
    let only: usize = std::env::args()
        .nth(1)
        .and_then(|a| a.parse().ok())
        .unwrap_or(0);
    for (n, e) in [(3500usize, 5453usize), (10000, 20000), (300, 500)] {
        if only != 0 && n != only {
            continue;
        }
        let g = manhattan_world(n, e, 1).unwrap();
        let f = information_factor_with(&g, FactorMethod::Sparse).unwrap();
        let InformationFactor::Sparse(s) = &f else {
            panic!()
        };
        let t = std::time::Instant::now();
        let z = s.selected_inverse();
        let el = t.elapsed().as_secs_f64() * 1e3;
        let mut h: u64 = 0xcbf29ce484222325;
        for b in 0..g.node_count() - 1 {
            for v in z.marginal(b).iter() {
                h = (h ^ v.to_bits()).wrapping_mul(0x100000001b3);
            }
        }
        let c = criteria(&g).unwrap();
        println!(
            "{n}: selinv {el:.1} ms hash {h:016x} trace {:e} {:?}",
            z.trace(),
            c
        );
    }
}
