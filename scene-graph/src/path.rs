//! A smooth path through points, walked by distance, with poses that face
//! along it.

use typed_math::{CatmullRom, Dir3, Orientation, Point3, Rigid, Vec3};

use crate::AnimationError;

/// The most points a path holds, so that its arc-length table (a few
/// dozen floats a segment) stays bounded.
pub const MAX_PATH_POINTS: usize = 1 << 16;

/// Samples per segment of the arc-length table: enough that a walk at
/// constant speed along a car-sized curve is visibly constant.
const SAMPLES: usize = 32;

/// A Catmull–Rom spline through points of frame `P`, open or closed,
/// parametrised by distance along it, so that a node can follow it at a
/// given speed with its forward axis (-z) along the tangent.
///
/// ```
/// use scene_graph::SplinePath;
/// use typed_math::{frame, Dir3, Point3, Rigid, Vec3, World};
/// frame!(pub struct Car;);
///
/// let square = [(-5.0, -5.0), (5.0, -5.0), (5.0, 5.0), (-5.0, 5.0)]
///     .map(|(x, z)| Point3::<World>::new(x, 0.0, z));
/// let path = SplinePath::closed(&square)?;
/// assert!(path.length() > 40.0 && path.length() < 45.0); // it bulges past the square's corners
/// let pose: Rigid<Car, World> = path.pose_at(0.0, Dir3::Y)?;
/// // At the first point, facing along the path (its forward axis -z on the tangent).
/// assert!((pose * Point3::<Car>::ORIGIN).abs_diff_eq(square[0], 1e-5));
/// let forward = pose * Vec3::<Car>::new(0.0, 0.0, -1.0);
/// assert!(forward.abs_diff_eq(path.direction_at(0.0)?.to_vec(), 1e-5));
/// // Closed: one lap further is the same place.
/// let lap = path.point_at(path.length())?;
/// assert!(lap.abs_diff_eq(square[0], 1e-3));
/// # Ok::<(), scene_graph::AnimationError>(())
/// ```
#[derive(Clone, PartialEq)]
pub struct SplinePath<P> {
    points: Vec<Point3<P>>,
    closed: bool,
    /// Cumulative length at each of the `SAMPLES` steps of every segment,
    /// starting with 0: `segments * SAMPLES + 1` entries.
    lengths: Vec<f32>,
}

impl<P: typed_math::Frame> core::fmt::Debug for SplinePath<P> {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        f.debug_struct("SplinePath")
            .field("points", &self.points)
            .field("closed", &self.closed)
            .field("length", &self.length())
            .finish()
    }
}

impl<P> SplinePath<P> {
    /// An open path from the first point to the last (at least one point;
    /// reflected neighbours at the ends). Walking past either end clamps.
    pub fn open(points: &[Point3<P>]) -> Result<Self, AnimationError> {
        Self::build(points, false)
    }

    /// A closed loop through the points and back to the first (at least
    /// one point). Distances wrap around.
    pub fn closed(points: &[Point3<P>]) -> Result<Self, AnimationError> {
        Self::build(points, true)
    }

    fn build(points: &[Point3<P>], closed: bool) -> Result<Self, AnimationError> {
        if points.is_empty() {
            return Err(AnimationError::Empty { what: "path" });
        }
        if points.len() > MAX_PATH_POINTS {
            return Err(AnimationError::TooLong {
                what: "path points",
                len: points.len(),
                limit: MAX_PATH_POINTS,
            });
        }
        if let Some(index) = points.iter().position(|p| !p.is_finite()) {
            return Err(AnimationError::NotFiniteValue {
                what: "path point",
                index,
            });
        }
        let mut path = Self {
            points: points.to_vec(),
            closed,
            lengths: Vec::new(),
        };
        let segments = path.segment_count();
        let mut lengths = Vec::with_capacity(segments * SAMPLES + 1);
        lengths.push(0.0);
        let mut total = 0.0;
        for s in 0..segments {
            let seg = path.segment(s);
            let mut previous = seg.eval(0.0);
            for k in 1..=SAMPLES {
                let p = seg.eval(k as f32 / SAMPLES as f32);
                total += (p - previous).length();
                lengths.push(total);
                previous = p;
            }
        }
        if !total.is_finite() {
            return Err(AnimationError::NotFiniteValue {
                what: "path length of point",
                index: 0,
            });
        }
        path.lengths = lengths;
        Ok(path)
    }

    /// Whether the path loops back to its first point.
    pub fn is_closed(&self) -> bool {
        self.closed
    }

    /// The points the path passes through.
    pub fn points(&self) -> &[Point3<P>] {
        &self.points
    }

    fn segment_count(&self) -> usize {
        let n = self.points.len();
        if self.closed { n } else { n - 1 }
    }

    /// Segment `i` (from point `i` to the next).
    fn segment(&self, i: usize) -> CatmullRom<Point3<P>> {
        let pts = &self.points;
        let n = pts.len();
        if self.closed {
            let at = |k: usize| pts[k % n];
            return CatmullRom::new(at(i + n - 1), at(i), at(i + 1), at(i + 2));
        }
        let p1 = pts[i];
        let p2 = pts[(i + 1).min(n - 1)];
        let p0 = if i == 0 { p1 + (p1 - p2) } else { pts[i - 1] };
        let p3 = match pts.get(i + 2) {
            Some(&p) => p,
            None => p2 + (p2 - p1),
        };
        CatmullRom::new(p0, p1, p2, p3)
    }

    /// The total length (the length of one lap when closed).
    pub fn length(&self) -> f32 {
        self.lengths[self.lengths.len() - 1]
    }

    /// The segment and its parameter at `distance` (wrapped or clamped).
    fn locate(&self, distance: f32) -> Result<(CatmullRom<Point3<P>>, f32), AnimationError> {
        if !distance.is_finite() {
            return Err(AnimationError::NotFiniteSample { at: distance });
        }
        let total = self.length();
        if self.segment_count() == 0 || total <= 0.0 {
            return Ok((self.segment(0), 0.0));
        }
        let d = if self.closed {
            distance.rem_euclid(total)
        } else {
            distance.clamp(0.0, total)
        };
        // The table step containing `d`, then linear within the step.
        let k = self
            .lengths
            .partition_point(|&l| l <= d)
            .clamp(1, self.lengths.len() - 1);
        let (l0, l1) = (self.lengths[k - 1], self.lengths[k]);
        let within = if l1 > l0 { (d - l0) / (l1 - l0) } else { 0.0 };
        let step = (k - 1) as f32 + within.clamp(0.0, 1.0);
        let segment = ((k - 1) / SAMPLES).min(self.segment_count() - 1);
        let t = step / SAMPLES as f32 - segment as f32;
        Ok((self.segment(segment), t.clamp(0.0, 1.0)))
    }

    /// The point at `distance` along the path.
    pub fn point_at(&self, distance: f32) -> Result<Point3<P>, AnimationError> {
        let (seg, t) = self.locate(distance)?;
        Ok(seg.eval(t))
    }

    /// The direction of travel at `distance`; an error where the path has
    /// none (repeated points).
    pub fn direction_at(&self, distance: f32) -> Result<Dir3<P>, AnimationError> {
        let (seg, t) = self.locate(distance)?;
        let tangent: Vec3<P> = seg.tangent(t);
        tangent
            .normalize()
            .ok_or(AnimationError::NoTangent { distance })
    }

    /// How fast the direction of travel turns about `up` at `distance`, in
    /// radians per unit of distance (positive: turning counter-clockwise
    /// seen from above `up`): the curvature that steering follows.
    pub fn turn_rate_at(&self, distance: f32, up: Dir3<P>) -> Result<f32, AnimationError> {
        let h = (self.length() * 1e-3).max(1e-4);
        let a = self.direction_at(distance - h)?.to_vec();
        let b = self.direction_at(distance + h)?.to_vec();
        let turn = a.cross(b).dot(up.to_vec()).atan2(a.dot(b));
        Ok(turn / (2.0 * h))
    }

    /// The pose at `distance`: a frame `C` whose origin is on the path and
    /// whose forward axis (-z) is along it, with +y as close to `up` as
    /// possible.
    pub fn pose_at<C>(&self, distance: f32, up: Dir3<P>) -> Result<Rigid<C, P>, AnimationError> {
        let position = self.point_at(distance)?;
        let forward = self.direction_at(distance)?;
        let orientation =
            Orientation::looking(forward, up).ok_or(AnimationError::NoTangent { distance })?;
        Ok(Rigid::from_pose(position, orientation))
    }
}
