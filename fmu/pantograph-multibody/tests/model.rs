//! Integration tests of the multibody pantograph physics (one binary, one module per check).

mod model_tests;
