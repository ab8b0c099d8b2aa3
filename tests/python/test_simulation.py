"""agrimot.simulate_plant: the simulated greenhouse's frames in numpy, lifted with agrimot.lift.

The expectations are the simulator's own ground truth (tomato centres and radii), the paper's
camera path computed here, and the tolerances of the C++ simulator tests (tests/sim/).
"""

import math

import numpy as np
import pytest

import agrimot

QUARTER = agrimot.PinholeCamera.l515_colour_960x540().scaled(0.25)


def test_the_sequence_describes_the_paper_path():
    plant = agrimot.simulate_plant(seed=1, plant=4, heights=3, viewpoints=5, detector="oracle")
    assert len(plant) == 15 and plant.name == "plant_05" and plant.plant == 4 and plant.seed == 1
    assert plant.camera == agrimot.PinholeCamera.l515_colour_960x540()
    np.testing.assert_array_equal(plant.stamps, np.arange(15.0))
    np.testing.assert_array_equal(plant.height_steps, np.repeat([1, 2, 3], 5))
    poses = plant.poses
    assert poses.shape == (15, 4, 4)
    for k, T in enumerate(poses):
        level, i = divmod(k, 5)
        R, p = T[:3, :3], T[:3, 3]
        np.testing.assert_allclose(R.T @ R, np.eye(3), atol=1e-12)
        np.testing.assert_array_equal(T[3], [0, 0, 0, 1])
        # On a 0.3 m semicircle around the stem (0, -0.6) at 0.5, 0.6, 0.7 m, swept in
        # alternate directions, looking at the stem at its own height with no roll.
        step = i if level % 2 == 0 else 4 - i
        angle = math.pi * step / 4
        np.testing.assert_allclose(
            p, [0.3 * math.cos(angle), -0.6 + 0.3 * math.sin(angle), 0.5 + 0.1 * level],
            atol=1e-12)
        to_stem = np.array([0, -0.6, p[2]]) - p
        np.testing.assert_allclose(R[:, 2], to_stem / np.linalg.norm(to_stem), atol=1e-12)
        assert R[2, 1] == pytest.approx(-1, abs=1e-12)
    ids = plant.fruit_ids
    np.testing.assert_array_equal(ids, np.arange(1, len(ids) + 1))
    assert 30 <= len(ids) <= 45
    assert plant.fruit_centers.shape == (len(ids), 3) and plant.fruit_radii.shape == (len(ids),)
    assert np.all((plant.fruit_radii >= 0.015) & (plant.fruit_radii <= 0.035))


def test_an_oracle_frame_holds_the_visible_tomatoes_exactly():
    plant = agrimot.simulate_plant(heights=2, viewpoints=4, detector="oracle", camera=QUARTER)
    for k in (0, 5):
        f = plant[k]
        assert f.index == k + 1 and f.height_step == plant.height_steps[k]
        np.testing.assert_array_equal(f.pose, plant.poses[k])
        assert f.cloud.shape == (135, 240, 3) and f.cloud.dtype == np.float32
        K = len(f.truth_ids)
        assert K > 0
        assert f.masks.shape == (K, 135, 240) and f.masks.dtype == np.bool_
        np.testing.assert_array_equal(f.boxes, f.truth_boxes)
        np.testing.assert_array_equal(f.scores, np.ones(K))
        np.testing.assert_array_equal(f.labels, np.zeros(K))
        np.testing.assert_array_equal(f.truth_centers, plant.fruit_centers[f.truth_ids - 1])
        np.testing.assert_array_equal(f.truth_radii, plant.fruit_radii[f.truth_ids - 1])
        np.testing.assert_array_equal(
            f.mot_gt, np.column_stack([np.full(K, f.index), f.truth_ids, f.truth_boxes,
                                       np.ones(K), -np.ones((K, 3))]))
        R, t = f.pose[:3, :3], f.pose[:3, 3]
        for j in range(K):
            m = f.masks[j]
            assert m.sum() >= 30
            rows, cols = np.nonzero(m)
            np.testing.assert_array_equal(
                f.boxes[j], [cols.min(), rows.min(), cols.ptp() + 1, rows.ptp() + 1])
            # Every mask pixel sees this tomato's surface (float32 cloud).
            p = f.cloud[m].astype(np.float64) @ R.T + t
            dist = np.linalg.norm(p - f.truth_centers[j], axis=1) - f.truth_radii[j]
            assert np.all(np.abs(dist) < 2e-6)


def test_lifting_oracle_frames_in_python_gives_every_tomatos_exact_centre():
    # tests/sim/oracle_lift_test.cpp: the paper's lift of the oracle's detections puts every
    # tomato within 1e-4 m of its centre and radius, at the simulator's full 960 x 540.
    plant = agrimot.simulate_plant(seed=1, plant=0, heights=10, viewpoints=10, detector="oracle")
    for k in (0, 37, 99):
        f = plant[k]
        r = agrimot.lift(f.cloud, f.masks, f.boxes, f.scores, f.labels, pose=f.pose,
                         preset="paper")
        assert r.counts["rejected"] == 0 and r.counts["non_valid_sphere"] == 0
        assert r.counts["outside_roi"] == 0 and len(r) == len(f.truth_ids)
        assert np.all(np.linalg.norm(r.means - f.truth_centers, axis=1) < 1e-4)
        np.testing.assert_allclose(r.radius, f.truth_radii, atol=1e-4)


def test_lifting_calibrated_frames_finds_the_plants_tomatoes():
    # The calibrated detector over the noisy camera: masks bleed onto leaves and the background,
    # some detections are false. The recommended lift's valid spheres still lie on tomatoes of
    # the plant of interest (the ROI drops the neighbours'), within the range noise.
    plant = agrimot.simulate_plant(seed=1, plant=0)
    errors = []
    statuses = set()
    for k in range(3, 100, 12):
        f = plant[k]
        r = agrimot.lift(f.cloud, f.masks, f.boxes, f.scores, f.labels, pose=f.pose)
        statuses.update(r.status)
        for i in np.flatnonzero(r.source == "sphere"):
            errors.append(np.linalg.norm(plant.fruit_centers - r.means[i], axis=1).min())
        # Every kept detection lies in the paper's ROI.
        lower, upper = np.array([-0.2, -0.8, 0.4]), np.array([0.2, np.inf, np.inf])
        assert np.all((r.means >= lower) & (r.means <= upper))
    assert len(errors) > 30
    assert max(errors) < 0.01 and np.median(errors) < 0.002
    assert {"sphere", "outside_roi"} <= statuses


def test_frames_are_the_same_every_time():
    a = agrimot.simulate_plant(seed=3, plant=2, heights=1, camera=QUARTER)
    b = agrimot.simulate_plant(seed=3, plant=2, heights=1, camera=QUARTER)
    for k in (4, -1):
        fa, fb = a[k], b[k]
        for name in ("cloud", "masks", "boxes", "scores", "mot_gt", "pose"):
            np.testing.assert_array_equal(getattr(fa, name), getattr(fb, name))
    np.testing.assert_array_equal(a[-1].cloud, a[len(a) - 1].cloud)
    other = agrimot.simulate_plant(seed=4, plant=2, heights=1, camera=QUARTER)
    assert not np.array_equal(other.fruit_centers[:1], a.fruit_centers[:1])
    assert len(list(a)) == len(a) == 10


def test_a_python_loop_lifts_simulated_frames_tracks_and_evaluates():
    # docs/python.md's worked example on the oracle: exact detections of every visible tomato.
    plant = agrimot.simulate_plant(heights=2, detector="oracle")
    tracker = agrimot.Tracker("recommended")
    gt, output, confirmed = [], [], []
    for f in plant:
        r = agrimot.lift(f.cloud, f.masks, f.boxes, f.scores, f.labels, pose=f.pose)
        step = tracker.step(r.means, r.covs, f.stamp, boxes=r.boxes, labels=r.labels,
                            scores=r.scores)
        kept = step.confirmed
        ids = step.detection_track_ids[kept]
        output.append(np.column_stack([np.full(len(ids), f.index), ids, r.boxes[kept]]))
        gt.append(f.mot_gt)
        confirmed.append(len(tracker.tracks(confirmed_only=True).ids))
    gt, output = np.vstack(gt), np.vstack(output)
    m = agrimot.evaluate_mot(gt, output)
    # Each track follows one tomato: no switch, no false positive; a tomato is missed only while
    # its track is tentative (its first sighting, n_init = 1), so at least once.
    assert m["IDSW"] == 0 and m["FP"] == 0
    fruits = np.unique(gt[:, 1])
    assert m["FN"] >= len(fruits)
    # The world model: one confirmed track per tomato seen twice, at its centre.
    tracks = tracker.tracks(confirmed_only=True)
    nearest = [np.linalg.norm(plant.fruit_centers - mu, axis=1) for mu in tracks.means]
    assert max(d.min() for d in nearest) < 1e-4
    assert len({int(np.argmin(d)) for d in nearest}) == len(tracks.ids) <= len(fruits)
    seen = agrimot.seen_object_counts(gt)
    assert seen[-1] == len(fruits) and np.all(np.asarray(confirmed) <= seen)
    counting = agrimot.count_errors(seen, confirmed)
    assert counting["frames"] == len(plant) and counting["MPE"] >= 0


def test_bad_settings_and_indices_raise():
    for kwargs in ({"plant": 7}, {"plant": -1}, {"heights": 0}, {"heights": 11},
                   {"viewpoints": 1}, {"viewpoints": 101}, {"detector": "yolo"},
                   {"min_visible_pixels": 0}, {"max_range": 0.0}, {"max_range": math.inf}):
        with pytest.raises(agrimot.InvalidArgument):
            agrimot.simulate_plant(**kwargs)
    with pytest.raises(TypeError):
        agrimot.simulate_plant(camera=(1, 2, 3, 4))
    with pytest.raises(TypeError):
        agrimot.simulate_plant(seed=-1)
    huge = agrimot.PinholeCamera(2**14, 2**13, 100, 100, 0, 0)
    with pytest.raises(agrimot.InvalidArgument, match="limit"):
        agrimot.simulate_plant(camera=huge)
    plant = agrimot.simulate_plant(heights=1, viewpoints=2, camera=QUARTER)
    for k in (2, -3, 2**40):
        with pytest.raises(IndexError):
            plant[k]


def test_simulation_is_documented():
    for f in (agrimot.simulate_plant, agrimot.SimulatedPlant, agrimot.SimulatedFrame):
        assert f.__doc__
    assert "Parameters" in agrimot.simulate_plant.__doc__
