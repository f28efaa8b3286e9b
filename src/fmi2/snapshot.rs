//! FMU state as bytes: a versioned, pointer-free format, checked before it is trusted.
//!
//! Layout (little endian): magic `CABLECUT`, format version u32, GUID (u32 length + bytes),
//! payload length u64, payload, FNV-1a 64 checksum of everything before it. The payload holds
//! the state machine, time, every parameter and input of the variable table (in table order,
//! with their count), the extrapolated tip, the model's history and the instance's flags.

use super::instance::{Core, FmuParams, Inputs, PathSource};
use super::masks::States;
use super::variables::{Causality, Type, Variable, WIRES};
use crate::model::math::Vec2;
use crate::model::trajectory::ToolPath;
use crate::model::{History, Peak};

const MAGIC: &[u8; 8] = b"CABLECUT";
/// Bump when the payload changes; older bytes are then refused with a clear message.
pub const FORMAT_VERSION: u32 = 1;

fn fnv1a(bytes: &[u8]) -> u64 {
    let mut h: u64 = 0xcbf2_9ce4_8422_2325;
    for b in bytes {
        h ^= u64::from(*b);
        h = h.wrapping_mul(0x0000_0100_0000_01b3);
    }
    h
}

struct Writer(Vec<u8>);

impl Writer {
    fn u8(&mut self, v: u8) {
        self.0.push(v);
    }
    fn u32(&mut self, v: u32) {
        self.0.extend_from_slice(&v.to_le_bytes());
    }
    fn u64(&mut self, v: u64) {
        self.0.extend_from_slice(&v.to_le_bytes());
    }
    fn f64(&mut self, v: f64) {
        self.0.extend_from_slice(&v.to_le_bytes());
    }
    fn tip(&mut self, t: &ToolPath) {
        for v in [t.pos.x, t.pos.y, t.vel.x, t.vel.y, t.acc.x, t.acc.y, t.phi, t.omega, t.alpha] {
            self.f64(v);
        }
    }
}

struct Reader<'a> {
    bytes: &'a [u8],
    at: usize,
}

impl<'a> Reader<'a> {
    fn take(&mut self, n: usize) -> Result<&'a [u8], String> {
        let end = self.at.checked_add(n).filter(|&e| e <= self.bytes.len()).ok_or("the state bytes end too early")?;
        let s = &self.bytes[self.at..end];
        self.at = end;
        Ok(s)
    }
    fn u8(&mut self) -> Result<u8, String> {
        Ok(self.take(1)?[0])
    }
    fn bool(&mut self) -> Result<bool, String> {
        match self.u8()? {
            0 => Ok(false),
            1 => Ok(true),
            b => Err(format!("invalid boolean byte {b}")),
        }
    }
    fn u32(&mut self) -> Result<u32, String> {
        Ok(u32::from_le_bytes(self.take(4)?.try_into().expect("4 bytes")))
    }
    fn u64(&mut self) -> Result<u64, String> {
        Ok(u64::from_le_bytes(self.take(8)?.try_into().expect("8 bytes")))
    }
    /// A finite f64 (or ±∞ where `infinite_ok`, for the peak's initial −∞).
    fn f64(&mut self, what: &str) -> Result<f64, String> {
        let v = f64::from_le_bytes(self.take(8)?.try_into().expect("8 bytes"));
        if v.is_nan() { Err(format!("{what} is NaN")) } else { Ok(v) }
    }
    fn finite(&mut self, what: &str) -> Result<f64, String> {
        let v = self.f64(what)?;
        if v.is_finite() { Ok(v) } else { Err(format!("{what} is not finite")) }
    }
    fn tip(&mut self) -> Result<ToolPath, String> {
        let mut v = [0.0; 9];
        for x in &mut v {
            *x = self.finite("a tool path value")?;
        }
        Ok(ToolPath {
            pos: Vec2::new(v[0], v[1]),
            vel: Vec2::new(v[2], v[3]),
            acc: Vec2::new(v[4], v[5]),
            phi: v[6],
            omega: v[7],
            alpha: v[8],
        })
    }
}

/// The rows a snapshot stores: every parameter and input.
fn stored(table: &[Variable]) -> impl Iterator<Item = &Variable> {
    table.iter().filter(|v| v.causality != Causality::Output)
}

/// Bytes of `core`, for an instance with `table` and `guid`.
pub fn serialize(core: &Core, table: &[Variable], guid: &str) -> Vec<u8> {
    let mut p = Writer(Vec::with_capacity(2048));
    p.u32(u32::from(core.state.bits()));
    p.f64(core.time);
    p.f64(core.start_time);
    p.u8(core.stop_time.is_some() as u8);
    p.f64(core.stop_time.unwrap_or(0.0));
    let rows: Vec<&Variable> = stored(table).collect();
    p.u32(rows.len() as u32);
    for v in rows {
        let value = match v.ty {
            Type::Real => core.get_real(v.key),
            Type::Integer => core.get_integer(v.key).map(f64::from),
            Type::Boolean => core.get_boolean(v.key).map(|b| if b { 1.0 } else { 0.0 }),
            Type::String => None,
        };
        p.f64(value.expect("every stored row has a value (tested)"));
    }
    p.u8(core.extrapolated.is_some() as u8);
    p.tip(&core.extrapolated.unwrap_or_default());
    let h = &core.history;
    p.u64(h.count);
    p.f64(h.last_time);
    for v in h.last_spool_speeds.iter().chain(h.initial_lengths.iter()) {
        p.f64(*v);
    }
    p.f64(h.peak.tension);
    p.u64(h.peak.wire as u64);
    p.f64(h.peak.time);
    for (t, pos, phi) in h.tips {
        for v in [t, pos.x, pos.y, phi] {
            p.f64(v);
        }
    }
    for b in [core.terminate, core.was_feasible, core.was_cutting, core.energy_warned] {
        p.u8(b as u8);
    }
    p.f64(core.last_successful_time);

    let mut w = Writer(Vec::with_capacity(p.0.len() + 96));
    w.0.extend_from_slice(MAGIC);
    w.u32(FORMAT_VERSION);
    w.u32(guid.len() as u32);
    w.0.extend_from_slice(guid.as_bytes());
    w.u64(p.0.len() as u64);
    w.0.extend_from_slice(&p.0);
    let sum = fnv1a(&w.0);
    w.u64(sum);
    w.0
}

/// Parses bytes made by [`serialize`]; any mismatch, truncation or corruption is an error.
pub fn deserialize(bytes: &[u8], table: &[Variable], guid: &str) -> Result<Core, String> {
    if bytes.len() < MAGIC.len() + 8 || &bytes[..MAGIC.len()] != MAGIC {
        return Err("not a CableCut FMU state (bad magic)".into());
    }
    let (body, sum) = bytes.split_at(bytes.len() - 8);
    if fnv1a(body) != u64::from_le_bytes(sum.try_into().expect("8 bytes")) {
        return Err("checksum mismatch: the state bytes are truncated or corrupted".into());
    }
    let mut r = Reader { bytes: body, at: MAGIC.len() };
    let version = r.u32()?;
    if version != FORMAT_VERSION {
        return Err(format!("state format version {version}, this FMU reads version {FORMAT_VERSION}"));
    }
    let n = r.u32()? as usize;
    let their_guid = r.take(n)?;
    if their_guid != guid.as_bytes() {
        return Err(format!("state was saved by another FMU (GUID {})", String::from_utf8_lossy(their_guid)));
    }
    let len = r.u64()?;
    if len != (body.len() - r.at) as u64 {
        return Err("payload length does not match".into());
    }
    let bits = r.u32()?;
    let state = u16::try_from(bits)
        .ok()
        .and_then(States::from_bits)
        .filter(|&s| s != States::STEP_IN_PROGRESS && s != States::FATAL)
        .ok_or_else(|| format!("invalid or unrecordable state bits {bits}"))?;
    let mut core = Core {
        state,
        time: r.finite("time")?,
        start_time: r.finite("start time")?,
        stop_time: None,
        scenario: Default::default(),
        fmu: FmuParams { path_source: PathSource::Planned, material: 1, stop_on_infeasible: false },
        inputs: Inputs([0.0; Inputs::LEN]),
        extrapolated: None,
        history: History::default(),
        terminate: false,
        last_successful_time: 0.0,
        was_feasible: true,
        was_cutting: false,
        energy_warned: false,
    };
    let has_stop = r.bool()?;
    let stop = r.finite("stop time")?;
    core.stop_time = has_stop.then_some(stop);
    let rows: Vec<&Variable> = stored(table).collect();
    let count = r.u32()? as usize;
    if count != rows.len() {
        return Err(format!("state holds {count} parameters and inputs, this FMU has {}", rows.len()));
    }
    for v in rows {
        let x = r.finite(&v.name)?;
        match v.ty {
            Type::Real => core.assign_real(v, x)?,
            Type::Integer => {
                if x.fract() != 0.0 || x.abs() > f64::from(i32::MAX) {
                    return Err(format!("{} = {x} is not an integer", v.name));
                }
                core.assign_integer(v, x as i32)?
            }
            Type::Boolean => core.assign_boolean(v, x != 0.0)?,
            Type::String => {}
        }
    }
    let has_tip = r.bool()?;
    let tip = r.tip()?;
    core.extrapolated = has_tip.then_some(tip);
    let h = &mut core.history;
    h.count = r.u64()?;
    h.last_time = r.finite("last time")?;
    for k in 0..WIRES {
        h.last_spool_speeds[k] = r.finite("a spool speed")?;
    }
    for k in 0..WIRES {
        h.initial_lengths[k] = r.finite("an initial wire length")?;
    }
    let tension = r.f64("peak tension")?;
    let wire = r.u64()? as usize;
    let time = r.finite("peak time")?;
    if wire >= WIRES || tension == f64::INFINITY {
        return Err(format!("invalid peak (wire {wire}, tension {tension})"));
    }
    h.peak = Peak { tension, wire, time };
    for k in 0..2 {
        let t = r.finite("a tip time")?;
        let x = r.finite("a tip x")?;
        let y = r.finite("a tip y")?;
        let phi = r.finite("a tip phi")?;
        h.tips[k] = (t, Vec2::new(x, y), phi);
    }
    core.terminate = r.bool()?;
    core.was_feasible = r.bool()?;
    core.was_cutting = r.bool()?;
    core.energy_warned = r.bool()?;
    core.last_successful_time = r.finite("last successful time")?;
    if r.at != body.len() {
        return Err("trailing bytes after the state".into());
    }
    Ok(core)
}
