"""rename_object: the same task with one object called otherwise (Pick&Place's --object)."""

import pytest

from surmount.errors import ValidationError
from surmount.planning import make_planner
from surmount.symbolic.transforms import rename_object


def test_a_renamed_constant_is_renamed_everywhere(pickplace_task):
    task = rename_object(pickplace_task, "can", "milk")
    assert "milk" in {o.name for o in task.domain.constants}
    assert "can" not in {o.name for o in task.all_objects}
    assert task.init.literals() == ["(at milk pick)", "(at_gripper gripper pick)", "(open gripper)"]
    assert task.goal.literals() == ["(at milk drop)", "(not (picked_up milk))"]
    assert [str(op) for op in make_planner().solve(task).plan][0] == "(pick milk pick gripper)"


def test_renaming_to_the_same_name_is_the_task_itself(pickplace_task):
    assert rename_object(pickplace_task, "can", "can") is pickplace_task


def test_renaming_onto_another_object_is_refused(pickplace_task):
    with pytest.raises(ValidationError, match="has an object of that name"):
        rename_object(pickplace_task, "can", "door")
