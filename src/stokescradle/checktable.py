"""The paper check as a table: its columns, the verdicts that changed against the recorded ones,
and its Markdown and HTML renderings.  Formatting only (pandas): gathering the check's parts into
the table needs no solver."""
from __future__ import annotations

from html import escape

import pandas as pd


def table(rows):
    return pd.DataFrame(rows, columns=["id", "source", "quoted", "tolerance", "converged",
                                       "paper_method", "verdict", "expect", "note"])


def changed_verdicts(df):
    return [f"VERDICT CHANGED {r.id}: expected {r.expect}, got {r.verdict} (quoted {r.quoted}, "
            f"converged {r.converged}, paper method {r.paper_method})"
            for r in df.itertuples(index=False) if r.verdict != r.expect]


COLUMNS = ["id", "source", "quoted", "converged", "paper_method", "verdict", "note"]


def _cells(df):
    """The check's rows as strings, numbers to 5 significant digits."""
    def cell(c, v):
        try:
            return f"{float(v):.5g}" if c in ("converged", "paper_method") else str(v)
        except ValueError:
            return str(v)
    return [[cell(c, getattr(r, c)) for c in COLUMNS] for r in df.itertuples(index=False)]


def to_markdown(df):
    lines = ["| " + " | ".join(COLUMNS) + " |", "|" + "---|" * len(COLUMNS)]
    lines += ["| " + " | ".join(v.replace("|", "/") for v in row) + " |" for row in _cells(df)]
    return "\n".join(lines) + "\n"


VERDICT_COLOR = {"reproduced": "#e6f4e6", "paper_method_only": "#fff3c4", "not_reproduced": "#f9dede"}


def to_html(df):
    """The check as a self-contained HTML page (for the report): one row per quoted number,
    coloured by verdict, with a count of each verdict on top."""
    counts = df["verdict"].value_counts()
    summary = ", ".join(f"{counts.get(v, 0)} {v}" for v in VERDICT_COLOR)
    head = "".join(f"<th>{c}</th>" for c in COLUMNS)
    rows = "".join(
        f'<tr style="background:{VERDICT_COLOR.get(row[5], "#fff")}">'
        + "".join(f"<td>{escape(v)}</td>" for v in row) + "</tr>\n" for row in _cells(df))
    return ("<!DOCTYPE html>\n<html><head><meta charset=\"utf-8\"><title>Paper check</title><style>"
            "body{font-family:sans-serif;font-size:13px} table{border-collapse:collapse}"
            "td,th{border:1px solid #bbb;padding:3px 6px;vertical-align:top} th{background:#eee}"
            "td:nth-child(7){max-width:40em}</style></head><body>\n"
            f"<h2>Davis (2019): every quoted number, checked</h2>\n<p>{len(df)} numbers: {summary}. "
            "<i>converged</i>: the exact model (closed form or certified solver); <i>paper_method</i>: "
            "the paper's fixed-step RK2 read as the paper read it.</p>\n"
            f"<table>\n<tr>{head}</tr>\n{rows}</table>\n</body></html>\n")
