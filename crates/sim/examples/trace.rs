use sim::*;
fn main() {
    let args: Vec<String> = std::env::args().collect();
    let part = BuiltinPart::parse(&args[1]).unwrap();
    let sg: f64 = args[2].parse().unwrap();
    let sc: f64 = args[3].parse().unwrap();
    let dy: f64 = args[4].parse().unwrap();
    let hz: f64 = args[5].parse().unwrap();
    let dx: f64 = args[6].parse().unwrap();
    let dphi: f64 = args[7].parse().unwrap();
    let every: usize = args[8].parse().unwrap();
    let sim = GraspSimulator::builtin(
        part,
        SimParams {
            dt_s: 1.0 / hz,
            ..Default::default()
        },
    )
    .unwrap();
    let tr = sim
        .rollout_traced(sg, sc, PartOffset::new(dx, dy, f64::to_radians(dphi)))
        .unwrap();
    for (i, f) in tr.frames.iter().enumerate() {
        if i % every == 0 || i + 1 == tr.frames.len() {
            println!(
                "t {:+.3} part {:?} palm {:?} fA {:?} fB {:?} open {:.4} F {:.1} {:.1}",
                f.t_s,
                f.part.position_m.map(|v| (v * 1000.0).round()),
                f.palm.position_m.map(|v| (v * 1000.0).round()),
                f.fingers[0].position_m.map(|v| (v * 1000.0).round()),
                f.fingers[1].position_m.map(|v| (v * 1000.0).round()),
                f.opening_m,
                f.pad_forces_n[0],
                f.pad_forces_n[1]
            );
        }
    }
    println!("{:?}", tr.outcome);
}
