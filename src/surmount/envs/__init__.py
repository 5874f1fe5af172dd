"""Environments. Registration is cheap: entry points are strings, nothing heavy is imported."""


def register_envs() -> None:
    """Register the ``surmount/...`` Gymnasium environments (idempotent)."""
