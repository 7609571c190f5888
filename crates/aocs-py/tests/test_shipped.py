"""The shipped scenarios and the command line from the package: aocs.scenarios() names
the files of configs/, aocs.scenario_path() gives them outside the repository from the
copy built in (written once to the cache), aocs.run() and aocs.load_scenario() take a
name, and aocs.cli_main() / python -m aocs are the binary's own command line (help,
usage errors, exit codes, Ctrl-C)."""

import json
import os
import signal
import subprocess
import sys
import time

import pytest

import aocs
from cli import ROOT, aocs_binary

CONFIGS = ROOT / "configs"


@pytest.fixture
def elsewhere(tmp_path, monkeypatch):
    """An empty working directory, and a cache directory of its own."""
    work = tmp_path / "work"
    work.mkdir()
    monkeypatch.chdir(work)
    monkeypatch.setenv("XDG_CACHE_HOME", str(tmp_path / "cache"))
    return tmp_path


def test_scenarios_are_the_files_of_configs():
    assert aocs.scenarios() == sorted(p.stem for p in CONFIGS.glob("*.toml"))


def test_in_the_repository_a_name_is_its_configs_file(monkeypatch):
    monkeypatch.chdir(ROOT)
    assert aocs.scenario_path("leo_rw_slew") == CONFIGS / "leo_rw_slew.toml"


def test_elsewhere_the_built_in_copy_is_written_once_to_the_versioned_cache(elsewhere):
    path = aocs.scenario_path("leo_rw_slew")
    assert path == elsewhere / "cache" / "aocs" / aocs.__version__ / "leo_rw_slew.toml"
    assert path.read_bytes() == (CONFIGS / "leo_rw_slew.toml").read_bytes()
    written = path.stat().st_mtime_ns
    os.utime(path, ns=(written - 10**9, written - 10**9))
    assert aocs.scenario_path("leo_rw_slew") == path
    assert path.stat().st_mtime_ns == written - 10**9, "rewritten though unchanged"
    # A copy that no longer holds the built-in text is replaced.
    path.write_text("# edited\n")
    assert aocs.scenario_path("leo_rw_slew").read_bytes() == (CONFIGS / "leo_rw_slew.toml").read_bytes()
    assert [p.name for p in path.parent.iterdir()] == ["leo_rw_slew.toml"], "a temporary file was left"


def test_an_unknown_name_lists_the_shipped_ones(elsewhere):
    for name in ["leo_rw_slw", "../configs/leo_rw_slew", "leo_rw_slew.toml"]:
        with pytest.raises(ValueError, match="not a shipped scenario") as error:
            aocs.scenario_path(name)
        assert all(n in str(error.value) for n in aocs.scenarios())


def test_run_and_load_take_a_name_outside_the_repository(elsewhere):
    scenario = aocs.load_scenario("leo_rw_slew")
    assert scenario.file == "<shipped>/leo_rw_slew.toml"
    assert scenario.text == (CONFIGS / "leo_rw_slew.toml").read_text()
    by_name = aocs.run("leo_rw_slew", ci=True, seed=3)
    by_path = aocs.run(str(CONFIGS / "leo_rw_slew.toml"), ci=True, seed=3)
    assert by_name.exit_code == 0
    assert by_name.summary == by_path.summary
    with pytest.raises(aocs.ScenarioError, match="leo_rw_slw: no such file, nor a shipped scenario"):
        aocs.run("leo_rw_slw")


def test_cli_main_help_and_version_are_the_binarys_on_stdout_exit_0(capfd):
    for args in (["--help"], ["run", "--help"], ["--version"]):
        binary = subprocess.run([str(aocs_binary()), *args], capture_output=True, text=True, timeout=60)
        assert aocs.cli_main(["aocs", *args]) == 0
        out, err = capfd.readouterr()
        assert binary.returncode == 0
        assert out == binary.stdout and err == binary.stderr == ""
    assert out == f"aocs {aocs.__version__}\n"


def test_cli_main_usage_error_on_stderr_exit_2(capfd):
    assert aocs.cli_main(["aocs", "run", "leo_rw_slew", "--bogus"]) == 2
    out, err = capfd.readouterr()
    assert out == "" and "unexpected argument '--bogus'" in err


def test_python_m_aocs_runs_a_shipped_scenario_outside_the_repository(elsewhere):
    listed = subprocess.run([sys.executable, "-m", "aocs", "list"], capture_output=True, text=True, timeout=60)
    assert listed.returncode == 0, listed.stderr
    assert [line.split()[0] for line in listed.stdout.splitlines()] == [
        f"<shipped>/{n}.toml" for n in aocs.scenarios()
    ]
    ran = subprocess.run(
        [sys.executable, "-m", "aocs", "run", "leo_rw_slew", "--ci", "--quiet", "-o", "out"],
        capture_output=True,
        text=True,
        timeout=600,
    )
    assert ran.returncode == 0, ran.stderr
    assert (elsewhere / "work" / "out" / "summary.json").is_file()
    bad = subprocess.run([sys.executable, "-m", "aocs", "run"], capture_output=True, text=True, timeout=60)
    assert bad.returncode == 2 and "Usage: aocs run" in bad.stderr


def test_ctrl_c_stops_the_command_as_it_stops_the_binary(elsewhere):
    """SIGINT reaches the runner's handler, not Python's: the files are finished and the
    exit code is 130, with no KeyboardInterrupt."""
    out = elsewhere / "work" / "out"
    proc = subprocess.Popen(
        [sys.executable, "-m", "aocs", "run", "geo_mission", "--quiet", "-o", str(out)],
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        text=True,
    )
    deadline = time.monotonic() + 60
    while not (out / "run.mcap").exists() and time.monotonic() < deadline:
        time.sleep(0.05)
    time.sleep(0.5)
    proc.send_signal(signal.SIGINT)
    _, stderr = proc.communicate(timeout=60)
    assert proc.returncode == 130, stderr
    assert "KeyboardInterrupt" not in stderr
    summary = json.loads((out / "summary.json").read_text())
    assert summary["complete"] is False and summary["exit_reason"] == "interrupted"
