"""The pieces the workflow relies on: config validation, verdict logic, deterministic outputs."""
import copy
import hashlib
import pathlib

import pytest
import yaml

from stokescradle import check
from stokescradle import figures
from stokescradle.build import gather_segments, write_figure
from stokescradle.io import write_csv

ROOT = pathlib.Path(__file__).resolve().parents[1]
CONFIG = yaml.safe_load((ROOT / "config/config.yaml").read_text())


def _validate(cfg):
    from snakemake.utils import validate
    validate(cfg, str(ROOT / "workflow/schemas/config.schema.yaml"))


def test_config_is_valid():
    _validate(copy.deepcopy(CONFIG))


@pytest.mark.parametrize("path,value", [(("solver", "rtol"), -1.0), (("figures", "fig05", "scene", "h_min"), 1.5),
                                        (("figures", "fig13", "scenes", 0, "e_dry"), 0.0),
                                        (("figures", "fig08", "St", "num"), 1)])
def test_malformed_config_is_rejected_naming_the_value(path, value):
    cfg = copy.deepcopy(CONFIG)
    node = cfg
    for k in path[:-1]:
        node = node[k]
    node[path[-1]] = value
    with pytest.raises(Exception) as err:
        _validate(cfg)
    assert str(path[-1]) in str(err.value)


def test_verdicts():
    solver = CONFIG["solver"]
    pm = dict(dt=0.005, T=20.0)
    entries = [dict(id="a", source="s", quoted=4.78, tolerance=0.005, expect="reproduced",
                    how=dict(kind="closed", expr="St_s", args=dict(h_min=0.05, e_dry=0.5))),
               dict(id="b", source="s", quoted=4.79, tolerance=0.005, expect="not_reproduced",
                    how=dict(kind="closed", expr="St_s", args=dict(h_min=0.05, e_dry=0.5))),
               dict(id="c", source="s", quoted=4.31, tolerance=0.005, expect="paper_method_only",
                    how=dict(kind="event", scene=dict(St=4.0, h_min=0.05, d23=1.0), pair="23", event="contact"))]
    df = check.run_check(entries, solver, pm)
    assert list(df["verdict"]) == ["reproduced", "not_reproduced", "paper_method_only"]
    assert "differs from the quoted value" in df["note"].iloc[2]


def test_figure_outputs_are_byte_identical(tmp_path):
    cfg = dict(CONFIG["figures"]["fig03"])
    digests = []
    for k in range(2):
        paths = [tmp_path / f"f{k}.{x}" for x in ("csv", "json", "pdf")]
        write_figure("fig03", cfg, CONFIG["solver"], figures.table(cfg, CONFIG["solver"]), *map(str, paths))
        digests.append([hashlib.sha256(p.read_bytes()).hexdigest() for p in paths])
    assert digests[0] == digests[1]
    assert b"CreationDate" not in (tmp_path / "f0.pdf").read_bytes()


def test_failed_write_leaves_no_file(tmp_path):
    class Boom:
        def to_csv(self, *a, **k):
            raise RuntimeError("boom")
    target = tmp_path / "x.csv"
    with pytest.raises(RuntimeError):
        write_csv(Boom(), str(target))
    assert not target.exists() and not list(tmp_path.iterdir())


@pytest.mark.parametrize("n", [3, 5])
def test_chunked_map_equals_unchunked_byte_for_byte(tmp_path, n):
    """Also with more chunks than the map's three intervals (empty chunks: once object columns)."""
    cfg = dict(CONFIG["figures"]["fig14"])
    cfg.update(St=dict(start=4.0, stop=7.0, num=4), y=dict(name="d23", start=0.0, stop=3.0, num=4), xtol=1e-3)
    whole = [tmp_path / f"w.{x}" for x in ("csv", "json", "pdf")]
    write_figure("fig14", cfg, CONFIG["solver"], figures.table(cfg, CONFIG["solver"]), *map(str, whole))
    parts = [tmp_path / f"p{k}.csv" for k in range(n)]
    for k, p in enumerate(parts):
        write_csv(figures.table(cfg, CONFIG["solver"], part=(k, n)), str(p))
    gathered = [tmp_path / f"g.{x}" for x in ("csv", "json", "pdf")]
    write_figure("fig14", cfg, CONFIG["solver"], gather_segments(list(map(str, parts)), cfg), *map(str, gathered))
    assert whole[0].read_bytes() == gathered[0].read_bytes()


def test_the_compile_job_says_on_the_console_what_it_does_before_its_silence(tmp_path, capfd):
    """The default profile echoes no job block (nor the rule's message): the script's own line on
    stderr, before its output goes to the log, is what the console shows for some 40 s."""
    import runpy
    import types
    sm = types.SimpleNamespace(log=[str(tmp_path / "compile.log")], output=[str(tmp_path / "compiled.txt")])
    runpy.run_path(str(ROOT / "workflow/scripts/compile.py"), init_globals={"snakemake": sm})
    assert capfd.readouterr().err.startswith("compile: numba compiles the solver into its cache")
    assert (tmp_path / "compiled.txt").read_text() == "compiled\n"


# Snakemake's report shows images, HTML pages and PDFs; any other item's eye button is a data: URI
# download that browsers block (docs/workflow.md, "The report").
VIEWABLE = (".pdf", ".html", ".png", ".svg", ".jpg", ".jpeg")


def test_every_report_item_is_of_a_kind_the_report_can_show():
    import re
    items = []
    for rules in sorted((ROOT / "workflow/rules").glob("*.smk")):
        items += re.findall(r'report\(\s*f?"([^"]+)"', rules.read_text())
    assert len(items) >= 8 and "figures/tables/{table}.html" in items
    assert [i for i in items if not i.endswith(VIEWABLE)] == []


def test_a_table_is_shown_cell_for_cell_as_stored(tmp_path):
    import runpy
    import types
    csv = tmp_path / "t.csv"
    csv.write_text('id,converged,note\na<b,0.978456873,"x, y"\nb,1.0e-3,\n')
    sm = types.SimpleNamespace(input=types.SimpleNamespace(csv=str(csv)), output=[str(tmp_path / "t.html")],
                               log=[str(tmp_path / "t.log")], wildcards=types.SimpleNamespace(table="t"),
                               params=types.SimpleNamespace(about="A table."))
    runpy.run_path(str(ROOT / "workflow/scripts/table_view.py"), init_globals={"snakemake": sm})
    html = (tmp_path / "t.html").read_text()
    assert "<tr><td>a&lt;b</td><td>0.978456873</td><td>x, y</td></tr>" in html
    assert "<tr><td>b</td><td>1.0e-3</td><td></td></tr>" in html      # not reparsed as 0.001
    assert "A table. 2 rows" in html


def test_the_default_profile_gives_the_report_its_stylesheet_which_starts_the_panel_at_the_top():
    profile = yaml.safe_load((ROOT / "profiles/default/config.yaml").read_text())
    css = (ROOT / profile["report-stylesheet"]).read_text()
    assert "align-items: flex-start !important" in css
