//! (skeleton; being written)
