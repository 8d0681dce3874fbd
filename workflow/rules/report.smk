# `snakemake --report results/report.html` collects every output marked with report() above.
report: "../report/workflow.rst"
