//! (bindings to be written)
