//! Shared helpers for the gallery examples.
