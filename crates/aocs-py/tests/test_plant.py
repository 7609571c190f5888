"""aocs.Plant: the torque-free run of crates/aocs-plant/tests/rigid_body_conservation.rs
from Python, truth accessors and sensors."""

import threading

import numpy as np
import pytest

import aocs
from quaternions import axis_angle, product

RPM = 60.0 / (2.0 * np.pi)


def euler_quaternion(roll, pitch, yaw):
    """nalgebra's ``UnitQuaternion::from_euler_angles`` (the Rust test's initial
    attitude), ``Rz(yaw) Ry(pitch) Rx(roll)``, scalar last."""
    z, y, x = axis_angle([0, 0, 1], yaw), axis_angle([0, 1, 0], pitch), axis_angle([1, 0, 0], roll)
    return product(product(z, y), x)


def conservation_config():
    """The Rust test's body: I = diag(900, 800, 600) kg m^2, rate 0.1 rad/s off every
    principal axis, three free wheels (two on body axes, one skewed) of 0.08 kg m^2."""
    wheel = lambda axis, speed: {"axis": axis, "inertia_kg_m2": 0.08, "initial_speed_rpm": speed * RPM}  # noqa: E731
    return {
        "inertia_kg_m2": np.diag([900.0, 800.0, 600.0]),
        "initial_attitude_q": euler_quaternion(0.3, -0.2, 0.1),
        "initial_rate_deg_s": np.degrees([0.1, -0.1, 0.1]),
        "wheels": [wheel([1, 0, 0], 100.0), wheel([0, 1, 0], -50.0), wheel([1, 1, 1], 200.0)],
    }


def test_torque_free_body_with_three_wheels_conserves_momentum_and_energy():
    plant = aocs.Plant(conservation_config())
    dt, span = 0.05, 10_000.0  # the Rust test's step and span
    run = plant.propagate(dt, int(round(span / dt)))
    h, energy = run["angular_momentum"], run["kinetic_energy"]
    momentum_drift = np.max(np.linalg.norm(h - h[0], axis=1)) / np.linalg.norm(h[0])
    energy_drift = np.max(np.abs(energy - energy[0])) / energy[0]
    print(f"|dH|/|H| = {momentum_drift:.2e}, |dT|/T = {energy_drift:.2e}")
    assert plant.time == pytest.approx(span, abs=1e-6)
    assert momentum_drift < 1e-10 and energy_drift < 1e-10
    # The body really tumbles (the test is not of a body at rest).
    assert np.ptp(run["body_rate"][:, 0]) > 0.01


def test_initial_momentum_is_body_plus_wheels():
    plant = aocs.Plant(conservation_config())
    q = euler_quaternion(0.3, -0.2, 0.1)
    assert np.allclose(plant.attitude_q, q, atol=1e-12)
    w = np.array([0.1, -0.1, 0.1])
    axes = np.array([[1, 0, 0], [0, 1, 0], np.ones(3) / np.sqrt(3)])
    h_body = np.diag([900.0, 800.0, 600.0]) @ w + 0.08 * (axes.T @ np.array([100.0, -50.0, 200.0]))
    # Body components to inertial: A(q)^T (the plant maps inertial -> body with A(q)).
    q1, q2, q3, q4 = q
    a = np.array(
        [
            [q1**2 - q2**2 - q3**2 + q4**2, 2 * (q1 * q2 + q3 * q4), 2 * (q1 * q3 - q2 * q4)],
            [2 * (q1 * q2 - q3 * q4), -(q1**2) + q2**2 - q3**2 + q4**2, 2 * (q2 * q3 + q1 * q4)],
            [2 * (q1 * q3 + q2 * q4), 2 * (q2 * q3 - q1 * q4), -(q1**2) - q2**2 + q3**2 + q4**2],
        ]
    )  # Sidi Eq. A.4.15
    assert np.allclose(plant.angular_momentum, a.T @ h_body, rtol=1e-12, atol=1e-9)


def test_wheel_torque_exchanges_momentum_with_the_body():
    cfg = conservation_config()
    plant = aocs.Plant(cfg)
    h0 = plant.angular_momentum
    speed0 = plant.wheel_speed.copy()
    for _ in range(100):
        plant.step(0.1, wheel_torque=[0.1, 0.0, 0.0])
    # Internal torque: the total is unchanged, the x wheel's momentum grew by T t = 1 N m s.
    assert np.allclose(plant.angular_momentum, h0, rtol=1e-10)
    wheel_momentum = 0.08 * plant.wheel_speed[0]
    assert wheel_momentum - 0.08 * speed0[0] == pytest.approx(1.0, rel=0.02)


def test_sensors_measure_the_truth():
    cfg = conservation_config()
    # Slow enough for the star tracker (< 1 deg/s), boresight +Z_B on inertial +Z: 90 deg
    # from the earth's centre (limb exclusion 20 deg + the earth's 65.7 deg radius at 7000
    # km) and 113 deg from the sun at the J2000 epoch.
    cfg["initial_rate_deg_s"] = [0.1, -0.2, 0.05]
    cfg["initial_attitude_q"] = [0.0, 0.0, 0.0, 1.0]
    cfg["sensors"] = {"gyro": {}, "star_tracker": {}, "tachometers": True}
    plant = aocs.Plant(cfg)
    plant.step(0.1)
    s = plant.sense()
    (gyro,), (tracker,) = s["rate_gyros"], s["star_trackers"]
    assert gyro["valid"] and tracker["valid"]
    # Default gyro ARW 0.01 deg/sqrt(h) at 25 Hz: 1 sigma 8e-7 rad/s per sample.
    assert np.allclose(gyro["value"], plant.body_rate, atol=1e-5)
    # Star tracker 5" cross-boresight and 40" about-boresight noise (1 sigma), 3" bias per
    # axis: the total error stays within 5 sigma of the noise plus the bias, 208".
    dot = abs(np.dot(tracker["value"], plant.attitude_q))
    bound = 5 * np.sqrt(5.0**2 + 5.0**2 + 40.0**2) + 3.0 * np.sqrt(3)
    assert 2 * np.arccos(min(dot, 1.0)) < np.radians(bound / 3600)
    assert [t["value"] for t in s["tachometers"]] == pytest.approx(list(plant.wheel_speed), abs=1.0)


def test_circular_orbit_keeps_its_radius_and_speed():
    cfg = conservation_config()
    cfg["orbit"] = {"semi_major_axis_m": 7.0e6, "inclination_deg": 98.0}
    plant = aocs.Plant(cfg)
    mu = 3.986e14  # Sidi's mu (CentralBody::SIDI)
    plant.propagate(1.0, 3000)
    assert np.linalg.norm(plant.position) == pytest.approx(7.0e6, rel=1e-9)
    assert np.linalg.norm(plant.velocity) == pytest.approx(np.sqrt(mu / 7.0e6), rel=1e-9)


def test_propagate_releases_the_gil():
    plant = aocs.Plant(conservation_config())
    count, done = [0], threading.Event()

    def counter():
        while not done.is_set():
            count[0] += 1

    t = threading.Thread(target=counter)
    t.start()
    try:
        plant.propagate(0.01, 400_000)
        seen = count[0]
    finally:
        done.set()
        t.join()
    assert seen >= 1000, seen


REPO = __import__("pathlib").Path(__file__).resolve().parents[3]
WHEELS = "".join(
    f"""
[[spacecraft.wheels]]
axis = {axis}
inertia_kg_m2 = 0.05
max_torque_nm = 0.2
max_speed_rpm = 6000.0
initial_speed_rpm = {speed}
"""
    for axis, speed in [([1.0, 0.0, 0.0], 1000.0), ([0.0, 1.0, 0.0], -500.0), ([0.0, 0.0, 1.0], 2000.0)]
)


def scenario_text(orbit, dipole=(0.0, 0.0, 0.0), sensors=""):
    """A tumbling spacecraft (I = diag(120, 100, 80) kg m^2) with three spinning wheels on
    a 7000 km orbit."""
    return f"""schema_version = 1
name = "plant_from_scenario"
[sim]
duration_s = 100.0
seed = 7
[spacecraft]
mass_kg = 150.0
inertia_kg_m2 = [[120.0, 0.0, 0.0], [0.0, 100.0, 0.0], [0.0, 0.0, 80.0]]
initial_rate_deg_s = [5.0, -3.0, 2.0]
residual_dipole_am2 = {list(dipole)}
{WHEELS}
{sensors}
[orbit]
{orbit}
"""


def momentum_drift(plant, seconds=1000.0, dt=0.05):
    h = plant.propagate(dt, int(round(seconds / dt)))["angular_momentum"]
    return np.max(np.linalg.norm(h - h[0], axis=1)) / np.linalg.norm(h[0])


def test_from_scenario_builds_the_runners_plant_of_a_shipped_scenario():
    path = REPO / "configs" / "leo_rw_slew.toml"
    plant = aocs.Plant.from_scenario(path)
    assert plant.wheel_count == 4
    assert np.allclose(plant.attitude_q, [0.2, -0.6, 0.5, 0.5916079783099616], atol=1e-12)
    assert np.allclose(plant.body_rate, np.radians([5.0, 5.0, 5.0]), rtol=1e-15)
    assert np.linalg.norm(plant.position) == pytest.approx(7078000.0, rel=1e-12)
    s = plant.sense()
    assert (len(s["rate_gyros"]), len(s["star_trackers"]), len(s["tachometers"])) == (1, 1, 4)
    # The runner's first log sample is this truth.
    run = aocs.run(path, ci=True, duration=1.0)
    assert np.allclose(run.quaternion[0], plant.attitude_q, atol=1e-12)
    assert np.allclose(run.wheel_speed_rpm[0], plant.wheel_speed * RPM, atol=1e-9)


def test_from_scenario_takes_the_environment_of_the_scenario():
    # Torque-free with the gravity gradient off: the Rust conservation test's bound.
    assert momentum_drift(aocs.Plant.from_scenario(scenario_text("gravity_gradient = false"))) < 1e-10
    # The gravity-gradient torque, about 3 w_o^2 (I_z - I_y) ~ 1e-4 N m on 15 N m s.
    assert momentum_drift(aocs.Plant.from_scenario(scenario_text("gravity_gradient = true"))) > 1e-4
    # The residual dipole is held on as the runner holds it: 10 A m^2 in ~3e-5 T.
    magnetic = "gravity_gradient = false\nmagnetic = true"
    assert momentum_drift(aocs.Plant.from_scenario(scenario_text(magnetic))) < 1e-10
    assert momentum_drift(aocs.Plant.from_scenario(scenario_text(magnetic, dipole=(0.0, 0.0, 10.0)))) > 1e-3


def test_from_scenario_seeds_the_noise_with_sim_seed_or_the_argument():
    text = scenario_text("gravity_gradient = false", sensors="[spacecraft.sensors.gyro]\nnoise_deg_s = 0.01\n")

    def gyro(**seed):
        plant = aocs.Plant.from_scenario(aocs.load_scenario(text), **seed)
        plant.step(0.1)
        return plant.sense()["rate_gyros"][0]["value"]

    assert np.array_equal(gyro(), gyro(seed=7))
    assert not np.array_equal(gyro(seed=7), gyro(seed=8))


def test_from_scenario_rejects_what_the_runner_rejects():
    with pytest.raises(aocs.ScenarioError, match="orbit"):
        aocs.Plant.from_scenario(scenario_text("eccentricity = 1.5"))
    with pytest.raises(aocs.ScenarioError):
        aocs.Plant.from_scenario("schema_version = 1\nname = \n")
    with pytest.raises(TypeError):
        aocs.Plant.from_scenario(42)
