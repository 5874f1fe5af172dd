"""Progress of a training run: a tqdm bar on the terminal and ``progress.json`` for sweeps.

``surmount sweep`` prints the progress of its running runs from their ``progress.json`` (steps,
cap, training steps per second, last evaluated success); the bar shows the same.
"""

from __future__ import annotations

import time
from collections.abc import Callable
from pathlib import Path
from typing import Any

from tqdm import tqdm

from surmount.io import atomic_write_json

BAR_EVERY_STEPS = 50
"""How often (training steps) the bar is updated."""


class Progress:
    """Reports training progress; see the module docstring.

    ``every_steps`` is how often (training steps) ``progress.json`` is rewritten.
    """

    def __init__(
        self,
        path: str | Path,
        total_steps: int,
        desc: str,
        *,
        every_steps: int,
        bar: bool = True,
        initial_steps: int = 0,
    ):
        self.path = Path(path)
        self.total_steps = total_steps
        self.every_steps = every_steps
        self.last_success: float | None = None
        self._bar = _bar(total_steps, initial_steps, desc) if bar else None

    def evaluated(self, success_rate: float) -> None:
        """An evaluation finished with ``success_rate``."""
        self.last_success = success_rate

    def show_evaluation(self) -> None:
        """Show the last evaluated success on the bar."""
        if self._bar is not None:
            self._bar.set_postfix_str(f"eval success={self._last():.2f}")

    def callback(self, start_steps: int = 0) -> Callable[[int, dict[str, float]], bool]:
        """A step callback for one training slice from ``start_steps`` (the agents'
        ``StepCallback``); never stops. It reads the steps it is given, so an agent that calls it
        once an episode (the unified agent) moves the bar as one that calls it every step."""
        t0 = time.perf_counter()
        shown = written = start_steps

        def on_step(steps: int, metrics: dict[str, float]) -> bool:
            nonlocal shown, written
            if steps - shown >= BAR_EVERY_STEPS:
                shown = steps
                sps = (steps - start_steps) / max(time.perf_counter() - t0, 1e-9)
                self._update(steps, sps)
                if steps - written >= self.every_steps:
                    written = steps
                    self._write(steps, sps)
            return True

        return on_step

    def close(self) -> None:
        if self._bar is not None:
            self._bar.close()

    def _update(self, steps: int, sps: float) -> None:
        if self._bar is not None:
            self._bar.update(steps - self._bar.n)
            self._bar.set_postfix_str(f"steps/s={sps:.0f} eval success={self._last():.2f}")

    def _write(self, steps: int, sps: float) -> None:
        progress = {"steps": steps, "max_steps": self.total_steps, "steps_per_s": round(sps, 1)}
        atomic_write_json(self.path, {**progress, "last_success": self.last_success})

    def _last(self) -> float:
        return self.last_success if self.last_success is not None else float("nan")


def _bar(total: int, initial: int, desc: str) -> Any:
    return tqdm(total=total, initial=initial, unit="step", desc=desc, dynamic_ncols=True, smoothing=0.05)
