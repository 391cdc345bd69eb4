// Emits an rpath to libtorch so the binary and the tests run without LD_LIBRARY_PATH, and
// compiles the small C++ layer in csrc/ (one file a library, a narrow extern "C" surface).
// torch-sys exports the directory it linked against as DEP_TCH_LIBTORCH_LIB.
// csrc/c10d.cpp gains ProcessGroupNCCL (`PLANMAE_NCCL`) in a CUDA layout whose NCCL and CUDA
// headers are there (`nccl_includes`).
// csrc/sumo.cpp (libsumo) is built only when SUMO's headers and library are found (see
// `sumo_home`), and then sets `cfg(planmae_sumo)`; without it `planmae simulate` says how to
// install SUMO.
use std::path::{Path, PathBuf};

/// csrc/<name>.cpp files built against libtorch's headers (their Rust wrappers say what each
/// reaches that tch does not expose).
// c10d first: it defines USE_C10D_GLOO before any libtorch header of the shared unit.
const TORCH_SHIMS: &[&str] = &["c10d", "autocast", "dropout", "optim", "pool", "profiler"];

fn main() {
    println!("cargo:rerun-if-env-changed=DEP_TCH_LIBTORCH_LIB");
    println!("cargo:rerun-if-env-changed=LIBTORCH");
    let lib = std::env::var("DEP_TCH_LIBTORCH_LIB")
        .ok()
        .map(PathBuf::from);
    if let Some(lib) = &lib {
        println!("cargo:rustc-link-arg=-Wl,-rpath,{}", lib.display());
        // A CUDA libtorch (scripts/setup.sh --cuda): torch-sys asks for libtorch_cuda, but
        // nothing references its symbols, so --as-needed would drop it and with it the CUDA
        // backend's registration (`Cuda::is_available()` false on a GPU machine).
        if lib.join("libtorch_cuda.so").exists() {
            println!(
                "cargo:rustc-link-arg=-Wl,--no-as-needed,-L{},-ltorch_cuda,--as-needed",
                lib.display()
            );
        }
    }
    if !TORCH_SHIMS.is_empty() {
        let lib = lib.expect("torch-sys did not export DEP_TCH_LIBTORCH_LIB");
        torch_shims(&lib, TORCH_SHIMS);
    }
    println!("cargo:rustc-check-cfg=cfg(planmae_sumo)");
    println!("cargo:rerun-if-env-changed=PLANMAE_SUMO_HOME");
    if let Some(home) = sumo_home() {
        sumo_shim(&home);
    }
}

/// SUMO's root with `include/libsumo/libsumo.h` and `lib64/libsumocpp.so`: `$PLANMAE_SUMO_HOME`,
/// else the eclipse-sumo wheel in the project's `.sumo/` virtualenv (`scripts/sumo-install.sh`,
/// which touches this file after installing so that cargo looks again).
fn sumo_home() -> Option<PathBuf> {
    let ok = |h: &Path| {
        h.join("include/libsumo/libsumo.h").is_file() && h.join("lib64/libsumocpp.so").is_file()
    };
    if let Ok(h) = std::env::var("PLANMAE_SUMO_HOME") {
        let h = PathBuf::from(h);
        return ok(&h).then_some(h);
    }
    let root = PathBuf::from(std::env::var("CARGO_MANIFEST_DIR").ok()?);
    let mut found: Vec<PathBuf> = std::fs::read_dir(root.join(".sumo/lib"))
        .ok()?
        .flatten()
        .map(|e| e.path().join("site-packages/sumo"))
        .filter(|h| ok(h))
        .collect();
    found.sort();
    found.pop()
}

/// Compiles csrc/sumo.cpp against libsumo and links libsumocpp with an rpath to it.
fn sumo_shim(home: &Path) {
    let lib = home.join("lib64");
    println!("cargo:rerun-if-changed=csrc/sumo.cpp");
    println!(
        "cargo:rerun-if-changed={}",
        lib.join("libsumocpp.so").display()
    );
    cc::Build::new()
        .cpp(true)
        .pic(true)
        .warnings(false)
        .debug(false)
        .include(home.join("include"))
        .flag("-std=c++17")
        .file("csrc/sumo.cpp")
        .compile("planmae_sumo_shim");
    println!("cargo:rustc-link-search=native={}", lib.display());
    println!("cargo:rustc-link-lib=dylib=sumocpp");
    println!("cargo:rustc-link-arg=-Wl,-rpath,{}", lib.display());
    println!("cargo:rustc-cfg=planmae_sumo");
    println!("cargo:rustc-env=PLANMAE_SUMO_HOME={}", home.display());
}

/// Compiles csrc/<name>.cpp for each name into one static library, with the flags torch-sys
/// builds its own C++ with (C++17, the CXX11 ABI of the wheel, glog's export macro).
/// The files are one translation unit (a generated file that includes each): parsing the
/// libtorch headers is ~9 s of each shim's ~10, so one unit takes ~17 s of CPU where five took
/// ~58, on the cold build's critical path (nothing else of planmae compiles before it).
fn torch_shims(libtorch_lib: &Path, names: &[&str]) {
    let root = libtorch_lib
        .parent()
        .expect("libtorch lib dir has a parent");
    let include = root.join("include");
    let mut build = cc::Build::new();
    // No debug info: with it a shim compiled in ~19 s instead of ~10 when each was its own
    // unit (a few lines over the libtorch headers; `debug = 1` in the release profile is for Rust).
    build
        .cpp(true)
        .pic(true)
        .warnings(false)
        .debug(false)
        .include(&include)
        .include(include.join("torch/csrc/api/include"))
        // Declarations for the Gloo headers the wheel omits (c10d.cpp; see its README).
        .include("csrc/gloo-stub")
        .flag("-std=c++17")
        .flag("-D_GLIBCXX_USE_CXX11_ABI=1")
        .flag("-DGLOG_USE_GLOG_EXPORT");
    if let Some(dirs) = nccl_includes(libtorch_lib) {
        for d in dirs {
            build.include(d);
        }
        build.define("PLANMAE_NCCL", None);
    }
    println!("cargo:rerun-if-changed=csrc/guard.h");
    let csrc =
        PathBuf::from(std::env::var("CARGO_MANIFEST_DIR").expect("cargo sets it")).join("csrc");
    let mut unit =
        String::from("// Generated by build.rs: the torch shims as one translation unit.\n");
    for name in names {
        let file = csrc.join(format!("{name}.cpp"));
        println!("cargo:rerun-if-changed={}", file.display());
        unit.push_str(&format!("#include \"{}\"\n", file.display()));
    }
    let out =
        PathBuf::from(std::env::var("OUT_DIR").expect("cargo sets it")).join("torch_shims.cpp");
    std::fs::write(&out, unit).expect("write the shims' translation unit");
    build.file(out);
    build.compile("planmae_torch_shims");
}

/// For a CUDA libtorch (scripts/setup.sh --cuda): the include directories ProcessGroupNCCL.hpp
/// needs (NCCL's, and the CUDA runtime's with its crt/ and CCCL's nv/ headers, all from the
/// wheel's `nvidia/` packages next to `torch/`); `None` for a CPU layout. A CUDA layout without
/// them builds without NCCL, saying so (data-parallel CUDA runs then stage through Gloo).
fn nccl_includes(libtorch_lib: &Path) -> Option<Vec<PathBuf>> {
    if !libtorch_lib.join("libtorch_cuda.so").exists() {
        return None;
    }
    let nvidia = libtorch_lib.parent()?.parent()?.join("nvidia");
    let nccl = nvidia.join("nccl/include");
    let mut cuda: Vec<PathBuf> = std::fs::read_dir(&nvidia)
        .ok()?
        .flatten()
        .map(|e| e.path().join("include"))
        .filter(|i| i.join("cuda_runtime_api.h").is_file())
        .collect();
    cuda.sort();
    let found = nccl.join("nccl.h").is_file()
        && cuda.last().is_some_and(|c| {
            c.join("crt/host_config.h").is_file() && c.join("nv/target").is_file()
        });
    if !found {
        println!(
            "cargo:warning=CUDA libtorch without NCCL's or CUDA's headers in {}: building \
             without NCCL (rerun scripts/setup.sh --cuda)",
            nvidia.display()
        );
        return None;
    }
    println!("cargo:rerun-if-changed={}", nccl.join("nccl.h").display());
    Some(vec![nccl, cuda.pop()?])
}
