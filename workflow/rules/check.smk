# The paper check: every quoted number, converged and with the paper's RK2; fails on a changed verdict.

rule paper_check:
    input:
        script="workflow/scripts/paper_check.py",
        numbers="config/paper_numbers.yaml",
        package=PACKAGE,
    output:
        csv="figures/paper_check.csv",
        md="figures/paper_check.md",
    params:
        solver=config["solver"],
        paper_method=config["paper_method"],
    log:
        "figures/logs/paper_check.log",
    benchmark:
        "figures/benchmarks/paper_check.tsv"
    threads: 1
    resources:
        runtime=30,
        mem_mb=1000,
    script:
        "../scripts/paper_check.py"


rule paper_method_scan:
    input:
        script="workflow/scripts/paper_method_scan.py",
        numbers="config/paper_numbers.yaml",
        package=PACKAGE,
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
        expand("figures/paper_method_scan/dt{dt}.csv", dt=config["paper_method_scan"]["dt"]),
    output:
        "figures/paper_method_scan.csv",
    log:
        "figures/logs/paper_method_scan.log",
    threads: 1
    run:
        import pandas as pd
        from stokescradle.io import write_csv
        write_csv(pd.concat([pd.read_csv(f) for f in input], ignore_index=True), output[0])
