//! ANCF element kernels (being written).
