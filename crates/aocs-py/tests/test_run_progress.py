"""aocs.run(progress=...): a callable sees the run's simulated time rise to its duration
with the FSW's mode names, at most five times a second plus the last report (the run's
watch is set every 200 ms, src/progress.rs); progress=True draws a line on stderr without
tqdm; an exception in the callable stops the run and is raised."""

import sys
import time

import pytest

import aocs

DURATION_S = 3000.0
DT_S = 0.1  # sim.dt_s of leo_rw_slew


def test_a_callable_sees_increasing_times_ending_at_the_duration_and_the_modes():
    seen = []
    start = time.monotonic()
    run = aocs.run("leo_rw_slew", duration=DURATION_S, progress=lambda t, d, m: seen.append((t, d, m)))
    wall = time.monotonic() - start
    times = [t for t, _, _ in seen]
    assert len(seen) >= 2  # the first step's report and the final one
    assert all(a < b for a, b in zip(times, times[1:]))
    assert times[0] <= DT_S + 1e-9
    assert times[-1] == pytest.approx(DURATION_S, abs=DT_S / 2)
    assert {d for _, d, _ in seen} == {DURATION_S}
    assert {m for _, _, m in seen} <= set(run.mode)
    assert seen[-1][2] == run.mode[-1]
    assert len(seen) <= 5 * wall + 2


def test_progress_true_without_tqdm_draws_a_line_on_stderr(capsys, monkeypatch):
    monkeypatch.setitem(sys.modules, "tqdm", None)  # import tqdm raises ImportError
    aocs.run("leo_rw_slew", duration=100.0, progress=True)
    err = capsys.readouterr().err
    assert "/ 100.0 s (100.0%)" in err
    assert err.endswith("\n")


class Stop(Exception):
    pass


def test_an_exception_in_the_callable_is_raised():
    def stop(t, d, m):
        raise Stop(t)

    with pytest.raises(Stop):
        aocs.run("leo_rw_slew", duration=DURATION_S, progress=stop)


def test_progress_of_another_type_is_a_type_error():
    with pytest.raises(TypeError, match="progress"):
        aocs.run("leo_rw_slew", duration=10.0, progress=3)
