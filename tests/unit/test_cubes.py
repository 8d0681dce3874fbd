"""A cube is the dense product of its campaign's points, each holding exactly its first n_balls balls."""
import numpy as np
import xarray as xr

from incline import cubes, output, records


def fake_batch(D, theta, Xi, batch, size, rng):
    balls = records.ball_dataset(
        stop_distance=rng.exponential(0.01, size), stop_time=rng.random(size),
        status=rng.integers(0, 2, size), n_collisions=rng.integers(1, 50, size),
        airborne_fraction=rng.random(size), mean_speed=rng.random(size))
    balls = balls.assign_coords(ball=batch * size + np.arange(size, dtype=np.int32))
    balls = balls.expand_dims(D=[D], theta=[theta], Xi=[Xi])
    balls["V_i"] = (("D", "theta", "Xi"), [[[0.1]]], {"units": "m s-1"})
    for name, units in (("D", "m"), ("theta", "degree"), ("Xi", "m")):
        balls[name].attrs["units"] = units
    return balls


def test_cube_is_dense_trimmed_and_padded(tmp_path):
    rng = np.random.default_rng(0)
    points = [(0.002, 2.0, 0.002), (0.002, 3.0, 0.002), (0.003, 2.0, 0.004)]  # not a full product
    batches = [fake_batch(*p, b, 4, rng) for p in points for b in (1, 0)]   # out of order on purpose
    cube = cubes.assemble(batches, n_balls=6, attrs={"campaign": "test"})
    assert dict(cube.sizes) == {"D": 2, "theta": 2, "Xi": 2, "ball": 6}
    assert cube["n_balls"].sum() == 6 * len(points)
    assert cube["V_i"].dims == ("D", "theta", "Xi")
    assert cube["n_balls"].sel(D=0.003, theta=3.0, Xi=0.004) == 0
    first = batches[1].isel(D=0, theta=0, Xi=0)
    np.testing.assert_array_equal(cube["stop_distance"].sel(D=0.002, theta=2.0, Xi=0.002)[:4],
                                  first["stop_distance"].values)
    path = tmp_path / "cube.nc"
    output.write_netcdf(cube, path, encoding=cubes.ENCODING)
    back = xr.load_dataset(path)
    assert np.isnan(back["status"].sel(D=0.003, theta=3.0, Xi=0.004)).all()
    assert set(np.unique(back["status"].values[~np.isnan(back["status"].values)])) <= {0, 1}
    assert back["stop_distance"].attrs["units"] == "m"
    assert back["status"].attrs["flag_meanings"] == "trapped escaped timeout error"


def test_cube_refuses_points_short_of_balls():
    rng = np.random.default_rng(1)
    batches = [fake_batch(0.002, 2.0, 0.002, 0, 4, rng)]
    try:
        cubes.assemble(batches, n_balls=5, attrs={})
    except ValueError as error:
        assert "fewer than n_balls" in str(error)
    else:
        raise AssertionError("a point short of balls was accepted")
