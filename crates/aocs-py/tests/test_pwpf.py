"""aocs.Pwpf: Sidi Example 9.3.1 (K = 2, tau = 0.5 s, U_on = 1, U_off = 0.1, U_m = 9.5),
as the Rust tests (crates/aocs-fsw/src/actuation/pwpf/tests.rs): the dead zone, the
minimum pulse 0.02426 s, the on- and off-times at input 2 (0.02895 s, 0.1312 s), and the
closed-form on/off times of Eqs. 9.3.6 and 9.3.9."""

import math

import pytest

import aocs

K, TAU, U_ON, U_OFF, U_M = 2.0, 0.5, 1.0, 0.1, 9.5


def example():
    return aocs.Pwpf(gain=K, time_constant=TAU, u_on=U_ON, u_off=U_OFF, u_max=U_M)


def closed_form(u):
    """(on, off) times of the limit cycle for a constant input ``u`` (Eqs. 9.3.6, 9.3.9)."""
    on = TAU * math.log((K * U_M - K * u + U_ON) / (K * U_M - K * u + U_OFF))
    off = TAU * math.log((K * u - U_OFF) / (K * u - U_ON))
    return on, off


def measured_cycle(u):
    """(on, off) times measured at the modulator's own switches."""
    m = example()
    m.step(u, m.time_to_switch(u))
    assert m.trigger == (1 if u > 0 else -1)
    on = m.time_to_switch(u)
    assert m.step(u, on)["state"] == 0
    return on, m.time_to_switch(u)


def test_no_firing_at_or_below_the_dead_zone():
    m = example()
    assert m.dead_zone == 0.5  # U_on / K, Eq. 9.3.1
    for u in (0.0, 0.3, 0.5, -0.5):
        assert m.time_to_switch(u) is None
        out = m.step(u, 1000.0)
        assert (out["on_time"], out["switches"]) == (0.0, 0)


def test_minimum_pulse_and_saturation():
    on, _ = measured_cycle(0.5 * (1 + 1e-9))
    print(f"minimum pulse {on:.6f} s (book 0.02426)")
    assert on == pytest.approx(0.02426, rel=1e-3)
    m = example()
    assert m.saturation_input == pytest.approx(9.55, abs=1e-12)
    u = 9.55 * (1 + 1e-9)
    m.step(u, m.time_to_switch(u))
    assert m.time_to_switch(u) is None
    out = m.step(u, 100.0)
    assert (out["on_time"], out["state"]) == (100.0, 1)


def test_on_and_off_times_at_input_2_and_the_closed_form():
    on, off = measured_cycle(2.0)
    print(f"input 2: on {on:.5f} s, off {off:.4f} s (book 0.02895, 0.1312)")
    assert on == pytest.approx(0.02895, rel=1e-3) and off == pytest.approx(0.1312, rel=1e-3)
    u = 0.5 * (1 + 1e-6)
    while u < 9.55:
        measured, expected = measured_cycle(u), closed_form(u)
        assert measured == pytest.approx(expected, rel=1e-3), u
        assert measured_cycle(-u) == pytest.approx(measured, rel=1e-9)
        u += 0.25


def test_long_steps_keep_the_duty_cycle():
    # 0.3 s steps hold whole pulses (on 0.029 s); the mean output is still the duty cycle.
    on, off = measured_cycle(2.0)
    m, total, switches = example(), 0.0, 0
    for _ in range(4000):
        out = m.step(2.0, 0.3)
        assert not out["invalid"]
        total += out["on_time"]
        switches += out["switches"]
    assert total / (0.3 * 4000) == pytest.approx(on / (on + off), rel=1e-3)
    assert switches > 1000


def test_negative_input_fires_the_minus_thruster():
    m = example()
    out = m.step(-2.0, 10.0)
    assert out["on_time"] < 0.0 and m.filter_output < 0.0


def test_parameters_and_inputs_are_checked():
    good = {"gain": K, "time_constant": TAU, "u_on": U_ON, "u_off": U_OFF, "u_max": U_M}
    for name, bad in [("gain", 0.0), ("time_constant", math.nan), ("u_on", -1.0), ("u_max", math.inf), ("u_off", -0.1)]:
        with pytest.raises(aocs.ConfigError) as info:
            aocs.Pwpf(**{**good, name: bad})
        assert info.value.parameter == name
    with pytest.raises(aocs.ConfigError, match="u_off"):
        aocs.Pwpf(**{**good, "u_off": U_ON})  # must be below u_on
    with pytest.raises(TypeError):
        aocs.Pwpf(**{**good, "gain": "2"})
    m = example()
    assert m.step(math.nan, 0.1)["invalid"] and m.step(2.0, -1.0)["invalid"]
