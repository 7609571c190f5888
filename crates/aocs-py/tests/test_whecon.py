"""aocs.Whecon: Sidi Example 8.3.2 (GEO, I_x = 800, I_z = 1000 kg m^2, h = 20 N m s,
T_dx = 5e-6 N m, phi_ss = 0.05 deg, xi = 0.7) as the Rust tests
(crates/aocs-fsw/src/bias/whecon.rs): the design gains k_x = 0.00427, k_xd = 42.8,
a_psi = 0.888, the closed-loop frequencies 8.48e-5 and 0.0381 rad/s, and the controller
closed around the linear roll/yaw dynamics of Eq. 8.2.1 (bias along -Y_B) reaching the
steady errors of Eqs. 8.3.20-8.3.21."""

import math

import numpy as np
import pytest

import aocs

WO = 7.292e-5  # GEO orbit rate [rad/s]
IX, IZ, H = 800.0, 1000.0, 20.0
VEHICLE = {"roll_inertia": IX, "yaw_inertia": IZ, "momentum_bias": H, "orbit_rate": WO}
SPEC = {"torque_x": 5e-6, "roll_error": math.radians(0.05), "damping": 0.7}


def example():
    return aocs.Whecon.design(**VEHICLE, **SPEC)


def test_example_8_3_2_design():
    w = example()
    print(f"kx {w.kx:.5f}, kxd {w.kxd:.2f}, a_psi {w.a_psi:.4f}, wn {w.natural_frequencies}")
    assert w.kx == pytest.approx(0.00427, rel=5e-3)
    assert w.kxd == pytest.approx(42.8, rel=2e-3)
    assert w.a_psi == pytest.approx(0.888, rel=1e-3)
    low, high = w.natural_frequencies
    assert low == pytest.approx(8.48e-5, rel=0.01) and high == pytest.approx(0.0381, rel=0.01)
    assert w.filter_corner == 0.2


def expm(m):
    """Matrix exponential by scaling and squaring of the Taylor series."""
    squarings = max(0, int(np.ceil(np.log2(max(np.abs(m).sum(axis=1).max(), 1e-300)))) + 1)
    a = m / 2.0**squarings
    out, term = np.eye(len(m)), np.eye(len(m))
    for k in range(1, 20):
        term = term @ a / k
        out = out + term
    for _ in range(squarings):
        out = out @ out
    return out


def discretised(dt):
    """Zero-order-hold form of Eq. 8.2.1 for the state [phi, phi', psi, psi'] and the
    torques [T_x, T_z] held over ``dt``."""
    a = np.zeros((6, 6))
    a[0, 1] = a[2, 3] = 1.0
    a[1, 0], a[1, 3], a[1, 4] = -WO * H / IX, -H / IX, 1.0 / IX
    a[3, 2], a[3, 1], a[3, 5] = -WO * H / IZ, H / IZ, 1.0 / IZ
    e = expm(a * dt)
    return e[:4, :4], e[:4, 4:]


def test_closed_loop_reaches_the_steady_roll_and_yaw_of_the_design():
    w, dt = example(), 1.0
    phi_d, gamma = discretised(dt)
    disturbance = np.array([5e-6, 5e-6])  # T_dx, T_dz [N m]
    x = np.zeros(4)
    for _ in range(int(150_000 / dt)):  # nine time constants of the slow pair
        c = w.step(x[0], dt)
        x = phi_d @ x + gamma @ (disturbance + [c["torque_x"], c["torque_z"]])
    roll, yaw = x[0], x[2]
    expected_roll = 5e-6 / (WO * H + w.kx)  # Eq. 8.3.20
    expected_yaw = (5e-6 + w.a_psi * w.kx * expected_roll) / (WO * H)  # Eq. 8.3.21, sign-corrected
    print(f"steady roll {math.degrees(roll):.4f} deg, yaw {math.degrees(yaw):.3f} deg")
    assert math.degrees(roll) == pytest.approx(0.05, rel=0.01)
    assert yaw == pytest.approx(expected_yaw, rel=0.01)
    assert roll == pytest.approx(expected_roll, rel=0.01)
    assert math.degrees(yaw) < 0.4  # the example's yaw requirement
    assert abs(x[1]) < 1e-9 and abs(x[3]) < 1e-9


def test_controller_realises_the_filtered_law_and_the_yaw_coupling():
    w = example()
    first = w.step(1e-3, 0.5)
    assert first["torque_x"] == pytest.approx(-w.kx * 1e-3, abs=1e-15)
    for _ in range(400):
        out = w.step(1e-3, 0.5)
    assert out["torque_x"] == pytest.approx(-w.kx * 1e-3, abs=1e-12)
    assert out["torque_z"] == pytest.approx(-w.a_psi * out["torque_x"], abs=1e-18)
    held = w.step(math.inf, 0.5)
    assert held["status"] == "rejected" and held["torque_x"] == out["torque_x"]


def test_gains_constructor_and_bad_values():
    w = aocs.Whecon(kx=4.27e-3, kxd=42.8, a_psi=0.888)
    assert w.natural_frequencies is None and w.kxd == 42.8
    for name, bad in [("kx", math.nan), ("kxd", 0.0), ("a_psi", -0.888), ("filter_corner", 0.0)]:
        with pytest.raises(aocs.ConfigError) as info:
            aocs.Whecon(**{"kx": 4.27e-3, "kxd": 42.8, "a_psi": 0.888, name: bad})
        assert info.value.parameter == name
    # A roll requirement so loose that k_x = T_dx/phi_ss - w_o h < 0, a damping above 1,
    # and a bias too small for the nutation frequency to exceed the orbit rate.
    for change, name in [
        ({"roll_error": 1.0}, "roll_error"),
        ({"damping": 1.5}, "damping"),
        ({"momentum_bias": 1e-3}, "momentum_bias"),
        ({"roll_inertia": -1.0}, "roll_inertia"),
    ]:
        with pytest.raises(aocs.ConfigError) as info:
            aocs.Whecon.design(**{**VEHICLE, **SPEC, **change})
        assert info.value.parameter == name
