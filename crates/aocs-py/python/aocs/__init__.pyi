"""Type stubs of the aocs package (the native module aocs._aocs re-exported).

Conventions: quaternions are scalar last ``[q1, q2, q3, q4]`` and map reference
(inertial) components into body components (Sidi Eq. A.4.15); arrays are SI unless
their name carries a unit suffix; mode names are snake_case.
"""

import os
from typing import Any, Literal, Mapping, Optional, Sequence, Tuple, TypedDict, Union

import numpy as np
import numpy.typing as npt

__version__: str

Array = npt.NDArray[np.float64]
Vector = Union[Sequence[float], npt.ArrayLike]
"""Three numbers (a list, tuple or numpy array)."""
ScalarOrVector = Union[float, Vector]
"""A number (the same on every axis) or three per-axis numbers."""
QuaternionLike = Union[Sequence[float], npt.ArrayLike]
"""Four numbers, scalar last."""
FeedForward = Literal["none", "rate", "rate_and_acceleration"]
LawStatus = Literal["nominal", "saturated", "held_non_finite"]

class ConfigError(ValueError):
    """A configuration value failed its check (also a ValueError)."""

    parameter: str
    """The argument or dotted key at fault."""
    problem: str
    """What was wrong with it, e.g. ``"must be > 0"``."""

def pd_gains(inertia: ScalarOrVector, wn: ScalarOrVector, zeta: ScalarOrVector) -> Tuple[Array, Array]:
    """``(k, kd)`` per axis, Sidi Eq. 7.6.7: ``K = I wn**2``, ``K_d = 2 zeta wn I``."""

def loop_shape(inertia: ScalarOrVector, k: ScalarOrVector, kd: ScalarOrVector) -> Tuple[Array, Array]:
    """``(wn, zeta)`` per axis of PD gains, the inverse of :func:`pd_gains`."""

class LawOutput(TypedDict):
    """Every term of one attitude-law step, body axes."""

    error: Array
    relative_rate: Array
    proportional: Array
    derivative: Array
    rate_feed_forward: Array
    acceleration_feed_forward: Array
    unsaturated: Array
    torque: Array
    error_angle: float
    scale: float
    status: LawStatus

class _QuaternionDrivenLaw:
    def __init__(
        self,
        *,
        k: ScalarOrVector,
        kd: ScalarOrVector,
        inertia: ScalarOrVector,
        torque_limit: Optional[ScalarOrVector] = None,
        feed_forward: FeedForward = "none",
    ) -> None:
        """Raises ConfigError naming ``k``, ``kd``, ``inertia``, ``torque_limit`` or ``feed_forward``."""
    def step(
        self,
        attitude: QuaternionLike,
        target: QuaternionLike,
        body_rate: Vector,
        reference_rate: Optional[Vector] = None,
        command_rate: Optional[Vector] = None,
        command_acceleration: Optional[Vector] = None,
    ) -> LawOutput:
        """One step; ``out["torque"]`` [N m] is the command."""
    @property
    def k(self) -> Array:
        """Proportional gain per axis [N m/rad]."""
    @property
    def kd(self) -> Array:
        """Derivative gain per axis [N m s/rad]."""
    @property
    def inertia(self) -> Array:
        """Principal inertias [kg m^2]."""

class QuaternionPd(_QuaternionDrivenLaw):
    """Quaternion error law, Sidi Eq. 7.2.15 (stabilising rate sign)."""

class DcmPd(_QuaternionDrivenLaw):
    """Direction-cosine error-matrix law, Sidi Eq. 7.2.10."""

class EulerAxisPd(_QuaternionDrivenLaw):
    """Euler-axis law, Sidi Eq. 7.2.12."""

class EulerAnglePd:
    """Euler-angle law, Sidi Eq. 7.2.2, for small angles."""

    def __init__(
        self,
        *,
        k: ScalarOrVector,
        kd: ScalarOrVector,
        inertia: ScalarOrVector,
        sequence: Literal["123", "132", "213", "231", "312", "321"] = "321",
        torque_limit: Optional[ScalarOrVector] = None,
        feed_forward: FeedForward = "none",
    ) -> None: ...
    def step(
        self,
        angles: Vector,
        command: Vector,
        body_rate: Vector,
        reference_rate: Optional[Vector] = None,
        command_rate: Optional[Vector] = None,
        command_acceleration: Optional[Vector] = None,
    ) -> LawOutput:
        """One step from measured and commanded ``[roll, pitch, yaw]`` [rad]."""
    def angles_of(self, attitude: QuaternionLike) -> Array:
        """``[roll, pitch, yaw]`` [rad] of a quaternion in this law's sequence."""

class PidOutput(TypedDict):
    proportional: float
    integral: float
    derivative: float
    unsaturated: float
    output: float
    status: Literal["nominal", "saturated", "restarted", "held_non_finite"]

class Pid:
    """Single-axis PID with derivative on the measurement and clamping anti-windup."""

    def __init__(
        self,
        *,
        kp: float,
        ki: float = 0.0,
        kd: float = 0.0,
        output_limit: float,
        integral_limit: Optional[float] = None,
    ) -> None: ...
    def step(self, setpoint: float, measurement: float, dt: float) -> PidOutput: ...
    def reset(self) -> None: ...

class SensorFrame(TypedDict, total=False):
    """What :meth:`Fsw.step` reads (any object with these attributes works too)."""

    time: float
    gyro: Optional[Vector]
    star_tracker: Optional[QuaternionLike]
    sun: Optional[Vector]
    coarse_sun: Optional[Vector]
    earth: Optional[Sequence[float]]
    magnetometer: Optional[Vector]
    wheel_speed: Sequence[Optional[float]]
    navigation: Optional[Mapping[str, Vector]]

class Commands(TypedDict):
    wheel_torque: Array
    thruster_on_time: Array
    dipole: Array
    engine_on: bool

class Telemetry(TypedDict):
    time: float
    mode: str
    time_in_mode: float
    estimator_initialised: bool
    attitude: Array
    rate: Array
    gyro_bias: Array
    attitude_sigma: Array
    updates: dict[str, Any]
    target: Array
    error_quaternion: Array
    attitude_error: Array
    error_angle: float
    law: LawOutput
    torque_command: Array
    wheel_momentum: Array
    faults: list[str]
    events: list[dict[str, Any]]
    events_dropped: int

class StepOutput:
    """What one :meth:`Fsw.step` returns."""

    @property
    def commands(self) -> Commands: ...
    @property
    def telemetry(self) -> Telemetry: ...

class Fsw:
    """The flight software, from the serde form of ``FswConfig`` (or the example)."""

    def __init__(self, config: Optional[Mapping[str, Any]] = None) -> None: ...
    @staticmethod
    def example_config() -> dict[str, Any]:
        """The example three-axis configuration as a dict."""
    def step(self, sensors: Union[SensorFrame, Any], telecommands: Optional[Sequence[Mapping[str, Any]]] = None) -> StepOutput:
        """One FSW cycle."""
    @property
    def mode(self) -> str: ...
    @property
    def period(self) -> float: ...
    @property
    def config(self) -> dict[str, Any]: ...

class Reading(TypedDict):
    valid: bool
    time: float
    value: Any

class PlantSensors(TypedDict):
    time: float
    rate_gyros: list[Reading]
    star_trackers: list[Reading]
    tachometers: list[Reading]

class PlantHistory(TypedDict):
    t: Array
    attitude_q: Array
    body_rate: Array
    angular_momentum: Array
    kinetic_energy: Array
    wheel_speed: Array

class Plant:
    """The simulation plant (truth model), from a dict with the scenario's keys."""

    def __init__(self, config: Mapping[str, Any]) -> None: ...
    def step(self, dt: float, wheel_torque: Optional[Vector] = None) -> None: ...
    def propagate(self, dt: float, steps: int, wheel_torque: Optional[Vector] = None) -> PlantHistory:
        """``steps`` steps without the GIL; the truth at the start and after each step."""
    def sense(self) -> PlantSensors: ...
    @property
    def time(self) -> float: ...
    @property
    def attitude_q(self) -> Array: ...
    @property
    def body_rate(self) -> Array: ...
    @property
    def wheel_speed(self) -> Array: ...
    @property
    def angular_momentum(self) -> Array: ...
    @property
    def kinetic_energy(self) -> float: ...
    @property
    def position(self) -> Array: ...
    @property
    def velocity(self) -> Array: ...
    @property
    def wheel_count(self) -> int: ...

class ScenarioError(ValueError):
    """A scenario that cannot be read, parsed or validated; the message is the CLI's."""

    file: str
    line: int
    col: int
    key: str
    message: str

class Scenario:
    """A validated scenario (the runner's TOML schema)."""

    def with_overrides(self, overrides: Mapping[str, Any]) -> "Scenario":
        """A changed, validated copy; keys are the schema's dotted keys."""
    @property
    def name(self) -> str: ...
    @property
    def file(self) -> str: ...
    @property
    def text(self) -> str: ...
    @property
    def has_ci(self) -> bool: ...

PathLike = Union[str, "os.PathLike[str]"]

def load_scenario(path_or_toml_text: PathLike) -> Scenario:
    """Loads and validates a scenario from a path or TOML text (a string with a newline)."""

class Run:
    """Time histories (one row per log sample) and the summary of a run."""

    @property
    def t(self) -> Array: ...
    @property
    def quaternion(self) -> Array: ...
    @property
    def body_rate(self) -> Array: ...
    @property
    def attitude_error_deg(self) -> Array: ...
    @property
    def wheel_speed_rpm(self) -> Array: ...
    @property
    def thruster_on_time(self) -> Array: ...
    @property
    def mode(self) -> list[str]: ...
    @property
    def events(self) -> list[dict[str, Any]]: ...
    @property
    def summary(self) -> Optional[dict[str, Any]]: ...
    @property
    def exit_code(self) -> Optional[int]: ...

def run(
    scenario: Union[Scenario, PathLike],
    overrides: Optional[Mapping[str, Any]] = None,
    *,
    seed: Optional[int] = None,
    ci: bool = False,
    duration: Optional[float] = None,
    mcap: Optional[PathLike] = None,
) -> Run:
    """Runs a scenario closed loop as ``aocs run`` does, without holding the GIL."""

def read_mcap(path: PathLike) -> Run:
    """The arrays of a run from its MCAP file (and the summary.json beside it, if any)."""
