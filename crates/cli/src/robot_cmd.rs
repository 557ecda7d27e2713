use anyhow::Result;

#[derive(clap::Args)]
pub struct RobotArgs {}

pub fn run(_args: RobotArgs) -> Result<()> {
    Ok(())
}
