"""Stage fit: a campaign's cube to its fit file (per-point and across-point statistics).

inputs: cube; outputs: fit; params: fit (the config's fit section).
"""

from incline import fit, output, provenance
from incline.inputs import load_netcdf
from incline.stages._job import stage
from incline.units import si


@stage
def run(inputs, outputs, params, log):
    cube = load_netcdf(inputs["cube"], "cube")
    result = fit.fit_campaign(cube, si(params["fit"]))
    result.attrs.update(provenance.attrs(params["fit"], campaign=cube.attrs.get("campaign", "")))
    output.write_netcdf(result, outputs["fit"])
    log.info("fit %s: %s", cube.attrs.get("campaign", ""), dict(result.sizes))
