//! quatbeam: geometrically exact 3D beams in the velocity-based quaternion formulation.
pub mod linsolve;
