//! `movegrasp`: the command-line entry point. It parses arguments and wires the pipeline crates;
//! every error is reported once, here, with its context, and exits non-zero.

mod bench_cmd;
mod bench_plan_cmd;
mod bench_stomp;
mod demo_cmd;
mod figures;
mod learn_cmd;
mod model_cache;
mod paper_tables;
mod pipeline;
mod plan_cmd;
mod planner_args;
mod probability_cmd;
mod reproduce_cmd;
mod robot_cmd;
mod run_queue;
mod sampling_cmd;
mod simulate_cmd;
mod success_model;
mod topdown_plot;
mod tradeoff_cmd;
mod verify_cmd;

use clap::{Parser, Subcommand};

#[derive(Parser)]
#[command(
    name = "movegrasp",
    version,
    about = "Plan mobile-manipulator pick-ups on the move"
)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand)]
enum Command {
    /// Inspect the robot model: joints, limits, forward kinematics and Jacobian.
    Robot(robot_cmd::RobotArgs),
    /// Simulate grasp rollouts: one offset, a grid of offsets, or offsets from a CSV.
    Simulate(Box<simulate_cmd::SimulateArgs>),
    /// Benchmarks printing JSON-able figures.
    Bench(bench_cmd::BenchArgs),
    /// Learn the grasp success model of a part over a grid of (S_g, S_c) pairs (active learning on the physics simulator).
    Learn(learn_cmd::LearnArgs),
    /// Success probability rho_sigma(S_g, S_c) from a model, for any sigma, without new rollouts.
    Probability(probability_cmd::ProbabilityArgs),
    /// Active-learning probabilities beside extensive physics sampling per pair (paper Fig. 3).
    Sampling(sampling_cmd::SamplingArgs),
    /// Plan a time-optimal pick-up trajectory for a scenario (successive refinement).
    Plan(plan_cmd::PlanArgs),
    /// Trajectory time against the required success probability gamma (one plan per gamma;
    /// CSV, PNG and JSON; resumable).
    Tradeoff(tradeoff_cmd::TradeoffArgs),
    /// Replay a planned trajectory in the physics simulator against part offsets drawn from its sigma.
    Verify(verify_cmd::VerifyArgs),
    /// The paper's case 1 end to end: learn (or reuse) the P1 model, plan, verify in physics,
    /// write the trajectory and a top-down picture.
    Demo(demo_cmd::DemoArgs),
    /// The paper's experiments: models, Tables I-IV beside the paper's, Fig. 3, Fig. 5, rho
    /// surfaces, top-down views, the verification of every plan, results/report.md (resumable).
    Reproduce(reproduce_cmd::ReproduceArgs),
}

fn main() {
    tracing_subscriber::fmt()
        .with_env_filter(
            tracing_subscriber::EnvFilter::try_from_env("MOVEGRASP_LOG")
                .unwrap_or_else(|_| tracing_subscriber::EnvFilter::new("warn")),
        )
        .with_writer(std::io::stderr)
        .init();
    let cli = Cli::parse();
    let result = match cli.command {
        Command::Robot(args) => robot_cmd::run(args),
        Command::Simulate(args) => simulate_cmd::run(*args),
        Command::Bench(args) => bench_cmd::run(args),
        Command::Learn(args) => learn_cmd::run(args),
        Command::Probability(args) => probability_cmd::run(args),
        Command::Sampling(args) => sampling_cmd::run(args),
        Command::Plan(args) => plan_cmd::run(args),
        Command::Tradeoff(args) => tradeoff_cmd::run(args),
        Command::Verify(args) => verify_cmd::run(args),
        Command::Demo(args) => demo_cmd::run(args),
        Command::Reproduce(args) => reproduce_cmd::run(args),
    };
    if let Err(err) = result {
        eprintln!("error: {err:#}");
        std::process::exit(1);
    }
}
