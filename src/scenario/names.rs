//! The names that string keys of a scenario take from the flight software: mode names
//! ([`ModeId::name`]) and fault names ([`Fault::name`]). Their schema lists them as the
//! key's `enum` (a `transform` on the edge field), so `aocs schema` shows the choices
//! and [`super::schema::check_values`] rejects any other name at its key.

use aocs_fsw::modes::{Fault, ModeId};
use schemars::Schema;

use super::schema::one_of;

/// Schema transform of a mode-name key (or of a list of mode names).
pub fn modes(schema: &mut Schema) {
    one_of(ModeId::ALL.iter().map(|m| m.name()))(schema);
}

/// Schema transform of a fault-name key (or of a list of fault names).
pub fn faults(schema: &mut Schema) {
    one_of(Fault::ALL.iter().map(|f| f.name()))(schema);
}
