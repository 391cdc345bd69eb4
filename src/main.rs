//! planmae: parse -> dispatch to `cmd/`; the error chain becomes a message and an exit code
//! (0 ok, 1 failure, 2 usage/config, 130 interrupted).

use std::process::ExitCode;

use clap::Parser;

mod cmd;

/// libgomp reads its wait policy when libtorch is loaded, before `main`, so it is chosen by
/// re-executing once with it set (unless the user set `OMP_WAIT_POLICY` or `GOMP_SPINCOUNT`).
/// Measured with `planmae bench` on 2 cores: spinning a while before sleeping (libgomp's own
/// default, 300k spins) trains 2x faster than sleeping at once ("passive") when planmae has
/// the machine, and 4x slower when another busy process shares it. So: spin when no other task
/// is runnable at start, passive otherwise. `PLANMAE_WAIT_POLICY` records the choice.
fn choose_wait_policy() {
    use std::os::unix::process::CommandExt;
    if std::env::var_os("OMP_WAIT_POLICY").is_some() || std::env::var_os("GOMP_SPINCOUNT").is_some()
    {
        return;
    }
    let Ok(exe) = std::env::current_exe() else {
        return;
    };
    let mut cmd = std::process::Command::new(exe);
    cmd.args(std::env::args_os().skip(1))
        .env("OMP_WAIT_POLICY", "passive");
    if machine_is_idle() {
        cmd.env("GOMP_SPINCOUNT", "300000")
            .env("PLANMAE_WAIT_POLICY", "spin");
    } else {
        cmd.env("PLANMAE_WAIT_POLICY", "passive");
    }
    let err = cmd.exec();
    eprintln!("warning: could not re-exec with OMP_WAIT_POLICY=passive: {err}");
}

/// No runnable task but this one in any of five looks at /proc/loadavg 5 ms apart.
fn machine_is_idle() -> bool {
    let running = || -> Option<u32> {
        let s = std::fs::read_to_string("/proc/loadavg").ok()?;
        s.split_whitespace().nth(3)?.split('/').next()?.parse().ok()
    };
    (0..5).any(|i| {
        if i > 0 {
            std::thread::sleep(std::time::Duration::from_millis(5));
        }
        running().is_some_and(|r| r <= 1)
    })
}

fn main() -> ExitCode {
    choose_wait_policy();
    planmae::util::tune_allocator();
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
