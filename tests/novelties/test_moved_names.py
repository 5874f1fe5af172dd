"""The helper classes that moved to ``surmount.envs.pickplace.novelties`` still import from
``surmount.novelties`` (a plug-in written for the previous version), with a DeprecationWarning."""

import subprocess
import sys

import pytest

import surmount.novelties
from surmount.envs.pickplace import novelties as pickplace


@pytest.mark.parametrize("name", ["LayoutNovelty", "MJCFNovelty"])
def test_the_old_name_is_the_new_class_with_a_deprecation_warning(monkeypatch, name):
    monkeypatch.delitem(vars(surmount.novelties), name, raising=False)  # not yet resolved
    with pytest.warns(DeprecationWarning, match=f"surmount.novelties.{name} has moved: import it from "):
        exec(f"from surmount.novelties import {name} as old", scope := {})
    assert scope["old"] is getattr(pickplace, name)


def test_other_names_are_still_missing():
    with pytest.raises(AttributeError, match="has no attribute 'NoveltySchedul'"):
        surmount.novelties.NoveltySchedul  # noqa: B018
    with pytest.raises(ImportError):
        exec("from surmount.novelties import NoSuchHelper", {})


def test_a_fresh_interpreter_imports_the_old_names_first_without_a_cycle():
    code = (
        "import warnings; warnings.simplefilter('error', DeprecationWarning)\n"
        "try:\n    from surmount.novelties import LayoutNovelty\nexcept DeprecationWarning as w:\n"
        "    print(w)\n"
        "warnings.simplefilter('ignore', DeprecationWarning)\n"
        "from surmount.novelties import LayoutNovelty, MJCFNovelty\n"
        "print(LayoutNovelty.__module__, MJCFNovelty.__module__)\n"
    )
    r = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=120)
    assert r.returncode == 0, r.stderr
    lines = r.stdout.splitlines()
    assert lines[0].startswith("surmount.novelties.LayoutNovelty has moved")
    assert lines[1] == "surmount.envs.pickplace.novelties surmount.envs.pickplace.novelties"
