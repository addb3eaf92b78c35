use ch24_explore::explorer::{Config, Explorer};
use ch24_explore::policy::Policy;
use ch24_explore::world::World;
fn env(k: &str, d: f64) -> f64 { std::env::var(k).ok().and_then(|v| v.parse().ok()).unwrap_or(d) }
fn main() {
    for p in Policy::ALL {
        let t = std::time::Instant::now();
        let mut reach = vec![]; let (mut tot, mut h, mut res, mut bpm, mut st, mut n) = (0.0,0.0,0.0,0.0,0,0);
        for seed in 1..=10u64 {
            let mut c = Config::new(p);
            c.inverse.l_free = env("LF", -1.0); c.inverse.l_occ = env("LO", 1.5); c.clamp = env("CL", 4.6);
            c.weights.w_c = env("WC", 0.35); c.epsilon = env("EPS", 0.5); c.max_stall = env("MS", 30.0) as usize;
            c.replan_every = env("RE", 8.0) as usize; c.lane_spacing = env("LS", 8.0) as usize;
            let mut e = Explorer::new(World::apartment(), c, seed).unwrap();
            let s = e.run_to_end();
            if let Some(d) = s.distance_to_target_m { reach.push(d) }
            tot += s.total_distance_m; h += s.final_entropy_bits; res += s.cells_resolved; bpm += s.bits_per_metre; st += e.stall_steps(); n+=1;
            if std::env::var("V").is_ok() { println!("  {} {} {:?} tot={:.1} {:?} stalls={} steps={}", p, seed, s.distance_to_target_m.map(|d| d.round()), s.total_distance_m, s.stop_reason, e.stall_steps(), e.steps()); }
        }
        reach.sort_by(f64::total_cmp);
        let med = if reach.is_empty() { f64::NAN } else { reach[reach.len()/2] };
        let nf = n as f64;
        println!("{:10} {}/10 med={:.1} tot={:.1} H={:.0} res={:.3} bpm={:.1} stalls={} {:?}", p, reach.len(), med, tot/nf, h/nf, res/nf, bpm/nf, st, t.elapsed());
    }
}
