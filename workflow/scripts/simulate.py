from incline import batches

w = snakemake.wildcards
batches.run_to_file(
    engine=w.engine, bed_name=w.bed, bed_path=snakemake.input.bed, out_path=snakemake.output[0],
    D_mm=w.D, theta_deg=w.theta, Xi_cm=w.Xi, batch=int(w.batch),
    batch_size=snakemake.params.batch_size, settings=snakemake.params.engine,
    global_seed=snakemake.params.seed, log_path=snakemake.log[0],
)
