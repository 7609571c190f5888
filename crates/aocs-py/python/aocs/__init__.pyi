"""Type stubs of the aocs package (the native module aocs._aocs re-exported).

Conventions: quaternions are scalar last ``[q1, q2, q3, q4]`` and map reference
(inertial) components into body components (Sidi Eq. A.4.15); arrays are SI unless
their name carries a unit suffix; mode names are snake_case.
"""

import os
import pathlib
from typing import Any, Callable, Literal, Mapping, Optional, Sequence, Tuple, TypedDict, Union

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

SlewRegion = Literal["linear", "bang_bang", "delay_compensated", "held_non_finite"]

class AxisSlewOutput(TypedDict):
    torque: float
    unclamped: float
    switching_error: float
    region: SlewRegion

class TimeOptimalAxis:
    """Quasi-time-optimal single-axis controller, Sidi §7.6 (Figs. 7.6.2 and 7.6.8)."""

    def __init__(
        self,
        *,
        inertia: float,
        torque_max: float,
        wn: float,
        zeta: float,
        margin: float = 0.0,
        delay: float = 0.0,
    ) -> None:
        """Raises ConfigError naming ``inertia``, ``torque_max``, ``wn``, ``zeta``, ``margin`` or ``delay``."""
    def step(self, error: float, error_rate: float) -> AxisSlewOutput:
        """One step from ``e = phi_com - phi`` [rad] and its rate [rad/s]."""
    @property
    def k(self) -> float:
        """Linear-range proportional gain K [N m/rad]."""
    @property
    def kd(self) -> float:
        """Linear-range derivative gain K_d [N m s/rad]."""

class SlewOutput(TypedDict):
    torque: Array
    unclamped: Array
    switching_error: Array
    region: list[SlewRegion]

class TimeOptimalSlew:
    """Three independent quasi-time-optimal body axes for a three-axis slew, Sidi §7.6."""

    def __init__(
        self,
        *,
        inertia: ScalarOrVector,
        torque_max: ScalarOrVector,
        wn: float,
        zeta: float,
        margin: float = 0.0,
        delay: float = 0.0,
    ) -> None: ...
    def step(self, error: Vector, error_rate: Vector) -> SlewOutput:
        """One step from the per-axis errors [rad] and error rates ``w_com - w`` [rad/s]."""
    @staticmethod
    def rotation_error(attitude: QuaternionLike, target: QuaternionLike) -> Array:
        """Rotation vector [rad] of the error quaternion, the short way round, body axes."""

class RollYawCommand(TypedDict):
    torque_x: float
    torque_z: float
    status: Literal["valid", "rejected"]

class Whecon:
    """WHECON roll/yaw control without a yaw measurement, Sidi §8.3.2."""

    def __init__(self, *, kx: float, kxd: float, a_psi: float, filter_corner: float = 0.2) -> None:
        """Raises ConfigError naming ``kx``, ``kxd``, ``a_psi`` or ``filter_corner``."""
    @staticmethod
    def design(
        *,
        roll_inertia: float,
        yaw_inertia: float,
        momentum_bias: float,
        orbit_rate: float,
        torque_x: float,
        roll_error: float,
        damping: float,
        filter_corner: float = 0.2,
    ) -> "Whecon":
        """The closed-form §8.3.2 design for xi_1 = xi_2 = ``damping``."""
    def step(self, roll: float, dt: float) -> RollYawCommand:
        """One step from the earth-sensor roll [rad] over ``dt`` [s]."""
    @property
    def kx(self) -> float:
        """Roll gain k_x [N m/rad]."""
    @property
    def kxd(self) -> float:
        """Roll-rate gain k_xd [N m s/rad]."""
    @property
    def a_psi(self) -> float:
        """Yaw coupling a_psi [-]."""
    @property
    def filter_corner(self) -> float:
        """Earth-sensor filter corner [rad/s]."""
    @property
    def natural_frequencies(self) -> Optional[Tuple[float, float]]:
        """Closed-loop natural frequencies (low, high) [rad/s] of a designed law."""

class PwpfOutput(TypedDict):
    on_time: float
    state: int
    switches: int
    invalid: bool

class Pwpf:
    """Pulse-width pulse-frequency modulator with exact switching, Sidi §9.3.2."""

    def __init__(self, *, gain: float, time_constant: float, u_on: float, u_off: float, u_max: float) -> None:
        """Raises ConfigError naming ``gain``, ``time_constant``, ``u_on``, ``u_off`` or ``u_max``."""
    def step(self, input: float, dt: float) -> PwpfOutput:
        """Advances by ``dt`` [s] with ``input`` held; ``on_time`` [s] is signed."""
    def time_to_switch(self, input: float) -> Optional[float]:
        """Time [s] to the next switch for a constant input, or None."""
    @property
    def dead_zone(self) -> float:
        """``u_on / K``, Eq. 9.3.1."""
    @property
    def saturation_input(self) -> float:
        """``u_max + u_off / K``."""
    @property
    def filter_output(self) -> float:
        """Filter output V."""
    @property
    def trigger(self) -> int:
        """Trigger state -1, 0 or 1."""

WheelSaturation = Literal["scale_vector", "clip_each"]

class WheelCommand(TypedDict):
    momentum_rate: Array
    saturated: bool
    input_invalid: bool

class WheelDistribution:
    """Minimum-norm wheel torque distribution, Sidi §7.3.4 (Eq. 7.3.26)."""

    def __init__(
        self, *, axes: Sequence[Vector], max_torque: Union[float, Sequence[float]], saturation: WheelSaturation = "scale_vector"
    ) -> None:
        """Raises ConfigError naming ``axes``, ``max_torque`` or ``saturation``."""
    @staticmethod
    def pyramid(*, beta: float, max_torque: float, saturation: WheelSaturation = "scale_vector") -> "WheelDistribution":
        """The four skewed wheels of Fig. 7.3.5, tilted by ``beta`` [rad]."""
    def step(self, torque_body: Vector, null_space_rate: Optional[Sequence[float]] = None) -> WheelCommand:
        """Distributes a body torque [N m]; ``momentum_rate`` is the wheel command."""
    def set_failed(self, index: int, failed: bool = True) -> None:
        """Marks a wheel failed (or repaired) and redistributes."""
    def body_torque(self, momentum_rate: Sequence[float]) -> Array:
        """``-W momentum_rate`` [N m]."""
    def body_momentum(self, wheel_momentum: Sequence[float]) -> Array:
        """``W h`` [N m s]."""
    def null_space_component(self, wheel_momentum: Sequence[float]) -> Array:
        """``P h`` [N m s]."""
    @property
    def distribution(self) -> Array:
        """``W+`` (N x 3)."""
    @property
    def null_projector(self) -> Array:
        """``1 - W+ W`` (N x N)."""
    @property
    def axes(self) -> Array:
        """Unit spin axes (N x 3)."""
    @property
    def max_torque(self) -> Array:
        """Torque limit per wheel [N m]."""
    @property
    def failed(self) -> list[bool]:
        """Failure flag per wheel."""
    @property
    def saturation(self) -> WheelSaturation:
        """Saturation handling."""
    @property
    def count(self) -> int:
        """Number of wheels."""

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
    thruster_branch: str

class Telemetry(TypedDict):
    time: float
    mode: str
    time_in_mode: float
    estimator_initialised: bool
    attitude: Array
    rate: Array
    gyro_bias: Array
    attitude_sigma: Array
    gyro_bias_sigma: Array
    updates: dict[str, Any]
    target: Array
    error_quaternion: Array
    attitude_error: Array
    error_angle: float
    law: LawOutput
    torque_command: Array
    wheels_saturated: bool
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
    def from_scenario(scenario: Union[Scenario, PathLike], ci: bool = False) -> Fsw:
        """The flight software of a scenario, built as ``aocs run`` builds it."""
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
    @staticmethod
    def from_scenario(scenario: Union["Scenario", "PathLike"], seed: Optional[int] = None) -> "Plant":
        """The plant of a whole scenario, as the runner builds it (noise seed default ``sim.seed``)."""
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
    """Loads and validates a scenario from a path, a shipped scenario's name or TOML text
    (a string with a newline)."""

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
    def channels(self) -> dict[str, dict[str, Any]]:
        """Every logged channel by topic: per field (nested fields dotted), an array with
        one row per message (or a list of strings), and ``t`` its log times [s]."""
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
    progress: Union[bool, None, Callable[[float, float, str], Any]] = None,
) -> Run:
    """Runs a scenario closed loop as ``aocs run`` does, without holding the GIL."""

def read_mcap(path: PathLike) -> Run:
    """The arrays of a run from its MCAP file (and the summary.json beside it, if any)."""

def scenarios() -> list[str]:
    """The names of the shipped scenarios, sorted (``aocs run NAME``, :func:`scenario_path`)."""

def scenario_path(name: str) -> pathlib.Path:
    """A file of the shipped scenario ``name``: ``configs/<name>.toml`` of the working
    directory, else the built-in copy written once to ``$XDG_CACHE_HOME/aocs/<version>/``
    (else ``~/.cache/aocs/<version>/``)."""

def cli_main(argv: Sequence[str]) -> int:
    """Runs the ``aocs`` command line on ``argv`` (program name first); returns the exit code."""
