//! RotorBlade: an FMI 2.0 unit of a composite helicopter rotor blade.

pub mod aero;
pub mod blade;
pub mod capi;
pub mod files;
pub mod flight;
pub mod fmi;
#[doc(hidden)]
pub mod fuzzing;
pub mod model;
mod numeric;
pub mod response;
pub mod section;
pub mod structure;
