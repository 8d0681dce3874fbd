"""Stage trace: one ball's sampled trajectory (Figs. 10-12), launched from the sheet at V_i.

inputs: bed; outputs: trace; params: engine, point (D_mm, theta_deg, V_i_cm_s as in the path),
settings (the config's engines.<engine>), run (t_max_s, sample_dt_s of the trace set).
"""
from incline import beds, engines, output, provenance
from incline.stages._job import stage
from incline.units import si


@stage
def run(inputs, outputs, params, log):
    bed = beds.load(inputs["bed"])
    where, run = si(params["point"]), si(params["run"])
    ds = engines.trace(params["engine"], bed, where["D"], where["theta"], where["V_i"], params["settings"],
                       t_max=run["t_max"], sample_dt=run["sample_dt"])
    ds.attrs.update(provenance.attrs({"settings": params["settings"], "run": params["run"]},
                                     D=where["D"], theta=where["theta"], V_i=where["V_i"]))
    output.write_netcdf(ds, outputs["trace"])
    log.info("%d samples, %d collisions", ds.sizes.get("time", 0), ds.sizes.get("collision", 0))
