"""Evaluation spread over worker processes, with the sequential evaluation's results.

Each worker builds its own :class:`~surmount.experiments.evaluator.Evaluator` from the same
:class:`EvaluationSpec` (data) once, and runs the episodes it is given; episode ``i`` is seeded
``eval_seed + i`` whichever worker runs it, and the outcomes are put back in episode order before
:meth:`Scores.of`, so the scores equal :meth:`Evaluator.evaluate`'s. The executor under evaluation
travels as a saved folder (its agent's own format), read back in each worker.
"""

from __future__ import annotations

import multiprocessing as mp
from collections.abc import Sequence
from pathlib import Path
from typing import Any

from surmount.errors import ValidationError
from surmount.experiments.evaluator import EpisodeOutcome, EvaluationSpec, Evaluator, Scores
from surmount.experiments.library import load_executor
from surmount.plugins import import_plugins, loaded_plugins

_WORKER: dict[str, Any] = {}


def _init(spec: EvaluationSpec, plugins: Sequence[Any]) -> None:
    import torch  # lazy: torch

    torch.set_num_threads(1)
    import_plugins(plugins)
    _WORKER["evaluator"] = Evaluator(spec)


def _episodes(indices: Sequence[int], executor_dir: str | None) -> list[tuple[int, EpisodeOutcome]]:
    ev: Evaluator = _WORKER["evaluator"]
    executor = load_executor(executor_dir, ev.world.task) if executor_dir else None
    return [(i, ev.episode(i, executor)) for i in indices]


class ParallelEvaluator:
    """Evaluates on ``workers`` processes (``spawn``: a clean interpreter each, torch single-threaded).

    ``plugins`` (:func:`surmount.plugins.loaded_plugins` by default) are imported in every worker
    before it builds its world, so plug-in families and novelties work there too.
    """

    def __init__(self, spec: EvaluationSpec, workers: int, plugins: Sequence[Any] | None = None):
        if workers < 2:
            raise ValidationError(f"a parallel evaluation needs at least 2 workers, got {workers}")
        self.spec, self.workers = spec, workers
        specs = tuple(loaded_plugins() if plugins is None else plugins)
        self._pool = mp.get_context("spawn").Pool(workers, initializer=_init, initargs=(spec, specs))

    def evaluate(self, executor_dir: str | Path | None, rewards: Any) -> Scores:
        """The scores of the whole agent with the executor saved in ``executor_dir`` (or none)."""
        n = self.spec.episodes
        shares = [list(range(w, n, self.workers)) for w in range(self.workers)]
        path = str(executor_dir) if executor_dir is not None else None
        parts = self._pool.starmap(_episodes, [(share, path) for share in shares if share])
        outcomes = [o for _, o in sorted((pair for part in parts for pair in part), key=lambda p: p[0])]
        return Scores.of(outcomes, rewards)

    def close(self) -> None:
        self._pool.close()
        self._pool.join()

    def __enter__(self) -> ParallelEvaluator:
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()
