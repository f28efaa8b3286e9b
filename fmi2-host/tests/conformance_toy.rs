//! The conformance suite against a model that is not CableCut: `ToyLag`, a cascade of one
//! to three first-order lags, y' = (k u − y) / T per stage, solved exactly over each step.
//! Small, but with a variable of every role the suite looks for: a fixed and a tunable Real
//! parameter, an Integer parameter with a range, a Boolean and a String parameter, a Real
//! input with a range, a Boolean input, and a Real, Integer, Boolean and String output. Its
//! default experiment starts at 0.5 s, so no check may assume t0 = 0.
//!
//! This test binary links only the toy's exports (one `export_fmi2!` per binary).

#![allow(unsafe_code)]

use std::ffi::{CStr, CString};
use std::sync::OnceLock;

use fmi2_export::variables::{Table, Variables};
use fmi2_export::{
    Causality, Context, Experiment, Failure, Info, Model, Outcome, StateReader, StateWriter, Type, Variable,
};

#[derive(Clone, Copy, Debug, PartialEq)]
enum Key {
    TimeConstant,
    Gain,
    Stages,
    Enabled,
    Label,
    U,
    Hold,
    Y,
    Steps,
    Saturated,
    Summary,
}

#[derive(Clone)]
struct ToyLag {
    time_constant: f64,
    gain: f64,
    stages: i32,
    enabled: bool,
    label: CString,
    u: f64,
    hold: bool,
    /// The stages' states.
    x: [f64; 3],
    steps: i32,
    summary: CString,
}

static INFO: Info = Info {
    identifier: "ToyLag",
    name: "ToyLag",
    description: "one to three first-order lags in series (a test model of the conformance suite)",
    author: "cablecut",
    version: "0.1.0",
    guid: "{5e1f3c2a-7b9d-4e6f-8a1b-2c3d4e5f6a7b}",
    log_categories: ["events", "warnings", "discarded steps", "errors", "fatal errors"],
    units: &[],
    experiment: Experiment { start: 0.5, stop: 2.5, step: 0.01 },
    state_magic: *b"TOYLAG\0\x01",
    state_version: 1,
    documentation: "",
    no_input_derivatives: "",
};

fn table() -> Variables<Key> {
    let mut t = Table::default();
    t.push("T", Type::Real, Causality::Parameter, Key::TimeConstant).min(0.0).describe("time constant of a stage");
    t.push("k", Type::Real, Causality::Parameter, Key::Gain).tunable().describe("static gain");
    t.push("stages", Type::Integer, Causality::Parameter, Key::Stages).tunable().range(1.0, 3.0);
    t.push("enabled", Type::Boolean, Causality::Parameter, Key::Enabled).tunable();
    t.push("label", Type::String, Causality::Parameter, Key::Label).tunable();
    let u = t.push("u", Type::Real, Causality::Input, Key::U).range(-100.0, 100.0).vr;
    let hold = t.push("hold", Type::Boolean, Causality::Input, Key::Hold).vr;
    t.push("y", Type::Real, Causality::Output, Key::Y).depends_on(vec![u, hold]);
    t.push("steps", Type::Integer, Causality::Output, Key::Steps).depends_on(vec![]);
    t.push("saturated", Type::Boolean, Causality::Output, Key::Saturated).depends_on(vec![u, hold]);
    t.push("summary", Type::String, Causality::Output, Key::Summary).depends_on(vec![u, hold]);
    Variables::new(t.rows)
}

impl ToyLag {
    fn y(&self) -> f64 {
        self.x[(self.stages - 1) as usize]
    }
}

impl Model for ToyLag {
    type Key = Key;

    fn info() -> &'static Info {
        &INFO
    }

    fn variables() -> &'static Variables<Key> {
        static TABLE: OnceLock<Variables<Key>> = OnceLock::new();
        TABLE.get_or_init(table)
    }

    fn new() -> Self {
        ToyLag {
            time_constant: 0.5,
            gain: 2.0,
            stages: 1,
            enabled: true,
            label: c"lag".into(),
            u: 1.0,
            hold: false,
            x: [0.0; 3],
            steps: 0,
            summary: CString::default(),
        }
    }

    fn update_outputs(&mut self, _cx: &Context) -> Result<(), Failure> {
        let text = format!("{}: y = {:.6} after {} steps", self.label.to_string_lossy(), self.y(), self.steps);
        self.summary = CString::new(text).map_err(|e| Failure::error(e.to_string()))?;
        Ok(())
    }

    fn get_real(&self, var: &Variable<Key>) -> Option<f64> {
        Some(match var.key {
            Key::TimeConstant => self.time_constant,
            Key::Gain => self.gain,
            Key::U => self.u,
            Key::Y => self.y(),
            _ => return None,
        })
    }
    fn set_real(&mut self, var: &Variable<Key>, v: f64, _cx: &Context) -> Result<(), Failure> {
        match var.key {
            Key::TimeConstant => self.time_constant = v,
            Key::Gain => self.gain = v,
            Key::U => self.u = v,
            _ => return Err(fmi2_export::model::no_value(var)),
        }
        Ok(())
    }
    fn get_integer(&self, var: &Variable<Key>) -> Option<i32> {
        match var.key {
            Key::Stages => Some(self.stages),
            Key::Steps => Some(self.steps),
            _ => None,
        }
    }
    fn set_integer(&mut self, var: &Variable<Key>, v: i32, _cx: &Context) -> Result<(), Failure> {
        match var.key {
            Key::Stages => self.stages = v,
            _ => return Err(fmi2_export::model::no_value(var)),
        }
        Ok(())
    }
    fn get_boolean(&self, var: &Variable<Key>) -> Option<bool> {
        match var.key {
            Key::Enabled => Some(self.enabled),
            Key::Hold => Some(self.hold),
            Key::Saturated => Some(self.y().abs() > 10.0),
            _ => None,
        }
    }
    fn set_boolean(&mut self, var: &Variable<Key>, v: bool, _cx: &Context) -> Result<(), Failure> {
        match var.key {
            Key::Enabled => self.enabled = v,
            Key::Hold => self.hold = v,
            _ => return Err(fmi2_export::model::no_value(var)),
        }
        Ok(())
    }
    fn get_string(&self, var: &Variable<Key>) -> Option<&CStr> {
        match var.key {
            Key::Label => Some(&self.label),
            Key::Summary => Some(&self.summary),
            _ => None,
        }
    }
    fn set_string(&mut self, var: &Variable<Key>, v: &CStr, _cx: &Context) -> Result<(), Failure> {
        match var.key {
            Key::Label => self.label = v.to_owned(),
            _ => return Err(fmi2_export::model::no_value(var)),
        }
        Ok(())
    }

    fn initialize(&mut self, _cx: &Context) -> Outcome {
        if !(self.time_constant > 0.0) {
            return Err(Failure::error(format!("T = {} must be positive", self.time_constant)));
        }
        Ok(fmi2_export::types::fmi2Status::fmi2OK)
    }

    fn do_step(&mut self, _tc: f64, h: f64, _cx: &Context) -> Outcome {
        if !(self.time_constant > 0.0) {
            return Err(Failure::error(format!("T = {} must be positive", self.time_constant)));
        }
        if self.enabled && !self.hold {
            let a = (-h / self.time_constant).exp();
            let mut input = self.gain * self.u;
            let mut next = self.x;
            for x in next.iter_mut().take(self.stages as usize) {
                *x = input + (*x - input) * a;
                input = *x;
            }
            if !next.iter().all(|x| x.is_finite()) {
                return Err(Failure::discard("the lag's state is not finite"));
            }
            self.x = next;
        }
        self.steps = self.steps.saturating_add(1);
        Ok(fmi2_export::types::fmi2Status::fmi2OK)
    }

    fn save(&self, w: &mut StateWriter) {
        w.f64s(&self.x);
        w.u32(self.steps as u32);
        w.u32(self.label.as_bytes().len() as u32);
        w.0.extend_from_slice(self.label.as_bytes());
    }

    fn load(&mut self, r: &mut StateReader) -> Result<(), String> {
        r.finites(&mut self.x, "lag state")?;
        self.steps = i32::try_from(r.u32()?).map_err(|_| "step count out of range".to_string())?;
        let n = r.u32()? as usize;
        self.label = CString::new(r.take(n)?.to_vec()).map_err(|_| "a NUL in the label".to_string())?;
        Ok(())
    }
}

#[allow(unsafe_code)]
mod ffi {
    fmi2_export::export_fmi2!(crate::ToyLag);
}

static API: fmi2_host::Api = fmi2_host::in_process!(crate::ffi);

fmi2_host::conformance_tests!(API, ToyLag);

/// The toy itself: the lag approaches k u, and the String parameter (not a stored row of the
/// layer) survives a state round trip through the model's own bytes.
#[test]
fn the_toy_lags_towards_k_u() {
    let _g = fmi2_host::conformance::shared();
    let suite = fmi2_host::conformance::Suite::<ToyLag>::new(&API);
    let f = suite.fmu("toy");
    let y = f.vr("y");
    assert_eq!(f.set_string(f.vr("label"), "mine"), fmi2_export::types::fmi2Status::fmi2OK);
    f.init();
    f.steps(0, 200);
    let v = f.get(y);
    assert!((v - 2.0).abs() < 0.05 && v < 2.0, "{v}");
    let bytes = f.serialize();
    let g = suite.fmu("copy");
    assert_eq!(g.restore_bytes(&bytes), fmi2_export::types::fmi2Status::fmi2OK);
    assert_eq!(g.strings(&[g.vr("label")]).1[0].as_deref(), Some("mine"));
    assert_eq!(g.get(y).to_bits(), v.to_bits());
}
