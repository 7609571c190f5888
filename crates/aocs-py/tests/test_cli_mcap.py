"""The CLI's MCAP files, read back with the official Python `mcap` reader.

A shipped scenario's `[ci]` variant is run with the `aocs` binary of the optimised build;
its file must carry a summary section with chunk indexes, the documented channels, one
message per channel per log period, messages that validate against their channel's
JSON Schema, and `/tf` as `foxglove.FrameTransform`. An interrupted run must still leave
a file the reader opens, holding every message of its completed chunks.
"""

import io
import json
import pathlib
import signal
import subprocess
import time

import jsonschema
import pytest
from cli import aocs_binary
from mcap.reader import make_reader

ROOT = pathlib.Path(__file__).resolve().parents[3]
SCENARIO = ROOT / "configs" / "leo_rw_slew.toml"
CHANNELS = {
    "/truth/attitude",
    "/truth/orbit",
    "/sensors/gyro",
    "/sensors/star_tracker",
    "/sensors/sun_sensor",
    "/sensors/earth_sensor",
    "/sensors/magnetometer",
    "/fsw/estimate",
    "/fsw/attitude_error",
    "/fsw/commands",
    "/wheels",
    "/fsw/mode",
    "/fsw/events",
    "/tf",
}
# Channels written once per log step (the events channel is written as things happen).
PERIODIC = CHANNELS - {"/fsw/events"}


def run(out: pathlib.Path, *extra: str) -> subprocess.CompletedProcess:
    args = [str(aocs_binary()), "run", str(SCENARIO), "-o", str(out), "--force", "--quiet", *extra]
    return subprocess.run(args, capture_output=True, text=True, timeout=300)


@pytest.fixture(scope="module")
def ci_run(tmp_path_factory):
    out = tmp_path_factory.mktemp("leo_ci")
    result = run(out, "--ci")
    assert result.returncode == 0, result.stderr
    return out


def test_summary_section_channels_and_counts(ci_run):
    summary = json.loads((ci_run / "summary.json").read_text())
    with open(ci_run / "run.mcap", "rb") as f:
        reader = make_reader(f)
        s = reader.get_summary()
        assert s is not None and s.statistics is not None
        assert len(s.chunk_indexes) > 0
        topics = {c.topic: c for c in s.channels.values()}
        assert set(topics) == CHANNELS
        counts = {name: s.statistics.channel_message_counts[c.id] for name, c in topics.items()}
    # Log rate 1 Hz over the CI duration: one message per channel per second.
    expected = round(summary["planned_duration_s"] * 1.0)
    for name in PERIODIC:
        assert counts[name] == expected, (name, counts[name], expected)
    # Every transition and fault in the summary is an event on the channel (and more:
    # telecommands and cleared faults).
    assert counts["/fsw/events"] >= len(summary["transitions"]) + summary["faults_raised"]


def test_every_message_validates_against_its_channel_schema(ci_run):
    with open(ci_run / "run.mcap", "rb") as f:
        reader = make_reader(f)
        validators = {}
        n = 0
        for schema, channel, message in reader.iter_messages():
            assert schema.encoding == "jsonschema" and channel.message_encoding == "json"
            if channel.id not in validators:
                validators[channel.id] = jsonschema.Draft202012Validator(json.loads(schema.data))
            validators[channel.id].validate(json.loads(message.data))
            n += 1
    assert n > 10_000


def test_tf_is_a_foxglove_frame_transform_of_the_true_attitude(ci_run):
    with open(ci_run / "run.mcap", "rb") as f:
        reader = make_reader(f)
        tf = []
        truth = []
        for schema, _, message in reader.iter_messages(topics=["/tf", "/truth/attitude"]):
            payload = json.loads(message.data)
            if schema.name == "foxglove.FrameTransform":
                tf.append((message.log_time, payload))
            else:
                truth.append((message.log_time, payload))
    assert len(tf) == len(truth) > 0
    for (t1, frame), (t2, att) in zip(tf, truth):
        assert t1 == t2
        assert frame["parent_frame_id"] == "inertial" and frame["child_frame_id"] == "body"
        r = frame["rotation"]
        assert [r["x"], r["y"], r["z"], r["w"]] == pytest.approx(att["q"], abs=1e-12)


def test_interrupt_leaves_a_readable_file_marked_incomplete(tmp_path):
    # A run far longer than the test: SIGINT once the file holds a complete chunk.
    args = [str(aocs_binary()), "run", str(SCENARIO), "-o", str(tmp_path), "--force", "--quiet"]
    proc = subprocess.Popen([*args, "--duration", "10000000"], stderr=subprocess.PIPE, text=True)
    mcap_file = tmp_path / "run.mcap"
    deadline = time.monotonic() + 120
    while time.monotonic() < deadline and (not mcap_file.exists() or mcap_file.stat().st_size < 200_000):
        time.sleep(0.05)
    proc.send_signal(signal.SIGINT)
    _, stderr = proc.communicate(timeout=60)
    assert proc.returncode == 130, stderr
    summary = json.loads((tmp_path / "summary.json").read_text())
    assert summary["complete"] is False and summary["exit_reason"] == "interrupted"
    with open(mcap_file, "rb") as f:
        reader = make_reader(f)
        s = reader.get_summary()
        assert s is not None and len(s.chunk_indexes) > 0
        stats = sum(s.statistics.channel_message_counts.values())
        read = sum(1 for _ in reader.iter_messages())
    assert read == stats > 0
    # Every logged step is complete: the periodic channels have equal counts.
    counts = {c.topic: s.statistics.channel_message_counts[c.id] for c in s.channels.values()}
    assert len({counts[name] for name in PERIODIC}) == 1, counts


def test_a_missing_scenario_file_is_bad_input(tmp_path):
    result = subprocess.run(
        [str(aocs_binary()), "check", str(tmp_path / "missing.toml")], capture_output=True, text=True
    )
    assert result.returncode == 2
    assert "missing.toml" in result.stderr


def test_interrupt_hook_gives_exit_130(tmp_path):
    result = run(tmp_path, "--test-interrupt-after-steps", "1000")
    assert result.returncode == 130, result.stderr
    summary = json.loads((tmp_path / "summary.json").read_text())
    assert summary["complete"] is False


def test_summary_write_error_is_exit_3_and_the_mcap_file_still_opens(tmp_path):
    result = run(tmp_path, "--ci", "--test-fail-summary-write")
    assert result.returncode == 3, result.stderr
    assert "summary.json" in result.stderr
    with open(tmp_path / "run.mcap", "rb") as f:
        reader = make_reader(f)
        assert reader.get_summary() is not None
        assert sum(1 for _ in reader.iter_messages(topics=["/truth/attitude"])) > 0


def test_mcap_stream_error_is_exit_3_and_complete_chunks_stay_readable(tmp_path):
    from mcap.records import Message
    from mcap.stream_reader import StreamReader

    limit = 300_000
    result = run(tmp_path, "--test-fail-mcap-after-bytes", str(limit))
    assert result.returncode == 3, result.stderr
    summary = json.loads((tmp_path / "summary.json").read_text())
    assert summary["complete"] is False and summary["exit_reason"].startswith("error")
    data = (tmp_path / "run.mcap").read_bytes()
    assert 0 < len(data) <= limit
    messages = []
    try:
        for record in StreamReader(io.BytesIO(data)).records:
            if isinstance(record, Message):
                messages.append(record)
    except Exception:  # the stream ends inside the chunk that was being written
        pass
    assert len(messages) > 1000
    for m in messages:
        json.loads(m.data)
    # Whole log steps only, up to the last complete chunk: log times never go back.
    times = [m.log_time for m in messages]
    assert times == sorted(times)
