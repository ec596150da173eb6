"""Numbers of the documentation that come from the build, generated between markers.

A block is written in a Markdown file as::

    <!-- build:check-summary -->
    ...generated text...
    <!-- /build:check-summary -->

:func:`blocks` renders every block from the workflow's tables (the paper check and the RK2 scan,
both deterministic); :func:`fill` puts them between their markers and :func:`stale` lists the
blocks whose text differs from what the tables give.  The workflow's ``docs_check`` rule fails on a
stale block (so CI does), and ``snakemake update_docs`` rewrites them.  Pandas only.
"""
from __future__ import annotations

import re

import pandas as pd

from .checktable import to_markdown
from .names import figure_name
from .scores import convergence_order, lammps_summary, wrong_fraction

MARKER = re.compile(r"(<!-- build:(?P<name>[a-z0-9-]+) -->\n)(?P<body>.*?)(<!-- /build:(?P=name) -->)", re.S)
VERDICTS = (("reproduced", "reproduced by the converged model"),
            ("paper_method_only", "reproduced only by the paper's own fixed-step RK2 (artefacts of its numerics)"),
            ("not_reproduced", "not reproduced by either"))


def _num(v, digits=5):
    try:
        return f"{float(v):.{digits}g}"
    except ValueError:
        return str(v)


def _summary(check):
    counts = check["verdict"].value_counts()
    parts = [f"{counts.get(v, 0)} are {text}" for v, text in VERDICTS]
    rows = check.set_index("id")
    cite = [(i, rows.loc[i]) for i in ("fig04.St5_equal_films.outcome", "fig14.St_FA_NC", "sec63.h_g")
            if i in rows.index]
    eg = "; ".join(f"`{i}`: quoted {r['quoted']}, converged {_num(r['converged'])}" for i, r in cite)
    return (f"Of the {len(check)} numbers and outcomes the paper quotes, " + ", ".join(parts[:-1])
            + f", and {parts[-1]}" + (f" (among them {eg})" if eg else "") + ".\n")


def _disputed(check):
    rest = check[check["verdict"] != "reproduced"]
    lines = ["| id | quoted | converged | paper's RK2 | verdict | evidence |", "|---|---|---|---|---|---|"]
    lines += [f"| {r.id} | {r.quoted} | {_num(r.converged)} | {_num(r.paper_method)} | {r.verdict} | "
              f"{str(r.note).replace('|', '/') if pd.notna(r.note) else ''} |" for r in rest.itertuples()]
    return "\n".join(lines) + "\n"


def _scan(scan):
    score = scan.groupby(["dt", "T"])["match"].agg(["sum", "count"]).reset_index()
    best = score.sort_values(["sum", "dt", "T"], ascending=[False, True, True]).iloc[0]
    coarse = score[score["dt"] == score["dt"].max()]["sum"].max()
    return (f"Of the (dt, T) pairs searched (dt {', '.join(f'{d:g}' for d in sorted(score['dt'].unique()))} "
            f"by T {', '.join(f'{t:g}' for t in sorted(score['T'].unique()))}), dt = {best['dt']:g} with "
            f"T = {best['T']:g} explains the most quoted numbers ({int(best['sum'])} of the {int(best['count'])} "
            f"that are not closed forms; dt = {score['dt'].max():g} explains {int(coarse)} at best).\n")


def _models(pm):
    """The deterministic findings of the pairwise-models comparison (not its wall times)."""
    lines = ["| scene | model | outcome wrong | ultimate outcome (no FS/ prefix) wrong |", "|---|---|---|---|"]
    lines += [f"| {r.scene} | {r.model} | {100 * r.wrong:.1f} % | {100 * r.wrong_ultimate:.1f} % |"
              for r in wrong_fraction(pm).itertuples()]
    at = pm[pm["panel"] == "convergence"].set_index("stiffness")["error"]
    lines += ["", f"The soft model's e12 error against (5.11) falls at order {convergence_order(pm):.2f} in the "
              "stiffness: " + ", ".join(f"{100 * e:.2g} % at k = {k:.0e}" for k, e in at.items()) + "."]
    return "\n".join(lines) + "\n"


SET_UP = {"paper": "plugin", "stock": "stock", "stock-calibrated": "stock, calibrated"}


def _lammps(lm):
    """The deterministic findings of the LAMMPS comparison (not its wall times)."""
    s = lammps_summary(lm)
    s = s[s["scene"] != "pair"]
    lines = ["| scene | set-up | points | wrong outcomes | largest e23 error |", "|---|---|---|---|---|"]
    lines += [f"| {figure_name(r.scene)} | {SET_UP[r.law]} | {r.points} | "
              f"{int(r.wrong)} | {r.e23_error:.2g} |" for r in s.itertuples()]
    return "\n".join(lines) + "\n"


def _capillary(curve, maps):
    """St_s at the quoted capillary numbers (figures/capillary_St_s.csv) and, per map figure's
    table, the grid cells that change against Ca = inf (figures/capillary_map.csv, ...)."""
    q = curve[curve["quoted"].astype(str) == "True"]
    e_dry = sorted(q["e_dry"].unique())
    lines = ["| Ca | " + " | ".join(f"St_s, e_dry = {e:g}" for e in e_dry) + " |", "|---" * (len(e_dry) + 1) + "|"]
    for Ca, d in q.groupby("Ca"):
        by = dict(zip(d["e_dry"], d["St_s"]))
        lines.append(f"| {Ca:g} | " + " | ".join(f"{by[e]:.4f} ({100 * (by[e] / p - 1):+.1f} %)" for e, p in
                                                  zip(e_dry, d["St_s_paper"])) + " |")
    paper = curve.drop_duplicates("e_dry").set_index("e_dry")["St_s_paper"]
    lines.append("| inf, (5.11) | " + " | ".join(f"{paper[e]:.4f}" for e in e_dry) + " |")
    lines.append("")
    for name, df in maps.items():
        cells = df[df["kind"] == "cell"]
        moved = [f"{int((g['changed'].astype(str) == 'True').sum())} of {len(g)} at Ca = {Ca:g}"
                 for Ca, g in cells.groupby("Ca") if Ca != float("inf")]
        lines.append(f"{figure_name(name)}: grid cells that change outcome against Ca = inf: {', '.join(moved)}.")
    return "\n".join(lines) + "\n"


def blocks(check, scan, models=None, lammps=None, capillary=None):
    """Every generated block, by name, from the paper check, the paper-method scan and (if given)
    the pairwise-models and LAMMPS tables, and the capillary tables ``(St_s curve, {figure: map})``."""
    out = {"check-summary": _summary(check), "check-disputed": _disputed(check),
           "check-table": to_markdown(check), "paper-method-scan": _scan(scan)}
    if models is not None:
        out["dem-findings"] = _models(models)
    if lammps is not None:
        out["lammps-findings"] = _lammps(lammps)
    if capillary is not None:
        out["capillary-findings"] = _capillary(*capillary)
    return out


def fill(text, generated):
    """``text`` with every block between its markers replaced by its generated version; a marker
    naming no known block is an error."""
    def put(m):
        name = m.group("name")
        if name not in generated:
            raise KeyError(f"<!-- build:{name} -->: no such generated block (known: {sorted(generated)})")
        return m.group(1) + generated[name] + m.group(4)
    return MARKER.sub(put, text)


def stale(text, generated):
    """Names of the blocks in ``text`` whose content differs from the generated one."""
    return [m.group("name") for m in MARKER.finditer(text) if m.group("body") != generated.get(m.group("name"))]
