//! planmae: parse -> resolve config -> dispatch; the error chain becomes a message and an exit
//! code (0 ok, 1 failure, 2 usage/config, 130 interrupted).

use std::io::IsTerminal;
use std::process::ExitCode;

use anyhow::Result;
use clap::Parser;

use planmae::cli::{Cli, Command};
use planmae::config::Config;
use planmae::{pack, UsageError};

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
    let cli = Cli::parse();
    match run(cli) {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("error: {e:#}");
            if e.chain().any(|c| c.is::<planmae::train::Interrupted>()) {
                ExitCode::from(130)
            } else if e.chain().any(|c| c.is::<UsageError>()) {
                ExitCode::from(2)
            } else {
                ExitCode::from(1)
            }
        }
    }
}

fn load_config(args: &planmae::cli::ConfigArgs) -> Result<Config> {
    Config::load_with_presets(&args.config, &args.presets, &args.overrides)
        .map_err(UsageError::wrap)
}

/// Config, threads and device of a training command.
fn training_setup(
    cfg: &planmae::cli::ConfigArgs,
    threads: Option<usize>,
    device: &str,
) -> Result<(Config, tch::Device)> {
    let config = load_config(cfg)?;
    set_threads(threads, config.train.threads);
    Ok((config, planmae::parse_device(device)?))
}

/// What a training run printed at its end: steps, time, last losses, validation, where it is.
fn print_run_summary(what: &str, s: &planmae::train::TrainSummary, out: &std::path::Path) {
    let fmt = |v: &[(String, f64)]| {
        v.iter()
            .map(|(k, v)| format!("{k} {v:.4}"))
            .collect::<Vec<_>>()
            .join(", ")
    };
    println!(
        "{what} {} steps in {:.1} s; last losses: {}",
        s.steps,
        s.wall_s,
        fmt(&s.last_train)
    );
    if let Some(v) = &s.last_val {
        println!("validation: {}", fmt(v));
    }
    println!("run: {} (metrics.jsonl, checkpoints/)", out.display());
}

fn set_threads(cli_threads: Option<usize>, cfg_threads: usize) {
    let n = cli_threads.unwrap_or(cfg_threads);
    if n > 0 {
        tch::set_num_threads(n as i32);
        rayon::ThreadPoolBuilder::new()
            .num_threads(n)
            .build_global()
            .ok();
    }
}

fn run(cli: Cli) -> Result<()> {
    let progress = !cli.quiet && std::io::stderr().is_terminal();
    match cli.command {
        Command::Pack {
            input,
            format,
            out,
            ego,
            stride,
            strict,
            limit,
            cfg,
        } => {
            let mut config = load_config(&cfg)?;
            if let Some(s) = stride {
                if s == 0 {
                    return Err(UsageError::new("--stride must be positive").into());
                }
                config.pack.stride = s;
            }
            set_threads(cli.threads, 0);
            let inputs = pack::parse_inputs(&input, format).map_err(UsageError::wrap)?;
            let opts = pack::PackOptions {
                inputs,
                out: out.clone(),
                ego,
                strict,
                limit,
                progress,
            };
            let (m, s) = pack::run(&config, &opts)?;
            println!(
                "packed {} samples from {} scenes in {} files ({} skipped) in {:.1} s: {:.1} scenes/s, {:.1} MB/s in, {:.0} bytes/sample",
                s.samples,
                s.scenes,
                s.files,
                s.skipped,
                s.seconds,
                s.scenes as f64 / s.seconds,
                s.input_bytes as f64 / 1e6 / s.seconds,
                s.output_bytes as f64 / s.samples.max(1) as f64
            );
            for (k, v) in &m.splits {
                println!(
                    "  {k:<5} {:>7} samples  {:>5} scene groups  {:>4} shards",
                    v.num_samples,
                    v.num_groups,
                    v.shards.len()
                );
            }
            for sk in m.skipped.iter().take(5) {
                println!("  skipped {} {}: {}", sk.file, sk.record, sk.reason);
            }
            if m.skipped.len() > 5 {
                println!(
                    "  ... {} more in {}",
                    m.skipped.len() - 5,
                    out.join("manifest.json").display()
                );
            }
            Ok(())
        }
        Command::Inspect {
            dir,
            model,
            overrides,
            json,
            max_shards,
        } => {
            set_threads(cli.threads, 0);
            match (dir, model) {
                (Some(d), None) => {
                    let v = planmae::inspect::inspect_data(&d, max_shards)?;
                    if json {
                        println!("{}", serde_json::to_string_pretty(&v)?);
                    } else {
                        planmae::inspect::print_data_report(&v);
                    }
                    Ok(())
                }
                (None, Some(c)) => {
                    let cfg = Config::load(&c, &overrides).map_err(UsageError::wrap)?;
                    let v = planmae::model::flops::model_summary(&cfg);
                    if json {
                        println!("{}", serde_json::to_string_pretty(&v)?);
                    } else {
                        println!(
                            "{}: {} parameters, {:.3} GFLOP per sample forward (counted analytically from the config)",
                            cfg.name,
                            v["parameters"],
                            v["forward_gflops_per_sample"].as_f64().unwrap_or(0.0)
                        );
                        println!("{}", serde_json::to_string_pretty(&v)?);
                    }
                    Ok(())
                }
                _ => Err(UsageError::new("give either a packed DIR or --model CONFIG").into()),
            }
        }
        Command::Bench {
            cfg,
            steps,
            json,
            data,
            device,
        } => {
            let config = load_config(&cfg)?;
            let threads = cli.threads.unwrap_or(if config.train.threads > 0 {
                config.train.threads
            } else {
                2
            });
            set_threads(Some(threads), 0);
            let opts = planmae::bench::BenchOptions {
                batch_size: config.train.batch_size,
                steps,
                threads,
                device: planmae::parse_device(&device)?,
                ..Default::default()
            };
            let mut report = planmae::bench::run(&config, &opts)?;
            if let Some(d) = data {
                let l = planmae::bench::loader_samples_per_s(&d, "train", config.train.batch_size)?;
                println!(
                    "  loader          {:>10.1} samples/s  ({} samples of {}/train, prefetching)",
                    l["samples_per_s"].as_f64().unwrap_or(0.0),
                    l["samples"],
                    d.display()
                );
                report["loader"] = l;
            }
            if let Some(p) = json {
                planmae::util::write_json(&p, &report)?;
                println!("wrote {}", p.display());
            }
            Ok(())
        }
        Command::Pretrain {
            cfg,
            data,
            out,
            resume,
            device,
        } => {
            let (config, device) = training_setup(&cfg, cli.threads, &device)?;
            let s = planmae::run_pretrain(&config, &data, &out, resume, device, progress)?;
            print_run_summary("pretrained", &s, &out);
            Ok(())
        }
        Command::Finetune {
            cfg,
            data,
            out,
            init,
            resume,
            device,
        } => {
            let (config, device) = training_setup(&cfg, cli.threads, &device)?;
            let (s, _) = planmae::finetune::run(
                &config,
                &data,
                &out,
                init.as_deref(),
                resume,
                device,
                progress,
            )?;
            print_run_summary("fine-tuned", &s, &out);
            Ok(())
        }
        Command::Viz {
            pretrain,
            data,
            out,
            split,
            scenes,
        } => {
            set_threads(cli.threads, 0);
            let files = planmae::viz::run(&pretrain, &data, &split, &out, scenes)?;
            println!(
                "wrote {} pictures: {}",
                files.len(),
                out.join("index.html").display()
            );
            Ok(())
        }
        Command::Eval {
            checkpoint,
            data,
            split,
            report,
            compare,
            curve,
            batch_size,
            pictures,
            device,
        } => {
            set_threads(cli.threads, 0);
            if let Some(label) = curve {
                return planmae::eval::report::curve(&label, &compare, report.as_deref());
            }
            if !compare.is_empty() {
                let paths: Vec<std::path::PathBuf> =
                    compare.iter().map(std::path::PathBuf::from).collect();
                return planmae::eval::report::compare(&paths, report.as_deref());
            }
            let device = planmae::parse_device(&device)?;
            let (checkpoint, data) = (checkpoint.unwrap(), data.unwrap());
            let lm = planmae::eval::run::load_model(&checkpoint, device)?;
            let opts = planmae::eval::run::EvalOptions {
                split,
                batch_size,
                latency_samples: 30,
            };
            let outcome = planmae::eval::run::evaluate(&lm, &data, &opts)?;
            planmae::eval::report::print_summary(&outcome.report);
            if let Some(dir) = report {
                planmae::eval::report::write(&dir, &lm, &data, &opts, &outcome, pictures)?;
                println!("report: {}", dir.join("index.html").display());
            }
            Ok(())
        }
    }
}
