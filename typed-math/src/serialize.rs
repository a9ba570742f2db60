//! Serde support (feature `serde`) for the values whose data format is not
//! simply their glam value: angles with an explicit unit, matrices,
//! rotations, orientations and rigid motions.
//!
//! What the data contains is documented at the crate root
//! ("Serialized data").

use core::fmt;

use serde::de::{self, MapAccess, Visitor};
use serde::ser::{SerializeMap, SerializeStruct};
use serde::{Deserialize, Deserializer, Serialize, Serializer};

use crate::{Angle, Orientation, Rigid, Rotation, Vec3};

/// The unit keys and suffixes an angle may be written with.
#[derive(Clone, Copy)]
enum Unit {
    Deg,
    Rad,
    Turn,
}

const UNITS: &[&str] = &["deg", "rad", "turn"];

impl Unit {
    fn parse(s: &str) -> Option<Self> {
        match s {
            "deg" | "degs" | "degrees" | "°" => Some(Self::Deg),
            "rad" | "rads" | "radians" => Some(Self::Rad),
            "turn" | "turns" => Some(Self::Turn),
            _ => None,
        }
    }
    fn angle(self, v: f32) -> Angle {
        match self {
            Self::Deg => Angle::degs(v),
            Self::Rad => Angle::rads(v),
            Self::Turn => Angle::turns(v),
        }
    }
}

impl<'de> Deserialize<'de> for Unit {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        struct UnitVisitor;
        impl Visitor<'_> for UnitVisitor {
            type Value = Unit;
            fn expecting(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
                f.write_str("an angle unit: `deg`, `rad` or `turn`")
            }
            fn visit_str<E: de::Error>(self, s: &str) -> Result<Unit, E> {
                Unit::parse(s).ok_or_else(|| E::unknown_field(s, UNITS))
            }
        }
        d.deserialize_identifier(UnitVisitor)
    }
}

impl Serialize for Angle {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        let mut map = s.serialize_map(Some(1))?;
        map.serialize_entry("rad", &self.as_rads())?;
        map.end()
    }
}

struct AngleVisitor;

impl AngleVisitor {
    fn bare<E: de::Error>(v: impl fmt::Display) -> E {
        E::custom(format_args!(
            "a bare number is not an angle: write the unit, e.g. {{\"deg\": {v}}} or \
             \"{v}deg\" (units: deg, rad, turn)"
        ))
    }
}

impl<'de> Visitor<'de> for AngleVisitor {
    type Value = Angle;
    fn expecting(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(
            "an angle with an explicit unit: {\"deg\": 60}, {\"rad\": 1.05}, {\"turn\": 0.25} \
             or a string such as \"60deg\"",
        )
    }
    fn visit_map<A: MapAccess<'de>>(self, mut map: A) -> Result<Angle, A::Error> {
        let Some(unit) = map.next_key::<Unit>()? else {
            return Err(de::Error::custom(
                "an angle needs one unit key: `deg`, `rad` or `turn`",
            ));
        };
        let value: f32 = map.next_value()?;
        if map.next_key::<Unit>()?.is_some() {
            return Err(de::Error::custom(
                "an angle has exactly one unit key: `deg`, `rad` or `turn`",
            ));
        }
        Ok(unit.angle(value))
    }
    fn visit_str<E: de::Error>(self, s: &str) -> Result<Angle, E> {
        let s = s.trim();
        let split = s
            .find(|c: char| c.is_alphabetic() || c == '°')
            .ok_or_else(|| Self::bare(s))?;
        let (number, unit) = s.split_at(split);
        let unit = Unit::parse(unit.trim()).ok_or_else(|| E::unknown_variant(unit, UNITS))?;
        let value: f32 = number
            .trim()
            .parse()
            .map_err(|_| E::invalid_value(de::Unexpected::Str(s), &self))?;
        Ok(unit.angle(value))
    }
    fn visit_f64<E: de::Error>(self, v: f64) -> Result<Angle, E> {
        Err(Self::bare(v))
    }
    fn visit_i64<E: de::Error>(self, v: i64) -> Result<Angle, E> {
        Err(Self::bare(v))
    }
    fn visit_u64<E: de::Error>(self, v: u64) -> Result<Angle, E> {
        Err(Self::bare(v))
    }
}

/// Deserializes from a one-key map (`deg`, `rad` or `turn`) or, in
/// human-readable formats, a string with a unit suffix; a bare number is an
/// error.
impl<'de> Deserialize<'de> for Angle {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        if d.is_human_readable() {
            d.deserialize_any(AngleVisitor)
        } else {
            d.deserialize_map(AngleVisitor)
        }
    }
}

/// A quaternion read from data: finite and (nearly) unit, or an error. One
/// already unit up to rounding (what serializing writes) is kept bit for
/// bit, so round trips are exact; others are renormalized.
fn unit_quat<E: de::Error>(q: glam::Quat) -> Result<glam::Quat, E> {
    if q.is_finite() && (q.length_squared() - 1.0).abs() <= 1e-6 {
        return Ok(q);
    }
    Rotation::<()>::from_glam(q)
        .map(Rotation::to_glam)
        .ok_or_else(|| E::custom("a rotation must be a finite unit quaternion [x, y, z, w]"))
}

macro_rules! quat_serde {
    ($ty:ident) => {
        impl<F> Serialize for $ty<F> {
            fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
                self.to_glam().serialize(s)
            }
        }
        /// Deserializes a quaternion `[x, y, z, w]`; refused unless finite
        /// and (nearly) unit length.
        impl<'de, F> Deserialize<'de> for $ty<F> {
            fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
                let q = unit_quat(glam::Quat::deserialize(d)?)?;
                Ok($ty(q, core::marker::PhantomData))
            }
        }
    };
}
quat_serde!(Rotation);
quat_serde!(Orientation);

/// The data of a [`Rigid`]: its rotation then translation.
#[derive(Deserialize)]
#[serde(rename = "Rigid", deny_unknown_fields)]
struct RigidData {
    rotation: glam::Quat,
    translation: glam::Vec3,
}

impl<S, D> Serialize for Rigid<S, D> {
    fn serialize<Ser: Serializer>(&self, s: Ser) -> Result<Ser::Ok, Ser::Error> {
        let mut st = s.serialize_struct("Rigid", 2)?;
        st.serialize_field("rotation", &self.rotation().to_glam())?;
        st.serialize_field("translation", &self.translation().to_glam())?;
        st.end()
    }
}
/// Deserializes `{"rotation": [x, y, z, w], "translation": [x, y, z]}`; the
/// rotation must be a finite, (nearly) unit quaternion.
impl<'de, S, D> Deserialize<'de> for Rigid<S, D> {
    fn deserialize<De: Deserializer<'de>>(d: De) -> Result<Self, De::Error> {
        let data = RigidData::deserialize(d)?;
        let rotation = Rotation(unit_quat(data.rotation)?, core::marker::PhantomData);
        Ok(Rigid::new(rotation, Vec3::from_glam(data.translation)))
    }
}
