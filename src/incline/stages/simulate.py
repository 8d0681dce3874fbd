"""Stage simulate: consecutive batches of balls at one point of a campaign's grid, from the bed to one file.

inputs: bed; outputs: batch; params: engine, bed (its name), point (D_mm, theta_deg, Xi_cm as they
appear in the path, batch: the first batch, batches: how many), settings (the config's
engines.<engine>), batch_size, seed (global). Each batch's random stream comes from the point as
written in the path and its own index (incline.seeds), whichever job runs it.
"""
from incline import batches, beds, output, provenance, seeds
from incline.stages._job import stage
from incline.units import si


@stage
def run(inputs, outputs, params, log):
    engine, point, settings = params["engine"], params["point"], params["settings"]
    bed = beds.load(inputs["bed"])
    def seed_of(batch):
        return seeds.batch_seed(params["seed"], engine, params["bed"], point["D_mm"], point["theta_deg"],
                                point["Xi_cm"], batch)

    where = si(point)
    balls = batches.simulate_run(engine, bed, where["D"], where["theta"], where["Xi"], int(point["batch"]),
                                 int(point["batches"]), int(params["batch_size"]), settings, seed_of)
    config_slice = {"engine": engine, "settings": settings, "batch_size": params["batch_size"],
                    "seed": params["seed"],
                    "bed": {"name": params["bed"], "config_hash": bed.attrs.get("config_hash", "")}}
    balls.attrs.update(provenance.attrs(config_slice, seed=int(params["seed"]), engine=engine, bed=params["bed"]))
    output.write_netcdf(balls, outputs["batch"])
