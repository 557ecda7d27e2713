//! User meshes behave like the built-in part they describe; bad inputs give errors naming the
//! field.

use std::path::{Path, PathBuf};

use sim::{
    BuiltinPart, Decomposition, GraspSimulator, GraspStrategy, MeshPartSpec, OutcomeKind, PartFile,
    PartModel, PartOffset, SimError, SimParams,
};

/// The 8 corners and 12 outward triangles of an axis-aligned box standing on z = z0.
fn box_mesh(half: [f64; 3], z0: f64) -> (Vec<[f64; 3]>, Vec<[usize; 3]>) {
    let v = (0..8)
        .map(|i| {
            [
                if i & 1 == 0 { -half[0] } else { half[0] },
                if i & 2 == 0 { -half[1] } else { half[1] },
                z0 + if i & 4 == 0 { 0.0 } else { 2.0 * half[2] },
            ]
        })
        .collect();
    let f = vec![
        [0, 2, 1],
        [1, 2, 3],
        [4, 5, 6],
        [5, 7, 6],
        [0, 1, 4],
        [1, 5, 4],
        [2, 6, 3],
        [3, 6, 7],
        [0, 4, 2],
        [2, 4, 6],
        [1, 3, 5],
        [3, 7, 5],
    ];
    (v, f)
}

fn write_obj(path: &Path, half: [f64; 3], z0: f64) {
    let (v, f) = box_mesh(half, z0);
    let mut text = String::new();
    for p in &v {
        text += &format!("v {} {} {}\n", p[0], p[1], p[2]);
    }
    for t in &f {
        text += &format!("f {} {} {}\n", t[0] + 1, t[1] + 1, t[2] + 1);
    }
    std::fs::write(path, text).unwrap();
}

fn write_ascii_stl(path: &Path, half: [f64; 3]) {
    let (v, f) = box_mesh(half, 0.0);
    let mut text = String::from("solid block\n");
    for t in &f {
        text += "facet normal 0 0 0\nouter loop\n";
        for &i in t {
            text += &format!("vertex {} {} {}\n", v[i][0], v[i][1], v[i][2]);
        }
        text += "endloop\nendfacet\n";
    }
    text += "endsolid block\n";
    std::fs::write(path, text).unwrap();
}

fn block_spec(decomposition: Decomposition) -> MeshPartSpec {
    MeshPartSpec {
        mass_kg: 0.2,
        friction: 0.8,
        width_at_grasp_m: 0.040,
        decomposition,
    }
}

fn temp_path(dir: &tempfile::TempDir, name: &str) -> PathBuf {
    dir.path().join(name)
}

#[test]
fn a_mesh_of_the_block_gives_the_built_in_blocks_labels() {
    let dir = tempfile::tempdir().unwrap();
    let obj = temp_path(&dir, "block.obj");
    let stl = temp_path(&dir, "block.stl");
    write_obj(&obj, [0.02, 0.02, 0.04], 0.0);
    write_ascii_stl(&stl, [0.02, 0.02, 0.04]);
    let builtin = GraspSimulator::builtin(BuiltinPart::P1, SimParams::default()).unwrap();
    let offsets = [
        PartOffset::new(0.0, 0.0, 0.0),
        PartOffset::new(0.0, 0.008, 0.0),
        PartOffset::new(0.0, 0.030, 0.0),
        PartOffset::new(0.0, -0.030, 0.0),
    ];
    let expected = builtin.rollout_batch(0.1, 0.1, &offsets).unwrap();
    assert_eq!(expected.iter().filter(|o| o.success).count(), 2);
    for (path, decomposition) in [
        (&obj, Decomposition::ConvexHull),
        (&stl, Decomposition::ConvexHull),
        (&obj, Decomposition::Vhacd),
    ] {
        let part = PartModel::from_mesh_file(path, &block_spec(decomposition)).unwrap();
        let sim = GraspSimulator::new(
            part,
            GraspStrategy::builtin(BuiltinPart::P1),
            SimParams::default(),
        )
        .unwrap();
        let got = sim.rollout_batch(0.1, 0.1, &offsets).unwrap();
        for (g, e) in got.iter().zip(&expected) {
            assert_eq!(
                g.success, e.success,
                "{path:?} {decomposition:?}: {g:?} vs {e:?}"
            );
        }
        assert!(sim.rest_drift_m(1.0).unwrap() < 1e-4);
    }
}

#[test]
fn a_part_file_loads_its_mesh_relative_to_itself() {
    let dir = tempfile::tempdir().unwrap();
    write_obj(&temp_path(&dir, "block.obj"), [0.02, 0.02, 0.04], 0.0);
    let file = PartFile {
        version: 1,
        mesh: "block.obj".into(),
        spec: block_spec(Decomposition::ConvexHull),
        strategy: GraspStrategy::builtin(BuiltinPart::P1),
    };
    let path = temp_path(&dir, "block.json");
    std::fs::write(&path, serde_json::to_string(&file).unwrap()).unwrap();
    let (part, strategy) = PartFile::load(&path).unwrap();
    assert_eq!(part.name(), "block");
    let sim = GraspSimulator::new(part, strategy, SimParams::default()).unwrap();
    let o = sim.rollout(0.2, 0.1, PartOffset::default()).unwrap();
    assert_eq!(o.outcome, OutcomeKind::Success);

    let bad = PartFile { version: 2, ..file };
    std::fs::write(&path, serde_json::to_string(&bad).unwrap()).unwrap();
    assert!(matches!(
        PartFile::load(&path),
        Err(SimError::OutOfRange {
            field: "version",
            ..
        })
    ));
}

#[test]
fn bad_meshes_are_refused_with_the_reason() {
    let dir = tempfile::tempdir().unwrap();
    let spec = block_spec(Decomposition::ConvexHull);
    let missing = PartModel::from_mesh_file(&temp_path(&dir, "none.stl"), &spec);
    assert!(matches!(missing, Err(SimError::File { .. })));
    let floating = temp_path(&dir, "floating.obj");
    write_obj(&floating, [0.02, 0.02, 0.04], 0.01);
    let err = PartModel::from_mesh_file(&floating, &spec).unwrap_err();
    assert!(
        matches!(err, SimError::Invalid { field: "mesh", .. }),
        "{err}"
    );
    let garbage = temp_path(&dir, "garbage.stl");
    std::fs::write(&garbage, "not a mesh").unwrap();
    assert!(PartModel::from_mesh_file(&garbage, &spec).is_err());
    let ply = temp_path(&dir, "block.ply");
    std::fs::write(&ply, "ply").unwrap();
    let err = PartModel::from_mesh_file(&ply, &spec).unwrap_err();
    assert!(
        err.to_string().contains("unsupported mesh extension"),
        "{err}"
    );
    let heavy = MeshPartSpec {
        mass_kg: -1.0,
        ..spec
    };
    let err = PartModel::from_mesh_file(&floating, &heavy).unwrap_err();
    assert!(matches!(
        err,
        SimError::OutOfRange {
            field: "mass_kg",
            ..
        }
    ));
}

#[test]
fn out_of_range_inputs_name_the_field() {
    let sim = GraspSimulator::builtin(BuiltinPart::P1, SimParams::default()).unwrap();
    let zero = PartOffset::default();
    for (sg, sc, field) in [
        (-0.1, 0.1, "sg_mps"),
        (0.1, 0.01, "sc_mps"),
        (0.1, 0.2, "sc_mps"),
    ] {
        match sim.rollout(sg, sc, zero) {
            Err(SimError::OutOfRange { field: f, .. }) => assert_eq!(f, field),
            other => panic!("sg {sg} sc {sc}: {other:?}"),
        }
    }
    let far = PartOffset::new(0.0, 0.5, 0.0);
    assert!(matches!(
        sim.rollout(0.1, 0.1, far),
        Err(SimError::OutOfRange { field: "dy_m", .. })
    ));
    let bad = SimParams {
        dt_s: 0.1,
        ..SimParams::default()
    };
    let err = GraspSimulator::builtin(BuiltinPart::P1, bad).unwrap_err();
    assert!(
        err.to_string().starts_with("dt_s = 0.1 is out of range"),
        "{err}"
    );
    let tilted = GraspStrategy {
        approach_b: [0.0, 0.0, 1.0],
        ..GraspStrategy::builtin(BuiltinPart::P1)
    };
    let err = GraspSimulator::new(
        PartModel::builtin(BuiltinPart::P1),
        tilted,
        SimParams::default(),
    )
    .unwrap_err();
    assert!(matches!(
        err,
        SimError::Invalid {
            field: "approach_b",
            ..
        }
    ));
    assert!(matches!(
        BuiltinPart::parse("P4"),
        Err(SimError::UnknownPart { .. })
    ));
}

#[test]
fn the_trace_follows_the_rollout_step_by_step() {
    let sim = GraspSimulator::builtin(BuiltinPart::P1, SimParams::default()).unwrap();
    let trace = sim.rollout_traced(0.2, 0.1, PartOffset::default()).unwrap();
    assert_eq!(trace.frames.len() as u32, trace.outcome.steps);
    assert_eq!(
        trace.outcome,
        sim.rollout(0.2, 0.1, PartOffset::default()).unwrap()
    );
    // The palm moves at S_g along x before T2, and the fingers close at S_c.
    let before: Vec<_> = trace.frames.iter().filter(|f| f.t_s < -0.02).collect();
    let (a, b) = (before[0], before[before.len() - 1]);
    let speed = (b.palm.position_m[0] - a.palm.position_m[0]) as f64 / (b.t_s - a.t_s);
    assert!((speed - 0.2).abs() < 1e-3, "palm speed {speed}");
    let closing = (a.opening_m - b.opening_m) / (b.t_s - a.t_s);
    assert!((closing - 0.1).abs() < 2e-3, "closing speed {closing}");
    let last = trace.frames.last().unwrap();
    let lift = sim.params().lift_speed_mps * sim.params().lift_duration_s;
    assert!((f64::from(last.part.position_m[2]) - lift).abs() < 3e-3);
}
