# numba compiles the solver once, into its cache; every rule that runs the solver waits for this
# one instead of compiling it in each of its parallel jobs.
rule compile:
    input:
        script="workflow/scripts/compile.py",
        package=package_sources("runner", "rk2"),
    output:
        "figures/logs/compiled.txt",
    log:
        "figures/logs/compile.log",
    threads: 1
    resources:
        runtime=10,
        mem_mb=2000,
    message:
        "numba compiles the solver into its cache (once per change of its sources; about 40 s)"
    script:
        "../scripts/compile.py"
