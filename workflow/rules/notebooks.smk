# Every literate notebook, executed top to bottom (a failing cell fails the run, each cell within
# the time limit) and rendered to HTML for the report.
NOTEBOOKS = sorted(Path("workflow/notebooks").glob("*.py"))


rule notebook:
    input:
        script="workflow/scripts/render_notebook.py",
        notebook="workflow/notebooks/{name}.py",
        compiled=rules.compile.output[0],
        package=sorted(str(p) for p in PACKAGE.rglob("*.py")),  # a notebook may call any of it
        tables=expand("figures/{fig}.csv", fig=FIGS),
        studies=expand("figures/{study}.csv", study=("work_precision", "stability")),
        check="figures/paper_check.csv",
        beyond="figures/pairwise_models.csv",
        lammps=expand(
            "figures/{study}.{ext}",
            study=("lammps", "lammps_gas"),
            ext=("csv", "json"),
        ),
        chains=expand(
            "figures/{study}.{ext}",
            study=("cradle", "striker", "wall"),
            ext=("csv", "json"),
        ),
    output:
        report(
            "figures/notebooks/{name}.html",
            caption="../report/notebook.rst",
            category="Notebooks",
        ),
    log:
        "figures/logs/notebooks/{name}.log",
    benchmark:
        "figures/benchmarks/notebooks/{name}.tsv"
    threads: 1
    resources:
        runtime=5,
        mem_mb=1000,
    params:
        cell_timeout=config["notebooks"]["cell_timeout"],
        timeout=config["notebooks"]["timeout"],
        figures=lambda wc: config["notebooks"]["parts"][wc.name]["figures"],
    script:
        "../scripts/render_notebook.py"
