"""Diagnostic only: TireRain without its perception noise (is the noise what stops the control?)."""

from surmount.envs.driving.novelties import TireRain, _register


@_register("TireRainQuiet", "TireRain without perception noise (diagnostic)")
class TireRainQuiet(TireRain):
    NOISE_M = 0.0
    NOISE_RAD = 0.0
