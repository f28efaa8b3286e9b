//! The FMI 3.0 counterpart of `fmi2_host::calls`: a host that drives an FMU's fmi3 functions
//! in process with arbitrary calls and arguments, and checks after every call what must hold
//! whatever the host does:
//!
//! - every status is one of fmi3OK … fmi3Fatal;
//! - a call on a NULL, freed or foreign instance pointer returns fmi3Error;
//! - a Get or Set whose nValues is not the number of values of the variables asked for (all
//!   of them known, both arrays given) returns fmi3Error; so does every function of a
//!   capability the FMU lacks;
//! - after fmi3Fatal an instance answers every call with fmi3Error or fmi3Fatal;
//! - fmi3Boolean values read are 0 or 1, every value a successful Get wrote is written, every
//!   String a successful GetString returned is a readable C string; fmi3DoStep's
//!   out-arguments are 0/1 and a finite lastSuccessfulTime when it succeeds;
//! - fmi3InstantiateCoSimulation returns an instance exactly when its arguments are valid;
//! - serialized state bytes deserialize again, to a state that serializes to the same bytes,
//!   and what fmi3DeserializeFMUState accepts `fmi2_export::Instance::deserialize_for` does;
//! - the logger is called with a non-NULL category and message and a status 0..=4 (the
//!   checks of [`crate::Log`]).
//!
//! Anything else (crash, abort, hang, panic in the FMU) is caught by the runner around it.
//! The argument types shared with FMI 2.0 (`Real`, `Vr`, `Target`, `Name`, `Tc`, `Size`,
//! `Bytes`, `Prelude`, `Category`) and the state-frame helpers are `fmi2_host::calls`'s; with
//! the `arbitrary` feature the types here derive `arbitrary::Arbitrary`, for the cargo-fuzz
//! target `call_sequence_fmi3`.

use std::collections::BTreeMap;
use std::ffi::{CStr, CString};
use std::ptr::{NonNull, null, null_mut};

use fmi2_export::state::{self, Owner};
use fmi2_export::{Causality, Instance as Core, Model, Type, Variability};
pub use fmi2_host::calls::{Bytes, Strict};
use fmi2_host::calls::{CATEGORY_NAMES, Category, Name, Prelude, Real, Size, Target, Tc, Vr, reseal};
use fmi2_host::slots::{Kind, SlotLog, Slots};
use fmi3_export::types::fmi3Status::{self, *};
use fmi3_export::types::*;
use fmi3_export::{Kind as VarKind, View};

use crate::{Api, Log};

// -----------------------------------------------------------------------------------------
// Arguments

/// The vr[] and values[] arrays of a Get/Set call.
#[cfg_attr(feature = "arbitrary", derive(arbitrary::Arbitrary))]
#[derive(Clone, Copy, Debug)]
pub enum Arrays {
    /// Both arrays; nValues as [`Count`] says.
    Valid(Count),
    /// vr[] NULL with its count, values[] valid.
    VrNull,
    /// vr[] valid, values[] NULL with nValues = the count needed.
    ValuesNull,
    /// Both NULL, with any counts.
    BothNull(u64, u64),
    /// Both non-NULL but dangling, counts 0.
    EmptyDangling,
}

/// nValues (and the length of values[]) relative to the number of values the variables have.
#[cfg_attr(feature = "arbitrary", derive(arbitrary::Arbitrary))]
#[derive(Clone, Copy, Debug)]
pub enum Count {
    Exact,
    /// That many fewer (at least one), never below 0.
    Less(u8),
    /// That many more (at least one).
    More(u8),
}

#[cfg_attr(feature = "arbitrary", derive(arbitrary::Arbitrary))]
#[derive(Clone, Debug)]
pub enum Token {
    Valid,
    Null,
    /// The token without its last character.
    Prefix,
    Text(String),
}

/// Functions this FMU does not provide; each must refuse.
#[cfg_attr(feature = "arbitrary", derive(arbitrary::Arbitrary))]
#[derive(Clone, Copy, Debug)]
pub enum Unsupported {
    EnterEventMode,
    EnterStepMode,
    EnterConfigurationMode,
    GetFloat32(u8),
    GetDirectionalDerivative(u64, u64),
    GetOutputDerivatives(u64),
}

/// One fmi3 call (or a short run of DoSteps) with its arguments.
#[cfg_attr(feature = "arbitrary", derive(arbitrary::Arbitrary))]
#[derive(Clone, Debug)]
pub enum Op {
    /// fmi3InstantiateCoSimulation into slot A (`b` false) or B; an instance already there is
    /// freed first. `required` requiredIntermediateVariables (a valid array of that length).
    Instantiate {
        b: bool,
        name: Name,
        token: Token,
        event_mode: bool,
        early_return: bool,
        required: u8,
        logger: bool,
        resource: bool,
        visible: bool,
        logging_on: bool,
    },
    FreeInstance {
        t: Target,
    },
    EnterInit {
        t: Target,
        tolerance_defined: bool,
        tolerance: Real,
        start: Real,
        stop_defined: bool,
        stop: Real,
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
    /// Reset, EnterInitializationMode at 0 and Exit: back to Step Mode.
    Restart {
        t: Target,
    },
    /// `null_outs`: bit i set passes NULL for out-argument i (eventHandlingNeeded,
    /// terminateSimulation, earlyReturn, lastSuccessfulTime).
    DoStep {
        t: Target,
        tc: Tc,
        h: Real,
        no_set_prior: bool,
        null_outs: u8,
    },
    /// Up to 255 DoSteps of `h` from the current time, until one does not succeed.
    Run {
        t: Target,
        steps: u8,
        h: Real,
    },
    GetFloat64 {
        t: Target,
        vrs: Vec<Vr>,
        arrays: Arrays,
    },
    GetInt32 {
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
    /// Every variable, by type, in one call each.
    GetAll {
        t: Target,
    },
    /// The values are used in turn (repeated, or cut) for as many as the call passes.
    SetFloat64 {
        t: Target,
        vrs: Vec<Vr>,
        values: Vec<Real>,
        arrays: Arrays,
    },
    SetInt32 {
        t: Target,
        vrs: Vec<Vr>,
        values: Vec<i32>,
        arrays: Arrays,
    },
    /// Raw fmi3Boolean bytes, not only 0 and 1.
    SetBoolean {
        t: Target,
        vrs: Vec<Vr>,
        values: Vec<u8>,
        arrays: Arrays,
    },
    SetString {
        t: Target,
        vrs: Vec<Vr>,
        values: Vec<String>,
        arrays: Arrays,
    },
    SetDebugLogging {
        t: Target,
        on: bool,
        categories: Vec<Category>,
        null_array: Option<u64>,
    },
    /// fmi3GetFMUState into state variable `slot` (of 8, shared by both instances), or with a
    /// NULL pointer.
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
    /// fmi3SerializedFMUStateSize (NULL size pointer if `null_size`), then
    /// fmi3SerializeFMUState into a buffer of `size`.
    Serialize {
        t: Target,
        slot: u8,
        null_size: bool,
        size: Size,
    },
    /// fmi3DeserializeFMUState into state variable `slot` (NULL pointer if `null`).
    Deserialize {
        t: Target,
        slot: u8,
        bytes: Bytes,
        null: bool,
    },
    Unsupported {
        t: Target,
        which: Unsupported,
    },
}

impl Op {
    /// A valid fmi3InstantiateCoSimulation into slot A (`b` false) or B.
    pub fn instantiate(b: bool, logging_on: bool) -> Op {
        Op::Instantiate {
            b,
            name: Name::Valid,
            token: Token::Valid,
            event_mode: false,
            early_return: false,
            required: 0,
            logger: true,
            resource: false,
            visible: false,
            logging_on,
        }
    }
}

/// A whole call_sequence_fmi3 input.
#[cfg_attr(feature = "arbitrary", derive(arbitrary::Arbitrary))]
#[derive(Clone, Debug)]
pub struct Sequence {
    pub prelude: Prelude,
    pub ops: Vec<Op>,
}

// -----------------------------------------------------------------------------------------
// The host

/// The value references a [`Vr`] picks from, and each variable's number of values.
struct Vrs {
    /// Values per value reference (index = vr).
    len: Vec<usize>,
    ty: Vec<Option<Type>>,
    tunable: Vec<u32>,
    outputs: Vec<u32>,
}

impl Vrs {
    fn new<M: Model>(view: &View) -> Self {
        let table = M::variables();
        let n = view.iter().map(|v| v.vr as usize + 1).max().unwrap_or(0);
        let (mut len, mut ty) = (vec![0; n], vec![None; n]);
        let (mut tunable, mut outputs) = (Vec::new(), Vec::new());
        for v in view.iter() {
            len[v.vr as usize] = v.len();
            ty[v.vr as usize] = Some(v.ty);
            if v.kind == VarKind::Time {
                continue;
            }
            let row = &table[v.rows[0] as usize];
            if v.ty == Type::Real && (row.causality == Causality::Input || row.variability == Variability::Tunable) {
                tunable.push(v.vr);
            }
            if row.causality == Causality::Output {
                outputs.push(v.vr);
            }
        }
        Vrs { len, ty, tunable, outputs }
    }
    fn pick(list: &[u32], k: u8) -> u32 {
        list.get(usize::from(k) % list.len().max(1)).copied().unwrap_or(0)
    }
    fn resolve(&self, v: Vr) -> u32 {
        let n = self.len.len() as u32;
        match v {
            Vr::Row(k) => u32::from(k) % n.max(1),
            Vr::Tunable(k) => Self::pick(&self.tunable, k),
            Vr::Output(k) => Self::pick(&self.outputs, k),
            Vr::Raw(v) => v,
            Vr::PastEnd(k) => n.saturating_add(u32::from(k)),
            Vr::NearMax(k) => u32::MAX - u32::from(k),
        }
    }
    /// The number of values of `vrs` as variables of `ty`, if every one is one.
    fn needed(&self, vrs: &[u32], ty: Type) -> Option<usize> {
        vrs.iter().try_fold(0, |n, &vr| {
            let i = vr as usize;
            (self.ty.get(i).copied().flatten() == Some(ty)).then(|| n + self.len[i])
        })
    }
    fn of_type(&self, ty: Type) -> Vec<u32> {
        (0..self.len.len() as u32).filter(|&vr| self.ty[vr as usize] == Some(ty)).collect()
    }
}

/// The host: two instance slots of the model `M`, whose fmi3 exports `api` holds.
pub struct Host<'a, M: Model> {
    api: &'a Api,
    token: &'static str,
    vrs: Vrs,
    slots: Slots<Log>,
    /// The host's fmi3FMUState variables.
    states: [fmi3FMUState; 8],
    last_bytes: Vec<u8>,
    strict: Strict,
    model: std::marker::PhantomData<M>,
}

impl SlotLog for Log {
    fn breaches(&self) -> Option<Vec<String>> {
        let p = self.problems();
        (!p.is_empty()).then_some(p)
    }
    fn last_text(&self) -> String {
        self.last().map(|m| m.2).unwrap_or_default()
    }
    /// Keeps the log short: only the last message is looked at.
    fn tidy(&self) {
        if self.count() > 64 {
            self.clear();
        }
    }
}

const SENTINEL_BITS: u64 = 0x7ff4_dead_beef_0bad;

fn ok_or_warning(s: fmi3Status) -> bool {
    s == fmi3OK || s == fmi3Warning
}

fn cstring(s: &str) -> CString {
    CString::new(s.replace('\0', " ")).expect("no NUL left")
}

/// The pointers and counts of a Get/Set of `vr` whose variables have `needed` values (as
/// far as known), over `buf`, which the caller sized with [`buffer_len`].
fn ptrs<T>(arrays: Arrays, vr: &[u32], buf: &mut [T]) -> (*const u32, usize, *mut T, usize) {
    match arrays {
        Arrays::Valid(_) => (vr.as_ptr(), vr.len(), buf.as_mut_ptr(), buf.len()),
        Arrays::VrNull => (null(), vr.len(), buf.as_mut_ptr(), buf.len()),
        Arrays::ValuesNull => (vr.as_ptr(), vr.len(), null_mut(), buf.len()),
        Arrays::BothNull(a, b) => (null(), a as usize, null_mut(), b as usize),
        Arrays::EmptyDangling => (NonNull::dangling().as_ptr(), 0, NonNull::dangling().as_ptr(), 0),
    }
}

/// The length of values[] for `needed` values: as `arrays` says for Valid, else `needed`.
fn buffer_len(arrays: Arrays, needed: usize) -> usize {
    match arrays {
        Arrays::Valid(Count::Less(d)) => needed.saturating_sub(usize::from(d) + 1),
        Arrays::Valid(Count::More(d)) => needed + usize::from(d) + 1,
        _ => needed,
    }
}

impl<'a, M: Model> Host<'a, M> {
    /// A host of the exports `api`, built with the instantiation token `token`.
    pub fn new(api: &'a Api, token: &'static str, strict: Strict) -> Self {
        let view = View::new(M::variables());
        Host {
            api,
            token,
            vrs: Vrs::new::<M>(&view),
            slots: Slots::new("fmi3"),
            states: [null_mut(); 8],
            last_bytes: Vec::new(),
            strict,
            model: std::marker::PhantomData,
        }
    }

    /// Per function, how many calls returned fmi3OK or fmi3Warning, and how many did not.
    pub fn tally(&self) -> &BTreeMap<&'static str, (u64, u64)> {
        &self.slots.tally
    }

    /// The calls made.
    pub fn calls(&self) -> u64 {
        self.slots.calls
    }

    /// The owner of this FMU's serialized states.
    pub fn owner(&self) -> Owner<'static> {
        let info = M::info();
        Owner { magic: &info.state_magic, version: info.state_version, guid: self.token }
    }

    fn resolve(&self, t: Target) -> (fmi3Instance, Kind) {
        self.slots.resolve(t)
    }

    /// The invariants of every returned status ([`Slots::status`]); returns it.
    fn status(&mut self, k: Kind, s: fmi3Status, what: &'static str) -> fmi3Status {
        self.slots.status(k, s as i32, what);
        s
    }

    fn set_time(&mut self, k: Kind, t: f64) {
        self.slots.set_time(k, t);
    }

    fn time(&self, k: Kind) -> f64 {
        self.slots.time(k)
    }

    /// The instance's time (value reference 0, `time`), after SetFMUState.
    fn sync_time(&mut self, c: fmi3Instance, k: Kind) {
        let mut v = f64::NAN;
        let s = unsafe { (self.api.fmi3GetFloat64)(c, &0, 1, &mut v, 1) };
        if self.status(k, s, "fmi3GetFloat64(time)") == fmi3OK {
            assert!(v.is_finite(), "time is {v}");
            self.set_time(k, v);
        }
    }

    pub fn prelude(&mut self, p: Prelude) {
        let (logging_on, steps) = match p {
            Prelude::Nothing => return,
            Prelude::Instantiated { logging_on } => {
                self.apply(&Op::instantiate(false, logging_on));
                return;
            }
            Prelude::Initialized { logging_on } => (logging_on, 0),
            Prelude::Stepped { steps, logging_on } => (logging_on, steps),
        };
        self.apply(&Op::instantiate(false, logging_on));
        self.apply(&Op::Restart { t: Target::A });
        if steps > 0 {
            self.apply(&Op::Run { t: Target::A, steps, h: Real::Bits(0.01) });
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
            Op::Instantiate {
                b,
                name,
                token,
                event_mode,
                early_return,
                required,
                logger,
                resource,
                visible,
                logging_on,
            } => {
                let flags = [*event_mode, *early_return, *logger, *resource, *visible, *logging_on];
                self.instantiate(usize::from(*b), name, token, *required, flags)
            }
            Op::FreeInstance { t } => self.free_instance(*t),
            Op::EnterInit { t, tolerance_defined, tolerance, start, stop_defined, stop } => {
                let (c, k) = self.resolve(*t);
                let s = unsafe {
                    (self.api.fmi3EnterInitializationMode)(
                        c,
                        *tolerance_defined as u8,
                        tolerance.get(),
                        start.get(),
                        *stop_defined as u8,
                        stop.get(),
                    )
                };
                if self.status(k, s, "fmi3EnterInitializationMode") == fmi3OK {
                    self.set_time(k, start.get());
                }
            }
            Op::ExitInit { t } => self.simple(*t, self.api.fmi3ExitInitializationMode, "fmi3ExitInitializationMode"),
            Op::Terminate { t } => self.simple(*t, self.api.fmi3Terminate, "fmi3Terminate"),
            Op::Reset { t } => {
                let (c, k) = self.resolve(*t);
                let s = unsafe { (self.api.fmi3Reset)(c) };
                if self.status(k, s, "fmi3Reset") == fmi3OK {
                    self.set_time(k, 0.0);
                }
            }
            Op::Restart { t } => {
                let r = Real::Bits(0.0);
                self.apply(&Op::Reset { t: *t });
                self.apply(&Op::EnterInit {
                    t: *t,
                    tolerance_defined: false,
                    tolerance: r,
                    start: r,
                    stop_defined: false,
                    stop: r,
                });
                self.apply(&Op::ExitInit { t: *t });
            }
            Op::DoStep { t, tc, h, no_set_prior, null_outs } => {
                let (c, k) = self.resolve(*t);
                let now = self.time(k);
                let tc = match tc {
                    Tc::Current => now,
                    Tc::Plus(d) => now + d.get(),
                    Tc::Raw(v) => v.get(),
                };
                self.do_step(c, k, tc, h.get(), *no_set_prior, *null_outs);
            }
            Op::Run { t, steps, h } => {
                let (c, k) = self.resolve(*t);
                for _ in 0..*steps {
                    let tc = self.time(k);
                    if !ok_or_warning(self.do_step(c, k, tc, h.get(), true, 0)) {
                        break;
                    }
                }
            }
            Op::GetFloat64 { t, vrs, arrays } => {
                let vr = self.resolve_vrs(vrs);
                self.get_float64(*t, &vr, *arrays);
            }
            Op::GetInt32 { t, vrs, arrays } => {
                let vr = self.resolve_vrs(vrs);
                self.get_int32(*t, &vr, *arrays);
            }
            Op::GetBoolean { t, vrs, arrays } => {
                let vr = self.resolve_vrs(vrs);
                self.get_boolean(*t, &vr, *arrays);
            }
            Op::GetString { t, vrs, arrays } => {
                let vr = self.resolve_vrs(vrs);
                self.get_string(*t, &vr, *arrays);
            }
            Op::GetAll { t } => self.get_all(*t),
            Op::SetFloat64 { t, vrs, values, arrays } => {
                let vr = self.resolve_vrs(vrs);
                let mut buf = self.values(&vr, Type::Real, *arrays, values, f64::from_bits(SENTINEL_BITS), |x| x.get());
                let (c, k) = self.resolve(*t);
                let (pv, nv, pval, n) = ptrs(*arrays, &vr, &mut buf);
                let s = unsafe { (self.api.fmi3SetFloat64)(c, pv, nv, pval, n) };
                self.count_checked(k, s, "fmi3SetFloat64", &vr, Type::Real, *arrays);
            }
            Op::SetInt32 { t, vrs, values, arrays } => {
                let vr = self.resolve_vrs(vrs);
                let mut buf = self.values(&vr, Type::Integer, *arrays, values, 0, |x| *x);
                let (c, k) = self.resolve(*t);
                let (pv, nv, pval, n) = ptrs(*arrays, &vr, &mut buf);
                let s = unsafe { (self.api.fmi3SetInt32)(c, pv, nv, pval, n) };
                self.count_checked(k, s, "fmi3SetInt32", &vr, Type::Integer, *arrays);
            }
            Op::SetBoolean { t, vrs, values, arrays } => {
                let vr = self.resolve_vrs(vrs);
                let mut buf = self.values(&vr, Type::Boolean, *arrays, values, 0, |x| *x);
                let (c, k) = self.resolve(*t);
                let (pv, nv, pval, n) = ptrs(*arrays, &vr, &mut buf);
                let s = unsafe { (self.api.fmi3SetBoolean)(c, pv, nv, pval, n) };
                self.count_checked(k, s, "fmi3SetBoolean", &vr, Type::Boolean, *arrays);
            }
            Op::SetString { t, vrs, values, arrays } => {
                let vr = self.resolve_vrs(vrs);
                let texts = self.values(&vr, Type::String, *arrays, values, cstring(""), |x| cstring(x));
                let mut buf: Vec<fmi3String> = texts.iter().map(|s| s.as_ptr()).collect();
                let (c, k) = self.resolve(*t);
                let (pv, nv, pval, n) = ptrs(*arrays, &vr, &mut buf);
                let s = unsafe { (self.api.fmi3SetString)(c, pv, nv, pval, n) };
                self.count_checked(k, s, "fmi3SetString", &vr, Type::String, *arrays);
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
                let ptrs: Vec<fmi3String> = owned.iter().map(|s| s.as_ref().map_or(null(), |s| s.as_ptr())).collect();
                let (p, n) = match null_array {
                    Some(n) => (null(), *n as usize),
                    None => (ptrs.as_ptr(), ptrs.len()),
                };
                let (c, k) = self.resolve(*t);
                let s = unsafe { (self.api.fmi3SetDebugLogging)(c, *on as u8, n, p) };
                self.status(k, s, "fmi3SetDebugLogging");
            }
            Op::GetState { t, slot, null } => {
                let (c, k) = self.resolve(*t);
                let p: *mut fmi3FMUState = if *null { null_mut() } else { &mut self.states[*slot as usize % 8] };
                let s = unsafe { (self.api.fmi3GetFMUState)(c, p) };
                self.status(k, s, "fmi3GetFMUState");
            }
            Op::SetState { t, slot } => {
                let (c, k) = self.resolve(*t);
                let s = unsafe { (self.api.fmi3SetFMUState)(c, self.states[*slot as usize % 8]) };
                if self.status(k, s, "fmi3SetFMUState") == fmi3OK {
                    self.sync_time(c, k);
                }
            }
            Op::FreeState { t, slot, null } => {
                let (c, k) = self.resolve(*t);
                let p: *mut fmi3FMUState = if *null { null_mut() } else { &mut self.states[*slot as usize % 8] };
                let s = unsafe { (self.api.fmi3FreeFMUState)(c, p) };
                if self.status(k, s, "fmi3FreeFMUState") == fmi3OK && !*null {
                    assert!(self.states[*slot as usize % 8].is_null(), "fmi3FreeFMUState must set the state to NULL");
                }
            }
            Op::Serialize { t, slot, null_size, size } => self.serialize(*t, *slot as usize % 8, *null_size, *size),
            Op::Deserialize { t, slot, bytes, null } => self.deserialize(*t, *slot as usize % 8, bytes, *null),
            Op::Unsupported { t, which } => self.unsupported(*t, *which),
        }
    }

    fn simple(&mut self, t: Target, f: unsafe extern "C" fn(fmi3Instance) -> fmi3Status, what: &'static str) {
        let (c, k) = self.resolve(t);
        let s = unsafe { f(c) };
        self.status(k, s, what);
    }

    fn resolve_vrs(&self, vrs: &[Vr]) -> Vec<u32> {
        vrs.iter().map(|v| self.vrs.resolve(*v)).collect()
    }

    /// values[] of a Set: `given` converted and used in turn, as many as the call passes.
    fn values<G, T: Clone>(
        &self,
        vr: &[u32],
        ty: Type,
        arrays: Arrays,
        given: &[G],
        none: T,
        f: impl Fn(&G) -> T,
    ) -> Vec<T> {
        let needed = self.vrs.needed(vr, ty).unwrap_or(vr.len());
        let n = buffer_len(arrays, needed);
        (0..n).map(|i| if given.is_empty() { none.clone() } else { f(&given[i % given.len()]) }).collect()
    }

    /// The status checks, and: a call with both arrays, known variables of `ty` and the wrong
    /// nValues returns fmi3Error.
    fn count_checked(
        &mut self,
        k: Kind,
        s: fmi3Status,
        what: &'static str,
        vr: &[u32],
        ty: Type,
        arrays: Arrays,
    ) -> fmi3Status {
        let s = self.status(k, s, what);
        if let (Kind::Live(_), Arrays::Valid(Count::Less(_) | Count::More(_))) = (k, arrays) {
            if self.vrs.needed(vr, ty).is_some_and(|n| n > 0) {
                assert!(s >= fmi3Error, "{what} with the wrong nValues returned {s:?}");
            }
        }
        s
    }

    /// A Get into a buffer of `fill`; the buffer if the call succeeded with valid arrays.
    #[allow(clippy::too_many_arguments)]
    fn get<T: Copy>(
        &mut self,
        t: Target,
        vr: &[u32],
        ty: Type,
        arrays: Arrays,
        fill: T,
        f: unsafe extern "C" fn(fmi3Instance, *const u32, usize, *mut T, usize) -> fmi3Status,
        what: &'static str,
    ) -> Option<Vec<T>> {
        let needed = self.vrs.needed(vr, ty).unwrap_or(vr.len());
        let mut buf = vec![fill; buffer_len(arrays, needed)];
        let (c, k) = self.resolve(t);
        let (pv, nv, pval, n) = ptrs(arrays, vr, &mut buf);
        let s = unsafe { f(c, pv, nv, pval, n) };
        let s = self.count_checked(k, s, what, vr, ty, arrays);
        (s == fmi3OK && matches!(arrays, Arrays::Valid(Count::Exact))).then_some(buf)
    }

    fn get_float64(&mut self, t: Target, vr: &[u32], arrays: Arrays) {
        let fill = f64::from_bits(SENTINEL_BITS);
        if let Some(out) = self.get(t, vr, Type::Real, arrays, fill, self.api.fmi3GetFloat64, "fmi3GetFloat64") {
            assert!(
                out.iter().all(|x| x.to_bits() != SENTINEL_BITS),
                "fmi3GetFloat64 returned OK without writing every value"
            );
        }
    }

    fn get_int32(&mut self, t: Target, vr: &[u32], arrays: Arrays) {
        self.get(t, vr, Type::Integer, arrays, i32::MIN + 7, self.api.fmi3GetInt32, "fmi3GetInt32");
    }

    fn get_boolean(&mut self, t: Target, vr: &[u32], arrays: Arrays) {
        if let Some(out) = self.get(t, vr, Type::Boolean, arrays, 77u8, self.api.fmi3GetBoolean, "fmi3GetBoolean") {
            assert!(out.iter().all(|&b| b == fmi3True || b == fmi3False), "fmi3GetBoolean gave {out:?}, not 0 or 1");
        }
    }

    fn get_string(&mut self, t: Target, vr: &[u32], arrays: Arrays) {
        if let Some(out) = self.get(t, vr, Type::String, arrays, null(), self.api.fmi3GetString, "fmi3GetString") {
            for p in out {
                assert!(!p.is_null(), "fmi3GetString returned OK and NULL");
                // SAFETY: the FMU's string, valid until the instance's next call.
                let _ = unsafe { CStr::from_ptr(p) }.to_bytes().len();
            }
        }
    }

    fn get_all(&mut self, t: Target) {
        let all = Arrays::Valid(Count::Exact);
        self.get_float64(t, &self.vrs.of_type(Type::Real), all);
        self.get_int32(t, &self.vrs.of_type(Type::Integer), all);
        self.get_boolean(t, &self.vrs.of_type(Type::Boolean), all);
        self.get_string(t, &self.vrs.of_type(Type::String), all);
    }

    fn instantiate(&mut self, slot: usize, name: &Name, token: &Token, required: u8, flags: [bool; 6]) {
        let [event_mode, early_return, logger, resource, visible, logging_on] = flags;
        if self.slots.occupied(slot) {
            self.free_instance(if slot == 0 { Target::A } else { Target::B });
        }
        let log = Log::new();
        let name_c = match name {
            Name::Valid => Some(cstring(if slot == 0 { "fuzz A" } else { "fuzz B" })),
            Name::Null => None,
            Name::Blank => Some(cstring(" \t ")),
            Name::Text(s) => Some(cstring(s)),
        };
        let token_c = match token {
            Token::Valid => Some(cstring(self.token)),
            Token::Null => None,
            Token::Prefix => Some(cstring(&self.token[..self.token.len() - 1])),
            Token::Text(s) => Some(cstring(s)),
        };
        let resource_c = cstring("file:///nonexistent/resources/");
        let required_vrs: Vec<u32> = (0..u32::from(required)).collect();
        let c = unsafe {
            (self.api.fmi3InstantiateCoSimulation)(
                name_c.as_ref().map_or(null(), |s| s.as_ptr()),
                token_c.as_ref().map_or(null(), |s| s.as_ptr()),
                if resource { resource_c.as_ptr() } else { null() },
                visible as u8,
                logging_on as u8,
                event_mode as u8,
                early_return as u8,
                required_vrs.as_ptr(),
                required_vrs.len(),
                log.environment(),
                if logger { log.callback() } else { None },
                None,
            )
        };
        self.slots.calls += 1;
        let valid = name_c.as_ref().is_some_and(|n| !n.to_bytes().iter().all(u8::is_ascii_whitespace))
            && token_c.as_ref().is_some_and(|t| t.to_bytes() == self.token.as_bytes())
            && !event_mode
            && required == 0;
        let p = log.problems();
        assert!(p.is_empty(), "fmi3InstantiateCoSimulation: logger contract violations {p:?}");
        assert_eq!(
            !c.is_null(),
            valid,
            "fmi3InstantiateCoSimulation({name:?}, {token:?}, event mode {event_mode}, {required} required) returned {c:?}"
        );
        if !c.is_null() {
            self.slots.insert(slot, c, log, "fmi3InstantiateCoSimulation");
        }
    }

    fn free_instance(&mut self, t: Target) {
        let (c, k) = self.resolve(t);
        unsafe { (self.api.fmi3FreeInstance)(c) };
        self.slots.calls += 1;
        drop(self.slots.remove(k, "fmi3FreeInstance"));
    }

    fn do_step(&mut self, c: fmi3Instance, k: Kind, tc: f64, h: f64, no_set_prior: bool, null_outs: u8) -> fmi3Status {
        let (mut event, mut terminate, mut early, mut last) = (9u8, 9u8, 9u8, f64::from_bits(SENTINEL_BITS));
        let pick = |bit: u8, p: *mut u8| if null_outs & (1 << bit) != 0 { null_mut() } else { p };
        let last_p = if null_outs & 8 != 0 { null_mut() } else { &mut last as *mut f64 };
        let s = unsafe {
            (self.api.fmi3DoStep)(
                c,
                tc,
                h,
                no_set_prior as u8,
                pick(0, &mut event),
                pick(1, &mut terminate),
                pick(2, &mut early),
                last_p,
            )
        };
        let s = self.status(k, s, "fmi3DoStep");
        if k != Kind::Dead && null_outs & 15 != 0 {
            assert!(s >= fmi3Error, "fmi3DoStep with a NULL out-argument returned {s:?}");
        }
        if ok_or_warning(s) {
            for (what, b) in
                [("eventHandlingNeeded", event), ("terminateSimulation", terminate), ("earlyReturn", early)]
            {
                assert!(b == fmi3True || b == fmi3False, "fmi3DoStep's {what} is {b}");
            }
            assert!(last.is_finite(), "fmi3DoStep's lastSuccessfulTime is {last}");
            self.set_time(k, last);
            if self.strict.finite_outputs && s == fmi3OK {
                self.check_finite_outputs(c, k, last);
            }
        }
        s
    }

    fn check_finite_outputs(&mut self, c: fmi3Instance, k: Kind, t: f64) {
        let vr: Vec<u32> =
            self.vrs.outputs.iter().copied().filter(|&v| self.vrs.ty[v as usize] == Some(Type::Real)).collect();
        let n = self.vrs.needed(&vr, Type::Real).expect("outputs are Float64");
        let mut out = vec![0.0; n];
        let s = unsafe { (self.api.fmi3GetFloat64)(c, vr.as_ptr(), vr.len(), out.as_mut_ptr(), n) };
        let s = self.status(k, s, "fmi3GetFloat64 (outputs after a step)");
        assert!(ok_or_warning(s), "fmi3GetFloat64 of the outputs after a successful step returned {s:?}");
        assert!(out.iter().all(|x| x.is_finite()), "after a successful step to t = {t}: outputs {out:?}");
    }

    fn serialize(&mut self, t: Target, slot: usize, null_size: bool, size: Size) {
        let (c, k) = self.resolve(t);
        let st = self.states[slot];
        let mut needed = usize::MAX;
        let s =
            unsafe { (self.api.fmi3SerializedFMUStateSize)(c, st, if null_size { null_mut() } else { &mut needed }) };
        let s = self.status(k, s, "fmi3SerializedFMUStateSize");
        if s != fmi3OK {
            needed = 0;
        } else {
            assert!(!null_size, "fmi3SerializedFMUStateSize with a NULL size pointer returned OK");
            assert!(needed > 0 && needed < 1 << 20, "fmi3SerializedFMUStateSize gave {needed}");
        }
        let n = match size {
            Size::Exact | Size::NullBuffer => needed,
            Size::Less(d) => needed.saturating_sub(usize::from(d) + 1),
            Size::More(d) => needed + usize::from(d),
            Size::Zero => 0,
        };
        let mut buf = vec![0xa5u8; n];
        let p = if matches!(size, Size::NullBuffer) { null_mut() } else { buf.as_mut_ptr() };
        let s = unsafe { (self.api.fmi3SerializeFMUState)(c, st, p, n) };
        let s = self.status(k, s, "fmi3SerializeFMUState");
        if s == fmi3OK && needed > 0 {
            assert!(n >= needed && !p.is_null(), "fmi3SerializeFMUState returned OK into {n} bytes (needs {needed})");
            buf.truncate(needed);
            round_trip::<M>(&buf, self.owner());
            self.last_bytes = buf;
        }
    }

    fn deserialize(&mut self, t: Target, slot: usize, bytes: &Bytes, null_out: bool) {
        let data: Vec<u8>;
        let (p, n) = match bytes {
            Bytes::Raw(b) => (b.as_ptr(), b.len()),
            Bytes::Payload(b) => {
                data = state::frame(self.owner(), b);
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
        let out: *mut fmi3FMUState = if null_out { null_mut() } else { &mut self.states[slot] };
        let s = unsafe { (self.api.fmi3DeserializeFMUState)(c, p, n, out) };
        let s = self.status(k, s, "fmi3DeserializeFMUState");
        if s == fmi3OK && !p.is_null() {
            // SAFETY: p points to n bytes the host owns (data or last_bytes).
            let b = unsafe { std::slice::from_raw_parts(p, n) };
            assert!(
                Core::<M>::deserialize_for(b, self.owner()).is_ok(),
                "fmi3DeserializeFMUState accepted bytes Instance::deserialize_for refuses"
            );
        }
    }

    fn unsupported(&mut self, t: Target, which: Unsupported) {
        let (c, k) = self.resolve(t);
        let vr = [0u32, 1, 2];
        let mut out = [0.0f32; 4];
        let mut sens = [0.0f64; 4];
        let s = unsafe {
            match which {
                Unsupported::EnterEventMode => (self.api.fmi3EnterEventMode)(c),
                Unsupported::EnterStepMode => (self.api.fmi3EnterStepMode)(c),
                Unsupported::EnterConfigurationMode => (self.api.fmi3EnterConfigurationMode)(c),
                Unsupported::GetFloat32(n) => {
                    // At least one value reference: with none, a Get of any type succeeds.
                    let n = 1 + usize::from(n) % 3;
                    (self.api.fmi3GetFloat32)(c, vr.as_ptr(), n, out.as_mut_ptr(), n)
                }
                Unsupported::GetDirectionalDerivative(a, b) => (self.api.fmi3GetDirectionalDerivative)(
                    c,
                    null(),
                    a as usize,
                    null(),
                    b as usize,
                    null(),
                    0,
                    sens.as_mut_ptr(),
                    0,
                ),
                Unsupported::GetOutputDerivatives(n) => {
                    (self.api.fmi3GetOutputDerivatives)(c, null(), n as usize, null(), null_mut(), 0)
                }
            }
        };
        self.status(k, s, "an unsupported function");
        assert!(s >= fmi3Error, "{which:?} is not provided, but returned {s:?}");
    }

    /// Frees every live instance (and with it its FMU states); checks for fmi3Fatal.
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
            assert!(f.is_empty(), "fmi3Fatal (an internal panic) from {f:?}");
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
        // Free what is still live even when a check failed.
        for l in self.slots.drain() {
            unsafe { (self.api.fmi3FreeInstance)(l.c) };
        }
    }
}

/// Bytes the FMU serialized deserialize again, to a state that serializes to the same bytes.
pub fn round_trip<M: Model>(bytes: &[u8], owner: Owner) {
    let core = Core::<M>::deserialize_for(bytes, owner)
        .unwrap_or_else(|e| panic!("the FMU's own state bytes are refused: {e}"));
    let again = Core::serialize_for(&core, owner);
    assert!(again == bytes, "state bytes change on a round trip (deserialize, serialize)");
}

/// Runs one call sequence on a fresh host of the exports `api` (token `token`); returns the
/// host (its counts).
pub fn call_sequence<'a, M: Model>(api: &'a Api, token: &'static str, seq: &Sequence, strict: Strict) -> Host<'a, M> {
    let mut host = Host::new(api, token, strict);
    host.run(seq);
    host.finish();
    host
}
