//! Explicit Runge–Kutta time integration (DESIGN §5).
