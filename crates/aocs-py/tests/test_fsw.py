"""aocs.Fsw from Python: mode names, sensor frames from dicts or objects, telecommands,
fault flags, and a closed loop around aocs.Plant."""

import dataclasses
import math

import numpy as np
import pytest

import aocs
from quaternions import axis_angle, error_angle

MODES = {
    "standby", "rate_damping", "sun_acquisition", "sun_pointing", "gyro_calibration", "earth_acquisition",
    "apogee_boost", "spin_up", "spin_delta_v", "despin", "denutation", "geo_earth_acquisition", "wheel_run_up",
    "station_keeping", "normal", "fine_pointing", "slew", "spin_precession", "safe",
}  # fmt: skip


def frame(t, q=(0.0, 0.0, 0.0, 1.0), w=(0.0, 0.0, 0.0), wheels=(0.0,) * 4):
    return {"time": t, "gyro": list(w), "star_tracker": list(q), "wheel_speed": list(wheels)}


@dataclasses.dataclass
class Frame:
    """A user's own sensor-frame type: attributes are read like dict keys."""

    time: float
    gyro: tuple
    star_tracker: tuple
    wheel_speed: tuple = (0.0, 0.0, 0.0, 0.0)
    sun: object = None


def kinds(out):
    return [e["kind"] for e in out.telemetry["events"]]


def test_example_starts_in_rate_damping_and_outputs_have_the_documented_shapes():
    fsw = aocs.Fsw()
    assert fsw.mode == "rate_damping" and fsw.period == pytest.approx(0.1)
    out = fsw.step(frame(0.0, w=(0.01, 0.0, 0.0)))
    c, t = out.commands, out.telemetry
    assert c["wheel_torque"].shape == (4,) and c["wheel_torque"].dtype == np.float64
    assert c["dipole"].shape == (3,) and c["thruster_on_time"].shape == (16,)
    assert c["thruster_branch"] == "primary"
    assert t["attitude"].shape == (4,) and t["wheel_momentum"].shape == (4,)
    assert t["mode"] in MODES and t["law"]["status"] in {"nominal", "saturated", "held_non_finite"}
    # Rate damping opposes the rate: the body torque about X is negative for w_x > 0.
    assert t["torque_command"][0] < 0.0


def test_a_dataclass_frame_gives_the_same_step_as_a_dict():
    a, b = aocs.Fsw(), aocs.Fsw()
    for k in range(5):
        t, w, q = 0.1 * k, (0.01, -0.02, 0.005), axis_angle([0, 0, 1], 0.01 * k)
        x = a.step(frame(t, q, w))
        y = b.step(Frame(time=t, gyro=w, star_tracker=tuple(q)))
        assert np.array_equal(x.commands["wheel_torque"], y.commands["wheel_torque"])
        assert np.array_equal(x.telemetry["attitude"], y.telemetry["attitude"])


def test_telecommands_change_mode_and_are_rejected_with_events():
    fsw = aocs.Fsw()
    out = fsw.step(frame(0.0), [{"go_to_mode": "fine_pointing"}])
    assert fsw.mode == "fine_pointing" == out.telemetry["mode"]
    assert "telecommand_accepted" in kinds(out)
    transition = [k["mode_transition"] for k in kinds(out) if isinstance(k, dict) and "mode_transition" in k]
    assert transition == [{"from": "rate_damping", "to": "fine_pointing", "cause": "telecommand"}]
    out = fsw.step(frame(0.1), [{"go_to_mode": "normal"}])  # not in the example's sequence
    assert {"telecommand_rejected": "mode_not_in_sequence"} in kinds(out)
    assert fsw.mode == "fine_pointing"
    out = fsw.step(frame(0.2), [{"point_at": axis_angle([0, 0, 1], 0.1)}])
    assert np.allclose(out.telemetry["target"], axis_angle([0, 0, 1], 0.1))
    out = fsw.step(frame(0.3), [{"set_wheel_health": {"wheel": 9, "healthy": False}}])
    assert {"telecommand_rejected": "invalid_argument"} in kinds(out)
    # The example spacecraft has no thrusters: no branch to select.
    out = fsw.step(frame(0.4), [{"select_thruster_branch": "redundant"}])
    assert {"telecommand_rejected": "invalid_argument"} in kinds(out)


def test_non_finite_sensor_values_raise_a_fault_flag_not_an_exception():
    fsw = aocs.Fsw()
    fsw.step(frame(0.0))
    out = fsw.step(frame(0.1, w=(math.nan, 0.0, 0.0)))
    assert "non_finite_input" in out.telemetry["faults"] or "gyro_invalid" in out.telemetry["faults"]
    numeric = [v for k, v in out.commands.items() if k != "thruster_branch"]
    assert all(np.all(np.isfinite(v)) for v in numeric)


def second_order_settling(wn, zeta, band=0.02):
    """2 % settling time [s] of the step response error ``e^(-zeta wn t) (cos wd t +
    zeta / sqrt(1 - zeta^2) sin wd t)`` of an underdamped loop."""
    t = np.linspace(0.0, 20.0 / (zeta * wn), 200_001)
    wd = wn * np.sqrt(1.0 - zeta**2)
    e = np.exp(-zeta * wn * t) * (np.cos(wd * t) + zeta / np.sqrt(1.0 - zeta**2) * np.sin(wd * t))
    return t[np.nonzero(np.abs(e) > band)[0][-1] + 1]


def test_fine_pointing_closed_loop_around_aocs_plant_settles_as_its_loop_shape():
    """The example FSW (wn = 0.1 rad/s, zeta = 0.9, I = diag(120, 100, 80)) on aocs.Plant
    with the same four pyramid wheels, perfect gyro and star tracker at 10 Hz: a 5 deg
    step of the target (unsaturated: K alpha = 0.1 N m < 0.2 N m) settles to 2 % at the
    second-order time of that loop shape."""
    cfg = aocs.Fsw.example_config()
    fsw = aocs.Fsw(cfg)
    axes = cfg["wheels"]["set"]["axes"][:4]
    plant = aocs.Plant(
        {
            "inertia_kg_m2": np.diag(cfg["inertia"]),
            "wheels": [{"axis": a, "inertia_kg_m2": 0.05, "max_torque_nm": 0.2} for a in axes],
        }
    )
    alpha0 = np.radians(5.0)
    target = axis_angle([1.0, 0.5, -0.3], alpha0)
    dt, angles = fsw.period, []
    tcs = [{"go_to_mode": "fine_pointing"}, {"point_at": target}]
    for k in range(2000):
        out = fsw.step(frame(k * dt, plant.attitude_q, plant.body_rate, plant.wheel_speed), tcs)
        tcs = []
        assert out.telemetry["law"]["status"] == "nominal"
        plant.step(dt, wheel_torque=out.commands["wheel_torque"])
        angles.append(error_angle(plant.attitude_q, target))
    assert fsw.mode == "fine_pointing"
    angles = np.array(angles)
    measured = (np.nonzero(angles > 0.02 * alpha0)[0][-1] + 1) * dt
    expected = second_order_settling(0.1, 0.9)
    print(f"2 % settling {measured:.1f} s, second-order theory {expected:.1f} s")
    # The 10 Hz sampling and the one-cycle delay are 1 % of 1/wn; the gyroscopic
    # coupling is second order in the rate: 5 % margin.
    assert measured == pytest.approx(expected, rel=0.05)
    assert angles[-1] < 1e-3 * alpha0
