"""Actuation commands, PID controllers and the waypoint -> control law."""

from ctxdrive_sumo.control.command import Control

__all__ = ["Control"]
