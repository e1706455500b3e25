//! Rotor finite-element model (paper §2.1).
