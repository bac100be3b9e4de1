"""Bad input from Python raises the library's typed errors, naming the scenario path."""

import math

import pytest

import tractive


@pytest.mark.parametrize(
    "path, value, named, rule, shown",
    [
        ("train.mass_tt", 400, "train.mass_tt", "unknown field `mass_tt`", ""),
        ("nosuch.key", 1, "nosuch", "unknown field `nosuch`", ""),
        ("train.mass_t", "heavy", "train.mass_t", 'invalid type: string "heavy"', ""),
        ("train.mass_t", math.nan, "train.mass_t", "must be a finite number", "NaN"),
        ("train.mass_t", -5, "train.mass_t", "must be >= 0", "-5"),
        ("train.mass_t", None, "train.mass_t", "a value must be a number", "None (NoneType)"),
        ("train.coaches", 2**70, "train.coaches", "an integer must fit 64 bits", "(int)"),
    ],
)
def test_a_bad_value_raises_a_scenario_error_with_path_rule_and_value(
    path, value, named, rule, shown
):
    sc = tractive.Scenario.default()
    before = sc.to_toml()
    with pytest.raises(tractive.ScenarioError) as raised:
        sc.set(path, value)
    error = raised.value
    assert isinstance(error, tractive.TractiveError)
    assert error.path == named
    assert rule in error.rule
    assert shown in error.value
    assert str(error).startswith(named)
    assert error.issues[0] == (error.path, error.rule, error.value)
    assert sc.to_toml() == before, "a refused value leaves the scenario as it was"


def test_every_broken_rule_of_a_scenario_text_is_listed():
    text = "[train]\nmass_t = -1\n[drive]\ngear_ratio = 0\n"
    with pytest.raises(tractive.ScenarioError) as raised:
        tractive.Scenario.from_toml(text)
    paths = [issue[0] for issue in raised.value.issues]
    assert "train.mass_t" in paths and "drive.gear_ratio" in paths


def test_text_that_is_not_toml_and_a_missing_file_are_refused():
    with pytest.raises(tractive.ScenarioError, match="not valid TOML"):
        tractive.Scenario.from_toml("[train\nmass_t = 1\n")
    with pytest.raises(OSError, match="cannot read scenario file nowhere.toml"):
        tractive.Scenario.from_toml("nowhere.toml")


def test_a_bad_study_raises_a_study_error_naming_the_place(tmp_path):
    study = tmp_path / "study.toml"
    study.write_text('[[vary]]\npath = "drive.gear_ratio"\nfrom = 3\nto = 4\nsteps = 1\n')
    with pytest.raises(tractive.StudyError) as raised:
        tractive.sweep(study)
    assert raised.value.issues[0][0] == "vary[0].steps"
    assert "must be at least 2" in raised.value.issues[0][1]
