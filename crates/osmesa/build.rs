//! Give the cdylib the soname of Mesa's library, so programs linked against Mesa's
//! `libOSMesa.so.8` load ours from `LD_LIBRARY_PATH`.
fn main() {
    println!("cargo:rustc-cdylib-link-arg=-Wl,-soname,libOSMesa.so.8");
    println!("cargo:rerun-if-changed=build.rs");
}
