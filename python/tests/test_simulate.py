"""The struck chain: the command line's fields, the paper's numbers, and the exact wave."""

import math

import numpy as np
import pytest

import solitary
from conftest import run_cli


@pytest.fixture(scope="module")
def paper_run():
    return solitary.simulate()


def test_the_command_lines_fields():
    cli = run_cli("simulate", "--balls", "30", "--snapshot", "12", "--profile-ball", "15",
                  "--format", "json")
    run = solitary.simulate(30, snapshot=12.0, profile_ball=15)
    assert set(run) == set(cli)
    for key, value in cli.items():
        if key == "seconds":
            continue
        got = run[key]
        if key in ("peak_times", "peak_velocities"):
            value = [math.nan if x is None else x for x in value]
        if isinstance(value, dict):
            assert set(got) == set(value), key
            for k, x in value.items():
                np.testing.assert_allclose(got[k], x, rtol=1e-13, err_msg=f"{key}.{k}")
        else:
            np.testing.assert_allclose(got, value, rtol=1e-13, err_msg=key)
    assert isinstance(run["final_velocities"], np.ndarray)
    assert isinstance(run["snapshot"]["velocities"], np.ndarray)


def test_the_papers_run(paper_run):
    v = paper_run["final_velocities"]
    assert v.shape == (100,)
    # Sec. III: ball 1 rebounds at about -0.071, ball 2 at -0.030, ball 99 and 100 leave with
    # about 0.149 and 0.986.
    assert v[0] == pytest.approx(-0.071, abs=5e-4)
    assert v[1] == pytest.approx(-0.030, abs=5e-4)
    assert v[98] == pytest.approx(0.149, abs=5e-4)
    assert v[99] == pytest.approx(0.986, abs=5e-4)
    # Energy and momentum: (sum v^2/2 - 1/2)/(1/2) and sum v - 1, computed here.
    assert abs((v**2).sum() - 1) < 1e-12
    assert abs(v.sum() - 1) < 1e-13
    assert abs(paper_run["energy_error"]) < 1e-12
    times = paper_run["peak_times"]
    assert math.isnan(times[0]) and math.isnan(times[-1]) and not np.isnan(times[1:-1]).any()


def test_the_steady_wave_is_the_exact_wave(paper_run):
    # Scaled to the measured delay, the exact wave's peak is what the balls in the middle reach.
    delay = paper_run["delay"]
    assert paper_run["delay_spread"] < 1e-6 and paper_run["delay_steady"] is True
    peak = solitary.wave(1.5, delay=delay).peak_velocity
    middle = paper_run["peak_velocities"][40:60]
    np.testing.assert_allclose(middle, peak, rtol=1e-6)


def test_a_launched_wave_as_the_command_line():
    cli = run_cli("simulate", "--balls", "60", "--init", "wave", "--striker", "0.5", "--format", "json")
    run = solitary.simulate(60, init="wave", striker=0.5)
    assert set(run) == set(cli)
    np.testing.assert_allclose(run["final_velocities"], cli["final_velocities"], rtol=1e-13)
    assert run["final_time"] == pytest.approx(cli["final_time"], rel=1e-13)
    # Launched with the exact wave, the steady part peaks at the requested velocity.
    np.testing.assert_allclose(run["peak_velocities"][25:35], 0.5, rtol=1e-6)
    launched = run["launched"]
    assert set(launched) == set(cli["launched"])
    assert launched.pop("unchanged") is cli["launched"].pop("unchanged") is True
    assert launched == pytest.approx(cli["launched"], rel=1e-12, abs=1e-15)
    assert launched["crest_at"] == pytest.approx(50.0) and launched["peak"] == 0.5
    assert launched["shape_change"] < 1e-11 and abs(launched["delay_change"]) < 1e-11


def test_a_heavier_striker():
    # Two balls: whatever the contact law, the outcome is the elastic collision,
    # v1 = (m1 - m2)/(m1 + m2), v2 = 2 m1/(m1 + m2) for m1 = 2, m2 = 1.
    run = solitary.simulate(2, striker_mass=2.0)
    np.testing.assert_allclose(run["final_velocities"], [1 / 3, 4 / 3], rtol=1e-12)
    assert run["setup"]["masses"].tolist() == [2.0, 1.0]
    assert run["setup"]["start"] == {"kind": "strikers", "strikers": [{"ball": 1, "velocity": 1.0}]}


def test_a_long_run_between_walls_reaches_its_end_time():
    run = solitary.simulate(10, wall="both", until=3000.0)
    assert run["final_time"] == 3000.0
    assert run["stats"]["steps"] + run["stats"]["rejected"] > 200_000
    assert abs(run["energy_error"]) < 1e-9


def test_a_wall_reflects_the_wave():
    run = solitary.simulate(masses=[1.0, 2.0] * 10, wall="right", until=60.0)
    assert run["setup"]["right"] == {"kind": "wall", "stiffness": 1.0, "exponent": 1.5}
    v, m = run["final_velocities"], run["setup"]["masses"]
    # Energy is conserved (kinetic and elastic, over every step); the wall has turned the
    # momentum around.
    assert run["max_energy_drift"] < 1e-10
    assert (m * v).sum() < 0


def test_velocities_given_ball_by_ball_have_no_striker_velocity():
    run = solitary.simulate(velocities=[1.0, 0.0, 0.0, 0.0, -1.0])
    assert run["balls"] == 5 and run["striker_velocity"] is None
    assert solitary.simulate(5)["striker_velocity"] == 1.0


def test_a_run_to_an_end_time_reports_its_time():
    calls = []
    solitary.simulate(10, wall="both", until=3000.0,
                      progress=lambda label, done, total: calls.append((label, done, total)))
    assert all("to t = 3000" in label and total == 1000 for label, _, total in calls)
    done = [d for _, d, _ in calls]
    assert done == sorted(done) and done[-1] == 1000
    assert any(0 < d < 1000 for d in done), done


def test_a_wave_still_forming_has_no_steady_delay():
    run = solitary.simulate(10)
    assert run["delay_steady"] is False and run["delay_spread"] > 1e-3


def test_a_series_is_the_command_lines_csv_as_arrays(tmp_path):
    csv = tmp_path / "s.csv"
    run_cli("simulate", "--balls", "12", "--series", "1,6,12", "--series-out", str(csv),
            "--format", "json")
    rows = np.loadtxt(csv, delimiter=",", skiprows=1, ndmin=2)
    s = solitary.simulate(12, series=[1, 6, 12])["series"]
    assert s["balls"] == [1, 6, 12]
    assert s["velocities"].shape == s["positions"].shape == (3, len(rows))
    np.testing.assert_array_equal(s["times"], rows[:, 0])
    assert np.all(s["times"] == 0.5 * np.arange(len(rows)))
    np.testing.assert_array_equal(s["energy"], rows[:, 1])
    np.testing.assert_array_equal(s["momentum"], rows[:, 2])
    for b in range(3):
        columns = rows[:, 3 + 4 * b: 7 + 4 * b].T
        for name, column in zip(("velocities", "positions", "forces_behind", "forces_ahead"), columns):
            np.testing.assert_array_equal(s[name][b], column, err_msg=f"{name} {b}")


def test_a_series_follows_the_motion():
    snapshot = 7.25
    run = solitary.simulate(12, snapshot=snapshot, series=[1, 6, 7, 12],
                            series_times=[snapshot, 0.0, 3.0])
    s = run["series"]
    assert list(s["times"]) == [snapshot, 0.0, 3.0]
    # Read off the dense output against integrated to the snapshot time.
    np.testing.assert_allclose(s["velocities"][:, 0],
                               run["snapshot"]["velocities"][[0, 5, 6, 11]], atol=1e-12)
    assert s["velocities"][0, 1] == 1.0 and np.all(s["positions"][:, 1] == 0.0)
    # The contact between balls 6 and 7 seen from both sides.
    np.testing.assert_array_equal(s["forces_ahead"][1], s["forces_behind"][2])
    np.testing.assert_allclose(s["energy"], 0.5, rtol=1e-12)
    np.testing.assert_allclose(s["momentum"], 1.0, rtol=1e-12)
    fine = solitary.simulate(12, series=[6], series_step=0.25)
    times = fine["series"]["times"]
    assert times[-1] <= fine["final_time"] < times[-1] + 0.25
    assert np.all(times == 0.25 * np.arange(len(times)))
