"""The novelty spec: parsed once where it enters, carried by the configs, saved as the same text."""

import pytest

from surmount.config import from_dict, to_dict
from surmount.envs import DEFAULT_FAMILY
from surmount.errors import ConfigError, UnknownNameError, ValidationError
from surmount.novelties import NoveltySpec, make_novelties


def test_parse_gives_the_canonical_names_in_order_and_str_round_trips():
    spec = NoveltySpec.parse(" obstacle + LIGHTOFF", "PickPlaceCan")
    assert spec.names == ("Obstacle", "Lightoff")
    assert str(spec) == "Obstacle+Lightoff"
    assert NoveltySpec.parse(str(spec), "PickPlaceCan") == spec
    assert spec.patterns == frozenset({"Obstacle", "Lightoff"})
    assert NoveltySpec.parse("Lightoff+Obstacle", "PickPlaceCan") != spec  # the order they apply in


def test_the_empty_spec_is_no_novelty():
    none = NoveltySpec()
    assert not none and str(none) == "" and none.to_config() is None
    assert NoveltySpec.coerce(None, "PickPlaceCan") == none
    assert make_novelties(none, seed=0, family="PickPlaceCan") == []


def test_an_unknown_name_is_one_line_with_a_suggestion_and_the_accepted_names():
    with pytest.raises(UnknownNameError) as e:
        NoveltySpec.parse("Door+Dor", "PickPlaceCan")
    message = str(e.value)
    assert "\n" not in message and "did you mean 'Door'" in message
    assert all(n in message for n in ("Hole", "Elevated", "Obstacle", "Door", "Lightoff"))


@pytest.mark.parametrize("text", ["", " ", "Door+", "Door+door"])
def test_a_malformed_spec_is_refused(text):
    with pytest.raises(ValidationError):
        NoveltySpec.parse(text, "PickPlaceCan")


def test_a_spec_built_directly_is_still_well_formed():
    with pytest.raises(ValidationError, match="twice"):
        NoveltySpec(("Door", "door"))
    with pytest.raises(ValidationError):
        NoveltySpec(("Door+Hole",))
    with pytest.raises(ConfigError, match="novelty"):
        NoveltySpec.coerce(3, "PickPlaceCan")


def test_configs_parse_it_once_and_save_the_same_text():
    from surmount.cli.run import RunConfig
    from surmount.experiments.harness import AdaptConfig, run_dir_name
    from surmount.experiments.sweep import SweepConfig

    cfg = from_dict(AdaptConfig, {"novelty": "elevated+lightoff", "agent": "sac"})
    assert cfg.novelty == NoveltySpec(("Elevated", "Lightoff")) and cfg.env == DEFAULT_FAMILY
    assert to_dict(cfg)["novelty"] == "Elevated+Lightoff"
    assert from_dict(AdaptConfig, to_dict(cfg)) == cfg
    assert run_dir_name(cfg) == "sac__Elevated-Lightoff__seed0"
    assert to_dict(RunConfig())["novelty"] is None  # config.yaml keeps writing null for none
    assert from_dict(RunConfig, {"novelty": None}).novelty == NoveltySpec()
    assert to_dict(SweepConfig(novelties=("Door", "Obstacle+Lightoff")))["novelties"] == [
        "Door",
        "Obstacle+Lightoff",
    ]


def test_a_config_names_an_unknown_family_before_the_novelty():
    from surmount.experiments.harness import AdaptConfig

    with pytest.raises(UnknownNameError, match="unknown environment 'PickPlace'"):
        AdaptConfig(env="PickPlace", novelty="Door")
    with pytest.raises(UnknownNameError, match="Driving novelty 'Door'"):
        AdaptConfig(env="Driving", novelty="Door")


def test_a_default_spec_of_another_family_is_refused_when_the_config_is_made():
    from surmount.experiments.sweep import SweepConfig

    with pytest.raises(UnknownNameError, match="Driving novelty 'Door'"):
        SweepConfig(env="Driving")  # the default grid is Pick&Place's Door
    assert str(SweepConfig(env="Driving", novelties=("Obstacle+Ice",)).runs()[0].novelty) == "Obstacle+Ice"
