//! The grasping area A_g: where the mobile base may be while the arm holds a given grasp pose.
//!
//! Construction. The arm's first joint turns about a vertical axis through the arm mount and its
//! range (+-2 pi) covers every heading, so turning the base about the mount changes only theta_1.
//! Reachability of a fixed TCP pose therefore depends on the mount point's horizontal position
//! alone, not on the heading: A_g is a 2-D region of mount positions, and a base pose
//! (x, y, yaw) is in A_g when its mount point is.
//!
//! 1. Sample mount positions on a square grid around the grasp pose's horizontal position and run
//!    IK at each (the previous grid point's solution seeds the next, then fixed restarts).
//! 2. For each candidate centre on a coarse grid near the grasp pose, bin the samples by radius
//!    and bearing about it; a bin is usable when it holds samples and IK reached all of them.
//!    Take the annulus sector [r_in, r_out] x [beta_mid - h, beta_mid + h] of usable bins with
//!    the largest area, over all candidate centres. (For the UR5 the best centre lies behind the
//!    TCP near the wrist, where the reachable set is close to a full annulus: the shoulder offset
//!    makes the hole, the arm's reach the outer rim.)
//! 3. Shrink it by a margin in radius and bearing, so that points between grid samples are also
//!    reachable: A_g is an inner (conservative) approximation of the reachable set.
//!
//! Positions where the base would stand on the part's table are inside A_g if IK reaches from
//! there; the planner's collision rows exclude them.
//!
//! The planner uses it as smooth inequalities g(x, y, yaw) <= 0 in metres:
//! r_in - rho <= 0, rho - r_out <= 0 and rho cos h - d . u <= 0, where d is the mount point minus
//! the centre, rho = |d| and u the unit vector at bearing beta_mid.

use nalgebra::{Isometry3, Vector2};
use serde::{Deserialize, Serialize};

use crate::{IkSettings, RobotModel, ARM_DOF, ARM_START};

/// How A_g is sampled and shrunk, with documented defaults.
#[derive(Clone, Debug)]
pub struct GraspingAreaSettings {
    /// Half-size of the square of mount positions sampled around the grasp pose (m).
    /// Default 1.2 (UR5 reach 0.85 m plus the tool and margin).
    pub sample_half_size_m: f64,
    /// Step of the sample grid (m). Default 0.04.
    pub sample_step_m: f64,
    /// Candidate centres lie within this distance of the grasp pose in x and y (m). Default 0.4.
    pub center_search_m: f64,
    /// Step of the candidate centre grid (m). Default 0.05.
    pub center_step_m: f64,
    /// Radial bin width (m). Default 0.04.
    pub radial_bin_m: f64,
    /// Number of bearing bins. Default 36 (10 deg).
    pub bearing_bins: usize,
    /// Radial shrink of the fitted sector (m). Default 0.02.
    pub radial_margin_m: f64,
    /// Bearing shrink of the fitted sector on each side (rad). Default 5 deg.
    pub bearing_margin_rad: f64,
    /// IK used for each sample. Default: [`IkSettings`] with 1e-9 tolerances and 4 restarts.
    pub ik: IkSettings,
}

impl Default for GraspingAreaSettings {
    fn default() -> Self {
        Self {
            sample_half_size_m: 1.2,
            sample_step_m: 0.04,
            center_search_m: 0.4,
            center_step_m: 0.05,
            radial_bin_m: 0.04,
            bearing_bins: 36,
            radial_margin_m: 0.02,
            bearing_margin_rad: 5f64.to_radians(),
            ik: IkSettings {
                position_tolerance_m: 1e-9,
                orientation_tolerance_rad: 1e-9,
                max_iterations: 60,
                restarts: 4,
            },
        }
    }
}

#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum GraspingAreaError {
    #[error("no base position reaches the grasp pose: IK found no usable region among {samples} sampled mount positions within {half_size_m} m")]
    Unreachable { samples: usize, half_size_m: f64 },
    #[error("grasping area setting {field} = {value} is out of range ({allowed})")]
    BadSetting {
        field: &'static str,
        value: f64,
        allowed: &'static str,
    },
}

/// A_g as an annulus sector of arm-mount positions around the grasp pose (world frame).
#[derive(Clone, Debug, Serialize, Deserialize, PartialEq)]
pub struct GraspingArea {
    /// Horizontal position of the grasp pose: the sector's centre (m, world).
    pub center_m: [f64; 2],
    pub inner_radius_m: f64,
    pub outer_radius_m: f64,
    /// Bearing of the sector's middle, from the centre to the mount (rad, world).
    pub bearing_mid_rad: f64,
    /// Half the sector's opening (rad); pi means the full annulus.
    pub half_width_rad: f64,
    /// Arm mount in the base frame (x, y), to map base poses to mount points (m).
    pub mount_offset_m: [f64; 2],
    /// Grid samples tried and how many IK reached.
    pub samples: usize,
    pub reachable_samples: usize,
}

/// One inequality row g(x, y, yaw) <= 0 and its gradient.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct AreaRow {
    pub value_m: f64,
    pub gradient: [f64; 3],
}

impl GraspingArea {
    pub fn compute(
        model: &RobotModel,
        grasp_pose: &Isometry3<f64>,
        settings: &GraspingAreaSettings,
    ) -> Result<Self, GraspingAreaError> {
        check_settings(settings)?;
        let tcp = grasp_pose.translation.vector.xy();
        let mount = model.arm_mount().translation.xy();
        let samples = sample_reachability(model, grasp_pose, tcp, mount, settings);
        let reachable_samples = samples.iter().filter(|s| s.1).count();
        let unreachable = GraspingAreaError::Unreachable {
            samples: samples.len(),
            half_size_m: settings.sample_half_size_m,
        };
        if reachable_samples == 0 {
            return Err(unreachable);
        }
        let n_c = (settings.center_search_m / settings.center_step_m).floor() as i64;
        let mut best: Option<(f64, Sector)> = None;
        for ix in -n_c..=n_c {
            for iy in -n_c..=n_c {
                let center = tcp + Vector2::new(ix as f64, iy as f64) * settings.center_step_m;
                if let Some(sector) = best_sector(&samples, center, settings) {
                    if best.as_ref().is_none_or(|(area, _)| sector.area_m2 > *area) {
                        best = Some((sector.area_m2, sector));
                    }
                }
            }
        }
        let Some((_, sector)) = best else {
            return Err(unreachable);
        };
        let r_in = if sector.r_in_m > 0.0 {
            sector.r_in_m + settings.radial_margin_m
        } else {
            0.0
        };
        let r_out = sector.r_out_m - settings.radial_margin_m;
        let half_width = if sector.full_circle {
            std::f64::consts::PI
        } else {
            sector.half_width_rad - settings.bearing_margin_rad
        };
        if r_out <= r_in || half_width <= 0.0 {
            return Err(unreachable);
        }
        Ok(Self {
            center_m: [sector.center.x, sector.center.y],
            inner_radius_m: r_in,
            outer_radius_m: r_out,
            bearing_mid_rad: wrap_angle(sector.bearing_mid_rad),
            half_width_rad: half_width,
            mount_offset_m: [mount.x, mount.y],
            samples: samples.len(),
            reachable_samples,
        })
    }

    /// Mount point of a base pose and its derivative w.r.t. yaw.
    fn mount_point(&self, base: [f64; 3]) -> (Vector2<f64>, Vector2<f64>) {
        let [ox, oy] = self.mount_offset_m;
        let (s, c) = base[2].sin_cos();
        let m = Vector2::new(base[0] + c * ox - s * oy, base[1] + s * ox + c * oy);
        let dm_dyaw = Vector2::new(-s * ox - c * oy, c * ox - s * oy);
        (m, dm_dyaw)
    }

    /// The inequality rows g(x, y, yaw) <= 0 that define A_g (inner radius only when it is
    /// positive, the bearing row only for a proper sector).
    pub fn rows(&self, base: [f64; 3]) -> Vec<AreaRow> {
        let mut out = Vec::with_capacity(3);
        self.rows_into(base, &mut out);
        out
    }

    /// [`Self::rows`] into a reusable buffer (cleared first).
    pub fn rows_into(&self, base: [f64; 3], out: &mut Vec<AreaRow>) {
        out.clear();
        let (m, dm_dyaw) = self.mount_point(base);
        let d = m - Vector2::from(self.center_m);
        let rho = d.norm();
        // At the centre itself rho has no gradient; any unit direction is a valid subgradient.
        let unit = if rho > 0.0 { d / rho } else { Vector2::x() };
        let grad = |g: Vector2<f64>| [g.x, g.y, g.dot(&dm_dyaw)];
        if self.inner_radius_m > 0.0 {
            out.push(AreaRow {
                value_m: self.inner_radius_m - rho,
                gradient: grad(-unit),
            });
        }
        out.push(AreaRow {
            value_m: rho - self.outer_radius_m,
            gradient: grad(unit),
        });
        if self.half_width_rad < std::f64::consts::PI {
            let u = Vector2::new(self.bearing_mid_rad.cos(), self.bearing_mid_rad.sin());
            let ch = self.half_width_rad.cos();
            out.push(AreaRow {
                value_m: rho * ch - d.dot(&u),
                gradient: grad(unit * ch - u),
            });
        }
    }

    pub fn contains(&self, base: [f64; 3]) -> bool {
        self.rows(base).iter().all(|r| r.value_m <= 0.0)
    }
}

fn check_settings(s: &GraspingAreaSettings) -> Result<(), GraspingAreaError> {
    let checks = [
        (
            "sample_half_size_m",
            s.sample_half_size_m,
            s.sample_half_size_m > 0.0 && s.sample_half_size_m <= 5.0,
            "(0, 5]",
        ),
        (
            "sample_step_m",
            s.sample_step_m,
            s.sample_step_m >= 0.005 && s.sample_step_m < s.sample_half_size_m,
            "[0.005, sample_half_size_m)",
        ),
        (
            "center_search_m",
            s.center_search_m,
            s.center_search_m >= 0.0 && s.center_search_m <= s.sample_half_size_m,
            "[0, sample_half_size_m]",
        ),
        (
            "center_step_m",
            s.center_step_m,
            s.center_step_m > 0.0,
            "> 0",
        ),
        (
            "radial_bin_m",
            s.radial_bin_m,
            s.radial_bin_m >= s.sample_step_m,
            ">= sample_step_m",
        ),
        (
            "bearing_bins",
            s.bearing_bins as f64,
            (4..=360).contains(&s.bearing_bins),
            "4 to 360",
        ),
        (
            "radial_margin_m",
            s.radial_margin_m,
            s.radial_margin_m >= 0.0,
            ">= 0",
        ),
        (
            "bearing_margin_rad",
            s.bearing_margin_rad,
            s.bearing_margin_rad >= 0.0,
            ">= 0",
        ),
    ];
    for (field, value, ok, allowed) in checks {
        if !ok || !value.is_finite() {
            return Err(GraspingAreaError::BadSetting {
                field,
                value,
                allowed,
            });
        }
    }
    Ok(())
}

fn wrap_angle(a: f64) -> f64 {
    (a + std::f64::consts::PI).rem_euclid(std::f64::consts::TAU) - std::f64::consts::PI
}

/// Largest-area annulus sector of all-reachable grid points: (inner index, outer index, first
/// bearing index, bearing count).
/// IK reachability of the grasp pose from mount positions on a square grid: (mount, reached).
fn sample_reachability(
    model: &RobotModel,
    grasp_pose: &Isometry3<f64>,
    tcp: Vector2<f64>,
    mount: Vector2<f64>,
    settings: &GraspingAreaSettings,
) -> Vec<(Vector2<f64>, bool)> {
    let n = (settings.sample_half_size_m / settings.sample_step_m).floor() as i64;
    let mut out = Vec::with_capacity(((2 * n + 1) * (2 * n + 1)) as usize);
    let mut seed = [0.0, -1.2, 1.6, -0.4, 1.57, 0.0];
    for ix in -n..=n {
        // Serpentine order keeps consecutive samples adjacent, so the last solution is a good seed.
        let row: Vec<i64> = if ix % 2 == 0 {
            (-n..=n).collect()
        } else {
            (-n..=n).rev().collect()
        };
        for iy in row {
            let m = tcp + Vector2::new(ix as f64, iy as f64) * settings.sample_step_m;
            // Face the grasp pose; the heading does not change reachability (module docs).
            let d = tcp - m;
            let yaw = d.y.atan2(d.x);
            let (s, c) = yaw.sin_cos();
            let base = [
                m.x - (c * mount.x - s * mount.y),
                m.y - (s * mount.x + c * mount.y),
                yaw,
            ];
            let reached = match model.solve_arm_ik(base, grasp_pose, &seed, &settings.ik) {
                Ok(q) => {
                    seed.copy_from_slice(&q.as_slice()[ARM_START..ARM_START + ARM_DOF]);
                    true
                }
                Err(_) => false,
            };
            out.push((m, reached));
        }
    }
    out
}

/// An annulus sector of usable bins around `center`.
struct Sector {
    center: Vector2<f64>,
    r_in_m: f64,
    r_out_m: f64,
    bearing_mid_rad: f64,
    half_width_rad: f64,
    full_circle: bool,
    area_m2: f64,
}

/// Largest annulus sector about `center` whose bins all hold samples and only reachable ones.
fn best_sector(
    samples: &[(Vector2<f64>, bool)],
    center: Vector2<f64>,
    settings: &GraspingAreaSettings,
) -> Option<Sector> {
    let n_r = (settings.sample_half_size_m / settings.radial_bin_m).floor() as usize;
    let n_b = settings.bearing_bins;
    let bin_angle = std::f64::consts::TAU / n_b as f64;
    // Per bin: (samples, reachable samples).
    let mut bins = vec![(0u32, 0u32); n_r * n_b];
    for (m, reached) in samples {
        let d = m - center;
        let r = (d.norm() / settings.radial_bin_m) as usize;
        if r >= n_r {
            continue;
        }
        let b = ((d.y.atan2(d.x).rem_euclid(std::f64::consts::TAU)) / bin_angle) as usize % n_b;
        let bin = &mut bins[r * n_b + b];
        bin.0 += 1;
        bin.1 += *reached as u32;
    }
    let usable = |r: usize, b: usize| {
        let (n, ok) = bins[r * n_b + b];
        n > 0 && ok == n
    };
    let mut best: Option<Sector> = None;
    for i_in in 0..n_r {
        let mut column_ok = vec![true; n_b];
        for i_out in i_in..n_r {
            for (b, ok) in column_ok.iter_mut().enumerate() {
                *ok &= usable(i_out, b);
            }
            let Some((start, width)) = longest_circular_run(&column_ok) else {
                break;
            };
            let (r_in, r_out) = (
                i_in as f64 * settings.radial_bin_m,
                (i_out + 1) as f64 * settings.radial_bin_m,
            );
            let area = 0.5 * (r_out * r_out - r_in * r_in) * width as f64 * bin_angle;
            if best.as_ref().is_none_or(|s| area > s.area_m2) {
                best = Some(Sector {
                    center,
                    r_in_m: r_in,
                    r_out_m: r_out,
                    bearing_mid_rad: (start as f64 + 0.5 * width as f64) * bin_angle,
                    half_width_rad: 0.5 * width as f64 * bin_angle,
                    full_circle: width == n_b,
                    area_m2: area,
                });
            }
        }
    }
    best
}

/// Longest run of `true` in a circular sequence: (start, length), or `None` if all false.
fn longest_circular_run(ok: &[bool]) -> Option<(usize, usize)> {
    let n = ok.len();
    if ok.iter().all(|&b| b) {
        return Some((0, n));
    }
    let mut best: Option<(usize, usize)> = None;
    let mut run = 0;
    // Two laps so runs that wrap around the end are seen whole.
    for k in 0..2 * n {
        if ok[k % n] {
            run += 1;
            if best.is_none_or(|(_, len)| run > len) && run <= n {
                best = Some(((k + 1 - run) % n, run));
            }
        } else {
            run = 0;
        }
    }
    best
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn circular_runs_wrap_around() {
        assert_eq!(
            longest_circular_run(&[true, false, false, true, true]),
            Some((3, 3))
        );
        assert_eq!(
            longest_circular_run(&[false, true, true, false]),
            Some((1, 2))
        );
        assert_eq!(longest_circular_run(&[false, false]), None);
        assert_eq!(longest_circular_run(&[true, true]), Some((0, 2)));
    }
}
