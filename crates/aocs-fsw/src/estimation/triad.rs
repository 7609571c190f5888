//! Deterministic two-vector attitude fix (TRIAD), for acquisition.

use crate::Vector3;
use crate::attitude::{Dcm, Quaternion};

/// Attitude from two non-parallel directions known in both frames (TRIAD, Black 1964;
/// the two-vector method of Sidi App. B's sensor discussions).
///
/// `body1`, `body2` are the measured directions in body axes and `ref1`, `ref2` the
/// same directions in the reference frame; the first pair is trusted more (it is
/// matched exactly). Returns the quaternion reference -> body, or `None` when either
/// pair is parallel, zero or not finite.
pub fn triad(body1: &Vector3, body2: &Vector3, ref1: &Vector3, ref2: &Vector3) -> Option<Quaternion> {
    let mb = triad_frame(body1, body2)?;
    let mr = triad_frame(ref1, ref2)?;
    Some(Dcm(mb * mr.transpose()).to_quaternion())
}

/// The orthonormal triad `[t1 t2 t3]` (as columns) built from `v1` and `v2`.
fn triad_frame(v1: &Vector3, v2: &Vector3) -> Option<crate::Matrix3> {
    let t1 = v1.try_normalize(1e-12)?;
    let t2 = t1.cross(v2).try_normalize(1e-9)?;
    let t3 = t1.cross(&t2);
    let m = crate::Matrix3::from_columns(&[t1, t2, t3]);
    m.iter().all(|x| x.is_finite()).then_some(m)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::attitude::EulerAngles;
    use crate::attitude::EulerSequence;

    #[test]
    fn triad_recovers_the_attitude_from_noiseless_vectors() {
        let q = EulerAngles::new(0.3, -1.1, 2.5).dcm(EulerSequence::S321).to_quaternion();
        let (r1, r2) = (Vector3::new(1.0, 2.0, -0.5).normalize(), Vector3::new(-0.3, 0.1, 0.9).normalize());
        let (b1, b2) = (q.ref_to_body(&r1), q.ref_to_body(&r2));
        let est = triad(&b1, &b2, &r1, &r2).unwrap();
        assert!(est.error_to(&q).angle() < 1e-12);
    }

    #[test]
    fn triad_refuses_parallel_or_invalid_vectors() {
        let v = Vector3::new(1.0, 0.0, 0.0);
        assert!(triad(&v, &(v * 2.0), &v, &Vector3::y()).is_none());
        assert!(triad(&Vector3::zeros(), &Vector3::y(), &v, &Vector3::y()).is_none());
        assert!(triad(&Vector3::new(f64::NAN, 0.0, 0.0), &Vector3::y(), &v, &Vector3::y()).is_none());
    }
}
