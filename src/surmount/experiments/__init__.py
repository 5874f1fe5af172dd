"""The experiment harness: adaptation runs, agents as plug-ins, sweeps, tables and plots.

It depends on everything; nothing depends on it.
"""
