# The paper check: every quoted number, converged and with the paper's RK2 (the entries dealt
# round-robin over `paper_check.chunks` jobs, gathered into one table); the gather fails the run
# when a verdict differs from its `expect`.
import yaml

with open("config/paper_numbers.yaml") as _fh:
    PAPER_NUMBERS = yaml.safe_load(_fh)
CHECK_CHUNKS = int(config["paper_check"]["chunks"])


rule paper_check_part:
    input:
        script="workflow/scripts/paper_check_part.py",
        numbers="config/paper_numbers.yaml",
        compiled=rules.compile.output[0],
        package=package_sources("check"),
    output:
        temp("figures/paper_check/part{k}.json"),
    params:
        entries=lambda wc: PAPER_NUMBERS[int(wc.k)::CHECK_CHUNKS],
        solver=config["solver"],
        paper_method=config["paper_method"],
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
    script:
        "../scripts/paper_check_part.py"


rule paper_check:
    input:
        script="workflow/scripts/paper_check.py",
        numbers="config/paper_numbers.yaml",
        parts=expand("figures/paper_check/part{k}.json", k=range(CHECK_CHUNKS)),
    output:
        csv=report("figures/paper_check.csv", caption="../report/check_csv.rst", category="Paper check"),
        md="figures/paper_check.md",
        html=report("figures/paper_check.html", caption="../report/check.rst", category="Paper check"),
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
        package=package_sources("check"),
    output:
        "figures/paper_method_scan/dt{dt}.csv",
    params:
        solver=config["solver"],
        T=config["paper_method_scan"]["T"],
    log:
        "figures/logs/paper_method_scan_dt{dt}.log",
    benchmark:
        "figures/benchmarks/paper_method_scan_dt{dt}.tsv"
    threads: 1
    resources:
        runtime=30,
        mem_mb=1000,
    script:
        "../scripts/paper_method_scan.py"


rule paper_method_scan_table:
    input:
        script="workflow/scripts/gather_csv.py",
        parts=expand("figures/paper_method_scan/dt{dt}.csv", dt=config["paper_method_scan"]["dt"]),
    output:
        "figures/paper_method_scan.csv",
    log:
        "figures/logs/paper_method_scan.log",
    threads: 1
    script:
        "../scripts/gather_csv.py"
