//! Parts: the three built-in ones of SPEC section 5 and parts loaded from STL or OBJ meshes.
//!
//! A part is described in its own frame P: origin at the centre of its footprint at the height of
//! the surface it rests on, z up. The collider may be offset inside P (a block's centre sits at
//! half its height).

use std::path::{Path, PathBuf};

use rapier3d::math::{Pose, Vector};
use rapier3d::parry::shape::SharedShape;
use serde::{Deserialize, Serialize};

use crate::error::{check_range, SimError};
use crate::strategy::GraspStrategy;

/// The parts of the paper's experiments (SPEC section 5).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
pub enum BuiltinPart {
    /// Upright block 40 x 40 x 80 mm, 0.2 kg, friction 0.8; side grasp at half height.
    P1,
    /// Upright cylinder, 50 mm diameter, 100 mm tall, 0.25 kg, friction 0.8; side grasp. Simulated
    /// as a 32-sided prism 50 mm across its faces (50.1 mm across its vertical edges).
    P2,
    /// Flat plate 120 x 80 x 8 mm, 0.15 kg, friction 0.8, on a 20 x 20 x 100 mm fixture; grasped
    /// across its thickness at its -x edge. The fixture was 50 mm wide until 2026-12-16: its edge
    /// then stood 9 mm from the lower finger, so a plate lying 5 mm nearer than nominal was
    /// knocked at every speed, and at the medium pose uncertainty (7 mm) no (S_g, S_c) reached a
    /// success probability above 0.47 (the paper's cases 3 and 5 ask for 0.96).
    P3,
}

impl BuiltinPart {
    /// All built-in parts, in order.
    pub const ALL: [BuiltinPart; 3] = [BuiltinPart::P1, BuiltinPart::P2, BuiltinPart::P3];

    /// Parses "P1", "P2", "P3" (case-insensitive).
    pub fn parse(name: &str) -> Result<Self, SimError> {
        match name.to_ascii_uppercase().as_str() {
            "P1" => Ok(Self::P1),
            "P2" => Ok(Self::P2),
            "P3" => Ok(Self::P3),
            _ => Err(SimError::UnknownPart {
                name: name.to_string(),
            }),
        }
    }

    /// "P1", "P2" or "P3".
    pub fn name(self) -> &'static str {
        match self {
            Self::P1 => "P1",
            Self::P2 => "P2",
            Self::P3 => "P3",
        }
    }
}

/// Sides of the prism standing in for P2's cylinder. parry's cylinder touches a flat pad at a
/// single point, so the pads could not stop it tipping about the line between them; a prism
/// touches along a line, as the real pads do.
const CYLINDER_SIDES: usize = 32;

/// Convex prism with `sides` vertical faces (a multiple of 4) at distance `radius_m` from the
/// axis, two of them facing +-y so the pads meet faces at zero yaw, up to `height_m`, standing on
/// a square foot. A many-sided polygon resting on a face creeps on
/// rapier's contacts (millimetres per second at 32 sides); the 1 mm square foot inside its
/// footprint gives the resting contact a plain four-point patch, while the pads touch the sides.
fn upright_prism(sides: usize, radius_m: f32, height_m: f32) -> SharedShape {
    const FOOT_M: f32 = 0.001;
    let half_facet = std::f32::consts::PI / sides as f32;
    let vertex_radius = radius_m / half_facet.cos();
    let mut points = Vec::with_capacity(2 * sides);
    for i in 0..sides {
        let a = (2 * i + 1) as f32 * half_facet;
        let (y, x) = a.sin_cos();
        points.push(Vector::new(vertex_radius * x, vertex_radius * y, FOOT_M));
        points.push(Vector::new(vertex_radius * x, vertex_radius * y, height_m));
    }
    let prism = SharedShape::convex_hull(&points).expect("a prism with >= 3 sides has a hull");
    let half_side = 0.7 * radius_m;
    // From the table up into the prism's bottom by 0.1 mm.
    let foot_half_height = (FOOT_M + 1e-4) / 2.0;
    let foot = SharedShape::cuboid(half_side, half_side, foot_half_height);
    SharedShape::compound(vec![
        (Pose::IDENTITY, prism),
        (Pose::translation(0.0, 0.0, foot_half_height), foot),
    ])
}

/// A part ready to be simulated: collision shape, mass, friction and what the closing timing needs.
#[derive(Clone)]
pub struct PartModel {
    pub(crate) name: String,
    pub(crate) shape: SharedShape,
    /// Pose of the collider in P.
    pub(crate) shape_pose_p: Pose,
    pub(crate) mass_kg: f64,
    pub(crate) friction: f64,
    pub(crate) width_at_grasp_m: f64,
    /// Half extents of a fixed block under the part (top face at P z = 0, centred on P's origin),
    /// which moves with the part's offset. The table top is at its bottom.
    pub(crate) fixture_half_extents_m: Option<[f64; 3]>,
}

impl std::fmt::Debug for PartModel {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("PartModel")
            .field("name", &self.name)
            .field("mass_kg", &self.mass_kg)
            .field("friction", &self.friction)
            .field("width_at_grasp_m", &self.width_at_grasp_m)
            .finish_non_exhaustive()
    }
}

impl PartModel {
    /// The built-in part with its documented geometry, mass and friction.
    pub fn builtin(part: BuiltinPart) -> Self {
        let (shape, pose, mass, width, fixture) = match part {
            BuiltinPart::P1 => (
                SharedShape::cuboid(0.020, 0.020, 0.040),
                Pose::translation(0.0, 0.0, 0.040),
                0.20,
                0.040,
                None,
            ),
            BuiltinPart::P2 => (
                upright_prism(CYLINDER_SIDES, 0.025, 0.100),
                Pose::IDENTITY,
                0.25,
                0.050,
                None,
            ),
            BuiltinPart::P3 => (
                SharedShape::cuboid(0.060, 0.040, 0.004),
                Pose::translation(0.0, 0.0, 0.004),
                0.15,
                0.008,
                Some([0.010, 0.010, 0.050]),
            ),
        };
        Self {
            name: part.name().to_string(),
            shape,
            shape_pose_p: pose,
            mass_kg: mass,
            friction: 0.8,
            width_at_grasp_m: width,
            fixture_half_extents_m: fixture,
        }
    }

    /// A part from a triangle mesh (STL or OBJ, by extension), with vertices in P in metres and the
    /// lowest vertex on the resting surface (z = 0). The collider is the mesh's convex hull or a
    /// VHACD convex decomposition.
    pub fn from_mesh_file(path: &Path, spec: &MeshPartSpec) -> Result<Self, SimError> {
        spec.validate()?;
        let (vertices, triangles) = crate::mesh::read_mesh(path)?;
        let min_z = vertices.iter().map(|v| v.z).fold(f32::INFINITY, f32::min);
        if min_z.abs() > 1e-3 {
            return Err(SimError::Invalid {
                field: "mesh",
                reason: format!(
                    "{}: lowest vertex at z = {min_z} m; the part frame's origin must be on the \
                     resting surface (lowest vertex at z = 0)",
                    path.display()
                ),
            });
        }
        let shape = match spec.decomposition {
            Decomposition::ConvexHull => {
                SharedShape::convex_hull(&vertices).ok_or_else(|| SimError::Invalid {
                    field: "mesh",
                    reason: format!("{}: degenerate mesh, no convex hull", path.display()),
                })?
            }
            Decomposition::Vhacd => SharedShape::convex_decomposition(&vertices, &triangles),
        };
        Ok(Self {
            name: path
                .file_stem()
                .map(|s| s.to_string_lossy().into_owned())
                .unwrap_or_else(|| "mesh".into()),
            shape,
            shape_pose_p: Pose::IDENTITY,
            mass_kg: spec.mass_kg,
            friction: spec.friction,
            width_at_grasp_m: spec.width_at_grasp_m,
            fixture_half_extents_m: None,
        })
    }

    /// The part's name (P1, or the mesh file's stem).
    pub fn name(&self) -> &str {
        &self.name
    }

    /// Width of the part between the pads at the grasp (m), which times the closing.
    pub fn width_at_grasp_m(&self) -> f64 {
        self.width_at_grasp_m
    }

    /// Height of the part's resting surface above the table top (m): the fixture's height or 0.
    pub(crate) fn support_height_m(&self) -> f64 {
        self.fixture_half_extents_m.map_or(0.0, |h| 2.0 * h[2])
    }

    /// The numbers that decide this part's rollouts besides the simulator settings, for content
    /// hashes of what is learned from it: a built-in part whose geometry changes between versions
    /// (P3's fixture did) must not reuse a model learned on the old one.
    pub fn fingerprint(&self) -> PartFingerprint {
        let aabb = self.shape.compute_aabb(&self.shape_pose_p);
        let (lo, hi) = (aabb.mins, aabb.maxs);
        PartFingerprint {
            name: self.name.clone(),
            bounding_box_p_m: [
                [f64::from(lo.x), f64::from(lo.y), f64::from(lo.z)],
                [f64::from(hi.x), f64::from(hi.y), f64::from(hi.z)],
            ],
            volume_m3: f64::from(self.shape.mass_properties(1.0).mass()),
            mass_kg: self.mass_kg,
            friction: self.friction,
            width_at_grasp_m: self.width_at_grasp_m,
            fixture_half_extents_m: self.fixture_half_extents_m,
        }
    }

    /// The eight corners of the part's bounding box, in P: the part-fixed points whose motion
    /// relative to the gripper measures slip.
    pub(crate) fn bounding_corners_p(&self) -> [Vector; 8] {
        let aabb = self.shape.compute_aabb(&self.shape_pose_p);
        let (lo, hi) = (aabb.mins, aabb.maxs);
        std::array::from_fn(|i| {
            Vector::new(
                if i & 1 == 0 { lo.x } else { hi.x },
                if i & 2 == 0 { lo.y } else { hi.y },
                if i & 4 == 0 { lo.z } else { hi.z },
            )
        })
    }
}

/// See [`PartModel::fingerprint`].
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct PartFingerprint {
    pub name: String,
    /// The collider's bounding box in P, min and max corners.
    pub bounding_box_p_m: [[f64; 3]; 2],
    pub volume_m3: f64,
    pub mass_kg: f64,
    pub friction: f64,
    pub width_at_grasp_m: f64,
    pub fixture_half_extents_m: Option<[f64; 3]>,
}

/// How a mesh becomes a collider.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Decomposition {
    /// The convex hull: exact for convex parts and the cheapest to simulate.
    ConvexHull,
    /// VHACD approximate convex decomposition (parry's defaults), for concave parts.
    Vhacd,
}

/// Physical properties a mesh does not carry, given by the user.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct MeshPartSpec {
    /// Mass (kg), 0.001 to 50.
    pub mass_kg: f64,
    /// Friction coefficient, 0 to 2.
    pub friction: f64,
    /// Width of the part between the pads at the grasp (m), 0.001 to the 85 mm stroke.
    pub width_at_grasp_m: f64,
    /// Convex hull or VHACD decomposition.
    pub decomposition: Decomposition,
}

impl MeshPartSpec {
    fn validate(&self) -> Result<(), SimError> {
        check_range("mass_kg", self.mass_kg, 1e-3, 50.0, "0.001 to 50 kg")?;
        check_range("friction", self.friction, 0.0, 2.0, "0 to 2")?;
        check_range(
            "width_at_grasp_m",
            self.width_at_grasp_m,
            1e-3,
            crate::gripper::STROKE_M - 1e-3,
            "0.001 to 0.084 m (the stroke is 85 mm)",
        )
    }
}

/// A user part file (JSON): the mesh, its physical properties and its grasp strategy.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PartFile {
    /// Format version, 1.
    pub version: u32,
    /// The STL or OBJ file, relative to the part file.
    pub mesh: PathBuf,
    /// Mass, friction, width at the grasp, decomposition.
    #[serde(flatten)]
    pub spec: MeshPartSpec,
    /// Approach vector and grasp pose.
    pub strategy: GraspStrategy,
}

impl PartFile {
    /// Reads a part file and loads its mesh.
    pub fn load(path: &Path) -> Result<(PartModel, GraspStrategy), SimError> {
        let text = std::fs::read_to_string(path).map_err(|e| SimError::File {
            path: path.to_path_buf(),
            reason: e.to_string(),
        })?;
        let file: PartFile = serde_json::from_str(&text).map_err(|e| SimError::File {
            path: path.to_path_buf(),
            reason: e.to_string(),
        })?;
        if file.version != 1 {
            return Err(SimError::OutOfRange {
                field: "version",
                value: f64::from(file.version),
                allowed: "1",
            });
        }
        file.strategy.validate()?;
        let mesh_path = path.parent().unwrap_or(Path::new(".")).join(&file.mesh);
        Ok((
            PartModel::from_mesh_file(&mesh_path, &file.spec)?,
            file.strategy,
        ))
    }
}
