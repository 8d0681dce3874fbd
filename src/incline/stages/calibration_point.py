"""Stage calibration_point: one candidate of the calibration, simulated and scored by the fixed protocol.

inputs: bed (the candidate's); outputs: point; params: point (calibration.stage.point_params).
"""
from incline import beds, output, provenance
from incline.calibration import stage as calibration
from incline.stages._job import stage


@stage
def run(inputs, outputs, params, log):
    point = params["point"]
    bed = beds.load(inputs["bed"])
    ds = calibration.run_point(bed, point)
    ds.attrs.update(provenance.attrs({"point": point, "bed_config_hash": bed.attrs.get("config_hash", "")},
                                     seed=int(point["seed"]), engine=calibration.ENGINE, bed=point["bed"]))
    output.write_netcdf(ds, outputs["point"], encoding={"status": {"_FillValue": calibration.STATUS_FILL}})
