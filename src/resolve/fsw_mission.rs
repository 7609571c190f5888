//! The mission sections of the flight software's configuration (thrusters, apogee
//! engine, momentum wheel, spin) from the scenario's `[fsw]` and `[spacecraft]`.
//! Geometry (thruster torques, wheel axis and inertia, engine thrust) comes from the
//! spacecraft; the gains are designed here with the flight software's own design
//! functions (WHECON: Sidi §8.3.2, [`design_whecon`]).

use aocs_fsw::Vector3;
use aocs_fsw::actuation::{PwpfConfig, Thruster, ThrusterSetConfig};
use aocs_fsw::bias::analysis::{BiasVehicle, BiasVehicleConfig};
use aocs_fsw::bias::pitch::PitchConfig;
use aocs_fsw::bias::whecon::{WheconConfig, WheconSpec, design_whecon};
use aocs_fsw::capacity::MAX_THRUSTERS;
use aocs_fsw::fsw::{EngineConfig, MomentumWheelConfig, PrecessionSetup, SpinConfig, ThrustersConfig};
use aocs_fsw::laws::AxisGains;
use aocs_fsw::momentum::{ThrusterDumpingConfig, UnloadTriggerConfig};
use aocs_fsw::spin::anc::{AncAxes, AncConfig};
use aocs_fsw::spin::despin::DespinConfig;
use aocs_fsw::spin::precession::{MAX_JETS, PairCycle, PrecessionConfig, Scheme};

use super::consistency::{Failure, arguments};
use super::units::{STANDARD_GRAVITY_M_S2, deg, mean_motion, rpm};
use crate::scenario::KeyPath;
use crate::scenario::edge::{ScenarioFile, ThrusterBranch};
use crate::scenario::edge_mission::{self as em, SchemeKind};

fn at(text: &str) -> KeyPath {
    KeyPath::parse(text)
}

fn v3(a: [f64; 3]) -> Vector3 {
    Vector3::new(a[0], a[1], a[2])
}

/// The spacecraft's thrusters in the flight software's form (direction normalised).
fn fsw_thrusters(s: &ScenarioFile) -> Vec<Thruster> {
    s.spacecraft
        .thrusters
        .iter()
        .map(|t| Thruster {
            position: v3(t.position_m),
            direction: v3(t.direction).try_normalize(0.0).unwrap_or_default(),
            force: t.force_n,
        })
        .collect()
}

/// The largest torque one thruster gives about each body axis [N·m]: the PWPF output
/// level `U_m` of that axis, so that a modulator pulse fires one thruster for its time
/// (Sidi §9.3.2 with the selection of §9.2.2).
fn axis_torque(s: &ScenarioFile) -> Result<[f64; 3], Failure> {
    let mut out = [0.0_f64; 3];
    for t in fsw_thrusters(s) {
        for (o, x) in out.iter_mut().zip(t.torque().iter()) {
            *o = o.max(x.abs());
        }
    }
    match out.iter().position(|x| *x <= 0.0) {
        Some(axis) => Err((
            at("spacecraft.thrusters"),
            format!("give no torque about body axis {}", ["X", "Y", "Z"].get(axis).copied().unwrap_or("?")),
        )),
        None => Ok(out),
    }
}

/// `[fsw.thrusters]`: the set (Sidi §9.2) and its PWPF (§9.3.2), or `None`; the
/// thrusters of `branch = "redundant"` (listed after the primary ones) form the
/// redundant set (§1.2.1).
///
/// # Errors
/// Fewer than two thrusters in a set, a set without torque about an axis, or a primary
/// thruster listed after a redundant one.
pub fn thrusters(s: &ScenarioFile, period: f64) -> Result<Option<ThrustersConfig>, Failure> {
    let Some(f) = &s.fsw.thrusters else { return Ok(None) };
    let fitted = fsw_thrusters(s);
    let primary = s.spacecraft.thrusters.iter().take_while(|t| t.branch == ThrusterBranch::Primary).count();
    if let Some(i) = s.spacecraft.thrusters.iter().skip(primary).position(|t| t.branch == ThrusterBranch::Primary) {
        return Err((
            at("spacecraft.thrusters").index(primary + i).key("branch"),
            "is \"primary\" after a \"redundant\" thruster: list the primary set first".to_owned(),
        ));
    }
    let (a, b) = fitted.split_at(primary);
    if a.len() < 2 {
        return Err((at("fsw.thrusters"), "needs two or more primary spacecraft.thrusters".to_owned()));
    }
    if b.len() == 1 {
        return Err((
            at("spacecraft.thrusters").index(primary).key("branch"),
            "a redundant set needs two or more thrusters".to_owned(),
        ));
    }
    let u_max = axis_torque(s)?;
    let min_on_time = s.spacecraft.thrusters.iter().map(|t| t.min_on_time_s).fold(0.0, f64::max);
    let set = |branch: &[Thruster]| {
        let mut thrusters = [Thruster::default(); MAX_THRUSTERS];
        thrusters.iter_mut().zip(branch).for_each(|(o, t)| *o = *t);
        ThrusterSetConfig { count: branch.len(), thrusters, sample_time: period, min_on_time }
    };
    let pwpf = f.pwpf.as_ref().map(|p| {
        u_max.map(|u| PwpfConfig {
            gain: p.gain,
            time_constant: p.time_constant_s,
            u_on: p.u_on_nm,
            u_off: p.u_off_nm,
            u_max: u,
        })
    });
    if let Some(p) = &f.pwpf
        && p.u_off_nm >= p.u_on_nm
    {
        return Err((at("fsw.thrusters.pwpf.u_off_nm"), format!("must be below u_on_nm = {}", p.u_on_nm)));
    }
    Ok(Some(ThrustersConfig { set: set(a), pwpf, redundant: (!b.is_empty()).then(|| set(b)) }))
}

/// `[fsw.apogee_boost]` with `[spacecraft.engine]`: the burn model of the flight software.
///
/// # Errors
/// An apogee boost without an engine.
pub fn engine(s: &ScenarioFile) -> Result<Option<EngineConfig>, Failure> {
    let Some(b) = &s.fsw.apogee_boost else { return Ok(None) };
    let Some(e) = &s.spacecraft.engine else {
        return Err((at("fsw.apogee_boost"), "needs [spacecraft.engine]".to_owned()));
    };
    Ok(Some(EngineConfig {
        thrust: e.thrust_n,
        specific_impulse: e.isp_s,
        standard_gravity: STANDARD_GRAVITY_M_S2,
        initial_mass: s.spacecraft.mass_kg,
        delta_v: b.delta_v_m_s,
        max_duration: b.max_duration_s,
    }))
}

/// The momentum bias `h` of Sidi Ch. 8 [N·m·s]: the wheel momentum is `−h Y_B`, so the
/// wheel axis must be ±Y_B and `h = −(axis·Y_B) h_nominal > 0`.
fn momentum_bias(axis: &Vector3, nominal: f64) -> Result<f64, Failure> {
    let a = axis.try_normalize(0.0).unwrap_or_default();
    if a.y.abs() < (1.0 - 1e-6) {
        return Err((
            at("fsw.momentum_wheel.wheel"),
            "must name a wheel whose axis is along ±Y_B (the pitch axis, Sidi Ch. 8)".to_owned(),
        ));
    }
    let h = -a.y.signum() * nominal;
    if h <= 0.0 {
        return Err((
            at("fsw.momentum_wheel.nominal_momentum_nms"),
            format!("must put the bias along −Y_B (Sidi Ch. 8): negative with the axis on +Y_B, got {nominal}"),
        ));
    }
    Ok(h)
}

/// `[fsw.momentum_wheel]`: the wheel, the pitch loop (Eq. 8.8.10 gains by Eq. 7.6.7's
/// [`AxisGains::design`] with I_y), WHECON designed from its
/// specification for the bias and the orbit rate, the dumping and the modulators.
///
/// # Errors
/// A wheel that does not exist or is not on the pitch axis, a bias along +Y_B, a WHECON
/// specification that no gain meets, or no thrusters.
pub fn momentum_wheel(s: &ScenarioFile, period: f64) -> Result<Option<MomentumWheelConfig>, Failure> {
    let Some(m) = &s.fsw.momentum_wheel else { return Ok(None) };
    let base = at("fsw.momentum_wheel");
    let wheel = s.spacecraft.wheels.get(m.wheel).ok_or_else(|| {
        (
            base.key("wheel"),
            format!("must name one of the {} spacecraft.wheels (from 0), got {}", s.spacecraft.wheels.len(), m.wheel),
        )
    })?;
    if s.fsw.thrusters.is_none() {
        return Err((base, "needs [fsw.thrusters] (momentum dumping and roll/yaw by thrusters)".to_owned()));
    }
    let axis = v3(wheel.axis).try_normalize(0.0).unwrap_or_default();
    let h = momentum_bias(&axis, m.nominal_momentum_nms)?;
    let j = s.spacecraft.inertia_kg_m2;
    let orbit_rate = m.whecon.orbit_rate_rad_s.unwrap_or_else(|| mean_motion(s.orbit.semi_major_axis_m));
    let w = &m.whecon;
    let spec = WheconSpec { torque_x: w.roll_torque_nm, roll_error: deg(w.roll_error_deg), damping: w.damping };
    let gains = BiasVehicle::try_new(BiasVehicleConfig {
        roll_inertia: j[0][0],
        yaw_inertia: j[2][2],
        momentum_bias: h,
        orbit_rate,
    })
    .and_then(|v| design_whecon(&v, &spec))
    .map_err(|e| {
        (
            base.key("whecon"),
            format!(
                "has no WHECON design (Sidi §8.3.2): {} {} (k_x = T_dx/φ_ss − ω_o h must be > 0)",
                e.parameter,
                e.problem.describe()
            ),
        )
    })?;
    let (p, d) = (&m.pitch, &m.dumping);
    let pitch = AxisGains::design(j[1][1], p.natural_frequency_rad_s, p.damping)
        .map_err(|e| (base.key("pitch"), format!("{} {}", e.parameter, e.problem.describe())))?;
    let u_max = axis_torque(s)?;
    Ok(Some(MomentumWheelConfig {
        index: m.wheel,
        axis,
        inertia: wheel.inertia_kg_m2,
        max_torque: wheel.max_torque_nm,
        nominal_momentum: m.nominal_momentum_nms,
        run_up_torque: m.run_up_torque_nm,
        pitch: PitchConfig { proportional: pitch.k, derivative: pitch.kd, filter_corner: p.filter_corner_rad_s },
        whecon: WheconConfig { gains, filter_corner: w.filter_corner_rad_s },
        dumping: ThrusterDumpingConfig {
            axis,
            nominal_momentum: m.nominal_momentum_nms,
            trigger: UnloadTriggerConfig { start: d.start_nms, stop: d.stop_nms },
            max_impulse: d.max_impulse_nms,
            pulse_interval: d.pulse_interval_s,
            sample_time: period,
        },
        modulator: u_max.map(|u| PwpfConfig::impulse_bit(m.modulator_bit_nms, u)),
    }))
}

fn anc_axes(a: em::AncAxes) -> AncAxes {
    match a {
        em::AncAxes::X => AncAxes::X,
        em::AncAxes::Y => AncAxes::Y,
        em::AncAxes::Both => AncAxes::Both,
    }
}

/// The scheme of `[fsw.spin.precession]`, its arguments checked against its kind.
fn scheme(p: &em::Precession) -> Result<Scheme, Failure> {
    let base = at("fsw.spin.precession");
    let given = [
        ("kick_angle_deg", p.kick_angle_deg.is_some()),
        ("precession_per_rotation_deg", p.precession_per_rotation_deg.is_some()),
        ("intervals", p.intervals.is_some()),
        ("separation_rotations", p.separation_rotations.is_some()),
        ("precession_per_pair_deg", p.precession_per_pair_deg.is_some()),
        ("cycle", p.cycle.is_some()),
    ];
    let (needs, name): (&[&str], &str) = match p.scheme {
        SchemeKind::SmallKicks => (&["kick_angle_deg", "precession_per_rotation_deg", "intervals"], "small_kicks"),
        SchemeKind::KickPair => (&["separation_rotations", "precession_per_pair_deg", "cycle"], "kick_pair"),
    };
    arguments(&base, &given, needs, &format!("scheme {name}"))?;
    let g = |v: Option<f64>| v.unwrap_or_default();
    Ok(match p.scheme {
        SchemeKind::SmallKicks => Scheme::SmallKicks {
            kick_angle: deg(g(p.kick_angle_deg)),
            precession_per_rotation: deg(g(p.precession_per_rotation_deg)),
            intervals: p.intervals.unwrap_or_default(),
        },
        SchemeKind::KickPair => Scheme::KickPair {
            separation: g(p.separation_rotations),
            precession_per_pair: deg(g(p.precession_per_pair_deg)),
            cycle: match p.cycle {
                Some(em::PairCycle::ThreeRotation) => PairCycle::ThreeRotation,
                _ => PairCycle::EveryRotation,
            },
        },
    })
}

/// `[fsw.spin.precession]`: the planner's spacecraft (I₁ = J_xx, I₃ = J_zz) and jets
/// (the transverse part of each named thruster's `r × F`).
fn precession(s: &ScenarioFile, p: &em::Precession, spin_rate: f64) -> Result<PrecessionSetup, Failure> {
    let base = at("fsw.spin.precession");
    if p.jets.is_empty() || p.jets.len() > MAX_JETS {
        return Err((base.key("jets"), format!("must list 1 to {MAX_JETS} thrusters, got {}", p.jets.len())));
    }
    let thrusters = fsw_thrusters(s);
    let (mut jets, mut slots) = ([[0.0; 2]; MAX_JETS], [0; MAX_JETS]);
    let mut min_on_time = 0.0_f64;
    for (k, &index) in p.jets.iter().enumerate() {
        let (Some(t), Some(edge)) = (thrusters.get(index), s.spacecraft.thrusters.get(index)) else {
            return Err((
                base.key("jets").index(k),
                format!("must name one of the {} spacecraft.thrusters (from 0), got {index}", thrusters.len()),
            ));
        };
        let torque = t.torque();
        if let (Some(jet), Some(slot)) = (jets.get_mut(k), slots.get_mut(k)) {
            *jet = [torque.x, torque.y];
            *slot = index;
        }
        min_on_time = min_on_time.max(edge.min_on_time_s);
    }
    let j = s.spacecraft.inertia_kg_m2;
    Ok(PrecessionSetup {
        planner: PrecessionConfig {
            transverse_inertia: j[0][0],
            spin_inertia: j[2][2],
            spin_rate,
            jets,
            jet_count: p.jets.len(),
            minimum_on_time: min_on_time,
        },
        jet_thrusters: slots,
        scheme: scheme(p)?,
        lead_time: p.lead_time_s,
    })
}

/// `[fsw.spin]`: the spin-up loop, ANC, despin and the precession.
///
/// # Errors
/// No thrusters, or a precession whose scheme or jets are wrong.
pub fn spin(s: &ScenarioFile, period: f64) -> Result<Option<SpinConfig>, Failure> {
    let Some(sp) = &s.fsw.spin else { return Ok(None) };
    if s.fsw.thrusters.is_none() {
        return Err((at("fsw.spin"), "needs [fsw.thrusters] (the spin modes fire thrusters)".to_owned()));
    }
    let spin_rate = rpm(sp.spin_rate_rpm);
    let (a, d) = (&sp.anc, &sp.despin);
    if a.off_threshold_deg_s >= a.on_threshold_deg_s {
        return Err((
            at("fsw.spin.anc.off_threshold_deg_s"),
            format!("must be below on_threshold_deg_s = {}", a.on_threshold_deg_s),
        ));
    }
    Ok(Some(SpinConfig {
        spin_rate,
        spin_time_constant: sp.spin_time_constant_s,
        max_spin_torque: sp.max_spin_torque_nm,
        anc: AncConfig {
            band_low: a.band_low_rad_s,
            band_high: a.band_high_rad_s,
            torque: a.torque_nm,
            on_threshold: deg(a.on_threshold_deg_s),
            off_threshold: deg(a.off_threshold_deg_s),
            sample_time: period,
            axes: anc_axes(a.axes),
        },
        despin: DespinConfig { torque: v3(d.torque_nm), dead_zone: v3(d.dead_zone_deg_s.map(deg)) },
        precession: sp.precession.as_ref().map(|p| precession(s, p, spin_rate)).transpose()?,
    }))
}
