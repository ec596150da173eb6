"""Bad input: a ValueError naming the parameter and its range; the CLI prints one line, exits 2."""
import subprocess
import sys

import pytest

from stokescradle import Physical, simulate

BAD = [(dict(St=0.0, h_min=0.05), "St"), (dict(St=-1.0, h_min=0.05), "St"),
       (dict(St=float("nan"), h_min=0.05), "St"),
       (dict(St=4.0, h_min=0.0), "h_min"), (dict(St=4.0, h_min=1.0), "h_min"),
       (dict(St=4.0, h_min=0.05, e_dry=0.0), "e_dry"), (dict(St=4.0, h_min=0.05, e_dry=1.1), "e_dry"),
       (dict(St=4.0, h_min=0.05, hf23=0.0), "hf23"), (dict(St=4.0, h_min=0.05, d23=-0.1), "d23"),
       (dict(St=4.0, h_min=0.05, h23_0=-1.0), "h23_0"), (dict(St=4.0), "h_min"),
       (dict(St=4.0, h_min=0.05, Pg=10.0), "h_min/Pg"), (dict(St=4.0, Pg=-1.0), "Pg")]


@pytest.mark.parametrize("kw,name", BAD)
def test_api_rejects(kw, name):
    with pytest.raises(ValueError) as err:
        simulate(**kw)
    assert str(err.value).startswith(name)


def test_largest_of_two_criteria_is_allowed_when_asked():
    r = simulate(St=4.0, h_min=0.05, Pg=1e4, rebound="largest")
    assert r.outcome in {"FA", "NC", "RNC", "FS"}


def test_physical_validation():
    with pytest.raises(ValueError, match="viscosity"):
        Physical(radius=0.01, mass=0.01, viscosity=-1.0, h12_0=1e-4, p_gt=1e6)
    with pytest.raises(ValueError, match="mass/density"):
        Physical(radius=0.01, viscosity=1.0, h12_0=1e-4, p_gt=1e6)


@pytest.mark.parametrize("args,name", [(["--St", "-1", "--h-min", "0.05"], "St"),
                                       (["--St", "4", "--h-min", "2"], "h_min"),
                                       (["--St", "4", "--h-min", ".05", "--e-dry", "0"], "e_dry")])
def test_cli_rejects_with_one_line_and_exit_2(args, name):
    p = subprocess.run([sys.executable, "-m", "stokescradle", "simulate", *args], capture_output=True,
                       text=True)
    assert p.returncode == 2
    lines = p.stderr.strip().splitlines()
    assert len(lines) == 1 and lines[0].startswith(f"error: {name}") and p.stdout == ""


def test_cli_json_and_preset():
    import json
    p = subprocess.run([sys.executable, "-m", "stokescradle", "simulate", "--St", "8", "--h-min",
                        "0.05", "--e-dry", "1", "--json"], capture_output=True, text=True, check=True)
    out = json.loads(p.stdout)
    assert out["outcome"] == "NC" and out["e12"] == 0.0 and out["e12_s"] is None
    assert "t" not in out
    p = subprocess.run([sys.executable, "-m", "stokescradle", "simulate", "--preset", "fig17-chrome",
                        "--St", "3", "--json"], capture_output=True, text=True, check=True)
    assert json.loads(p.stdout)["outcome"] == "RNC"


def test_physical_groups_use_reduced_radius_and_mass():
    from stokescradle import PRESETS
    ph = PRESETS["fig17-chrome"]
    assert ph.a == pytest.approx(0.00635) and ph.m == pytest.approx(0.0328)
    assert ph.Pg_ref == pytest.approx(69.4, abs=0.05)          # the contract's Pg = 69.4 / St
    d = PRESETS["sec63-donahue"]
    assert d.h_e(0.5) * 1e6 == pytest.approx(5.0, abs=0.5)      # §6.3: h_e ~ 5 um
