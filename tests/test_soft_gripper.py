"""The beam paper's soft gripper (hapnb.sim.soft_gripper): its constants, its grasps, its choice.

The physical constants are checked against values computed by hand from their published
relations; the grasps against the beam paper's description (power grasps: many FSRs in
contact, both phalanges of a finger) and the simulator's invariants (no finger-finger
overlap, no deep penetration of rigid members at any step). Each test prints its figure.
"""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest

from hapnb.beams.gripper_grasps import grasp_postures, hull_corners
from hapnb.beams.gripper_search import TRACED_GRASPS, contact_table, neighbourhood_search
from hapnb.sim import get_hand, simulate_grasps
from hapnb.sim.soft_gripper import (
    FINGER_SPACING_MM,
    SET_DISTANCE_MM,
    drive_stiffness,
    flexure_stiffness,
    shore_a_modulus,
    soft_gripper,
)
from hapnb.sim.trace import trace_grasp


def test_gent_modulus_by_hand():
    # E = 0.0981 (56 + 7.62336 S) / (0.137505 (254 - 2.54 S)) MPa, by hand at S = 80:
    # 0.0981 x 665.8688 = 65.3218; 0.137505 x 50.8 = 6.98525; 65.3218 / 6.98525 = 9.3514.
    assert shore_a_modulus(80.0) == pytest.approx(9.3514, abs=1e-4)
    # Harder rubber, higher modulus, across the paper's tolerance (80 +/- 5).
    assert shore_a_modulus(75.0) < shore_a_modulus(80.0) < shore_a_modulus(85.0)
    with pytest.raises(ValueError, match="shore_a"):
        shore_a_modulus(100.0)


def test_flexure_and_drive_stiffness_by_hand():
    # E w t^3 / (12 L): 9.3514e6 x 0.024 x 0.005^3 / (12 x 0.010) = 0.23379 N m/rad.
    assert flexure_stiffness() == pytest.approx(0.23379, rel=1e-4)
    # E w t r^2 / L: 9.3514e6 x 0.024 x 0.003 x 0.005^2 / 0.060 = 0.28054 N m/rad.
    assert drive_stiffness() == pytest.approx(0.28054, rel=1e-4)


def test_the_gripper_is_the_papers():
    hand = get_hand("soft-gripper")
    assert len(hand.fingers) == 2
    for f in hand.fingers:
        by_tag = {}
        for link in f.links:
            by_tag[link.tag] = by_tag.get(link.tag, 0) + len(link.sensors)
        assert by_tag == {"proximal": 6, "distal": 3}
        assert all(link.stiffness > 0 for link in f.links)  # every joint a flexure
    assert hand.drive == "stroke"
    assert hand.finger_collision
    assert hand.sag_deg > 0
    assert hand.object_distance == SET_DISTANCE_MM
    assert {abs(f.base[1]) for f in hand.fingers} == {FINGER_SPACING_MM}
    with pytest.raises(ValueError, match="set_distance"):
        soft_gripper(set_distance=-1.0)


def test_the_chain_of_support_pieces_by_hand():
    # One link per FSR: 58 / 6 = 9.667 mm proximal links, 32 / 3 = 10.667 mm distal ones. The
    # gap between two pieces, 9.667 - 7.62 = 2.047 mm, is a flexure of 24 x 5 mm:
    # 9.3514e6 x 0.024 x 0.005^3 / (12 x 0.002047) = 1.1423 N m/rad; it closes when the inner
    # corners meet, 2.047 mm over 6 + 1.25 mm: 0.2823 rad = 16.17 degrees.
    hand = soft_gripper(backings="fsr")
    links = hand.fingers[0].links
    assert [link.tag for link in links] == ["proximal"] * 6 + ["distal"] * 3
    assert all(len(link.sensors) == 1 for link in links)
    assert links[1].length == pytest.approx(9.6667, abs=1e-4)
    assert links[1].stiffness == pytest.approx(1.1423, rel=1e-3)
    assert links[1].range_deg[1] == pytest.approx(16.17, abs=0.01)
    assert links[0].stiffness == links[6].stiffness == pytest.approx(0.23379, rel=1e-4)
    assert hand.tactile_columns == soft_gripper().tactile_columns
    with pytest.raises(ValueError, match="proximal_segments"):
        soft_gripper(backings="fsr", proximal_segments=2)
    with pytest.raises(ValueError, match="backings"):
        soft_gripper(backings="pad")


@pytest.fixture(scope="module")
def contacts():
    return contact_table(get_hand("soft-gripper"))


@pytest.mark.xfail(
    strict=True,
    reason="not met: the gripper chosen by the paper's criterion presses 3.7 FSRs on average "
    "(reports/beams_gripper.typ); its distal phalanges curl round the far corners of the "
    "members' hulls first and the contact there opens the proximal joints beyond straight "
    "(test_the_distal_phalanges_wrap_while_the_proximal_ones_open), so a proximal phalanx "
    "seldom presses a face",
)
def test_mean_fsrs_in_contact_is_at_least_4_5(contacts):
    mean = float(contacts["pressed"].mean())
    print(f"mean FSRs in contact per grasp: {mean:.2f} of 18 (207 noise-free grasps)")
    assert mean >= 4.5


@pytest.mark.xfail(
    strict=True,
    reason="not met: about one grasp in twenty presses FSRs on both phalanges of a finger, "
    "for the cause test_mean_fsrs_in_contact_is_at_least_4_5 names (reports/beams_gripper.typ)",
)
def test_most_grasps_touch_both_phalanges_of_a_finger(contacts):
    share = float(contacts["both_phalanges"].mean())
    print(f"grasps pressing both phalanges of some finger: {share:.1%}")
    assert share > 0.5


def test_more_fsrs_in_contact_than_the_pinch_gripper(contacts):
    # The gripper before it pressed 3.0 FSRs per grasp on average (a pinch: one link per
    # finger); the paper's power grasp presses more.
    mean = float(contacts["pressed"].mean())
    print(f"mean FSRs in contact per grasp: {mean:.2f}")
    assert mean > 3.5


@pytest.mark.parametrize(
    "beam",
    [
        pytest.param(
            "I50",
            marks=pytest.mark.xfail(
                strict=True,
                reason="not met, and physics rather than a bug: every contact of the I 50's "
                "grasps lies on a corner of its section's convex hull, a 50 x 50 square that a "
                "quarter turn leaves as it was (test_the_i50_is_touched_on_its_hull_corners), "
                "so 0 and 90 degrees give the same grasp (reports/beams_gripper.typ)",
            ),
        ),
        "I75",
    ],
)
def test_i_sections_read_differently_at_0_and_90_degrees(beam):
    frame = simulate_grasps("beams-table1", "soft-gripper", objects=[beam], poses=[0, 90])
    cols = [c for c in frame.columns if "_s" in c and c.startswith("f")]
    rows = frame.set_index("pose")[cols]
    gap = int(np.abs(rows.loc[0].to_numpy() - rows.loc[90].to_numpy()).max())
    print(f"{beam}: largest FSR difference between 0 and 90 degrees: {gap} counts")
    assert gap > 0.02 * 1023


def test_the_i_sections_hull_is_a_square_the_section_is_not():
    # By hand: an I of flange width 50 and depth 50 fills the corners of its 50 x 50 bounding
    # square, so its hull is that square (up to the flanges' 0.5 mm rounding); turned by 90
    # degrees the hull maps onto itself, the section (flanges now across the web) does not.
    corners = hull_corners("I50")
    assert np.abs(np.abs(corners) - 25.0).min(axis=1).max() < 0.6
    turned = corners @ np.array([[0.0, -1.0], [1.0, 0.0]])
    nearest = np.linalg.norm(turned[:, None] - corners[None], axis=-1).min(axis=1)
    assert nearest.max() < 1e-9
    from hapnb.sim import load_catalogue

    pieces = load_catalogue("beams-table1").object("I50").pieces[0]

    def inside(point):
        # In a convex piece (vertices counter-clockwise): left of every edge.
        for piece in pieces:
            v = np.asarray(piece.vertices)
            edge, to_point = np.roll(v, -1, axis=0) - v, np.asarray(point) - v
            if (edge[:, 0] * to_point[:, 1] - edge[:, 1] * to_point[:, 0] >= 0).all():
                return True
        return False

    # The web (x = 0, |y| < 20) is steel, the channel beside it (y = 0, 5 < |x| < 25) is air;
    # a quarter turn takes the one onto the other.
    assert inside((0.0, 10.0))
    assert not inside((10.0, 0.0))


@pytest.fixture(scope="module")
def postures():
    return grasp_postures()


def test_the_i50_is_touched_on_its_hull_corners(postures):
    # The cause of the I 50's quarter-turn symmetry, measured: its grasps touch nothing but
    # the corners of the hull.
    i50 = postures[postures["object"] == "I50"]
    share = float(i50["corner_share"].min())
    print(f"I50: least share of a grasp's contacts on a hull corner: {share:.0%}")
    assert share == 1.0


def test_the_distal_phalanges_wrap_while_the_proximal_ones_open(postures):
    # Why so few grasps press both phalanges of a finger: the distal phalanx curls round the
    # member's far corners and the contact there opens the proximal joint beyond straight.
    opened = float((postures["proximal_deg"] < 0).mean())
    closed = float((postures["proximal_deg"] > 10).mean())
    print(
        f"fingers ending with the proximal joint opened: {opened:.0%}, closed by over 10 deg: "
        f"{closed:.0%}; mean proximal {postures['proximal_deg'].mean():.1f} deg, distal "
        f"{postures['distal_deg'].mean():.1f} deg"
    )
    assert postures["distal_deg"].mean() > 45.0
    assert opened > 0.5


def test_the_chosen_setting_beats_its_neighbours():
    chosen, table = neighbourhood_search(progress=False)
    print(table.to_string(index=False))
    assert chosen == (SET_DISTANCE_MM, FINGER_SPACING_MM)


@pytest.fixture(scope="module")
def traces():
    return {g: trace_grasp("beams-table1", "soft-gripper", *g) for g in TRACED_GRASPS}


def test_fingers_never_overlap_each_other_beyond_half_a_mm(traces):
    # Without the fingers' contact margin (FINGER_MARGIN_MM) the distal phalanges met edge to
    # edge at up to 1.4 mm per step and overlapped by 0.85 mm (T50 at 80-100 degrees).
    worst = max(traces, key=lambda g: traces[g].finger_depth_mm.max())
    depth = float(traces[worst].finger_depth_mm.max())
    print(f"deepest finger-finger overlap at any step: {depth:.2f} mm ({worst})")
    assert depth <= 0.5


def test_rigid_members_are_never_penetrated_beyond_1_mm(traces):
    worst = max(traces, key=lambda g: traces[g].object_depth_mm.max())
    depth = float(traces[worst].object_depth_mm.max())
    print(f"deepest penetration of a member at any step: {depth:.2f} mm ({worst})")
    assert depth <= 1.0


def test_the_finger_margin_is_checked():
    hand = soft_gripper()
    with pytest.raises(ValueError, match="finger_margin"):
        dataclasses.replace(hand, finger_margin=-1.0)
    with pytest.raises(ValueError, match="finger_margin"):
        dataclasses.replace(hand, finger_collision=False)


def test_the_finger_shells_touch_only_the_other_finger():
    # The finger-finger shells (capsules with the margin) are not hand geoms that can touch the
    # member, and each collides with the other finger's shells alone.
    from hapnb.sim import load_catalogue
    from hapnb.sim.scene import build_scene

    scene = build_scene(load_catalogue("beams-table1"), "I50", soft_gripper())
    model = scene.model
    shells = [g for g in range(model.ngeom) if model.geom(g).name.endswith("_shell")]
    assert len(shells) == 4  # a capsule round each link
    assert not set(shells) & set(scene.hand_geoms.tolist())
    for g in shells:
        assert model.geom_margin[g] == pytest.approx(1e-3)
        for other in range(model.ngeom):
            collides = (model.geom_contype[g] & model.geom_conaffinity[other]) or (
                model.geom_contype[other] & model.geom_conaffinity[g]
            )
            same_finger = model.geom(other).name[:2] == model.geom(g).name[:2]
            if collides:
                assert other in shells
                assert not same_finger
