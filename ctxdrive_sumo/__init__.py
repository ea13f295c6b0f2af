"""ctxdrive-sumo: CARLA-Leaderboard-style closed-loop evaluation of driving agents on SUMO."""

__version__ = "0.1.0"
