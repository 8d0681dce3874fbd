"""Stage calibration_gather: every calibration point in one file, the loss figure, and the best point
as a config fragment whose comment names the run.

inputs: points; outputs: points, loss, best; params: calibration (the config's calibration section).
"""
import datetime

from incline import figures, output, provenance
from incline.calibration import stage as calibration
from incline.figures import calibration_loss
from incline.inputs import load_netcdf
from incline.stages._job import paths, stage


@stage
def run(inputs, outputs, params, log):
    settings = params["calibration"]
    points = calibration.gather([load_netcdf(path, "calibration point") for path in paths(inputs["points"])])
    point_hashes = sorted(str(h) for h in points["config_hash"].values)
    points.attrs.update(provenance.attrs({"calibration": settings, "points": point_hashes}))
    output.write_netcdf(points, outputs["points"],
                        encoding={"status": {"_FillValue": calibration.STATUS_FILL, "dtype": "int8"}})
    figures.save(calibration_loss.plot(points, settings["metrics"]), outputs["loss"])
    run = {"date": datetime.datetime.now(datetime.UTC).strftime("%Y-%m-%d %H:%M UTC"),
           "config_hash": points.attrs["config_hash"], "git_commit": points.attrs["git_commit"]}
    text = calibration.best_fragment(points, settings["bed"], run)
    output.write_text(outputs["best"], text)
    log.info("%d points; best:\n%s", points.sizes["point"], text)
