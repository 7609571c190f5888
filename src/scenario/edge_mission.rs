//! Edge types of the `[fsw]` sections of the geostationary and spinning missions: the
//! thrusters' modulators, the apogee boost, the momentum wheel with its bias loops and
//! the spin-stabilised modes, in the file's units (converted by
//! [`super::fsw_mission`]). Their keys are in [`super::keys::KEYS`].

use serde::{Deserialize, Serialize};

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
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Thrusters {
    /// Per-axis PWPF of the three-axis thruster modes (absent: on-times straight from
    /// the torque command, Sidi §9.2.2).
    #[serde(default)]
    pub pwpf: Option<Pwpf>,
}

/// `[fsw.thrusters.pwpf]`: pulse-width pulse-frequency modulator of each body axis
/// (Sidi §9.3.2, Fig. 9.3.4); input and thresholds in N·m of axis torque.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Pwpf {
    /// Filter gain `K_p` [-].
    pub gain: f64,
    /// Filter time constant `τ` [s].
    pub time_constant_s: f64,
    /// Schmitt-trigger on-threshold `U_on` [N·m].
    pub u_on_nm: f64,
    /// Schmitt-trigger off-threshold `U_off`, below `u_on_nm` [N·m].
    pub u_off_nm: f64,
}

/// `[fsw.apogee_boost]`: the burn the flight software ends by its delta-V (Sidi §1.2,
/// Table 1.1 events 13-14); thrust and I_sp are `[spacecraft.engine]`'s, the start
/// mass `spacecraft.mass_kg`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ApogeeBoost {
    /// Velocity increment of each burn until a `load_burn` telecommand replaces it [m/s].
    pub delta_v_m_s: f64,
    /// Longest burn [s].
    #[serde(default = "default_max_burn_s")]
    pub max_duration_s: f64,
}

fn default_max_burn_s() -> f64 {
    3600.0
}

/// `[fsw.momentum_wheel]`: the momentum wheel of a momentum-bias spacecraft and the
/// loops of `wheel_run_up`, `station_keeping` and `normal` (Sidi §1.2, Ch. 8).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct MomentumWheel {
    /// Which of `[[spacecraft.wheels]]`, from 0.
    #[serde(default)]
    pub wheel: usize,
    /// Nominal momentum along the wheel's axis [N·m·s] (Sidi §1.2.1: −35 with the axis
    /// on +Y_B, the bias along −Y_B).
    pub nominal_momentum_nms: f64,
    /// Run-up torque [N·m] (Table 1.1 events 33-34: 35 N·m·s in 15 min).
    pub run_up_torque_nm: f64,
    /// Pitch loop on the wheel.
    #[serde(default)]
    pub pitch: PitchLoop,
    /// WHECON roll/yaw law, designed from its specification.
    #[serde(default)]
    pub whecon: Whecon,
    /// Momentum dumping by thruster pulses.
    pub dumping: Dumping,
    /// Impulse bit of the integrating modulators of the bias modes [N·m·s].
    #[serde(default = "default_bit_nms")]
    pub modulator_bit_nms: f64,
}

fn default_bit_nms() -> f64 {
    0.02
}

/// `[fsw.momentum_wheel.pitch]`: pitch loop (Sidi §8.7.4, Eq. 8.8.10), gains
/// `K_y = I_y ω_n²`, `k_yd = 2 ζ ω_n I_y`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct PitchLoop {
    /// Natural frequency ω_n [rad/s].
    pub natural_frequency_rad_s: f64,
    /// Damping ratio ζ [-].
    pub damping: f64,
    /// Corner of the two-pole earth-sensor pitch filter [rad/s].
    pub filter_corner_rad_s: f64,
}

defaults!(PitchLoop { natural_frequency_rad_s: 0.05, damping: 0.7, filter_corner_rad_s: 0.3 });

/// `[fsw.momentum_wheel.whecon]`: the WHECON design specification of Sidi §8.3.2 (the
/// gains follow from it, the bias and the orbit rate).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct Whecon {
    /// Largest constant roll disturbance torque T_dx [N·m].
    pub roll_torque_nm: f64,
    /// Allowed steady roll error φ_ss [deg].
    pub roll_error_deg: f64,
    /// Damping ratio of both closed-loop pole pairs [-].
    pub damping: f64,
    /// Corner of the earth-sensor filter `1/(1 + s/ω_c)²` [rad/s].
    pub filter_corner_rad_s: f64,
    /// Orbit rate ω_o of the design [rad/s] (absent: the mean motion of `[orbit]`; give
    /// the GEO rate 7.2921e-5 when the scenario starts in the transfer orbit).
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
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Dumping {
    /// Excess momentum that starts dumping [N·m·s].
    pub start_nms: f64,
    /// Excess momentum that stops it (below `start_nms`) [N·m·s].
    pub stop_nms: f64,
    /// Largest momentum removed by one pulse [N·m·s].
    #[serde(default = "default_max_impulse_nms")]
    pub max_impulse_nms: f64,
    /// Time between pulses [s].
    #[serde(default = "default_pulse_interval_s")]
    pub pulse_interval_s: f64,
}

fn default_max_impulse_nms() -> f64 {
    0.1
}
fn default_pulse_interval_s() -> f64 {
    60.0
}

/// `[fsw.spin]`: the spin-stabilised modes (Sidi Ch. 6), about +Z_B.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Spin {
    /// Spin rate of `spin_up` and `spin_delta_v`, and the nominal spin of the
    /// precession [rpm].
    pub spin_rate_rpm: f64,
    /// Time constant of the spin-rate loop [s].
    #[serde(default = "default_spin_tau_s")]
    pub spin_time_constant_s: f64,
    /// Largest spin-up torque [N·m].
    pub max_spin_torque_nm: f64,
    /// Active nutation control of the spinning burn.
    pub anc: Anc,
    /// Bang-bang despin and denutation.
    pub despin: Despin,
    /// The precession by kicks (absent: none).
    #[serde(default)]
    pub precession: Option<Precession>,
}

fn default_spin_tau_s() -> f64 {
    60.0
}

/// Axes the ANC torques about.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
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
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Anc {
    /// Lower corner of the band-pass filter [rad/s].
    pub band_low_rad_s: f64,
    /// Upper corner of the band-pass filter [rad/s].
    pub band_high_rad_s: f64,
    /// Thruster torque F Δ [N·m].
    pub torque_nm: f64,
    /// Filtered transverse rate that switches the relay on [deg/s].
    pub on_threshold_deg_s: f64,
    /// Filtered transverse rate that switches it off (below `on_threshold_deg_s`) [deg/s].
    pub off_threshold_deg_s: f64,
    /// Controlled axes.
    #[serde(default)]
    pub axes: AncAxes,
}

/// `[fsw.spin.despin]`: bang-bang despin and denutation (Sidi §6.5, Eq. 6.5.5).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Despin {
    /// Thruster torque about each body axis [N·m].
    pub torque_nm: [f64; 3],
    /// Rate dead zone about each body axis [deg/s].
    pub dead_zone_deg_s: [f64; 3],
}

/// Precession schemes of Reasenberg TM98-05.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum SchemeKind {
    /// Scheme A: a series of small kicks.
    SmallKicks,
    /// Scheme B: pairs of large kicks.
    KickPair,
}

/// Pair schedule of scheme B.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum PairCycle {
    /// One pair per rotation.
    EveryRotation,
    /// Two pairs per three rotations (memo §V).
    ThreeRotation,
}

/// `[fsw.spin.precession]`: the manoeuvre of `spin_precession` (Reasenberg TM98-05),
/// with the sun as the memo's inertial Z.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Precession {
    /// The scheme.
    pub scheme: SchemeKind,
    /// The `[[spacecraft.thrusters]]` used as jets (indices from 0); each jet's
    /// transverse torque is its `r × F`, its minimum on-time the largest of theirs.
    pub jets: Vec<usize>,
    /// Time from mode entry to the first kick [s].
    #[serde(default = "default_lead_s")]
    pub lead_time_s: f64,
    /// Kick angle ν (`small_kicks`) [deg].
    #[serde(default)]
    pub kick_angle_deg: Option<f64>,
    /// Mean precession per rotation (`small_kicks`) [deg].
    #[serde(default)]
    pub precession_per_rotation_deg: Option<f64>,
    /// Number of kick intervals (`small_kicks`).
    #[serde(default)]
    pub intervals: Option<usize>,
    /// Separation of the two kicks in rotations (`kick_pair`) [-].
    #[serde(default)]
    pub separation_rotations: Option<f64>,
    /// Precession of each pair (`kick_pair`) [deg].
    #[serde(default)]
    pub precession_per_pair_deg: Option<f64>,
    /// Pair schedule (`kick_pair`).
    #[serde(default)]
    pub cycle: Option<PairCycle>,
}

fn default_lead_s() -> f64 {
    60.0
}
