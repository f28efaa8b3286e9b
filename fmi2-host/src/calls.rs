//! A host that drives an FMU's fmi2 functions in process with arbitrary calls and
//! arguments, and checks after every call what must hold whatever the host does:
//!
//! - every status is one of fmi2OK … fmi2Fatal (never fmi2Pending: DoStep is synchronous);
//! - a call on a NULL, freed or foreign component pointer returns fmi2Error;
//! - after fmi2Fatal an instance answers every call with fmi2Error or fmi2Fatal;
//! - fmi2Boolean values read are 0 or 1, every value a successful Get wrote is written,
//!   every String a successful GetString returned is a readable C string;
//! - fmi2Instantiate returns an instance exactly when its arguments are valid;
//! - serialized state bytes deserialize again, to a state that serializes to the same bytes;
//! - the logger is called with a non-NULL instance name and category, a status 0..=4, the
//!   message as the argument of the format "%s", and no trailing newline (the checks of
//!   [`crate::Log`]).
//!
//! Anything else (crash, abort, hang, panic in the FMU) is caught by the runner around it.
//!
//! For any model `M` of `fmi2_export` whose exports are the [`Api`] given: the host takes
//! the variable table, the GUID and the state format from `M` and checks the FMU's state
//! bytes against `fmi2_export::Instance::<M>` directly. Used by fuzz targets (with the
//! `arbitrary` feature, under which the argument types derive `arbitrary::Arbitrary`) and by
//! property tests (with proptest strategies for the same types). The host never passes a
//! count larger than a non-NULL array it allocated: that would be the host's bug, not the
//! FMU's. NULL arrays come with any count.

use std::ffi::{CStr, CString, c_int};
use std::ptr::{NonNull, null, null_mut};

use fmi2_export::types::*;
use fmi2_export::{Causality, Instance as Exported, Model, Type, Variability, Variable, state};

use std::collections::BTreeMap;

use crate::api::Api;
use crate::log::{self, Keep, Log};
use crate::slots::{Kind, SlotLog, Slots};

// -----------------------------------------------------------------------------------------
// Arguments

/// Values that break arithmetic, and a few that make sense as times, step sizes and values.
pub const SPECIAL: [f64; 32] = [
    0.0,
    -0.0,
    f64::NAN,
    -f64::NAN,
    f64::INFINITY,
    f64::NEG_INFINITY,
    1e300,
    -1e300,
    f64::MAX,
    f64::MIN,
    5e-324, // smallest subnormal
    -5e-324,
    1.1125369292536007e-308, // a subnormal, MIN_POSITIVE / 2
    f64::MIN_POSITIVE,
    f64::EPSILON,
    1e-300,
    1e-12,
    1e-9,
    1e-3,
    0.01,
    0.1,
    0.5,
    1.0,
    -1.0,
    2.0,
    10.0,
    -0.01,
    100.0,
    1e6,
    1e12,
    -1e12,
    9007199254740993.0,
];

/// A Real argument: any bit pattern, or one of [`SPECIAL`].
#[cfg_attr(feature = "arbitrary", derive(arbitrary::Arbitrary))]
#[derive(Clone, Copy, Debug)]
pub enum Real {
    Bits(f64),
    Special(u8),
}

impl Real {
    pub fn get(self) -> f64 {
        match self {
            Real::Bits(v) => v,
            Real::Special(k) => SPECIAL[k as usize % SPECIAL.len()],
        }
    }
}

/// A value reference: a row of the table, a Real that may be set after initialization
/// (input or tunable parameter), an output, any u32, just past the table, or near u32::MAX.
#[cfg_attr(feature = "arbitrary", derive(arbitrary::Arbitrary))]
#[derive(Clone, Copy, Debug)]
pub enum Vr {
    Row(u8),
    Tunable(u8),
    Output(u8),
    Raw(u32),
    PastEnd(u8),
    NearMax(u8),
}

/// The value references a [`Vr`] picks from.
struct Rows {
    n: u32,
    tunable: Vec<u32>,
    outputs: Vec<u32>,
}

impl Rows {
    fn new<K>(table: &[Variable<K>]) -> Self {
        let tunable = table
            .iter()
            .filter(|v| {
                v.ty == Type::Real && (v.causality == Causality::Input || v.variability == Variability::Tunable)
            })
            .map(|v| v.vr)
            .collect();
        let outputs = table.iter().filter(|v| v.causality == Causality::Output).map(|v| v.vr).collect();
        Rows { n: table.len() as u32, tunable, outputs }
    }
    fn pick(list: &[u32], k: u8) -> u32 {
        list.get(usize::from(k) % list.len().max(1)).copied().unwrap_or(0)
    }
    fn resolve(&self, v: Vr) -> u32 {
        match v {
            Vr::Row(k) => u32::from(k) % self.n,
            Vr::Tunable(k) => Self::pick(&self.tunable, k),
            Vr::Output(k) => Self::pick(&self.outputs, k),
            Vr::Raw(v) => v,
            Vr::PastEnd(k) => self.n.saturating_add(u32::from(k)),
            Vr::NearMax(k) => u32::MAX - u32::from(k),
        }
    }
}

/// The vr[] and value[] arrays of a Get/Set call.
#[cfg_attr(feature = "arbitrary", derive(arbitrary::Arbitrary))]
#[derive(Clone, Copy, Debug)]
pub enum Arrays {
    /// Both arrays, with exactly their length as the count.
    Valid,
    /// vr[] NULL, value[] valid, the count of value[].
    VrNull,
    /// vr[] valid, value[] NULL.
    ValueNull,
    /// Both NULL, with any count.
    BothNull(u64),
    /// Both non-NULL but dangling, count 0.
    EmptyDangling,
}

impl Arrays {
    fn ptrs<T>(self, vr: &[u32], values: *mut T, n_values: usize) -> (*const u32, *mut T, usize) {
        debug_assert_eq!(vr.len(), n_values);
        match self {
            Arrays::Valid => (vr.as_ptr(), values, vr.len()),
            Arrays::VrNull => (null(), values, n_values),
            Arrays::ValueNull => (vr.as_ptr(), null_mut(), vr.len()),
            Arrays::BothNull(n) => (null(), null_mut(), n as usize),
            Arrays::EmptyDangling => (NonNull::dangling().as_ptr(), NonNull::dangling().as_ptr(), 0),
        }
    }
}

/// Which component pointer a call gets.
#[cfg_attr(feature = "arbitrary", derive(arbitrary::Arbitrary))]
#[derive(Clone, Copy, Debug)]
pub enum Target {
    /// Instance slot 0 or 1: its live instance, or the address it had before it was freed
    /// (NULL if it never had one).
    A,
    B,
    Null,
    /// A pointer into the host's own memory, never an instance.
    Foreign,
}

#[cfg_attr(feature = "arbitrary", derive(arbitrary::Arbitrary))]
#[derive(Clone, Debug)]
pub enum Name {
    Valid,
    Null,
    Blank,
    Text(String),
}

#[cfg_attr(feature = "arbitrary", derive(arbitrary::Arbitrary))]
#[derive(Clone, Copy, Debug)]
pub enum FmuType {
    CoSimulation,
    ModelExchange,
    Raw(i32),
}

#[cfg_attr(feature = "arbitrary", derive(arbitrary::Arbitrary))]
#[derive(Clone, Debug)]
pub enum Guid {
    Valid,
    Null,
    /// The GUID without its last character.
    Prefix,
    Text(String),
}

#[cfg_attr(feature = "arbitrary", derive(arbitrary::Arbitrary))]
#[derive(Clone, Copy, Debug)]
pub enum Callbacks {
    /// functions = NULL.
    Null,
    /// A struct with logger = NULL.
    NoLogger,
    /// A recording logger.
    Logger,
}

/// A communication point.
#[cfg_attr(feature = "arbitrary", derive(arbitrary::Arbitrary))]
#[derive(Clone, Copy, Debug)]
pub enum Tc {
    /// The instance's current time as the host tracks it.
    Current,
    /// The current time plus this.
    Plus(Real),
    Raw(Real),
}

#[cfg_attr(feature = "arbitrary", derive(arbitrary::Arbitrary))]
#[derive(Clone, Debug)]
pub enum Category {
    /// One of the declared categories (and a few near misses).
    Known(u8),
    Null,
    Text(String),
    Bytes(Vec<u8>),
}

pub const CATEGORY_NAMES: [&str; 8] = [
    "logEvents",
    "logStatusWarning",
    "logStatusDiscard",
    "logStatusError",
    "logStatusFatal",
    "logAll",
    "",
    "logevents",
];

/// The buffer of fmi2SerializeFMUstate, relative to what fmi2SerializedFMUstateSize said.
#[cfg_attr(feature = "arbitrary", derive(arbitrary::Arbitrary))]
#[derive(Clone, Copy, Debug)]
pub enum Size {
    Exact,
    Less(u16),
    More(u16),
    Zero,
    /// A NULL buffer with the exact size.
    NullBuffer,
}

/// The bytes given to fmi2DeSerializeFMUstate.
#[cfg_attr(feature = "arbitrary", derive(arbitrary::Arbitrary))]
#[derive(Clone, Debug)]
pub enum Bytes {
    Raw(Vec<u8>),
    /// These bytes as the payload of a well-formed envelope (magic, version, GUID, length,
    /// checksum), so that they reach the semantic checks.
    Payload(Vec<u8>),
    /// The last bytes this host serialized, with edits (offset modulo the length, new byte),
    /// `cut` bytes taken off the end, then resealed (length and checksum fixed) or not.
    Edited {
        edits: Vec<(u16, u8)>,
        cut: u16,
        reseal: bool,
    },
    /// The last bytes this host serialized, unchanged.
    Last,
    /// A NULL buffer with this size.
    Null(u64),
}

/// A status query.
#[cfg_attr(feature = "arbitrary", derive(arbitrary::Arbitrary))]
#[derive(Clone, Copy, Debug)]
pub enum Query {
    Status,
    Real,
    Integer,
    Boolean,
    String,
}

/// Functions this FMU does not provide; each must refuse without touching its arguments.
#[cfg_attr(feature = "arbitrary", derive(arbitrary::Arbitrary))]
#[derive(Clone, Copy, Debug)]
pub enum Unsupported {
    CancelStep,
    GetDirectionalDerivative(u64, u64),
    SetRealInputDerivatives(u64),
    GetRealOutputDerivatives(u64),
}

/// A canned start, so that short inputs reach the interesting states.
#[cfg_attr(feature = "arbitrary", derive(arbitrary::Arbitrary))]
#[derive(Clone, Copy, Debug)]
pub enum Prelude {
    Nothing,
    /// Instance A instantiated with a logger.
    Instantiated {
        logging_on: bool,
    },
    /// Instance A set up at t = 0 and initialized.
    Initialized {
        logging_on: bool,
    },
    /// Initialized, then this many steps of 0.01 s.
    Stepped {
        steps: u8,
        logging_on: bool,
    },
}

/// One fmi2 call (or a short run of DoSteps) with its arguments.
#[cfg_attr(feature = "arbitrary", derive(arbitrary::Arbitrary))]
#[derive(Clone, Debug)]
pub enum Op {
    /// Into slot A (`b` false) or B; an instance already there is freed first.
    Instantiate {
        b: bool,
        name: Name,
        fmu_type: FmuType,
        guid: Guid,
        callbacks: Callbacks,
        resource: bool,
        visible: bool,
        logging_on: bool,
    },
    FreeInstance {
        t: Target,
    },
    SetupExperiment {
        t: Target,
        tolerance_defined: bool,
        tolerance: Real,
        start: Real,
        stop_defined: bool,
        stop: Real,
    },
    EnterInit {
        t: Target,
    },
    ExitInit {
        t: Target,
    },
    Terminate {
        t: Target,
    },
    Reset {
        t: Target,
    },
    /// Reset, SetupExperiment at 0, Enter and Exit initialization: back to a steppable state.
    Restart {
        t: Target,
    },
    DoStep {
        t: Target,
        tc: Tc,
        h: Real,
        no_set_prior: bool,
    },
    /// Up to 255 DoSteps of `h` from the current time, until one does not succeed.
    Run {
        t: Target,
        steps: u8,
        h: Real,
    },
    GetReal {
        t: Target,
        vrs: Vec<Vr>,
        arrays: Arrays,
    },
    GetInteger {
        t: Target,
        vrs: Vec<Vr>,
        arrays: Arrays,
    },
    GetBoolean {
        t: Target,
        vrs: Vec<Vr>,
        arrays: Arrays,
    },
    GetString {
        t: Target,
        vrs: Vec<Vr>,
        arrays: Arrays,
    },
    /// Every variable of the table, by type, in one call each.
    GetAll {
        t: Target,
    },
    SetReal {
        t: Target,
        values: Vec<(Vr, Real)>,
        arrays: Arrays,
    },
    SetInteger {
        t: Target,
        values: Vec<(Vr, i32)>,
        arrays: Arrays,
    },
    /// Raw fmi2Boolean values, not only 0 and 1.
    SetBoolean {
        t: Target,
        values: Vec<(Vr, i32)>,
        arrays: Arrays,
    },
    SetString {
        t: Target,
        values: Vec<(Vr, String)>,
        arrays: Arrays,
    },
    SetDebugLogging {
        t: Target,
        on: bool,
        categories: Vec<Category>,
        null_array: Option<u64>,
    },
    /// fmi2GetFMUstate into state variable `slot` (of 8, shared by both instances), or with
    /// a NULL pointer.
    GetState {
        t: Target,
        slot: u8,
        null: bool,
    },
    SetState {
        t: Target,
        slot: u8,
    },
    FreeState {
        t: Target,
        slot: u8,
        null: bool,
    },
    /// fmi2SerializedFMUstateSize (NULL size pointer if `null_size`), then
    /// fmi2SerializeFMUstate into a buffer of `size`.
    Serialize {
        t: Target,
        slot: u8,
        null_size: bool,
        size: Size,
    },
    /// fmi2DeSerializeFMUstate into state variable `slot` (NULL pointer if `null`).
    Deserialize {
        t: Target,
        slot: u8,
        bytes: Bytes,
        null: bool,
    },
    /// `kind` is an fmi2StatusKind (0..=3) or any other int.
    StatusQuery {
        t: Target,
        query: Query,
        kind: i8,
        null: bool,
    },
    Unsupported {
        t: Target,
        which: Unsupported,
    },
}

impl Op {
    /// A valid fmi2Instantiate into slot A (`b` false) or B: Co-Simulation, the right GUID,
    /// the host's logger, no resource location, not visible.
    pub fn instantiate(b: bool, logging_on: bool) -> Op {
        Op::Instantiate {
            b,
            name: Name::Valid,
            fmu_type: FmuType::CoSimulation,
            guid: Guid::Valid,
            callbacks: Callbacks::Logger,
            resource: false,
            visible: false,
            logging_on,
        }
    }
}

/// A whole call_sequence input.
#[cfg_attr(feature = "arbitrary", derive(arbitrary::Arbitrary))]
#[derive(Clone, Debug)]
pub struct Sequence {
    pub prelude: Prelude,
    pub ops: Vec<Op>,
}

// -----------------------------------------------------------------------------------------
// The logger

/// The callbacks of an [`Op::Instantiate`], with `log` as componentEnvironment.
fn callbacks(kind: Callbacks, log: &Log) -> fmi2CallbackFunctions {
    match kind {
        Callbacks::Logger => log.callbacks(),
        Callbacks::NoLogger | Callbacks::Null => log.callbacks_without_logger(),
    }
}

// -----------------------------------------------------------------------------------------
// The host

/// Options of the checks.
#[derive(Clone, Copy, Debug, Default)]
pub struct Strict {
    /// After a DoStep that succeeded, every Real output read must be finite (issue 5,
    /// item 4). Off by default: it is a property of the model, not of the FFI.
    pub finite_outputs: bool,
    /// Let a sequence end after an fmi2Fatal. Off by default: the FMU only returns fmi2Fatal
    /// for a panic it caught, which is a bug. (Under libFuzzer a panic aborts at once.)
    /// Either way the calls after it are checked.
    pub allow_fatal: bool,
}

impl Strict {
    /// From the environment: the variable `var` = 1 turns `finite_outputs` on.
    pub fn from_env(var: &str) -> Self {
        Strict { finite_outputs: std::env::var_os(var).is_some_and(|v| v == "1"), allow_fatal: false }
    }
}

/// The host: two instance slots of the model `M`, whose exports `api` holds.
pub struct Host<'a, M: Model> {
    api: &'a Api,
    table: &'static [Variable<M::Key>],
    rows: Rows,
    slots: Slots<Log>,
    /// The host's fmi2FMUstate variables.
    states: [fmi2FMUstate; 8],
    last_bytes: Vec<u8>,
    strict: Strict,
    /// Set when the last DoStep of an instance succeeded.
    stepped_ok: [bool; 2],
}

impl SlotLog for Log {
    fn breaches(&self) -> Option<Vec<String>> {
        (self.violations() > 0).then(|| self.problems())
    }
    fn last_text(&self) -> String {
        self.last()
    }
}

const SENTINEL_BITS: u64 = 0x7ff4_dead_beef_0bad;

fn ok_or_warning(s: fmi2Status) -> bool {
    s == fmi2Status::fmi2OK || s == fmi2Status::fmi2Warning
}

fn cstring(s: &str) -> CString {
    CString::new(s.replace('\0', " ")).expect("no NUL left")
}

impl<'a, M: Model> Host<'a, M> {
    pub fn new(api: &'a Api, strict: Strict) -> Self {
        let table = M::variables();
        let rows = Rows::new(table);
        Host {
            api,
            table,
            rows,
            slots: Slots::new("fmi2"),
            states: [null_mut(); 8],
            last_bytes: Vec::new(),
            strict,
            stepped_ok: [false; 2],
        }
    }

    /// Per function, how many calls returned fmi2OK or fmi2Warning, and how many did not.
    pub fn tally(&self) -> &BTreeMap<&'static str, (u64, u64)> {
        &self.slots.tally
    }

    /// The calls made.
    pub fn calls(&self) -> u64 {
        self.slots.calls
    }

    fn resolve(&self, t: Target) -> (fmi2Component, Kind) {
        self.slots.resolve(t)
    }

    /// The invariants of every returned status ([`Slots::status`], and no log message
    /// without an instance to go with); returns it.
    fn status(&mut self, k: Kind, s: fmi2Status, what: &'static str) -> fmi2Status {
        self.slots.status(k, s as i32, what);
        let o = log::orphans();
        assert!(o.is_empty(), "after {what}: {o:?}");
        s
    }

    fn set_time(&mut self, k: Kind, t: f64) {
        self.slots.set_time(k, t);
    }

    fn time(&self, k: Kind) -> f64 {
        self.slots.time(k)
    }

    /// The last successful time, when the instance will say (after SetFMUstate).
    fn sync_time(&mut self, c: fmi2Component, k: Kind) {
        if k == Kind::Dead {
            return;
        }
        let mut v = f64::NAN;
        let s = unsafe { (self.api.fmi2GetRealStatus)(c, fmi2LastSuccessfulTime, &mut v) };
        let s = self.status(k, s, "fmi2GetRealStatus(fmi2LastSuccessfulTime)");
        if s == fmi2Status::fmi2OK {
            assert!(v.is_finite(), "fmi2LastSuccessfulTime is {v}");
            self.set_time(k, v);
        }
    }

    pub fn prelude(&mut self, p: Prelude) {
        let (logging_on, init, steps) = match p {
            Prelude::Nothing => return,
            Prelude::Instantiated { logging_on } => (logging_on, false, 0),
            Prelude::Initialized { logging_on } => (logging_on, true, 0),
            Prelude::Stepped { steps, logging_on } => (logging_on, true, steps),
        };
        self.apply(&Op::instantiate(false, logging_on));
        if !init {
            return;
        }
        let t = Target::A;
        let r = |v: f64| Real::Bits(v);
        self.apply(&Op::SetupExperiment {
            t,
            tolerance_defined: false,
            tolerance: r(0.0),
            start: r(0.0),
            stop_defined: false,
            stop: r(0.0),
        });
        self.apply(&Op::EnterInit { t });
        self.apply(&Op::ExitInit { t });
        if steps > 0 {
            self.apply(&Op::Run { t, steps, h: r(0.01) });
        }
    }

    pub fn run(&mut self, seq: &Sequence) {
        self.prelude(seq.prelude);
        for op in &seq.ops {
            self.apply(op);
        }
    }

    pub fn apply(&mut self, op: &Op) {
        match op {
            Op::Instantiate { b, name, fmu_type, guid, callbacks: cb, resource, visible, logging_on } => {
                self.instantiate(usize::from(*b), name, *fmu_type, guid, *cb, *resource, *visible, *logging_on)
            }
            Op::FreeInstance { t } => self.free_instance(*t),
            Op::SetupExperiment { t, tolerance_defined, tolerance, start, stop_defined, stop } => {
                let (c, k) = self.resolve(*t);
                let s = unsafe {
                    (self.api.fmi2SetupExperiment)(
                        c,
                        *tolerance_defined as i32,
                        tolerance.get(),
                        start.get(),
                        *stop_defined as i32,
                        stop.get(),
                    )
                };
                if self.status(k, s, "fmi2SetupExperiment") == fmi2Status::fmi2OK {
                    self.set_time(k, start.get());
                }
            }
            Op::EnterInit { t } => {
                let (c, k) = self.resolve(*t);
                let s = unsafe { (self.api.fmi2EnterInitializationMode)(c) };
                self.status(k, s, "fmi2EnterInitializationMode");
            }
            Op::ExitInit { t } => {
                let (c, k) = self.resolve(*t);
                let s = unsafe { (self.api.fmi2ExitInitializationMode)(c) };
                self.status(k, s, "fmi2ExitInitializationMode");
            }
            Op::Terminate { t } => {
                let (c, k) = self.resolve(*t);
                let s = unsafe { (self.api.fmi2Terminate)(c) };
                self.status(k, s, "fmi2Terminate");
            }
            Op::Reset { t } => {
                let (c, k) = self.resolve(*t);
                let s = unsafe { (self.api.fmi2Reset)(c) };
                if self.status(k, s, "fmi2Reset") == fmi2Status::fmi2OK {
                    self.set_time(k, 0.0);
                }
            }
            Op::Restart { t } => {
                let r = Real::Bits(0.0);
                self.apply(&Op::Reset { t: *t });
                self.apply(&Op::SetupExperiment {
                    t: *t,
                    tolerance_defined: false,
                    tolerance: r,
                    start: r,
                    stop_defined: false,
                    stop: r,
                });
                self.apply(&Op::EnterInit { t: *t });
                self.apply(&Op::ExitInit { t: *t });
            }
            Op::DoStep { t, tc, h, no_set_prior } => {
                let (c, k) = self.resolve(*t);
                let now = self.time(k);
                let tc = match tc {
                    Tc::Current => now,
                    Tc::Plus(d) => now + d.get(),
                    Tc::Raw(v) => v.get(),
                };
                self.do_step(c, k, tc, h.get(), *no_set_prior);
            }
            Op::Run { t, steps, h } => {
                let (c, k) = self.resolve(*t);
                for _ in 0..*steps {
                    let tc = self.time(k);
                    if !ok_or_warning(self.do_step(c, k, tc, h.get(), true)) {
                        break;
                    }
                }
            }
            Op::GetReal { t, vrs, arrays } => {
                let vr = self.vrs(vrs);
                self.get_reals(*t, &vr, *arrays);
            }
            Op::GetInteger { t, vrs, arrays } => {
                let vr = self.vrs(vrs);
                self.get_integers(*t, &vr, *arrays);
            }
            Op::GetBoolean { t, vrs, arrays } => {
                let vr = self.vrs(vrs);
                self.get_booleans(*t, &vr, *arrays);
            }
            Op::GetString { t, vrs, arrays } => {
                let vr = self.vrs(vrs);
                self.get_strings(*t, &vr, *arrays);
            }
            Op::GetAll { t } => self.get_all(*t),
            Op::SetReal { t, values, arrays } => {
                let vr: Vec<u32> = values.iter().map(|(v, _)| self.rows.resolve(*v)).collect();
                let mut val: Vec<f64> = values.iter().map(|(_, x)| x.get()).collect();
                let (c, k) = self.resolve(*t);
                let (pv, pval, n) = arrays.ptrs(&vr, val.as_mut_ptr(), val.len());
                let s = unsafe { (self.api.fmi2SetReal)(c, pv, n, pval) };
                self.status(k, s, "fmi2SetReal");
            }
            Op::SetInteger { t, values, arrays } => {
                let vr: Vec<u32> = values.iter().map(|(v, _)| self.rows.resolve(*v)).collect();
                let mut val: Vec<i32> = values.iter().map(|(_, x)| *x).collect();
                let (c, k) = self.resolve(*t);
                let (pv, pval, n) = arrays.ptrs(&vr, val.as_mut_ptr(), val.len());
                let s = unsafe { (self.api.fmi2SetInteger)(c, pv, n, pval) };
                self.status(k, s, "fmi2SetInteger");
            }
            Op::SetBoolean { t, values, arrays } => {
                let vr: Vec<u32> = values.iter().map(|(v, _)| self.rows.resolve(*v)).collect();
                let mut val: Vec<i32> = values.iter().map(|(_, x)| *x).collect();
                let (c, k) = self.resolve(*t);
                let (pv, pval, n) = arrays.ptrs(&vr, val.as_mut_ptr(), val.len());
                let s = unsafe { (self.api.fmi2SetBoolean)(c, pv, n, pval) };
                self.status(k, s, "fmi2SetBoolean");
            }
            Op::SetString { t, values, arrays } => {
                let vr: Vec<u32> = values.iter().map(|(v, _)| self.rows.resolve(*v)).collect();
                let texts: Vec<CString> = values.iter().map(|(_, x)| cstring(x)).collect();
                let mut val: Vec<fmi2String> = texts.iter().map(|s| s.as_ptr()).collect();
                let (c, k) = self.resolve(*t);
                let (pv, pval, n) = arrays.ptrs(&vr, val.as_mut_ptr(), val.len());
                let s = unsafe { (self.api.fmi2SetString)(c, pv, n, pval) };
                self.status(k, s, "fmi2SetString");
            }
            Op::SetDebugLogging { t, on, categories, null_array } => {
                let owned: Vec<Option<CString>> = categories
                    .iter()
                    .map(|cat| match cat {
                        Category::Known(i) => Some(cstring(CATEGORY_NAMES[*i as usize % CATEGORY_NAMES.len()])),
                        Category::Null => None,
                        Category::Text(s) => Some(cstring(s)),
                        Category::Bytes(b) => {
                            Some(CString::new(b.iter().map(|&x| x.max(1)).collect::<Vec<u8>>()).expect("no NUL"))
                        }
                    })
                    .collect();
                let ptrs: Vec<fmi2String> = owned.iter().map(|s| s.as_ref().map_or(null(), |s| s.as_ptr())).collect();
                let (p, n) = match null_array {
                    Some(n) => (null(), *n as usize),
                    None => (ptrs.as_ptr(), ptrs.len()),
                };
                let (c, k) = self.resolve(*t);
                let s = unsafe { (self.api.fmi2SetDebugLogging)(c, *on as i32, n, p) };
                self.status(k, s, "fmi2SetDebugLogging");
            }
            Op::GetState { t, slot, null } => {
                let (c, k) = self.resolve(*t);
                let p: *mut fmi2FMUstate = if *null { null_mut() } else { &mut self.states[*slot as usize % 8] };
                let s = unsafe { (self.api.fmi2GetFMUstate)(c, p) };
                self.status(k, s, "fmi2GetFMUstate");
            }
            Op::SetState { t, slot } => {
                let (c, k) = self.resolve(*t);
                let s = unsafe { (self.api.fmi2SetFMUstate)(c, self.states[*slot as usize % 8]) };
                if self.status(k, s, "fmi2SetFMUstate") == fmi2Status::fmi2OK {
                    self.sync_time(c, k);
                }
            }
            Op::FreeState { t, slot, null } => {
                let (c, k) = self.resolve(*t);
                let p: *mut fmi2FMUstate = if *null { null_mut() } else { &mut self.states[*slot as usize % 8] };
                let s = unsafe { (self.api.fmi2FreeFMUstate)(c, p) };
                if self.status(k, s, "fmi2FreeFMUstate") == fmi2Status::fmi2OK && !*null {
                    assert!(
                        self.states[*slot as usize % 8].is_null(),
                        "fmi2FreeFMUstate must set the state variable to NULL"
                    );
                }
            }
            Op::Serialize { t, slot, null_size, size } => self.serialize(*t, *slot as usize % 8, *null_size, *size),
            Op::Deserialize { t, slot, bytes, null } => self.deserialize(*t, *slot as usize % 8, bytes, *null),
            Op::StatusQuery { t, query, kind, null } => self.status_query(*t, *query, *kind, *null),
            Op::Unsupported { t, which } => {
                let (c, k) = self.resolve(*t);
                let s = unsafe {
                    match *which {
                        Unsupported::CancelStep => (self.api.fmi2CancelStep)(c),
                        Unsupported::GetDirectionalDerivative(a, b) => (self.api.fmi2GetDirectionalDerivative)(
                            c,
                            null(),
                            a as usize,
                            null(),
                            b as usize,
                            null(),
                            null_mut(),
                        ),
                        Unsupported::SetRealInputDerivatives(n) => {
                            (self.api.fmi2SetRealInputDerivatives)(c, null(), n as usize, null(), null())
                        }
                        Unsupported::GetRealOutputDerivatives(n) => {
                            (self.api.fmi2GetRealOutputDerivatives)(c, null(), n as usize, null(), null_mut())
                        }
                    }
                };
                self.status(k, s, "an unsupported function");
                if k != Kind::Dead && !matches!(which, Unsupported::CancelStep) {
                    assert!(s >= fmi2Status::fmi2Error, "{which:?} is not provided, but returned {s:?}");
                }
            }
        }
    }

    fn vrs(&self, vrs: &[Vr]) -> Vec<u32> {
        vrs.iter().map(|v| self.rows.resolve(*v)).collect()
    }

    #[allow(clippy::too_many_arguments)]
    fn instantiate(
        &mut self,
        slot: usize,
        name: &Name,
        fmu_type: FmuType,
        guid: &Guid,
        cb: Callbacks,
        resource: bool,
        visible: bool,
        logging_on: bool,
    ) {
        if self.slots.occupied(slot) {
            self.free_instance(if slot == 0 { Target::A } else { Target::B });
        }
        let log = Log::with(Keep::Last);
        let functions = callbacks(cb, &log);
        let guid_ok = M::info().guid;
        let name_c = match name {
            Name::Valid => Some(cstring(if slot == 0 { "fuzz A" } else { "fuzz B" })),
            Name::Null => None,
            Name::Blank => Some(cstring(" \t ")),
            Name::Text(s) => Some(cstring(s)),
        };
        let guid_c = match guid {
            Guid::Valid => Some(cstring(guid_ok)),
            Guid::Null => None,
            Guid::Prefix => Some(cstring(&guid_ok[..guid_ok.len() - 1])),
            Guid::Text(s) => Some(cstring(s)),
        };
        let ty = match fmu_type {
            FmuType::CoSimulation => fmi2CoSimulation,
            FmuType::ModelExchange => fmi2ModelExchange,
            FmuType::Raw(v) => v,
        };
        let resource_c = cstring("file:///nonexistent/resources");
        let c = unsafe {
            (self.api.fmi2Instantiate)(
                name_c.as_ref().map_or(null(), |s| s.as_ptr()),
                ty,
                guid_c.as_ref().map_or(null(), |s| s.as_ptr()),
                if resource { resource_c.as_ptr() } else { null() },
                if matches!(cb, Callbacks::Null) { null() } else { &functions },
                visible as i32,
                logging_on as i32,
            )
        };
        self.slots.calls += 1;
        let valid = name_c.as_ref().is_some_and(|n| !n.to_bytes().iter().all(u8::is_ascii_whitespace))
            && ty == fmi2CoSimulation
            && guid_c.as_ref().is_some_and(|g| g.to_bytes() == guid_ok.as_bytes())
            && !matches!(cb, Callbacks::Null);
        let p = log.problems();
        assert!(p.is_empty(), "fmi2Instantiate: logger contract violations {p:?}");
        assert_eq!(!c.is_null(), valid, "fmi2Instantiate({name:?}, {fmu_type:?}, {guid:?}, {cb:?}) returned {c:?}");
        if !c.is_null() {
            self.slots.insert(slot, c, log, "fmi2Instantiate");
            self.stepped_ok[slot] = false;
        }
    }

    fn free_instance(&mut self, t: Target) {
        let (c, k) = self.resolve(t);
        unsafe { (self.api.fmi2FreeInstance)(c) };
        self.slots.calls += 1;
        // The log outlived the instance; now it goes.
        drop(self.slots.remove(k, "fmi2FreeInstance"));
        let o = log::orphans();
        assert!(o.is_empty(), "after fmi2FreeInstance: {o:?}");
    }

    fn do_step(&mut self, c: fmi2Component, k: Kind, tc: f64, h: f64, no_set_prior: bool) -> fmi2Status {
        let s = unsafe { (self.api.fmi2DoStep)(c, tc, h, no_set_prior as i32) };
        let s = self.status(k, s, "fmi2DoStep");
        if let Kind::Live(i) = k {
            self.stepped_ok[i] = ok_or_warning(s);
            if ok_or_warning(s) {
                self.set_time(k, tc + h);
                if self.strict.finite_outputs {
                    self.check_finite_outputs(c, k, tc + h);
                }
            }
        }
        s
    }

    fn check_finite_outputs(&mut self, c: fmi2Component, k: Kind, t: f64) {
        let vr: Vec<u32> = self
            .table
            .iter()
            .filter(|v| v.ty == Type::Real && v.causality == Causality::Output)
            .map(|v| v.vr)
            .collect();
        let mut out = vec![0.0; vr.len()];
        let s = unsafe { (self.api.fmi2GetReal)(c, vr.as_ptr(), vr.len(), out.as_mut_ptr()) };
        let s = self.status(k, s, "fmi2GetReal (outputs after a step)");
        assert!(ok_or_warning(s), "fmi2GetReal of the outputs after a successful step returned {s:?}");
        for (v, x) in vr.iter().zip(&out) {
            assert!(x.is_finite(), "after a successful step to t = {t}: output {} = {x}", self.table[*v as usize].name);
        }
    }

    fn get_reals(&mut self, t: Target, vr: &[u32], arrays: Arrays) -> fmi2Status {
        let (c, k) = self.resolve(t);
        let mut out = vec![f64::from_bits(SENTINEL_BITS); vr.len()];
        let (pv, po, n) = arrays.ptrs(vr, out.as_mut_ptr(), out.len());
        let s = unsafe { (self.api.fmi2GetReal)(c, pv, n, po) };
        let s = self.status(k, s, "fmi2GetReal");
        if s == fmi2Status::fmi2OK && matches!(arrays, Arrays::Valid) {
            for (v, x) in vr.iter().zip(&out) {
                assert_ne!(x.to_bits(), SENTINEL_BITS, "fmi2GetReal returned OK without writing vr {v}");
            }
        }
        s
    }

    fn get_integers(&mut self, t: Target, vr: &[u32], arrays: Arrays) -> fmi2Status {
        let (c, k) = self.resolve(t);
        let mut out = vec![i32::MIN + 7; vr.len()];
        let (pv, po, n) = arrays.ptrs(vr, out.as_mut_ptr(), out.len());
        let s = unsafe { (self.api.fmi2GetInteger)(c, pv, n, po) };
        self.status(k, s, "fmi2GetInteger")
    }

    fn get_booleans(&mut self, t: Target, vr: &[u32], arrays: Arrays) -> fmi2Status {
        let (c, k) = self.resolve(t);
        let mut out = vec![-77; vr.len()];
        let (pv, po, n) = arrays.ptrs(vr, out.as_mut_ptr(), out.len());
        let s = unsafe { (self.api.fmi2GetBoolean)(c, pv, n, po) };
        let s = self.status(k, s, "fmi2GetBoolean");
        if s == fmi2Status::fmi2OK && matches!(arrays, Arrays::Valid) {
            for (v, b) in vr.iter().zip(&out) {
                assert!(*b == fmi2True || *b == fmi2False, "fmi2GetBoolean of vr {v} gave {b}, not 0 or 1");
            }
        }
        s
    }

    fn get_strings(&mut self, t: Target, vr: &[u32], arrays: Arrays) -> fmi2Status {
        let (c, k) = self.resolve(t);
        let mut out: Vec<fmi2String> = vec![null(); vr.len()];
        let (pv, po, n) = arrays.ptrs(vr, out.as_mut_ptr(), out.len());
        let s = unsafe { (self.api.fmi2GetString)(c, pv, n, po) };
        let s = self.status(k, s, "fmi2GetString");
        if s == fmi2Status::fmi2OK && matches!(arrays, Arrays::Valid) {
            for (v, p) in vr.iter().zip(&out) {
                assert!(!p.is_null(), "fmi2GetString of vr {v} returned OK and NULL");
                // SAFETY: the FMU's string, valid until the instance's next call.
                let _ = unsafe { CStr::from_ptr(*p) }.to_bytes().len();
            }
        }
        s
    }

    fn get_all(&mut self, t: Target) {
        for ty in [Type::Real, Type::Integer, Type::Boolean, Type::String] {
            let vr: Vec<u32> = self.table.iter().filter(|v| v.ty == ty).map(|v| v.vr).collect();
            match ty {
                Type::Real => self.get_reals(t, &vr, Arrays::Valid),
                Type::Integer => self.get_integers(t, &vr, Arrays::Valid),
                Type::Boolean => self.get_booleans(t, &vr, Arrays::Valid),
                Type::String => self.get_strings(t, &vr, Arrays::Valid),
            };
        }
    }

    fn serialize(&mut self, t: Target, slot: usize, null_size: bool, size: Size) {
        let (c, k) = self.resolve(t);
        let state = self.states[slot];
        let mut needed = usize::MAX;
        let s = unsafe {
            (self.api.fmi2SerializedFMUstateSize)(c, state, if null_size { null_mut() } else { &mut needed })
        };
        let s = self.status(k, s, "fmi2SerializedFMUstateSize");
        if s != fmi2Status::fmi2OK {
            needed = 0;
        } else {
            assert!(!null_size, "fmi2SerializedFMUstateSize with a NULL size pointer returned OK");
            assert!(needed > 0 && needed < 1 << 20, "fmi2SerializedFMUstateSize gave {needed}");
        }
        let n = match size {
            Size::Exact | Size::NullBuffer => needed,
            Size::Less(d) => needed.saturating_sub(usize::from(d) + 1),
            Size::More(d) => needed + usize::from(d),
            Size::Zero => 0,
        };
        let mut buf = vec![0xa5u8; n];
        let p = if matches!(size, Size::NullBuffer) { null_mut() } else { buf.as_mut_ptr() as *mut fmi2Byte };
        let s = unsafe { (self.api.fmi2SerializeFMUstate)(c, state, p, n) };
        let s = self.status(k, s, "fmi2SerializeFMUstate");
        if s == fmi2Status::fmi2OK && needed > 0 {
            assert!(n >= needed && !p.is_null(), "fmi2SerializeFMUstate returned OK into {n} bytes (needs {needed})");
            buf.truncate(needed);
            round_trip::<M>(&buf);
            self.last_bytes = buf;
        }
    }

    fn deserialize(&mut self, t: Target, slot: usize, bytes: &Bytes, null_out: bool) {
        let data: Vec<u8>;
        let (p, n) = match bytes {
            Bytes::Raw(b) => (b.as_ptr(), b.len()),
            Bytes::Payload(b) => {
                data = seal::<M>(b);
                (data.as_ptr(), data.len())
            }
            Bytes::Edited { edits, cut, reseal: fix } => {
                let mut b = self.last_bytes.clone();
                if !b.is_empty() {
                    for &(at, v) in edits {
                        let i = usize::from(at) % b.len();
                        b[i] = v;
                    }
                }
                b.truncate(b.len().saturating_sub(usize::from(*cut)));
                if let Some(r) = fix.then(|| reseal(&b)).flatten() {
                    b = r;
                }
                data = b;
                (data.as_ptr(), data.len())
            }
            Bytes::Last => (self.last_bytes.as_ptr(), self.last_bytes.len()),
            Bytes::Null(n) => (null(), *n as usize),
        };
        let (c, k) = self.resolve(t);
        let out: *mut fmi2FMUstate = if null_out { null_mut() } else { &mut self.states[slot] };
        let s = unsafe { (self.api.fmi2DeSerializeFMUstate)(c, p as *const fmi2Byte, n, out) };
        let s = self.status(k, s, "fmi2DeSerializeFMUstate");
        if s == fmi2Status::fmi2OK && !p.is_null() {
            // SAFETY: p points to n bytes the host owns (data or last_bytes).
            let b = unsafe { std::slice::from_raw_parts(p, n) };
            assert!(
                Exported::<M>::deserialize(b).is_ok(),
                "fmi2DeSerializeFMUstate accepted bytes Instance::deserialize refuses"
            );
        }
    }

    fn status_query(&mut self, t: Target, q: Query, kind: i8, null_value: bool) {
        let (c, k) = self.resolve(t);
        let kind = i32::from(kind);
        let mut real = f64::from_bits(SENTINEL_BITS);
        let mut int: c_int = -77;
        let mut string: fmi2String = null();
        let s = unsafe {
            match q {
                Query::Status => (self.api.fmi2GetStatus)(c, kind, if null_value { null_mut() } else { &mut int }),
                Query::Real => (self.api.fmi2GetRealStatus)(c, kind, if null_value { null_mut() } else { &mut real }),
                Query::Integer => {
                    (self.api.fmi2GetIntegerStatus)(c, kind, if null_value { null_mut() } else { &mut int })
                }
                Query::Boolean => {
                    (self.api.fmi2GetBooleanStatus)(c, kind, if null_value { null_mut() } else { &mut int })
                }
                Query::String => {
                    (self.api.fmi2GetStringStatus)(c, kind, if null_value { null_mut() } else { &mut string })
                }
            }
        };
        let s = self.status(k, s, "a status query");
        if s == fmi2Status::fmi2OK {
            assert!(!null_value, "{q:?} status query with a NULL value pointer returned OK");
            match q {
                Query::Real => assert!(real.is_finite(), "fmi2GetRealStatus({kind}) gave {real}"),
                Query::Boolean => assert!(int == 0 || int == 1, "fmi2GetBooleanStatus({kind}) gave {int}"),
                Query::String => assert!(!string.is_null(), "fmi2GetStringStatus returned OK and NULL"),
                _ => {}
            }
        }
    }

    /// Frees every live instance (and with it its FMU states); checks for fmi2Fatal.
    pub fn finish(&mut self) {
        for t in [Target::A, Target::B] {
            let (_, k) = self.resolve(t);
            if matches!(k, Kind::Live(_)) {
                self.free_instance(t);
            }
        }
        self.states = [null_mut(); 8];
        if !self.strict.allow_fatal {
            let f = &self.slots.fatals;
            assert!(f.is_empty(), "fmi2Fatal (an internal panic) from {f:?}");
        }
    }

    /// The bytes of instance A's state, serialized (after whatever ran before).
    pub fn serialized_a(&mut self) -> Vec<u8> {
        self.last_bytes.clear();
        self.apply(&Op::GetState { t: Target::A, slot: 7, null: false });
        self.apply(&Op::Serialize { t: Target::A, slot: 7, null_size: false, size: Size::Exact });
        self.apply(&Op::FreeState { t: Target::A, slot: 7, null: false });
        assert!(!self.last_bytes.is_empty(), "instance A serialized nothing");
        self.last_bytes.clone()
    }
}

impl<M: Model> Drop for Host<'_, M> {
    fn drop(&mut self) {
        // Free what is still live even when a check failed, so that a failing property
        // test does not leak instances into the next case.
        for l in self.slots.drain() {
            unsafe { (self.api.fmi2FreeInstance)(l.c) };
        }
        log::clear_orphans();
    }
}

/// Serialized state bytes after a prelude (a seed for the fuzzer and the property tests).
pub fn sample_state<M: Model>(api: &Api, p: Prelude) -> Vec<u8> {
    let mut host = Host::<M>::new(api, Strict::default());
    host.prelude(p);
    let b = host.serialized_a();
    host.finish();
    b
}

/// Runs one call sequence on a fresh host; returns the host (its counts).
pub fn call_sequence<'a, M: Model>(api: &'a Api, seq: &Sequence, strict: Strict) -> Host<'a, M> {
    let mut host = Host::new(api, strict);
    host.run(seq);
    host.finish();
    host
}

// -----------------------------------------------------------------------------------------
// State bytes

/// `payload` in a well-formed frame: magic, versions, GUID, length, checksum.
pub fn seal<M: Model>(payload: &[u8]) -> Vec<u8> {
    state::frame(Exported::<M>::owner(), payload)
}

/// Offset of the GUID's length in a frame (after the magic and the version).
const GUID_LEN_AT: usize = 12;

/// `bytes` (a whole state) with its payload length and checksum recomputed, if its GUID
/// length field leaves room for them.
pub fn reseal(bytes: &[u8]) -> Option<Vec<u8>> {
    let mut b = bytes.to_vec();
    let n = u32::from_le_bytes(b.get(GUID_LEN_AT..GUID_LEN_AT + 4)?.try_into().ok()?) as usize;
    let len_at = (GUID_LEN_AT + 4).checked_add(n)?;
    let payload_at = len_at.checked_add(8)?;
    let body_len = b.len().checked_sub(8)?;
    let payload_len = body_len.checked_sub(payload_at)? as u64;
    b[len_at..payload_at].copy_from_slice(&payload_len.to_le_bytes());
    let sum = state::fnv1a(&b[..body_len]);
    b[body_len..].copy_from_slice(&sum.to_le_bytes());
    Some(b)
}

/// The payload of well-formed state bytes.
pub fn payload(bytes: &[u8]) -> &[u8] {
    let n = u32::from_le_bytes(bytes[GUID_LEN_AT..GUID_LEN_AT + 4].try_into().expect("4 bytes")) as usize;
    &bytes[GUID_LEN_AT + 4 + n + 8..bytes.len() - 8]
}

/// Bytes the FMU serialized deserialize again, to a state that serializes to the same bytes.
pub fn round_trip<M: Model>(bytes: &[u8]) {
    let core =
        Exported::<M>::deserialize(bytes).unwrap_or_else(|e| panic!("the FMU's own state bytes are refused: {e}"));
    let again = Exported::serialize(&core);
    assert!(again == bytes, "state bytes change on a round trip (deserialize, serialize)");
}

/// The state_bytes check of one input: the bytes as they are, as a sealed payload, and
/// resealed (when it starts with the model's state magic); each through
/// `fmi2_export::Instance::deserialize` directly and fmi2DeSerializeFMUstate on a live
/// instance, and when accepted SetFMUstate, DoStep and every Get.
pub fn state_bytes<M: Model>(api: &Api, data: &[u8]) {
    let mut host = Host::<M>::new(api, Strict::default());
    host.prelude(Prelude::Initialized { logging_on: false });
    state_bytes_one(&mut host, data);
    state_bytes_one(&mut host, &seal::<M>(data));
    if let Some(r) = data.starts_with(&M::info().state_magic).then(|| reseal(data)).flatten() {
        state_bytes_one(&mut host, &r);
    }
    host.finish();
}

fn state_bytes_one<M: Model>(host: &mut Host<M>, bytes: &[u8]) {
    let direct = Exported::<M>::deserialize(bytes);
    if let Ok(core) = &direct {
        // An accepted state has a canonical form that round-trips.
        let again = Exported::serialize(core);
        round_trip::<M>(&again);
    }
    let (c, k) = host.resolve(Target::A);
    assert!(matches!(k, Kind::Live(0)), "the prelude instantiates");
    let mut state: fmi2FMUstate = null_mut();
    let s =
        unsafe { (host.api.fmi2DeSerializeFMUstate)(c, bytes.as_ptr() as *const fmi2Byte, bytes.len(), &mut state) };
    let s = host.status(k, s, "fmi2DeSerializeFMUstate");
    assert_eq!(
        s == fmi2Status::fmi2OK,
        direct.is_ok(),
        "fmi2DeSerializeFMUstate returned {s:?}, Instance::deserialize {:?}",
        direct.as_ref().map(|_| ()).map_err(|e| e.as_str())
    );
    if s != fmi2Status::fmi2OK {
        assert!(state.is_null(), "a refused state must not give a handle");
        return;
    }
    let core = direct.expect("checked");
    // The handle serializes to the canonical bytes.
    let mut n = 0usize;
    let s = unsafe { (host.api.fmi2SerializedFMUstateSize)(c, state, &mut n) };
    assert_eq!(host.status(k, s, "fmi2SerializedFMUstateSize"), fmi2Status::fmi2OK);
    let mut buf = vec![0u8; n];
    let s = unsafe { (host.api.fmi2SerializeFMUstate)(c, state, buf.as_mut_ptr() as *mut fmi2Byte, n) };
    assert_eq!(host.status(k, s, "fmi2SerializeFMUstate"), fmi2Status::fmi2OK);
    assert!(buf == Exported::serialize(&core), "a deserialized handle serializes differently");
    let s = unsafe { (host.api.fmi2SetFMUstate)(c, state) };
    let set = host.status(k, s, "fmi2SetFMUstate");
    let mut slot = state;
    let s = unsafe { (host.api.fmi2FreeFMUstate)(c, &mut slot) };
    assert_eq!(host.status(k, s, "fmi2FreeFMUstate"), fmi2Status::fmi2OK);
    if set == fmi2Status::fmi2OK {
        // Whatever state the bytes put the instance in, it answers.
        host.get_all(Target::A);
        let mut tc = core.fsm.time;
        for h in [0.01, 1e-3, 0.5] {
            let s = host.do_step(c, k, tc, h, true);
            if !ok_or_warning(s) {
                break;
            }
            tc += h;
        }
        host.get_all(Target::A);
        host.status_query(Target::A, Query::Real, fmi2LastSuccessfulTime as i8, false);
        host.status_query(Target::A, Query::Boolean, fmi2Terminated as i8, false);
        let mut again: fmi2FMUstate = null_mut();
        let s = unsafe { (host.api.fmi2GetFMUstate)(c, &mut again) };
        if host.status(k, s, "fmi2GetFMUstate") == fmi2Status::fmi2OK {
            host.states[0] = again;
            host.serialize(Target::A, 0, false, Size::Exact);
            let s = unsafe { (host.api.fmi2FreeFMUstate)(c, &mut host.states[0]) };
            assert_eq!(host.status(k, s, "fmi2FreeFMUstate"), fmi2Status::fmi2OK);
        }
    }
}
