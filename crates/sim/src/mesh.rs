//! Reading triangle meshes (STL binary or ASCII, OBJ) into vertex and triangle lists.

use std::path::Path;

use rapier3d::math::Vector;

use crate::error::SimError;

/// Vertices (m) and triangles of the mesh at `path`, chosen by its extension.
pub(crate) fn read_mesh(path: &Path) -> Result<(Vec<Vector>, Vec<[u32; 3]>), SimError> {
    let fail = |reason: String| SimError::File {
        path: path.to_path_buf(),
        reason,
    };
    let ext = path
        .extension()
        .map(|e| e.to_string_lossy().to_ascii_lowercase())
        .unwrap_or_default();
    let (vertices, triangles) = match ext.as_str() {
        "stl" => {
            let mut file = std::fs::File::open(path).map_err(|e| fail(e.to_string()))?;
            let mesh = stl_io::read_stl(&mut file).map_err(|e| fail(e.to_string()))?;
            let vertices = mesh
                .vertices
                .iter()
                .map(|v| Vector::new(v[0], v[1], v[2]))
                .collect::<Vec<_>>();
            let triangles = mesh
                .faces
                .iter()
                .map(|f| f.vertices.map(|i| i as u32))
                .collect::<Vec<_>>();
            (vertices, triangles)
        }
        "obj" => {
            let options = tobj::LoadOptions {
                triangulate: true,
                single_index: true,
                ..Default::default()
            };
            let (models, _) = tobj::load_obj(path, &options).map_err(|e| fail(e.to_string()))?;
            let mut vertices = Vec::new();
            let mut triangles = Vec::new();
            for model in models {
                let base = vertices.len() as u32;
                let m = model.mesh;
                vertices.extend(
                    m.positions
                        .chunks_exact(3)
                        .map(|p| Vector::new(p[0], p[1], p[2])),
                );
                triangles.extend(
                    m.indices
                        .chunks_exact(3)
                        .map(|t| [base + t[0], base + t[1], base + t[2]]),
                );
            }
            (vertices, triangles)
        }
        _ => {
            return Err(fail(format!(
                "unsupported mesh extension {ext:?}: expected .stl or .obj"
            )))
        }
    };
    if triangles.is_empty() || vertices.len() < 4 {
        return Err(fail("mesh has no triangles".into()));
    }
    if vertices
        .iter()
        .any(|v| !v.is_finite() || v.abs().max_element() > 1.0)
    {
        return Err(fail(
            "vertex coordinates must be finite and within 1 m (the mesh is read in metres)".into(),
        ));
    }
    Ok((vertices, triangles))
}
