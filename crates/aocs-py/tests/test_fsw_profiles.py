"""aocs.Fsw takes the mode profiles of the scenario files: the attitude law, the attitude
and rate source, the actuation and the thruster modulation of each mode, in the serde
form of the Rust ``ModeProfile``; a choice the spacecraft cannot fly is refused."""

import numpy as np
import pytest

import aocs
from quaternions import axis_angle

FINE_POINTING = 15  # ModeId discriminant, the index into sequence.rules


def hold(profile, steps=50):
    """The example spacecraft in fine pointing, 0.01 rad off its target about X, flying
    ``profile``; returns the last telemetry."""
    config = aocs.Fsw.example_config()
    config["sequence"]["rules"][FINE_POINTING]["profile"] = profile
    fsw = aocs.Fsw(config)
    q = axis_angle([1.0, 0.0, 0.0], 0.01)
    out = None
    for k in range(steps):
        frame = {"time": 0.1 * k, "gyro": [0.0, 0.0, 0.0], "star_tracker": list(q), "wheel_speed": [0.0] * 4}
        out = fsw.step(frame, [{"go_to_mode": "fine_pointing"}] if k == 0 else [])
    return out.telemetry


@pytest.mark.parametrize(
    "law",
    ["quaternion", {"euler_angle": "S321"}, "dcm", "euler_axis", "pid"],
)
@pytest.mark.parametrize("source", ["mekf", "gyroless", "direct"])
def test_every_law_and_source_pushes_back_against_the_error(law, source):
    t = hold({"law": law, "source": source, "actuation": "wheels", "thrusters": "pwpf"})
    assert t["mode"] == "fine_pointing"
    assert t["profile"]["law"] == law and t["profile"]["source"] == source
    # Body 0.01 rad about +X from the target (the identity): the law torques about -X.
    assert t["torque_command"][0] < 0.0
    assert abs(t["torque_command"][0]) > 10 * np.abs(t["torque_command"][1:]).max()


def test_a_source_without_its_sensor_is_refused():
    config = aocs.Fsw.example_config()
    config["fitted_sensors"]["star_tracker"] = False
    config["sequence"]["rules"][FINE_POINTING]["profile"]["source"] = "gyroless"
    with pytest.raises(aocs.ConfigError, match="profile.source"):
        aocs.Fsw(config)


def test_an_unknown_law_is_a_type_error():
    config = aocs.Fsw.example_config()
    config["sequence"]["rules"][FINE_POINTING]["profile"]["law"] = "bang_bang"
    with pytest.raises((TypeError, aocs.ConfigError)):
        aocs.Fsw(config)
