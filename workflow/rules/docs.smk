# Numbers in the documentation that come from the build sit between markers
# (<!-- build:NAME --> ... <!-- /build:NAME -->, stokescradle.docblocks). docs_check fails the run
# when one is stale; `snakemake update_docs` rewrites them from the current tables.
DOCS = ["README.md"] + sorted(str(p) for p in Path("docs").glob("*.md"))


rule docs_check:
    input:
        script="workflow/scripts/docs.py",
        package=package_sources("docblocks", "io"),
        check="figures/paper_check.csv",
        scan="figures/paper_method_scan.csv",
        models="figures/pairwise_models.csv",
        lammps="figures/lammps.csv",
        capillary=[
            "figures/capillary_St_s.csv",
            "figures/capillary_map.csv",
            "figures/capillary_fig14.csv",
        ],
        docs=DOCS,
    output:
        "figures/logs/docs_check.txt",
    log:
        "figures/logs/docs_check.log",
    threads: 1
    params:
        mode="check",
    script:
        "../scripts/docs.py"


rule update_docs:
    input:
        script="workflow/scripts/docs.py",
        package=package_sources("docblocks", "io"),
        check="figures/paper_check.csv",
        scan="figures/paper_method_scan.csv",
        models="figures/pairwise_models.csv",
        lammps="figures/lammps.csv",
        capillary=[
            "figures/capillary_St_s.csv",
            "figures/capillary_map.csv",
            "figures/capillary_fig14.csv",
        ],
        docs=DOCS,
    output:
        touch("figures/logs/docs_updated.txt"),
    log:
        "figures/logs/docs_update.log",
    threads: 1
    params:
        mode="update",
    script:
        "../scripts/docs.py"
