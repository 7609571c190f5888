"""aocs.TimeOptimalAxis and aocs.TimeOptimalSlew: Sidi §7.6, Examples 7.6.1 and 7.6.2,
in the set-up of the Rust tests (crates/aocs-fsw/src/slew/time_optimal.rs and
three_axis.rs): a double integrator ``I phi'' = T``, the command sampled every ``sample``
seconds and held, applied ``delay_samples`` samples after it was computed."""

import math
from collections import deque

import numpy as np
import pytest

import aocs
from quaternions import axis_angle, propagate

COMMAND = math.radians(2.0)
SUB = 20  # fine steps per sample, for the error history


def example(margin=0.0, delay=0.0):
    """Example 7.6.1: I = 600 kg m^2, wn = 0.5 rad/s, zeta = 1, T_max = 0.4 N m."""
    return aocs.TimeOptimalAxis(inertia=600.0, torque_max=0.4, wn=0.5, zeta=1.0, margin=margin, delay=delay)


def simulate(law, sample, delay_samples, torque_gain, end):
    """Fine-grid times, errors e = phi_com - phi and applied torques, and per sample the
    commanded torque and region."""
    phi = rate = 0.0
    pipeline = deque([0.0] * delay_samples)
    h = sample / SUB
    t, e, applied, commands = [], [], [], []
    for k in range(int(math.ceil(end / sample))):
        out = law.step(COMMAND - phi, -rate)
        commands.append((out["torque"], out["region"]))
        pipeline.append(out["torque"])
        u = pipeline.popleft() * torque_gain
        a = u / 600.0
        for j in range(SUB):
            t.append((k * SUB + j) * h)
            e.append(COMMAND - phi)
            applied.append(u)
            phi += rate * h + 0.5 * a * h * h
            rate += a * h
    return np.array(t), np.array(e), np.array(applied), commands


def reversals(t, applied):
    return t[1:][applied[:-1] * applied[1:] < 0.0]


def settling_time(t, e, band):
    return t[np.nonzero(np.abs(e) > band)[0][-1] + 1]


def command_reversals(commands, floor):
    kept = [c for c, _ in commands if abs(c) >= floor * (1 - 1e-12)]
    return sum(1 for a, b in zip(kept, kept[1:]) if a * b < 0.0)


def test_example_7_6_1_sampled_at_10_ms_reverses_at_the_time_optimal_switch():
    t, e, applied, _ = simulate(example(), 0.01, 1, 1.0, 30.0)
    first = reversals(t, applied)[0]
    ideal = math.sqrt(COMMAND * 600.0 / 0.4)  # bang-bang switch time, 7.24 s
    print(f"first reversal {first:.3f} s (book 7.24, ideal {ideal:.3f})")
    assert first == pytest.approx(7.24, rel=0.01)
    crossing = t[np.argmax(e <= 0.0)]
    assert 13.75 <= crossing <= 2.0 * ideal, crossing
    assert -e.min() / COMMAND < 0.015


def test_example_7_6_1_sampled_at_0_2_s_overshoots_10_percent():
    t, e, _, _ = simulate(example(), 0.2, 1, 1.0, 60.0)
    overshoot = -e.min() / COMMAND
    print(f"overshoot at T_sam = 0.2 s: {100 * overshoot:.1f} % (book 10 %)")
    assert overshoot == pytest.approx(0.10, abs=0.015)
    assert settling_time(t, e, 0.02 * COMMAND) < 30.0


def test_example_7_6_2_delay_compensation_removes_the_chatter():
    # T_sam = 0.5 s, no computation delay, the applied torque twice the nominal.
    _, _, _, plain = simulate(example(), 0.5, 0, 2.0, 60.0)
    assert command_reversals(plain, 0.4) >= 4
    t, e, _, compensated = simulate(example(margin=-1.0, delay=0.5), 0.5, 0, 2.0, 60.0)
    regions = [r for _, r in compensated]
    entry = regions.index("delay_compensated")
    entry += regions[entry:].index("linear")
    assert command_reversals(compensated[:entry], 5e-324) == 1
    assert -e.min() / COMMAND < 0.005


def test_regions_and_gains():
    law = example()
    assert (law.k, law.kd) == pytest.approx((600.0 * 0.25, 2.0 * 0.5 * 600.0))  # Eq. 7.6.7
    start = law.step(0.5, 0.0)
    assert (start["region"], start["torque"]) == ("linear", 0.4) and start["unclamped"] > 0.4
    u, de = 0.4 / 600.0, -0.004
    e1 = -de * abs(de) / (2 * u)  # Eq. 7.6.17
    assert law.step(e1 + 1e-4, de)["torque"] == 0.4
    brake = law.step(e1 - 1e-4, de)
    assert (brake["region"], brake["torque"]) == ("bang_bang", -0.4)
    assert brake["switching_error"] == pytest.approx(e1, abs=1e-15)
    held = law.step(math.nan, 0.0)
    assert (held["region"], held["torque"]) == ("held_non_finite", -0.4)


@pytest.mark.parametrize(
    "kwargs, name",
    [
        ({"inertia": 0.0}, "inertia"),
        ({"torque_max": math.nan}, "torque_max"),
        ({"wn": -1.0}, "wn"),
        ({"zeta": 0.0}, "zeta"),
        ({"margin": 1.0}, "margin"),
        ({"delay": -0.1}, "delay"),
    ],
)
def test_bad_parameters_are_named(kwargs, name):
    base = {"inertia": 600.0, "torque_max": 0.4, "wn": 0.5, "zeta": 1.0}
    for cls in (aocs.TimeOptimalAxis, aocs.TimeOptimalSlew):
        with pytest.raises(aocs.ConfigError) as info:
            cls(**{**base, **kwargs})
        assert info.value.parameter == name
    with pytest.raises(aocs.ConfigError, match="torque_max"):
        aocs.TimeOptimalSlew(**{**base, "torque_max": [0.5, 0.0, 0.5]})


def test_three_axis_rest_to_rest_slew_on_a_rigid_body():
    """The Rust test: I = diag(1000, 500, 700), T_max = 0.5 N m per axis, 10 Hz control,
    a rigid body with the gyroscopic term; converged within 1.6 times the slowest axis's
    bang-bang minimum time."""
    inertia, t_max = np.array([1000.0, 500.0, 700.0]), 0.5
    law = aocs.TimeOptimalSlew(inertia=inertia, torque_max=t_max, wn=0.5, zeta=1.0)
    rv = np.array([0.3, -0.2, 0.1])
    target = axis_angle(rv, np.linalg.norm(rv))
    q, w = np.array([0.0, 0.0, 0.0, 1.0]), np.zeros(3)
    e0 = law.rotation_error(q, target)
    assert np.allclose(e0, rv, atol=1e-12)
    slowest = np.max(2.0 * np.sqrt(np.abs(e0) * inertia / t_max))
    dt, done_at = 0.1, None
    for k in range(int(1.6 * slowest / dt) + 1):
        e = law.rotation_error(q, target)
        if np.linalg.norm(e) < 1e-3 * np.linalg.norm(e0) and np.linalg.norm(w) < 1e-5:
            done_at = k * dt
            break
        torque = law.step(e, -w)["torque"]
        assert np.all(np.abs(torque) <= t_max)
        for _ in range(10):
            w = w + (torque - np.cross(w, inertia * w)) / inertia * (dt / 10)
            q = propagate(q, w, dt / 10)
    print(f"converged at {done_at} s, slowest axis bang-bang minimum {slowest:.1f} s")
    assert done_at is not None and done_at < 1.6 * slowest
