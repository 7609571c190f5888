//! Edge types of the `[fsw]` sections of the geostationary and spinning missions: the
//! thrusters' modulators, the apogee boost, the momentum wheel with its bias loops and
//! the spin-stabilised modes, in the file's units (converted by
//! [`crate::resolve::fsw_mission`]). Keys are described as in [`super::edge`].

use schemars::JsonSchema;
use serde::{Deserialize, Serialize};

use super::schema::{closed, ge, gt};

macro_rules! defaults {
    ($ty:ident { $($field:ident : $value:expr),* $(,)? }) => {
        impl Default for $ty {
            fn default() -> Self {
                Self { $($field: $value),* }
            }
        }
    };
}

/// `[fsw.thrusters]`: the flight software uses `[[spacecraft.thrusters]]` (absent: it
/// does not).
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct Thrusters {
    /// Per-axis PWPF of the three-axis thruster modes (Sidi §9.3.2; absent: on-times
    /// straight from the torque command, Sidi §9.2.2).
    #[serde(default)]
    pub pwpf: Option<Pwpf>,
    /// Pulse-width modulator of the modes flying `thrusters = "pwm"` (Sidi §9.4).
    #[serde(default)]
    pub pwm: Pwm,
}

/// `[fsw.thrusters.pwm]`: one pulse per body axis and sample at the torque level `F Δ`
/// of one thruster about the axis; the minimum pulse is the thrusters' minimum on-time.
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields, default)]
pub struct Pwm {
    /// Pulse-width law.
    pub law: PwmLaw,
}

/// A pulse-width law.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize, JsonSchema)]
#[serde(rename_all = "snake_case")]
pub enum PwmLaw {
    /// `tp = T_sam tor/(F Δ)`: the momentum of a zero-order hold, steady-state error
    /// `D/K` (Eq. 9.4.6, the book's recommendation).
    #[default]
    MomentumMatched,
    /// `tp = tor/(F Δ)`, the command read as an impulse over 1 s: steady-state error
    /// `D T_sam/K` (Eq. 9.4.4).
    UnitImpulse,
}

/// `[fsw.thrusters.pwpf]`: pulse-width pulse-frequency modulator of each body axis
/// (Sidi §9.3.2, Fig. 9.3.4); input and thresholds in N·m of axis torque.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct Pwpf {
    /// Filter gain `K_p` [-].
    #[schemars(extend("x-unit" = "-"), transform = gt(0.0))]
    pub gain: f64,
    /// Filter time constant `τ` \[s\].
    #[schemars(extend("x-unit" = "s"), transform = gt(0.0))]
    pub time_constant_s: f64,
    /// Schmitt-trigger on-threshold `U_on` [N·m].
    #[schemars(extend("x-unit" = "N·m"), transform = gt(0.0))]
    pub u_on_nm: f64,
    /// Schmitt-trigger off-threshold `U_off`, below `u_on_nm` [N·m].
    #[schemars(extend("x-unit" = "N·m"), transform = ge(0.0))]
    pub u_off_nm: f64,
}

/// `[fsw.apogee_boost]`: the burn the flight software ends by its delta-V (Sidi §1.2,
/// Table 1.1 events 13-14); thrust and I_sp are `[spacecraft.engine]`'s, the start
/// mass `spacecraft.mass_kg`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct ApogeeBoost {
    /// Velocity increment of each burn until a `load_burn` telecommand replaces it [m/s].
    #[schemars(extend("x-unit" = "m/s"), transform = gt(0.0))]
    pub delta_v_m_s: f64,
    /// Longest burn \[s\].
    #[serde(default = "default_max_burn_s")]
    #[schemars(extend("x-unit" = "s"), transform = gt(0.0))]
    pub max_duration_s: f64,
}

fn default_max_burn_s() -> f64 {
    3600.0
}

/// `[fsw.momentum_wheel]`: the momentum wheel of a momentum-bias spacecraft and the
/// loops of `wheel_run_up`, `station_keeping` and `normal` (Sidi §1.2, Ch. 8).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct MomentumWheel {
    /// Which of `[[spacecraft.wheels]]`, from 0; its axis on ±Y_B [-].
    #[serde(default)]
    #[schemars(extend("x-unit" = "-"))]
    pub wheel: usize,
    /// Nominal momentum along the wheel's axis; the bias must point along −Y_B (Sidi
    /// §1.2.1: −35 with the axis on +Y_B) [N·m·s].
    #[schemars(extend("x-unit" = "N·m·s"))]
    pub nominal_momentum_nms: f64,
    /// Run-up torque, within the wheel's limit (Table 1.1 events 33-34: 35 N·m·s in
    /// 15 min) [N·m].
    #[schemars(extend("x-unit" = "N·m"), transform = gt(0.0))]
    pub run_up_torque_nm: f64,
    /// Pitch loop on the wheel.
    #[serde(default)]
    pub pitch: PitchLoop,
    /// WHECON roll/yaw law, designed from its specification (Sidi §8.3.2).
    #[serde(default)]
    pub whecon: Whecon,
    /// Momentum dumping by thruster pulses (Sidi §8.7.4).
    pub dumping: Dumping,
    /// Impulse bit of the integrating modulators of the bias modes [N·m·s].
    #[serde(default = "default_bit_nms")]
    #[schemars(extend("x-unit" = "N·m·s"), transform = gt(0.0))]
    pub modulator_bit_nms: f64,
}

fn default_bit_nms() -> f64 {
    0.02
}

/// `[fsw.momentum_wheel.pitch]`: pitch loop (Sidi §8.7.4, Eq. 8.8.10), gains
/// `K_y = I_y ω_n²`, `k_yd = 2 ζ ω_n I_y`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields, default)]
pub struct PitchLoop {
    /// Natural frequency ω_n [rad/s].
    #[schemars(extend("x-unit" = "rad/s"), transform = gt(0.0))]
    pub natural_frequency_rad_s: f64,
    /// Damping ratio ζ [-].
    #[schemars(extend("x-unit" = "-"), transform = gt(0.0))]
    pub damping: f64,
    /// Corner of the two-pole earth-sensor pitch filter [rad/s].
    #[schemars(extend("x-unit" = "rad/s"), transform = gt(0.0))]
    pub filter_corner_rad_s: f64,
}

defaults!(PitchLoop { natural_frequency_rad_s: 0.05, damping: 0.7, filter_corner_rad_s: 0.3 });

/// `[fsw.momentum_wheel.whecon]`: the WHECON design specification of Sidi §8.3.2 (the
/// gains follow from it, the bias and the orbit rate).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields, default)]
pub struct Whecon {
    /// Largest constant roll disturbance torque T_dx [N·m].
    #[schemars(extend("x-unit" = "N·m"), transform = gt(0.0))]
    pub roll_torque_nm: f64,
    /// Allowed steady roll error φ_ss under T_dx \[deg\].
    #[schemars(extend("x-unit" = "deg"), transform = gt(0.0))]
    pub roll_error_deg: f64,
    /// Damping ratio of both closed-loop pole pairs [-].
    #[schemars(extend("x-unit" = "-"), transform = closed(0.0, 1.0))]
    pub damping: f64,
    /// Corner of the earth-sensor filter `1/(1 + s/ω_c)²` [rad/s].
    #[schemars(extend("x-unit" = "rad/s"), transform = gt(0.0))]
    pub filter_corner_rad_s: f64,
    /// Orbit rate ω_o of the design (absent: the mean motion of `[orbit]`; give the GEO
    /// rate 7.2921e-5 when the scenario starts in the transfer orbit) [rad/s].
    #[schemars(extend("x-unit" = "rad/s"), transform = gt(0.0))]
    pub orbit_rate_rad_s: Option<f64>,
}

defaults!(Whecon {
    roll_torque_nm: 5e-6,
    roll_error_deg: 0.05,
    damping: 0.7,
    filter_corner_rad_s: 0.2,
    orbit_rate_rad_s: None,
});

/// `[fsw.momentum_wheel.dumping]`: thruster pulses that keep the wheel near its nominal
/// momentum (Sidi §8.7.4).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct Dumping {
    /// Excess momentum that starts dumping [N·m·s].
    #[schemars(extend("x-unit" = "N·m·s"), transform = gt(0.0))]
    pub start_nms: f64,
    /// Excess momentum that stops it (below `start_nms`) [N·m·s].
    #[schemars(extend("x-unit" = "N·m·s"), transform = ge(0.0))]
    pub stop_nms: f64,
    /// Largest momentum removed by one pulse [N·m·s].
    #[serde(default = "default_max_impulse_nms")]
    #[schemars(extend("x-unit" = "N·m·s"), transform = gt(0.0))]
    pub max_impulse_nms: f64,
    /// Time between pulses \[s\].
    #[serde(default = "default_pulse_interval_s")]
    #[schemars(extend("x-unit" = "s"), transform = gt(0.0))]
    pub pulse_interval_s: f64,
}

fn default_max_impulse_nms() -> f64 {
    0.1
}
fn default_pulse_interval_s() -> f64 {
    60.0
}

/// `[fsw.spin]`: the spin-stabilised modes (Sidi Ch. 6), about +Z_B.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct Spin {
    /// Spin rate of `spin_up` and `spin_delta_v`, and the nominal spin of the
    /// precession \[rpm\].
    #[schemars(extend("x-unit" = "rpm"), transform = gt(0.0))]
    pub spin_rate_rpm: f64,
    /// Time constant of the spin-rate loop \[s\].
    #[serde(default = "default_spin_tau_s")]
    #[schemars(extend("x-unit" = "s"), transform = gt(0.0))]
    pub spin_time_constant_s: f64,
    /// Largest spin-up torque [N·m].
    #[schemars(extend("x-unit" = "N·m"), transform = gt(0.0))]
    pub max_spin_torque_nm: f64,
    /// Active nutation control of the spinning burn (Sidi §6.3, Eq. 6.3.1).
    pub anc: Anc,
    /// Bang-bang despin and denutation (Sidi §6.5, Eq. 6.5.5).
    pub despin: Despin,
    /// The precession by kicks (Reasenberg TM98-05), the sun as inertial Z (absent:
    /// none).
    #[serde(default)]
    pub precession: Option<Precession>,
}

fn default_spin_tau_s() -> f64 {
    60.0
}

/// Axes the ANC torques about.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize, JsonSchema)]
#[serde(rename_all = "snake_case")]
pub enum AncAxes {
    /// X_B only.
    X,
    /// Y_B only.
    Y,
    /// X_B and Y_B.
    #[default]
    Both,
}

/// `[fsw.spin.anc]`: active nutation control (Sidi §6.3, Eq. 6.3.1).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct Anc {
    /// Lower corner of the band-pass filter [rad/s].
    #[schemars(extend("x-unit" = "rad/s"), transform = gt(0.0))]
    pub band_low_rad_s: f64,
    /// Upper corner of the band-pass filter [rad/s].
    #[schemars(extend("x-unit" = "rad/s"), transform = gt(0.0))]
    pub band_high_rad_s: f64,
    /// Thruster torque F Δ [N·m].
    #[schemars(extend("x-unit" = "N·m"), transform = gt(0.0))]
    pub torque_nm: f64,
    /// Filtered transverse rate that switches the relay on [deg/s].
    #[schemars(extend("x-unit" = "deg/s"), transform = gt(0.0))]
    pub on_threshold_deg_s: f64,
    /// Filtered transverse rate that switches it off (below `on_threshold_deg_s`) [deg/s].
    #[schemars(extend("x-unit" = "deg/s"), transform = ge(0.0))]
    pub off_threshold_deg_s: f64,
    /// Controlled transverse axes.
    #[serde(default)]
    pub axes: AncAxes,
}

/// `[fsw.spin.despin]`: bang-bang despin and denutation (Sidi §6.5, Eq. 6.5.5).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct Despin {
    /// Thruster torque about each body axis [N·m].
    #[schemars(extend("x-unit" = "N·m"), transform = gt(0.0))]
    pub torque_nm: [f64; 3],
    /// Rate dead zone about each body axis [deg/s].
    #[schemars(extend("x-unit" = "deg/s"), transform = ge(0.0))]
    pub dead_zone_deg_s: [f64; 3],
}

/// Precession schemes of Reasenberg TM98-05.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, JsonSchema)]
#[serde(rename_all = "snake_case")]
pub enum SchemeKind {
    /// Scheme A: a series of small kicks.
    SmallKicks,
    /// Scheme B: pairs of large kicks.
    KickPair,
}

/// Pair schedule of scheme B.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, JsonSchema)]
#[serde(rename_all = "snake_case")]
pub enum PairCycle {
    /// One pair per rotation.
    EveryRotation,
    /// Two pairs per three rotations (memo §V).
    ThreeRotation,
}

/// `[fsw.spin.precession]`: the manoeuvre of `spin_precession` (Reasenberg TM98-05),
/// with the sun as the memo's inertial Z.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct Precession {
    /// The scheme: A (`small_kicks`) or B (`kick_pair`).
    pub scheme: SchemeKind,
    /// The `[[spacecraft.thrusters]]` used as jets (indices from 0); each jet's
    /// transverse torque is its `r × F`, its minimum on-time the largest of theirs [-].
    #[schemars(extend("x-unit" = "-"))]
    pub jets: Vec<usize>,
    /// Time from mode entry to the first kick \[s\].
    #[serde(default = "default_lead_s")]
    #[schemars(extend("x-unit" = "s"), transform = gt(0.0))]
    pub lead_time_s: f64,
    /// Kick angle ν (`small_kicks`) \[deg\].
    #[serde(default)]
    #[schemars(extend("x-unit" = "deg"), transform = closed(0.0, 90.0))]
    pub kick_angle_deg: Option<f64>,
    /// Mean precession per rotation (`small_kicks`) \[deg\].
    #[serde(default)]
    #[schemars(extend("x-unit" = "deg"), transform = gt(0.0))]
    pub precession_per_rotation_deg: Option<f64>,
    /// Number of kick intervals flown (`small_kicks`) [-].
    #[serde(default)]
    #[schemars(extend("x-unit" = "-"), transform = gt(0.0))]
    pub intervals: Option<usize>,
    /// Separation of the two kicks in rotations (`kick_pair`) [-].
    #[serde(default)]
    #[schemars(extend("x-unit" = "-"), transform = gt(0.0))]
    pub separation_rotations: Option<f64>,
    /// Precession of each pair (`kick_pair`) \[deg\].
    #[serde(default)]
    #[schemars(extend("x-unit" = "deg"), transform = gt(0.0))]
    pub precession_per_pair_deg: Option<f64>,
    /// Pair schedule (`kick_pair`).
    #[serde(default)]
    pub cycle: Option<PairCycle>,
}

fn default_lead_s() -> f64 {
    60.0
}
