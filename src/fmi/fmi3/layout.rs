//! The FMI 3 variables of a scene's interface: every scalar of the interface, except the
//! centreline points of a `<shape>`, which FMI 3 gets as arrays — `shape.position` (N x 3),
//! `shape.orientation` (N x 4) and with resultants `shape.force`, `shape.moment` (N x 3), sized by the structural parameter `shape.points` (N) —
//! where FMI 2 has the scalars `shape[i].position.x` .... The model-description writer and
//! the getters read this one layout, so they cannot disagree.
//!
//! Value references: a scalar keeps its own; an array takes that of its first element
//! (`shape[0].position.x`, `shape[0].orientation.w`: the element scalars are not FMI 3
//! variables); `shape.points` takes the one after the interface's largest.

use crate::scene::interface::{Interface, Kind, Probe, Role};
use crate::scene::Quantity;
use std::collections::HashMap;

/// One FMI 3 variable.
#[derive(Clone, Debug, PartialEq)]
pub enum Var {
    /// Interface variable `0`.
    Scalar(usize),
    /// The structural parameter `shape.points`: N.
    Points { vr: u32, n: usize },
    /// An array of the shape: the interface variables of its elements, row-major (point,
    /// component).
    Array { name: &'static str, vr: u32, quantity: Quantity, elements: Vec<usize>, columns: usize },
}

/// Value references up to this use the dense look-up table.
const DENSE_VR_LIMIT: u32 = 1 << 16;

/// The FMI 3 variables in model-description order, and their look-up by value reference.
#[derive(Clone, Debug, Default)]
pub struct Layout {
    pub vars: Vec<Var>,
    by_vr: HashMap<u32, usize>,
    /// Look-up without hashing (as [`crate::fmi::binding::SceneInterface`]'s): index + 1 at
    /// `dense[vr]` (0: none), for value references up to [`DENSE_VR_LIMIT`].
    dense: Vec<u32>,
    /// The value reference of `shape.points`, if the scene has a shape.
    pub points_vr: Option<u32>,
}

impl Layout {
    pub fn new(iface: &Interface) -> Layout {
        let mut vars = Vec::new();
        let mut shape: Vec<(Quantity, usize)> = Vec::new();
        for (i, v) in iface.variables.iter().enumerate() {
            match v.role {
                Role::Output(Probe::Shape { quantity, .. }) => shape.push((quantity, i)),
                _ => vars.push(Var::Scalar(i)),
            }
        }
        let mut points_vr = None;
        if let (Some(centreline), Some(&(_, first))) = (iface.scene.shape, shape.first()) {
            let vr = iface.variables.iter().map(|v| v.vr).max().unwrap_or(0) + 1;
            points_vr = Some(vr);
            let at = vars.iter().filter(|v| matches!(v, Var::Scalar(i) if *i < first)).count();
            let mut arrays = vec![Var::Points { vr, n: centreline.points }];
            for (name, quantity) in [
                ("shape.position", Quantity::Position),
                ("shape.orientation", Quantity::Orientation),
                ("shape.force", Quantity::Force),
                ("shape.moment", Quantity::Moment),
            ] {
                let elements: Vec<usize> = shape.iter().filter(|(q, _)| *q == quantity).map(|(_, i)| *i).collect();
                if elements.is_empty() {
                    continue;
                }
                arrays.push(Var::Array {
                    name,
                    vr: iface.variables[elements[0]].vr,
                    quantity,
                    columns: quantity.components().len(),
                    elements,
                });
            }
            vars.splice(at..at, arrays);
        }
        let by_vr: HashMap<u32, usize> = vars.iter().enumerate().map(|(k, v)| (v.vr(iface), k)).collect();
        let mut dense = Vec::new();
        if by_vr.keys().all(|&vr| vr <= DENSE_VR_LIMIT) {
            dense = vec![0; by_vr.keys().max().map_or(0, |&m| m as usize + 1)];
            for (&vr, &k) in &by_vr {
                dense[vr as usize] = u32::try_from(k + 1).unwrap_or(0);
            }
        }
        Layout { vars, by_vr, dense, points_vr }
    }

    /// The variable with value reference `vr`.
    pub fn get(&self, vr: u32) -> Option<&Var> {
        if self.dense.is_empty() {
            return self.by_vr.get(&vr).map(|&k| &self.vars[k]);
        }
        match self.dense.get(vr as usize) {
            Some(&k) if k > 0 => Some(&self.vars[k as usize - 1]),
            _ => None,
        }
    }

    /// The interface variables that answer `vr` for a getter of `kind`: one for a scalar, the
    /// elements of an array; None if no variable of that type has it.
    pub fn values(&self, iface: &Interface, kind: Kind, vr: u32) -> Option<&[usize]> {
        match self.get(vr)? {
            Var::Scalar(i) if iface.variables[*i].kind == kind => Some(std::slice::from_ref(i)),
            Var::Array { elements, .. } if kind == Kind::Real => Some(elements),
            _ => None,
        }
    }
}

impl Var {
    pub fn vr(&self, iface: &Interface) -> u32 {
        match self {
            Var::Scalar(i) => iface.variables[*i].vr,
            Var::Points { vr, .. } | Var::Array { vr, .. } => *vr,
        }
    }
}
