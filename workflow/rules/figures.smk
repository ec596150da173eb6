# One rule per figure of the paper; each writes figures/figNN.{csv,json,pdf} through one script.

def figure_rule(fig):
    rule:
        name: fig
        input:
            script="workflow/scripts/figure.py",
            package=package_sources("io"),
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


for _fig in FIGS:
    figure_rule(_fig)
