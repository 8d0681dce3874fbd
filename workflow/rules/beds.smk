# Rough beds: one monolayer of glued grains per entry of config["beds"].


rule bed:
    input:
        code=code("stages.bed"),
    output:
        bed="results/beds/{bed}.nc",
    params:
        name=lambda w: w.bed,
        bed=lambda w: plain(grid.bed_geometry(config, w.bed)),
    log:
        "logs/bed/{bed}.log",
    benchmark:
        "benchmarks/out/bed/{bed}.tsv"
    threads: 1
    resources:
        mem_mb=1500,
        runtime=15,
    script:
        "../scripts/bed.py"
