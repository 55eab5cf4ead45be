//! The lumped-pantograph adapter for the tests, benches and examples that include this file
//! by `#[path]`; the one implementation is the crate `pantograph-lumped-coupling`.

pub use pantograph_lumped_coupling::LumpedPantograph;
