fn main() -> std::process::ExitCode {
    glimmer_cli::cli::main()
}
