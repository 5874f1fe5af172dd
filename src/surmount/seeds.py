"""Episode seeds: evaluation and training drawn from disjoint ranges, by construction (issue 32).

An evaluation episode ``i`` resets its world with ``eval_seed + i``, a seed below
:data:`TRAINING_SEED_BASE`. Every episode an agent trains on (the impasse's meeting, exploration,
verification, search trials, RL resets) resets with a seed from :data:`TRAINING_SEEDS`, above it:
a training episode can never replay an evaluation scene (the same can placement, the same route),
whatever the run seed. Named streams (:data:`STREAMS`) are independent
:class:`numpy.random.SeedSequence` spawn keys, so two kinds of training episode of one run do not
share seeds either.
"""

from __future__ import annotations

import numpy as np

from surmount.errors import ValidationError

TRAINING_SEED_BASE = 2**30
"""Evaluation seeds lie below it, training seeds at or above it."""
TRAINING_SEEDS = range(TRAINING_SEED_BASE, 2**31 - 2**16)
"""Training seeds (the top 2^16 are left free: a prefix retry adds its attempt to a drawn seed)."""
STREAMS = ("meet", "discovery", "verification", "search", "online")
"""The named training streams (``online``: the checks of an executor learned during a deployment,
:mod:`~surmount.experiments.online`); an RL learner's resets draw with :func:`training_seed_from`."""


def training_seed(run_seed: int, stream: str, index: int) -> int:
    """The ``index``-th training seed of ``stream`` for run seed ``run_seed``."""
    if stream not in STREAMS:
        raise ValidationError(f"unknown seed stream {stream!r}; known: {', '.join(STREAMS)}")
    if run_seed < 0 or index < 0:
        raise ValidationError(f"seeds are non-negative, got run seed {run_seed}, index {index}")
    sequence = np.random.SeedSequence(run_seed, spawn_key=(STREAMS.index(stream), index))
    word = int(sequence.generate_state(1, np.uint64)[0])  # a Python int: numpy's uint64 % int is a float
    return TRAINING_SEEDS.start + word % len(TRAINING_SEEDS)


def training_seed_from(rng: np.random.Generator) -> int:
    """A training seed drawn from ``rng`` (an environment's own generator)."""
    return TRAINING_SEEDS.start + int(rng.integers(len(TRAINING_SEEDS)))


def check_evaluation_seeds(eval_seed: int, episodes: int) -> None:
    """Refuse evaluation seeds that reach into the training range."""
    if eval_seed < 0 or eval_seed + episodes > TRAINING_SEED_BASE:
        raise ValidationError(
            f"eval_seed must be in [0, {TRAINING_SEED_BASE - episodes}] for {episodes} episodes "
            f"(training seeds start at {TRAINING_SEED_BASE}), got {eval_seed}"
        )


def is_training_seed(seed: int) -> bool:
    return seed in TRAINING_SEEDS
