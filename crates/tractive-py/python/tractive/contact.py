"""The wheel–rail contact tools: ``tractive contact`` from Python."""

from __future__ import annotations

import json
from typing import Any, Dict, Optional, Tuple, Union

from . import _native

Loads = Union[float, Tuple[float, float]]


def point(
    *,
    y_mm: float = 0.0,
    yaw_mrad: float = 0.0,
    load_kn: Loads = 98.0,
    normal_load_kn: Optional[Loads] = None,
    penetration_mm: Optional[float] = None,
    vertical_mm: Optional[float] = None,
    roll_mrad: Optional[float] = None,
    speed_kmh: float = 50.0,
    omega_rad_s: Optional[float] = None,
    lateral_velocity_m_s: float = 0.0,
    regularisation_speed_m_s: float = 0.1,
    creep: str = "polach-dry",
    mu: Optional[float] = None,
    normal: str = "hertz",
    strips: int = 100,
) -> Dict[str, Any]:
    """Every contact patch of one wheelset state on the built-in S1002 wheel and UIC60 rail at
    1:40, as ``tractive contact point --json`` prints it: the same fields (SI units, named in
    the field: ``wheelset``, ``support``, ``model``, ``left``, ``right``, ``semi_hertzian``
    with ``normal="semi-hertzian"``, ``total_force_n``), from the same options as keyword
    arguments (``tractive contact point --help`` explains each). ``load_kn`` and
    ``normal_load_kn`` take one load for both wheels or ``(left, right)``; give at most one of
    ``normal_load_kn``, ``penetration_mm``, or ``vertical_mm`` with ``roll_mrad`` instead of
    ``load_kn``. ``creep`` is one of polach-dry, polach-wet, polach-wet-fit, kalker, fastsim.
    A value out of range raises :class:`tractive.ContactError` naming the argument.
    """
    return json.loads(
        _native.contact_point(
            y_mm=y_mm,
            yaw_mrad=yaw_mrad,
            load_kn=load_kn,
            normal_load_kn=normal_load_kn,
            penetration_mm=penetration_mm,
            vertical_mm=vertical_mm,
            roll_mrad=roll_mrad,
            speed_kmh=speed_kmh,
            omega_rad_s=omega_rad_s,
            lateral_velocity_m_s=lateral_velocity_m_s,
            regularisation_speed_m_s=regularisation_speed_m_s,
            creep=creep,
            mu=mu,
            normal=normal,
            strips=strips,
        )
    )
