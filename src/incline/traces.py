"""Single dem3d trajectories for Figs. 10–12: launched from the sheet like a batch's balls.

Public: run_to_file.
"""
import logging

from incline import beds, dem3d, engines, provenance

def run_to_file(bed_path, out_path, D_mm, theta_deg, Vi_cm_s, settings, run, log_path):
    """One trajectory at the middle of the strip, rolling off the sheet at V_i, written atomically."""
    logging.basicConfig(filename=log_path, filemode="w", level=logging.INFO, format="%(asctime)s %(message)s")
    bed = beds.load(bed_path)
    D, theta, V_i = float(D_mm) / 1000, float(theta_deg), float(Vi_cm_s) / 100
    params = engines.params("dem3d", settings)
    pos, vel, omega = dem3d.launch_state(bed, D, V_i, bed.attrs["width"] / 2, params, theta)
    ds = dem3d.trace(bed, D, theta, pos, vel, omega, params, t_max=run["t_max_s"], sample_dt=run["sample_dt_s"])
    ds.attrs.update(provenance.attrs({"settings": settings, "run": run}, D=D, theta=theta, V_i=V_i))
    provenance.write_netcdf(ds, out_path)
    logging.info("trace D=%s mm theta=%s deg V_i=%s cm/s: %d samples, %d collisions", D_mm, theta_deg,
                 Vi_cm_s, ds.sizes.get("time", 0), ds.sizes.get("collision", 0))
