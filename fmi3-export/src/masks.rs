//! The Co-Simulation state machine of FMI 3.0 (§4.3 of the standard): states as bits, and for
//! every function the states it may be called in, one line each.
//!
//! The instance itself keeps the shared layer's state ([`fmi2_export::States`]), which is what
//! the model sees in its `Context` and what serialized FMU state records; [`States::of`] reads
//! the FMI 3.0 state off it. The two agree where both standards have the state
//! (Instantiated, InitializationMode, Terminated); the shared layer's StepComplete is StepMode,
//! and its StepFailed (a discarded step that set terminateSimulation) is StepMode too, refined
//! here as [`States::STEP_DISCARDED`]: Get, FMU state, fmi3Terminate, but no further
//! fmi3DoStep. This FMU has no event mode, no structural parameters, no clocks and no
//! intermediate update, so ConfigurationMode, ReconfigurationMode, EventMode and
//! IntermediateUpdateMode are never entered; they are here so that each line reads as the
//! standard's table.

use fmi2_export::States as Core;

/// A set of states.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct States(u16);

impl States {
    pub const INSTANTIATED: States = States(1 << 0);
    pub const CONFIGURATION_MODE: States = States(1 << 1);
    pub const INITIALIZATION_MODE: States = States(1 << 2);
    pub const EVENT_MODE: States = States(1 << 3);
    pub const STEP_MODE: States = States(1 << 4);
    /// StepMode after a discarded fmi3DoStep that asked the importer to terminate.
    pub const STEP_DISCARDED: States = States(1 << 5);
    pub const INTERMEDIATE_UPDATE_MODE: States = States(1 << 6);
    pub const RECONFIGURATION_MODE: States = States(1 << 7);
    pub const TERMINATED: States = States(1 << 8);
    /// After fmi3Error: Get (for diagnosis), FMU state, Reset and FreeInstance only.
    pub const ERROR: States = States(1 << 9);
    /// After fmi3Fatal: FreeInstance only.
    pub const FATAL: States = States(1 << 10);

    pub const fn union(self, other: States) -> States {
        States(self.0 | other.0)
    }
    pub const fn contains(self, state: States) -> bool {
        self.0 & state.0 != 0
    }

    /// The FMI 3.0 state of an instance whose shared-layer state is `core`.
    #[inline]
    pub fn of(core: Core) -> States {
        match core {
            Core::INSTANTIATED => States::INSTANTIATED,
            Core::INITIALIZATION_MODE => States::INITIALIZATION_MODE,
            Core::STEP_COMPLETE => States::STEP_MODE,
            Core::STEP_FAILED => States::STEP_DISCARDED,
            Core::TERMINATED => States::TERMINATED,
            Core::FATAL => States::FATAL,
            // Error, and the FMI 2.0 states an FMI 3.0 instance never enters (StepInProgress,
            // StepCanceled).
            _ => States::ERROR,
        }
    }

    pub fn name(self) -> &'static str {
        match self {
            States::INSTANTIATED => "Instantiated",
            States::CONFIGURATION_MODE => "ConfigurationMode",
            States::INITIALIZATION_MODE => "InitializationMode",
            States::EVENT_MODE => "EventMode",
            States::STEP_MODE => "StepMode",
            States::STEP_DISCARDED => "StepMode after a discarded step (terminateSimulation)",
            States::INTERMEDIATE_UPDATE_MODE => "IntermediateUpdateMode",
            States::RECONFIGURATION_MODE => "ReconfigurationMode",
            States::TERMINATED => "Terminated",
            States::ERROR => "Error",
            States::FATAL => "Fatal",
            _ => "(several states)",
        }
    }
}

/// A function's name and the states it is allowed in (the shared layer's `Guard`).
pub type Guard = fmi2_export::masks::Guard<States>;

use States as S;

const INST: States = S::INSTANTIATED;
const CONF: States = S::CONFIGURATION_MODE;
const INIT: States = S::INITIALIZATION_MODE;
const EVENT: States = S::EVENT_MODE;
const STEP: States = S::STEP_MODE;
const DISC: States = S::STEP_DISCARDED;
const INTER: States = S::INTERMEDIATE_UPDATE_MODE;
const RECONF: States = S::RECONFIGURATION_MODE;
const TERM: States = S::TERMINATED;
const ERR: States = S::ERROR;

/// Everywhere an instance exists, but Fatal.
const ALIVE: States =
    INST.union(CONF).union(INIT).union(EVENT).union(STEP).union(DISC).union(INTER).union(RECONF).union(TERM).union(ERR);
/// Where values can be read.
const READABLE: States =
    CONF.union(INIT).union(EVENT).union(STEP).union(DISC).union(INTER).union(RECONF).union(TERM).union(ERR);
/// Where values can be written (which ones: the shared layer's per-variable check).
const WRITABLE: States = INST.union(CONF).union(INIT).union(EVENT).union(STEP).union(INTER).union(RECONF);

pub const SET_DEBUG_LOGGING: Guard = Guard::new("fmi3SetDebugLogging", ALIVE);
pub const FREE_INSTANCE: Guard = Guard::new("fmi3FreeInstance", ALIVE.union(S::FATAL));
pub const ENTER_INITIALIZATION_MODE: Guard = Guard::new("fmi3EnterInitializationMode", INST);
pub const EXIT_INITIALIZATION_MODE: Guard = Guard::new("fmi3ExitInitializationMode", INIT);
pub const TERMINATE: Guard = Guard::new("fmi3Terminate", EVENT.union(STEP).union(DISC));
pub const RESET: Guard = Guard::new("fmi3Reset", ALIVE);
pub const DO_STEP: Guard = Guard::new("fmi3DoStep", STEP);

pub const GET_FLOAT64: Guard = Guard::new("fmi3GetFloat64", READABLE);
pub const GET_INT32: Guard = Guard::new("fmi3GetInt32", READABLE);
pub const GET_BOOLEAN: Guard = Guard::new("fmi3GetBoolean", READABLE);
pub const GET_STRING: Guard = Guard::new("fmi3GetString", READABLE);
pub const SET_FLOAT64: Guard = Guard::new("fmi3SetFloat64", WRITABLE);
pub const SET_INT32: Guard = Guard::new("fmi3SetInt32", WRITABLE);
pub const SET_BOOLEAN: Guard = Guard::new("fmi3SetBoolean", WRITABLE);
pub const SET_STRING: Guard = Guard::new("fmi3SetString", WRITABLE);

/// Get/Set of the types this layer has no variables of: nValueReferences = 0 is OK, any value
/// reference is unknown.
pub const fn get_other(name: &'static str) -> Guard {
    Guard::new(name, READABLE)
}
pub const fn set_other(name: &'static str) -> Guard {
    Guard::new(name, WRITABLE)
}

pub const GET_FMU_STATE: Guard = Guard::new("fmi3GetFMUState", ALIVE);
pub const SET_FMU_STATE: Guard = Guard::new("fmi3SetFMUState", ALIVE);
pub const FREE_FMU_STATE: Guard = Guard::new("fmi3FreeFMUState", ALIVE);
pub const SERIALIZED_FMU_STATE_SIZE: Guard = Guard::new("fmi3SerializedFMUStateSize", ALIVE);
pub const SERIALIZE_FMU_STATE: Guard = Guard::new("fmi3SerializeFMUState", ALIVE);
pub const DESERIALIZE_FMU_STATE: Guard = Guard::new("fmi3DeserializeFMUState", ALIVE);

/// A function of a capability this FMU does not have (model exchange, event mode, clocks,
/// structural parameters, derivatives, dependencies, scheduled execution): allowed wherever an
/// instance is alive, and its body refuses with fmi3Error and a message that names the
/// capability.
pub const fn unsupported(name: &'static str) -> Guard {
    Guard::new(name, ALIVE)
}
