//! Interactive cameras for the viewer, in typed math: an orbit camera
//! (a [`Spherical`] offset around a target point) and a first-person
//! camera (a position with yaw and pitch [`Angle`]s). No bare-`f32`
//! angles: rotation input is given as angles, motion as world distances.
//!
//! ```
//! use examples::camera::{FlyCamera, OrbitCamera};
//! use typed_math::{degs, Point3};
//!
//! let mut orbit = OrbitCamera::looking_at(Point3::new(0.0, 2.0, 6.0), Point3::new(0.0, 0.5, 0.0)).unwrap();
//! orbit.rotate(degs(30.0), degs(-10.0));
//! orbit.zoom(0.5);
//! let fly = FlyCamera::from(orbit);
//! assert!(fly.eye().distance(orbit.eye()) < 1e-5);
//! assert!(orbit.view().is_some() && fly.view().is_some());
//! ```

use typed_math::{Angle, Mat4, Point3, Spherical, Vec3, View, World, degs};

/// How far the cameras may pitch up or down: short of the poles, where
/// `look_at` with +y up is undefined.
pub const MAX_PITCH: Angle = degs(89.0);
/// The orbit camera's closest and farthest distances from its target.
pub const ORBIT_DISTANCE: (f32, f32) = (0.3, 80.0);

/// A camera orbiting `target`: the eye is at `target + offset`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct OrbitCamera {
    /// The point looked at and orbited around.
    pub target: Point3<World>,
    /// From the target to the eye: distance, azimuth, elevation.
    pub offset: Spherical<World>,
}

impl OrbitCamera {
    /// The orbit camera at `eye` looking at `target`; `None` if they are
    /// the same point or the view is vertical.
    pub fn looking_at(eye: Point3<World>, target: Point3<World>) -> Option<Self> {
        let camera = Self {
            target,
            offset: (eye - target).to_spherical(),
        };
        camera.view().map(|_| camera.clamped())
    }

    fn clamped(mut self) -> Self {
        let (lo, hi) = ORBIT_DISTANCE;
        self.offset = Spherical::new(
            self.offset.r().clamp(lo, hi),
            self.offset.az().wrap_signed(),
            self.offset.el().clamp(-MAX_PITCH, MAX_PITCH),
        );
        self
    }

    /// The eye position.
    pub fn eye(&self) -> Point3<World> {
        self.target + self.offset.to_cartesian()
    }

    /// Turns the eye around the target: `azimuth` about +y, `elevation`
    /// up (clamped short of the poles).
    pub fn rotate(&mut self, azimuth: Angle, elevation: Angle) {
        let o = self.offset;
        self.offset = Spherical::new(o.r(), o.az() + azimuth, o.el() + elevation);
        *self = self.clamped();
    }

    /// Multiplies the distance to the target by `factor` (< 1 moves in),
    /// within [`ORBIT_DISTANCE`].
    pub fn zoom(&mut self, factor: f32) {
        if factor.is_finite() && factor > 0.0 {
            let o = self.offset;
            self.offset = Spherical::new(o.r() * factor, o.az(), o.el());
            *self = self.clamped();
        }
    }

    /// Moves the target (and the eye with it) by `right` and `up` world
    /// units in the camera's screen plane.
    pub fn pan(&mut self, right: f32, up: f32) {
        let (r, u) = screen_axes(-self.offset.to_cartesian());
        self.target += r * right + u * up;
    }

    /// The world → view transform; `None` only for non-finite state.
    pub fn view(&self) -> Option<Mat4<World, View>> {
        Mat4::look_at(self.eye(), self.target, Vec3::Y)
    }
}

/// A first-person camera: a position and the direction it faces.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct FlyCamera {
    /// Where the camera is.
    pub position: Point3<World>,
    /// Heading about +y, from +z toward +x (as [`Spherical`]'s azimuth).
    pub yaw: Angle,
    /// Up (+) or down (−) from the horizon, within ±[`MAX_PITCH`].
    pub pitch: Angle,
}

impl FlyCamera {
    /// The unit direction the camera looks along.
    pub fn forward(&self) -> Vec3<World> {
        Spherical::unit(self.yaw, self.pitch).to_cartesian()
    }

    /// The eye position.
    pub fn eye(&self) -> Point3<World> {
        self.position
    }

    /// Turns the camera: `yaw` to the left (about +y), `pitch` up.
    pub fn look(&mut self, yaw: Angle, pitch: Angle) {
        self.yaw = (self.yaw + yaw).wrap_signed();
        self.pitch = (self.pitch + pitch).clamp(-MAX_PITCH, MAX_PITCH);
    }

    /// Moves `forward` along the horizontal heading, `right` sideways and
    /// `up` along +y, in world units.
    pub fn walk(&mut self, forward: f32, right: f32, up: f32) {
        let ahead = Spherical::<World>::unit(self.yaw, Angle::ZERO).to_cartesian();
        let (r, _) = screen_axes(ahead);
        self.position += ahead * forward + r * right + Vec3::Y * up;
    }

    /// The world → view transform; `None` only for non-finite state.
    pub fn view(&self) -> Option<Mat4<World, View>> {
        Mat4::look_at(self.position, self.position + self.forward(), Vec3::Y)
    }
}

/// The first-person camera at the orbit camera's eye, facing its target.
impl From<OrbitCamera> for FlyCamera {
    fn from(o: OrbitCamera) -> Self {
        let ahead = (-o.offset.to_cartesian()).to_spherical();
        Self {
            position: o.eye(),
            yaw: ahead.az(),
            pitch: ahead.el().clamp(-MAX_PITCH, MAX_PITCH),
        }
    }
}

impl OrbitCamera {
    /// The orbit camera at `fly`'s eye, orbiting the point `distance` ahead
    /// of it.
    pub fn from_fly(fly: FlyCamera, distance: f32) -> Self {
        let (lo, hi) = ORBIT_DISTANCE;
        let distance = if distance.is_finite() {
            distance.clamp(lo, hi)
        } else {
            lo
        };
        let target = fly.position + fly.forward() * distance;
        Self {
            target,
            offset: Spherical::new(distance, fly.yaw + Angle::STRAIGHT, -fly.pitch),
        }
        .clamped()
    }
}

/// Right and up unit vectors of a camera looking along `forward` (not
/// vertical) with +y up.
fn screen_axes(forward: Vec3<World>) -> (Vec3<World>, Vec3<World>) {
    let right = forward
        .cross(Vec3::Y)
        .normalize()
        .map_or(Vec3::X, |d| d.to_vec());
    let up = right
        .cross(forward)
        .normalize()
        .map_or(Vec3::Y, |d| d.to_vec());
    (right, up)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn close(a: Point3<World>, b: Point3<World>) -> bool {
        a.distance(b) < 1e-4
    }

    #[test]
    fn orbit_keeps_distance_and_target() {
        let mut c = OrbitCamera::looking_at(Point3::new(0.0, 0.0, 5.0), Point3::ORIGIN).unwrap();
        c.rotate(degs(90.0), Angle::ZERO);
        assert!(close(c.eye(), Point3::new(5.0, 0.0, 0.0)), "{:?}", c.eye());
        c.rotate(Angle::ZERO, degs(200.0));
        assert!((c.offset.el() - MAX_PITCH).abs() < degs(1e-3));
        assert!((c.eye().distance(c.target) - 5.0).abs() < 1e-4);
        assert!(c.view().is_some(), "clamped short of the pole");
    }

    #[test]
    fn zoom_is_clamped_and_ignores_bad_factors() {
        let mut c = OrbitCamera::looking_at(Point3::new(0.0, 0.0, 5.0), Point3::ORIGIN).unwrap();
        c.zoom(0.5);
        assert!((c.offset.r() - 2.5).abs() < 1e-5);
        c.zoom(1e-6);
        assert_eq!(c.offset.r(), ORBIT_DISTANCE.0);
        c.zoom(f32::NAN);
        c.zoom(-1.0);
        assert_eq!(c.offset.r(), ORBIT_DISTANCE.0);
    }

    #[test]
    fn pan_moves_in_the_screen_plane() {
        let mut c = OrbitCamera::looking_at(Point3::new(0.0, 0.0, 5.0), Point3::ORIGIN).unwrap();
        c.pan(1.0, 2.0);
        assert!(
            close(c.target, Point3::new(1.0, 2.0, 0.0)),
            "{:?}",
            c.target
        );
        assert!(close(c.eye(), Point3::new(1.0, 2.0, 5.0)));
    }

    #[test]
    fn fly_walks_along_heading_and_switches_back() {
        // Looking down -z (yaw 180°): forward is -z, right is +x.
        let mut f = FlyCamera {
            position: Point3::ORIGIN,
            yaw: degs(180.0),
            pitch: Angle::ZERO,
        };
        f.walk(2.0, 1.0, 0.5);
        assert!(
            close(f.position, Point3::new(1.0, 0.5, -2.0)),
            "{:?}",
            f.position
        );
        f.look(Angle::ZERO, degs(-120.0));
        assert_eq!(f.pitch, -MAX_PITCH);
        let o = OrbitCamera::from_fly(f, 3.0);
        assert!(
            close(o.eye(), f.position),
            "{:?} vs {:?}",
            o.eye(),
            f.position
        );
        let back = FlyCamera::from(o);
        assert!(close(back.position, f.position));
        assert!((back.yaw - f.yaw).wrap_signed().abs() < degs(1e-2));
        assert!((back.pitch - f.pitch).abs() < degs(1e-2));
    }
}
