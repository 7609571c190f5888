//! `/scene`: a `foxglove.SceneUpdate` that shows pointing in Foxglove's 3D panel: the
//! spacecraft's body axes (in the `body` frame that `/tf` places in `inertial`) and the
//! sun and nadir directions (in `inertial`), as arrows from the origin.
//!
//! Every message carries both entities whole, so a panel that seeks to any time shows
//! them; the entities are built once and only their poses change, and [`SceneEncoder`]
//! encodes the body axes, the same in every message but for the timestamp, once.

use foxglove::messages::{ArrowPrimitive, Color, Pose, Quaternion, SceneEntity, SceneUpdate, Timestamp, Vector3};

/// The inertial frame's id (the parent of `/tf`).
pub const INERTIAL: &str = "inertial";
/// The body frame's id (the child of `/tf`).
pub const BODY: &str = "body";

/// The id of the body-axes entity.
const AXES_ID: &str = "body_axes";

/// Length of a body-axis arrow \[m\] (the 3D panel's unit).
const AXIS_LENGTH: f64 = 1.0;
/// Length of the sun and nadir arrows \[m\].
const DIRECTION_LENGTH: f64 = 1.5;

fn colour(r: f64, g: f64, b: f64) -> Option<Color> {
    Some(Color { r, g, b, a: 1.0 })
}

/// The rotation (Hamilton, active) that turns `+x` onto the unit vector along `d`:
/// half-way quaternion `(1 + x·d, x × d)` normalised; a half turn about `z` for `d`
/// along `-x`, and the identity for a zero `d`.
fn x_onto(d: &nalgebra::Vector3<f64>) -> Quaternion {
    let n = d.norm();
    if !(n > 0.0 && n.is_finite()) {
        return Quaternion { x: 0.0, y: 0.0, z: 0.0, w: 1.0 };
    }
    let u = d / n;
    let (w, x, y, z) = (1.0 + u.x, 0.0, -u.z, u.y);
    let norm = (w * w + x * x + y * y + z * z).sqrt();
    if norm < 1e-12 {
        return Quaternion { x: 0.0, y: 0.0, z: 1.0, w: 0.0 };
    }
    Quaternion { x: x / norm, y: y / norm, z: z / norm, w: w / norm }
}

fn arrow(direction: &nalgebra::Vector3<f64>, length: f64, color: Option<Color>) -> ArrowPrimitive {
    ArrowPrimitive {
        pose: Some(Pose { position: Some(Vector3 { x: 0.0, y: 0.0, z: 0.0 }), orientation: Some(x_onto(direction)) }),
        shaft_length: 0.8 * length,
        shaft_diameter: 0.04 * length,
        head_length: 0.2 * length,
        head_diameter: 0.1 * length,
        color,
    }
}

fn entity(id: &str, frame: &str, arrows: Vec<ArrowPrimitive>) -> SceneEntity {
    SceneEntity { frame_id: frame.to_owned(), id: id.to_owned(), frame_locked: true, arrows, ..SceneEntity::default() }
}

/// The two entities, with the body axes in place and the directions along `+x`.
fn build() -> SceneUpdate {
    let axes = vec![
        arrow(&nalgebra::Vector3::x(), AXIS_LENGTH, colour(1.0, 0.0, 0.0)),
        arrow(&nalgebra::Vector3::y(), AXIS_LENGTH, colour(0.0, 0.8, 0.0)),
        arrow(&nalgebra::Vector3::z(), AXIS_LENGTH, colour(0.0, 0.4, 1.0)),
    ];
    let directions = vec![
        arrow(&nalgebra::Vector3::x(), DIRECTION_LENGTH, colour(1.0, 0.8, 0.0)),
        arrow(&nalgebra::Vector3::x(), DIRECTION_LENGTH, colour(0.0, 0.8, 0.8)),
    ];
    SceneUpdate {
        deletions: Vec::new(),
        entities: vec![entity(AXES_ID, BODY, axes), entity("sun_nadir", INERTIAL, directions)],
    }
}

/// Sets `scene` for time `stamp` with the sun direction `sun` and the nadir direction
/// `nadir` (inertial axes, any length).
pub fn update(scene: &mut SceneUpdate, stamp: Timestamp, sun: &nalgebra::Vector3<f64>, nadir: &nalgebra::Vector3<f64>) {
    if scene.entities.len() != 2 {
        *scene = build();
    }
    for e in &mut scene.entities {
        e.timestamp = Some(stamp);
    }
    if let Some(directions) = scene.entities.get_mut(1) {
        for (a, d) in directions.arrows.iter_mut().zip([sun, nadir]) {
            if let Some(pose) = a.pose.as_mut() {
                pose.orientation = Some(x_onto(d));
            }
        }
    }
}

/// Encodes `/scene` payloads into the bytes prost gives for the [`SceneUpdate`], with the
/// body-axes entity's encoding reused while it stays the same but for its timestamp
/// (protobuf field 1, encoded first, so the rest of the entity's bytes stay).
#[derive(Debug, Default)]
pub struct SceneEncoder {
    /// The body-axes entity without its timestamp, and its encoding.
    axes: Option<(SceneEntity, Vec<u8>)>,
}

impl SceneEncoder {
    /// Appends the encoding of `scene` to `buf`.
    pub fn encode(&mut self, scene: &SceneUpdate, buf: &mut Vec<u8>) {
        use prost::encoding::{WireType, encode_key, encode_varint, message};
        message::encode_repeated(1, &scene.deletions, buf);
        for e in &scene.entities {
            let Some(rest) = self.rest_of(e) else {
                message::encode(2, e, buf);
                continue;
            };
            let stamp_len = e.timestamp.as_ref().map_or(0, |t| message::encoded_len(1, t));
            encode_key(2, WireType::LengthDelimited, buf);
            encode_varint((stamp_len + rest.len()) as u64, buf);
            if let Some(t) = &e.timestamp {
                message::encode(1, t, buf);
            }
            buf.extend_from_slice(rest);
        }
    }

    /// For the body-axes entity `e`, its encoding without the timestamp (encoded anew when
    /// it differs from the one before but for the timestamp); `None` for other entities.
    fn rest_of(&mut self, e: &SceneEntity) -> Option<&[u8]> {
        if e.id != AXES_ID {
            return None;
        }
        let same = self.axes.as_mut().is_some_and(|(axes, _)| {
            axes.timestamp = e.timestamp;
            axes == e
        });
        if !same {
            let axes = SceneEntity { timestamp: None, ..e.clone() };
            let bytes = prost::Message::encode_to_vec(&axes);
            self.axes = Some((axes, bytes));
        }
        self.axes.as_ref().map(|(_, bytes)| bytes.as_slice())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn rotate(q: &Quaternion, v: &nalgebra::Vector3<f64>) -> nalgebra::Vector3<f64> {
        let q = nalgebra::UnitQuaternion::from_quaternion(nalgebra::Quaternion::new(q.w, q.x, q.y, q.z));
        q * v
    }

    #[test]
    fn encoding_is_prost_s() {
        let mut encoder = SceneEncoder::default();
        let mut scene = SceneUpdate::default();
        for i in 0..3_u32 {
            let sun = nalgebra::Vector3::new(1.0, f64::from(i), 0.5);
            update(&mut scene, Timestamp::new(i, 999_999 * i), &sun, &nalgebra::Vector3::z());
            if i == 2 {
                scene.entities[0].arrows.pop();
            }
            let mut bytes = Vec::new();
            encoder.encode(&scene, &mut bytes);
            assert_eq!(bytes, prost::Message::encode_to_vec(&scene), "message {i}");
        }
    }

    #[test]
    fn arrows_point_along_their_direction() {
        for d in [
            nalgebra::Vector3::new(0.3, -0.5, 0.8),
            nalgebra::Vector3::new(-1.0, 0.0, 0.0),
            nalgebra::Vector3::new(-1.0, 1e-9, 0.0),
            nalgebra::Vector3::z(),
        ] {
            let turned = rotate(&x_onto(&d), &nalgebra::Vector3::x());
            assert!((turned - d.normalize()).norm() < 1e-8, "{d:?} -> {turned:?}");
        }
    }
}
