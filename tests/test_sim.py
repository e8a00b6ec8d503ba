"""The simulator's physics: symmetry, determinism, stiffness, contact, and its errors."""

from __future__ import annotations

import numpy as np
import pandas as pd
import pytest

from hapnb.schema import sensor_columns_of, validate_grasp_frame
from hapnb.sim import Noise, get_hand, load_catalogue, simulate_grasps

ANGLES = [float(a) for a in range(0, 360, 10)]


def _shapes_catalogue(tmp_path):
    text = f"""
name = "test-shapes"
[poses]
heights_mm = [0.0]
angles_deg = {ANGLES}
pose_id = "angle"
[materials]
hard = {{ stiffness_kpa = 1.0e6, friction = 0.5, density = 500.0 }}
[shapes]
circle = {{ shape = "circle", r = 27 }}
[[objects]]
id = "circle"
material = "hard"
sections = ["circle"]
"""
    path = tmp_path / "shapes.toml"
    path.write_text(text)
    return path


def _tactile(frame):
    return frame[[c for c in sensor_columns_of(frame) if "angle" not in c]].to_numpy()


def _by_angle(frame):
    return {round(a) % 360: row for a, row in zip(frame["angle"], _tactile(frame), strict=True)}


def _same(a, b, scale):
    return np.max(np.abs(a - b)) <= 0.02 * scale + 1e-9


@pytest.fixture(scope="module")
def beams():
    return simulate_grasps("beams-table1", "soft-gripper")


def test_circle_reads_the_same_at_every_angle(tmp_path):
    frame = simulate_grasps(_shapes_catalogue(tmp_path), "reflex-takktile")
    readings = frame[sensor_columns_of(frame)].to_numpy()
    assert np.abs(readings).max() > 0  # something is touched
    np.testing.assert_allclose(
        readings, np.broadcast_to(readings[0], readings.shape), atol=0.02 * np.abs(readings).max()
    )


@pytest.mark.parametrize(
    ("beam", "period"), [("SQ51", 90), ("PLUS50", 90), ("PLUS75", 90), ("I50", 180), ("I75", 180)]
)
def test_symmetric_sections_repeat(beams, beam, period):
    rows = _by_angle(beams[beams["object"] == beam])
    scale = max(np.abs(r).max() for r in rows.values())
    for angle, reading in rows.items():
        assert _same(reading, rows[(angle + period) % 360], scale), (beam, angle)


@pytest.mark.parametrize("beam", ["SQ51", "PLUS50", "I50", "I75", "L50", "L75", "T50", "T75"])
def test_sections_do_not_repeat_below_their_period(beams, beam):
    period = {"SQ51": 90, "PLUS50": 90, "I50": 180, "I75": 180}.get(beam, 360)
    rows = _by_angle(beams[beams["object"] == beam])
    scale = max(np.abs(r).max() for r in rows.values())
    for shift in range(10, period, 10):
        assert any(not _same(r, rows[(a + shift) % 360], scale) for a, r in rows.items()), (
            beam,
            shift,
        )


def test_zero_noise_is_deterministic_and_seed_repeats():
    kw = {"objects": [5, 18], "poses": [1, 2, 5], "repeats": 3}
    a = simulate_grasps("xia2021-objects", "reflex-takktile", seed=1, **kw)
    b = simulate_grasps("xia2021-objects", "reflex-takktile", seed=2, **kw)
    pd.testing.assert_frame_equal(a, b)
    noise = Noise(orientation_error=20, sensor_noise=5, encoder_noise=0.5, jitter_angle=1)
    c = simulate_grasps("xia2021-objects", "reflex-takktile", seed=7, noise=noise, **kw)
    d = simulate_grasps("xia2021-objects", "reflex-takktile", seed=7, noise=noise, **kw)
    e = simulate_grasps("xia2021-objects", "reflex-takktile", seed=8, noise=noise, **kw)
    pd.testing.assert_frame_equal(c, d)
    assert not c.equals(e)


def test_generator_argument_is_used():
    noise = Noise(sensor_noise=3)
    a = simulate_grasps(
        "xia2021-objects",
        "reflex-takktile",
        objects=[1],
        poses=[1],
        noise=noise,
        seed=np.random.default_rng(3),
    )
    b = simulate_grasps(
        "xia2021-objects", "reflex-takktile", objects=[1], poses=[1], noise=noise, seed=3
    )
    pd.testing.assert_frame_equal(a, b)


def test_stiffer_gives_higher_pressure_and_same_joint_angles():
    frame = simulate_grasps("xia2021-objects", "reflex-takktile", objects=[11, 12], poses=[1])
    soft, hard = (frame[frame["object"] == o] for o in (11, 12))
    angles = [c for c in sensor_columns_of(frame) if c.endswith("_angle")]
    np.testing.assert_array_equal(soft[angles].to_numpy(), hard[angles].to_numpy())
    p_soft, p_hard = _tactile(soft)[0], _tactile(hard)[0]
    touched = p_soft > 0
    assert touched.any()
    assert np.all(p_hard[touched] > p_soft[touched])
    np.testing.assert_array_equal(p_hard > 0, touched)  # same contacts, higher pressure


def test_no_contact_reads_zero():
    # Object 11 (a ball) does not reach height 2: the fingers close on air.
    frame = simulate_grasps("xia2021-objects", "reflex-takktile", objects=[11], poses=[5, 6])
    assert np.all(_tactile(frame) == 0)
    # On air the fingers close further than on the ball, and as far as on any
    # other empty height (object 6 is a short can: nothing at height 3).
    ball = simulate_grasps("xia2021-objects", "reflex-takktile", objects=[11], poses=[1])
    air = simulate_grasps("xia2021-objects", "reflex-takktile", objects=[6], poses=[9])
    assert np.all(frame["f1_proximal_angle"] > ball["f1_proximal_angle"].iloc[0])
    np.testing.assert_array_equal(frame["f1_spool_angle"], air["f1_spool_angle"].iloc[0])


def test_objects_9_and_10_differ_only_at_the_top():
    frame = simulate_grasps("xia2021-objects", "reflex-takktile", objects=[9, 10])
    cols = sensor_columns_of(frame)
    nine = frame[frame["object"] == 9].set_index("pose")[cols]
    ten = frame[frame["object"] == 10].set_index("pose")[cols]
    pd.testing.assert_frame_equal(nine.loc[1:12], ten.loc[1:12])
    assert not np.allclose(nine.loc[13:16].to_numpy(), ten.loc[13:16].to_numpy())


def test_round_objects_shrug_off_orientation_error_and_edges_do_not():
    noise = Noise(orientation_error=20)
    exact = simulate_grasps("xia2021-objects", "reflex-takktile", objects=[11, 18], poses=[1])
    noisy = simulate_grasps(
        "xia2021-objects",
        "reflex-takktile",
        objects=[11, 18],
        poses=[1],
        repeats=20,
        noise=noise,
        seed=0,
    )
    for obj, should_change in ((11, False), (18, True)):
        ref = _tactile(exact[exact["object"] == obj])[0]
        spread = np.abs(_tactile(noisy[noisy["object"] == obj]) - ref).max()
        assert bool(spread > 0.1 * ref.max()) is should_change, obj


def test_output_follows_the_schema():
    frame = simulate_grasps("xia2021-objects", "reflex-takktile", objects=[1, 2], repeats=2)
    sensors = validate_grasp_frame(frame)
    hand = get_hand("reflex-takktile")
    assert sensors == hand.sensor_columns
    assert len(sensors) == 3 * (2 + 9)
    assert {"f1_proximal_p1", "f3_distal_p4", "f2_spool_angle"} <= set(sensors)
    beams = simulate_grasps("beams-table1", "soft-gripper", objects=["L50"], poses=[0])
    assert len(sensor_columns_of(beams)) == 2 * (6 + 3)


def test_catalogues_declare_what_the_papers_say():
    objects = load_catalogue("xia2021-objects")
    assert len(objects.objects) == 23
    assert len(objects.poses) == 16
    assert objects.object(11).section_names == objects.object(12).section_names
    assert objects.object(11).stiffness != objects.object(12).stiffness
    assert objects.object(16).section_names == objects.object(17).section_names
    for k in range(19, 23):
        differs = [
            a != b
            for a, b in zip(
                objects.object(18).section_names, objects.object(k).section_names, strict=True
            )
        ]
        assert differs == [i == k - 19 for i in range(4)]
    beams = load_catalogue("beams-table1")
    assert len(beams.objects) == 9
    assert sorted(p.id for p in beams.poses) == list(range(-170, 190, 10))


@pytest.mark.parametrize(
    ("kwargs", "message"),
    [
        ({"catalogue": "no-such"}, "unknown catalogue 'no-such'"),
        ({"hand": "robotiq"}, "unknown hand 'robotiq'"),
        ({"objects": [99]}, "unknown object 99"),
        ({"poses": [17]}, "pose 17 is outside"),
        ({"repeats": 0}, "repeats must be"),
    ],
)
def test_bad_input_is_named(kwargs, message):
    args = {"catalogue": "xia2021-objects", "hand": "reflex-takktile"} | kwargs
    catalogue, hand = args.pop("catalogue"), args.pop("hand")
    with pytest.raises(ValueError, match=message):
        simulate_grasps(catalogue, hand, **args)


def test_noise_of_wrong_type_is_named():
    with pytest.raises(TypeError, match=r"noise must be a hapnb\.sim\.Noise; got type"):
        simulate_grasps("xia2021-objects", "reflex-takktile", noise=Noise)


def test_negative_noise_is_named():
    with pytest.raises(ValueError, match="sensor_noise must be a finite number >= 0; got -1"):
        Noise(sensor_noise=-1)
    with pytest.raises(ValueError, match="orientation_error"):
        Noise(orientation_error=float("nan"))


def test_empty_catalogue_is_named(tmp_path):
    path = tmp_path / "empty.toml"
    path.write_text('name = "nothing"\n[poses]\nheights_mm = [0.0]\nangles_deg = [0.0]\n')
    with pytest.raises(ValueError, match="catalogue 'nothing' is empty"):
        load_catalogue(path)


def test_unknown_shape_is_named(tmp_path):
    path = tmp_path / "bad.toml"
    path.write_text(
        'name = "bad"\n[poses]\nheights_mm = [0.0]\nangles_deg = [0.0]\n'
        '[materials]\nm = { stiffness_kpa = 1.0, friction = 0.5, density = 100.0 }\n[[objects]]\nid = 1\nmaterial = "m"\n'
        'sections = [{ shape = "hexagon" }]\n'
    )
    with pytest.raises(ValueError, match="unknown shape 'hexagon'"):
        load_catalogue(path)
