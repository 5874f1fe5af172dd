"""Surmount: break task impasses quickly.

A robot solves tasks by symbolic planning and acts through executors attached to plan operators;
when a novelty breaks an operator, Surmount detects the impasse and learns its way out.

Importing the package registers the Gymnasium environments (``surmount/...``); it imports no
simulator and no torch until an environment or a learner is built.
"""

from surmount.envs import register_envs

__version__ = "0.1.0"

register_envs()

__all__ = ["__version__", "register_envs"]
