# The paper check: every quoted number, converged and with the paper's RK2 (the entries dealt
# round-robin over `paper_check.chunks` jobs, gathered into one table); the gather fails the run
# when a verdict differs from its `expect`.
PAPER_NUMBERS = load_yaml("config/paper_numbers.yaml")
refuse_config(config_check.non_finite, PAPER_NUMBERS, "config/paper_numbers.yaml")
validate({"entries": PAPER_NUMBERS}, "../schemas/paper_numbers.schema.yaml")
CHECK_CHUNKS = int(config["paper_check"]["chunks"])


rule paper_check_part:
    input:
        script="workflow/scripts/paper_check_part.py",
        numbers="config/paper_numbers.yaml",
        compiled=rules.compile.output[0],
        package=package_sources("check", "io"),
    output:
        temp("figures/paper_check/part{k}.json"),
    log:
        "figures/logs/paper_check/part{k}.log",
    benchmark:
        "figures/benchmarks/paper_check/part{k}.tsv"
    wildcard_constraints:
        k="[0-9]+",
    threads: 1
    resources:
        runtime=20,
        mem_mb=500,
    params:
        entries=lambda wc: PAPER_NUMBERS[int(wc.k) :: CHECK_CHUNKS],
        solver=config["solver"],
        paper_method=config["paper_method"],
    script:
        "../scripts/paper_check_part.py"


rule paper_check:
    input:
        script="workflow/scripts/paper_check.py",
        numbers="config/paper_numbers.yaml",
        package=package_sources("checktable", "io"),
        parts=expand("figures/paper_check/part{k}.json", k=range(CHECK_CHUNKS)),
    output:
        csv="figures/paper_check.csv",
        md="figures/paper_check.md",
        html=report(
            "figures/paper_check.html",
            caption="../report/check.rst",
            category="Paper check",
        ),
    log:
        "figures/logs/paper_check.log",
    threads: 1
    resources:
        runtime=5,
        mem_mb=500,
    script:
        "../scripts/paper_check.py"


rule paper_method_scan:
    input:
        script="workflow/scripts/paper_method_scan.py",
        numbers="config/paper_numbers.yaml",
        compiled=rules.compile.output[0],
        package=package_sources("check", "io"),
    output:
        "figures/paper_method_scan/dt{dt}.csv",
    log:
        "figures/logs/paper_method_scan_dt{dt}.log",
    benchmark:
        "figures/benchmarks/paper_method_scan_dt{dt}.tsv"
    threads: 1
    resources:
        runtime=30,
        mem_mb=1000,
    params:
        solver=config["solver"],
        T=config["paper_method_scan"]["T"],
    script:
        "../scripts/paper_method_scan.py"


rule paper_method_scan_table:
    input:
        script="workflow/scripts/gather_csv.py",
        package=package_sources("io"),
        parts=expand(
            "figures/paper_method_scan/dt{dt}.csv",
            dt=config["paper_method_scan"]["dt"],
        ),
    output:
        "figures/paper_method_scan.csv",
    log:
        "figures/logs/paper_method_scan.log",
    threads: 1
    script:
        "../scripts/gather_csv.py"


# The tables of the check in the report: a CSV report item only downloads (Snakemake's report
# shows HTML, images and PDFs), so each is shown as an HTML page of its cells as stored.
REPORT_TABLES = {
    "paper_check": (
        "The paper check as a tidy table (the rows of paper_check.html, numbers at full "
        "precision), for reuse in scripts."
    ),
    "paper_method_scan": (
        "The paper's fixed-step RK2 read at every step dt and final time T of the scan: "
        "for each quoted number, its value and whether it matches."
    ),
}


rule table_view:
    input:
        script="workflow/scripts/table_view.py",
        package=package_sources("io"),
        csv="figures/{table}.csv",
    output:
        report(
            "figures/tables/{table}.html",
            caption="../report/table.rst",
            category="Paper check",
        ),
    log:
        "figures/logs/tables/{table}.log",
    wildcard_constraints:
        table="|".join(REPORT_TABLES),
    threads: 1
    params:
        about=lambda wc: REPORT_TABLES[wc.table],
    script:
        "../scripts/table_view.py"
