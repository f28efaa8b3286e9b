//! The Co-Simulation state machine (FMI 2.0 §4.2.4): states as bits, and for every function
//! the states it may be called in, one line each.

/// A set of states.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct States(u16);

impl States {
    pub const INSTANTIATED: States = States(1 << 0);
    pub const INITIALIZATION_MODE: States = States(1 << 1);
    pub const STEP_COMPLETE: States = States(1 << 2);
    pub const STEP_IN_PROGRESS: States = States(1 << 3);
    pub const STEP_FAILED: States = States(1 << 4);
    pub const STEP_CANCELED: States = States(1 << 5);
    pub const TERMINATED: States = States(1 << 6);
    pub const ERROR: States = States(1 << 7);
    pub const FATAL: States = States(1 << 8);

    pub const fn union(self, other: States) -> States {
        States(self.0 | other.0)
    }
    pub const fn contains(self, state: States) -> bool {
        self.0 & state.0 != 0
    }
    pub fn name(self) -> &'static str {
        match self {
            States::INSTANTIATED => "Instantiated",
            States::INITIALIZATION_MODE => "InitializationMode",
            States::STEP_COMPLETE => "StepComplete",
            States::STEP_IN_PROGRESS => "StepInProgress",
            States::STEP_FAILED => "StepFailed",
            States::STEP_CANCELED => "StepCanceled",
            States::TERMINATED => "Terminated",
            States::ERROR => "Error",
            States::FATAL => "Fatal",
            _ => "(several states)",
        }
    }
    pub fn bits(self) -> u16 {
        self.0
    }
    /// The single state with these bits, if it is one.
    pub fn from_bits(bits: u16) -> Option<States> {
        (bits.count_ones() == 1 && bits < (1 << 9)).then_some(States(bits))
    }
}

/// A function's name and the states it is allowed in: FMI 2.0's [`States`], or another
/// version's (fmi3-export's masks use it with theirs).
#[derive(Clone, Copy, Debug)]
pub struct Guard<S = States> {
    pub name: &'static str,
    pub allowed: S,
}

impl<S> Guard<S> {
    pub const fn new(name: &'static str, allowed: S) -> Self {
        Self { name, allowed }
    }
}

use States as S;

const INST: States = S::INSTANTIATED;
const INIT: States = S::INITIALIZATION_MODE;
const DONE: States = S::STEP_COMPLETE;
const BUSY: States = S::STEP_IN_PROGRESS;
const FAIL: States = S::STEP_FAILED;
const CANC: States = S::STEP_CANCELED;
const TERM: States = S::TERMINATED;
const ERR: States = S::ERROR;

/// Everywhere an instance exists, but StepInProgress and Fatal.
const ALIVE: States = INST.union(INIT).union(DONE).union(FAIL).union(CANC).union(TERM).union(ERR);
/// Where values can be read.
const READABLE: States = INIT.union(DONE).union(FAIL).union(CANC).union(TERM).union(ERR);

pub const SET_DEBUG_LOGGING: Guard = Guard::new("fmi2SetDebugLogging", ALIVE.union(BUSY));
pub const FREE_INSTANCE: Guard = Guard::new("fmi2FreeInstance", ALIVE.union(S::FATAL));
pub const SETUP_EXPERIMENT: Guard = Guard::new("fmi2SetupExperiment", INST);
pub const ENTER_INITIALIZATION_MODE: Guard = Guard::new("fmi2EnterInitializationMode", INST);
pub const EXIT_INITIALIZATION_MODE: Guard = Guard::new("fmi2ExitInitializationMode", INIT);
pub const TERMINATE: Guard = Guard::new("fmi2Terminate", DONE.union(FAIL));
pub const RESET: Guard = Guard::new("fmi2Reset", ALIVE);
pub const GET_REAL: Guard = Guard::new("fmi2GetReal", READABLE);
pub const GET_INTEGER: Guard = Guard::new("fmi2GetInteger", READABLE);
pub const GET_BOOLEAN: Guard = Guard::new("fmi2GetBoolean", READABLE);
pub const GET_STRING: Guard = Guard::new("fmi2GetString", READABLE);
pub const SET_REAL: Guard = Guard::new("fmi2SetReal", INST.union(INIT).union(DONE));
pub const SET_INTEGER: Guard = Guard::new("fmi2SetInteger", INST.union(INIT).union(DONE));
pub const SET_BOOLEAN: Guard = Guard::new("fmi2SetBoolean", INST.union(INIT).union(DONE));
pub const SET_STRING: Guard = Guard::new("fmi2SetString", INST.union(INIT).union(DONE));
pub const GET_FMU_STATE: Guard = Guard::new("fmi2GetFMUstate", ALIVE);
pub const SET_FMU_STATE: Guard = Guard::new("fmi2SetFMUstate", ALIVE);
pub const FREE_FMU_STATE: Guard = Guard::new("fmi2FreeFMUstate", ALIVE);
pub const SERIALIZED_FMU_STATE_SIZE: Guard = Guard::new("fmi2SerializedFMUstateSize", ALIVE);
pub const SERIALIZE_FMU_STATE: Guard = Guard::new("fmi2SerializeFMUstate", ALIVE);
pub const DESERIALIZE_FMU_STATE: Guard = Guard::new("fmi2DeSerializeFMUstate", ALIVE);
pub const GET_DIRECTIONAL_DERIVATIVE: Guard = Guard::new("fmi2GetDirectionalDerivative", READABLE);
pub const SET_REAL_INPUT_DERIVATIVES: Guard = Guard::new("fmi2SetRealInputDerivatives", INST.union(INIT).union(DONE));
pub const GET_REAL_OUTPUT_DERIVATIVES: Guard =
    Guard::new("fmi2GetRealOutputDerivatives", DONE.union(FAIL).union(CANC).union(TERM).union(ERR));
pub const DO_STEP: Guard = Guard::new("fmi2DoStep", DONE);
pub const CANCEL_STEP: Guard = Guard::new("fmi2CancelStep", BUSY);
pub const GET_STATUS: Guard = Guard::new("fmi2GetStatus", DONE.union(BUSY).union(FAIL).union(TERM));
pub const GET_REAL_STATUS: Guard = Guard::new("fmi2GetRealStatus", GET_STATUS.allowed);
pub const GET_INTEGER_STATUS: Guard = Guard::new("fmi2GetIntegerStatus", GET_STATUS.allowed);
pub const GET_BOOLEAN_STATUS: Guard = Guard::new("fmi2GetBooleanStatus", GET_STATUS.allowed);
pub const GET_STRING_STATUS: Guard = Guard::new("fmi2GetStringStatus", GET_STATUS.allowed);
