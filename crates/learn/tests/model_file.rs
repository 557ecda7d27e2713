//! The model file: build, round trip, resume after an interruption, and clear errors on bad files.

mod common;

use std::sync::atomic::{AtomicUsize, Ordering};

use learn::oracle::EllipsoidOracle;
use learn::*;

/// The speed-dependent ellipsoid, counting the offsets it labels.
struct Counting {
    inner: EllipsoidOracle,
    labelled: AtomicUsize,
}

impl Labeller for Counting {
    fn label_batch(&self, sg: f64, sc: f64, offsets: &[Offset]) -> Result<Vec<bool>, LabelError> {
        self.labelled.fetch_add(offsets.len(), Ordering::Relaxed);
        self.inner.label_batch(sg, sc, offsets)
    }
    fn describe(&self) -> LabellerInfo {
        self.inner.describe()
    }
}

fn oracle() -> Counting {
    let mut inner = common::ellipsoid();
    inner.ratio_scale = Some(12.0);
    Counting {
        inner,
        labelled: AtomicUsize::new(0),
    }
}

fn spec() -> BuildSpec {
    BuildSpec {
        bounds: common::bounds(),
        grid: SpeedGrid::new(vec![0.2, 0.6, 1.0], vec![0.06, 0.12]).unwrap(),
        settings: PairSettings {
            holdout_samples: 200,
            ..Default::default()
        },
        seed: 17,
    }
}

#[test]
fn build_round_trip_and_resume() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("model.json");
    let labeller = oracle();
    let finished = AtomicUsize::new(0);
    let model = build_model(&labeller, &spec(), Some(&path), &|done: PairDone<'_>| {
        assert!(done.finished <= done.total);
        finished.fetch_add(1, Ordering::Relaxed);
    })
    .unwrap();
    assert_eq!(finished.load(Ordering::Relaxed), 6);
    assert!(model.is_complete());
    let loaded = SuccessModel::load(&path).unwrap();
    assert!(loaded == model, "loaded model differs");
    // Pairs are in grid order, whatever order they finished in.
    let order: Vec<(f64, f64)> = loaded.pairs.iter().map(|p| (p.sg_mps, p.sc_mps)).collect();
    assert_eq!(order, spec().grid.pairs());

    // A re-run of a finished build labels nothing.
    let again = oracle();
    let resumed = build_model(&again, &spec(), Some(&path), &|_| {}).unwrap();
    assert_eq!(again.labelled.load(Ordering::Relaxed), 0);
    assert!(resumed == model, "resumed model differs");

    // Interrupted build: drop two pairs from the file; the resume learns exactly those two and
    // gives the same model as the uninterrupted build.
    let mut partial = model.clone();
    partial.pairs.remove(4);
    partial.pairs.remove(1);
    partial.save(&path).unwrap();
    let third = oracle();
    let finished = AtomicUsize::new(0);
    let resumed = build_model(&third, &spec(), Some(&path), &|_| {
        finished.fetch_add(1, Ordering::Relaxed);
    })
    .unwrap();
    assert_eq!(finished.load(Ordering::Relaxed), 2);
    assert!(resumed == model, "resumed model differs");
    assert!(SuccessModel::load(&path).unwrap() == model, "file differs");

    // rho at a grid pair, and errors off the grid.
    let rho = model.rho(0.012, 15f64.to_radians(), 0.2, 0.12).unwrap();
    assert!((0.0..=1.0).contains(&rho));
    assert!(matches!(
        model.rho(0.012, 0.26, 0.25, 0.12),
        Err(LearnError::NoSuchPair { .. })
    ));

    // The physics trend the oracle has (smaller region at higher S_g / S_c) shows in rho, and the
    // surface lies below every grid value.
    let settings = RhoSettings::default();
    let slow = model.rho_with(&Sigma::HIGH, 0.2, 0.12, &settings).unwrap();
    let fast = model.rho_with(&Sigma::HIGH, 1.0, 0.06, &settings).unwrap();
    assert!(fast < slow, "{fast} >= {slow}");
    let surface = model.surface_with(&Sigma::HIGH, &settings).unwrap();
    for v in &surface.grid {
        assert!(surface.value(v.sg_mps, v.sc_mps) <= v.rho);
    }
}

#[test]
fn resume_refuses_a_file_built_with_other_settings() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("model.json");
    let mut small = spec();
    small.grid = SpeedGrid::new(vec![0.2], vec![0.06]).unwrap();
    build_model(&oracle(), &small, Some(&path), &|_| {}).unwrap();
    let mut other = small.clone();
    other.seed = 18;
    let err = build_model(&oracle(), &other, Some(&path), &|_| {}).unwrap_err();
    assert!(
        matches!(
            err,
            LearnError::ModelFile(ModelFileError::Incompatible { field: "seed", .. })
        ),
        "{err}"
    );
    let mut other = small.clone();
    other.grid = SpeedGrid::new(vec![0.2, 0.4], vec![0.06]).unwrap();
    let err = build_model(&oracle(), &other, Some(&path), &|_| {}).unwrap_err();
    assert!(err.to_string().contains("grid"), "{err}");
}

/// Files written before the refinement phase, the balanced cross-validation score and the D_FT
/// margin existed have none of these settings: they load as what they were built with (no
/// refinement, plain accuracy, no margin, the boundary phase's history), and a build with today's defaults refuses to resume them,
/// naming the settings, instead of mixing the two recipes.
#[test]
fn files_without_the_refinement_settings_load_as_built_and_are_not_resumed() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("model.json");
    let mut small = spec();
    small.grid = SpeedGrid::new(vec![0.2], vec![0.06]).unwrap();
    build_model(&oracle(), &small, Some(&path), &|_| {}).unwrap();
    let mut json: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(&path).unwrap()).unwrap();
    let al = json["settings"]["active_learning"].as_object_mut().unwrap();
    for field in [
        "refinement_samples",
        "refinement_batch_size",
        "refinement_sigma",
    ] {
        assert!(al.remove(field).is_some(), "{field} is written");
    }
    assert!(al["hyperparams"]
        .as_object_mut()
        .unwrap()
        .remove("score")
        .is_some());
    assert!(json["settings"]
        .as_object_mut()
        .unwrap()
        .remove("d_ft_margin_sd")
        .is_some());
    for record in json["pairs"][0]["history"].as_array_mut().unwrap() {
        record.as_object_mut().unwrap().remove("phase");
    }
    std::fs::write(&path, serde_json::to_string(&json).unwrap()).unwrap();
    let old = SuccessModel::load(&path).unwrap();
    let al = &old.settings.active_learning;
    assert_eq!(al.refinement_samples, 0);
    assert_eq!(al.refinement_sigma, Sigma::HIGH);
    assert_eq!(al.hyperparams.score, CvScore::Accuracy);
    assert_eq!(old.settings.d_ft_margin_sd, 0.0);
    assert!(old.pairs[0]
        .history
        .iter()
        .all(|r| r.phase == Phase::Boundary));
    let err = build_model(&oracle(), &small, Some(&path), &|_| {}).unwrap_err();
    assert!(
        matches!(
            err,
            LearnError::ModelFile(ModelFileError::Incompatible {
                field: "settings",
                ..
            })
        ),
        "{err}"
    );
}

#[test]
fn bad_files_give_clear_errors() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("model.json");
    let mut small = spec();
    small.grid = SpeedGrid::new(vec![0.2], vec![0.06]).unwrap();
    build_model(&oracle(), &small, Some(&path), &|_| {}).unwrap();
    let text = std::fs::read_to_string(&path).unwrap();

    let truncated = dir.path().join("truncated.json");
    std::fs::write(&truncated, &text[..text.len() / 2]).unwrap();
    let err = SuccessModel::load(&truncated).unwrap_err();
    assert!(matches!(err, ModelFileError::Truncated { .. }), "{err}");
    assert!(err.to_string().contains("truncated"));

    let garbage = dir.path().join("garbage.json");
    std::fs::write(&garbage, "this is not json").unwrap();
    assert!(matches!(
        SuccessModel::load(&garbage).unwrap_err(),
        ModelFileError::Corrupt { .. }
    ));

    let mut value: serde_json::Value = serde_json::from_str(&text).unwrap();
    value["version"] = serde_json::json!(99);
    let wrong = dir.path().join("wrong.json");
    std::fs::write(&wrong, value.to_string()).unwrap();
    let err = SuccessModel::load(&wrong).unwrap_err();
    assert!(
        matches!(err, ModelFileError::WrongVersion { found: 99, .. }),
        "{err}"
    );

    let mut value: serde_json::Value = serde_json::from_str(&text).unwrap();
    value["pairs"][0]["d_ft"] = serde_json::json!(-1.0);
    let bad = dir.path().join("bad.json");
    std::fs::write(&bad, value.to_string()).unwrap();
    let err = SuccessModel::load(&bad).unwrap_err();
    assert!(err.to_string().contains("d_ft"), "{err}");

    let mut value: serde_json::Value = serde_json::from_str(&text).unwrap();
    value.as_object_mut().unwrap().remove("bounds");
    std::fs::write(&bad, value.to_string()).unwrap();
    let err = SuccessModel::load(&bad).unwrap_err();
    assert!(err.to_string().contains("bounds"), "{err}");

    let missing = dir.path().join("missing.json");
    assert!(matches!(
        SuccessModel::load(&missing).unwrap_err(),
        ModelFileError::Read { .. }
    ));
    // No temporary file is left behind by the atomic writes.
    let leftovers: Vec<_> = std::fs::read_dir(dir.path())
        .unwrap()
        .filter_map(|e| e.ok())
        .filter(|e| e.file_name().to_string_lossy().contains(".tmp-"))
        .collect();
    assert!(leftovers.is_empty());
}

#[test]
fn grid_and_bounds_validation_names_the_field() {
    let err = SpeedGrid::new(vec![0.1, 0.2], vec![0.01])
        .unwrap_err()
        .to_string();
    assert!(err.contains("sc_mps") && err.contains("0.01"), "{err}");
    let err = SpeedGrid::new(vec![0.3, 0.2], vec![0.06])
        .unwrap_err()
        .to_string();
    assert!(err.contains("sg_mps"), "{err}");
    assert!(OffsetBounds::new(0.04, -1.0, 0.5)
        .unwrap_err()
        .to_string()
        .contains("dy_max_m"));
    assert_eq!(axis(0.1, 1.2, 0.1).unwrap().len(), 12);
    assert_eq!(
        axis(0.03, 0.15, 0.03).unwrap(),
        vec![0.03, 0.06, 0.09, 0.12, 0.15]
    );
    assert_eq!(SpeedGrid::paper_default().len(), 60);
}
