"""The set-up's MetaDrive asset stub (measured-dependencies §3): without it MetaDrive tries to
download its assets at the first start, which cannot work offline."""

from __future__ import annotations

from surmount.envs.driving import assets


def test_asset_stub_is_installed():
    assert assets.assets_present(), (
        f"MetaDrive assets missing in {assets.asset_dir()}: run `python -m surmount.envs.driving.assets`"
    )


def test_write_stub_is_idempotent():
    root = assets.write_stub()
    assert (root / "version.txt").read_text().strip() == assets.METADRIVE_VERSION
    assert assets.write_stub() == root and assets.assets_present()
