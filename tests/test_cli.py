"""The command line's contract: the same validation as simulate() for every option and model, one
line per bad input naming it, the outcome in words, SI output (--si) and the regime's warnings on
stderr for SI input, and a closed pipe ending quietly (status 141)."""
import json
import math
import subprocess
import sys

import pytest

from stokescradle import simulate
from stokescradle.cli import main

CHROME = ["--radius", "0.0127", "--mass", "0.0656", "--viscosity", "5.1", "--h12-0", "180e-6", "--h-b", "9e-6"]


def _main(capsys, *args):
    code = main(list(args))
    out = capsys.readouterr()
    return code, out.out, [line for line in out.err.splitlines() if not line.startswith("stokescradle: compiling")]


def test_text_names_St_h_min_and_the_outcome_in_words(capsys):
    code, out, err = _main(capsys, "simulate", "--St", "8", "--h-min", "0.05")
    lines = out.splitlines()
    assert code == 0 and err == []
    assert lines[0] == "NC (Newton's cradle: spheres 1 and 2 together, 3 apart)"
    assert lines[1].startswith("St = 8, h_min = 0.05, e_dry = 1; e12 = 0, e23 = 0.40243828")


def test_si_prints_seconds_and_metres_per_second_for_si_input(capsys):
    """St = 8, h_min = 0.05: figure 3, the 2-3 contact at 2.16932923 h12_0 / v1_0; NC: spheres 1 and
    2 end at (1 - e23) / 3 v1_0 (momentum)."""
    code, out, err = _main(capsys, "simulate", *CHROME, "--St", "8", "--si", "--json")
    d = json.loads(out)
    v = 8.0 * 6 * math.pi * 5.1 * 0.00635 ** 2 / 0.0328
    assert code == 0 and len(err) == 1 and err[0].startswith("warning: p_d = ") and d["St"] == pytest.approx(8.0)
    assert d["si"]["first_contact_s"]["23"] == pytest.approx(2.16932923 * 180e-6 / v, rel=1e-8)
    assert d["si"]["velocities_m_s"][0] == pytest.approx((1 - d["e23"]) / 3 * v, rel=1e-9)
    assert d["regime"]["largest"] == "h_b" and d["regime"]["failures"] == [err[0].removeprefix("warning: ")]
    code, out, _ = _main(capsys, "simulate", *CHROME, "--St", "8", "--si")
    assert "first contact: 12 at " in out and " m/s; end at " in out and "regime: t_h/t_s = not checked (no E, nu)" in out


def test_bridges_with_si_input_run_at_the_sets_Ca(capsys):
    """--bridges with --sigma (and --theta) gives simulate() at Physical.Ca; refused without sigma and
    for dimensionless input (which takes --Ca)."""
    code, out, _ = _main(capsys, "simulate", *CHROME, "--sigma", "0.03", "--theta", "30", "--St", "8", "--bridges",
                         "--json")
    d = json.loads(out)
    v = 8.0 * 6 * math.pi * 5.1 * 0.00635 ** 2 / 0.0328
    Ca = 3 * 5.1 * 0.00635 * v / (0.03 * math.cos(math.radians(30)) * 180e-6)
    ref = simulate(8.0, h_min=0.05, Ca=Ca)
    assert code == 0 and d["Ca"] == pytest.approx(Ca, rel=1e-12) and d["e23"] == pytest.approx(ref.e23, rel=1e-9)
    assert d["e23"] < simulate(8.0, h_min=0.05).e23
    code, _, err = _main(capsys, "simulate", *CHROME, "--St", "8", "--bridges")
    assert code == 2 and err == ["error: sigma: capillary=True needs the surface tension sigma (N/m)"]
    code, _, err = _main(capsys, "simulate", "--St", "8", "--h-min", "0.05", "--bridges")
    assert code == 2 and err[0].startswith("error: --bridges: for SI input")


def test_a_failed_assumption_is_a_warning_line_on_stderr(capsys):
    code, out, err = _main(capsys, "simulate", "--preset", "fig17-chrome", "--St", "3")
    assert code == 0 and out.startswith("RNC (reverse Newton's cradle")
    assert err[0] == ("warning: hf23/a = 0.242 > 0.1: the film is not thin against the reduced radius a, as the "
                      "lubrication force (2.2) assumes (§2)")
    assert len(err) == 2 and err[1].startswith("warning: p_d = ") and err[1].endswith("(§6.2)")


def test_sigma_gives_the_capillary_check(capsys):
    args = ["--radius", "2e-3", "--density", "2500", "--viscosity", "1e-3", "--h12-0", "1e-5", "--h-b", "1e-6",
            "--v1-0", "1", "--sigma", "0.073"]
    code, out, err = _main(capsys, "simulate", *args)
    assert code == 0 and out.startswith(("NC", "FA", "RNC", "FS")) and len(err) == 2
    assert err[0].startswith("warning: Ca = 4.11 < 10") and "§6.1" in err[0]


def _refused(capsys, *args):
    code, out, err = _main(capsys, *args)
    assert code == 2 and out == "" and len(err) == 1 and err[0].startswith("error: ")
    return err[0][len("error: "):]


def test_a_method_for_another_model_is_refused_as_simulate_refuses_it(capsys):
    with pytest.raises(ValueError) as api:
        simulate(8.0, 0.05, model="sequential", method="RK45")
    assert _refused(capsys, "simulate", "--St", "8", "--h-min", "0.05", "--model", "sequential",
                    "--method", "RK45") == str(api.value)


def test_arrays_of_an_approximate_model_are_refused(capsys):
    assert _refused(capsys, "simulate", "--St", "8", "--h-min", "0.05", "--model", "soft", "--arrays",
                    "--json").startswith("--arrays: model 'soft' records no trajectory")


def test_missing_si_parameters_are_named(capsys):
    assert _refused(capsys, "simulate", "--radius", "1e-3").startswith("--viscosity, --h12-0: missing")


def test_si_input_needs_an_impact_speed(capsys):
    assert _refused(capsys, "simulate", *CHROME).startswith("St/v1_0: give one of --St")


def test_si_input_takes_one_impact_speed(capsys):
    assert _refused(capsys, "simulate", *CHROME, "--St", "8", "--v1-0", "0.1").startswith("St/v1_0: give one")


def test_si_output_needs_si_input(capsys):
    assert _refused(capsys, "simulate", "--St", "8", "--h-min", "0.05", "--si").startswith("--si: SI output needs")


def test_a_roughness_above_the_film_is_named_h_b(capsys):
    args = [a if a != "9e-6" else "2e-4" for a in CHROME]
    assert _refused(capsys, "simulate", *args, "--St", "8").startswith(
        "h_b = 0.0002 is out of range: h_b must be < h12_0 = 0.00018 m")


def test_a_film_thicker_than_the_sphere_is_refused(capsys):
    args = [a if a != "180e-6" else "0.02" for a in CHROME]
    assert _refused(capsys, "simulate", *args, "--St", "8").startswith("h12_0 = 0.02 is out of range")


def test_a_radius_in_mm_is_refused_by_the_density(capsys):
    args = [a if a != "0.0127" else "12.7" for a in CHROME]
    assert _refused(capsys, "simulate", *args, "--St", "8").startswith("radius/mass: the density")


@pytest.mark.parametrize("n", ["0", "1", "100001"])
def test_table_n_out_of_range_has_one_message(capsys, tmp_path, n):
    assert _refused(capsys, "table", "--h-min", "0.05", "--e-dry", "0.9", "--n", n, "--out",
                    str(tmp_path / "t.csv")) == f"n = {n} is out of range: n must be in [2, 100000]"
    assert not (tmp_path / "t.csv").exists()


def test_a_closed_pipe_ends_quietly_with_141():
    """The reader closes stdout before the first write: no traceback, the shell's SIGPIPE status."""
    p = subprocess.Popen([sys.executable, "-m", "stokescradle", "simulate", "--St", "8", "--h-min", "0.05",
                          "--arrays", "--json"], stdout=subprocess.PIPE, stderr=subprocess.PIPE)
    p.stdout.close()
    err = p.stderr.read().decode()
    assert p.wait(timeout=300) == 141
    assert [line for line in err.splitlines() if not line.startswith("stokescradle: compiling")] == []


def test_the_readme_si_example_is_what_the_command_prints(capsys):
    """README's SI example, run: its stdout lines, then its warning lines (stderr)."""
    import pathlib
    import shlex
    text = (pathlib.Path(__file__).resolve().parents[1] / "README.md").read_text()
    block = text.split("$ python -m stokescradle ", 1)[1].split("```", 1)[0]
    command, shown = block.split("\n", 2)[:2], block.split("\n", 2)[2]
    args = shlex.split((command[0].rstrip("\\") + command[1]).split("#")[0])
    code, out, err = _main(capsys, *args)
    lines = shown.strip("\n").splitlines()
    assert code == 0 and out.splitlines() == [x for x in lines if not x.startswith("warning:")]
    assert err == [x for x in lines if x.startswith("warning:")] and len(err) == 2
