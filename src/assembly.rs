//! Assembly: the global residual and tangent of one step from the integration-point kernels,
//! the mass matrix of the initial acceleration, and the update of the state after convergence.
//!
//! [`Assembly`] owns the solver storage of a model (dof numbering, the scatter map of every
//! element into the sparse Newton matrix, the linear solver and the buffers), so that no Newton
//! iteration allocates. Everything else comes in as arguments: the model, the state at t_n and
//! the step's inputs ([`StepInputs`]). One element loop (`Assembly::element_loop`) serves the
//! residual with the tangent and the mass matrix: per element, the caller's point loop fills
//! the element residual and matrix, which the loop turns to node frames at kinks and scatters.
//! The residual alone (most of Newton's iterations) has its own pass without the matrix
//! machinery (`Assembly::residual_elements`): the same sums in the same order.
//!
//! Unknowns: per node `(v̄, Ω̄)`, v̄ global and Ω̄ in the node frame, 6 entries per node in
//! [`Assembly::u`]; the residual [`Assembly::res`] has the same layout (all nodes, supported
//! ones included: their entries are the support reactions).
//!
//! docs/theory.md: the point inputs (2.5), the element residual (2.6), the element tangent and
//! the kinks (7.1); each function below cites the equations it implements.

use crate::element::{
    pair_residual_and_lane_blocks, pairable, plain, point_internal, point_load_term, point_residual, point_residual_and_blocks,
    point_update, PointData, PointTangent,
};
use crate::linsolve::{LinearSolveError, LinearSolver, LinearSolverKind, NodeBlock, SparsityPattern};
use crate::loads::{LineLoad, Loads, PointLoad, Wrench};
use crate::math::{larger, quat_exp, rot, Lane, Quat, Vec3, F2};
use crate::model::{BeamModel, Element, SupportKind};
use crate::scheme::Scheme;
use crate::state::{BeamState, NodeState, PointState};

/// The most nodes an element has (order 6, [`crate::model::ModelError::BadOrder`]).
const MAX_ELEMENT_NODES: usize = 7;

/// What one step assembles besides the unknowns: its scheme and length, the nodes at t_n (the
/// frames of the point loads), the point loads with their values at the step's ends, and the
/// tolerance (the round-off floor of the residual measure is relative to it).
#[derive(Clone, Copy, Debug)]
pub struct StepInputs<'a> {
    pub scheme: Scheme,
    pub h: f64,
    pub nodes: &'a [NodeState],
    pub loads: &'a [PointLoad],
    /// Values of `loads` at the start and the end of the step.
    pub l0: &'a [Wrench],
    pub l1: &'a [Wrench],
    pub tolerance: f64,
}

/// The sparsity pattern of the Newton matrix of `model` (6 x 6 blocks of the free nodes that share
/// an element) and the first free dof of each node (None for a supported node).
pub fn newton_pattern(model: &BeamModel) -> Result<(SparsityPattern, Vec<Option<usize>>), LinearSolveError> {
    let mut dof = vec![None; model.support.len()];
    let mut ndof = 0;
    for (i, d) in dof.iter_mut().enumerate() {
        if model.support[i].is_none() {
            *d = Some(ndof);
            ndof += 6;
        }
    }
    let mut entries = Vec::new();
    for e in &model.elements {
        for &a in &e.nodes {
            for &b in &e.nodes {
                if let (Some(da), Some(db)) = (dof[a], dof[b]) {
                    for i in 0..6 {
                        for j in 0..6 {
                            entries.push((da + i, db + j));
                        }
                    }
                }
            }
        }
    }
    Ok((SparsityPattern::from_entries(ndof, entries)?, dof))
}

/// Where the element loop adds the tangent: the solver, the element scatter maps into its
/// values in CSC order and into its node blocks (`Assembly::map`, `Assembly::bmap`).
type TangentTarget<'a> = (&'a mut LinearSolver, &'a [Vec<usize>], &'a [Vec<usize>]);

/// The largest translational and rotational residual over the free nodes of an assembly and
/// the scales (6.3) it was measured on (without the round-off floor of (6.4)).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct ResidualSize {
    pub force: f64,
    pub moment: f64,
    pub force_scale: f64,
    pub moment_scale: f64,
}

impl ResidualSize {
    /// The relative residual (6.4), unfloored, on the scales of `other` (for comparing iterates
    /// on fixed scales: the scales move with the iterate).
    pub fn on_scales_of(&self, other: &ResidualSize) -> f64 {
        let ratio = |r: f64, s: f64| if r == 0.0 { 0.0 } else { r / s };
        ratio(self.force, other.force_scale).max(ratio(self.moment, other.moment_scale))
    }
}

/// Solver storage of one model (no allocation per Newton iteration).
#[derive(Clone)]
pub struct Assembly {
    /// First global dof of each free node.
    pub dof: Vec<Option<usize>>,
    pub ndof: usize,
    /// The linear solver; its values are the tangent of the free dofs after a tangent assembly.
    pub solver: LinearSolver,
    /// Scheme and length of the step whose tangent is factorised in `solver` (tangent reuse).
    pub factored_for: Option<(Scheme, f64)>,
    /// The node frames at the start of that step, one per node: a later step solves with the
    /// factorisation turned by how each node's frame turned since (docs/theory.md (6.5h)).
    pub factored_frames: Vec<Quat>,
    /// Per node, (c / l)^2 of its fastest translational wave over its node spacing
    /// ([`BeamModel::node_wave_rates`]): whose frame a kept factorisation follows (6.5h).
    pub wave_rates: Vec<f64>,
    /// Per element: value index in the solver of each local (row, col), row-major; usize::MAX
    /// where a row or column is not free.
    map: Vec<Vec<usize>>,
    /// With the node-block LU: per element, the solver's node block
    /// ([`LinearSolver::block_slot`]) of each local node pair (a, b), row-major; usize::MAX
    /// where a node is not free. The tangent is then assembled straight into the blocks.
    /// Empty for the other solvers.
    bmap: Vec<Vec<usize>>,
    /// Unknowns (v̄, Ω̄ node frame) of every node.
    pub u: Vec<f64>,
    /// Residual per node dof. Within a Newton iteration `res` may hold the increment of the
    /// free dofs (solved in place where the free nodes are consecutive, `newton.rs`); after an
    /// assembly it is the residual.
    pub res: Vec<f64>,
    /// Per node, the magnitudes (6.4) of the terms summed into its force and moment residual
    /// (the lanes of one [`F2`]).
    mag: Vec<F2>,
    /// Right-hand side and solution over the free dofs (where the free nodes are not
    /// consecutive: otherwise Newton solves in `res`).
    pub rhs: Vec<f64>,
    /// Per point data of the current step ([`Assembly::prepare_points`]).
    pub pdata: Vec<PointData>,
    /// Line loads of the current step at every integration point ([`Assembly::set_line_loads`]):
    /// dead force, dead moment (global), follower force, follower moment (material).
    line: Vec<[Vec3; 4]>,
    line_active: bool,
    /// Round-off level of force and moment residual entries (before the factor h).
    roundoff: (f64, f64),
    /// The relative residual error of the last assembly without the round-off floor (the
    /// floor raises the scales, so this is >= the error `assemble` returns): when the floor
    /// alone brings the error under the tolerance, Newton asks the increment too.
    pub unfloored_error: f64,
    /// The last assembly's residual and its scales (6.3), unfloored.
    pub residual_size: ResidualSize,
    /// Element-local residual and tangent: the tangent row-major (6 n square for n nodes), or in
    /// column-major node blocks (36 entries per node pair) where the element adds into the
    /// solver's node blocks (`direct` of [`Assembly::element_loop`]).
    re: Vec<f64>,
    ke: Vec<f64>,
    /// Per integration point of an element in a tangent assembly: its local inputs.
    inputs: Vec<[Vec3; 4]>,
    /// The kernel Jacobians of the points whose part of the element matrix a tangent assembly
    /// adds: the first of a point that does not pair, both of a pair
    /// ([`crate::element::PairTangent::lane_into`]).
    tan: [PointTangent; 2],
}

impl Assembly {
    /// Numbers the free dofs, builds the scatter maps and the linear solver.
    pub fn new(model: &BeamModel, kind: LinearSolverKind) -> Result<Self, LinearSolveError> {
        let nn = model.node_count();
        let (pattern, dof) = newton_pattern(model)?;
        let ndof = pattern.n();
        let mut map = Vec::with_capacity(model.elements.len());
        for e in &model.elements {
            let ne = 6 * e.nodes.len();
            let mut m = vec![usize::MAX; ne * ne];
            for (la, &a) in e.nodes.iter().enumerate() {
                for (lb, &b) in e.nodes.iter().enumerate() {
                    if let (Some(da), Some(db)) = (dof[a], dof[b]) {
                        for i in 0..6 {
                            for j in 0..6 {
                                if let Some(k) = pattern.index_of(da + i, db + j) {
                                    m[(6 * la + i) * ne + 6 * lb + j] = k;
                                }
                            }
                        }
                    }
                }
            }
            map.push(m);
        }
        let mut solver = LinearSolver::new(pattern, kind)?;
        // the node-block LU takes the tangent in its blocks (allocated here, once)
        let mut bmap = Vec::new();
        if solver.zero_blocks()? {
            for e in &model.elements {
                let mut m = vec![usize::MAX; e.nodes.len() * e.nodes.len()];
                for (la, &a) in e.nodes.iter().enumerate() {
                    for (lb, &b) in e.nodes.iter().enumerate() {
                        if let (Some(da), Some(db)) = (dof[a], dof[b]) {
                            if let Some(k) = solver.block_slot(da / 6, db / 6) {
                                m[la * e.nodes.len() + lb] = k;
                            }
                        }
                    }
                }
                bmap.push(m);
            }
        }
        let ne_max = 6 * (model.spec().discretisation.order + 1);
        let ngp_max = model.elements.iter().map(|e| e.weight.len()).max().unwrap_or(0);
        Ok(Assembly {
            dof,
            ndof,
            solver,
            factored_for: None,
            factored_frames: model.node_q0.clone(),
            wave_rates: model.node_wave_rates(),
            map,
            bmap,
            u: vec![0.0; 6 * nn],
            res: vec![0.0; 6 * nn],
            mag: vec![F2([0.0; 2]); nn],
            rhs: vec![0.0; ndof],
            pdata: Vec::with_capacity(model.points.len()),
            line: vec![[Vec3::zeros(); 4]; model.points.len()],
            line_active: false,
            roundoff: (0.0, 0.0),
            unfloored_error: f64::INFINITY,
            residual_size: ResidualSize::default(),
            re: vec![0.0; ne_max],
            ke: vec![0.0; ne_max * ne_max],
            inputs: vec![[Vec3::zeros(); 4]; ngp_max],
            tan: [PointTangent::default(); 2],
        })
    }

    /// The line loads of a step at every integration point: the stations' values `v0`, `v1` at
    /// the step's ends (one list per load) interpolated to the points and combined with the
    /// weights `(w0, w1)` of the scheme (docs/theory.md (3.8a), (4.9a)).
    pub fn set_line_loads(&mut self, loads: &[LineLoad], v0: &[Vec<Wrench>], v1: &[Vec<Wrench>], weights: (f64, f64)) {
        self.fill_line_loads(loads, weights, |li, k, end| {
            let v = if end { &v1[li] } else { &v0[li] };
            (v[k], v.get(k + 1).copied().unwrap_or(v[k]))
        });
    }

    /// [`Assembly::set_line_loads`] with the stations' values of `loads` at t0 and t1 (their
    /// rates from the time they were set), evaluated per point: no allocation, so a step with
    /// line loads allocates nothing either (tests/no_alloc.rs).
    pub fn set_line_loads_at(&mut self, loads: &[LineLoad], (t0, t1): (f64, f64), weights: (f64, f64)) {
        self.fill_line_loads(loads, weights, |li, k, end| {
            let (l, t) = (&loads[li], if end { t1 } else { t0 });
            let a = l.station_at(k, t);
            (a, if k + 1 < l.stations.len() { l.station_at(k + 1, t) } else { a })
        });
    }

    /// The line loads at the points from `station(load, k, end)`: the values of stations k and
    /// k + 1 (k itself past the last) of a load at the start (`end` false) or the end of the
    /// step.
    #[inline]
    fn fill_line_loads(
        &mut self,
        loads: &[LineLoad],
        (w0, w1): (f64, f64),
        station: impl Fn(usize, usize, bool) -> (Wrench, Wrench),
    ) {
        if self.line_active {
            self.line.iter_mut().for_each(|x| *x = [Vec3::zeros(); 4]);
        }
        self.line_active = false;
        for (li, l) in loads.iter().enumerate() {
            let slot = if l.follower { 2 } else { 0 };
            for &(p, k, t) in &l.points {
                let at = |end: bool| {
                    let (a, b) = station(li, k, end);
                    (a.force * (1.0 - t) + b.force * t, a.moment * (1.0 - t) + b.moment * t)
                };
                let (f0, m0) = at(false);
                let (f1, m1) = at(true);
                self.line[p][slot] += f0 * w0 + f1 * w1;
                self.line[p][slot + 1] += m0 * w0 + m1 * w1;
                self.line_active = true;
            }
        }
    }

    /// The data of every integration point for a step from `state` (interpolated nodal
    /// history, strains at t_n, distributed loads) into [`Assembly::pdata`], and the round-off
    /// level of the residual (`rho_t`, `rho_r` of docs/theory.md (6.4)).
    pub fn prepare_points(&mut self, model: &BeamModel, state: &BeamState, gravity_fraction: f64) {
        self.pdata.truncate(model.points.len());
        let g = model.gravity() * gravity_fraction;
        let (mut ft, mut fr) = (0.0f64, 0.0f64);
        for e in &model.elements {
            for gp in 0..e.weight.len() {
                let p = &state.points[e.first_point + gp];
                let pref = &model.points[e.first_point + gp];
                let sec = &model.sections[pref.section];
                let mut v_n = Vec3::zeros();
                let mut a_n = Vec3::zeros();
                let mut om = Vec3::zeros();
                let mut al = Vec3::zeros();
                for (a, &node) in e.nodes.iter().enumerate() {
                    let s = e.shape[gp][a];
                    let n = &state.nodes[node];
                    v_n += n.v * s;
                    a_n += n.a * s;
                    match &e.offsets[a] {
                        Some(c) => {
                            om += c.transpose() * n.omega * s;
                            al += c.transpose() * n.alpha * s;
                        }
                        None => {
                            om += n.omega * s;
                            al += n.alpha * s;
                        }
                    }
                }
                let (cn, cm) = sec.stiffness_scale();
                ft = ft.max(cn * p.gamma.norm());
                fr = fr.max(cm * p.kappa.norm() + cn * p.gamma.norm() * e.length);
                let pi = e.first_point + gp;
                // the line loads (none: zeros, and no comparisons)
                let z = Vec3::zeros();
                let (n_ext, md, nf, mf, line_loaded) = if self.line_active {
                    let [nd, md, nf, mf] = self.line[pi];
                    (g * sec.rho_a() + nd, md, nf, mf, md != z || nf != z || mf != z)
                } else {
                    (g * sec.rho_a(), z, z, z, false)
                };
                let rot_n = rot(&p.q);
                let data = PointData {
                    rot_n,
                    dr_n: p.dr,
                    g_n: rot_n.transpose() * p.dr,
                    gamma_n: p.gamma,
                    kappa_n: p.kappa,
                    gamma0: pref.gamma0,
                    kappa0: pref.kappa0,
                    section: pref.section,
                    v_n,
                    a_n,
                    omega_n: om,
                    alpha_n: al,
                    n_ext,
                    gravity: g,
                    m_ext: md,
                    nf_ext: nf,
                    mf_ext: mf,
                    line_loaded,
                    eta: sec.eta,
                };
                // over the last step's data in place (no length and capacity updates per point)
                match self.pdata.get_mut(pi) {
                    Some(d) => *d = data,
                    None => self.pdata.push(data),
                }
            }
        }
        self.roundoff = (8.0 * f64::EPSILON * ft, 8.0 * f64::EPSILON * fr);
    }

    /// The element loop of the tangent assembly and of the initial acceleration: for every
    /// element, `element(index, element, re, ke, direct)` adds its integration points to the
    /// zeroed element residual `re` and, if `matrix`, fills the element matrix `ke` (zeroed
    /// first only if `zero_ke`: else the closure writes every entry it is scattered from). The
    /// loop turns rotational rows (and columns) to the node frames at kinks, adds `re` to `res`
    /// and, if `matrix`, scatters `ke` (row-major) into the solver. For an element without
    /// kinks, when the tangent is assembled in the node blocks, `direct` holds the element's
    /// block slots and the blocks: the closure then keeps `ke` in column-major node blocks, adds
    /// it into the solver's blocks itself (node pairs without a slot are neither written nor
    /// added) and returns `true`, so that the loop does not scatter `ke`.
    #[inline(always)]
    fn element_loop(
        model: &BeamModel,
        (re_buf, ke_buf): (&mut [f64], &mut [f64]),
        res: &mut [f64],
        matrix: Option<TangentTarget>,
        zero_ke: bool,
        mut element: impl FnMut(usize, &Element, &mut [f64], &mut [f64], Option<(&[usize], &mut [NodeBlock])>) -> bool,
    ) {
        let tangent = matrix.is_some();
        let mut matrix = matrix;
        for (ei, e) in model.elements.iter().enumerate() {
            let ne = 6 * e.nodes.len();
            let re = &mut re_buf[..ne];
            let ke = &mut ke_buf[..ne * ne];
            re.iter_mut().for_each(|x| *x = 0.0);
            if tangent && zero_ke {
                ke.iter_mut().for_each(|x| *x = 0.0);
            }
            let kinked = e.offsets.iter().any(Option::is_some);
            let direct = match matrix.as_mut() {
                Some((solver, _, bmap)) if !kinked && !bmap.is_empty() => match solver.blocks_mut() {
                    Ok(Some(blocks)) => Some((&bmap[ei][..], blocks)),
                    _ => None,
                },
                _ => None,
            };
            let done = element(ei, e, re, ke, direct);
            // kinks: rotational rows and columns back to node frames (elements without kinks
            // skip the call and its set-up)
            if kinked {
                to_node_frames(e, re, tangent.then_some(&mut *ke));
            }
            add_to_nodes(e, re, res);
            if let Some((solver, map, bmap)) = matrix.as_mut().filter(|_| !done) {
                // into the node blocks (the storage exists since `new`); the values in CSC
                // order otherwise (they hold the blocks' values then, `values_mut`)
                let in_blocks = !bmap.is_empty()
                    && match solver.blocks_mut() {
                        Ok(Some(blocks)) => {
                            scatter_blocks(e, ke, &bmap[ei], blocks);
                            true
                        }
                        _ => false,
                    };
                if !in_blocks {
                    let vals = solver.values_mut();
                    for (k, &idx) in map[ei].iter().enumerate() {
                        if idx != usize::MAX {
                            vals[idx] += ke[k];
                        }
                    }
                }
            }
        }
    }

    /// Zeroes the tangent in the solver: its node blocks where the element loop adds into them
    /// (`bmap` not empty), else its values in CSC order.
    fn zero_tangent(solver: &mut LinearSolver, bmap: &[Vec<usize>]) {
        if bmap.is_empty() || !matches!(solver.zero_blocks(), Ok(true)) {
            solver.zero_values();
        }
    }

    /// Assembles the residual of every node at the unknowns [`Assembly::u`] (into
    /// [`Assembly::res`]) and, if `tangent`, the tangent of the free dofs (into the solver).
    /// Returns the relative residual error of the free dofs (NaN if it is not finite).
    pub fn assemble(&mut self, model: &BeamModel, step: &StepInputs, tangent: bool) -> f64 {
        let kind = step.scheme;
        let h = step.h;
        self.res.iter_mut().for_each(|x| *x = 0.0);
        self.mag.iter_mut().for_each(|x| *x = F2([0.0; 2]));
        let hh = kind.step_length(h);
        if !tangent {
            self.residual_elements(model, kind, hh);
            self.point_loads(step, false);
            return self.residual_error(model, kind, h, step.tolerance);
        }
        Self::zero_tangent(&mut self.solver, &self.bmap);
        let (u, pdata, mag) = (&self.u, &self.pdata, &mut self.mag);
        let matrix = Some((&mut self.solver, &self.map[..], &self.bmap[..]));
        let (inputs, tan) = (&mut self.inputs, &mut self.tan);
        Self::element_loop(model, (&mut self.re, &mut self.ke), &mut self.res, matrix, false, |_, e, re, ke, mut direct| {
            let ngp = e.weight.len();
            // element-frame nodal unknowns (through the kink offsets; the nodes' own without)
            let kinked = e.offsets.iter().any(Option::is_some);
            let ul = kinked.then(|| element_unknowns(e, u));
            for (gp, x) in inputs[..ngp].iter_mut().enumerate() {
                *x = point_inputs(e, gp, ul.as_ref(), u);
            }
            let point = |g: usize| {
                let d = &pdata[e.first_point + g];
                (d, &model.sections[d.section])
            };
            // the points in order, two at a time where they pair (the lanes of `F2`: the same
            // values as one at a time): their residual into `re`, their tangent into `ke`
            let mut gp = 0;
            while gp < ngp {
                let (d0, s0) = point(gp);
                let first = gp == 0;
                if gp + 1 < ngp {
                    let (d1, s1) = point(gp + 1);
                    let (p, q) = ((d0, s0, &inputs[gp]), (d1, s1, &inputs[gp + 1]));
                    if pairable(kind, p, q) {
                        let ([f0, f1], pair) = pair_residual_and_lane_blocks(p, q, hh);
                        add_point_residual(e, gp, &f0, re, mag);
                        add_point_residual(e, gp + 1, &f1, re, mag);
                        pair.lane_into(0, &mut tan[0]);
                        pair.lane_into(1, &mut tan[1]);
                        let (t0, t1) = tan.split_at(1);
                        pair_tangent(e, gp, [&t0[0], &t1[0]], first, ke, ElementTarget::of(&mut direct, gp + 2 == ngp));
                        gp += 2;
                        continue;
                    }
                }
                let tan = &mut tan[0];
                let f = point_residual_and_blocks(d0, s0, kind, hh, &inputs[gp], tan);
                add_point_residual(e, gp, &f, re, mag);
                let last = gp + 1 == ngp;
                if plain(d0, s0) {
                    point_tangent::<true>(e, gp, tan, first, ke, ElementTarget::of(&mut direct, last));
                } else {
                    // an offset centre of mass couples f0 to Ω̄ and f2 to v̄ (7.20a), a
                    // follower line force f0 to Ω̄ (7.21a): added before the blocks are
                    point_tangent::<false>(e, gp, tan, first, ke, ElementTarget::of(&mut direct, false));
                    inertial_blocks(e, gp, tan, direct.is_some(), ke);
                    if let (true, Some((slots, blocks))) = (last, direct.as_mut()) {
                        add_blocks(e.nodes.len(), ke, slots, blocks);
                    }
                }
                gp += 1;
            }
            direct.is_some()
        });
        self.point_loads(step, true);
        self.residual_error(model, kind, h, step.tolerance)
    }

    /// The element residuals (2.6) of every element at the unknowns [`Assembly::u`] added to
    /// [`Assembly::res`] and their magnitudes (6.4) to `mag` (both zeroed by the caller): the
    /// residual-only assembly, one [`Assembly::element_residual`] per element, compiled for
    /// its number of nodes.
    fn residual_elements(&mut self, model: &BeamModel, kind: Scheme, hh: f64) {
        for e in &model.elements {
            match e.nodes.len() {
                2 => self.element_residual::<2>(model, e, kind, hh),
                3 => self.element_residual::<3>(model, e, kind, hh),
                4 => self.element_residual::<4>(model, e, kind, hh),
                5 => self.element_residual::<5>(model, e, kind, hh),
                6 => self.element_residual::<6>(model, e, kind, hh),
                7 => self.element_residual::<7>(model, e, kind, hh),
                n => unreachable!("an element of {n} nodes (orders 1 to 6 have 2 to 7)"),
            }
        }
    }

    /// The element residual (2.6) of element `e` of `N` nodes added to [`Assembly::res`] and its
    /// magnitudes (6.4) to `mag`. The element residual is summed in the element buffer `re`
    /// (the same sums in the same order as [`Assembly::element_loop`]): in memory, not in a
    /// local array, whose 6 N sums the compiler keeps in registers across the points, where
    /// they crowd the kernel's registers (more spills than the buffer's loads and stores).
    /// With `N` fixed the loops over the nodes unroll and their bounds are checked once per
    /// element (the nodes' unknowns are fetched once per element, not once per point).
    #[inline(always)]
    fn element_residual<const N: usize>(&mut self, model: &BeamModel, e: &Element, kind: Scheme, hh: f64) {
        let (u, pdata, mag, res) = (&self.u, &self.pdata, &mut self.mag, &mut self.res);
        let nodes: &[usize; N] = fixed(&e.nodes);
        let re = &mut self.re[..6 * N];
        re.fill(0.0);
        let kinked = e.offsets.iter().any(Option::is_some);
        // element-frame unknowns only where there are kinks (no array to fill otherwise)
        let ul = kinked.then(|| element_unknowns(e, u));
        let un = nodes.map(|node| &u.as_chunks::<6>().0[node]);
        for gp in 0..e.weight.len() {
            let (sh, dsh): (&[f64; N], &[f64; N]) = (fixed(&e.shape[gp]), fixed(&e.shape_dx[gp]));
            let u = match &ul {
                Some(ul) => local_inputs(e, gp, ul),
                None => interpolate(un, sh, dsh),
            };
            let d = &pdata[e.first_point + gp];
            let f = point_residual::<f64>(d, &model.sections[d.section], kind, hh, &u);
            add_point_terms(nodes, (sh, dsh, e.weight[gp]), &f, re, mag);
        }
        if kinked {
            to_node_frames(e, re, None);
        }
        add_to_node_entries(nodes, re, res);
    }

    /// Point loads (only on free nodes; loads on supports go straight into the support):
    /// docs/theory.md (3.8), (4.9), their tangent (7.21).
    fn point_loads(&mut self, step: &StepInputs, tangent: bool) {
        let (kind, h) = (step.scheme, step.h);
        let hh = kind.step_length(h);
        for (li, load) in step.loads.iter().enumerate() {
            let node = load.node;
            let Some(dof) = self.dof[node] else { continue };
            let qn = step.nodes[node].q;
            let ob = Vec3::from_row_slice(&self.u[6 * node + 3..6 * node + 6]);
            // (force factor, moment factor, fraction of the step at which the frame is taken)
            let (fs, ms, frac) = kind.point_load(&step.l0[li], &step.l1[li], h);
            let theta_scale = frac * hh;
            // R(q_n Λ(θ))^T m  (dead moment) or R(q_n Λ(θ)) f (follower force), θ = s Ω̄
            let rn = rot(&qn);
            let theta = ob * theta_scale;
            let (term, jac) = point_load_term(&rn, &theta, load.follower, if load.follower { &fs } else { &ms }, tangent);
            let (fr, mr) = if load.follower { (term, ms) } else { (fs, term) };
            for i in 0..3 {
                self.res[6 * node + i] -= fr[i];
                self.res[6 * node + 3 + i] -= mr[i];
            }
            self.mag[node].0[0] += fr.norm();
            self.mag[node].0[1] += mr.norm();
            if let Some(jac) = jac {
                // d/dΩ̄ of -(the force rows) or -(the moment rows): into the node's diagonal block
                let row0 = if load.follower { 0 } else { 3 };
                let slot = if self.bmap.is_empty() { None } else { self.solver.block_slot(dof / 6, dof / 6) };
                match (slot, self.solver.blocks_mut()) {
                    (Some(slot), Ok(Some(blocks))) => {
                        let blk = &mut blocks[slot];
                        for j in 0..3 {
                            for i in 0..3 {
                                blk[(3 + j) * 6 + row0 + i] += -jac[(i, j)] * theta_scale;
                            }
                        }
                    }
                    _ => {
                        for j in 0..3 {
                            for i in 0..3 {
                                add_to_tangent(&mut self.solver, false, dof + row0 + i, dof + 3 + j, -jac[(i, j)] * theta_scale);
                            }
                        }
                    }
                }
            }
        }
    }

    /// Relative error over free dofs, scaled separately for forces and moments: docs/theory.md
    /// (6.3)-(6.4).
    fn residual_error(&mut self, model: &BeamModel, kind: Scheme, h: f64, tol: f64) -> f64 {
        // the running maxima (never NaN) of magnitudes (>= 0 or NaN, which `larger` ignores)
        let larger2 = |m: F2, x: F2| F2([larger(m.0[0], x.0[0]), larger(m.0[1], x.0[1])]);
        // over the lanes of `F2` (force, moment), each lane with the operations of one value:
        // the largest magnitude, the largest residual norm (`sqrt((x_0^2 + x_1^2) + x_2^2)`,
        // nalgebra's `norm`) and the sum of the norms times 0, a zero while they are finite
        let (mut r, mut s, mut finite) = (F2([0.0; 2]), F2([0.0; 2]), F2([0.0; 2]));
        // a node's magnitudes: (forces, moments); its other entries of (6.4) are exact zeros,
        // which leave the maxima (>= 0) as they are
        for ((d, mag), res) in self.dof.iter().zip(&self.mag).zip(self.res.as_chunks::<6>().0) {
            s = larger2(s, *mag);
            if d.is_some() {
                let lanes = |i: usize| F2([res[i], res[3 + i]]);
                let sq = lanes(0) * lanes(0) + lanes(1) * lanes(1) + lanes(2) * lanes(2);
                let norms = F2([sq.0[0].sqrt(), sq.0[1].sqrt()]);
                finite += norms * F2::splat(0.0);
                r = larger2(r, norms);
            }
        }
        if finite != F2([0.0; 2]) {
            self.unfloored_error = f64::NAN;
            return f64::NAN;
        }
        let ([rt, rr], [st, sr]) = (r.0, s.0);
        // A kind of residual with no real load (no axial or shear force in pure bending) has
        // only round-off terms: scale forces and moments together through the beam length.
        let len = model.total_length();
        let (st, sr) = (st.max(sr / len), sr.max(st * len));
        let size = ResidualSize { force: rt, moment: rr, force_scale: st, moment_scale: sr };
        self.residual_size = size;
        self.unfloored_error = size.on_scales_of(&size);
        // Round-off floor: Gamma - Gamma0 with |Gamma| ~ 1 carries an absolute error of eps, so
        // N (and the residual, times h for the midpoint scheme) carries eps |C_N| |Gamma|:
        // residuals below it are converged whatever the tolerance (stiff rods, tiny motions).
        let fh = kind.residual_scale(h);
        let floored = ResidualSize {
            force_scale: st.max(self.roundoff.0 * fh / tol),
            moment_scale: sr.max(self.roundoff.1 * fh / tol),
            ..size
        };
        size.on_scales_of(&floored)
    }

    /// Commits the converged unknowns [`Assembly::u`] of a step of scheme `kind` and length h
    /// into `state`: new point and node states and the support reactions (from the residual at
    /// supported nodes: the beam on its support, docs/theory.md (8.1)). The clock is the caller's.
    pub fn commit(&self, model: &BeamModel, state: &mut BeamState, kind: Scheme, h: f64) {
        let hh = kind.step_length(h);
        for e in &model.elements {
            let kinked = e.offsets.iter().any(Option::is_some);
            let ul = kinked.then(|| element_unknowns(e, &self.u));
            for gp in 0..e.weight.len() {
                let u = point_inputs(e, gp, ul.as_ref(), &self.u);
                let pi = e.first_point + gp;
                let up = point_update(&state.points[pi].q, &self.pdata[pi], kind, hh, &u);
                state.points[pi] = PointState { q: up.q, dr: up.dr, gamma: up.gamma, kappa: up.kappa };
            }
        }
        for (i, r) in state.reactions.iter_mut().enumerate() {
            if r.is_some() {
                let f = Vec3::from_row_slice(&self.res[6 * i..6 * i + 3]);
                let m = Vec3::from_row_slice(&self.res[6 * i + 3..6 * i + 6]);
                let ob = Vec3::from_row_slice(&self.u[6 * i + 3..6 * i + 6]);
                let (scale, frac) = kind.reaction_scale(h);
                let rq = rot(&(state.nodes[i].q * quat_exp(&(ob * (frac * hh)))));
                *r = Some(Wrench { force: -f * scale, moment: -(rq * m) * scale });
            }
        }
        for (i, n) in state.nodes.iter_mut().enumerate() {
            let vb = Vec3::from_row_slice(&self.u[6 * i..6 * i + 3]);
            let ob = Vec3::from_row_slice(&self.u[6 * i + 3..6 * i + 6]);
            kind.update_node(n, vb, ob, h);
        }
    }

    /// Consistent initial accelerations `M a0 = F_ext(t) - F_int(t)` of `state` at time t
    /// (point-load values `values`): the internal forces and the mass matrix through the element
    /// loop, then prescribed accelerations at the supports. Leaves `state` but its
    /// accelerations unchanged; a singular mass matrix is the solver's error. docs/theory.md
    /// (3.9).
    pub fn initial_acceleration(
        &mut self,
        model: &BeamModel,
        state: &mut BeamState,
        loads: &Loads,
        values: &[Wrench],
    ) -> Result<(), LinearSolveError> {
        self.set_line_loads_at(&loads.line, (state.time, state.time), (0.0, 1.0));
        self.prepare_points(model, state, 1.0);
        self.res.iter_mut().for_each(|x| *x = 0.0);
        Self::zero_tangent(&mut self.solver, &self.bmap);
        self.factored_for = None;
        let mut any_mass = false;
        let pdata = &self.pdata;
        let matrix = Some((&mut self.solver, &self.map[..], &self.bmap[..]));
        Self::element_loop(model, (&mut self.re, &mut self.ke), &mut self.res, matrix, true, |_, e, re, ke, _| {
            let np = e.nodes.len();
            let ne = 6 * np;
            for gp in 0..e.weight.len() {
                let pi = e.first_point + gp;
                let d = &pdata[pi];
                let sec = &model.sections[d.section];
                let j = sec.inertia_matrix();
                // mass matrix (3.9), with an offset centre of mass (3.9a):
                // [[m I, -m R [c]x], [m [c]x R^T, J]]
                let coupling = sec.offset().map(|c| {
                    let rc = d.rot_n * crate::math::skew(&c) * sec.rho_a();
                    (-rc, rc.transpose() * -1.0)
                });
                if sec.rho_a() > 0.0 {
                    any_mass = true;
                }
                let f = point_internal(d, sec, &d.rot_n, &d.omega_n);
                let wt = e.weight[gp];
                for a in 0..np {
                    let (na, da) = (e.shape[gp][a] * wt, e.shape_dx[gp][a] * wt);
                    for i in 0..3 {
                        re[6 * a + i] += na * f[0][i] + da * f[1][i];
                        re[6 * a + 3 + i] += na * f[2][i] + da * f[3][i];
                    }
                    for b in 0..np {
                        let nab = na * e.shape[gp][b];
                        for i in 0..3 {
                            ke[(6 * a + i) * ne + 6 * b + i] += nab * sec.rho_a();
                            for k in 0..3 {
                                ke[(6 * a + 3 + i) * ne + 6 * b + 3 + k] += nab * j[(i, k)];
                                if let Some((tr, rt)) = &coupling {
                                    ke[(6 * a + i) * ne + 6 * b + 3 + k] += nab * tr[(i, k)];
                                    ke[(6 * a + 3 + i) * ne + 6 * b + k] += nab * rt[(i, k)];
                                }
                            }
                        }
                    }
                }
            }
            false
        });
        for (li, l) in loads.point.iter().enumerate() {
            let Wrench { force: f, moment: m } = values[li];
            let r = rot(&state.nodes[l.node].q);
            let (fg, mm) = if l.follower { (r * f, m) } else { (f, r.transpose() * m) };
            for i in 0..3 {
                self.res[6 * l.node + i] -= fg[i];
                self.res[6 * l.node + 3 + i] -= mm[i];
            }
        }
        // supported nodes: prescribed accelerations (a drive's schedule included)
        let t = state.time;
        for (i, s) in model.support.iter().enumerate() {
            let n = &mut state.nodes[i];
            match s {
                Some(SupportKind::Clamped) => {
                    n.a = Vec3::zeros();
                    n.alpha = Vec3::zeros();
                }
                Some(SupportKind::Driven) => {
                    let (a, alpha) = loads.drive(i).rate_at(t);
                    n.a = a;
                    n.alpha = rot(&n.q).transpose() * alpha;
                }
                None => {}
            }
        }
        if !any_mass || self.ndof == 0 {
            return Ok(());
        }
        for (i, d) in self.dof.iter().enumerate() {
            if let Some(d) = d {
                for k in 0..6 {
                    self.rhs[d + k] = -self.res[6 * i + k];
                }
            }
        }
        self.solver.factor()?;
        self.solver.solve_in_place(&mut self.rhs)?;
        for (i, d) in self.dof.iter().enumerate() {
            if let Some(d) = d {
                state.nodes[i].a = Vec3::from_row_slice(&self.rhs[*d..*d + 3]);
                state.nodes[i].alpha = Vec3::from_row_slice(&self.rhs[d + 3..d + 6]);
            }
        }
        Ok(())
    }

    /// The tangent in the solver as a dense matrix over all nodes (6 n x 6 n; rows and columns
    /// of supported nodes zero).
    pub fn dense_tangent(&self) -> nalgebra::DMatrix<f64> {
        let nall = self.u.len();
        let mut jac = nalgebra::DMatrix::zeros(nall, nall);
        let mut free = vec![usize::MAX; self.ndof];
        for (i, d) in self.dof.iter().enumerate() {
            if let Some(d) = d {
                for k in 0..6 {
                    free[d + k] = 6 * i + k;
                }
            }
        }
        let pat = self.solver.pattern();
        let vals = self.solver.values();
        for c in 0..pat.n() {
            for k in pat.col_ptr()[c]..pat.col_ptr()[c + 1] {
                jac[(free[pat.row_idx()[k]], free[c])] = vals[k];
            }
        }
        jac
    }
}

/// Where [`point_tangent`] puts a point's part of the element matrix `ke`: `RowMajor` (6 n
/// square, for the element loop's scatter), or `Blocks`: `ke` holds the n x n node blocks of
/// the element (pair (a, b) at `a n + b`, column-major like the solver's, entry (r, c) at
/// `6 c + r`), only of the pairs with a solver block (`slots`, usize::MAX: not free); with
/// `blocks`, the point's part plus `ke` is added into the solver's blocks instead (the last
/// point: the same sums as adding it to `ke` and scattering).
enum ElementTarget<'a> {
    RowMajor,
    Blocks { slots: &'a [usize], blocks: Option<&'a mut [NodeBlock]> },
}

impl<'a> ElementTarget<'a> {
    /// The target of a point (or a pair of points) of the tangent assembly: the first sets the
    /// element matrix, the others add to it; in node blocks when the element adds into the
    /// solver's blocks (`direct`), the last (`last`) then adding its part and the sum straight
    /// into them; else row-major for the element loop's scatter.
    #[inline(always)]
    fn of(direct: &'a mut Option<(&[usize], &mut [NodeBlock])>, last: bool) -> Self {
        match direct.as_mut() {
            Some((slots, blocks)) => ElementTarget::Blocks { slots, blocks: last.then_some(&mut **blocks) },
            None => ElementTarget::RowMajor,
        }
    }
}

/// Integration point `gp`'s part of the element matrix from the kernel Jacobian's blocks `t`:
/// `K_ab = w G_a^T D G_b` (docs/theory.md (7.1)) with `G = [[N,0],[N',0],[0,N],[0,N']]` (3x3
/// blocks), through `E_a = G_a^T D` (6 x 12), then `K_ab = E_a G_b`. Of the kernel Jacobian only
/// the nonzero blocks (7.2) enter ([`PointTangent`]): the translational rows of E_a are
/// `[na dv I | N_a' D_1j]` and the rotational ones `[0 | N_a D_2j + N_a' D_3j]` (j = v̄', Ω̄, Ω̄'),
/// at a `PLAIN` point also without `D_13` and `D_31`. Column c of K_ab (v̄ part, c < 3) is
/// `N_b' X_c` (plus `N_b na dv` on the diagonal), column 3 + c (Ω̄ part) `N_b Y_c + N_b' Z_c`,
/// with `X, Y, Z` the columns of E_a over v̄', Ω̄, Ω̄' (the same products and sums as the full
/// form, so the same values). The first point (`first`) sets `ke`, the others add to it.
#[inline(always)]
fn point_tangent<const PLAIN: bool>(
    e: &Element,
    gp: usize,
    t: &PointTangent,
    first: bool,
    ke: &mut [f64],
    target: ElementTarget,
) {
    let np = e.nodes.len();
    let ne = 6 * np;
    let (sh, dsh, wt) = (&e.shape[gp], &e.shape_dx[gp], e.weight[gp]);
    let (slots, mut blocks) = match target {
        ElementTarget::Blocks { slots, blocks } => (Some(slots), blocks),
        ElementTarget::RowMajor => (None, None),
    };
    for a in 0..np {
        let (na, da) = (sh[a] * wt, dsh[a] * wt);
        let nadv = na * t.dv;
        let mut cols = [[[0.0f64; 6]; 3]; 3];
        e_columns::<PLAIN>(t, na, da, &mut cols);
        for b in 0..np {
            let slot = slots.map(|s| s[a * np + b]);
            if slot == Some(usize::MAX) {
                continue;
            }
            let kab = k_block::<PLAIN>(&cols, sh[b], dsh[b], nadv);
            match (slot, blocks.as_deref_mut()) {
                (Some(slot), Some(blocks)) => {
                    let blk = &mut blocks[slot];
                    if first {
                        for (bv, v) in blk.iter_mut().zip(&kab) {
                            *bv += v;
                        }
                    } else {
                        // the sum first into a local array (no aliasing with the block:
                        // vector loads and adds), then into the block
                        let k = &ke[36 * (a * np + b)..36 * (a * np + b) + 36];
                        let mut sum = [0.0f64; 36];
                        for ((x, v), k) in sum.iter_mut().zip(&kab).zip(k) {
                            *x = k + v;
                        }
                        for (bv, x) in blk.iter_mut().zip(&sum) {
                            *bv += x;
                        }
                    }
                }
                (Some(_), None) => {
                    let k = &mut ke[36 * (a * np + b)..36 * (a * np + b) + 36];
                    if first {
                        k.copy_from_slice(&kab);
                    } else {
                        for (kv, v) in k.iter_mut().zip(&kab) {
                            *kv += v;
                        }
                    }
                }
                (None, _) => {
                    for r in 0..6 {
                        let row = &mut ke[(6 * a + r) * ne + 6 * b..(6 * a + r) * ne + 6 * b + 6];
                        for (c, kv) in row.iter_mut().enumerate() {
                            if first {
                                *kv = kab[6 * c + r];
                            } else {
                                *kv += kab[6 * c + r];
                            }
                        }
                    }
                }
            }
        }
    }
}

/// The columns of `E_a = G_a^T D` of a point ([`point_tangent`]) for node a with `na = w N_a`,
/// `da = w N_a'` into `[x, y, z]` (every entry written): x over v̄', y over Ω̄, z over Ω̄' (rows:
/// 3 translational, 3 rotational), one array at a time, column by column (the entries of a
/// block's column are contiguous: vector loads and products). At a `PLAIN` point without
/// `D_13` and `D_31`.
#[inline(always)]
fn e_columns<const PLAIN: bool>(t: &PointTangent, na: f64, da: f64, [x, y, z]: &mut [[[f64; 6]; 3]; 3]) {
    let [[b00, b01, b02], [b10, b11, b12], [b20, b21, b22]] = &t.blocks;
    for c in 0..3 {
        for r in 0..3 {
            x[c][r] = da * b00[(r, c)];
            x[c][3 + r] = if PLAIN { na * b10[(r, c)] } else { na * b10[(r, c)] + da * b20[(r, c)] };
        }
    }
    for c in 0..3 {
        for r in 0..3 {
            y[c][r] = da * b01[(r, c)];
            y[c][3 + r] = na * b11[(r, c)] + da * b21[(r, c)];
        }
    }
    for c in 0..3 {
        for r in 0..3 {
            z[c][r] = if PLAIN { 0.0 } else { da * b02[(r, c)] };
            z[c][3 + r] = na * b12[(r, c)] + da * b22[(r, c)];
        }
    }
}

/// `K_ab` (column-major) of a point from the columns `[x, y, z]` of its `E_a`
/// ([`e_columns`]), `nb = N_b`, `db = N_b'` and `nadv = w N_a dv`: column c (v̄ part, c < 3)
/// `N_b' x_c` plus `N_b nadv` on the diagonal, column 3 + c (Ω̄ part) `N_b y_c + N_b' z_c`.
#[inline(always)]
fn k_block<const PLAIN: bool>([x, y, z]: &[[[f64; 6]; 3]; 3], nb: f64, db: f64, nadv: f64) -> [f64; 36] {
    let mut kab = [0.0f64; 36];
    for c in 0..3 {
        for r in 0..6 {
            kab[6 * c + r] = db * x[c][r];
        }
        kab[7 * c] += nb * nadv;
        for r in 0..3 {
            kab[6 * (3 + c) + r] = if PLAIN { nb * y[c][r] } else { nb * y[c][r] + db * z[c][r] };
        }
        for r in 3..6 {
            kab[6 * (3 + c) + r] = nb * y[c][r] + db * z[c][r];
        }
    }
    kab
}

/// [`point_tangent`] of the two plain points `gp`, `gp + 1` of a pair (their Jacobians `t`).
/// When the pair is the element's last, with blocks to add into ([`ElementTarget::Blocks`] with
/// `blocks`), both points' `K_ab` are made in one pass over the node pairs (the products of
/// `point_tangent`: [`e_columns`], [`k_block`]) and summed as two points in turn would, `(k + K_gp) + K_gp+1` (k the element
/// matrix so far, none if `first`), straight into the blocks: the first point's part does not go
/// through `ke`. Otherwise one point after the other.
#[inline(always)]
fn pair_tangent(e: &Element, gp: usize, t: [&PointTangent; 2], first: bool, ke: &mut [f64], target: ElementTarget) {
    let np = e.nodes.len();
    let (slots, blocks) = match target {
        ElementTarget::Blocks { slots, blocks: Some(blocks) } => (slots, blocks),
        ElementTarget::Blocks { slots, blocks: None } => {
            // the sum stays in `ke`: one point after the other
            for (g, t) in t.into_iter().enumerate() {
                let target = ElementTarget::Blocks { slots, blocks: None };
                point_tangent::<true>(e, gp + g, t, first && g == 0, ke, target);
            }
            return;
        }
        ElementTarget::RowMajor => {
            for (g, t) in t.into_iter().enumerate() {
                point_tangent::<true>(e, gp + g, t, first && g == 0, ke, ElementTarget::RowMajor);
            }
            return;
        }
    };
    for a in 0..np {
        let (mut cols, mut nadv) = ([[[[0.0f64; 6]; 3]; 3]; 2], [0.0f64; 2]);
        for g in 0..2 {
            let (na, da) = (e.shape[gp + g][a] * e.weight[gp + g], e.shape_dx[gp + g][a] * e.weight[gp + g]);
            e_columns::<true>(t[g], na, da, &mut cols[g]);
            nadv[g] = na * t[g].dv;
        }
        for b in 0..np {
            let slot = slots[a * np + b];
            if slot == usize::MAX {
                continue;
            }
            let mut sum = [0.0f64; 36];
            if !first {
                sum.copy_from_slice(&ke[36 * (a * np + b)..36 * (a * np + b) + 36]);
            }
            for g in 0..2 {
                let kab = k_block::<true>(&cols[g], e.shape[gp + g][b], e.shape_dx[gp + g][b], nadv[g]);
                if first && g == 0 {
                    sum = kab;
                } else {
                    for (s, k) in sum.iter_mut().zip(&kab) {
                        *s += k;
                    }
                }
            }
            for (bv, s) in blocks[slot].iter_mut().zip(&sum) {
                *bv += s;
            }
        }
    }
}

/// The element's node blocks `ke` (the layout of [`ElementTarget::Blocks`]) added into the
/// solver's blocks `slots` of `blocks`.
fn add_blocks(np: usize, ke: &[f64], slots: &[usize], blocks: &mut [NodeBlock]) {
    for (ab, &slot) in slots.iter().enumerate().take(np * np) {
        if slot != usize::MAX {
            for (bv, k) in blocks[slot].iter_mut().zip(&ke[36 * ab..36 * ab + 36]) {
                *bv += k;
            }
        }
    }
}

/// The kernel blocks `d f0 / d Ω̄` and `d f2 / d v̄` of integration point `gp` (an offset centre of
/// mass, a follower line force) added to the element matrix `ke` (node blocks if `in_blocks`, the
/// layout of [`ElementTarget::Blocks`], else row-major): `K_ab += w I_a I_b [[0, D_0Ω], [D_2v, 0]]`.
#[inline(never)]
fn inertial_blocks(e: &Element, gp: usize, t: &PointTangent, in_blocks: bool, ke: &mut [f64]) {
    let Some((f0w, f2v)) = &t.inertial else { return };
    let np = e.nodes.len();
    let ne = 6 * np;
    let (sh, wt) = (&e.shape[gp], e.weight[gp]);
    for a in 0..np {
        for b in 0..np {
            let nab = sh[a] * wt * sh[b];
            for i in 0..3 {
                for c in 0..3 {
                    // (row, col) of K_ab: (i, 3 + c) and (3 + i, c)
                    let (k0, k1) = if in_blocks {
                        (36 * (a * np + b) + 6 * (3 + c) + i, 36 * (a * np + b) + 6 * c + 3 + i)
                    } else {
                        ((6 * a + i) * ne + 6 * b + 3 + c, (6 * a + 3 + i) * ne + 6 * b + c)
                    };
                    ke[k0] += nab * f0w[(i, c)];
                    ke[k1] += nab * f2v[(i, c)];
                }
            }
        }
    }
}

/// Adds `val` to the tangent entry (row, col) of the solver if it is in the pattern: in its
/// node blocks when the tangent is assembled there (`in_blocks`), else in CSC order.
fn add_to_tangent(solver: &mut LinearSolver, in_blocks: bool, row: usize, col: usize, val: f64) {
    let Some(k) = solver.pattern().index_of(row, col) else { return };
    if in_blocks {
        if let Some(slot) = solver.block_slot(row / 6, col / 6) {
            if let Ok(Some(blocks)) = solver.blocks_mut() {
                blocks[slot][(col % 6) * 6 + row % 6] += val;
                return;
            }
        }
    }
    solver.values_mut()[k] += val;
}

/// Adds the element matrix `ke` (row-major, `6 n` square for n nodes) into the solver's node
/// blocks `slots` of its node pairs (row-major over (a, b); usize::MAX: not free).
#[inline]
fn scatter_blocks(e: &Element, ke: &[f64], slots: &[usize], blocks: &mut [NodeBlock]) {
    let np = e.nodes.len();
    let ne = 6 * np;
    for (a, row) in slots.chunks_exact(np).enumerate() {
        for (b, &slot) in row.iter().enumerate() {
            if slot == usize::MAX {
                continue;
            }
            // K_ab (rows of ke) into the column-major block
            let blk = &mut blocks[slot];
            for r in 0..6 {
                let start = (6 * a + r) * ne + 6 * b;
                let Some(row) = ke.get(start..start + 6) else { continue };
                for (c, &v) in row.iter().enumerate() {
                    blk[6 * c + r] += v;
                }
            }
        }
    }
}

/// Integration point `gp`'s part `w (N_a f0 + N_a' f1, N_a f2 + N_a' f3)` of the element
/// residual (2.6), added to `re`, and the magnitudes of its terms added to the nodes' `mag`
/// entries (docs/theory.md (6.4)): `(|w N_a f0| + |w N_a' f1|, |w N_a f2| + |w N_a' f3|)`.
///
/// Over the two lanes of [`F2`], each lane with the operations of the one-value form: the six
/// residual entries of a node as three lanes pairs of `[f0, f2]` and `[f1, f3]` (times `w N_a`
/// and `w N_a'`); the magnitudes as `|w N_a| |f0|` etc., the four norms once per point, side by
/// side from the lanes `(f0_i, f2_i)` and `(f1_i, f3_i)` (`|x| = sqrt((x_0^2 + x_1^2) + x_2^2)`,
/// the sums of nalgebra's `norm`; the same magnitudes to round-off as the norms of the
/// scaled vectors, which cost two norms per node).
#[inline(always)]
fn add_point_residual(e: &Element, gp: usize, f: &[Vec3; 4], re: &mut [f64], mag: &mut [F2]) {
    add_point_terms(&e.nodes, (&e.shape[gp], &e.shape_dx[gp], e.weight[gp]), f, re, mag);
}

/// [`add_point_residual`] of a point of the element with nodes `nodes`, its shape functions,
/// their derivatives and its weight `(N_a, N_a', w)` (slices of a length known where the
/// caller's element size is fixed: the loop over the nodes then unrolls).
#[inline(always)]
fn add_point_terms(nodes: &[usize], (sh, dsh, wt): (&[f64], &[f64], f64), f: &[Vec3; 4], re: &mut [f64], mag: &mut [F2]) {
    // [f0, f2] and [f1, f3] in entry pairs (the layout of a node's six residual entries)
    let g = [F2([f[0][0], f[0][1]]), F2([f[0][2], f[2][0]]), F2([f[2][1], f[2][2]])];
    let k = [F2([f[1][0], f[1][1]]), F2([f[1][2], f[3][0]]), F2([f[3][1], f[3][2]])];
    // (|f0|, |f2|) and (|f1|, |f3|): the magnitudes' lanes, once per point
    let norms = |x: [F2; 3]| {
        let s = x[0] * x[0] + x[1] * x[1] + x[2] * x[2];
        F2([s.0[0].sqrt(), s.0[1].sqrt()])
    };
    let p = norms([F2([f[0][0], f[2][0]]), F2([f[0][1], f[2][1]]), F2([f[0][2], f[2][2]])]);
    let q = norms([F2([f[1][0], f[3][0]]), F2([f[1][1], f[3][1]]), F2([f[1][2], f[3][2]])]);
    for (a, (&node, m)) in nodes.iter().zip(re.chunks_exact_mut(6)).enumerate() {
        let (na, da) = (sh[a] * wt, dsh[a] * wt);
        let (fa, ga) = (F2::splat(na), F2::splat(da));
        for (j, r) in m.chunks_exact_mut(2).enumerate() {
            let x = g[j] * fa + k[j] * ga;
            r[0] += x.0[0];
            r[1] += x.0[1];
        }
        mag[node] += p * F2::splat(na.abs()) + q * F2::splat(da.abs());
    }
}

/// The element residual `re` (6 entries per local node) added to the nodes' entries of `res`.
#[inline(always)]
fn add_to_nodes(e: &Element, re: &[f64], res: &mut [f64]) {
    add_to_node_entries(&e.nodes, re, res);
}

/// [`add_to_nodes`] of the element with nodes `nodes` (of a length known where the caller's
/// element size is fixed: the loop unrolls), one bounds check per node.
#[inline(always)]
fn add_to_node_entries(nodes: &[usize], re: &[f64], res: &mut [f64]) {
    let res = res.as_chunks_mut::<6>().0;
    for (&node, r) in nodes.iter().zip(re.as_chunks::<6>().0) {
        for (x, &y) in res[node].iter_mut().zip(r) {
            *x += y;
        }
    }
}

/// Element-frame nodal unknowns `(v̄, Ω̄)` of an element (Ω̄ through the kink offsets).
#[inline]
pub fn element_unknowns(e: &Element, u: &[f64]) -> [[Vec3; 2]; MAX_ELEMENT_NODES] {
    let mut ul = [[Vec3::zeros(); 2]; MAX_ELEMENT_NODES];
    for (a, &node) in e.nodes.iter().enumerate() {
        let vb = Vec3::from_row_slice(&u[6 * node..6 * node + 3]);
        let ob = Vec3::from_row_slice(&u[6 * node + 3..6 * node + 6]);
        ul[a] = [vb, e.offsets[a].as_ref().map_or(ob, |c| c.transpose() * ob)];
    }
    ul
}

/// The four local inputs `(v̄, v̄', Ω̄, Ω̄')` of integration point `gp`.
#[inline]
pub fn local_inputs(e: &Element, gp: usize, ul: &[[Vec3; 2]; MAX_ELEMENT_NODES]) -> [Vec3; 4] {
    let mut u = [Vec3::zeros(); 4];
    for (a, [vb, ob]) in ul.iter().enumerate().take(e.nodes.len()) {
        let (s, ds) = (e.shape[gp][a], e.shape_dx[gp][a]);
        u[0] += vb * s;
        u[1] += vb * ds;
        u[2] += ob * s;
        u[3] += ob * ds;
    }
    u
}

/// The inputs of integration point `gp`: [`local_inputs`] of the element-frame unknowns `ul`
/// of a kinked element, else [`node_inputs`] of the nodes' unknowns `u`.
#[inline(always)]
fn point_inputs(e: &Element, gp: usize, ul: Option<&[[Vec3; 2]; MAX_ELEMENT_NODES]>, u: &[f64]) -> [Vec3; 4] {
    match ul {
        Some(ul) => local_inputs(e, gp, ul),
        None => node_inputs(e, gp, u),
    }
}

/// [`local_inputs`] of an element without kinks, from the nodes' unknowns `u` directly (the
/// same sums in the same order).
#[inline(always)]
fn node_inputs(e: &Element, gp: usize, u: &[f64]) -> [Vec3; 4] {
    interpolate(e.nodes.iter().map(|&node| &u.as_chunks::<6>().0[node]), &e.shape[gp], &e.shape_dx[gp])
}

/// The inputs `(v̄, v̄', Ω̄, Ω̄')` of a point from its element's nodal unknowns `x` (6 per node, in
/// order along the element), shape functions `sh` and their derivatives `dsh`: [`node_inputs`].
#[inline(always)]
fn interpolate<'a>(x: impl IntoIterator<Item = &'a [f64; 6]>, sh: &[f64], dsh: &[f64]) -> [Vec3; 4] {
    let mut w = [Vec3::zeros(); 4];
    for ((x, &s), &ds) in x.into_iter().zip(sh).zip(dsh) {
        let vb = Vec3::new(x[0], x[1], x[2]);
        let ob = Vec3::new(x[3], x[4], x[5]);
        w[0] += vb * s;
        w[1] += vb * ds;
        w[2] += ob * s;
        w[3] += ob * ds;
    }
    w
}

/// `x` as an array of `N` (the size of an element whose node count the caller matched).
#[inline(always)]
fn fixed<T, const N: usize>(x: &[T]) -> &[T; N] {
    x.try_into().expect("one entry per element node")
}

/// Rotational residual rows (and tangent rows and columns) of kinked element nodes from the
/// element frame to the node frame: `R_node = C R_e`, `K_node = C K_e C^T` (docs/theory.md
/// (2.2), (2.6) and (7.1)).
fn to_node_frames(e: &Element, re: &mut [f64], ke: Option<&mut [f64]>) {
    let ne = re.len();
    let mut ke = ke;
    for (a, c) in e.offsets.iter().enumerate() {
        let Some(c) = c else { continue };
        let t = Vec3::from_row_slice(&re[6 * a + 3..6 * a + 6]);
        re[6 * a + 3..6 * a + 6].copy_from_slice((c * t).as_slice());
        if let Some(ke) = ke.as_deref_mut() {
            for col in 0..ne {
                let v = Vec3::new(ke[(6 * a + 3) * ne + col], ke[(6 * a + 4) * ne + col], ke[(6 * a + 5) * ne + col]);
                let cv = c * v;
                for i in 0..3 {
                    ke[(6 * a + 3 + i) * ne + col] = cv[i];
                }
            }
            for row in 0..ne {
                // (row of K) C^T = (C row^T)^T
                let v = Vec3::new(ke[row * ne + 6 * a + 3], ke[row * ne + 6 * a + 4], ke[row * ne + 6 * a + 5]);
                let vc = c * v;
                for i in 0..3 {
                    ke[row * ne + 6 * a + 3 + i] = vc[i];
                }
            }
        }
    }
}
