// Emits an rpath to libtorch so the binary and the tests run without LD_LIBRARY_PATH, and
// compiles the small C++ layer in csrc/ (one file a library, a narrow extern "C" surface).
// torch-sys exports the directory it linked against as DEP_TCH_LIBTORCH_LIB.
use std::path::{Path, PathBuf};

/// csrc/<name>.cpp files built against libtorch's headers (their Rust wrappers say what each
/// reaches that tch does not expose).
const TORCH_SHIMS: &[&str] = &[];

fn main() {
    println!("cargo:rerun-if-env-changed=DEP_TCH_LIBTORCH_LIB");
    println!("cargo:rerun-if-env-changed=LIBTORCH");
    let lib = std::env::var("DEP_TCH_LIBTORCH_LIB")
        .ok()
        .map(PathBuf::from);
    if let Some(lib) = &lib {
        println!("cargo:rustc-link-arg=-Wl,-rpath,{}", lib.display());
    }
    if !TORCH_SHIMS.is_empty() {
        let lib = lib.expect("torch-sys did not export DEP_TCH_LIBTORCH_LIB");
        torch_shims(&lib, TORCH_SHIMS);
    }
}

/// Compiles csrc/<name>.cpp for each name into one static library, with the flags torch-sys
/// builds its own C++ with (C++17, the CXX11 ABI of the wheel, glog's export macro).
fn torch_shims(libtorch_lib: &Path, names: &[&str]) {
    let root = libtorch_lib
        .parent()
        .expect("libtorch lib dir has a parent");
    let include = root.join("include");
    let mut build = cc::Build::new();
    build
        .cpp(true)
        .pic(true)
        .warnings(false)
        .include(&include)
        .include(include.join("torch/csrc/api/include"))
        .flag("-std=c++17")
        .flag("-D_GLIBCXX_USE_CXX11_ABI=1")
        .flag("-DGLOG_USE_GLOG_EXPORT");
    for name in names {
        let file = format!("csrc/{name}.cpp");
        println!("cargo:rerun-if-changed={file}");
        build.file(file);
    }
    build.compile("planmae_torch_shims");
}
