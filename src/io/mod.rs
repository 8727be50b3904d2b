//! Input and output that survive faults (docs/ranges.md): input files
//! read whole with a bound, so that an endless or enormous input is refused ([`bounded`]);
//! outputs staged beside their target and renamed into place only when complete ([`staged`]),
//! interruption by SIGINT or SIGTERM noticed between units of work ([`interrupt`]), and
//! standard output whose write errors are reported instead of panicking ([`stdout`]).

pub mod bounded;
pub mod interrupt;
pub mod staged;
pub mod stdout;
