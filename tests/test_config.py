"""The workflow's config schemas are strict: every typo of a key stops validation naming the key,
and a kind of figure without a key it needs is refused before anything runs."""
import copy
import pathlib

import pytest
import yaml
from snakemake.exceptions import WorkflowError
from snakemake.utils import validate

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
