//! The call_sequence and call_sequence_fmi3 seed corpora: a few host sessions written as
//! [`Sequence`]s (fmi2) and [`h3::Sequence`]s (fmi3) and encoded
//! into the bytes `Sequence::arbitrary_take_rest` (what `fuzz_target!` calls) decodes back
//! to them (arbitrary 1.x: integers little endian, an enum variant as a u32 scaled to the
//! variant count, a Vec as "1-byte continue flag, element" pairs ending in a 0 byte). Each
//! encoding is checked by decoding it again.
//!
//!   cargo run --manifest-path fuzz/Cargo.toml --example seeds -- write fuzz/corpus/call_sequence
//!   cargo run --manifest-path fuzz/Cargo.toml --example seeds -- show FILE...
//!   cargo run --manifest-path fuzz/Cargo.toml --example seeds -- write-fmi3 fuzz/corpus/call_sequence_fmi3
//!   cargo run --manifest-path fuzz/Cargo.toml --example seeds -- show-fmi3 FILE...

use arbitrary::{Arbitrary, Unstructured};
use cablecut_fuzz::host::*;
use cablecut_fuzz::host3 as h3;

struct W(Vec<u8>);

impl W {
    fn variant(&mut self, i: u64, n: u64) {
        // The smallest x with (x * n) >> 32 == i.
        let x = (i << 32).div_ceil(n);
        self.0.extend_from_slice(&(x as u32).to_le_bytes());
    }
    fn bool(&mut self, b: bool) {
        self.0.push(b as u8);
    }
    fn u8(&mut self, v: u8) {
        self.0.push(v);
    }
    fn u16(&mut self, v: u16) {
        self.0.extend_from_slice(&v.to_le_bytes());
    }
    fn f64(&mut self, v: f64) {
        self.0.extend_from_slice(&v.to_bits().to_le_bytes());
    }
    fn vec<T>(&mut self, items: &[T], f: impl Fn(&mut W, &T)) {
        for x in items {
            self.bool(true);
            f(self, x);
        }
        self.bool(false);
    }

    fn real(&mut self, r: &Real) {
        match r {
            Real::Bits(v) => {
                self.variant(0, 2);
                self.f64(*v);
            }
            Real::Special(k) => {
                self.variant(1, 2);
                self.u8(*k);
            }
        }
    }
    fn target(&mut self, t: &Target) {
        let i = match t {
            Target::A => 0,
            Target::B => 1,
            Target::Null => 2,
            Target::Foreign => 3,
        };
        self.variant(i, 4);
    }
    fn vr(&mut self, v: &Vr) {
        match v {
            Vr::Row(k) => (self.variant(0, 6), self.u8(*k)).1,
            Vr::Tunable(k) => (self.variant(1, 6), self.u8(*k)).1,
            Vr::Output(k) => (self.variant(2, 6), self.u8(*k)).1,
            _ => panic!("not encodable: {v:?}"),
        }
    }
    fn arrays(&mut self, a: &Arrays) {
        match a {
            Arrays::Valid => self.variant(0, 5),
            _ => panic!("not encodable: {a:?}"),
        }
    }
    fn size(&mut self, s: &Size) {
        match s {
            Size::Exact => self.variant(0, 5),
            Size::Less(d) => (self.variant(1, 5), self.u16(*d)).1,
            Size::More(d) => (self.variant(2, 5), self.u16(*d)).1,
            Size::Zero => self.variant(3, 5),
            Size::NullBuffer => self.variant(4, 5),
        }
    }
    fn bytes(&mut self, b: &Bytes) {
        match b {
            Bytes::Edited { edits, cut, reseal } => {
                self.variant(2, 5);
                self.vec(edits, |w, (at, v)| {
                    w.u16(*at);
                    w.u8(*v);
                });
                self.u16(*cut);
                self.bool(*reseal);
            }
            Bytes::Last => self.variant(3, 5),
            _ => panic!("not encodable: {b:?}"),
        }
    }
    fn prelude(&mut self, p: &Prelude) {
        match p {
            Prelude::Nothing => self.variant(0, 4),
            Prelude::Instantiated { logging_on } => (self.variant(1, 4), self.bool(*logging_on)).1,
            Prelude::Initialized { logging_on } => (self.variant(2, 4), self.bool(*logging_on)).1,
            Prelude::Stepped { steps, logging_on } => {
                self.variant(3, 4);
                self.u8(*steps);
                self.bool(*logging_on);
            }
        }
    }
    /// The variants of [`Op`] in declaration order (27 of them).
    fn op(&mut self, op: &Op) {
        const N: u64 = 27;
        match op {
            Op::Instantiate {
                b,
                name: Name::Valid,
                fmu_type: FmuType::CoSimulation,
                guid: Guid::Valid,
                callbacks,
                resource,
                visible,
                logging_on,
            } => {
                self.variant(0, N);
                self.bool(*b);
                self.variant(0, 4); // Name::Valid
                self.variant(0, 3); // FmuType::CoSimulation
                self.variant(0, 4); // Guid::Valid
                self.variant(
                    match callbacks {
                        Callbacks::Null => 0,
                        Callbacks::NoLogger => 1,
                        Callbacks::Logger => 2,
                    },
                    3,
                );
                self.bool(*resource);
                self.bool(*visible);
                self.bool(*logging_on);
            }
            Op::FreeInstance { t } => (self.variant(1, N), self.target(t)).1,
            Op::Reset { t } => (self.variant(6, N), self.target(t)).1,
            Op::Restart { t } => (self.variant(7, N), self.target(t)).1,
            Op::DoStep { t, tc: Tc::Current, h, no_set_prior } => {
                self.variant(8, N);
                self.target(t);
                self.variant(0, 3); // Tc::Current
                self.real(h);
                self.bool(*no_set_prior);
            }
            Op::Run { t, steps, h } => {
                self.variant(9, N);
                self.target(t);
                self.u8(*steps);
                self.real(h);
            }
            Op::GetReal { t, vrs, arrays } => {
                self.variant(10, N);
                self.target(t);
                self.vec(vrs, |w, v| w.vr(v));
                self.arrays(arrays);
            }
            Op::GetAll { t } => (self.variant(14, N), self.target(t)).1,
            Op::SetReal { t, values, arrays } => {
                self.variant(15, N);
                self.target(t);
                self.vec(values, |w, (v, r)| {
                    w.vr(v);
                    w.real(r);
                });
                self.arrays(arrays);
            }
            Op::GetState { t, slot, null } => {
                self.variant(20, N);
                self.target(t);
                self.u8(*slot);
                self.bool(*null);
            }
            Op::SetState { t, slot } => {
                self.variant(21, N);
                self.target(t);
                self.u8(*slot);
            }
            Op::FreeState { t, slot, null } => {
                self.variant(22, N);
                self.target(t);
                self.u8(*slot);
                self.bool(*null);
            }
            Op::Serialize { t, slot, null_size, size } => {
                self.variant(23, N);
                self.target(t);
                self.u8(*slot);
                self.bool(*null_size);
                self.size(size);
            }
            Op::Deserialize { t, slot, bytes, null } => {
                self.variant(24, N);
                self.target(t);
                self.u8(*slot);
                self.bytes(bytes);
                self.bool(*null);
            }
            _ => panic!("not encodable: {op:?}"),
        }
    }
}

impl W {
    fn arrays3(&mut self, a: &h3::Arrays) {
        match a {
            h3::Arrays::Valid(c) => {
                self.variant(0, 5);
                match c {
                    h3::Count::Exact => self.variant(0, 3),
                    h3::Count::Less(d) => (self.variant(1, 3), self.u8(*d)).1,
                    h3::Count::More(d) => (self.variant(2, 3), self.u8(*d)).1,
                }
            }
            _ => panic!("not encodable: {a:?}"),
        }
    }
    fn vrs(&mut self, vrs: &[Vr]) {
        self.vec(vrs, |w, v| w.vr(v));
    }
    /// The variants of [`h3::Op`] in declaration order (25 of them).
    fn op3(&mut self, op: &h3::Op) {
        use h3::Op::*;
        const N: u64 = 25;
        match op {
            Instantiate {
                b,
                name: Name::Valid,
                token: h3::Token::Valid,
                event_mode,
                early_return,
                required,
                logger,
                resource,
                visible,
                logging_on,
            } => {
                self.variant(0, N);
                self.bool(*b);
                self.variant(0, 4); // Name::Valid
                self.variant(0, 4); // Token::Valid
                for f in [event_mode, early_return] {
                    self.bool(*f);
                }
                self.u8(*required);
                for f in [logger, resource, visible, logging_on] {
                    self.bool(*f);
                }
            }
            FreeInstance { t } => (self.variant(1, N), self.target(t)).1,
            ExitInit { t } => (self.variant(3, N), self.target(t)).1,
            Terminate { t } => (self.variant(4, N), self.target(t)).1,
            Reset { t } => (self.variant(5, N), self.target(t)).1,
            Restart { t } => (self.variant(6, N), self.target(t)).1,
            DoStep { t, tc: Tc::Current, h, no_set_prior, null_outs } => {
                self.variant(7, N);
                self.target(t);
                self.variant(0, 3); // Tc::Current
                self.real(h);
                self.bool(*no_set_prior);
                self.u8(*null_outs);
            }
            Run { t, steps, h } => {
                self.variant(8, N);
                self.target(t);
                self.u8(*steps);
                self.real(h);
            }
            GetFloat64 { t, vrs, arrays } => {
                self.variant(9, N);
                self.target(t);
                self.vrs(vrs);
                self.arrays3(arrays);
            }
            GetAll { t } => (self.variant(13, N), self.target(t)).1,
            SetFloat64 { t, vrs, values, arrays } => {
                self.variant(14, N);
                self.target(t);
                self.vrs(vrs);
                self.vec(values, |w, r| w.real(r));
                self.arrays3(arrays);
            }
            GetState { t, slot, null } => {
                self.variant(19, N);
                self.target(t);
                self.u8(*slot);
                self.bool(*null);
            }
            SetState { t, slot } => {
                self.variant(20, N);
                self.target(t);
                self.u8(*slot);
            }
            FreeState { t, slot, null } => {
                self.variant(21, N);
                self.target(t);
                self.u8(*slot);
                self.bool(*null);
            }
            Serialize { t, slot, null_size, size } => {
                self.variant(22, N);
                self.target(t);
                self.u8(*slot);
                self.bool(*null_size);
                self.size(size);
            }
            Deserialize { t, slot, bytes, null } => {
                self.variant(23, N);
                self.target(t);
                self.u8(*slot);
                self.bytes(bytes);
                self.bool(*null);
            }
            Unsupported { t, which } => {
                self.variant(24, N);
                self.target(t);
                match which {
                    h3::Unsupported::EnterEventMode => self.variant(0, 6),
                    h3::Unsupported::EnterStepMode => self.variant(1, 6),
                    h3::Unsupported::EnterConfigurationMode => self.variant(2, 6),
                    h3::Unsupported::GetFloat32(n) => (self.variant(3, 6), self.u8(*n)).1,
                    _ => panic!("not encodable: {which:?}"),
                }
            }
            _ => panic!("not encodable: {op:?}"),
        }
    }
}

fn encode3(seq: &h3::Sequence) -> Vec<u8> {
    let mut w = W(Vec::new());
    w.prelude(&seq.prelude);
    w.vec(&seq.ops, |w, op| w.op3(op));
    w.0
}

fn decode3(data: &[u8]) -> h3::Sequence {
    h3::Sequence::arbitrary_take_rest(Unstructured::new(data)).expect("decodes")
}

/// The FMI 3.0 sessions: the same three as FMI 2.0's, with arrays, nValues and fmi3DoStep's
/// out-arguments.
fn seeds3() -> Vec<(&'static str, h3::Sequence)> {
    use h3::Op::*;
    use h3::{Arrays, Count};
    let (a, b) = (Target::A, Target::B);
    let h = Real::Bits(0.01);
    let ms = Real::Bits(1e-3);
    let exact = Arrays::Valid(Count::Exact);
    vec![
        (
            // Steps into the cut, saves the state as bytes, edits a byte of them (resealed),
            // restores both, steps on; a DoStep with a NULL lastSuccessfulTime is refused.
            "state_round_trip",
            h3::Sequence {
                prelude: Prelude::Stepped { steps: 120, logging_on: false },
                ops: vec![
                    GetState { t: a, slot: 0, null: false },
                    Serialize { t: a, slot: 0, null_size: false, size: Size::Exact },
                    Run { t: a, steps: 30, h },
                    Deserialize { t: a, slot: 1, bytes: Bytes::Last, null: false },
                    SetState { t: a, slot: 1 },
                    Run { t: a, steps: 30, h },
                    Deserialize {
                        t: a,
                        slot: 2,
                        bytes: Bytes::Edited { edits: vec![(300, 0x3f)], cut: 0, reseal: true },
                        null: false,
                    },
                    SetState { t: a, slot: 2 },
                    DoStep { t: a, tc: Tc::Current, h, no_set_prior: true, null_outs: 8 },
                    DoStep { t: a, tc: Tc::Current, h, no_set_prior: true, null_outs: 0 },
                    GetAll { t: a },
                    FreeState { t: a, slot: 0, null: false },
                    FreeState { t: a, slot: 1, null: false },
                ],
            },
        ),
        (
            // Tunes parameters between steps, reads array outputs with the right and wrong
            // nValues, calls what the FMU lacks, resets and runs again.
            "tune_and_restart",
            h3::Sequence {
                prelude: Prelude::Stepped { steps: 10, logging_on: true },
                ops: vec![
                    SetFloat64 {
                        t: a,
                        vrs: vec![Vr::Tunable(0), Vr::Tunable(1), Vr::Tunable(5)],
                        values: vec![Real::Bits(0.002), Real::Bits(0.6), Real::Bits(2.5)],
                        arrays: exact,
                    },
                    Run { t: a, steps: 50, h: ms },
                    GetFloat64 { t: a, vrs: vec![Vr::Output(0), Vr::Output(3), Vr::Output(9)], arrays: exact },
                    GetFloat64 { t: a, vrs: vec![Vr::Output(0), Vr::Output(3)], arrays: Arrays::Valid(Count::Less(0)) },
                    GetFloat64 { t: a, vrs: vec![Vr::Output(1)], arrays: Arrays::Valid(Count::More(2)) },
                    Unsupported { t: a, which: h3::Unsupported::EnterEventMode },
                    Unsupported { t: a, which: h3::Unsupported::GetFloat32(1) },
                    Restart { t: a },
                    Run { t: a, steps: 200, h },
                    GetAll { t: a },
                    Terminate { t: a },
                    GetAll { t: a },
                ],
            },
        ),
        (
            // Two instances: A's handle offered to B (refused), A's bytes given to B (taken),
            // A freed, then called through its stale pointer and re-instantiated.
            "two_instances",
            h3::Sequence {
                prelude: Prelude::Stepped { steps: 50, logging_on: false },
                ops: vec![
                    h3::Op::instantiate(true, true),
                    Restart { t: b },
                    GetState { t: a, slot: 0, null: false },
                    Serialize { t: a, slot: 0, null_size: false, size: Size::More(16) },
                    SetState { t: b, slot: 0 },
                    Reset { t: b },
                    Deserialize { t: b, slot: 1, bytes: Bytes::Last, null: false },
                    SetState { t: b, slot: 1 },
                    Run { t: b, steps: 20, h },
                    FreeInstance { t: a },
                    DoStep { t: a, tc: Tc::Current, h, no_set_prior: true, null_outs: 0 },
                    SetState { t: b, slot: 0 },
                    Run { t: b, steps: 20, h },
                    h3::Op::instantiate(false, false),
                    Restart { t: a },
                    Run { t: a, steps: 5, h },
                ],
            },
        ),
    ]
}

fn encode(seq: &Sequence) -> Vec<u8> {
    let mut w = W(Vec::new());
    w.prelude(&seq.prelude);
    w.vec(&seq.ops, |w, op| w.op(op));
    w.0
}

fn decode(data: &[u8]) -> Sequence {
    Sequence::arbitrary_take_rest(Unstructured::new(data)).expect("decodes")
}

fn seeds() -> Vec<(&'static str, Sequence)> {
    use Op::*;
    let (a, b) = (Target::A, Target::B);
    let h = Real::Bits(0.01);
    let ms = Real::Bits(1e-3);
    let new_b = Op::instantiate(true, true);
    vec![
        (
            // Steps into the cut, saves the state as bytes, edits a byte of them (resealed),
            // restores both the bytes and the edit, steps on.
            "state_round_trip",
            Sequence {
                prelude: Prelude::Stepped { steps: 120, logging_on: false },
                ops: vec![
                    GetState { t: a, slot: 0, null: false },
                    Serialize { t: a, slot: 0, null_size: false, size: Size::Exact },
                    Run { t: a, steps: 30, h },
                    Deserialize { t: a, slot: 1, bytes: Bytes::Last, null: false },
                    SetState { t: a, slot: 1 },
                    Run { t: a, steps: 30, h },
                    Deserialize {
                        t: a,
                        slot: 2,
                        bytes: Bytes::Edited { edits: vec![(300, 0x3f)], cut: 0, reseal: true },
                        null: false,
                    },
                    SetState { t: a, slot: 2 },
                    DoStep { t: a, tc: Tc::Current, h, no_set_prior: true },
                    GetAll { t: a },
                    FreeState { t: a, slot: 0, null: false },
                    FreeState { t: a, slot: 1, null: false },
                ],
            },
        ),
        (
            // Tunes parameters between steps, reads outputs, resets and runs again.
            "tune_and_restart",
            Sequence {
                prelude: Prelude::Stepped { steps: 10, logging_on: true },
                ops: vec![
                    SetReal {
                        t: a,
                        values: vec![
                            (Vr::Tunable(0), Real::Bits(0.002)),
                            (Vr::Tunable(1), Real::Bits(0.6)),
                            (Vr::Tunable(5), Real::Bits(2.5)),
                        ],
                        arrays: Arrays::Valid,
                    },
                    Run { t: a, steps: 50, h: ms },
                    GetReal { t: a, vrs: vec![Vr::Output(0), Vr::Output(9), Vr::Output(40)], arrays: Arrays::Valid },
                    Restart { t: a },
                    Run { t: a, steps: 200, h },
                    GetAll { t: a },
                ],
            },
        ),
        (
            // Two instances: A's handle offered to B (refused), A's bytes given to B (taken),
            // A freed, then called through its stale pointer and re-instantiated.
            "two_instances",
            Sequence {
                prelude: Prelude::Stepped { steps: 50, logging_on: false },
                ops: vec![
                    new_b,
                    Restart { t: b },
                    GetState { t: a, slot: 0, null: false },
                    Serialize { t: a, slot: 0, null_size: false, size: Size::More(16) },
                    SetState { t: b, slot: 0 },
                    Reset { t: b },
                    Deserialize { t: b, slot: 1, bytes: Bytes::Last, null: false },
                    SetState { t: b, slot: 1 },
                    Run { t: b, steps: 20, h },
                    FreeInstance { t: a },
                    DoStep { t: a, tc: Tc::Current, h, no_set_prior: true },
                    SetState { t: b, slot: 0 },
                    Run { t: b, steps: 20, h },
                ],
            },
        ),
    ]
}

fn main() {
    let args: Vec<String> = std::env::args().collect();
    match args.get(1).map(String::as_str) {
        Some("write") => {
            let out = &args[2];
            std::fs::create_dir_all(out).expect("out dir");
            for (name, seq) in seeds() {
                let bytes = encode(&seq);
                let back = decode(&bytes);
                assert_eq!(format!("{back:?}"), format!("{seq:?}"), "{name} does not decode back");
                let host = call_sequence(&back, Strict::default());
                std::fs::write(format!("{out}/{name}"), &bytes).expect("write");
                let ok: u64 = host.tally().values().map(|t| t.0).sum();
                let refused: u64 = host.tally().values().map(|t| t.1).sum();
                println!("{name}: {} bytes, {ok} calls succeeded, {refused} refused: {:?}", bytes.len(), host.tally());
            }
        }
        Some("show") => {
            for f in &args[2..] {
                let seq = decode(&std::fs::read(f).expect("read"));
                let host = call_sequence(&seq, Strict::default());
                println!("{f}:\n{seq:#?}\n{:?}", host.tally());
            }
        }
        Some("write-fmi3") => {
            let out = &args[2];
            std::fs::create_dir_all(out).expect("out dir");
            for (name, seq) in seeds3() {
                let bytes = encode3(&seq);
                let back = decode3(&bytes);
                assert_eq!(format!("{back:?}"), format!("{seq:?}"), "{name} does not decode back");
                let host = h3::call_sequence(&back, Strict::default());
                std::fs::write(format!("{out}/{name}"), &bytes).expect("write");
                let ok: u64 = host.tally().values().map(|t| t.0).sum();
                let refused: u64 = host.tally().values().map(|t| t.1).sum();
                println!("{name}: {} bytes, {ok} calls succeeded, {refused} refused: {:?}", bytes.len(), host.tally());
            }
        }
        Some("show-fmi3") => {
            for f in &args[2..] {
                let seq = decode3(&std::fs::read(f).expect("read"));
                let host = h3::call_sequence(&seq, Strict::default());
                println!("{f}:\n{seq:#?}\n{:?}", host.tally());
            }
        }
        _ => eprintln!("usage: seeds write DIR | show FILE... | write-fmi3 DIR | show-fmi3 FILE..."),
    }
}
