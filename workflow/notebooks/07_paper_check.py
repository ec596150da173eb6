# %% [markdown]
# # 7. The paper check: every quoted number, and the evidence for each verdict
#
# Davis (2019) quotes contact and separation times, outcome boundaries, critical Stokes numbers
# and gaps. The workflow recomputes each one twice, and this notebook reads the result
# (`figures/paper_check.csv`, built from `config/paper_numbers.yaml`):
#
# * **converged**: the exact model, from a closed form where the paper has one, else the
#   event-driven solver with a certified end (boundaries bisected, not read off a grid);
# * **paper_method**: the paper's own numerics as far as the text describes them, a fixed-step RK2
#   run to a fixed final time, with each boundary read off as the paper would.
#
# A quoted value $x_q$ given to $k$ decimals is **reproduced** when the converged value $x_c$
# rounds to it,
#
# $$|x_c - x_q| \le \tfrac12\,10^{-k} \quad (\text{the tolerance column; wider where the note says why}).$$
#
# One that only the paper's method gives is **paper_method_only**, an artefact of
# its numerics. One that neither gives is **not_reproduced**: a misprint or a parameter the text
# does not give, each with its evidence in the note.

# %%
import pandas as pd
from IPython.display import HTML, Markdown

from stokescradle.io import read_table
from stokescradle.plotting import Drawing

check = read_table("paper_check")
counts = check["verdict"].value_counts()
Markdown(f"**{len(check)} quoted numbers**: " + ", ".join(f"{n} {v}" for v, n in counts.items()) + ".")

# %%
fig = Drawing(figsize=(7.5, 3.0))
ax = fig.subplots()
colors = {"reproduced": "#4daf4a", "paper_method_only": "#ff7f00", "not_reproduced": "#e41a1c"}
sections = list(dict.fromkeys(check["id"].str.split(".").str[0]))
bottom = pd.Series(0, index=sections)
for verdict, color in colors.items():
    n = check[check["verdict"] == verdict].groupby(check["id"].str.split(".").str[0]).size()
    n = n.reindex(sections, fill_value=0)
    ax.bar(sections, n, bottom=bottom, color=color, label=verdict)
    bottom += n
ax.set(ylabel="quoted numbers", title="verdicts by figure or section of the paper")
ax.tick_params(axis="x", rotation=45, labelsize=8)
ax.legend(fontsize=8)
fig.tight_layout()
fig

# %% [markdown]
# ## Reproduced
#
# Quoted against converged, with the difference in units of the tolerance. The outcomes (FA, NC,
# ...) are compared as labels.

# %%
num = pd.to_numeric(check["converged"], errors="coerce")
q = pd.to_numeric(check["quoted"], errors="coerce")
tol = pd.to_numeric(check["tolerance"], errors="coerce")
table = check.assign(converged=num.map(lambda v: f"{v:.6g}").where(num.notna(), check["converged"]),
                     **{"difference / tolerance": ((num - q) / tol).map(lambda v: f"{v:+.2f}").where(num.notna(), "")})
cols = ["id", "source", "quoted", "converged", "difference / tolerance"]
HTML(table[check["verdict"] == "reproduced"][cols].to_html(index=False))

# %% [markdown]
# ## Artefacts of the paper's numerics, and numbers neither method gives
#
# Each row's note is the evidence: the converged value, what the fixed-step RK2 gives at the step
# and final time that explain the other quoted numbers, and what else was tried.

# %%
rest = check[check["verdict"] != "reproduced"]
Markdown("\n".join(f"* **{r.id}** ({r.source}), *{r.verdict}*: quoted {r.quoted}, converged {r.converged}, "
                   f"the paper's method {r.paper_method}. {r.note}" for r in rest.itertuples()))

# %% [markdown]
# ## Which step and final time did the paper use?
#
# The text gives neither. The workflow ran the paper's method over a grid of steps $\Delta t$ and
# final times $T$ (`figures/paper_method_scan.csv`) and counts, for each pair, how many quoted
# numbers it matches; the `paper_method` column above uses the reading set in
# `config/config.yaml` (`paper_method`). The longest $T$ reads the method's ultimate outcome,
# after the slow drift-back of the sequential maps has ended.

# %%
scan = read_table("paper_method_scan")
score = scan.groupby(["dt", "T"])["match"].agg(["sum", "count"]).reset_index()
grid = score.pivot(index="dt", columns="T", values="sum")
fig = Drawing(figsize=(5.0, 3.2))
ax = fig.subplots()
im = ax.imshow(grid.to_numpy(), cmap="Greens", aspect="auto")
for (i, j), v in pd.DataFrame(grid.to_numpy()).stack().items():
    ax.text(j, i, f"{int(v)}", ha="center", va="center", fontsize=9)
ax.set_xticks(range(grid.shape[1]), [f"{t:g}" for t in grid.columns])
ax.set_yticks(range(grid.shape[0]), [f"{d:g}" for d in grid.index])
ax.set(xlabel="final time T", ylabel=r"step $\Delta t$",
       title=f"quoted numbers matched by the RK2 reading (of {int(score['count'].iloc[0])})")
fig.colorbar(im, ax=ax)
fig.tight_layout()
fig

# %%
top = score[score["sum"] == score["sum"].max()]
long = scan[(scan["T"] == scan["T"].max()) & (scan["id"] == "fig14.St_FA_NC")]
Markdown("Most matches: " + ", ".join(f"$\\Delta t$ = {r.dt:g} with $T$ = {r.T:g}" for r in top.itertuples())
         + f" ({int(top['sum'].iloc[0])} of {int(top['count'].iloc[0])}). Figure 14's FA/NC boundary "
         f"({check.set_index('id').loc['fig14.St_FA_NC', 'source']}, quoted {long['quoted'].iloc[0]}), "
         f"the paper's method run to $T$ = "
         f"{long['T'].iloc[0]:g}: " + ", ".join(f"{float(r.paper_method):.4f} at $\\Delta t$ = {r.dt:g}"
                                                for r in long.itertuples())
         + "; its note (in the list above) gives the band over which that long-time outcome alternates.")
