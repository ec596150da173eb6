# Read by Snakemake 9 on every run from the repository root (profiles/default next to the
# Snakefile is where it looks; --workflow-profile none turns it off). A failed job prints its log,
# which holds its traceback; a run interrupted by Ctrl-C is picked up by a plain rerun, its
# incomplete outputs redone (after kill -9, release the stale lock once: snakemake --unlock). The
# job blocks are not echoed: the progress lines say how far the run is, figures/logs/ what each
# job did. The report's stylesheet starts its main panel at the top (workflow/report/report.css).
show-failed-logs: true
rerun-incomplete: true
quiet:
  - rules
  - host
report-stylesheet: workflow/report/report.css
