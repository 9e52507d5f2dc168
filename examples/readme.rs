//! The README's "Using the library directly" snippet, verbatim between the two marker comments
//! (tests/docs/test_readme.py checks that it is, builds and runs this example).

fn main() -> Result<(), Box<dyn std::error::Error>> {
    // README begin
    use quatbeam::simulation::{Simulation, Snapshot, SolverSettings};
    use quatbeam::{math::Vec3, model::BeamModel, scenes, shape::NodePlacement};

    let model = BeamModel::build(&scenes::s3(8, 2, NodePlacement::Equispaced))?;
    let tip = model.last_node();
    let mut sim = Simulation::new(model, SolverSettings::default())?;
    let load = sim.add_point_load(tip, false);
    sim.set_load(load, Vec3::new(0.0, 30.0, -80.0), Vec3::zeros());
    sim.advance(1.0, 1e-3)?; // 1 s in steps of at most 1 ms
    println!("{}", sim.node_position(tip));

    let mut checkpoint = Vec::new(); // the whole state (integration-point history included)
    sim.snapshot().encode(&mut checkpoint);
    sim.restore(&Snapshot::decode(&checkpoint)?)?; // continues bit for bit

    // README end
    Ok(())
}
