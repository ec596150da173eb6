# One rule per figure of the paper; each writes figures/figNN.{csv,json,pdf} through one script.
# Outcome maps are scattered over chunks of their grid lines (config: chunks) and gathered by the
# figure's rule; chunked and unchunked tables are byte-identical.

def n_chunks(fig):
    return int(config["figures"][fig].get("chunks", 1))


def figure_rule(fig):
    rule:
        name: fig
        input:
            script="workflow/scripts/figure.py",
            compiled=rules.compile.output[0],
            package=package_sources("io"),
            parts=[f"figures/chunks/{fig}/{k}.csv" for k in range(n_chunks(fig))] if n_chunks(fig) > 1 else [],
        output:
            csv=f"figures/{fig}.csv",
            json=f"figures/{fig}.json",
            pdf=report(f"figures/{fig}.pdf", caption="../report/figure.rst", category="Figures"),
        params:
            fig=fig,
            cfg=config["figures"][fig],
            solver=config["solver"],
        log:
            f"figures/logs/{fig}.log",
        benchmark:
            f"figures/benchmarks/{fig}.tsv"
        threads: 1
        resources:
            runtime=30,
            mem_mb=1000,
        script:
            "../scripts/figure.py"


rule map_chunk:
    input:
        script="workflow/scripts/map_chunk.py",
        compiled=rules.compile.output[0],
        package=package_sources("io"),
    output:
        temp("figures/chunks/{fig}/{k}.csv"),
    params:
        cfg=lambda wc: config["figures"][wc.fig],
        solver=config["solver"],
        n=lambda wc: n_chunks(wc.fig),
    log:
        "figures/logs/chunks/{fig}_{k}.log",
    benchmark:
        "figures/benchmarks/chunks/{fig}_{k}.tsv"
    wildcard_constraints:
        fig="fig[0-9]+",
        k="[0-9]+",
    threads: 1
    resources:
        runtime=30,
        mem_mb=1000,
    script:
        "../scripts/map_chunk.py"


for _fig in FIGS:
    figure_rule(_fig)
