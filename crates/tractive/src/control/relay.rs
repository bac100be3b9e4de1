//! The overload relay: trips when the main current reaches its setting.

/// Overload relay with its setting in A.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct OverloadRelay {
    pub setting_a: f64,
}

impl OverloadRelay {
    /// Event function g = |I| − I_relay: rises through zero when the relay trips.
    pub fn event_function(&self, main_current: f64) -> f64 {
        main_current - self.setting_a
    }
}
