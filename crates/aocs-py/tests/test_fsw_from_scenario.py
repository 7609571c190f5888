"""aocs.Fsw.from_scenario builds the runner's flight software (aocs::resolve::resolve; that
it steps bit for bit as the runner's FSW for 1,000 cycles of every shipped scenario is
tests/fsw_from_scenario.rs): every way of naming a scenario gives the same configuration,
and the scenario's keys and overrides reach it."""

import pathlib
import tomllib

import pytest

import aocs

CONFIGS = pathlib.Path(__file__).resolve().parents[3] / "configs"


@pytest.mark.parametrize("name", aocs.scenarios())
def test_a_name_a_path_and_a_scenario_give_the_same_flight_software(name):
    by_name = aocs.Fsw.from_scenario(name)
    assert aocs.Fsw.from_scenario(CONFIGS / f"{name}.toml").config == by_name.config
    assert aocs.Fsw.from_scenario(aocs.load_scenario(name)).config == by_name.config
    # The period is the scenario's FSW rate, and the configuration is one Fsw accepts.
    assert by_name.period == 1.0 / tomllib.loads(aocs.load_scenario(name).text)["sim"]["fsw_rate_hz"]
    assert aocs.Fsw(by_name.config).config == by_name.config


def test_overrides_reach_the_flight_software():
    s = aocs.load_scenario("leo_rw_slew").with_overrides(
        {"sim.fsw_rate_hz": 5.0, "fsw.pointing.natural_frequency_rad_s": 0.25}
    )
    fsw = aocs.Fsw.from_scenario(s)
    assert fsw.period == 0.2
    assert fsw.config["pointing"]["natural_frequency"] == 0.25
    assert aocs.Fsw.from_scenario(s, ci=True).period == 0.2


def test_a_scenario_the_runner_rejects_raises_scenario_error():
    with pytest.raises(aocs.ScenarioError, match="no_such_scenario"):
        aocs.Fsw.from_scenario("no_such_scenario")
