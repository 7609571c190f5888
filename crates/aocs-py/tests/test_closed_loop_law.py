"""A Python-side closed loop: a Python double-integrator plant (``I w' = T``, decoupled
axes, exact quaternion kinematics) driven by ``aocs.QuaternionPd``.

The set-up is the Rust unit test of the law (crates/aocs-fsw/src/laws/quaternion.rs,
``quaternion_law_does_not_unwind_with_the_state_sign_flipped_every_step``): Sidi §7.2.5
inertia ``I = diag(1000, 500, 700)`` kg m^2, ``wn = 1`` rad/s, ``zeta = 1``, the law
sampled at 100 Hz. With ``K_i / I_i = wn^2`` and ``K_di / I_i = 2 zeta wn`` on every
axis, the error stays about one fixed axis and, for a small angle, follows the critically
damped response ``alpha(t) = alpha0 (1 + wn t) exp(-wn t)``. So the 2 % settling time is
``x / wn`` with ``(1 + x) exp(-x) = 0.02``, i.e. ``x = 5.834``, and the integral of the
error angle (Sidi's EULERINT) is ``2 alpha0 / wn``.
"""

import numpy as np
import pytest

import aocs
from quaternions import axis_angle, error_angle, propagate

INERTIA = np.array([1000.0, 500.0, 700.0])
DT = 0.01


def settling_factor(band=0.02):
    """``x`` with ``(1 + x) exp(-x) = band``: 2 % settling time times ``wn`` for zeta = 1."""
    lo, hi = 1.0, 20.0
    for _ in range(200):
        mid = 0.5 * (lo + hi)
        lo, hi = (mid, hi) if (1.0 + mid) * np.exp(-mid) > band else (lo, mid)
    return 0.5 * (lo + hi)


def law(wn, zeta=1.0):
    k, kd = aocs.pd_gains(INERTIA, wn, zeta)
    return aocs.QuaternionPd(k=k, kd=kd, inertia=INERTIA)


def simulate(controller, target, steps, flip=False):
    """The Rust test's loop: torque from the current state, then the kinematics with the
    old rate and the rate with the torque. Returns error angles [rad] after each step and
    the torques [N m]."""
    q, w = np.array([0.0, 0.0, 0.0, 1.0]), np.zeros(3)
    angles, torques = [], []
    for k in range(steps):
        shown = -q if flip and k % 2 == 1 else q
        t = controller.step(shown, target, w)["torque"]
        torques.append(t)
        q = propagate(q, w, DT)
        w = w + t / INERTIA * DT
        angles.append(error_angle(q, target))
    return np.array(angles), np.array(torques)


def settling_time(angles, band):
    """Time [s] after which the error angle stays within ``band`` [rad]."""
    outside = np.nonzero(angles > band)[0]
    return (outside[-1] + 1) * DT if outside.size else 0.0


def test_170_deg_slew_converges_and_does_not_unwind_as_in_the_rust_test():
    target = axis_angle([1.0, 2.0, -0.5], np.radians(170.0))
    angles, plain = simulate(law(1.0), target, 2000)
    _, flipped = simulate(law(1.0), target, 2000, flip=True)
    assert np.max(np.abs(plain - flipped)) < 1e-9
    # The Rust test's bound: converged the short way to 1e-3 rad within 20 s.
    assert angles[-1] < 1e-3, angles[-1]


@pytest.mark.parametrize("wn", [1.0, 2.0])
def test_small_step_settles_at_the_critically_damped_2_percent_time(wn):
    alpha0 = np.radians(8.0)
    target = axis_angle([1.0, -1.0, -1.5], alpha0)
    angles, _ = simulate(law(wn), target, int(20.0 / wn / DT))
    expected = settling_factor() / wn  # 5.834 s at wn = 1
    measured = settling_time(angles, 0.02 * alpha0)
    print(f"wn = {wn}: 2 % settling {measured:.3f} s, critically damped theory {expected:.3f} s")
    # Sampling at 100 Hz delays the loop by about dt/2 (0.5 % of 1/wn): 2 % margin.
    assert measured == pytest.approx(expected, rel=0.02)


def test_error_integral_is_two_alpha0_over_wn():
    # Sidi's figure of merit EULERINT = integral of alpha dt (§7.2.5); for the critically
    # damped response, integral of (1 + wn t) exp(-wn t) dt = 2 / wn.
    alpha0 = np.radians(8.0)
    angles, _ = simulate(law(1.0), axis_angle([1.0, -1.0, -1.5], alpha0), 3000)
    eulerint = np.sum(angles) * DT
    print(f"EULERINT {np.degrees(eulerint):.3f} deg s, theory {np.degrees(2 * alpha0):.3f} deg s")
    assert eulerint == pytest.approx(2.0 * alpha0, rel=0.02)


def test_torque_limit_scales_the_whole_vector():
    k, kd = aocs.pd_gains(INERTIA, 1.0, 1.0)
    limited = aocs.QuaternionPd(k=k, kd=kd, inertia=INERTIA, torque_limit=[5.0, 4.0, 3.0])
    out = limited.step([0, 0, 0, 1], axis_angle([1.0, -2.0, 0.7], 0.3), [0.01, 0.0, 0.0])
    assert out["status"] == "saturated"
    assert np.all(np.abs(out["torque"]) <= np.array([5.0, 4.0, 3.0]) * (1 + 1e-15))
    unit = lambda v: v / np.linalg.norm(v)  # noqa: E731
    assert np.allclose(unit(out["torque"]), unit(out["unsaturated"]), atol=1e-12)
