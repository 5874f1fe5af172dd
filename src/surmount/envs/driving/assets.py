"""MetaDrive's asset stub: what lets its state-only mode start without the internet.

MetaDrive 0.4.3 downloads ``assets.zip`` from a GitHub release the first time an engine starts
(``BaseEngine.try_pull_asset``), which fails offline. Its headless, state-observation mode needs
none of those files except a version marker and one texture path that the terrain checks for, so
the set-up writes these two files into the installed package (measured-dependencies §3):
    python -m surmount.envs.driving.assets

Rendering with MetaDrive's own 3-D or top-down renderers would need the real assets; Surmount's
pictures are drawn with matplotlib from the road network instead (:mod:`.render`).
"""

from __future__ import annotations

import importlib.util
from pathlib import Path

from surmount.errors import MissingDependencyError, SurmountError

METADRIVE_VERSION = "0.4.3"
STUB_FILES = ("version.txt", "textures/grass1/GroundGrassGreen002_COL_1K.jpg")


class MissingAssetsError(SurmountError, RuntimeError):
    """MetaDrive's assets (or Surmount's stub of them) are not installed."""


def asset_dir() -> Path:
    """``site-packages/metadrive/assets`` (raises if MetaDrive is not installed). MetaDrive is
    found, not imported: importing it imports PyOpenGL, whose platform :mod:`.sim` chooses first."""
    spec = importlib.util.find_spec("metadrive")
    if spec is None or spec.origin is None:
        raise MissingDependencyError("the driving family (MetaDrive)", "driving")
    return Path(spec.origin).parent / "assets"


def assets_present() -> bool:
    """True when MetaDrive will start without downloading (the stub or the real assets)."""
    root = asset_dir()
    version = root / "version.txt"
    return (
        version.is_file()
        and version.read_text().strip() == METADRIVE_VERSION
        and all((root / f).exists() for f in STUB_FILES)
    )


def write_stub() -> Path:
    """Write the stub (idempotent; real assets are left alone). Returns the asset folder."""
    root = asset_dir()
    if assets_present():
        return root
    (root / "textures" / "grass1").mkdir(parents=True, exist_ok=True)
    (root / "version.txt").write_text(METADRIVE_VERSION)
    (root / STUB_FILES[1]).touch()
    return root


def require_assets() -> None:
    """Raise :class:`MissingAssetsError` naming the set-up step instead of letting MetaDrive
    hang on a download."""
    if not assets_present():
        raise MissingAssetsError(
            f"MetaDrive's assets are missing in {asset_dir()} and cannot be downloaded here; "
            "run `python -m surmount.envs.driving.assets` (scripts/setup.sh does) to write the stub"
        )


if __name__ == "__main__":
    print(f"MetaDrive asset stub in {write_stub()}")
