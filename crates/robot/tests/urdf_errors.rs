//! A malformed or incomplete URDF is an error that names the offending element.

use robot::{RobotError, RobotModel};

const BUILTIN: &str = include_str!("../../../assets/robots/mobile_ur5.urdf");

fn load(xml: &str) -> RobotError {
    RobotModel::from_urdf_str(xml).expect_err("the URDF is broken")
}

#[test]
fn builtin_model_has_nine_named_joints_with_limits() {
    let model = RobotModel::builtin();
    let names: Vec<_> = model.joints().iter().map(|j| j.name.as_str()).collect();
    assert_eq!(
        names,
        [
            "base_x",
            "base_y",
            "base_yaw",
            "shoulder_pan_joint",
            "shoulder_lift_joint",
            "elbow_joint",
            "wrist_1_joint",
            "wrist_2_joint",
            "wrist_3_joint"
        ]
    );
    for j in &model.joints()[3..] {
        assert_eq!(
            (j.lower, j.upper),
            (-std::f64::consts::TAU, std::f64::consts::TAU)
        );
        assert_eq!(j.velocity_limit, std::f64::consts::PI);
    }
    assert!(model.joints()[2].lower.is_infinite());
}

#[test]
fn not_xml_at_all() {
    assert!(matches!(load("<robot name='x'><link"), RobotError::Urdf(_)));
}

#[test]
fn joint_referring_to_an_undeclared_link() {
    let xml = BUILTIN.replace("<link name=\"forearm_link\"/>", "");
    let e = load(&xml);
    assert!(e.to_string().contains("`forearm_link`"), "{e}");
    assert!(e.to_string().contains("`elbow_joint`"), "{e}");
}

#[test]
fn missing_tcp_link() {
    let xml = BUILTIN
        .replace("<link name=\"gripper_tcp\"/>", "")
        .replace("<child link=\"gripper_tcp\"/>", "<child link=\"tool0\"/>");
    // tool0 now has two parents: that is reported first, naming both joints.
    let e = load(&xml);
    assert!(
        e.to_string().contains("`tool0`") && e.to_string().contains("`gripper_mount`"),
        "{e}"
    );
}

#[test]
fn wrong_number_of_joints_lists_them() {
    // Freeze the last wrist joint: eight movable joints remain.
    let xml = BUILTIN.replace(
        "<joint name=\"wrist_3_joint\" type=\"revolute\">",
        "<joint name=\"wrist_3_joint\" type=\"fixed\">",
    );
    let e = load(&xml);
    assert!(matches!(e, RobotError::WrongDof { found: 8, .. }), "{e}");
    assert!(e.to_string().contains("wrist_2_joint"), "{e}");
}

#[test]
fn inverted_limits_name_the_joint_and_values() {
    let xml = BUILTIN.replacen(
        "<limit lower=\"-6.283185307179586\" upper=\"6.283185307179586\" effort=\"150\"",
        "<limit lower=\"1\" upper=\"-1\" effort=\"150\"",
        1,
    );
    let e = load(&xml);
    let text = e.to_string();
    assert!(
        text.contains("`shoulder_pan_joint`") && text.contains("(1, -1)"),
        "{text}"
    );
}

#[test]
fn zero_rate_limit_is_rejected() {
    let xml = BUILTIN.replacen(
        "velocity=\"3.141592653589793\"/>\n  </joint>\n  <joint name=\"arm_mount\"",
        "velocity=\"0\"/>\n  </joint>\n  <joint name=\"arm_mount\"",
        1,
    );
    let e = load(&xml);
    assert!(
        e.to_string().contains("`base_yaw`") && e.to_string().contains("velocity"),
        "{e}"
    );
}

#[test]
fn base_must_be_planar() {
    let xml = BUILTIN.replacen("<axis xyz=\"0 1 0\"/>", "<axis xyz=\"0 0 1\"/>", 1);
    let e = load(&xml);
    assert!(
        e.to_string().contains("`base_y`") && e.to_string().contains("world y"),
        "{e}"
    );
}

#[test]
fn unreadable_file_names_the_path() {
    let e =
        RobotModel::from_urdf_file(std::path::Path::new("/nonexistent/robot.urdf")).unwrap_err();
    assert!(e.to_string().contains("/nonexistent/robot.urdf"), "{e}");
}
