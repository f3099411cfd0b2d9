"""The conversion corridor run as a design study gives today's corridor (same trims, same power).

Reference: tiltrotor.performance.corridor.conversion_corridor on the same grid and model, the
in-memory continuation sweep the corridor command runs; the study must reproduce its trimmed
flags exactly and its powers to round-off (the same trims from the same starting points; the worker
process rounds the last bits differently from the parent with numpy 2.4: 3e-14 relative measured).
"""

import math

import pytest

from tiltrotor.analysis.trim import trim_aircraft
from tiltrotor.cli import main
from tiltrotor.models import load_aircraft
from tiltrotor.performance import conversion_corridor
from tiltrotor.study import run_study
from tiltrotor.study.corridor import corridor_result, corridor_study
from tiltrotor.sweep.store import read_rows

MASTS, OFFSETS = (0.0, 30.0, 60.0, 90.0), (0.0, 20.0, 40.0)


def test_corridor_study_equals_the_in_memory_corridor(tmp_path):
    aircraft = load_aircraft("coaxial-tiltrotor")
    today = conversion_corridor(aircraft, trim_aircraft, mast_angles_deg=MASTS, speed_offsets=OFFSETS)
    study = corridor_study("coaxial-tiltrotor", mast_angles_deg=MASTS, speed_offsets=OFFSETS)
    assert len(study.lines()) == len(MASTS)
    res = run_study(study, tmp_path, engine="processes", workers=2)
    again = corridor_result(read_rows(res.path), today.power_available)
    assert len(again.points) == len(today.points) == 12
    for a, b in zip(again.points, today.points):
        assert (a.mast_angle, a.speed, a.trimmed, a.over_power) == (b.mast_angle, b.speed, b.trimmed, b.over_power)
        assert a.power == pytest.approx(b.power, rel=1e-12) or (math.isnan(a.power) and math.isnan(b.power))
    assert again.summary() == today.summary()


def test_corridor_command_as_a_study(tmp_path, capsys):
    out = tmp_path / "c"
    args = ["corridor", "coaxial-tiltrotor", "--mast-angles-deg", "0:90:90", "--speed-offsets", "0:20:20",
            "--no-progress", "--as-study", "--out", str(out)]
    assert main(args) == 0
    text = capsys.readouterr().out
    assert "4 points, 4 trimmed" in text and (out / "results.parquet").exists() and (out / "corridor.csv").exists()
    assert main([*args, "--resume"]) == 0 and "4 points" in capsys.readouterr().out
