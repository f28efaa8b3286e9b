//! cablecut: a planar wire-actuated parallel manipulator that machines metal, after
//! Agahi & Notash, "Redundancy Resolution of Wire-Actuated Parallel Manipulators
//! Considering Contact Forces in Machining Applications". Equation numbers (1)–(33) refer
//! to that paper.
//!
//! [`model`] is the physics; `fmi2` wraps it as an FMI 2.0 Co-Simulation FMU.

#![deny(unsafe_code)]

pub mod fmi2;
pub mod model;
