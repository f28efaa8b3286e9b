//! The two instance slots of a call-sequence host, as both FMI versions keep them: the FMI 2.0
//! host of [`crate::calls`] and fmi3-host's. Which instance a [`Target`] names (a freed address
//! may have been handed out again, to the other slot), the host's own record of each
//! instance's communication point, and the checks every status an FMU returns must pass:
//!
//! - it is one of OK … Fatal;
//! - a call on a NULL, freed or foreign instance pointer returns Error;
//! - after Fatal an instance answers every call with Error or Fatal;
//! - no instance's logger has seen a breach of its contract.

use std::collections::BTreeMap;
use std::ffi::c_void;
use std::ptr::null_mut;

use crate::calls::Target;

/// The names of status codes 0 … 4 after their version's prefix, the same in FMI 2.0 and 3.0.
const STATUS: [&str; 5] = ["OK", "Warning", "Discard", "Error", "Fatal"];
const ERROR: i32 = 3;
const FATAL: i32 = 4;

/// What the slots need of an instance's log.
pub trait SlotLog {
    /// The breaches of the logger contract, if there were any.
    fn breaches(&self) -> Option<Vec<String>>;
    /// The text of the last message, for the record of a Fatal.
    fn last_text(&self) -> String;
    /// After every check of a status: may forget old messages.
    fn tidy(&self) {}
}

/// A slot's instance, with its log (the instance's environment: it must outlive it).
pub struct Live<L> {
    pub c: *mut c_void,
    pub log: Box<L>,
    /// The communication point as the host tracks it.
    pub time: f64,
    pub fatal: bool,
}

struct Slot<L> {
    live: Option<Live<L>>,
    /// The address of the instance last freed from this slot.
    stale: usize,
}

impl<L> Default for Slot<L> {
    fn default() -> Self {
        Slot { live: None, stale: 0 }
    }
}

/// What a [`Target`] resolved to.
#[derive(Clone, Copy, PartialEq, Eq, Debug)]
pub enum Kind {
    Live(usize),
    /// NULL, freed or foreign: not an instance.
    Dead,
}

/// Slots A and B, and the counts of the calls made through them.
pub struct Slots<L> {
    /// "fmi2" or "fmi3", for the messages.
    prefix: &'static str,
    slots: [Slot<L>; 2],
    /// Memory of the host's own, whose address is never an instance's.
    foreign: Box<[u64; 64]>,
    pub calls: u64,
    /// The calls that returned Fatal, with the instance's last log message.
    pub fatals: Vec<String>,
    /// Per function, how many calls returned OK or Warning, and how many did not.
    pub tally: BTreeMap<&'static str, (u64, u64)>,
}

impl<L: SlotLog> Slots<L> {
    /// Empty slots of a host of the FMI version `prefix` ("fmi2", "fmi3").
    pub fn new(prefix: &'static str) -> Self {
        Slots {
            prefix,
            slots: Default::default(),
            foreign: Box::new([0x5a5a_5a5a_5a5a_5a5a; 64]),
            calls: 0,
            fatals: Vec::new(),
            tally: Default::default(),
        }
    }

    /// The pointer a call on `t` gets, and what it is.
    pub fn resolve(&self, t: Target) -> (*mut c_void, Kind) {
        let slot = match t {
            Target::A => 0,
            Target::B => 1,
            Target::Null => return (null_mut(), Kind::Dead),
            Target::Foreign => return (self.foreign.as_ptr().wrapping_add(3) as *mut c_void, Kind::Dead),
        };
        if let Some(l) = &self.slots[slot].live {
            return (l.c, Kind::Live(slot));
        }
        let addr = self.slots[slot].stale;
        // A freed address may have been handed out again, to the other slot's instance.
        for (k, s) in self.slots.iter().enumerate() {
            if s.live.as_ref().is_some_and(|l| l.c as usize == addr && addr != 0) {
                return (addr as *mut c_void, Kind::Live(k));
            }
        }
        (addr as *mut c_void, Kind::Dead)
    }

    pub fn live(&mut self, k: Kind) -> Option<&mut Live<L>> {
        match k {
            Kind::Live(i) => self.slots[i].live.as_mut(),
            Kind::Dead => None,
        }
    }

    /// Slot `slot` (0 = A, 1 = B) holds an instance.
    pub fn occupied(&self, slot: usize) -> bool {
        self.slots[slot].live.is_some()
    }

    /// The live instances' kinds.
    pub fn live_kinds(&self) -> impl Iterator<Item = Kind> + '_ {
        (0..2).filter(|&i| self.occupied(i)).map(Kind::Live)
    }

    pub fn time(&self, k: Kind) -> f64 {
        match k {
            Kind::Live(i) => self.slots[i].live.as_ref().map_or(0.0, |l| l.time),
            Kind::Dead => 0.0,
        }
    }

    pub fn set_time(&mut self, k: Kind, t: f64) {
        if let Some(l) = self.live(k) {
            l.time = t;
        }
    }

    /// The invariants of the status `code` (the C enum's value) that `what` returned on `k`.
    pub fn status(&mut self, k: Kind, code: i32, what: &'static str) {
        let v = self.prefix;
        let name = |c: i32| usize::try_from(c).ok().and_then(|c| STATUS.get(c)).map_or("?", |n| n);
        self.calls += 1;
        let e = self.tally.entry(what).or_default();
        if code == 0 || code == 1 {
            e.0 += 1;
        } else {
            e.1 += 1;
        }
        assert!((0..=4).contains(&code), "{what} returned status {code}, not one of {v}OK..{v}Fatal");
        match k {
            Kind::Dead => {
                assert_eq!(
                    code,
                    ERROR,
                    "{what} on a NULL, freed or foreign instance returned {v}{}, must return {v}Error",
                    name(code)
                );
            }
            Kind::Live(_) => {
                let l = self.live(k).expect("live");
                if l.fatal {
                    assert!(
                        code >= ERROR,
                        "{what} after {v}Fatal returned {v}{}, must be {v}Error or {v}Fatal",
                        name(code)
                    );
                }
                if code == FATAL {
                    l.fatal = true;
                    let last = l.log.last_text();
                    self.fatals.push(format!("{what}: {last}"));
                }
            }
        }
        self.check_logs(what);
    }

    /// No live instance's logger has seen a breach of its contract (after `what`).
    pub fn check_logs(&self, what: &'static str) {
        for l in self.slots.iter().filter_map(|s| s.live.as_ref()) {
            if let Some(p) = l.log.breaches() {
                panic!("after {what}: logger contract violations {p:?}");
            }
            l.log.tidy();
        }
    }

    /// Puts the new instance `c` with its `log` into slot `slot`, which is empty; `what`
    /// returned it.
    pub fn insert(&mut self, slot: usize, c: *mut c_void, log: Box<L>, what: &str) {
        assert!(!self.occupied(slot), "slot {slot} is occupied");
        for s in &self.slots {
            assert!(s.live.as_ref().is_none_or(|l| l.c != c), "{what} returned a live instance again");
        }
        self.slots[slot].live = Some(Live { c, log, time: 0.0, fatal: false });
    }

    /// Takes the instance of `k` out after it was freed, its address kept as the slot's
    /// stale pointer; checks its log first (after `what`).
    pub fn remove(&mut self, k: Kind, what: &'static str) -> Option<Live<L>> {
        let Kind::Live(i) = k else { return None };
        self.check_logs(what);
        let l = self.slots[i].live.take()?;
        self.slots[i].stale = l.c as usize;
        Some(l)
    }

    /// Takes every live instance out (for a host's Drop, which frees them).
    pub fn drain(&mut self) -> Vec<Live<L>> {
        self.slots.iter_mut().filter_map(|s| s.live.take()).collect()
    }
}
