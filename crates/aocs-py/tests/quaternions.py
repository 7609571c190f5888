"""Scalar-last quaternion helpers for the tests (Sidi App. A), written independently of
the Rust crates so that the Python-side plants do not reuse the code under test."""

import numpy as np


def axis_angle(axis, angle):
    """Quaternion of a rotation by ``angle`` [rad] about ``axis`` (scalar last)."""
    e = np.asarray(axis, dtype=float)
    e = e / np.linalg.norm(e)
    return np.concatenate([e * np.sin(angle / 2.0), [np.cos(angle / 2.0)]])


def product(a, b):
    """Sidi Eq. A.4.21 ``q'' = a b`` (first ``a``, then ``b``): the matrix form of the
    book, ``q'' = [[b4, b3, -b2, b1], [-b3, b4, b1, b2], [b2, -b1, b4, b3],
    [-b1, -b2, -b3, b4]] a``."""
    b1, b2, b3, b4 = b
    m = np.array([[b4, b3, -b2, b1], [-b3, b4, b1, b2], [b2, -b1, b4, b3], [-b1, -b2, -b3, b4]])
    return m @ np.asarray(a, dtype=float)


def conjugate(q):
    """The inverse rotation."""
    return np.array([-q[0], -q[1], -q[2], q[3]])


def error_angle(q, target):
    """Euler-axis angle [rad] in [0, pi] between two attitudes."""
    qe = product(conjugate(q), target)
    return 2.0 * np.arctan2(np.linalg.norm(qe[:3]), abs(qe[3]))


def propagate(q, w, dt):
    """Exact solution of the kinematics ``dq/dt = 1/2 Omega(w) q`` (Sidi Eq. 4.7.13) for a
    body rate ``w`` [rad/s] held over ``dt`` [s]."""
    wx, wy, wz = w
    omega = np.array([[0.0, wz, -wy, wx], [-wz, 0.0, wx, wy], [wy, -wx, 0.0, wz], [-wx, -wy, -wz, 0.0]])
    rate = np.linalg.norm(w)
    half = 0.5 * rate * dt
    k = 2.0 * np.sin(half) / rate if rate > 0 else dt
    out = np.cos(half) * q + 0.5 * k * omega @ q
    return out / np.linalg.norm(out)
