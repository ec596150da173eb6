"""`snakemake --lint` must say nothing but its conda/container remark: this workflow's environment
is the hash-pinned lock (README, "Why no conda"). Exit 1, printing the lints, otherwise."""
import re
import subprocess
import sys

ACCEPTED = "Specify a conda environment or container for each rule."
out = subprocess.run(["snakemake", "--lint"], capture_output=True, text=True)
text = out.stdout + out.stderr
lints = re.findall(r"^\s*\* (.+?):?$", text, flags=re.M)
other = sorted({t for t in lints if t.rstrip(":") != ACCEPTED.rstrip(":")})
if other or "Error" in text:
    print(text)
    sys.exit(f"snakemake --lint: {len(other)} lint(s) beyond the conda/container remark: {other}")
print(f"snakemake --lint: {len(lints)} remark(s), all '{ACCEPTED}'")
