"""The errata of docs/errata.md: each corrected formula against the full model, and every citation
of the errata in the repository pointing at a section that exists."""
import pathlib
import re

import pytest

from stokescradle import pairwise as pw
from stokescradle import simulate

ROOT = pathlib.Path(__file__).resolve().parents[1]
ERRATA = (ROOT / "docs/errata.md").read_text()
ANCHORS = set(re.findall(r'<a id="([^"]+)"></a>', ERRATA))
TEXTS = [p for pattern in ("src/**/*.py", "tests/*.py", "workflow/notebooks/*.py", "docs/*.md", "config/*.yaml",
                           "README.md") for p in ROOT.glob(pattern)]


def test_every_citation_of_the_errata_names_a_section_of_docs_errata():
    cited = set()
    for path in TEXTS:
        cited |= {(path.name, a) for a in re.findall(r"errata\.md#([\w-]+)", path.read_text())}
    assert cited and not {c for c in cited if c[1] not in ANCHORS}


def test_nothing_cites_a_file_outside_the_repository():
    assert not [p.name for p in TEXTS if "ERRATA" in p.read_text() and p.name != pathlib.Path(__file__).name]


def test_eq_5_15_corrected_is_the_2_3_film_touch_of_the_full_model_and_the_printed_one_is_not():
    St, e = 8.0, 0.9
    ts = float(pw.t_s(St, 0.05, e))
    d23 = ts / 2 + 2.0                             # (5.12): the 1-2 pair separates first
    touch = simulate(St=St, h_min=0.05, e_dry=e, d23=d23, rtol=1e-12, atol=1e-14).first("23", "touch")
    v2 = float(pw.sphere_velocities(St, 0.05, e)[1])
    assert float(pw.t_23(St, 0.05, d23, e)) == pytest.approx(touch, abs=1e-8)
    assert abs(ts + (2 * d23 - ts) / v2 - touch) > 1.0


def test_eq_5_14b_reads_3_St_s_over_2_which_is_3_St_c_for_elastic_spheres():
    assert float(pw.catch_up_St(0.05, 1.0)) == pytest.approx(1.5 * float(pw.St_s(0.05, 1.0)), rel=1e-14)
    assert float(pw.catch_up_St(0.05, 1.0)) == pytest.approx(3.0 * float(pw.St_c(0.05)), rel=1e-14)


def test_eq_5_21_as_printed_is_a_positive_distance_inside_the_window():
    lo, hi = (float(x) for x in pw.window(0.05, 0.9))
    for St in (lo + 0.25 * (hi - lo), lo + 0.75 * (hi - lo)):
        assert float(pw.branch_catch_up(St, 0.05, 0.9)) > float(pw.branch_separated(St, 0.05, 0.9)) > 0
