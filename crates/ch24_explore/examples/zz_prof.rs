use ch24_explore::explore::*;
use std::time::Instant;
fn main() {
    let cfg = Config::new(Policy::Utility).with_slam(W_G_DEFAULT);
    let mut e = Explorer::new(World::apartment(), cfg, 1).unwrap();
    for _ in 0..500 {
        e.step();
    }
    let s = e.slam().unwrap();
    let mut g = e.grid().clone();
    let mut scratch = ScanScratch::default();
    let model = e.config().inverse;
    let n = 60;
    let mut best = f64::INFINITY;
    for _ in 0..5 {
        let t = Instant::now();
        for _ in 0..n {
            s.rebuild(&mut g, &model, &mut scratch);
        }
        best = best.min(t.elapsed().as_secs_f64() * 1e3 / n as f64);
    }
    println!(
        "rebuild {:.3} ms ({} scans) {}",
        best,
        s.true_path().len(),
        g.entropy_bits()
    );
}
