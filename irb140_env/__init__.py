"""irb140-env: time-optimal path motion, orbital PD+ control and a Gymnasium benchmark
for the ABB IRB 140 (axes 1-3) simulated in MuJoCo."""

__version__ = "0.1.0"
