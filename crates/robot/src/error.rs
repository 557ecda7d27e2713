use std::path::PathBuf;

/// Why a robot or collision file could not be turned into a model. Each variant names the element.
#[derive(Debug, thiserror::Error)]
pub enum RobotError {
    #[error("cannot read {path}: {source}")]
    Io {
        path: PathBuf,
        source: std::io::Error,
    },
    #[error("malformed URDF: {0}")]
    Urdf(String),
    #[error("URDF joint `{joint}` refers to link `{link}`, which is not declared")]
    MissingLink { joint: String, link: String },
    #[error("URDF link `{link}` is the child of two joints (`{first}` and `{second}`); the model must be a tree")]
    TwoParents {
        link: String,
        first: String,
        second: String,
    },
    #[error("URDF has no link named `{0}` (the TCP link must be called that)")]
    NoTcpLink(String),
    #[error("URDF joint `{joint}`: {problem}")]
    BadJoint { joint: String, problem: String },
    #[error("URDF chain from `{root}` to `{tcp}` has {found} movable joints ({names}); the mobile manipulator needs 9: base_x, base_y, base_yaw and six arm joints")]
    WrongDof {
        root: String,
        tcp: String,
        found: usize,
        names: String,
    },
    #[error("URDF joint `{joint}` is movable but not on the chain from the root to the TCP")]
    BranchJoint { joint: String },
    #[error("collision file {path}: {message}")]
    CollisionFile { path: String, message: String },
}
