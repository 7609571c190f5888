"""Attitude and orbit control: flight software, simulation plant and scenario runner.

The engine is Rust (the ``aocs-fsw`` and ``aocs-plant`` crates); this package is its
Python face, built with pyo3 and maturin: scenario runs (:func:`run`,
:func:`read_mcap`, :func:`load_scenario`), the shipped scenarios (:func:`scenarios`,
:func:`scenario_path`), the ``aocs`` command line (:func:`cli_main`; the ``aocs``
console script and ``python -m aocs``), the flight software (:class:`Fsw`) and the
plant (:class:`Plant`) stepped from Python, the attitude laws (:class:`QuaternionPd`, ...),
the time-optimal slew (:class:`TimeOptimalSlew`), the momentum-bias law (:class:`Whecon`),
the actuator commanding (:class:`Pwpf`, :class:`WheelDistribution`) and the gain design
helpers (:func:`pd_gains`, :func:`loop_shape`).

Conventions: quaternions are scalar last ``[q1, q2, q3, q4]`` and map reference
(inertial) components into body components (Sidi Eq. A.4.15); arrays are SI unless
their name carries a unit suffix (``_deg``, ``_rpm``); mode names are snake_case
(``"fine_pointing"``). Bad inputs raise :class:`ConfigError` (a ``ValueError``),
``TypeError`` (wrong type) or ``ValueError`` (wrong shape or unknown name).
"""

from aocs._aocs import (
    ConfigError,
    DcmPd,
    EulerAnglePd,
    EulerAxisPd,
    Fsw,
    Pid,
    Plant,
    Pwpf,
    QuaternionPd,
    Run,
    Scenario,
    ScenarioError,
    StepOutput,
    TimeOptimalAxis,
    TimeOptimalSlew,
    WheelDistribution,
    Whecon,
    __version__,
    cli_main,
    load_scenario,
    loop_shape,
    pd_gains,
    read_mcap,
    run,
    scenario_path,
    scenarios,
)

__all__ = [
    "ConfigError",
    "DcmPd",
    "EulerAnglePd",
    "EulerAxisPd",
    "Fsw",
    "Pid",
    "Plant",
    "Pwpf",
    "QuaternionPd",
    "Run",
    "Scenario",
    "ScenarioError",
    "StepOutput",
    "TimeOptimalAxis",
    "TimeOptimalSlew",
    "WheelDistribution",
    "Whecon",
    "__version__",
    "cli_main",
    "load_scenario",
    "loop_shape",
    "pd_gains",
    "read_mcap",
    "run",
    "scenario_path",
    "scenarios",
]
