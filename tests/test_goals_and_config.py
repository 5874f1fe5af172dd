import dataclasses

import numpy as np
import pytest

from surmount.config import from_dict, load_yaml
from surmount.errors import ConfigError, UnknownNameError
from surmount.goals import GoalEncoding, PredicateSpec

SPECS = (
    PredicateSpec("at(can,drop)", 0.15, True, True),
    PredicateSpec("at(can,pick)", 0.3, True, True),
    PredicateSpec("grasped(can)", 0.5, False, False),
    PredicateSpec("open(door)", 0.1, False, True),
)


@pytest.mark.parametrize("mode", ["mask", "index0"])
def test_batched_reward_matches_scalar(mode):
    enc = GoalEncoding(SPECS, mode=mode)
    rng = np.random.default_rng(0)
    values = np.stack(
        [rng.uniform(0, 0.5, 64), rng.uniform(0, 0.6, 64), rng.integers(0, 2, 64), rng.uniform(0, 1, 64)],
        axis=1,
    ).astype(np.float32)
    achieved = np.stack([enc.achieved(v) for v in values])
    desired = np.stack(
        [
            enc.goal({"at(can,drop)": bool(rng.integers(2)), "grasped(can)": bool(rng.integers(2))})
            for _ in range(64)
        ]
    )
    desired[::3] = achieved[::-3][: len(desired[::3])]  # HER-style relabelled goals
    batched = enc.compute_reward(achieved, desired, {})
    scalar = np.array([enc.compute_reward(a, d, {}) for a, d in zip(achieved, desired, strict=True)])
    assert batched.shape == (64,) and batched.dtype == np.float32
    np.testing.assert_array_equal(batched, scalar)


def test_mask_only_counts_specified_predicates():
    enc = GoalEncoding(SPECS)
    goal = enc.goal({"at(can,drop)": True})
    near = enc.achieved(np.array([0.05, 0.5, 0.0, 0.0]))
    far = enc.achieved(np.array([0.30, 0.1, 1.0, 1.0]))
    assert enc.is_success(near, goal) and not enc.is_success(far, goal)
    assert enc.describe(goal) == ["at(can,drop)"]
    assert enc.describe(enc.goal({"grasped(can)": False})) == ["not grasped(can)"]
    # a relabelled (fully specified) goal is met by the state it came from
    assert enc.is_success(far, far)


def test_index0_mode_ignores_other_predicates():
    enc = GoalEncoding(SPECS, mode="index0")
    goal = enc.goal({"at(can,drop)": True, "grasped(can)": True})
    assert enc.is_success(enc.achieved(np.array([0.05, 0.5, 0.0, 0.0])), goal)


def test_unknown_goal_predicate():
    with pytest.raises(UnknownNameError, match="did you mean 'grasped\\(can\\)'"):
        GoalEncoding(SPECS).goal({"grasped(cann)": True})


@dataclasses.dataclass(frozen=True)
class Inner:
    lr: float = 3e-4
    net: tuple[int, ...] = (256, 256)


@dataclasses.dataclass(frozen=True)
class Outer:
    name: str = "x"
    steps: int = 10
    inner: Inner = dataclasses.field(default_factory=Inner)
    maybe: str | None = None


def test_config_loader_is_strict():
    cfg = from_dict(Outer, {"steps": 5, "inner": {"lr": 1, "net": [64, 64]}})
    assert cfg.inner == Inner(1.0, (64, 64)) and cfg.steps == 5
    with pytest.raises(ConfigError, match="unknown key 'inner.lrr'; did you mean 'lr'"):
        from_dict(Outer, {"inner": {"lrr": 1}})
    with pytest.raises(ConfigError, match="steps: expected an integer, got 'ten'"):
        from_dict(Outer, {"steps": "ten"})
    with pytest.raises(ConfigError, match="expected true or false"):
        from_dict(
            type("B", (), {})
            and dataclasses.make_dataclass("B", [("flag", bool, dataclasses.field(default=False))]),
            {"flag": "yes"},
        )


def test_yaml_errors(tmp_path):
    with pytest.raises(ConfigError, match="no such config file"):
        load_yaml(tmp_path / "missing.yaml")
    bad = tmp_path / "bad.yaml"
    bad.write_text("a: [1, 2\n")
    with pytest.raises(ConfigError, match="invalid YAML"):
        load_yaml(bad)
    lst = tmp_path / "list.yaml"
    lst.write_text("- 1\n- 2\n")
    with pytest.raises(ConfigError, match="expected a mapping"):
        load_yaml(lst)
