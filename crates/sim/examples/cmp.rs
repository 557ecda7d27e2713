use sim::cases::*;
use sim::*;
fn main() {
    let a: SimParams = serde_json::from_str(&std::env::args().nth(1).unwrap()).unwrap();
    let b: SimParams = serde_json::from_str(&std::env::args().nth(2).unwrap()).unwrap();
    let grid = if std::env::args().nth(3).as_deref() == Some("agree") {
        agreement_grid()
    } else {
        bench_mix()
    };
    let t = std::time::Instant::now();
    let oa = run_cases(&grid, a, false).unwrap();
    let ta = t.elapsed().as_secs_f64();
    let t = std::time::Instant::now();
    let ob = run_cases(&grid, b, false).unwrap();
    let tb = t.elapsed().as_secs_f64();
    let n = oa
        .iter()
        .zip(&ob)
        .filter(|(x, y)| x.success != y.success)
        .count();
    let sa: u32 = oa.iter().map(|o| o.steps).sum();
    let sb: u32 = ob.iter().map(|o| o.steps).sum();
    println!(
        "{n} of {} differ; serial {:.2} ms vs {:.2} ms per rollout; steps {} vs {}",
        grid.len(),
        ta * 1e3 / grid.len() as f64,
        tb * 1e3 / grid.len() as f64,
        sa / grid.len() as u32,
        sb / grid.len() as u32
    );
}
