# One rule per figure of the paper; each writes figures/figNN.{csv,json,pdf} through one script.
# A pairwise figure's table comes from the closed forms alone (stokescradle.closed_tables), so its
# rule neither waits for the compiled solver nor reruns when the solver changes. Outcome maps are
# scattered over chunks of their grid lines (config: chunks) and gathered by the figure's rule;
# chunked and unchunked tables are byte-identical.
for fig in FIGS:

    rule:
        name:
            fig
        input:
            **figure_inputs(fig),
            script="workflow/scripts/figure.py",
        output:
            csv=f"figures/{fig}.csv",
            json=f"figures/{fig}.json",
            pdf=report(
                f"figures/{fig}.pdf",
                caption="../report/figure.rst",
                category="Figures",
            ),
        log:
            f"figures/logs/{fig}.log",
        benchmark:
            f"figures/benchmarks/{fig}.tsv"
        threads: 1
        resources:
            runtime=30,
            mem_mb=1000,
        params:
            fig=fig,
            cfg=config["figures"][fig],
            solver=config["solver"],
            tables=(
                "stokescradle.closed_tables"
                if config["figures"][fig]["kind"] in CLOSED_KINDS
                else "stokescradle.figures"
            ),
        script:
            "../scripts/figure.py"


rule map_chunk:
    input:
        script="workflow/scripts/map_chunk.py",
        compiled=rules.compile.output[0],
        package=package_sources("figures", "io"),
    output:
        temp("figures/chunks/{fig}/{k}.csv"),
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
    params:
        cfg=lambda wc: config["figures"][wc.fig],
        solver=config["solver"],
        n=lambda wc: n_chunks(wc.fig),
    script:
        "../scripts/map_chunk.py"
