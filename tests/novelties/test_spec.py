"""The novelty spec: parsed once where it enters, carried by the configs, saved as the same text."""

import pytest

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
