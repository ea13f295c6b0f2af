"""The expert with the BEV and the three RGB cameras rendered every tick (it does not read them):
the "all sensors on" load of the ``--workers`` benchmark.

    sumo-eval scenarios/town05_long.sumocfg --agent bench/sensor_expert.py:SensorExpert
"""

from ctxdrive_sumo.agents.expert import ExpertAgent


class SensorExpert(ExpertAgent):
    def sensors(self) -> list[str]:
        return ["bev", "rgb_left", "rgb_front", "rgb_right"]
