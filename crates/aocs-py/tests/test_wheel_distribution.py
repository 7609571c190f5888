"""aocs.WheelDistribution: Sidi §7.3.4 as the Rust tests
(crates/aocs-fsw/src/actuation/wheels/tests.rs): the Eq. 7.3.26 distribution matrix of
the four skewed wheels of Fig. 7.3.5 (beta = 30 deg), the sign convention (the wheel
command is minus the distributed torque), failures, saturation and the null space."""

import math

import numpy as np
import pytest

import aocs

BETA = math.radians(30.0)
S, C = math.sin(BETA), math.cos(BETA)


def pyramid(max_torque=1e6, saturation="scale_vector"):
    return aocs.WheelDistribution.pyramid(beta=BETA, max_torque=max_torque, saturation=saturation)


def test_eq_7_3_26_distribution_matrix():
    d = pyramid()
    # Eq. 7.3.26 maps the normalised torques (Tx/cb, Ty/cb, Tz/sb) to the wheel torques.
    book = [[0.5, 0.0, 0.25], [0.0, 0.5, 0.25], [-0.5, 0.0, 0.25], [0.0, -0.5, 0.25]]
    assert d.distribution.shape == (4, 3)
    assert np.allclose(d.distribution @ np.diag([C, C, S]), book, atol=1e-12)
    assert np.allclose(d.axes, [[C, 0, S], [0, C, S], [-C, 0, S], [0, -C, S]], atol=1e-15)


def test_wheel_command_is_minus_the_distributed_torque():
    # Three wheels on the body axes: the body torque comes from the wheels' reaction.
    d = aocs.WheelDistribution(axes=np.eye(3), max_torque=1.0)
    out = d.step([0.1, -0.2, 0.3])
    assert list(out["momentum_rate"]) == [-0.1, 0.2, -0.3]
    p = pyramid()
    cmd = p.step([1.0, 0.0, 0.0])["momentum_rate"]
    assert cmd[0] < 0.0 and cmd[2] > 0.0
    assert np.allclose(p.body_torque(cmd), [1.0, 0.0, 0.0], atol=1e-12)


def test_three_non_coplanar_wheels_use_the_true_inverse():
    axes = np.array([[1.0, 0.0, 0.0], [1.0, 1.0, 0.0], [0.0, 0.3, 1.0]])
    d = aocs.WheelDistribution(axes=axes, max_torque=10.0)
    t = np.array([0.2, -0.1, 0.05])
    cmd = d.step(t)["momentum_rate"]
    assert np.allclose(d.body_torque(cmd), t, atol=1e-12)
    unit = axes / np.linalg.norm(axes, axis=1)[:, None]
    assert abs(-(unit @ t)[1] - cmd[1]) > 1e-3  # the transpose would be wrong here


def test_every_three_of_four_reproduce_the_torque():
    t = np.array([0.3, -0.2, 0.1])
    for failed in range(4):
        d = pyramid()
        d.set_failed(failed)
        cmd = d.step(t)["momentum_rate"]
        assert cmd[failed] == 0.0 and d.failed[failed]
        assert np.allclose(d.body_torque(cmd), t, atol=1e-12), failed
    d = pyramid()
    cmd = d.step([0.0, 0.0, 1.0])["momentum_rate"]
    assert np.allclose(cmd, -0.25 / S, atol=1e-12)  # Eq. 7.3.26's last column


def test_too_few_wheels_left_is_rejected_and_keeps_the_state():
    d = pyramid()
    d.set_failed(0)
    with pytest.raises(aocs.ConfigError) as info:
        d.set_failed(2)  # leaves wheels 2 and 4, which cannot torque about X_B
    assert info.value.parameter == "axes"
    assert d.failed == [True, False, False, False]
    with pytest.raises(aocs.ConfigError, match="index"):
        d.set_failed(4)
    d.set_failed(0, failed=False)
    assert d.failed == [False] * 4


def test_scaling_keeps_the_direction_and_clipping_does_not():
    t = np.array([1.0, 0.2, 0.1])
    scaled, clipped = pyramid(0.5), pyramid(0.5, "clip_each")
    assert clipped.saturation == "clip_each"
    a, b = scaled.step(t), clipped.step(t)
    assert a["saturated"] and b["saturated"]
    ta, tb = scaled.body_torque(a["momentum_rate"]), clipped.body_torque(b["momentum_rate"])
    unit = lambda v: v / np.linalg.norm(v)  # noqa: E731
    assert np.linalg.norm(np.cross(unit(ta), unit(t))) < 1e-12
    assert np.max(np.abs(a["momentum_rate"])) == pytest.approx(0.5, abs=1e-15)
    assert np.linalg.norm(np.cross(unit(tb), unit(t))) > 1e-3
    assert np.all(np.abs(scaled.null_space_component(a["momentum_rate"])) < 1e-15)
    assert np.any(np.abs(clipped.null_space_component(b["momentum_rate"])) > 1e-3)


def test_null_projector_and_null_space_rate():
    d = pyramid()
    n = np.array([1.0, -1.0, 1.0, -1.0])
    assert np.allclose(d.null_projector, np.outer(n, n) / 4.0, atol=1e-12)
    # A null-space momentum rate changes no body torque.
    out = d.step([0.0, 0.0, 0.0], null_space_rate=0.01 * n)
    assert np.allclose(out["momentum_rate"], 0.01 * n) and np.allclose(d.body_torque(out["momentum_rate"]), 0.0)
    assert np.allclose(d.body_momentum([1.0, 0.0, 1.0, 0.0]), [0.0, 0.0, 2 * S])


def test_non_finite_input_holds_the_last_command():
    d = pyramid()
    good = d.step([0.1, 0.2, 0.3])
    bad = d.step([math.nan, 0.0, 0.0])
    assert bad["input_invalid"] and np.array_equal(bad["momentum_rate"], good["momentum_rate"])


def test_bad_configurations_are_named():
    def name_of(**kwargs):
        with pytest.raises(aocs.ConfigError) as info:
            aocs.WheelDistribution(**kwargs)
        return info.value.parameter

    assert name_of(axes=[[1, 0, 0], [0, 1, 0]], max_torque=1.0) == "axes"  # too few
    assert name_of(axes=[[1, 0, 0]] * 7, max_torque=1.0) == "axes"  # beyond the capacity of 6
    assert name_of(axes=[[1, 0, 0], [0, 1, 0], [1, 1, 0]], max_torque=1.0) == "axes"  # coplanar
    assert name_of(axes=[[1, 0, 0], [0, 1, 0], [0, 0, 0]], max_torque=1.0) == "axes"  # zero axis
    assert name_of(axes=np.eye(3), max_torque=[1.0, -1.0, 1.0]) == "max_torque"
    assert name_of(axes=np.eye(3), max_torque=math.nan) == "max_torque"
    assert name_of(axes=np.eye(3), max_torque=1.0, saturation="clip") == "saturation"
    with pytest.raises(ValueError, match="max_torque"):
        aocs.WheelDistribution(axes=np.eye(3), max_torque=[1.0, 1.0])
    with pytest.raises(ValueError, match=r"axes\[1\]"):
        aocs.WheelDistribution(axes=[[1, 0, 0], [0, 1], [0, 0, 1]], max_torque=1.0)
    with pytest.raises(ValueError, match="null_space_rate"):
        pyramid().step([0, 0, 0], null_space_rate=[0.0, 0.0])
