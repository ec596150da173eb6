"""The README is a front page and the documentation's build numbers are generated, not pasted:
the block machinery (stokescradle.docblocks) on a small table, and the shape of the documents.
(That the blocks in README.md and docs/ match the current build is the workflow's docs_check
rule, which runs after the build, so in CI too.)"""
import pathlib
import re

import pandas as pd
import pytest
import yaml

import stokescradle
from stokescradle.docblocks import MARKER, blocks, fill, stale

ROOT = pathlib.Path(__file__).resolve().parents[1]
DOCS = [ROOT / "README.md"] + sorted((ROOT / "docs").glob("*.md"))

CHECK = pd.DataFrame(dict(id=["a.x", "b.y", "c.z"], source="s", quoted=[1.0, 2.0, "FA"], tolerance=0.05,
                          converged=["1.01", "2.5", "NC"], paper_method=["1.0", "2.4", "NC"],
                          verdict=["reproduced", "paper_method_only", "not_reproduced"], note=["", "late", "misprint"]))
SCAN = pd.DataFrame(dict(dt=[0.001, 0.001, 0.01], T=[10.0, 20.0, 20.0], id="a.x", quoted=1.0, paper_method=1.0,
                         match=[True, True, False]))


def test_blocks_are_filled_and_a_changed_number_is_stale():
    text = "intro\n<!-- build:check-summary -->\nold\n<!-- /build:check-summary -->\nend\n"
    gen = blocks(CHECK, SCAN)
    assert stale(text, gen) == ["check-summary"]
    filled = fill(text, gen)
    assert stale(filled, gen) == [] and "Of the 3 numbers" in filled and filled.endswith("end\n")
    assert "1 are reproduced by the converged model" in gen["check-summary"]
    changed = blocks(CHECK.assign(verdict=["reproduced", "reproduced", "not_reproduced"]), SCAN)
    assert stale(filled, changed) == ["check-summary"]
    assert "dt = 0.001 with T = 10" in gen["paper-method-scan"]


def test_an_unknown_block_is_an_error():
    with pytest.raises(KeyError, match="no-such"):
        fill("<!-- build:no-such -->\n<!-- /build:no-such -->", blocks(CHECK, SCAN))


@pytest.mark.parametrize("path", DOCS, ids=lambda p: p.name)
def test_every_marker_names_a_generated_block(path):
    names = {m.group("name") for m in MARKER.finditer(path.read_text())}
    models = pd.DataFrame(dict(panel=["map", "convergence", "convergence"], scene="s", model="soft",
                               outcome="FA", exact_outcome="FA", stiffness=[None, 1e3, 1e4], error=[None, 0.3, 0.1]))
    assert names <= set(blocks(CHECK, SCAN, models, LAMMPS, CAPILLARY))


CAPILLARY = (pd.DataFrame(dict(e_dry=[0.9, 1.0], Ca=4.0, St_s=[4.68, 4.28], St_s_paper=[3.37, 3.19], quoted=True)),
             {"fig08": pd.DataFrame(dict(kind="cell", Ca=[4.0, 4.0, float("inf")], changed=[True, False, False]))})


def test_the_capillary_block_quotes_St_s_and_counts_changed_cells():
    text = blocks(CHECK, SCAN, capillary=CAPILLARY)["capillary-findings"]
    assert "| 4 | 4.6800 (+38.9 %) | 4.2800 (+34.2 %) |" in text and "| inf, (5.11) | 3.3700 | 3.1900 |" in text
    assert "figure 8: grid cells that change outcome against Ca = inf: 1 of 2 at Ca = 4." in text


LAMMPS = pd.DataFrame(dict(panel=["map", "map", "map", "pair", "pair", "pair"], scene=["fig14"] * 3 + [None] * 3,
                           law=["paper", "stock", "stock", "paper", "stock", "exact"],
                           outcome=["NC", "FA", "FS/NC", None, None, None],
                           exact_outcome=["NC", "NC", "NC", None, None, None],
                           e12=[0.0, 0.0, 0.0, 0.5, 0.1, 0.52], e12_exact=[0.0, 0.0, 0.0, 0.52, 0.52, None],
                           e23=[0.3, 0.0, 0.25, None, None, None], e23_exact=[0.3001, 0.3, 0.3, None, None, None]))


def test_the_lammps_block_counts_wrong_outcomes_and_the_largest_e23_error():
    """fig14 under the stock law: FA (wrong, also without the prefix) and FS/NC (wrong only with
    it) against NC; the pair rows give the largest |e - (5.11)| per set-up, the exact curve none."""
    assert blocks(CHECK, SCAN, lammps=LAMMPS)["lammps-findings"].splitlines()[2:] == [
        "| figure 14 | plugin | 1 | 0 | 0.0001 |", "| figure 14 | stock | 2 | 2 | 0.3 |"]
    from stokescradle.scores import lammps_summary
    s = lammps_summary(LAMMPS).set_index(["scene", "law"])
    assert s.loc[("fig14", "stock"), "wrong_ultimate"] == 1
    assert s.loc[("pair", "stock"), "e12_error"] == pytest.approx(0.42) and ("pair", "exact") not in s.index


def test_readme_is_a_front_page():
    text = (ROOT / "README.md").read_text()
    assert len(text.splitlines()) <= 250
    for must in ("## Quick start", "python -m pytest tests", "snakemake --cores 2", "--report",
                 "figures/notebooks", "## Citing", "CITATION.cff", "LICENSE"):
        assert must in text
    links = re.findall(r"\]\(([^)#]+)", text)
    assert all(not link.startswith(("..", "/")) and (ROOT / link).exists() for link in links if "://" not in link)
    assert text.count("| id |") == 0            # the check's table lives in docs/check.md


def test_citation_and_license_match_the_package():
    cff = yaml.safe_load((ROOT / "CITATION.cff").read_text())
    assert cff["version"] == stokescradle.__version__ and cff["license"] == "MIT"
    assert (ROOT / "LICENSE").read_text().startswith("MIT License")


def test_the_check_numbers_in_the_docs_sit_in_generated_blocks():
    """A converged value of the check typed outside a block would go stale unnoticed."""
    for path in DOCS:
        outside = MARKER.sub("", path.read_text())
        for value in ("4.7554", "5.1897", "6.0716", "6.5691"):
            assert value not in outside, f"{path.name} types {value} outside a build block"
