//! The FMI 3.0 view of a model's table: the same rows, with every family `name[i].field`,
//! i = 1 … n, that agrees on everything but its description folded into one array variable
//! `name.field` of `<Dimension start="n"/>`, and the independent variable `time`.
//!
//! Value references are generated, never written by hand: `time` is 0, and the variables
//! follow in the order of their first row in the table, 1, 2, 3, … (an array takes one value
//! reference). An FMI 3.0 variable knows the table rows it stands for ([`Variable::rows`]);
//! Get and Set go through those rows to the model, so arrays cost the model nothing.

use std::collections::BTreeMap;

use fmi2_export::variables::{Causality, Type, Variable as Row};

/// What an FMI 3.0 variable is, beyond its rows.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Kind {
    /// `time`, causality="independent": the instance's current time, read-only.
    Time,
    /// One row of the table.
    Scalar,
    /// Several rows, `name[1].field` … `name[n].field` in index order.
    Array,
}

/// One variable of the FMI 3.0 model description.
#[derive(Clone, Debug)]
pub struct Variable {
    pub name: String,
    /// The FMI 3.0 value reference.
    pub vr: u32,
    pub kind: Kind,
    pub ty: Type,
    /// The table rows (their FMI 2.0 value references), element by element; empty for `time`.
    pub rows: Vec<u32>,
    pub description: String,
}

impl Variable {
    /// Number of values of the variable in a Get or Set.
    #[inline]
    pub fn len(&self) -> usize {
        if self.kind == Kind::Time { 1 } else { self.rows.len() }
    }
    pub fn is_empty(&self) -> bool {
        false
    }
}

/// The FMI 3.0 variables of a table, indexed by value reference.
#[derive(Clone, Debug)]
pub struct View {
    vars: Vec<Variable>,
}

/// `name[i].field` → (`name`, i, `field`).
fn element(name: &str) -> Option<(&str, usize, &str)> {
    let open = name.find('[')?;
    let close = open + name[open..].find(']')?;
    let rest = name[close + 1..].strip_prefix('.')?;
    let i = name[open + 1..close].parse().ok()?;
    (!rest.contains('[') && open > 0).then_some((&name[..open], i, rest))
}

/// Do two rows agree on everything an FMI 3.0 array shares (all but name and description)?
fn alike<K>(a: &Row<K>, b: &Row<K>) -> bool {
    a.ty == b.ty
        && a.causality == b.causality
        && a.variability == b.variability
        && a.unit.map(|u| u.name) == b.unit.map(|u| u.name)
        && a.display == b.display
        && a.min == b.min
        && a.max == b.max
        && a.depends_on == b.depends_on
}

/// One description for the elements' own: theirs if they are all the same; else element 1's
/// with `i` where the elements differ only in their index (`tau_1: …`, `tau_2: …` →
/// `tau_i: …`); else element 1's, marked as such.
fn array_description(texts: &[&str]) -> String {
    if texts.iter().all(|t| *t == texts[0]) {
        return texts[0].to_string();
    }
    let first: Vec<char> = texts[0].chars().collect();
    let second: Vec<char> = texts[1].chars().collect();
    if first.len() == second.len() {
        let template: String =
            first.iter().zip(&second).map(|(&a, &b)| if a == '1' && b == '2' { 'i' } else { a }).collect();
        let matches = texts.iter().enumerate().all(|(k, t)| {
            let n = char::from_digit(k as u32 + 1, 10).unwrap_or('?');
            let expected: String =
                template.chars().zip(first.iter()).map(|(c, &f)| if c != f { n } else { c }).collect();
            expected == *t
        });
        if matches && texts.len() <= 9 {
            return template;
        }
    }
    format!("{} (element 1)", texts[0])
}

impl View {
    /// The view of `table`, whose rows' value references are their indices.
    pub fn new<K>(table: &[Row<K>]) -> View {
        // Families by array name, in the order of their first row.
        let mut families: BTreeMap<String, Vec<(usize, usize)>> = BTreeMap::new();
        for (r, v) in table.iter().enumerate() {
            if let Some((name, i, field)) = element(&v.name) {
                families.entry(format!("{name}.{field}")).or_default().push((i, r));
            }
        }
        let scalar_names: std::collections::BTreeSet<&str> = table.iter().map(|v| v.name.as_str()).collect();
        // The first row of each family that becomes an array, with the family's rows.
        let mut arrays: BTreeMap<usize, (String, Vec<u32>)> = BTreeMap::new();
        let mut in_array = vec![false; table.len()];
        for (name, members) in families {
            let indices_ok = members.len() >= 2 && members.iter().enumerate().all(|(k, &(i, _))| i == k + 1);
            let first = &table[members[0].1];
            if !indices_ok
                || scalar_names.contains(name.as_str())
                || !members.iter().all(|&(_, r)| alike(first, &table[r]))
            {
                continue;
            }
            for &(_, r) in &members {
                in_array[r] = true;
            }
            arrays.insert(members[0].1, (name, members.iter().map(|&(_, r)| r as u32).collect()));
        }
        let mut vars = vec![Variable {
            name: "time".into(),
            vr: 0,
            kind: Kind::Time,
            ty: Type::Real,
            rows: Vec::new(),
            description: "simulation time".into(),
        }];
        for (r, v) in table.iter().enumerate() {
            let vr = vars.len() as u32;
            if let Some((name, rows)) = arrays.remove(&r) {
                let texts: Vec<&str> = rows.iter().map(|&x| table[x as usize].description.as_str()).collect();
                let description = array_description(&texts);
                vars.push(Variable { name, vr, kind: Kind::Array, ty: v.ty, rows, description });
            } else if !in_array[r] {
                let (name, description) = (v.name.clone(), v.description.clone());
                vars.push(Variable { name, vr, kind: Kind::Scalar, ty: v.ty, rows: vec![r as u32], description });
            }
        }
        View { vars }
    }

    /// The variable of value reference `vr`.
    #[inline]
    pub fn get(&self, vr: u32) -> Option<&Variable> {
        self.vars.get(vr as usize)
    }

    /// The FMI 3.0 value reference of table row `row`, and the row's element index (0-based).
    pub fn of_row(&self, row: u32) -> Option<(u32, usize)> {
        self.vars.iter().find_map(|v| v.rows.iter().position(|&r| r == row).map(|k| (v.vr, k)))
    }

    /// The variable called `name`.
    pub fn find(&self, name: &str) -> Option<&Variable> {
        self.vars.iter().find(|v| v.name == name)
    }

    pub fn iter(&self) -> std::slice::Iter<'_, Variable> {
        self.vars.iter()
    }

    /// The causality of `v` in the table (`None` for `time`).
    pub fn causality<K>(v: &Variable, table: &[Row<K>]) -> Option<Causality> {
        v.rows.first().map(|&r| table[r as usize].causality)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use fmi2_export::variables::Table;

    #[test]
    fn families_become_arrays_and_the_rest_stays_scalar() {
        let mut t: Table<u8> = Table::default();
        for i in 1..=4 {
            t.push(format!("wire[{i}].tension"), Type::Real, Causality::Output, 0)
                .describe(format!("tau_{i}: tension"));
            t.push(format!("wire[{i}].length"), Type::Real, Causality::Output, 0).describe("length");
        }
        t.push("wire.safetyFactor", Type::Real, Causality::Parameter, 0);
        // Not 1..n: stays scalar.
        t.push("pair[2].x", Type::Real, Causality::Parameter, 0);
        t.push("pair[3].x", Type::Real, Causality::Parameter, 0);
        // Elements that differ in more than their text: stay scalar.
        t.push("odd[1].x", Type::Real, Causality::Parameter, 0);
        t.push("odd[2].x", Type::Integer, Causality::Parameter, 0);
        let view = View::new(&t.rows);
        let names: Vec<(&str, u32, &[u32])> = view.iter().map(|v| (v.name.as_str(), v.vr, &v.rows[..])).collect();
        assert_eq!(
            names,
            [
                ("time", 0, &[][..]),
                ("wire.tension", 1, &[0, 2, 4, 6][..]),
                ("wire.length", 2, &[1, 3, 5, 7][..]),
                ("wire.safetyFactor", 3, &[8][..]),
                ("pair[2].x", 4, &[9][..]),
                ("pair[3].x", 5, &[10][..]),
                ("odd[1].x", 6, &[11][..]),
                ("odd[2].x", 7, &[12][..]),
            ]
        );
        assert_eq!(view.get(1).unwrap().description, "tau_i: tension");
        assert_eq!(view.get(2).unwrap().description, "length");
        assert_eq!(view.of_row(4), Some((1, 2)));
    }

    #[test]
    fn descriptions_that_differ_beyond_the_index_keep_element_one() {
        assert_eq!(array_description(&["x of A1 (eq. 1)", "x of A2 (eq. 1)"]), "x of Ai (eq. 1)");
        assert_eq!(array_description(&["a 1", "b 2"]), "a 1 (element 1)");
        assert_eq!(array_description(&["A1 (eq. 3)", "A2 (eq. 3)", "A3 (eq. 3)"]), "Ai (eq. 3)");
    }
}
