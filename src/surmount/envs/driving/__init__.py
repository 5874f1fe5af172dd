"""The Driving family (issue 12): a MetaDrive town planned as a road graph (prior-work-notes §7).

- :mod:`.roadgraph`: junctions, directions, ``goforward``/``turnleft``/``turnright`` read from the
  simulator's road network, as a STRIPS domain and tasks;
- :mod:`.world`: the :class:`~surmount.world.World` over MetaDrive; :mod:`.detector` its table;
- :mod:`.executors`: scripted control executors and the per-novelty scripted oracles;
- :mod:`.novelties`: Ice, TireRain, Obstacle, Mist (composed: Obstacle+Ice, Obstacle+Mist);
- :mod:`.family`: the family seam (:func:`~.family.register`); :mod:`.runs`: episodes for a CLI;
- :mod:`.assets`: MetaDrive's offline asset stub; :mod:`.render`: top-down pictures.
"""
