# The project's chain studies (stokescradle.chains): the wet Newton's cradle, a striker of another
# size on two equal targets, a sphere against a wall. One rule per figure, all through one script.
for study in ["cradle", "striker", "wall"]:

    rule:
        name:
            study
        input:
            script="workflow/scripts/chain_study.py",
            compiled=rules.compile.output[0],
            package=package_sources("chains", "plot_chains", "io"),
        output:
            csv=f"figures/{study}.csv",
            json=f"figures/{study}.json",
            pdf=report(
                f"figures/{study}.pdf",
                caption="../report/chains.rst",
                category="Beyond the paper",
            ),
        log:
            f"figures/logs/{study}.log",
        benchmark:
            f"figures/benchmarks/{study}.tsv"
        threads: 1
        resources:
            runtime=30,
            mem_mb=1000,
        params:
            study=study,
            cfg=config["chains"][study],
            solver=config["solver"],
        script:
            "../scripts/chain_study.py"
