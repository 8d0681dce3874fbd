# Campaign cubes: a campaign's batches gathered over its own (D, theta, Xi) grid.


rule cube:
    input:
        batches=lambda w: batch_paths(w.campaign),
        code=code("stages.cube"),
    output:
        cube="results/cubes/{campaign}.nc",
    log:
        "logs/cube/{campaign}.log",
    benchmark:
        "benchmarks/out/cube/{campaign}.tsv"
    priority: PRIORITY_SOON
    threads: 1
    resources:
        mem_mb=4000,
        runtime=20,
    params:
        name=lambda w: w.campaign,
        campaign=lambda w: plain(config["campaigns"][w.campaign]),
    script:
        "../scripts/cube.py"
