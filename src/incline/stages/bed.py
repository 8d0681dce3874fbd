"""Stage bed: one rough bed, from its config entry (paper units) to a bed file (SI) with provenance.

inputs: none but code; outputs: bed; params: name (the bed's), bed (the config's beds.<name>).
"""
from incline import beds, provenance
from incline.stages._job import stage
from incline.units import si


@stage
def run(inputs, outputs, params, log):
    settings = params["bed"]
    bed = beds.generate(**si(settings))
    bed.attrs.update(provenance.attrs(settings, name=params["name"]))
    beds.save(bed, outputs["bed"])
    log.info("bed %s: %d grains, fraction %.4f", params["name"], bed.sizes["grain"], bed.attrs["fraction"])
    if "n_holes" in bed.attrs:
        log.info("bed %s: %d holes of radius %.3g mm cut %.2f%% of the base grains", params["name"],
                 bed.attrs["n_holes"], 1e3 * bed.attrs["hole_radius"], 100 * bed.attrs["grains_removed_fraction"])
