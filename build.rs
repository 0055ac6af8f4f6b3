//! Pin the embedded interpreter: link and rpath the libpython of the `python3`
//! this crate was built against, so the binary never picks up Debian's libpython
//! at run time.
fn main() {
    pyo3_build_config::use_pyo3_cfgs();
    let config = pyo3_build_config::get();
    if let Some(lib_dir) = config.lib_dir() {
        println!("cargo:rustc-link-arg=-Wl,-rpath,{lib_dir}");
        println!("cargo:rustc-env=HARNESSVLN_PYTHON_LIBDIR={lib_dir}");
    }
    if let Some(exe) = config.executable() {
        println!("cargo:rustc-env=HARNESSVLN_PYTHON_EXE={exe}");
    }
    println!("cargo:rerun-if-env-changed=PYO3_PYTHON");
}
