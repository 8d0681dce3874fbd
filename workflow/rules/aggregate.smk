# Campaign cubes: a campaign's batches gathered over its own (D, theta, Xi) grid.


rule cube:
    input:
        batches=lambda w: batch_paths(w.campaign),
        code=code("stages.cube"),
    output:
        cube="results/cubes/{campaign}.nc",
    params:
        name=lambda w: w.campaign,
        campaign=lambda w: plain(config["campaigns"][w.campaign]),
    log:
        "logs/cube/{campaign}.log",
    benchmark:
        "benchmarks/out/cube/{campaign}.tsv"
    threads: 1
    resources:
        mem_mb=4000,
        runtime=20,
    script:
        "../scripts/cube.py"
