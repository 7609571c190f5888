//! Events of the run, into the record (for the summary) and the `/fsw/events` channel:
//! the flight software's own events, the telecommands sent, and the faults injected.

use aocs_fsw::events::{EventKind, TransitionCause};
use aocs_fsw::fsw::{StepOutput, Telecommand};

use super::faults;
use crate::record::{FaultRecord, Transition};
use crate::run::{Outputs, RunError};
use crate::scenario::si::TimedFault;
use crate::telemetry::messages::Event;

fn log(
    out: &mut Outputs<'_>,
    t: f64,
    kind: &str,
    severity: &str,
    name: String,
    reason: String,
) -> Result<(), RunError> {
    let event = Event { kind: kind.to_owned(), severity: severity.to_owned(), name, reason };
    out.log.log(t, &event)?;
    Ok(())
}

/// Why a transition happened, in words.
pub fn cause(c: &TransitionCause) -> String {
    match c {
        TransitionCause::Guard(i) => format!("guard {i} held"),
        TransitionCause::Timeout => "timeout".to_owned(),
        TransitionCause::Telecommand => "telecommand".to_owned(),
        TransitionCause::Fault(f) => format!("fault {}", f.name()),
    }
}

/// The flight software's events of one cycle.
///
/// # Errors
/// A telemetry write failure.
pub fn fsw_events(output: &StepOutput, out: &mut Outputs<'_>) -> Result<(), RunError> {
    for e in output.telemetry.events.iter() {
        let t = e.time;
        match &e.kind {
            EventKind::ModeTransition { from, to, cause: c } => {
                let reason = cause(c);
                out.record.transition(Transition {
                    time: t,
                    from: from.name().to_owned(),
                    to: to.name().to_owned(),
                    reason: reason.clone(),
                });
                log(
                    out,
                    t,
                    "mode_transition",
                    "info",
                    to.name().to_owned(),
                    format!("from {}: {reason}", from.name()),
                )?;
            }
            EventKind::FaultRaised(f) => {
                let reason = "detected by the flight software".to_owned();
                out.record.fault(FaultRecord {
                    time: t,
                    name: f.name().to_owned(),
                    origin: "fsw".to_owned(),
                    reason: reason.clone(),
                });
                log(out, t, "fault", "warning", f.name().to_owned(), reason)?;
            }
            EventKind::FaultDetected(d) => {
                let reason = format!("unit {}: measured {:e} against threshold {:e}", d.unit, d.measured, d.threshold);
                log(out, t, "fault_detected", "warning", d.fault.name().to_owned(), reason)?;
            }
            EventKind::FaultCleared(f) => log(out, t, "fault", "info", f.name().to_owned(), "cleared".to_owned())?,
            EventKind::TelecommandAccepted => {
                log(out, t, "telecommand", "info", "accepted".to_owned(), String::new())?;
            }
            EventKind::TelecommandRejected(r) => {
                log(out, t, "telecommand", "warning", "rejected".to_owned(), format!("{r:?}"))?;
            }
            EventKind::ParametersActivated => {
                log(out, t, "telecommand", "info", "parameters_activated".to_owned(), String::new())?;
            }
            EventKind::EclipseEntered => {
                log(out, t, "eclipse", "info", "entered".to_owned(), "predicted from the orbit".to_owned())?;
            }
            EventKind::EclipseExited => {
                log(out, t, "eclipse", "info", "exited".to_owned(), "predicted from the orbit".to_owned())?;
            }
        }
    }
    if output.telemetry.events.dropped > 0 {
        let n = output.telemetry.events.dropped;
        log(out, output.telemetry.time, "events_dropped", "warning", n.to_string(), "event list full".to_owned())?;
    }
    Ok(())
}

/// The telecommands sent this cycle, each at its send time.
///
/// # Errors
/// A telemetry write failure.
pub fn telecommands(t: f64, due: &[(f64, Telecommand)], out: &mut Outputs<'_>) -> Result<(), RunError> {
    for (sent, c) in due {
        out.record.telecommands += 1;
        log(out, t, "telecommand", "info", format!("{c:?}"), format!("timeline at {sent} s"))?;
    }
    Ok(())
}

/// Faults that became active at or before `t` [s] and were not yet reported.
///
/// # Errors
/// A telemetry write failure.
pub fn fault_onsets(
    t: f64,
    faults: &[TimedFault],
    started: &mut [bool],
    out: &mut Outputs<'_>,
) -> Result<(), RunError> {
    for (f, s) in faults.iter().zip(started.iter_mut()) {
        if !*s && faults::active(f, t) {
            *s = true;
            let (name, what) = faults::describe(&f.fault);
            out.record.fault(FaultRecord {
                time: t,
                name: name.to_owned(),
                origin: "injected".to_owned(),
                reason: what.clone(),
            });
            log(out, t, "fault_injected", "warning", name.to_owned(), what)?;
        }
    }
    Ok(())
}
