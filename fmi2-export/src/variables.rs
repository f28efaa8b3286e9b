//! The rows of a model's variable table. The XML, the value-reference dispatch, the
//! documentation and the serialized state are all views of one table; start values are read
//! off a fresh model, so they are not written in it.

/// FMI base type.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Type {
    Real,
    Integer,
    Boolean,
    String,
}

impl Type {
    pub fn xml(self) -> &'static str {
        match self {
            Type::Real => "Real",
            Type::Integer => "Integer",
            Type::Boolean => "Boolean",
            Type::String => "String",
        }
    }
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Causality {
    Parameter,
    Input,
    Output,
}

impl Causality {
    pub fn xml(self) -> &'static str {
        match self {
            Causality::Parameter => "parameter",
            Causality::Input => "input",
            Causality::Output => "output",
        }
    }
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Variability {
    /// Parameter fixed after initialization.
    Fixed,
    /// Parameter the host may change between steps.
    Tunable,
    /// Real input or output.
    Continuous,
    /// Integer, Boolean or String input or output.
    Discrete,
}

impl Variability {
    pub fn xml(self) -> &'static str {
        match self {
            Variability::Fixed => "fixed",
            Variability::Tunable => "tunable",
            Variability::Continuous => "continuous",
            Variability::Discrete => "discrete",
        }
    }
}

/// Exponents of the SI base units and the radian, in the order of `<BaseUnit>`'s attributes.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub struct Base {
    pub kg: i8,
    pub m: i8,
    pub s: i8,
    pub a: i8,
    pub k: i8,
    pub mol: i8,
    pub cd: i8,
    pub rad: i8,
}

impl Base {
    /// Dimensionless; the start of `Base { m: 1, ..Base::ZERO }`.
    pub const ZERO: Base = Base { kg: 0, m: 0, s: 0, a: 0, k: 0, mol: 0, cd: 0, rad: 0 };

    /// (attribute name, exponent) of the non-zero exponents, in XML order.
    pub fn exponents(self) -> impl Iterator<Item = (&'static str, i8)> {
        let b = self;
        [("kg", b.kg), ("m", b.m), ("s", b.s), ("A", b.a), ("K", b.k), ("mol", b.mol), ("cd", b.cd), ("rad", b.rad)]
            .into_iter()
            .filter(|(_, e)| *e != 0)
    }
}

/// A display unit: value_display = factor · value.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct DisplayUnit {
    pub name: &'static str,
    pub factor: f64,
}

/// A unit of `<UnitDefinitions>`: its name, base-unit exponents and display units.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Unit {
    pub name: &'static str,
    pub base: Base,
    pub display: &'static [DisplayUnit],
}

/// One row of a model's table. `K` is the model's typed key: one `match` in the model maps
/// it to a field, so no per-value-reference `switch` is scattered around.
#[derive(Clone, Debug)]
pub struct Variable<K> {
    pub name: String,
    /// The value reference: the row's index in the table.
    pub vr: u32,
    pub ty: Type,
    pub causality: Causality,
    pub variability: Variability,
    /// `None` for dimensionless values.
    pub unit: Option<Unit>,
    /// Preferred display unit, if not the unit itself.
    pub display: Option<&'static str>,
    pub min: Option<f64>,
    pub max: Option<f64>,
    pub description: String,
    pub key: K,
    /// Where the model's own configuration keeps the value (e.g. a scenario field path,
    /// `spools.radius[2]`), so that the model's validation errors can name the FMI variable.
    pub field: Option<String>,
    /// For outputs: the value references of the inputs they depend on (ModelStructure).
    pub depends_on: Option<Vec<u32>>,
}

impl<K> Variable<K> {
    /// May the host write this variable at all?
    pub fn settable(&self) -> bool {
        self.causality != Causality::Output
    }

    /// Is `v` within the row's `[min, max]` (bounds that are absent do not bound)?
    #[inline]
    pub fn admits(&self, v: f64) -> bool {
        !(self.min.is_some_and(|lo| v < lo) || self.max.is_some_and(|hi| v > hi))
    }
}

/// What Get and Set check for every value, per row, compact and contiguous (the rows
/// themselves are large and only read once a value passed).
#[derive(Clone, Copy, Debug)]
pub struct Check {
    pub ty: Type,
    pub causality: Causality,
    /// The bounds an input's value must lie within: `min`/`max`, or ∓`f64::MAX` where a
    /// bound is absent, so that `lo <= v && v <= hi` alone also refuses NaN and ±∞.
    pub lo: f64,
    pub hi: f64,
}

impl Check {
    /// Is the input value `v` finite and within the row's bounds?
    #[inline]
    pub fn admits(&self, v: f64) -> bool {
        self.lo <= v && v <= self.hi
    }
}

/// A model's table with its per-value index: what [`crate::Model::variables`] returns.
pub struct Variables<K> {
    rows: Vec<Variable<K>>,
    checks: Vec<Check>,
}

impl<K> Variables<K> {
    pub fn new(rows: Vec<Variable<K>>) -> Self {
        let checks = rows
            .iter()
            .map(|v| Check {
                ty: v.ty,
                causality: v.causality,
                lo: v.min.unwrap_or(f64::NEG_INFINITY).max(-f64::MAX),
                hi: v.max.unwrap_or(f64::INFINITY).min(f64::MAX),
            })
            .collect();
        Self { rows, checks }
    }

    /// The check and the row of value reference `vr`, if it has type `ty`.
    #[inline]
    pub fn of_type(&self, vr: u32, ty: Type) -> Option<(&Check, &Variable<K>)> {
        self.index().of_type(vr, ty)
    }

    /// The per-value index as two slices, for a loop over a call's values to take once
    /// (read through the shared table each time, they would be reloaded for every value:
    /// the compiler cannot tell that the model's stores leave the table alone).
    #[inline]
    pub fn index(&self) -> Index<'_, K> {
        Index { checks: &self.checks, rows: &self.rows[..self.checks.len()] }
    }
}

/// [`Variables::index`]: the checks and the rows, of the same length.
#[derive(Clone, Copy)]
pub struct Index<'a, K> {
    checks: &'a [Check],
    rows: &'a [Variable<K>],
}

impl<'a, K> Index<'a, K> {
    /// The check and the row of value reference `vr`, if it has type `ty`.
    #[inline]
    pub fn of_type(self, vr: u32, ty: Type) -> Option<(&'a Check, &'a Variable<K>)> {
        let i = vr as usize;
        // One bounds check serves both: `rows` and `checks` have the same length.
        let rows = &self.rows[..self.checks.len()];
        self.checks.get(i).filter(|c| c.ty == ty).map(|c| (c, &rows[i]))
    }
}

impl<'a, K> IntoIterator for &'a Variables<K> {
    type Item = &'a Variable<K>;
    type IntoIter = std::slice::Iter<'a, Variable<K>>;
    fn into_iter(self) -> Self::IntoIter {
        self.rows.iter()
    }
}

impl<K> std::ops::Deref for Variables<K> {
    type Target = [Variable<K>];
    fn deref(&self) -> &[Variable<K>] {
        &self.rows
    }
}

/// Builds a table row by row; the value reference of a row is its index.
pub struct Table<K> {
    pub rows: Vec<Variable<K>>,
}

impl<K> Default for Table<K> {
    fn default() -> Self {
        Self { rows: Vec::new() }
    }
}

impl<K> Table<K> {
    /// Adds a row with the variability FMI expects for its type and causality (parameters
    /// fixed, Real inputs and outputs continuous, the others discrete).
    pub fn push(&mut self, name: impl Into<String>, ty: Type, causality: Causality, key: K) -> &mut Variable<K> {
        let variability = match (causality, ty) {
            (Causality::Parameter, _) => Variability::Fixed,
            (_, Type::Real) => Variability::Continuous,
            _ => Variability::Discrete,
        };
        let vr = self.rows.len() as u32;
        self.rows.push(Variable {
            name: name.into(),
            vr,
            ty,
            causality,
            variability,
            unit: None,
            display: None,
            min: None,
            max: None,
            description: String::new(),
            key,
            field: None,
            depends_on: (causality == Causality::Output).then(Vec::new),
        });
        self.rows.last_mut().expect("just pushed")
    }

    /// The value references of the inputs for which `pick` holds, in table order.
    pub fn inputs_where(&self, pick: impl Fn(&K) -> bool) -> Vec<u32> {
        self.rows.iter().filter(|v| v.causality == Causality::Input && pick(&v.key)).map(|v| v.vr).collect()
    }
}

impl<K> Variable<K> {
    pub fn typed(&mut self, ty: Type) -> &mut Self {
        self.ty = ty;
        if self.causality != Causality::Parameter && ty != Type::Real {
            self.variability = Variability::Discrete;
        }
        self
    }
    pub fn unit(&mut self, unit: Option<Unit>) -> &mut Self {
        self.unit = unit;
        self
    }
    pub fn describe(&mut self, text: impl Into<String>) -> &mut Self {
        self.description = text.into();
        self
    }
    pub fn tunable(&mut self) -> &mut Self {
        self.variability = Variability::Tunable;
        self
    }
    pub fn range(&mut self, min: f64, max: f64) -> &mut Self {
        self.min = Some(min);
        self.max = Some(max);
        self
    }
    pub fn min(&mut self, min: f64) -> &mut Self {
        self.min = Some(min);
        self
    }
    pub fn show(&mut self, display: &'static str) -> &mut Self {
        self.display = Some(display);
        self
    }
    pub fn field(&mut self, path: impl Into<String>) -> &mut Self {
        self.field = Some(path.into());
        self
    }
    /// For an output: the inputs it depends on (value references).
    pub fn depends_on(&mut self, inputs: Vec<u32>) -> &mut Self {
        self.depends_on = Some(inputs);
        self
    }
}

/// The FMI name of a model field path, from the table's `field` column: `spools.radius[2]` →
/// `spool[2].radius`; a field with parts (`workpiece.w2`) names all of them; a path no
/// variable sets stays as it is.
pub fn fmi_name<K>(table: &[Variable<K>], path: &str) -> String {
    if let Some(v) = table.iter().find(|v| v.field.as_deref() == Some(path)) {
        return v.name.clone();
    }
    let parts: Vec<&str> = table
        .iter()
        .filter(|v| {
            v.field.as_deref().and_then(|f| f.strip_prefix(path)).is_some_and(|rest| rest.starts_with(['[', '.']))
        })
        .map(|v| v.name.as_str())
        .collect();
    if parts.is_empty() { path.into() } else { parts.join(", ") }
}
