"""config/paper.yaml is an overlay: the paper run takes the default's beds and engines, with the paper's statistics."""
import json

import yaml

from conftest import snakemake

DUMP = '\nimport json\nopen("merged_config.json", "w").write(json.dumps(config))\n'


def merged_config(workdir, *args):
    """The config the rules see, as Snakemake merged it (dumped while it parses the Snakefile)."""
    snakemake(workdir, "-n", "results/figures/fig01_stopping_histograms.png", *args)   # --configfile takes every word after it
    return json.loads((workdir / "merged_config.json").read_text())


def test_paper_run_uses_the_default_beds_and_engines(workflow_copy):
    with open(workflow_copy / "Snakefile", "a") as handle:
        handle.write(DUMP)
    overlay = yaml.safe_load((workflow_copy / "config" / "paper.yaml").read_text())
    assert not {"beds", "engines", "figures", "traces"} & set(overlay)
    default = merged_config(workflow_copy)
    paper = merged_config(workflow_copy, "--configfile", "config/paper.yaml")
    for section in ("beds", "engines", "traces", "figures", "seed"):
        assert paper[section] == default[section], section
    assert paper["batch_size"] == overlay["batch_size"]     # bigger batches, fewer jobs: the only setting it changes
    assert set(paper["campaigns"]) == set(default["campaigns"])
    for name, campaign in paper["campaigns"].items():
        ours = overlay["campaigns"].get(name, {})
        # keys the overlay names are the paper's, every other key is the default's
        assert campaign == default["campaigns"][name] | ours, name
    assert paper["campaigns"]["histograms"]["n_balls"] == 700
    assert paper["fit"] == default["fit"] | {"n_boot": 1000}
