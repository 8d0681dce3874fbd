# Rough beds: one monolayer of glued grains per entry of config["beds"].


rule bed:
    input:
        code=code("stages.bed"),
    output:
        bed="results/beds/{bed}-{bed_key}.nc",
    log:
        "logs/bed/{bed}-{bed_key}.log",
    benchmark:
        "benchmarks/out/bed/{bed}-{bed_key}.tsv"
    priority: PRIORITY_FIRST
    threads: 1
    resources:
        mem_mb=1500,
        runtime=15,
    params:
        name=lambda w: w.bed,
        bed=bed_settings,
    script:
        "../scripts/bed.py"
