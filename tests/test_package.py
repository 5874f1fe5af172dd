"""The package's own names: ``surmount.__all__`` (README, "Python API") and what importing it costs."""

import subprocess
import sys

import surmount


def test_every_name_of_all_resolves():
    for name in surmount.__all__:
        assert getattr(surmount, name) is not None, name
    assert {"PlanningAgent", "family", "make_planner", "apply_novelties", "Impasse"} <= set(surmount.__all__)


def test_import_surmount_and_its_names_import_no_torch_until_a_learner_is_asked_for():
    """``import surmount`` (and ``surmount --help``) stays free of torch; the learners' names import
    it on first use, through the module's ``__getattr__``."""
    code = (
        "import sys, surmount\n"
        "from surmount import PlanningAgent, apply_novelties, family, make_planner\n"
        "print('torch' in sys.modules)\n"
        "from surmount import register_agent\n"
        "print('torch' in sys.modules)\n"
        "try:\n    surmount.no_such_name\nexcept AttributeError as e:\n    print(e)\n"
    )
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True).stdout
    assert out.splitlines() == ["False", "True", "module 'surmount' has no attribute 'no_such_name'"]
