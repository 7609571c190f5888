//! Stage 2 of the runner: a parsed [`Scenario`] and the command line's [`Overrides`]
//! into one checked [`Resolved`] value, everything a run needs.
//!
//! Every cross-check happens here, once: the consistency of the set-up as a whole
//! ([`consistency`]), the initial attitude ([`attitude`]), the dispersions ([`truth`]), the flight software's configuration
//! ([`fsw_config`], constructed once by `Fsw::try_new`), the plant of the spacecraft as
//! built ([`plant`], with its `fixed` dispersions applied), the timeline and faults
//! ([`timeline`]) and the pass criteria ([`criteria`]). `aocs check` is
//! [`crate::scenario::load`] followed by [`resolve`], exactly what `aocs run` does
//! before its first step, so a file that passes `check` never fails `run` on its
//! content. Every error names `file:line:col` and the dotted key.

pub mod attitude;
pub mod consistency;
pub mod criteria;
pub mod fsw_config;
pub mod fsw_mission;
pub mod plant;
pub mod timeline;
pub mod truth;
pub mod units;

use std::sync::atomic::{AtomicU64, Ordering};

use aocs_fsw::fsw::{Fsw, ThrusterBranch};
use aocs_plant::{Plant, PlantConfig};

use crate::scenario::{KeyPath, Scenario, ScenarioError, ScenarioFile, SpanIndex};
pub use consistency::{Failure, steps_per_period};
pub use criteria::Criteria;
pub use timeline::{Fault, TimedCommand, TimedFault};

/// Fixed rates of a run, in dynamics steps.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Rates {
    /// Dynamics step \[s\].
    pub dt: f64,
    /// Number of dynamics steps in the run.
    pub steps: u64,
    /// Dynamics steps per FSW cycle.
    pub fsw_divider: u64,
    /// Dynamics steps per log sample of each channel group, in
    /// [`crate::scenario::log_group::LogGroup::ALL`] order; `None` for a group logged only
    /// at the start and the end of the run.
    pub log_dividers: [Option<u64>; 5],
}

impl Rates {
    /// Whether `group`'s channels are sampled at the start of dynamics step `step`.
    pub fn log_due(&self, step: u64, group: crate::scenario::log_group::LogGroup) -> bool {
        match self.log_dividers.get(group.index()).copied().flatten() {
            Some(divider) => step.is_multiple_of(divider),
            None => step == 0,
        }
    }

    /// Log samples of all groups together over the run, the final one included.
    pub fn log_samples(&self) -> u64 {
        self.log_dividers.iter().map(|d| d.map_or(1, |d| self.steps.div_ceil(d.max(1))) + 1).sum()
    }

    /// Simulation time at the start of dynamics step `step` \[s\].
    pub fn time(&self, step: u64) -> f64 {
        #[allow(clippy::cast_precision_loss)]
        let t = step as f64 * self.dt;
        t
    }
}

/// Run-time overrides from the command line.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct Overrides {
    /// Run the `[ci]` variant.
    pub ci: bool,
    /// Duration override \[s\].
    pub duration: Option<f64>,
    /// Seed override.
    pub seed: Option<u64>,
}

/// How the flight software's commands reach the plant's actuators beyond what the
/// plant configuration says: which torquer rods the FSW commands, the residual dipole
/// held on the extra rod, and the latch valve feeding each thruster.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Wiring {
    /// Rods commanded by the FSW: the scenario's torquers, first in the plant's list.
    pub commanded_rods: usize,
    /// Residual dipole held on the rod after them, if any [A·m²].
    pub residual_dipole: Option<f64>,
    /// The latch valve (thruster branch) of each plant thruster.
    pub thruster_branches: Vec<ThrusterBranch>,
}

/// What is run and how it is judged: the scenario, its variant, seed and duration, and
/// the pass criteria.
#[derive(Debug, Clone, PartialEq)]
pub struct RunSpec {
    /// Scenario name.
    pub name: String,
    /// The scenario file as the user named it.
    pub file: String,
    /// The scenario file's bytes (attached to the MCAP log).
    pub text: String,
    /// Noise seed of the plant.
    pub seed: u64,
    /// Whether this is the `[ci]` variant.
    pub ci: bool,
    /// Planned simulated duration \[s\].
    pub duration: f64,
    /// The pass criteria of the variant.
    pub criteria: Criteria,
    /// What was changed on the way in, for the summary's `notes` (a quaternion
    /// normalised); empty for most scenarios.
    pub notes: Vec<String>,
}

/// Everything one run needs, checked: the single value the closed loop, Monte Carlo,
/// the tests, the benchmarks and Python all start from.
#[derive(Debug, Clone)]
pub struct Resolved {
    /// What is run and how it is judged.
    pub spec: RunSpec,
    /// Fixed rates.
    pub rates: Rates,
    /// The flight software, constructed from the nominal scenario.
    pub fsw: Fsw,
    /// The plant of the spacecraft as built (fixed dispersions applied).
    pub plant: PlantConfig,
    /// Actuator wiring between the two.
    pub wiring: Wiring,
    /// Telecommands in time order.
    pub timeline: Vec<TimedCommand>,
    /// Injected faults in time order.
    pub faults: Vec<TimedFault>,
}

/// `Fsw::try_new` calls made by [`resolve`] in this process (one per resolved run).
static FSW_CONSTRUCTIONS: AtomicU64 = AtomicU64::new(0);

/// How many flight-software instances [`resolve`] has constructed in this process.
pub fn fsw_constructions() -> u64 {
    FSW_CONSTRUCTIONS.load(Ordering::Relaxed)
}

/// The run of `scenario` with `overrides`.
///
/// # Errors
/// The first problem found, as `file:line:col: key message`.
pub fn resolve(scenario: &Scenario, overrides: &Overrides) -> Result<Resolved, ScenarioError> {
    let index = scenario.index().ok();
    let at = |(path, message): Failure| match &index {
        Some(index) => ScenarioError::at(&scenario.file, index, &path, message),
        None => ScenarioError::file(&scenario.file, format!("{path} {message}")),
    };
    let edge = &scenario.edge;
    consistency::check(edge).map_err(at)?;
    let notes = attitude::check(edge).map_err(at)?;
    truth::check(edge).map_err(at)?;
    let variant = variant(edge, overrides).map_err(|message| ScenarioError::file(&scenario.file, message))?;
    if variant.duration > MAX_DURATION_S {
        let message = format!("must be at most {MAX_DURATION_S} s (10 years), got {:?}", variant.duration);
        return Err(duration_error(scenario, index.as_ref(), overrides, message));
    }
    let fsw = fsw_config::build(fsw_config::fsw_config(edge).map_err(at)?, edge).map_err(at)?;
    FSW_CONSTRUCTIONS.fetch_add(1, Ordering::Relaxed);
    let built = truth::truth(edge);
    let seed = overrides.seed.unwrap_or(edge.sim.seed);
    let plant = plant::plant_config(&built, seed).map_err(|e| at(plant_failure(&e)))?;
    Plant::try_new(plant.clone()).map_err(|e| at(plant_failure(&e)))?;
    let wiring = Wiring {
        commanded_rods: built.spacecraft.torquers.len(),
        residual_dipole: plant::residual_rod(&built).map(|r| r.max_dipole),
        thruster_branches: built.spacecraft.thrusters.iter().map(|t| t.branch.into()).collect(),
    };
    let sim = &edge.sim;
    #[allow(clippy::cast_possible_truncation, clippy::cast_sign_loss)]
    let steps = (variant.duration / sim.dt_s).round().max(0.0) as u64;
    if steps == 0 {
        let message = format!("gives no dynamics step of sim.dt_s = {} s", sim.dt_s);
        return Err(duration_error(scenario, index.as_ref(), overrides, message));
    }
    let rates = Rates {
        dt: sim.dt_s,
        steps,
        fsw_divider: steps_per_period(sim.dt_s, sim.fsw_rate_hz).unwrap_or(1),
        log_dividers: sim.log.by_group().map(|rate| match rate.unwrap_or(sim.log_rate_hz) {
            0.0 => None,
            hz => Some(steps_per_period(sim.dt_s, hz).unwrap_or(1)),
        }),
    };
    Ok(Resolved {
        spec: RunSpec {
            name: edge.name.clone(),
            file: scenario.file.clone(),
            text: scenario.text_as_run().map_err(|e| ScenarioError::file(&scenario.file, e.to_string()))?,
            seed,
            ci: overrides.ci,
            duration: variant.duration,
            criteria: variant.criteria,
            notes,
        },
        rates,
        fsw,
        plant,
        wiring,
        timeline: timeline::timeline(edge),
        faults: timeline::faults(edge),
    })
}

/// The duration and criteria of the variant the overrides select.
struct Variant {
    duration: f64,
    criteria: Criteria,
}

fn variant(edge: &ScenarioFile, o: &Overrides) -> Result<Variant, String> {
    if o.ci && edge.ci.is_none() {
        return Err("--ci needs a [ci] table in the scenario".to_owned());
    }
    match o.duration {
        Some(d) if !(d.is_finite() && d > 0.0) => Err(format!("--duration must be finite and > 0 s, got {d}")),
        _ => Ok(Variant { duration: planned_duration(edge, o), criteria: criteria::of(edge, o.ci) }),
    }
}

/// The longest run accepted: ten Julian years \[s\].
pub const MAX_DURATION_S: f64 = 10.0 * 365.25 * 86_400.0;

/// An error about the planned duration, at the key or the option that set it.
fn duration_error(s: &Scenario, index: Option<&SpanIndex<'_>>, o: &Overrides, message: String) -> ScenarioError {
    let key = match (o.duration, o.ci) {
        (Some(d), _) => return ScenarioError::file(&s.file, format!("--duration {d} s {message}")),
        (None, true) => "ci.duration_s",
        (None, false) => "sim.duration_s",
    };
    match index {
        Some(index) => ScenarioError::at(&s.file, index, &KeyPath::parse(key), message),
        None => ScenarioError::file(&s.file, format!("{key} {message}")),
    }
}

/// The simulated duration of the variant of `edge` that `o` selects \[s\]: the override,
/// else the `[ci]` duration with `--ci`, else `[sim] duration_s`.
pub fn planned_duration(edge: &ScenarioFile, o: &Overrides) -> f64 {
    match (o.duration, &edge.ci) {
        (Some(d), _) => d,
        (None, Some(ci)) if o.ci => ci.duration_s,
        _ => edge.sim.duration_s,
    }
}

/// A plant rejection at the scenario key it concerns: the orbit for the initial state,
/// the sun sensor for its field of view, else the spacecraft.
fn plant_failure(e: &aocs_plant::error::PlantConfigError) -> Failure {
    let key = match e.parameter {
        p if p.starts_with("initial.") || p == "semi_major_axis" || p == "eccentricity" => "orbit.semi_major_axis_m",
        "field_of_view" => "spacecraft.sensors.sun_sensor.fov_deg",
        _ => "spacecraft",
    };
    (KeyPath::parse(key), format!("is rejected by the plant: {e}"))
}

/// Resolves every variant of `scenario` (the full run and, if it has one, `[ci]`): what
/// `aocs check` does.
///
/// # Errors
/// The first variant's first problem.
pub fn check(scenario: &Scenario) -> Result<(), ScenarioError> {
    resolve(scenario, &Overrides::default())?;
    if scenario.edge.ci.is_some() {
        resolve(scenario, &Overrides { ci: true, ..Overrides::default() })?;
    }
    Ok(())
}
