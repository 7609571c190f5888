"""Bad inputs raise the documented exceptions (aocs.ConfigError, a ValueError, naming the
argument or key; TypeError for a wrong type; ValueError for a wrong shape or name) and
never crash the interpreter."""

import math

import numpy as np
import pytest

import aocs

I3 = [1000.0, 500.0, 700.0]
GOOD = dict(k=I3, kd=[2 * x for x in I3], inertia=I3)
PLANT = {"inertia_kg_m2": np.diag([10.0, 20.0, 25.0]).tolist()}


def config_error(parameter, call, *args, **kwargs):
    with pytest.raises(aocs.ConfigError) as e:
        call(*args, **kwargs)
    assert isinstance(e.value, ValueError)
    assert e.value.parameter == parameter, str(e.value)
    assert e.value.problem and parameter in str(e.value)
    return e.value


@pytest.mark.parametrize(
    "law", [aocs.QuaternionPd, aocs.DcmPd, aocs.EulerAxisPd, aocs.EulerAnglePd], ids=lambda c: c.__name__
)
@pytest.mark.parametrize(
    "change, parameter",
    [
        ({"k": math.nan}, "k"),
        ({"k": 0.0}, "k"),
        ({"kd": [1.0, -1.0, 1.0]}, "kd"),
        ({"kd": math.inf}, "kd"),
        ({"inertia": [1.0, math.nan, 1.0]}, "inertia"),
        ({"torque_limit": [1.0, 0.0, 1.0]}, "torque_limit"),
        ({"feed_forward": "rates"}, "feed_forward"),
    ],
)
def test_bad_law_gains_name_the_argument(law, change, parameter):
    config_error(parameter, law, **{**GOOD, **change})


def test_law_argument_types_and_shapes():
    with pytest.raises(TypeError):
        aocs.QuaternionPd(**{**GOOD, "k": "1000"})
    with pytest.raises(TypeError):
        aocs.QuaternionPd(I3, I3, I3)  # keyword-only
    with pytest.raises(TypeError):
        aocs.QuaternionPd(k=I3, kd=I3)  # inertia missing
    with pytest.raises(ValueError, match="k must have 3 elements"):
        aocs.QuaternionPd(**{**GOOD, "k": [1.0, 2.0]})
    config_error("sequence", aocs.EulerAnglePd, **GOOD, sequence="121")
    law = aocs.QuaternionPd(**GOOD)
    with pytest.raises(TypeError):
        law.step("abcd", [0, 0, 0, 1], [0, 0, 0])
    with pytest.raises(ValueError, match="attitude must have 4"):
        law.step([0, 0, 1], [0, 0, 0, 1], [0, 0, 0])
    with pytest.raises(ValueError, match="body_rate must have 3"):
        law.step([0, 0, 0, 1], [0, 0, 0, 1], np.zeros(4))


def test_non_finite_step_input_is_held_not_raised():
    law = aocs.QuaternionPd(**GOOD)
    good = law.step([0, 0, 0, 1], [0.05, 0, 0, 1], [0, 0.01, 0])
    held = law.step([math.nan, 0, 0, 1], [0, 0, 0, 1], [0, 0, 0])
    assert held["status"] == "held_non_finite"
    assert np.array_equal(held["torque"], good["torque"])
    held = law.step([0, 0, 0, 0], [0, 0, 0, 1], [0, 0, 0])
    assert held["status"] == "held_non_finite"


def test_design_helpers_name_the_argument():
    config_error("inertia", aocs.pd_gains, [1.0, -1.0, 1.0], 1.0, 1.0)
    config_error("wn", aocs.pd_gains, I3, math.nan, 1.0)
    config_error("zeta", aocs.pd_gains, I3, 1.0, -0.1)
    config_error("k", aocs.loop_shape, I3, 0.0, 1.0)
    with pytest.raises(TypeError):
        aocs.pd_gains(I3, None, 1.0)


@pytest.mark.parametrize(
    "kwargs, parameter",
    [
        ({"kp": -1.0, "output_limit": 1.0}, "kp"),
        ({"kp": 1.0, "ki": math.nan, "output_limit": 1.0}, "ki"),
        ({"kp": 1.0, "output_limit": math.inf}, "output_limit"),
        ({"kp": 1.0, "output_limit": 1.0, "integral_limit": 2.0}, "integral_limit"),
    ],
)
def test_bad_pid_gains_name_the_argument(kwargs, parameter):
    config_error(parameter, aocs.Pid, **kwargs)


def test_fsw_config_errors():
    cfg = aocs.Fsw.example_config()
    cfg["pointing"]["dampin"] = 0.7
    config_error("config.pointing.dampin", aocs.Fsw, cfg)
    cfg = aocs.Fsw.example_config()
    cfg["period"] = math.nan
    config_error("period", aocs.Fsw, cfg)
    cfg = aocs.Fsw.example_config()
    cfg["slew"]["max_rate"] = -1.0
    config_error("slew.max_rate", aocs.Fsw, cfg)
    cfg = aocs.Fsw.example_config()
    del cfg["pointing"]
    with pytest.raises(aocs.ConfigError, match="pointing"):
        aocs.Fsw(cfg)
    cfg = aocs.Fsw.example_config()
    cfg["pointing"]["damping"] = "high"
    with pytest.raises(TypeError, match="config.pointing.damping"):
        aocs.Fsw(cfg)
    with pytest.raises(TypeError):
        aocs.Fsw(42)


def test_fsw_step_input_errors():
    fsw = aocs.Fsw()
    with pytest.raises(ValueError, match='unknown key "gyr"'):
        fsw.step({"time": 0.0, "gyr": [0, 0, 0]})
    with pytest.raises(ValueError, match="sensors.time is required"):
        fsw.step({"gyro": [0, 0, 0]})
    with pytest.raises(TypeError):
        fsw.step({"time": "now"})
    with pytest.raises(ValueError, match="sensors.gyro must have 3"):
        fsw.step({"time": 0.0, "gyro": [0, 0]})
    with pytest.raises(aocs.ConfigError, match="telecommand"):
        fsw.step({"time": 0.0}, [{"go_to_mode": "warp_drive"}])
    with pytest.raises(TypeError):
        fsw.step({"time": 0.0}, [5])
    with pytest.raises(ValueError, match="exactly one key"):
        fsw.step({"time": 0.0}, [{"go_to_mode": "slew", "point_at": [0, 0, 0, 1]}])
    # The object still works after the errors.
    assert fsw.step({"time": 0.0}).telemetry["mode"] == "rate_damping"


def test_plant_config_errors():
    config_error("config.wheel", aocs.Plant, {**PLANT, "wheel": []})
    config_error("config.orbit.eccentricty", aocs.Plant, {**PLANT, "orbit": {"eccentricty": 0.1}})
    config_error("inertia", aocs.Plant, {"inertia_kg_m2": [[1, 0, 0], [0, -1, 0], [0, 0, 1]]})
    config_error("eccentricity", aocs.Plant, {**PLANT, "orbit": {"eccentricity": 1.5}})
    config_error(
        "wheels.spin_inertia[0]", aocs.Plant, {**PLANT, "wheels": [{"axis": [1, 0, 0], "inertia_kg_m2": math.nan}]}
    )
    with pytest.raises(aocs.ConfigError, match="inertia_kg_m2"):
        aocs.Plant({})
    with pytest.raises(TypeError):
        aocs.Plant({"inertia_kg_m2": 5.0})
    with pytest.raises((TypeError, ValueError)):
        aocs.Plant({"inertia_kg_m2": "big"})
    with pytest.raises(TypeError):
        aocs.Plant(None)


def test_plant_step_errors():
    plant = aocs.Plant({**PLANT, "wheels": [{"axis": [0, 0, 1], "inertia_kg_m2": 0.01}]})
    for dt in (0.0, -1.0, math.nan, math.inf):
        with pytest.raises(ValueError, match="dt must be finite"):
            plant.step(dt)
    with pytest.raises(ValueError, match="wheel_torque must have 1"):
        plant.step(0.1, wheel_torque=[0.1, 0.2])
    with pytest.raises(TypeError):
        plant.step(0.1, wheel_torque="x")
    # A NaN torque is the plant's business: applied as zero, the state stays finite.
    plant.step(0.1, wheel_torque=[math.nan])
    assert np.all(np.isfinite(plant.body_rate)) and plant.time == pytest.approx(0.1)
