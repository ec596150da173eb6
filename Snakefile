# stokescradle: every figure of Davis (2019) and the check of the paper's quoted numbers.
from pathlib import Path
from snakemake.utils import min_version, validate

min_version("9.0")


include: "workflow/rules/common.smk"


# Snakemake's own message for a YAML syntax error names no line: read the file once ourselves.
load_yaml("config/config.yaml")


configfile: "config/config.yaml"


# JSON Schema's "number" admits .inf and .nan, and it cannot relate one key to another: before
# and after the schema, the package's own checks refuse both, naming the key path.
refuse_config(config_check.non_finite, config)
validate(config, "workflow/schemas/config.schema.yaml")
refuse_config(config_check.ranges, config)
refuse_config(config_check.check_scenes, config)


report: "workflow/report/workflow.rst"


FIGS = [f"fig{n:02d}" for n in range(3, 19)]


include: "workflow/rules/compile.smk"
include: "workflow/rules/figures.smk"
include: "workflow/rules/check.smk"
include: "workflow/rules/notebooks.smk"
include: "workflow/rules/methods.smk"
include: "workflow/rules/docs.smk"
include: "workflow/rules/models.smk"
include: "workflow/rules/chains.smk"
include: "workflow/rules/capillary.smk"
include: "workflow/rules/lammps.smk"


rule all:
    input:
        expand("figures/{fig}.{ext}", fig=FIGS, ext=["csv", "pdf", "json"]),
        "figures/paper_check.csv",
        "figures/paper_check.md",
        "figures/paper_check.html",
        expand("figures/tables/{table}.html", table=REPORT_TABLES),
        "figures/logs/docs_check.txt",
        "figures/pairwise_models.csv",
        "figures/pairwise_models.pdf",
        expand(
            "figures/{study}.{ext}",
            study=["lammps", "lammps_gas"],
            ext=["csv", "json", "pdf"],
        ),
        "figures/paper_method_scan.csv",
        expand(
            "figures/{study}.{ext}",
            study=["cradle", "striker", "wall"],
            ext=["csv", "json", "pdf"],
        ),
        expand(
            "figures/capillary_{study}.{ext}",
            study=["St_s", "map", "fig14"],
            ext=["csv", "json", "pdf"],
        ),
        expand(
            "figures/{study}.{ext}",
            study=["work_precision", "stability"],
            ext=["csv", "pdf"],
        ),
        expand("figures/notebooks/{name}.html", name=[p.stem for p in NOTEBOOKS]),
        "figures/logs/notebook_values.txt",
