# Capillary bridges (§6.1, stokescradle.capillary): St_s against Ca, and the maps of figures 8 and
# 14 at finite Ca against the paper's. One rule per figure, all through one script; a map's grid,
# bisection and scene are its paper figure's (config: figures), Ca one more parameter.
for study in ["St_s", "map", "fig14"]:

    rule:
        name:
            f"capillary_{study}"
        input:
            script="workflow/scripts/capillary_study.py",
            compiled=rules.compile.output[0],
            package=package_sources("capillary", "plot_capillary", "io"),
        output:
            csv=f"figures/capillary_{study}.csv",
            json=f"figures/capillary_{study}.json",
            pdf=report(
                f"figures/capillary_{study}.pdf",
                caption="../report/capillary.rst",
                category="Beyond the paper",
            ),
        log:
            f"figures/logs/capillary_{study}.log",
        benchmark:
            f"figures/benchmarks/capillary_{study}.tsv"
        threads: 1
        resources:
            runtime=30,
            mem_mb=1000,
        params:
            study=study,
            cfg=config["capillary"][study],
            figures={
                f: config["figures"][f]
                for f in [config["capillary"][study].get("figure")]
                if f
            },
            solver=config["solver"],
        script:
            "../scripts/capillary_study.py"
