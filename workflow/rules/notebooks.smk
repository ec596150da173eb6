# Every literate notebook, executed top to bottom (a failing cell fails the run, each cell within
# the time limit) and rendered to HTML for the report. A notebook's inputs are the tables its source
# reads (notebook_tables in common.smk: its read_table / read_figure calls), so a table's change
# reruns only the notebooks that draw it, and one notebook asked for builds only what it reads.
NOTEBOOKS = sorted(Path("workflow/notebooks").glob("*.py"))


rule notebook:
    input:
        script="workflow/scripts/render_notebook.py",
        notebook="workflow/notebooks/{name}.py",
        compiled=rules.compile.output[0],
        package=sorted(str(p) for p in PACKAGE.rglob("*.py")),  # a notebook may call any of it
        tables=notebook_tables,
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


# No converged value of the paper check typed into a notebook's source (prose takes them from the
# build): one check of every source against the check's table, so that a notebook that does not
# read the check need not wait for it.
rule notebook_values:
    input:
        script="workflow/scripts/notebook_values.py",
        notebooks=[str(p) for p in NOTEBOOKS],
        check="figures/paper_check.csv",
        package=package_sources("render"),
    output:
        "figures/logs/notebook_values.txt",
    log:
        "figures/logs/notebook_values.log",
    threads: 1
    script:
        "../scripts/notebook_values.py"
