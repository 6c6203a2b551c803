"""Engine components (section 4): each maps an inflow state to an outflow state."""
