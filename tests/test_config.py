"""The workflow's config schemas are strict: every typo of a key stops validation naming the key,
and a kind of figure without a key it needs is refused before anything runs."""
import copy
import os
import pathlib
import re
import subprocess

import pytest
import yaml
from snakemake.exceptions import WorkflowError
from snakemake.utils import validate

from stokescradle import config_check

ROOT = pathlib.Path(__file__).resolve().parents[1]
CONFIG = yaml.safe_load((ROOT / "config/config.yaml").read_text())
NUMBERS = yaml.safe_load((ROOT / "config/paper_numbers.yaml").read_text())
SCHEMA = str(ROOT / "workflow/schemas/config.schema.yaml")
NUMBERS_SCHEMA = str(ROOT / "workflow/schemas/paper_numbers.schema.yaml")


def test_the_shipped_configs_are_valid():
    validate(copy.deepcopy(CONFIG), SCHEMA)
    validate({"entries": copy.deepcopy(NUMBERS)}, NUMBERS_SCHEMA)


def _rename(d, old, new):
    d[new] = d.pop(old)


@pytest.mark.parametrize("edit, named", [
    (lambda c: _rename(c["figures"]["fig05"], "xtol", "xtoll"), "xtoll"),
    (lambda c: _rename(c["figures"]["fig14"]["scene"], "h_min", "h_mn"), "h_mn"),
    (lambda c: _rename(c["figures"]["fig14"], "y_levels", "y_level"), "y_level"),
    (lambda c: _rename(c["figures"]["fig15"], "chunks", "chunk"), "chunk"),
    (lambda c: c["figures"]["fig08"].pop("y"), "'y' is a required property"),
    (lambda c: _rename(c["solver"], "rtol", "r_tol"), "r_tol"),
    (lambda c: c["figures"]["fig03"]["scenes"][0].update(St=-1.0), "-1.0"),
    (lambda c: c.update(solvr={}), "solvr"),
])
def test_a_config_typo_is_refused_by_name(edit, named):
    cfg = copy.deepcopy(CONFIG)
    edit(cfg)
    with pytest.raises(WorkflowError) as err:
        validate(cfg, SCHEMA)
    assert named in str(err.value)


@pytest.mark.parametrize("edit, named", [
    (lambda e: _rename(e[0], "tolerance", "tolerence"), "tolerence"),
    (lambda e: e[0]["how"].update(evnt="contact"), "evnt"),
    (lambda e: e[0].update(expect="reproducd"), "reproducd"),
    (lambda e: e[0]["how"].pop("pair"), "'pair' is a required property"),
])
def test_a_paper_numbers_typo_is_refused_by_name(edit, named):
    entries = copy.deepcopy(NUMBERS)
    edit(entries)
    with pytest.raises(WorkflowError) as err:
        validate({"entries": entries}, NUMBERS_SCHEMA)
    assert named in str(err.value)


def test_every_config_key_is_documented():
    doc = (ROOT / "config/README.md").read_text()
    keys = set()

    def walk(d):
        for k, v in d.items():
            if not (k.startswith("fig") or k[:2].isdigit()):
                keys.add(k)
            if isinstance(v, dict):
                walk(v)
            elif isinstance(v, list):
                for item in v:
                    if isinstance(item, dict):
                        walk(item)
    walk(CONFIG)
    for e in NUMBERS:
        walk(e)
    missing = sorted(k for k in keys if f"`{k}`" not in doc)
    assert not missing, f"config/README.md does not document {missing}"


# What the schema cannot say (stokescradle.config_check): finite numbers, and scenes the package's
# Collision accepts, each refused by its key path.

def test_the_shipped_config_is_finite_and_every_scene_a_valid_collision():
    config_check.non_finite(CONFIG)
    config_check.non_finite(NUMBERS, "config/paper_numbers.yaml")
    config_check.check_scenes(CONFIG)


def _edited(yaml_text):
    """The shipped config with ``yaml_text`` (a YAML mapping, as a user would type it) merged in."""
    cfg = copy.deepcopy(CONFIG)

    def merge(d, new):
        for k, v in new.items():
            if isinstance(v, dict) and isinstance(d.get(k), dict):
                merge(d[k], v)
            else:
                d[k] = v
    merge(cfg, yaml.safe_load(yaml_text))
    return cfg


@pytest.mark.parametrize("text, message", [
    ("figures: {fig05: {St: {start: 1.0, stop: .inf, num: 45}}}",
     "figures.fig05.St.stop = inf is out of range: figures.fig05.St.stop must be finite"),
    ("figures: {fig07: {curves: [{h_min: .nan, label: a}]}}", "figures.fig07.curves[0].h_min = nan"),
    ("solver: {rtol: 1.0e-10, atol: -.inf, v_rest: 1.0e-4}", "solver.atol = -inf"),
])
def test_a_non_finite_number_is_refused_by_its_key_path(text, message):
    with pytest.raises(ValueError) as err:
        config_check.non_finite(_edited(text))
    assert str(err.value).startswith(message)


@pytest.mark.parametrize("text, message", [
    # h_min above the 2-3 film, no air gap: the 2-3 pair would start in contact
    ("figures: {fig04: {scenes: [{St: 4.0, h_min: 0.05, e_dry: 1.0, hf23: 0.04}]}}",
     "figures.fig04.scenes[0] at St = 4.0: d23 + hf23 = 0.04 is out of range: d23 + hf23 must be > h_min = 0.05"),
    # a map's other axis running h_min past the 1-2 film (h_min < 1)
    ("figures: {fig08: {y: {name: h_min, start: 0.01, stop: 1.2, num: 11}}}",
     "figures.fig08.scene at St = 2.0, h_min = 1.081 (figures.fig08.y): h_min = 1.081 is out of range: "
     "h_min must be in (0, 1)"),
    # ... or hf23 below h_min on a line of the map
    ("figures: {fig14: {y: {name: hf23, start: 0.01, stop: 2.0, num: 5}}}",
     "figures.fig14.scene at St = 3.0, hf23 = 0.01 (figures.fig14.y): d23 + hf23 = 0.01"),
    # St from the figure's grid
    ("figures: {fig05: {St: {start: -1.0, stop: 12.0, num: 45}}}",
     "figures.fig05.scene + curves[0] at St = -1.0: St = -1.0 is out of range"),
    ("figures: {fig03: {scenes: [{h_min: 0.05, e_dry: 1.0, hf23: 1.0}]}}", "figures.fig03.scenes[0].St: missing"),
    ("figures: {fig07: {scene: {e_dry: 1.0, hf23: 1.0, h23_0: 0.004}}}",
     "figures.fig07.scene + curves[0] at St = 1.0: h23_0 = 0.004 is out of range: h23_0 must be > h_min = 0.005"),
    ("lammps: {mpi: {St: 7.0, h_min: 0.05, e_dry: 0.9, d23: 0.0, hf23: 0.05}}", "lammps.mpi at St = 7.0: d23 + hf23"),
    # a LAMMPS map point (on its figure's scene, whose y is h_min) at no roughness
    ("lammps: {maps: {fig08: {St: [3.0, 5.0], y: [0.0, 0.05]}}}",
     "lammps.maps.fig08 at St = 3.0, h_min = 0.0 (lammps.maps.fig08.y): h_min = 0.0 is out of range"),
])
def test_a_scene_the_package_would_refuse_at_run_time_is_refused_by_its_key_path(text, message):
    cfg = _edited(text)
    validate(copy.deepcopy(cfg), SCHEMA)             # the schema alone lets it through
    with pytest.raises(ValueError) as err:
        config_check.check_scenes(cfg)
    assert str(err.value).startswith(message)


def test_snakemake_n_refuses_an_infinite_grid_end_naming_the_key(tmp_path):
    bad = tmp_path / "bad.yaml"
    bad.write_text("figures: {fig05: {St: {start: 1.0, stop: .inf, num: 45}}}\n")
    run = subprocess.run(["snakemake", "-n", "--configfile", str(bad)], cwd=ROOT, capture_output=True, text=True,
                         env=dict(os.environ, PYTHONPATH=str(ROOT / "src")))
    assert run.returncode != 0
    assert "figures.fig05.St.stop = inf is out of range" in run.stdout + run.stderr


@pytest.mark.parametrize("change, match", [
    (lambda c: c["lammps"]["maps"]["fig08"].update(y=[0.02, 0.1]),
     r"^lammps.maps.fig08.y: h_min = 0.1 is out of range: the calibrated stock law needs h_min < 0.0997024"),
    (lambda c: c["lammps"]["numerics"].update(steps_per_contact=5),
     r"^lammps.numerics: steps_per_contact = 5 is out of range"),
    (lambda c: c["lammps_gas"]["gas"].update(t_end=1000.0),
     r"^lammps_gas.gas: t_end = 1000.0 is out of range: .* at most 2e\+09 particle-steps"),
])
def test_what_only_the_lammps_decks_refuse_is_refused_before_a_run(change, match):
    """Each passes the schema (the LAMMPS rule would fail only after hundreds of runs, or a gas
    run of an hour): the decks' own checks at `snakemake -n`, by key path."""
    from stokescradle.config_check import check_scenes
    cfg = copy.deepcopy(yaml.safe_load((ROOT / "config" / "config.yaml").read_text()))
    change(cfg)
    with pytest.raises(ValueError, match=match):
        check_scenes(cfg)


@pytest.mark.parametrize("text, message", [
    ("figures: {fig14: {St: {start: 10.0, stop: 3.0, num: 61}}}",
     "figures.fig14.St.start = 10.0 is out of range: figures.fig14.St.start must be < figures.fig14.St.stop = 3.0"),
    ("figures: {fig10: {St_over_St_s: {start: -1.0, stop: 10.0, num: 400}}}",
     "figures.fig10.St_over_St_s.start = -1.0 is out of range: figures.fig10.St_over_St_s.start must be > 0"),
    ("figures: {fig11: {St_over_St_s: {start: 0.0, stop: 10.0, num: 400, scale: log}}}",
     "figures.fig11.St_over_St_s.start = 0.0 is out of range"),
    ("chains: {wall: {St: {start: 0.0, stop: 100.0, num: 50}}}", "chains.wall.St.start = 0.0 is out of range"),
])
def test_a_grid_that_runs_backwards_or_through_zero_is_refused_by_its_key_path(text, message):
    """(These once ran: a reversed map's segments had St_lo > St_hi, fig10 from -1 failed mid-run
    on a complex number, fig11 wrote NaN, the wall study on a geometric sequence through 0.)"""
    cfg = _edited(text)
    validate(copy.deepcopy(cfg), SCHEMA)
    with pytest.raises(ValueError) as err:
        config_check.ranges(cfg)
    assert str(err.value).startswith(message)


@pytest.mark.parametrize("text, named", [
    ("figures: {fig10: {St_over_St_s: {start: 0.1, stop: 10.0, num: 1000000000}}}",
     "1000000000 is greater than the maximum of 100000"),
    ("figures: {fig03: {t_max: 1.0e+300}}", "1e+300 is greater than the maximum of 10000"),
])
def test_a_grid_or_run_too_large_for_the_machine_is_refused_by_the_schema(text, named):
    with pytest.raises(WorkflowError, match=re.escape(named)):
        validate(_edited(text), SCHEMA)


def test_a_key_given_twice_in_the_config_is_refused_with_its_line(tmp_path):
    """YAML keeps the last of two equal keys: the workflow's loader refuses the pair instead."""
    namespace = {"Path": pathlib.Path, "WorkflowError": WorkflowError}     # as the Snakefile has them
    exec(compile((ROOT / "workflow/rules/common.smk").read_text(), "common.smk", "exec"), namespace)
    twice = tmp_path / "config.yaml"
    twice.write_text("figures:\n  fig05:\n    xtol: 0.5\n    xtol: 1.0e-4\n")
    with pytest.raises(WorkflowError, match=r"config.yaml, line 4, column 5: found duplicate key 'xtol'"):
        namespace["load_yaml"](str(twice))
    assert namespace["load_yaml"](str(ROOT / "config/config.yaml")) == CONFIG
