"""Stage cube: a campaign's batch files gathered into its cube.

inputs: batches; outputs: cube; params: name (the campaign's), campaign (the config's campaigns.<name>).
"""
from incline import cubes, output, provenance
from incline.inputs import load_netcdf
from incline.stages._job import paths, stage


@stage
def run(inputs, outputs, params, log):
    name, campaign = params["name"], params["campaign"]
    batches = [load_netcdf(path, "batch", cubes.BATCH_VARIABLES) for path in paths(inputs["batches"])]
    attrs = provenance.attrs(campaign, campaign=name, engine=campaign["engine"], bed=campaign["bed"],
                             seed=batches[0].attrs["seed"])
    cube = cubes.assemble(batches, campaign["n_balls"], attrs)
    output.write_netcdf(cube, outputs["cube"], encoding=cubes.ENCODING)
    log.info("cube %s: %s from %d batches", name, dict(cube.sizes), len(batches))
