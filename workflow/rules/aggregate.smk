# Campaign cubes: a campaign's batches gathered over its own (D, theta, Xi) grid.


rule cube:
    input:
        batches=lambda w: batch_paths(w.campaign),
        code=sources("cubes", "provenance"),
    output:
        "results/cubes/{campaign}.nc",
    params:
        campaign=lambda w: plain(config["campaigns"][w.campaign]),
    log:
        "logs/cube/{campaign}.log",
    benchmark:
        "benchmarks/out/cube/{campaign}.tsv"
    threads: 1
    resources:
        mem_mb=1000,
        runtime=10,
    script:
        "../scripts/cube.py"
