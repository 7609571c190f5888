//! [`Frame`]: the telemetry of one dynamics step (its events and the samples of the
//! channel groups due), filled on the simulation thread ([`super::channels`]) and written
//! to the MCAP log on the writer thread ([`super::pipeline`]). Frames are reused: their
//! buffers keep their capacity, so a run allocates no memory per message.

use std::io::Write;

use super::messages::{
    self, Applied, AttitudeError, Commands, EarthSensor, Estimate, Event, Flex, FrameTransform, Group, Gyro, Law,
    LogLine, Magnetometer, Mode, SceneUpdate, StarTracker, SunSensor, TruthAttitude, TruthOrbit, Wheels,
};
use super::scene::SceneEncoder;
use super::writer::{McapLog, TelemetryError};

/// The messages of one step, by group.
#[derive(Debug, Clone, Default)]
pub struct Frame {
    /// Simulation time of the samples \[s\].
    pub time: f64,
    /// Which groups are sampled, by [`Group::ALL`] index.
    pub due: [bool; Group::ALL.len()],
    /// The step's events: time \[s\], `/fsw/events` and `/log` messages.
    pub events: Vec<(f64, Event, LogLine)>,
    /// `/truth/attitude`.
    pub truth_attitude: TruthAttitude,
    /// `/truth/attitude_error`.
    pub truth_error: AttitudeError,
    /// `/truth/orbit`.
    pub orbit: TruthOrbit,
    /// `/truth/flex`.
    pub flex: Flex,
    /// `/tf`.
    pub tf: FrameTransform,
    /// `/scene`.
    pub scene: SceneUpdate,
    /// `/sensors/gyro`.
    pub gyro: Gyro,
    /// `/sensors/star_tracker`.
    pub star_tracker: StarTracker,
    /// `/sensors/sun_sensor`.
    pub sun: SunSensor,
    /// `/sensors/earth_sensor`.
    pub earth: EarthSensor,
    /// `/sensors/magnetometer`.
    pub magnetometer: Magnetometer,
    /// `/fsw/estimate`.
    pub estimate: Estimate,
    /// `/fsw/attitude_error`.
    pub fsw_error: AttitudeError,
    /// `/fsw/mode`.
    pub mode: Mode,
    /// `/fsw/law`.
    pub law: Law,
    /// `/fsw/commands`.
    pub commands: Commands,
    /// `/actuators/applied`.
    pub applied: Applied,
    /// `/wheels`.
    pub wheels: Wheels,
}

impl Frame {
    /// Whether `group` is sampled in this frame.
    pub fn is_due(&self, group: Group) -> bool {
        self.due.get(group.index()).copied().unwrap_or(false)
    }

    /// Whether the frame holds anything to write.
    pub fn is_empty(&self) -> bool {
        self.events.is_empty() && !self.due.contains(&true)
    }

    /// Writes the events, then every due group's channels, in channel order (`/scene`
    /// through `scene`).
    ///
    /// # Errors
    /// A telemetry write failure.
    pub fn write<W: Write>(&self, log: &mut McapLog<W>, scene: &mut SceneEncoder) -> Result<(), TelemetryError> {
        for (t, event, line) in &self.events {
            log.log(messages::FSW_EVENTS, *t, event)?;
            log.log(messages::LOG, *t, line)?;
        }
        let t = self.time;
        if self.is_due(Group::Truth) {
            log.log(messages::TRUTH_ATTITUDE, t, &self.truth_attitude)?;
            log.log(messages::TRUTH_ATTITUDE_ERROR, t, &self.truth_error)?;
            log.log(messages::TRUTH_ORBIT, t, &self.orbit)?;
            log.log(messages::TRUTH_FLEX, t, &self.flex)?;
            log.log(messages::TF, t, &self.tf)?;
            log.log_encoded(messages::SCENE, t, |buffer| {
                scene.encode(&self.scene, buffer);
                Ok(())
            })?;
        }
        if self.is_due(Group::Sensors) {
            log.log(messages::SENSOR_GYRO, t, &self.gyro)?;
            log.log(messages::SENSOR_STAR_TRACKER, t, &self.star_tracker)?;
            log.log(messages::SENSOR_SUN, t, &self.sun)?;
            log.log(messages::SENSOR_EARTH, t, &self.earth)?;
            log.log(messages::SENSOR_MAGNETOMETER, t, &self.magnetometer)?;
        }
        if self.is_due(Group::Estimate) {
            log.log(messages::FSW_ESTIMATE, t, &self.estimate)?;
            log.log(messages::FSW_ATTITUDE_ERROR, t, &self.fsw_error)?;
            log.log(messages::FSW_MODE, t, &self.mode)?;
        }
        if self.is_due(Group::Commands) {
            log.log(messages::FSW_LAW, t, &self.law)?;
            log.log(messages::FSW_COMMANDS, t, &self.commands)?;
            log.log(messages::ACTUATORS_APPLIED, t, &self.applied)?;
        }
        if self.is_due(Group::Wheels) {
            log.log(messages::WHEELS, t, &self.wheels)?;
        }
        Ok(())
    }
}
