# Where DEM's pairwise models fail: the sequential-binary and soft-sphere models against the exact
# model on the scenes of the map figures, with the exact maps' bisected boundaries drawn over them.


rule pairwise_models:
    input:
        script="workflow/scripts/pairwise_models.py",
        compiled=rules.compile.output[0],
        package=package_sources("compare", "models", "plotting", "io"),
        maps=expand("figures/{fig}.csv", fig=config["pairwise_models"]["maps"]),
    output:
        csv="figures/pairwise_models.csv",
        pdf=report(
            "figures/pairwise_models.pdf",
            caption="../report/pairwise_models.rst",
            category="Beyond the paper",
        ),
    log:
        "figures/logs/pairwise_models.log",
    benchmark:
        "figures/benchmarks/pairwise_models.tsv"
    threads: 1
    resources:
        runtime=30,
        mem_mb=1000,
    params:
        cfg=config["pairwise_models"],
        figures=config["figures"],
        solver=config["solver"],
    script:
        "../scripts/pairwise_models.py"
