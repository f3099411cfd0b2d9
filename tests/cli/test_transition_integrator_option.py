"""`tiltrotor transition --integrator exponential [--step S]` (commands/transition.py)."""

from __future__ import annotations

import json

import pytest

from tiltrotor.cli import main


def _run(argv, capsys):
    code = main(argv)
    out = capsys.readouterr()
    return code, out.out, out.err


def test_exponential_transition_reaches_the_cruise_trim(capsys):
    """The default exponential step (0.2 s) flies the UAV to the cruise trim (exit 0), the summary names it."""
    code, out, err = _run(["transition", "tiltrotor-uav", "--integrator", "exponential", "--json"], capsys)
    assert code == 0, err
    s = json.loads(out)
    assert s["converged"] and s["integrator"] == "exponential" and s["step_s"] == 0.2
    assert s["final_speed_m_s"] == pytest.approx(18.0, abs=0.01)


@pytest.mark.parametrize("step", ["0", "-0.1", "2"])
def test_bad_step_is_exit_2_naming_the_option(step, capsys):
    code, _, err = _run(["transition", "tiltrotor-uav", "--integrator", "exponential", "--step", step], capsys)
    assert code == 2 and "--step" in err, err


def test_second_order_exponential_transition_reaches_the_cruise_trim(capsys):
    """--integrator exponential2 at its default 0.5 s step flies to the cruise trim and names the method."""
    code, out, err = _run(["transition", "tiltrotor-uav", "--integrator", "exponential2", "--json"], capsys)
    assert code == 0, err
    s = json.loads(out)
    assert s["converged"] and s["integrator"] == "exponential2" and s["step_s"] == 0.5
    assert s["final_speed_m_s"] == pytest.approx(18.0, abs=0.01)
