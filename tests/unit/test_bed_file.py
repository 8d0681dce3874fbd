"""A bed's file name follows its generator settings only; the config check shares the engines' limits."""
from incline.config import bed_file

ENTRY = {"length_cm": 3, "width_cm": 1, "r_min_mm": 0.2, "r_max_mm": 0.25, "fraction": 0.8, "seed": 1}


def name(**edit):
    return bed_file({"beds": {"sand": {**ENTRY, **edit}}}, "sand")


def test_the_name_changes_with_any_generator_setting():
    assert name().startswith("results/beds/sand-") and name().endswith(".nc")
    assert len({name(), name(seed=2), name(fraction=0.7), name(height_jitter_mm=0.05)}) == 4


def test_defaults_spelled_out_integers_as_floats_and_contact_properties_keep_the_name():
    assert name(height_jitter_mm=0.0, second_layer_fraction=0.0) == name()
    assert name(length_cm=3.0) == name()
    assert name(contact={"e_n": 0.5}) == name()


def test_the_config_check_uses_the_kernels_overlap_limit():
    from incline import config
    from incline.dem3d import api
    assert config._MAX_OVERLAP == api.OVERLAP_MAX
