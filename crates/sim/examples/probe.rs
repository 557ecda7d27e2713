use sim::*;
fn main() {
    let args: Vec<String> = std::env::args().collect();
    let part = BuiltinPart::parse(&args[1]).unwrap();
    let sg: f64 = args[2].parse().unwrap();
    let sc: f64 = args[3].parse().unwrap();
    let dt_hz: f64 = args.get(4).map(|s| s.parse().unwrap()).unwrap_or(240.0);
    let mut params: SimParams =
        serde_json::from_str(&std::env::var("PARAMS").unwrap_or("{}".into())).unwrap();
    params.dt_s = 1.0 / dt_hz;
    let sim = GraspSimulator::builtin(part, params).unwrap();
    println!("rest drift {:.6}", sim.rest_drift_m(1.0).unwrap());
    for dy_mm in [-30, -20, -15, -10, -5, 0, 5, 10, 15, 20, 30] {
        let t = std::time::Instant::now();
        let o = sim
            .rollout(sg, sc, PartOffset::new(0.0, dy_mm as f64 / 1000.0, 0.0))
            .unwrap();
        println!("dy {dy_mm:4} {:?} grasped {} disp {:.4} tilt {:.3} slip {:.4} lift {:.4} gap {:.4} F {:.1} start {:.3} steps {} {:.2} ms", o.outcome, o.grasped, o.part_displacement_m, o.part_tilt_rad, o.slip_m, o.lift_m, o.final_gap_m, o.grip_force_n, o.start_s, o.steps, t.elapsed().as_secs_f64()*1e3);
    }
}
