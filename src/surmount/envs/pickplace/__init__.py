"""The RoboSuite Pick&Place Can domain: scene, detector, world, scripted executors, Gymnasium envs.

Importing this package imports no simulator; :mod:`.scene` and :mod:`.world` do.
"""
