//! The fuzz targets call_sequence and state_bytes as property tests on stable Rust: the same
//! host and checks (`fmi2_host::calls`, on CableCut's exports), fed by proptest strategies
//! instead of libFuzzer. Random sequences of fmi2 calls with random arguments on up to two instances
//! (value references up to u32::MAX, counts with NULL or valid arrays, step sizes 0,
//! negative, NaN, ±∞, 1e300, subnormals, state handles shared, freed and foreign), and
//! random, edited and resealed state bytes. A failure shrinks to a short sequence.
//!
//! Also: the seed corpus fuzz/corpus/state_bytes/ holds states this FMU accepts
//! (refresh it with `CABLECUT_WRITE_CORPUS=1 cargo test --test proptest_ffi seed`).
//!
//! Case counts are bounded for a debug run of a few seconds; PROPTEST_CASES overrides them.

mod common;

use std::path::PathBuf;
use std::sync::OnceLock;

use cablecut::fmi2::CableCut;
use fmi2_host::Api;
use fmi2_host::calls::{self, *};
use proptest::collection::vec;
use proptest::prelude::*;

static API: Api = fmi2_host::in_process!(cablecut::fmi2::ffi);

/// The call_sequence check on CableCut.
fn call_sequence(seq: &Sequence, strict: Strict) -> Host<'static, CableCut> {
    calls::call_sequence(&API, seq, strict)
}

/// [`common::proptest_config`], with more shrinking for long call sequences.
fn cases(n: u32) -> ProptestConfig {
    ProptestConfig { max_shrink_iters: 2000, ..common::proptest_config(n) }
}

// -----------------------------------------------------------------------------------------
// Strategies for the host's argument types

fn real() -> impl Strategy<Value = Real> {
    prop_oneof![
        3 => (0..SPECIAL.len() as u8).prop_map(Real::Special),
        1 => any::<f64>().prop_map(Real::Bits),
        1 => (-20.0..20.0f64).prop_map(Real::Bits),
    ]
}

/// Step sizes: mostly usable ones, and every kind of nonsense.
fn step() -> impl Strategy<Value = Real> {
    prop_oneof![
        4 => prop_oneof![Just(1e-3), Just(0.01), Just(0.05), Just(0.5)].prop_map(Real::Bits),
        2 => real(),
    ]
}

fn vr() -> impl Strategy<Value = Vr> {
    prop_oneof![
        3 => any::<u8>().prop_map(Vr::Row),
        3 => any::<u8>().prop_map(Vr::Tunable),
        3 => any::<u8>().prop_map(Vr::Output),
        1 => any::<u32>().prop_map(Vr::Raw),
        1 => any::<u8>().prop_map(Vr::PastEnd),
        1 => any::<u8>().prop_map(Vr::NearMax),
    ]
}

fn arrays() -> impl Strategy<Value = Arrays> {
    prop_oneof![
        8 => Just(Arrays::Valid),
        1 => Just(Arrays::VrNull),
        1 => Just(Arrays::ValueNull),
        1 => prop_oneof![Just(0u64), 1..200u64, any::<u64>()].prop_map(Arrays::BothNull),
        1 => Just(Arrays::EmptyDangling),
    ]
}

fn target() -> impl Strategy<Value = Target> {
    prop_oneof![10 => Just(Target::A), 3 => Just(Target::B), 1 => Just(Target::Null), 1 => Just(Target::Foreign)]
}

fn text() -> impl Strategy<Value = String> {
    prop_oneof!["[ -~]{0,12}", "\\PC{0,6}", Just(String::new()), Just("\0\0".to_string())]
}

fn count() -> impl Strategy<Value = u64> {
    prop_oneof![Just(0u64), 1..50u64, any::<u64>()]
}

fn instantiate() -> impl Strategy<Value = Op> {
    let name = prop_oneof![8 => Just(Name::Valid), 1 => Just(Name::Null), 1 => Just(Name::Blank), 1 => text().prop_map(Name::Text)];
    let fmu_type = prop_oneof![8 => Just(FmuType::CoSimulation), 1 => Just(FmuType::ModelExchange), 1 => any::<i32>().prop_map(FmuType::Raw)];
    let guid = prop_oneof![8 => Just(Guid::Valid), 1 => Just(Guid::Null), 1 => Just(Guid::Prefix), 1 => text().prop_map(Guid::Text)];
    let callbacks =
        prop_oneof![1 => Just(Callbacks::Null), 1 => Just(Callbacks::NoLogger), 8 => Just(Callbacks::Logger)];
    (any::<bool>(), name, fmu_type, guid, callbacks, any::<bool>(), any::<bool>(), any::<bool>()).prop_map(
        |(b, name, fmu_type, guid, callbacks, resource, visible, logging_on)| Op::Instantiate {
            b,
            name,
            fmu_type,
            guid,
            callbacks,
            resource,
            visible,
            logging_on,
        },
    )
}

fn bytes() -> impl Strategy<Value = Bytes> {
    prop_oneof![
        1 => vec(any::<u8>(), 0..64).prop_map(Bytes::Raw),
        1 => vec(any::<u8>(), 0..64).prop_map(Bytes::Payload),
        3 => (vec((any::<u16>(), any::<u8>()), 0..4), prop_oneof![3 => Just(0u16), 1 => any::<u16>()], any::<bool>())
            .prop_map(|(edits, cut, reseal)| Bytes::Edited { edits, cut, reseal }),
        3 => Just(Bytes::Last),
        1 => count().prop_map(Bytes::Null),
    ]
}

fn size() -> impl Strategy<Value = Size> {
    prop_oneof![
        6 => Just(Size::Exact),
        1 => any::<u16>().prop_map(Size::Less),
        1 => any::<u16>().prop_map(Size::More),
        1 => Just(Size::Zero),
        1 => Just(Size::NullBuffer),
    ]
}

fn category() -> impl Strategy<Value = Category> {
    prop_oneof![
        4 => any::<u8>().prop_map(Category::Known),
        1 => Just(Category::Null),
        1 => text().prop_map(Category::Text),
        1 => vec(any::<u8>(), 0..8).prop_map(Category::Bytes),
    ]
}

fn query() -> impl Strategy<Value = Query> {
    prop_oneof![Just(Query::Status), Just(Query::Real), Just(Query::Integer), Just(Query::Boolean), Just(Query::String)]
}

fn unsupported() -> impl Strategy<Value = Unsupported> {
    prop_oneof![
        Just(Unsupported::CancelStep),
        (count(), count()).prop_map(|(a, b)| Unsupported::GetDirectionalDerivative(a, b)),
        count().prop_map(Unsupported::SetRealInputDerivatives),
        count().prop_map(Unsupported::GetRealOutputDerivatives),
    ]
}

fn tc() -> impl Strategy<Value = Tc> {
    prop_oneof![6 => Just(Tc::Current), 1 => real().prop_map(Tc::Plus), 1 => real().prop_map(Tc::Raw)]
}

/// Mostly calls a host would make, so that sequences get past the first error; the rest
/// anything at all.
fn op() -> impl Strategy<Value = Op> {
    prop_oneof![3 => tame_op(), 2 => wild_op()]
}

fn tame_op() -> impl Strategy<Value = Op> {
    let t = || prop_oneof![6 => Just(Target::A), 1 => Just(Target::B)];
    let slot = || 0u8..3;
    let sane =
        || prop_oneof![4 => (0.0..2.0f64).prop_map(Real::Bits), 1 => (0..SPECIAL.len() as u8).prop_map(Real::Special)];
    prop_oneof![
        3 => (t(), step()).prop_map(|(t, h)| Op::DoStep { t, tc: Tc::Current, h, no_set_prior: true }),
        2 => (t(), 1u8..60, step()).prop_map(|(t, steps, h)| Op::Run { t, steps, h }),
        2 => (t(), vec(any::<u8>().prop_map(Vr::Output), 1..6)).prop_map(|(t, vrs)| Op::GetReal { t, vrs, arrays: Arrays::Valid }),
        1 => (t(), vec(any::<u8>().prop_map(Vr::Output), 1..6)).prop_map(|(t, vrs)| Op::GetBoolean { t, vrs, arrays: Arrays::Valid }),
        2 => (t(), vec((any::<u8>().prop_map(Vr::Tunable), sane()), 1..3)).prop_map(|(t, values)| Op::SetReal { t, values, arrays: Arrays::Valid }),
        1 => t().prop_map(|t| Op::Restart { t }),
        1 => t().prop_map(|t| Op::GetAll { t }),
        2 => (t(), slot()).prop_map(|(t, slot)| Op::GetState { t, slot, null: false }),
        2 => (t(), slot()).prop_map(|(t, slot)| Op::Serialize { t, slot, null_size: false, size: Size::Exact }),
        2 => (t(), slot()).prop_map(|(t, slot)| Op::Deserialize { t, slot, bytes: Bytes::Last, null: false }),
        2 => (t(), slot()).prop_map(|(t, slot)| Op::SetState { t, slot }),
        1 => (t(), slot()).prop_map(|(t, slot)| Op::FreeState { t, slot, null: false }),
        1 => Just(Op::instantiate(true, false)),
    ]
}

fn wild_op() -> impl Strategy<Value = Op> {
    let t = target;
    let vrs = || vec(vr(), 0..8);
    let slot = || 0u8..8;
    prop_oneof![
        2 => instantiate(),
        1 => t().prop_map(|t| Op::FreeInstance { t }),
        2 => (t(), any::<bool>(), real(), prop_oneof![3 => Just(Real::Bits(0.0)), 1 => real()], any::<bool>(), real()).prop_map(
            |(t, tolerance_defined, tolerance, start, stop_defined, stop)| Op::SetupExperiment { t, tolerance_defined, tolerance, start, stop_defined, stop }
        ),
        2 => t().prop_map(|t| Op::EnterInit { t }),
        2 => t().prop_map(|t| Op::ExitInit { t }),
        1 => t().prop_map(|t| Op::Terminate { t }),
        1 => t().prop_map(|t| Op::Reset { t }),
        1 => t().prop_map(|t| Op::Restart { t }),
        4 => (t(), tc(), step(), any::<bool>()).prop_map(|(t, tc, h, no_set_prior)| Op::DoStep { t, tc, h, no_set_prior }),
        2 => (t(), any::<u8>(), step()).prop_map(|(t, steps, h)| Op::Run { t, steps, h }),
        2 => (t(), vrs(), arrays()).prop_map(|(t, vrs, arrays)| Op::GetReal { t, vrs, arrays }),
        1 => (t(), vrs(), arrays()).prop_map(|(t, vrs, arrays)| Op::GetInteger { t, vrs, arrays }),
        1 => (t(), vrs(), arrays()).prop_map(|(t, vrs, arrays)| Op::GetBoolean { t, vrs, arrays }),
        1 => (t(), vrs(), arrays()).prop_map(|(t, vrs, arrays)| Op::GetString { t, vrs, arrays }),
        1 => t().prop_map(|t| Op::GetAll { t }),
        3 => (t(), vec((vr(), real()), 0..6), arrays()).prop_map(|(t, values, arrays)| Op::SetReal { t, values, arrays }),
        1 => (t(), vec((vr(), prop_oneof![-3..6i32, any::<i32>()]), 0..4), arrays()).prop_map(|(t, values, arrays)| Op::SetInteger { t, values, arrays }),
        1 => (t(), vec((vr(), prop_oneof![0..2i32, any::<i32>()]), 0..4), arrays()).prop_map(|(t, values, arrays)| Op::SetBoolean { t, values, arrays }),
        1 => (t(), vec((vr(), text()), 0..3), arrays()).prop_map(|(t, values, arrays)| Op::SetString { t, values, arrays }),
        1 => (t(), any::<bool>(), vec(category(), 0..4), prop_oneof![4 => Just(None), 1 => count().prop_map(Some)])
            .prop_map(|(t, on, categories, null_array)| Op::SetDebugLogging { t, on, categories, null_array }),
        2 => (t(), slot(), prop::bool::weighted(0.1)).prop_map(|(t, slot, null)| Op::GetState { t, slot, null }),
        2 => (t(), slot()).prop_map(|(t, slot)| Op::SetState { t, slot }),
        1 => (t(), slot(), prop::bool::weighted(0.1)).prop_map(|(t, slot, null)| Op::FreeState { t, slot, null }),
        2 => (t(), slot(), prop::bool::weighted(0.1), size()).prop_map(|(t, slot, null_size, size)| Op::Serialize { t, slot, null_size, size }),
        2 => (t(), slot(), bytes(), prop::bool::weighted(0.1)).prop_map(|(t, slot, bytes, null)| Op::Deserialize { t, slot, bytes, null }),
        1 => (t(), query(), prop_oneof![0..4i8, any::<i8>()], any::<bool>()).prop_map(|(t, query, kind, null)| Op::StatusQuery { t, query, kind, null }),
        1 => (t(), unsupported()).prop_map(|(t, which)| Op::Unsupported { t, which }),
    ]
}

fn prelude() -> impl Strategy<Value = Prelude> {
    prop_oneof![
        1 => Just(Prelude::Nothing),
        1 => any::<bool>().prop_map(|logging_on| Prelude::Instantiated { logging_on }),
        2 => any::<bool>().prop_map(|logging_on| Prelude::Initialized { logging_on }),
        3 => (0u8..120, any::<bool>()).prop_map(|(steps, logging_on)| Prelude::Stepped { steps, logging_on }),
    ]
}

fn sequence() -> impl Strategy<Value = Sequence> {
    (prelude(), vec(op(), 0..32)).prop_map(|(prelude, ops)| Sequence { prelude, ops })
}

// -----------------------------------------------------------------------------------------
// call_sequence

proptest! {
    #![proptest_config(cases(160))]

    #[test]
    fn call_sequence_never_breaks_an_invariant(seq in sequence()) {
        call_sequence(&seq, Strict::default());
    }
}

/// A long, legal-looking session on both instances, its states swapped between them.
#[test]
fn two_instances_trade_states() {
    let a = Target::A;
    let b = Target::B;
    let ops = vec![
        Op::Instantiate {
            b: true,
            name: Name::Valid,
            fmu_type: FmuType::CoSimulation,
            guid: Guid::Valid,
            callbacks: Callbacks::Logger,
            resource: true,
            visible: false,
            logging_on: true,
        },
        Op::SetupExperiment {
            t: b,
            tolerance_defined: false,
            tolerance: Real::Bits(0.0),
            start: Real::Bits(0.0),
            stop_defined: false,
            stop: Real::Bits(0.0),
        },
        Op::EnterInit { t: b },
        Op::ExitInit { t: b },
        Op::Run { t: a, steps: 50, h: Real::Bits(0.01) },
        Op::GetState { t: a, slot: 0, null: false },
        Op::Serialize { t: a, slot: 0, null_size: false, size: Size::Exact },
        // A's handle on B: refused; A's bytes on B: accepted.
        Op::SetState { t: b, slot: 0 },
        Op::Reset { t: b },
        Op::Deserialize { t: b, slot: 1, bytes: Bytes::Last, null: false },
        Op::SetState { t: b, slot: 1 },
        Op::Run { t: b, steps: 20, h: Real::Bits(0.01) },
        Op::GetAll { t: b },
        Op::FreeInstance { t: a },
        // Calls on the freed A, its handle now stale.
        Op::DoStep { t: a, tc: Tc::Current, h: Real::Bits(0.01), no_set_prior: true },
        Op::SetState { t: b, slot: 0 },
        Op::FreeState { t: b, slot: 0, null: false },
        Op::Instantiate {
            b: false,
            name: Name::Valid,
            fmu_type: FmuType::CoSimulation,
            guid: Guid::Valid,
            callbacks: Callbacks::NoLogger,
            resource: false,
            visible: false,
            logging_on: true,
        },
        Op::Deserialize { t: a, slot: 2, bytes: Bytes::Last, null: false },
        Op::SetState { t: a, slot: 2 },
        Op::Run { t: a, steps: 20, h: Real::Bits(0.01) },
        Op::Serialize { t: a, slot: 2, null_size: false, size: Size::More(100) },
        Op::FreeState { t: a, slot: 2, null: false },
        Op::FreeState { t: b, slot: 1, null: false },
    ];
    let host = call_sequence(&Sequence { prelude: Prelude::Initialized { logging_on: true }, ops }, Strict::default());
    let ok = |f: &str| host.tally().get(f).map_or(0, |t| t.0);
    let refused = |f: &str| host.tally().get(f).map_or(0, |t| t.1);
    assert_eq!((ok("fmi2DoStep"), refused("fmi2DoStep")), (90, 1), "{:?}", host.tally());
    assert_eq!(ok("fmi2DeSerializeFMUstate"), 2, "{:?}", host.tally());
    assert_eq!((ok("fmi2SetFMUstate"), refused("fmi2SetFMUstate")), (2, 2), "{:?}", host.tally());
}

/// The strategy reaches the deep states: successful steps, state round trips, restores.
#[test]
fn sequences_reach_steps_and_state_round_trips() {
    use proptest::strategy::ValueTree;
    use proptest::test_runner::TestRunner;
    let mut runner = TestRunner::deterministic();
    let strategy = sequence();
    let mut tally = std::collections::BTreeMap::<&str, (u64, u64)>::new();
    for _ in 0..100 {
        let seq = strategy.new_tree(&mut runner).unwrap().current();
        for (&f, &(ok, no)) in call_sequence(&seq, Strict::default()).tally() {
            let e = tally.entry(f).or_default();
            e.0 += ok;
            e.1 += no;
        }
    }
    eprintln!("{tally:#?}");
    for f in [
        "fmi2DoStep",
        "fmi2SetReal",
        "fmi2GetReal",
        "fmi2SerializeFMUstate",
        "fmi2DeSerializeFMUstate",
        "fmi2SetFMUstate",
        "fmi2Reset",
    ] {
        let (ok, no) = tally.get(f).copied().unwrap_or_default();
        assert!(ok > 0 && no > 0, "{f}: {ok} succeeded, {no} did not, in 100 sequences");
    }
}

// -----------------------------------------------------------------------------------------
// state_bytes

/// A state after 30 steps of the paper's cut.
fn valid() -> &'static [u8] {
    static V: OnceLock<Vec<u8>> = OnceLock::new();
    V.get_or_init(|| calls::sample_state::<CableCut>(&API, Prelude::Stepped { steps: 30, logging_on: false }))
}

proptest! {
    #![proptest_config(cases(48))]

    #[test]
    fn state_bytes_random(data in vec(any::<u8>(), 0..200)) {
        calls::state_bytes::<CableCut>(&API, &data);
    }

    /// Byte edits and truncations of a valid state, resealed (to reach the semantic checks) or not.
    #[test]
    fn state_bytes_edited(edits in vec((any::<usize>(), any::<u8>()), 1..6), cut in prop_oneof![3 => Just(0usize), 1 => 0..400usize], fix in any::<bool>()) {
        let mut b = valid().to_vec();
        for (at, v) in edits {
            let i = at % b.len();
            b[i] = v;
        }
        b.truncate(b.len() - cut.min(b.len()));
        if let Some(r) = fix.then(|| reseal(&b)).flatten() {
            b = r;
        }
        calls::state_bytes::<CableCut>(&API, &b);
    }

    /// An 8-byte field of the payload set to a special value (NaN, ±∞, 1e300, a subnormal …),
    /// resealed: every f64 of the format, and the words around them.
    #[test]
    fn state_bytes_special_values(at in any::<usize>(), v in real(), aligned in any::<bool>()) {
        let mut b = valid().to_vec();
        let start = b.len() - payload(&b).len() - 8;
        let len = payload(&b).len();
        let mut off = at % (len - 7);
        if aligned {
            // The payload starts with a u32, then f64s: offsets 4 + 8k are the f64 fields.
            off = 4 + (off / 8) * 8;
            if off + 8 > len { off = 4; }
        }
        b[start + off..start + off + 8].copy_from_slice(&v.get().to_le_bytes());
        let b = reseal(&b).expect("well-formed");
        calls::state_bytes::<CableCut>(&API, &b);
    }
}

#[test]
fn state_bytes_of_every_state_round_trip() {
    for p in [
        Prelude::Instantiated { logging_on: false },
        Prelude::Initialized { logging_on: false },
        Prelude::Stepped { steps: 1, logging_on: false },
        Prelude::Stepped { steps: 200, logging_on: true },
    ] {
        let b = calls::sample_state::<CableCut>(&API, p);
        calls::state_bytes::<CableCut>(&API, &b);
        calls::state_bytes::<CableCut>(&API, payload(&b));
    }
}

/// The committed seeds of the state_bytes fuzz target are states this FMU accepts.
#[test]
fn seed_corpus_is_current() {
    let dir = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("fuzz/corpus/state_bytes");
    let seeds = [
        ("instantiated_state", calls::sample_state::<CableCut>(&API, Prelude::Instantiated { logging_on: false })),
        ("stepped_state", valid().to_vec()),
        ("stepped_payload", payload(valid()).to_vec()),
    ];
    let write = std::env::var_os("CABLECUT_WRITE_CORPUS").is_some_and(|v| v == "1");
    for (name, bytes) in seeds {
        let path = dir.join(name);
        if write {
            std::fs::create_dir_all(&dir).unwrap();
            std::fs::write(&path, &bytes).unwrap();
        }
        let committed = std::fs::read(&path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
        let accepted = if name.ends_with("payload") {
            cablecut::fmi2::Instance::deserialize(&seal::<CableCut>(&committed)).is_ok()
        } else {
            cablecut::fmi2::Instance::deserialize(&committed).is_ok()
        };
        assert!(
            accepted,
            "{} is no longer a state this FMU accepts (format or GUID changed); refresh the seeds with \
             CABLECUT_WRITE_CORPUS=1 cargo test --test proptest_ffi seed",
            path.display()
        );
    }
}

/// Every committed input of the state_bytes fuzz target passes its checks here too (on stable,
/// with debug assertions): among them `regression-bounded-clamp`, a crafted state whose pose
/// made the bounded infeasible solve fall back to least-violation tensions of 1e305 N, which
/// tripped a debug assertion about the clamp (found by CI's fuzzing).
#[test]
fn state_bytes_corpus_replays() {
    let dir = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("fuzz/corpus/state_bytes");
    let mut n = 0;
    for entry in std::fs::read_dir(&dir).unwrap() {
        let bytes = std::fs::read(entry.unwrap().path()).unwrap();
        calls::state_bytes::<CableCut>(&API, &bytes);
        n += 1;
    }
    assert!(n >= 4, "{n} inputs in {}", dir.display());
}
