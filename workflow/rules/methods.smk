# Speed against accuracy (work-precision) and where the methods fail (stability).


rule methods_study:
    input:
        script="workflow/scripts/methods.py",
        compiled=rules.compile.output[0],
        package=package_sources("precision", "scipy_stepper", "plotting", "io"),
    output:
        csv="figures/{study}.csv",
        pdf=report(
            "figures/{study}.pdf", caption="../report/method.rst", category="Methods"
        ),
    log:
        "figures/logs/{study}.log",
    benchmark:
        "figures/benchmarks/{study}.tsv"
    wildcard_constraints:
        study="work_precision|stability",
    threads: 1
    resources:
        runtime=30,
        mem_mb=1000,
    params:
        study=lambda wc: wc.study,
        repeats=config["methods"]["repeats"],
        caption=lambda wc: config["methods"][wc.study]["caption"],
    script:
        "../scripts/methods.py"
