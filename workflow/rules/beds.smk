# Rough beds: one monolayer of glued grains per entry of config["beds"].


rule bed:
    input:
        code=sources("beds", "bedfile", "provenance"),
    output:
        "results/beds/{bed}.nc",
    params:
        bed=lambda w: plain(grid.bed_geometry(config, w.bed)),
    log:
        "logs/bed/{bed}.log",
    benchmark:
        "benchmarks/out/bed/{bed}.tsv"
    threads: 1
    resources:
        mem_mb=1500,
        runtime=10,
    script:
        "../scripts/bed.py"
