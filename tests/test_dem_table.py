"""The DEM fits of the wet-restitution table (dem_table.fits): LIGGGHTS' e_max exp(-St_c'/St) and
Yade's lubrication law against (5.11), checked against formulas written out here."""
import math
import subprocess
import sys

import numpy as np
import pytest

from stokescradle.dem_table import fit_liggghts, fits

H_MIN, E_DRY = 0.05, 0.9


def _e_wet(St, h_min=H_MIN, e_dry=E_DRY):
    """(5.5), (5.9), (5.11) written out here, independently of stokescradle.pairwise."""
    St_s = ((1 - h_min ** 2) / 2 - 2 * (1 - h_min) + math.log(1 / h_min)) * (1 + e_dry) / e_dry
    return np.where(St > St_s, e_dry * (1 - St_s / np.asarray(St, float)), 0.0)


def test_the_liggghts_fit_is_off_5_11_by_its_reported_error_at_its_worst_point_and_nowhere_more():
    lig = fits(H_MIN, E_DRY)["LIGGGHTS"]
    St = np.geomspace(0.5, 50.0, 100)
    err = np.abs(lig.MaximumRestitution * np.exp(-lig.CriticalStokes / St) - _e_wet(St))
    assert lig.St_at_max in St and np.max(err) <= lig.max_error + 1e-15
    worst = lig.MaximumRestitution * math.exp(-lig.CriticalStokes / lig.St_at_max)
    assert abs(worst - float(_e_wet(lig.St_at_max))) == pytest.approx(lig.max_error, abs=1e-14)
    # the kink of (5.11): the worst point is the first St of the grid past St_s = 3.36613
    assert 3.36613 < lig.St_at_max < 3.37 and 0.1 < lig.max_error < 0.2


def test_the_liggghts_fit_is_the_least_squares_one_on_the_grid():
    """At the optimum, with MaximumRestitution on its bound 1, the sum of squares is flat in
    CriticalStokes and would fall only by raising MaximumRestitution past 1."""
    lig = fits(H_MIN, E_DRY)["LIGGGHTS"]
    St = np.geomspace(0.5, 50.0, 100)
    ss = lambda a, c: float(np.sum((a * np.exp(-c / St) - _e_wet(St)) ** 2))
    a, c = lig.MaximumRestitution, lig.CriticalStokes
    assert a == pytest.approx(1.0, abs=1e-12)
    assert (ss(a, c + 1e-6) - ss(a, c - 1e-6)) / 2e-6 == pytest.approx(0.0, abs=1e-7)
    assert ss(a, c) < min(ss(a, c + 1e-3), ss(a, c - 1e-3), ss(a - 1e-3, c))


def test_a_target_of_the_liggghts_form_is_recovered():
    St = np.geomspace(0.5, 50.0, 100)
    e_max, St_c = fit_liggghts(St, 0.8 * np.exp(-3.7 / St))
    assert e_max == pytest.approx(0.8, abs=1e-8) and St_c == pytest.approx(3.7, abs=1e-8)


def test_yade_st_from_si_numbers_gives_5_11():
    """Glass beads in oil: rho 2500 kg/m^3, d 3 mm, v 0.2 m/s, mu 0.05 Pa s. Yade's
    St_Y = rho v (R1 + R2) / mu = 30; this package's St = m v / (6 pi mu a^2), m = M/2, a = d/4."""
    rho, d, v, mu = 2500.0, 3e-3, 0.2, 0.05
    St_Y = rho * v * d / mu
    St = (rho * math.pi * d ** 3 / 12) * v / (6 * math.pi * mu * (d / 4) ** 2)
    assert St_Y == pytest.approx(30.0) and St == pytest.approx(30.0 / 4.5)
    yade = fits(H_MIN, E_DRY)["Yade"]
    e = max(1e-3, yade.en * (1 + yade.log_roughness / St_Y))
    assert e == pytest.approx(float(_e_wet(St)), abs=1e-13) and e == pytest.approx(0.445573, abs=1e-6)


def test_yade_differs_from_5_11_only_by_its_floor():
    below = fits(H_MIN, E_DRY)["Yade"]
    assert below.max_error == pytest.approx(1e-3, abs=1e-15) and below.St_at_max == 0.5
    above = fits(H_MIN, E_DRY, St_min=4.0)["Yade"]
    assert above.max_error < 1e-14


@pytest.mark.parametrize("call, named", [
    (lambda: fits(H_MIN, E_DRY, St_max=3.0), "St_max = 3.0"),         # the whole grid agglomerates
    (lambda: fits(1.2, E_DRY), "h_min = 1.2"),
    (lambda: fits(H_MIN, E_DRY, n=1), "n = 1"),
    (lambda: fit_liggghts([1.0, 2.0, 3.0], [0.1, 0.2]), "len(e) = 2"),
    (lambda: fit_liggghts([1.0, -2.0, 3.0], [0.1, 0.2, 0.3]), "St[1] = -2.0"),
    (lambda: fit_liggghts([1.0, 2.0, 3.0], [0.1, 1.5, 0.3]), "e[1] = 1.5"),
    (lambda: fit_liggghts([1.0, 2.0, np.nan], [0.1, 0.2, 0.3]), "St[2] = nan"),
    (lambda: fit_liggghts([1.0, 2.0, 3.0], [0.0, 0.0, 0.3]), "two distinct St"),
])
def test_fit_arguments_are_validated_by_name(call, named):
    with pytest.raises(ValueError) as err:
        call()
    assert named in str(err.value) and "\n" not in str(err.value)


def test_the_cli_writes_the_fits_in_the_header_and_on_stdout_byte_identically(tmp_path):
    outs = [tmp_path / "a.csv", tmp_path / "b.csv"]
    runs = [subprocess.run([sys.executable, "-m", "stokescradle", "table", "--h-min", "0.05", "--e-dry", "0.9",
                            "--St-min", "1", "--St-max", "40", "--n", "12", "--out", str(out)],
                           capture_output=True, text=True, timeout=120) for out in outs]
    assert all(r.returncode == 0 for r in runs), runs[0].stderr
    text = outs[0].read_text()
    assert outs[1].read_bytes() == outs[0].read_bytes()
    f = fits(0.05, 0.9, 1.0, 40.0, 12)
    lig, yade = f["LIGGGHTS"], f["Yade"]
    for line in (f"MaximumRestitution = {lig.MaximumRestitution:.10g}, CriticalStokes = {lig.CriticalStokes:.10g}",
                 f"largest |e - e_wet| = {lig.max_error:.4g} at St = {lig.St_at_max:.6g}",
                 f"en = 0.9, ln(roughnessScale / R) = {yade.log_roughness:.10g}",
                 "St_Y = rho v (R1 + R2) / mu = rho v d / mu = 4.5 St", "St_L = St"):
        assert any(row.startswith("# ") and line in row for row in text.splitlines()) and line in runs[0].stdout
