//! Traction circuit: magnetisation, motor groupings (paper eq. 2.1–2.6).
