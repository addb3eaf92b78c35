use ch24_explore::active_localization::*;
fn main() {
    for noise in [0.0, 0.1, 0.2, 0.3, 0.5] {
        let c = DetourConfig::with_noise(noise);
        for s in start_candidates(&c).unwrap() {
            println!("{noise} {:16} d={:7.2} I={:.4} net={:.4} C={} T={} U={:.3}", s.name, s.displacement_m, s.info_bits, s.net_bits, s.cost_m, s.task_cost_m, s.utility);
        }
        for p in Policy::ALL {
            let t = std::time::Instant::now();
            let s = run_trials(&c, 200, p, DEFAULT_BASE_SEED).unwrap();
            println!("{:?} {:?}", s, t.elapsed());
        }
    }
    println!("{:?}", flip_noise(&DetourConfig::default()));
}
