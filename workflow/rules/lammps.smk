# The paper's law in LAMMPS (stokescradle.lammps): the plugin and LAMMPS's stock wet set-up against
# the exact model on the paper's scenes; the plugin's C++ sources are inputs, so an edit reruns it.


rule lammps:
    input:
        script="workflow/scripts/lammps_study.py",
        compiled=rules.compile.output[0],
        package=package_sources("lammps.study", "plot_lammps", "io"),
        plugin=expand(
            "src/stokescradle/lammps/plugin/{name}",
            name=["pair_wet_davis.cpp", "pair_wet_davis.h", "wet_davis_plugin.cpp"],
        ),
        maps=expand("figures/{fig}.csv", fig=config["lammps"]["maps"]),
    output:
        csv="figures/lammps.csv",
        json="figures/lammps.json",
        pdf=report(
            "figures/lammps.pdf",
            caption="../report/lammps.rst",
            category="Beyond the paper",
        ),
    log:
        "figures/logs/lammps.log",
    benchmark:
        "figures/benchmarks/lammps.tsv"
    threads: 2
    resources:
        runtime=30,
        mem_mb=1000,
    params:
        cfg=config["lammps"],
        figures=config["figures"],
    script:
        "../scripts/lammps_study.py"


rule lammps_gas:
    input:
        script="workflow/scripts/lammps_gas.py",
        package=package_sources("lammps.gas", "plot_lammps", "io"),
        plugin=expand(
            "src/stokescradle/lammps/plugin/{name}",
            name=["pair_wet_davis.cpp", "pair_wet_davis.h", "wet_davis_plugin.cpp"],
        ),
    output:
        csv="figures/lammps_gas.csv",
        json="figures/lammps_gas.json",
        pdf=report(
            "figures/lammps_gas.pdf",
            caption="../report/lammps_gas.rst",
            category="Beyond the paper",
        ),
    log:
        "figures/logs/lammps_gas.log",
    benchmark:
        "figures/benchmarks/lammps_gas.tsv"
    threads: 2
    resources:
        runtime=30,
        mem_mb=1000,
    params:
        cfg=config["lammps_gas"],
    script:
        "../scripts/lammps_gas.py"
