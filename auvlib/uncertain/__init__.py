"""uncertain."""
