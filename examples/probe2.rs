use rocket_sim::sim::*;
fn main() {
    for dt in [0.1, 0.01, 0.001] {
        let i = Inputs {
            dt_s: dt,
            ..Inputs::default()
        };
        let n = (100.0 * 0.001 / dt) as usize + 3;
        let t0 = std::time::Instant::now();
        let mut total = 0;
        for _ in 0..n {
            total += simulate(&i).unwrap().samples.len();
        }
        println!("{dt}: {:?} per run ({total})", t0.elapsed() / n as u32);
    }
}
