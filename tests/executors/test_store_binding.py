"""A repair learned for one object carried to a task of another (issue 36, item 3): the saved
executor's I is read relative to the new task's object of the same type."""

import dataclasses
import json

import pytest

from surmount.envs.family import family
from surmount.envs.pickplace.world import base_task
from surmount.errors import ValidationError
from surmount.executors.store import bind_objects, load_executor, record_task_objects, save_executor
from surmount.symbolic import Conjunction


def _repair(task):
    fam = family("PickPlaceCan")
    x = fam.parametrised["move"].make("move/unified", {"transport_z": 1.25})
    i = Conjunction(frozenset({task.atom("at", "can", "pick"), task.atom("locked", "door")}))
    meta = {"type": "parametrised", "params": {"transport_z": 1.25}}
    return dataclasses.replace(x, initiation=i, novelty_pattern=frozenset({"Door"}), meta=meta)


def test_a_can_repair_loads_for_the_milk_with_its_initiation_bound(tmp_path):
    can, milk = base_task("can"), base_task("milk")
    save_executor(_repair(can), tmp_path / "x")
    record_task_objects(tmp_path / "x", can)
    assert json.loads((tmp_path / "x" / "executor.json").read_text())["task_objects"]["can"] == "object"
    x = load_executor(tmp_path / "x", milk, family("PickPlaceCan"))
    assert sorted(x.initiation.literals()) == ["(at milk pick)", "(locked door)"]
    assert x.meta["bound"] == {"can": "milk"}
    assert x.meta["params"]["transport_z"] == 1.25
    # in its own task nothing is bound
    same = load_executor(tmp_path / "x", can, family("PickPlaceCan"))
    assert sorted(same.initiation.literals()) == ["(at can pick)", "(locked door)"] and "bound" not in same.meta


def test_binding_needs_exactly_one_new_object_of_the_type():
    milk = base_task("milk")
    assert bind_objects({"can": "object", "door": "object", "pick": "location"}, milk) == {"can": "milk"}
    # an executor learned with two objects the task lacks has no one partner for either
    with pytest.raises(ValidationError, match=r"learned with object 'can' \(object\).*it has none"):
        bind_objects({"bread": "object", "can": "object", "door": "object"}, milk)
    with pytest.raises(ValidationError, match="learned with object 'robot' \\(arm\\)"):
        bind_objects({"robot": "arm"}, milk)


def test_repairs_of_several_runs_share_a_library_with_the_one_being_learned(tmp_path):
    """Every unified repair of move is saved as ``move/unified``: a sequence's library holds the
    earlier phases' under the name of their run, beside the run's own."""
    from surmount.experiments.library import PriorExecutors

    can = base_task("can")
    for run in ("01_Hole", "02_Elevated"):
        save_executor(_repair(can), tmp_path / run / "executor")
    priors = PriorExecutors.load([tmp_path / "01_Hole" / "executor", tmp_path / "02_Elevated" / "executor"], can)
    assert [x.name for x in priors.executors] == ["move/unified@01_Hole", "move/unified@02_Elevated"]
    library = priors.library(family("PickPlaceCan").make_library, _repair(can))
    assert [x.name for x in library.executors("move")][-3:] == [
        "move/unified@01_Hole",
        "move/unified@02_Elevated",
        "move/unified",
    ]
