"""Agents: the plug-in API, the privileged expert, and the ``--agent`` loader."""

from ctxdrive_sumo.agents.api import Agent, AgentRoute, Observation
from ctxdrive_sumo.control import Control

__all__ = ["Agent", "AgentRoute", "Control", "Observation"]
