"""tractive.contact.point against `tractive contact point --json`: the same fields and values."""

import json

import pytest

import tractive

CASES = [
    ({"y_mm": 3.0, "load_kn": 98}, ["--y-mm", "3", "--load-kn", "98"]),
    (
        {"y_mm": -2.5, "yaw_mrad": 1.5, "load_kn": (90, 105), "creep": "fastsim", "mu": 0.35},
        ["--y-mm", "-2.5", "--yaw-mrad", "1.5", "--load-kn", "90,105", "--creep", "fastsim",
         "--mu", "0.35"],
    ),
    ({"penetration_mm": 0.05, "speed_kmh": 80}, ["--penetration-mm", "0.05", "--speed-kmh", "80"]),
    ({"normal": "semi-hertzian", "normal_load_kn": 10}, ["--normal", "semi-hertzian",
                                                         "--normal-load-kn", "10"]),
]


@pytest.mark.parametrize("kwargs, args", CASES)
def test_a_contact_point_gives_the_fields_of_the_command_line_json(cli, kwargs, args):
    expected = json.loads(cli("contact", "point", "--json", *args).stdout)
    assert tractive.contact.point(**kwargs) == expected


@pytest.mark.parametrize(
    "kwargs, message",
    [
        ({"load_kn": 600}, "load_kn: wheel load must be in"),
        ({"yaw_mrad": 150}, "yaw_mrad:"),
        ({"creep": "magic"}, "creep: must be one of polach-dry"),
        ({"normal": "elliptic"}, "normal: must be hertz or semi-hertzian"),
        ({"penetration_mm": 0.1, "vertical_mm": 0.0, "roll_mrad": 0.0}, "give one of"),
        ({"y_mm": float("nan")}, "y_mm: must be a finite number, got NaN"),
        ({"y_mm": 60.0}, "y_mm 60, yaw_mrad 0:"),
    ],
)
def test_a_bad_contact_state_raises_a_contact_error_naming_the_argument(kwargs, message):
    with pytest.raises(tractive.ContactError) as raised:
        tractive.contact.point(**kwargs)
    assert message in str(raised.value)
