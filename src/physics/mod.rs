//! Retainer ball bearing, rotor–ring contact, friction and aerodynamic torque (paper §2.2–2.4).
