//! planmae: parse -> dispatch to `cmd/`; the error chain becomes a message and an exit code
//! (0 ok, 1 failure, 2 usage/config, 130 interrupted).

use std::process::ExitCode;

use clap::Parser;

mod cmd;

fn main() -> ExitCode {
    // libgomp reads OMP_WAIT_POLICY when libtorch is loaded, before main, and its default
    // (active spinning) makes 2-thread training steps 3-10x slower on a busy machine (measured
    // in `planmae bench`). So when the user has not chosen, re-exec once with "passive".
    if std::env::var_os("OMP_WAIT_POLICY").is_none() {
        use std::os::unix::process::CommandExt;
        if let Ok(exe) = std::env::current_exe() {
            let err = std::process::Command::new(exe)
                .args(std::env::args_os().skip(1))
                .env("OMP_WAIT_POLICY", "passive")
                .exec();
            eprintln!("warning: could not re-exec with OMP_WAIT_POLICY=passive: {err}");
        }
    }
    // Die quietly like other Unix tools when stdout is closed early (`planmae inspect | head`).
    // SAFETY: setting a signal disposition at start-up, before any thread exists.
    unsafe {
        libc::signal(libc::SIGPIPE, libc::SIG_DFL);
    }
    let cli = cmd::Cli::parse();
    match cli.command.run(cli.global) {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("error: {e:#}");
            if e.chain().any(|c| c.is::<planmae::train::Interrupted>()) {
                ExitCode::from(130)
            } else if e.chain().any(|c| c.is::<cmd::UsageError>()) {
                ExitCode::from(2)
            } else {
                ExitCode::from(1)
            }
        }
    }
}
