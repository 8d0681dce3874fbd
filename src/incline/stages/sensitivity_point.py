"""Stage sensitivity_point: one point of the sensitivity map (the default, or one parameter's step),
its balls simulated with the calibration's machinery and common random numbers.

inputs: bed (the point's); outputs: point; params: point (calibration.sensitivity.point_params).
"""
from incline import beds, output, provenance
from incline.calibration import sensitivity
from incline.calibration import stage as calibration
from incline.stages._job import stage


@stage
def run(inputs, outputs, params, log):
    point = params["point"]
    bed = beds.load(inputs["bed"])
    ds = sensitivity.run_point(bed, point)
    ds.attrs.update(provenance.attrs({"point": point, "bed_config_hash": bed.attrs.get("config_hash", "")},
                                     seed=int(point["seed"]), engine=calibration.ENGINE, bed=point["bed"]))
    output.write_netcdf(ds, outputs["point"], encoding={"status": {"_FillValue": calibration.STATUS_FILL}})
    log.info("%s: %s", point["name"], ", ".join(f"{k} {float(ds[k]):.4g}" for k in point["metrics"]))
