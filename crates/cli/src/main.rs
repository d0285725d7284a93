//! `redundancy`: inspect robots, compute impedance torques, run and reproduce the crank
//! experiment of Hermus et al. 2021.

mod args;
mod inspect;
mod nullspace;
mod progress;
mod reproduce;
mod robot;
mod run;
mod study;
mod torque;

use clap::{Parser, Subcommand};

#[derive(Parser, Debug)]
#[command(
    name = "redundancy",
    version,
    about = "Impedance control of redundant arms: the system of Hermus et al., T-RO 2021"
)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand, Debug)]
enum Command {
    /// Pose, Jacobian, M(q), g(q), C(q,q̇)q̇ and natural frequencies of a robot at one state.
    Inspect(inspect::InspectArgs),
    /// The commanded torque and its parts at one state (Task 1 + N·Task 2 + gravity).
    Torque(torque::TorqueArgs),
    /// One trial of the crank experiment; writes series.csv and summary.json.
    Run(run::RunArgs),
    /// The main job: every condition of Table III for each plant, the paper's statistics,
    /// figures and a report with computed verdicts.
    Reproduce(reproduce::ReproduceArgs),
    /// The paper's open question: superposition against projection as the nullspace grows,
    /// on planar chains of 3–30 joints and the iiwa7.
    NullspaceDimension(nullspace::NullspaceArgs),
    /// A grid of trials declared by config path (factors, levels, replicates), in shards if
    /// asked; `study merge` joins the shards.
    Study(study::StudyArgs),
    /// A simulated robot behind the UDP wire protocol on 127.0.0.1, stepping in real time,
    /// with fault injection (`--faults FILE`).
    RobotSim(robot::RobotSimArgs),
    /// The controller in a real-time loop against a robot (`--robot udp://HOST:PORT` or sim):
    /// watchdog, rate limiting, latency summary and series.csv.
    Control(robot::ControlArgs),
}

/// Says which mesh files a page could not draw (their links are drawn by their collision
/// shapes or as capsules).
pub(crate) fn print_mesh_failures(meshes: &replay::mesh::MeshLibrary) {
    let failed = meshes.failures();
    if let Some(first) = failed.first() {
        eprintln!(
            "warning: {} mesh file(s) not drawn (collision shapes or capsules instead), first: {first}; set --package-path or ROS_PACKAGE_PATH",
            failed.len()
        );
    }
}

fn main() {
    // A closed stdout (`redundancy torque | head -1`) ends the program the usual way, by
    // SIGPIPE, instead of a panic in println!.
    #[cfg(unix)]
    // SAFETY: resetting a signal to its default disposition at start-up, before any thread.
    unsafe {
        libc::signal(libc::SIGPIPE, libc::SIG_DFL);
    }
    let cli = Cli::parse();
    let result = match &cli.command {
        Command::Inspect(a) => inspect::run(a),
        Command::Torque(a) => torque::run(a),
        Command::Run(a) => run::run(a),
        Command::Reproduce(a) => reproduce::run(a),
        Command::NullspaceDimension(a) => nullspace::run(a),
        Command::Study(a) => study::run(a),
        Command::RobotSim(a) => robot::robot_sim(a),
        Command::Control(a) => robot::control(a),
    };
    if let Err(e) = result {
        eprintln!("error: {e:#}");
        std::process::exit(e.downcast_ref::<robot::Exit>().map_or(2, |x| x.code));
    }
}
