"""Quiet robosuite's start-up: five warnings at every import that say nothing about this project.

robosuite warns, when it is imported, that there is no private macro file (three lines), that
``robosuite_models`` is missing and that mink's whole-body IK is missing (GR1 only); none of them
applies to the arms used here. A filter on robosuite's logger, installed before robosuite is first
imported (importing this module does it; it imports no simulator), drops exactly those lines and
lets every other warning through. robosuite sets its logger's level when it is imported, but not
its filters, so the filter survives the import.
"""

from __future__ import annotations

import logging

LOGGER = "robosuite_logs"
STARTUP_NOISE = (
    "No private macro file found",
    "It is recommended to use a private macro file",
    "To setup, run: python",
    "Could not import robosuite_models",
    "Could not load the mink-based whole-body IK",
)


class StartupNoiseFilter(logging.Filter):
    """Drops robosuite's five start-up warnings (and nothing else)."""

    def filter(self, record: logging.LogRecord) -> bool:
        return not str(record.msg).startswith(STARTUP_NOISE)


def quiet_robosuite_startup() -> None:
    """Install the filter on robosuite's logger (idempotent)."""
    logger = logging.getLogger(LOGGER)
    if not any(isinstance(f, StartupNoiseFilter) for f in logger.filters):
        logger.addFilter(StartupNoiseFilter())


quiet_robosuite_startup()
