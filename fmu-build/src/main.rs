fn main() { println!("fmu-build: packaging arrives with the FMU issue"); }
