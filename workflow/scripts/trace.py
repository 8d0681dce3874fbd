from incline import traces

w = snakemake.wildcards
traces.run_to_file(
    bed_path=snakemake.input.bed, out_path=snakemake.output[0], D_mm=w.D, theta_deg=w.theta, Vi_cm_s=w.Vi,
    settings=snakemake.params.engine, run=snakemake.params.run, log_path=snakemake.log[0],
)
