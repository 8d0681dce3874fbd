"""Stage sensitivity_gather: the map from every point: jacobian.nc, the heatmap and summary.md.

inputs: points, paper (config/paper_values.yaml); outputs: jacobian, heatmap, summary;
params: sensitivity (calibration.sensitivity.gather_settings).
"""
import yaml

from incline import figures, output, provenance
from incline.calibration import sensitivity
from incline.figures import sensitivity_map
from incline.inputs import load_netcdf
from incline.stages._job import paths, stage


@stage
def run(inputs, outputs, params, log):
    settings = params["sensitivity"]
    stored = {}
    for path in paths(inputs["points"]):
        ds = load_netcdf(path, "sensitivity point")
        stored[ds.attrs["point"]] = ds
    paper_values = yaml.safe_load(open(inputs["paper"]).read())
    jacobian = sensitivity.jacobian_dataset(stored, settings, paper_values)
    hashes = sorted(ds.attrs.get("config_hash", "") for ds in stored.values())
    jacobian.attrs.update(provenance.attrs({"sensitivity": settings, "points": hashes}))
    output.write_netcdf(jacobian, outputs["jacobian"])
    figures.save(sensitivity_map.plot(jacobian), outputs["heatmap"])
    uncovered = sorted((settings.get("not_covered") or {}).items())
    output.write_text(outputs["summary"], sensitivity.summary_markdown(jacobian, uncovered))
    log.info("%d rows x %d parameters from %d points", jacobian.sizes["row"], jacobian.sizes["parameter"], len(stored))
