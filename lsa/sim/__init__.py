"""Simulation: worlds, one trial, simulated participants, the batched engine and sweeps."""
