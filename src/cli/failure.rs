//! How a command fails, and so its exit code (the CLI's public contract).

use std::process::ExitCode;

/// A command's failure.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum Failure {
    /// Bad input or usage: exit 2, with the message on stderr.
    Usage(String),
    /// Bad input whose every problem is already on stderr (`apf check`): exit 2.
    Reported,
    /// The command ran and the answer is no (the goal not reached, a benchmark task failed):
    /// exit 1, its output already on stdout.
    No,
    /// The command ran and found something to say no about (RESULTS.md out of date): exit 1,
    /// with the message on stderr.
    NoBecause(String),
}

impl Failure {
    /// `Ok` when `ok`, else [`Failure::No`].
    pub fn unless(ok: bool) -> Result<(), Failure> {
        if ok {
            Ok(())
        } else {
            Err(Failure::No)
        }
    }

    /// The exit code, after the message (if any) on stderr.
    #[must_use]
    pub fn report(self) -> ExitCode {
        match self {
            Failure::Usage(msg) => {
                eprintln!("error: {msg}");
                ExitCode::from(2)
            }
            Failure::Reported => ExitCode::from(2),
            Failure::No => ExitCode::from(1),
            Failure::NoBecause(msg) => {
                eprintln!("error: {msg}");
                ExitCode::from(1)
            }
        }
    }
}

impl From<String> for Failure {
    fn from(msg: String) -> Self {
        Failure::Usage(msg)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn each_failure_has_its_exit_code() {
        assert_eq!(Failure::Usage("bad".into()).report(), ExitCode::from(2));
        assert_eq!(Failure::Reported.report(), ExitCode::from(2));
        assert_eq!(Failure::No.report(), ExitCode::from(1));
        assert_eq!(
            Failure::NoBecause("out of date".into()).report(),
            ExitCode::from(1)
        );
        assert_eq!(Failure::unless(true), Ok(()));
        assert_eq!(Failure::unless(false), Err(Failure::No));
        assert_eq!(Failure::from("x".to_string()), Failure::Usage("x".into()));
    }
}
