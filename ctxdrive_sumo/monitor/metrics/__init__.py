"""Route metrics beside the Leaderboard score: success, efficiency, comfort; and their intervals.

Importing this package registers every metric.  ``METRICS`` maps a name (the routes.csv
column) to its class; :func:`build_metrics` instantiates a list of names and rejects unknown
and repeated names.  ``DEFAULT_METRICS`` is what the monitor computes for every route.
Metrics observe only: they raise no event and leave RC, IP and DS as they are.
"""

from ctxdrive_sumo.monitor.metrics.base import METRICS, Metric, MetricConfig, build_metrics, register
from ctxdrive_sumo.monitor.metrics.bootstrap import BootstrapConfig, stratified_bootstrap_ci
from ctxdrive_sumo.monitor.metrics.comfort import Comfort, ComfortSignals, ComfortWindow, savgol_derivative
from ctxdrive_sumo.monitor.metrics.efficiency import Efficiency
from ctxdrive_sumo.monitor.metrics.success import Success, route_success

DEFAULT_METRICS = (Success.name, Efficiency.name, Comfort.name)

__all__ = [
    "DEFAULT_METRICS", "METRICS", "BootstrapConfig", "Comfort", "ComfortSignals", "ComfortWindow", "Efficiency",
    "Metric", "MetricConfig", "Success", "build_metrics", "register", "route_success", "savgol_derivative",
    "stratified_bootstrap_ci",
]
