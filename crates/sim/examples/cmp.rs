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
    let oa = run_cases(&grid, a, true).unwrap();
    let ta = t.elapsed().as_secs_f64();
    let t = std::time::Instant::now();
    let ob = run_cases(&grid, b, true).unwrap();
    let tb = t.elapsed().as_secs_f64();
    let mut n = 0;
    for (c, (x, y)) in grid.iter().zip(oa.iter().zip(&ob)) {
        if x.success != y.success {
            n += 1;
            println!("{:?} {} {} {:.0} {:.0} {:.0}: {:?} vs {:?} | slip {:.4} {:.4} disp {:.4} {:.4} F {:.1} {:.1}", c.part, c.sg_mps, c.sc_mps, c.offset.dx_m*1e3, c.offset.dy_m*1e3, c.offset.dphi_rad.to_degrees(), x.outcome, y.outcome, x.slip_m, y.slip_m, x.part_displacement_m, y.part_displacement_m, x.grip_force_n, y.grip_force_n);
        }
    }
    println!(
        "{n} of {} differ; {:.0}/s vs {:.0}/s",
        grid.len(),
        grid.len() as f64 / ta,
        grid.len() as f64 / tb
    );
}
