use ch24_explore::explore::{ablation, World};
fn main() {
    let world = World::apartment();
    let t = std::time::Instant::now();
    let a = ablation(&world, 0.35, 10).unwrap();
    eprintln!("{:.1} ms", t.elapsed().as_secs_f64() * 1e3);
    std::hint::black_box(a);
}
