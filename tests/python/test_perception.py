"""agrimot.lift (Algorithm 1), agrimot.fit_sphere and the depth-image path, from numpy.

Every expectation is computed here independently of the library: spheres and planes ray-cast in
numpy, least-squares spheres fitted with numpy and scipy, COCO RLE encoded by a plain
implementation of the format, the camera-to-robot transform applied with numpy.
"""

import math

import numpy as np
import pytest
import scipy.optimize
from numpy.lib.stride_tricks import as_strided

import agrimot

# A small camera, so that every frame is cheap: 160 x 120 pixels.
WIDTH, HEIGHT, F, CX, CY = 160, 120, 150.0, 80.0, 60.0
CENTER = np.array([0.02, -0.01, 0.45])  # camera frame, metres
RADIUS = 0.03
PLANE_Z = 0.8  # a background wall facing the camera


def rays():
    """The (H, W, 3) ray (x, y, 1) through every pixel centre, agrimot's pixel convention."""
    cols = (np.arange(WIDTH) + 0.5 - CX) / F
    rows = (np.arange(HEIGHT) + 0.5 - CY) / F
    d = np.empty((HEIGHT, WIDTH, 3))
    d[..., 0] = cols[None, :]
    d[..., 1] = rows[:, None]
    d[..., 2] = 1.0
    return d


def render(center=CENTER, radius=RADIUS):
    """Cloud (H, W, 3) of a sphere in front of a wall at z = PLANE_Z, and the sphere's mask."""
    d = rays()
    a = np.einsum("hwk,hwk->hw", d, d)
    b = d @ center
    disc = b * b - a * (center @ center - radius * radius)
    hit = disc >= 0
    t = np.where(hit, (b - np.sqrt(np.where(hit, disc, 0))) / a, np.inf)
    sphere = hit & (t < PLANE_Z)
    depth = np.where(sphere, t, PLANE_Z)
    return depth[..., None] * d, sphere


def rotation(axis, angle):
    """Rodrigues' rotation matrix."""
    k = np.asarray(axis, float) / np.linalg.norm(axis)
    kx = np.array([[0, -k[2], k[1]], [k[2], 0, -k[0]], [-k[1], k[0], 0]])
    return np.eye(3) + math.sin(angle) * kx + (1 - math.cos(angle)) * kx @ kx


def camera_pose():
    """A camera looking along the robot's -y (as on the paper's path), turned a little, so that
    the sphere's centre lands inside the paper's ROI."""
    look = np.array([[-1.0, 0, 0], [0, 0, -1], [0, -1, 0]])  # columns: camera x, y, z in robot
    T = np.eye(4)
    T[:3, :3] = rotation([0.2, 0.1, 1.0], 0.3) @ look
    T[:3, 3] = [0.05, -0.1, 0.7]
    return T


def to_robot(T, p):
    return T[:3, :3] @ p + T[:3, 3]


def rle_counts(mask):
    """Uncompressed COCO RLE of an (H, W) mask: runs over its column-major pixels, starting with
    a (possibly empty) run of zeros."""
    flat = np.asarray(mask, bool).flatten(order="F")
    counts, current, run = [], False, 0
    for pixel in flat:
        if pixel != current:
            counts.append(run)
            run, current = 0, pixel
        run += 1
    counts.append(run)
    return counts


def rle_string(counts):
    """Compressed COCO RLE: from the fourth count on, the difference to the count two before;
    each number in 5-bit groups, least significant first, '0' + group, 0x20 = more groups
    follow, 0x10 of the last group = the sign."""
    out = []
    for i, x in enumerate(counts):
        if i > 2:
            x -= counts[i - 2]
        more = True
        while more:
            group = x & 0x1F
            x >>= 5
            more = x != -1 if group & 0x10 else x != 0
            out.append(chr(48 + (group | 0x20 if more else group)))
    return "".join(out)


def frame(extra_masks=()):
    """The rendered frame with its sphere mask first, then `extra_masks`."""
    cloud, sphere = render()
    masks = np.stack([sphere, *extra_masks])
    return cloud, masks


def wall_patch():
    """A 20 x 20 patch of the wall, away from the sphere."""
    m = np.zeros((HEIGHT, WIDTH), bool)
    m[10:30, 10:30] = True
    return m


# --- fit_sphere ---------------------------------------------------------------------------------


def sphere_points(rng, n, center, radius, max_angle=math.pi, axis=(0, 0, -1)):
    """n points uniform on the cap of the sphere within max_angle of the direction `axis`."""
    axis = np.asarray(axis, float) / np.linalg.norm(axis)
    cos_min = math.cos(max_angle)
    z = rng.uniform(cos_min, 1.0, n)
    phi = rng.uniform(0, 2 * math.pi, n)
    s = np.sqrt(1 - z * z)
    local = np.stack([s * np.cos(phi), s * np.sin(phi), z], axis=1)
    # A rotation taking +z to `axis`.
    v = np.cross([0, 0, 1.0], axis)
    if np.linalg.norm(v) < 1e-12:
        R = np.eye(3) if axis[2] > 0 else np.diag([1.0, -1, -1])
    else:
        R = rotation(v, math.acos(np.clip(axis[2], -1, 1)))
    return center + radius * local @ R.T


def algebraic_fit(p):
    """|p|^2 = 2 p.c + d by linear least squares (np.linalg.lstsq)."""
    A = np.column_stack([2 * p, np.ones(len(p))])
    sol = np.linalg.lstsq(A, (p * p).sum(axis=1), rcond=None)[0]
    c = sol[:3]
    return c, math.sqrt(sol[3] + c @ c)


def geometric_fit(p, residual="surface"):
    """Least squares of the surface distance |p - c| - r, or of the range residual (along the
    ray from the origin to the point, to where it meets the sphere), by scipy."""

    def surface(x):
        return np.linalg.norm(p - x[:3], axis=1) - x[3]

    def range_(x):
        c, r = x[:3], x[3]
        rng_ = np.linalg.norm(p, axis=1)
        v = p / rng_[:, None]
        vc = v @ c
        t = vc - np.sqrt(np.maximum(vc * vc - c @ c + r * r, 0))
        return rng_ - t

    c0, r0 = algebraic_fit(p)
    x = scipy.optimize.least_squares(
        surface, np.r_[c0, r0], xtol=1e-15, ftol=1e-15, gtol=1e-15
    ).x
    if residual == "range":
        x = scipy.optimize.least_squares(
            range_, x, xtol=1e-15, ftol=1e-15, gtol=1e-15
        ).x
    return x[:3], x[3]


def test_fit_sphere_is_exact_on_points_of_a_sphere():
    rng = np.random.default_rng(1)
    for _ in range(20):
        c = rng.uniform(-1, 1, 3)
        r = rng.uniform(0.01, 2)
        p = sphere_points(rng, 50, c, r, max_angle=rng.uniform(0.5, math.pi))
        fit = agrimot.fit_sphere(p)
        assert fit.ok and fit.status == "ok"
        np.testing.assert_allclose(fit.center, c, atol=1e-9 * r)
        assert fit.radius == pytest.approx(r, rel=1e-9)
        assert fit.rms < 1e-9 * r
        np.testing.assert_array_equal(fit.inliers, np.arange(50))
        assert fit.center.shape == (3,) and fit.center_cov.shape == (3, 3)


def test_algebraic_fit_alone_equals_numpy_lstsq_on_noisy_caps():
    rng = np.random.default_rng(2)
    for _ in range(50):
        p = sphere_points(rng, 200, np.array([0.0, 0.0, 0.5]), 0.03, max_angle=1.0)
        p += rng.normal(0, 0.0005, p.shape)
        c, r = algebraic_fit(p)
        fit = agrimot.fit_sphere(p, max_iterations=0)
        np.testing.assert_allclose(fit.center, c, atol=1e-10)
        assert fit.radius == pytest.approx(r, abs=1e-10)


@pytest.mark.parametrize("residual", ["surface", "range"])
def test_geometric_fit_equals_scipy_least_squares_on_noisy_caps(residual):
    rng = np.random.default_rng(3)
    for _ in range(20):
        # A visible cap of a tomato 0.5 m in front of a camera at the origin.
        p = sphere_points(rng, 300, np.array([0.05, -0.02, 0.5]), 0.03, max_angle=1.1)
        p += rng.normal(0, 0.0005, p.shape)
        c, r = geometric_fit(p, residual)
        fit = agrimot.fit_sphere(p, residual=residual)
        np.testing.assert_allclose(fit.center, c, atol=1e-8)
        assert fit.radius == pytest.approx(r, abs=1e-8)
        res = np.linalg.norm(p - c, axis=1) - r
        if residual == "surface":
            assert fit.rms == pytest.approx(math.sqrt(np.mean(res**2)), rel=1e-6)


def test_ransac_ignores_leaf_points_mixed_into_the_cap():
    rng = np.random.default_rng(4)
    c = np.array([0.0, 0.0, 0.5])
    p = sphere_points(rng, 200, c, 0.03, max_angle=1.2) + rng.normal(0, 0.0003, (200, 3))
    leaves = rng.uniform([-0.05, -0.05, 0.44], [0.05, 0.05, 0.47], (80, 3))
    both = np.vstack([p, leaves])
    plain = agrimot.fit_sphere(both)
    robust = agrimot.fit_sphere(
        both, ransac=True, min_radius=0.01, max_radius=0.05, inlier_threshold=0.002
    )
    assert robust.ok
    assert np.linalg.norm(robust.center - c) < 1e-3
    assert np.linalg.norm(plain.center - c) > 3 * np.linalg.norm(robust.center - c)
    on_sphere = np.abs(np.linalg.norm(both - c, axis=1) - 0.03) < 0.002
    # The inliers are the points near the sphere: nearly all of them, almost no leaf point.
    inliers = np.zeros(len(both), bool)
    inliers[robust.inliers] = True
    assert (inliers & on_sphere[: len(both)]).sum() >= 0.95 * on_sphere.sum()
    assert (inliers & ~on_sphere).sum() <= 0.05 * len(leaves)
    # Seeded: the same seed gives the same fit.
    again = agrimot.fit_sphere(
        both, ransac=True, min_radius=0.01, max_radius=0.05, inlier_threshold=0.002
    )
    np.testing.assert_array_equal(again.center, robust.center)


def test_degenerate_point_sets_give_their_status():
    assert agrimot.fit_sphere(np.zeros((0, 3))).status == "too_few_points"
    assert not agrimot.fit_sphere([[0, 0, 1], [1, 0, 1], [0, 1, 1]]).ok
    line = np.outer(np.linspace(0, 1, 10), [1.0, 2.0, 3.0])
    assert agrimot.fit_sphere(line).status == "collinear"
    g = np.linspace(-1, 1, 5)
    plane = np.array([[x, y, 0.5] for x in g for y in g])
    fit = agrimot.fit_sphere(plane)
    assert fit.status == "coplanar"
    # Not ok: the centre is the points' mean and the rest is zero.
    np.testing.assert_allclose(fit.center, plane.mean(axis=0))
    assert fit.radius == 0 and fit.rms == 0 and len(fit.inliers) == 0
    assert not np.any(fit.center_cov)


def test_fit_sphere_reads_any_layout_and_real_dtype():
    rng = np.random.default_rng(5)
    p = sphere_points(rng, 60, np.array([0.1, 0.2, 0.3]), 0.05) + rng.normal(0, 1e-3, (60, 3))
    ref = agrimot.fit_sphere(p)
    wide = np.zeros((60, 6))
    wide[:, ::2] = p
    for view in (np.asfortranarray(p), wide[:, ::2], p.tolist()):
        got = agrimot.fit_sphere(view)
        np.testing.assert_array_equal(got.center, ref.center)
        assert got.radius == ref.radius
    got = agrimot.fit_sphere(p.astype(np.float32))
    np.testing.assert_allclose(got.center, ref.center, atol=1e-6)
    grid = agrimot.fit_sphere(np.array([[1, 0, 0], [-1, 0, 0], [0, 1, 0], [0, 0, 1], [0, 0, -1]]))
    np.testing.assert_allclose(grid.center, [0, 0, 0], atol=1e-12)
    assert grid.radius == pytest.approx(1)


def test_fit_sphere_rejects_bad_input():
    with pytest.raises(agrimot.InvalidArgument):
        agrimot.fit_sphere(np.zeros((5, 2)))
    with pytest.raises(agrimot.InvalidArgument):
        agrimot.fit_sphere(np.zeros(6))
    p = np.random.default_rng(6).normal(size=(10, 3))
    p[3, 1] = np.nan
    with pytest.raises(agrimot.InvalidArgument, match="non-finite"):
        agrimot.fit_sphere(p)
    p[3, 1] = np.inf
    with pytest.raises(agrimot.InvalidArgument):
        agrimot.fit_sphere(p)
    with pytest.raises(TypeError):
        agrimot.fit_sphere(np.ones((5, 3), complex))
    with pytest.raises(TypeError):
        agrimot.fit_sphere([["a", "b", "c"]] * 5)
    huge = as_strided(np.zeros(3), shape=(2**40, 3), strides=(0, 8))
    with pytest.raises(agrimot.InvalidArgument, match="limit"):
        agrimot.fit_sphere(huge)
    ok = np.random.default_rng(7).normal(size=(10, 3))
    with pytest.raises(agrimot.InvalidArgument):
        agrimot.fit_sphere(ok, residual="normal")
    with pytest.raises(agrimot.InvalidArgument):
        agrimot.fit_sphere(ok, ransac=True, ransac_confidence=1.5)
    with pytest.raises(agrimot.InvalidArgument):
        agrimot.fit_sphere(ok, ransac=True, min_radius=2, max_radius=1)
    with pytest.raises(agrimot.InvalidArgument, match="origin"):
        agrimot.fit_sphere(np.vstack([ok, [0, 0, 0]]), residual="range")
    with pytest.raises(TypeError):
        agrimot.fit_sphere(ok, max_iterations=2.5)


# --- lift: the sphere, the fallback, the drops ---------------------------------------------------


def test_paper_lift_puts_the_sphere_centre_where_the_pose_takes_it():
    cloud, masks = frame()
    T = camera_pose()
    r = agrimot.lift(cloud, masks, pose=T, preset="paper")
    assert list(r.status) == ["sphere"]
    assert r.counts == {"in": 1, "rejected": 0, "non_valid_sphere": 0, "outside_roi": 0, "out": 1}
    np.testing.assert_allclose(r.means[0], to_robot(T, CENTER), atol=1e-9)
    assert r.radius[0] == pytest.approx(RADIUS, abs=1e-9)
    # The paper's fixed R = 0.01 I m^2 in the camera frame, rotated: R 0.01 I R^T = 0.01 I.
    np.testing.assert_allclose(r.covs[0], 0.01 * np.eye(3), atol=1e-15)
    assert list(r.source) == ["sphere"] and list(r.output_index) == [0]


def noise_covariance(p):
    """The L515 model of docs/perception.md at camera-frame point p."""
    d = np.linalg.norm(p)
    u = p / d
    along = np.outer(u, u)
    s_range = 0.003875 + 0.001125 * d
    s_lat = 0.002 * d
    return s_range**2 * along + s_lat**2 * (np.eye(3) - along) + 0.002**2 * np.eye(3)


def test_recommended_lift_has_the_sensor_covariance_in_the_robot_frame():
    cloud, masks = frame()
    T = camera_pose()
    r = agrimot.lift(cloud, masks, pose=T)
    assert list(r.status) == ["sphere"]
    np.testing.assert_allclose(r.means[0], to_robot(T, CENTER), atol=1e-9)
    R = T[:3, :3]
    # Exact points: the fit's own centre covariance vanishes, the sensor model remains.
    np.testing.assert_allclose(r.covs[0], R @ noise_covariance(CENTER) @ R.T, atol=1e-12)


def test_a_flat_patch_falls_back_to_the_centroid():
    cloud, masks = frame([wall_patch()])
    T = camera_pose()
    pts = cloud[wall_patch()]
    mean = pts.mean(axis=0)
    paper = agrimot.lift(cloud, masks, pose=T, preset="paper", roi=None)
    assert list(paper.status) == ["sphere", "centroid"]
    assert paper.counts["non_valid_sphere"] == 1
    np.testing.assert_allclose(paper.means[1], to_robot(T, mean), atol=1e-12)
    assert paper.radius[1] == 0 and paper.source[1] == "centroid"
    # recommended: moved back along the view ray by 2/3 of the radius the spread suggests,
    # covariance the sensor model plus (r_hat / 2)^2 I.
    u = mean / np.linalg.norm(mean)
    q = pts - mean
    across = q - np.outer(q @ u, u)
    r_hat = np.clip(math.sqrt(2 * np.mean((across**2).sum(axis=1))), 0.01, 0.05)
    centre = mean + 2 / 3 * r_hat * u
    rec = agrimot.lift(cloud, masks, pose=T, roi=None)
    assert list(rec.status) == ["sphere", "centroid"]
    np.testing.assert_allclose(rec.means[1], to_robot(T, centre), atol=1e-12)
    cov = noise_covariance(centre) + (0.5 * r_hat) ** 2 * np.eye(3)
    R = T[:3, :3]
    np.testing.assert_allclose(rec.covs[1], R @ cov @ R.T, atol=1e-14)


def test_no_points_and_outside_roi_are_dropped_and_counted():
    cloud, masks = frame([wall_patch()])
    T = camera_pose()
    holes = cloud.copy()
    holes[masks[0]] = np.nan  # no depth under the sphere's mask
    r = agrimot.lift(holes, masks, pose=T)
    # The sphere has no point; the wall patch lies 0.8 m away, at robot y ~ -0.9 < -0.8.
    assert list(r.status) == ["no_points", "outside_roi"]
    assert list(r.output_index) == [-1, -1]
    assert r.counts == {"in": 2, "rejected": 1, "non_valid_sphere": 1, "outside_roi": 1, "out": 0}
    assert r.means.shape == (0, 3) and r.covs.shape == (0, 3, 3) and r.boxes.shape == (0, 4)
    assert len(r) == 0
    # Points behind the camera (z <= 0) are no points either.
    behind = cloud.copy()
    behind[masks[0], 2] = -0.5
    assert agrimot.lift(behind, masks[:1], pose=T).status[0] == "no_points"
    # An ROI that excludes the sphere's centre drops it; one around it keeps it.
    c = to_robot(T, CENTER)
    away = np.array([c + 0.1, [np.inf] * 3])
    assert agrimot.lift(cloud, masks[:1], pose=T, roi=away).status[0] == "outside_roi"
    around = np.array([c - 0.01, c + 0.01])
    assert agrimot.lift(cloud, masks[:1], pose=T, roi=around).status[0] == "sphere"


def test_outputs_follow_the_inputs_and_index_each_other():
    cloud, sphere = render()
    empty = np.zeros_like(sphere)
    masks = np.stack([empty, sphere, wall_patch(), sphere])
    boxes = np.array([[0, 0, 1, 1], [1, 2, 3, 4], [5, 6, 7, 8], [9, 10, 11, 12]], float)
    scores = np.array([0.1, 0.9, 0.5, 0.7])
    labels = np.array([3, 1, 2, 7])
    T = camera_pose()
    r = agrimot.lift(cloud, masks, boxes, scores, labels, pose=T, roi=None)
    assert list(r.status) == ["no_points", "sphere", "centroid", "sphere"]
    np.testing.assert_array_equal(r.input_index, [1, 2, 3])
    np.testing.assert_array_equal(r.output_index, [-1, 0, 1, 2])
    np.testing.assert_array_equal(r.boxes, boxes[1:])
    np.testing.assert_array_equal(r.scores, scores[1:])
    np.testing.assert_array_equal(r.labels, labels[1:])
    # Whole-number float labels are read as the integers they are.
    again = agrimot.lift(cloud, masks, boxes, scores, labels.astype(float), pose=T, roi=None)
    np.testing.assert_array_equal(again.labels, labels[1:])
    assert r.labels.dtype == np.int64 and r.input_index.dtype == np.int64
    np.testing.assert_array_equal(r.means[0], r.means[2])


def test_boxes_default_to_the_tight_box_of_each_mask():
    cloud, sphere = render()
    masks = np.stack([sphere, wall_patch()])
    r = agrimot.lift(cloud, masks, pose=camera_pose(), roi=None)
    rows, cols = np.nonzero(sphere)
    np.testing.assert_array_equal(
        r.boxes[0],
        [cols.min(), rows.min(), cols.max() - cols.min() + 1, rows.max() - rows.min() + 1],
    )
    np.testing.assert_array_equal(r.boxes[1], [10, 10, 20, 20])
    np.testing.assert_array_equal(r.scores, [1, 1])
    np.testing.assert_array_equal(r.labels, [0, 0])


def test_lift_results_feed_the_tracker():
    cloud, masks = frame()
    r = agrimot.lift(cloud, masks, pose=camera_pose())
    for a, shape in ((r.means, (1, 3)), (r.covs, (1, 3, 3)), (r.boxes, (1, 4))):
        assert a.shape == shape and a.dtype == np.float64 and a.flags.c_contiguous
    assert r.scores.shape == (1,) and r.labels.shape == (1,)
    np.testing.assert_array_equal(r.covs, np.transpose(r.covs, (0, 2, 1)))
    assert np.all(np.linalg.eigvalsh(r.covs) > 0)
    tracker = agrimot.Tracker()
    step = tracker.step(r.means, r.covs, 0.0, boxes=r.boxes, labels=r.labels, scores=r.scores)
    # The first frame's detection starts a track where it was lifted, with its box and label.
    tracks = tracker.tracks()
    np.testing.assert_array_equal(step.detection_track_ids, tracks.ids)
    np.testing.assert_array_equal(tracks.means, r.means)
    np.testing.assert_array_equal(tracks.covs, r.covs)
    np.testing.assert_array_equal(tracks.boxes, r.boxes)
    np.testing.assert_array_equal(tracks.labels, r.labels)


def test_no_detection_gives_empty_arrays():
    cloud, _ = frame()
    for masks in (np.zeros((0, HEIGHT, WIDTH), bool), []):
        r = agrimot.lift(cloud, masks, pose=camera_pose())
        assert r.means.shape == (0, 3) and r.covs.shape == (0, 3, 3)
        assert r.boxes.shape == (0, 4) and r.scores.shape == (0,) and r.labels.shape == (0,)
        assert r.status.shape == (0,) and r.output_index.shape == (0,)
        assert r.counts["in"] == 0
    empty = agrimot.lift(np.zeros((0, 0, 3)), np.zeros((0, 0, 0), bool), pose=np.eye(4))
    assert empty.counts["in"] == 0


# --- lift: the same frame in every form it can be given ---------------------------------------


def same_result(a, b, atol=0.0):
    for name in ("means", "covs", "boxes", "scores", "radius"):
        np.testing.assert_allclose(getattr(a, name), getattr(b, name), atol=atol, rtol=0)
    for name in ("labels", "status", "source", "input_index", "output_index"):
        np.testing.assert_array_equal(getattr(a, name), getattr(b, name))
    assert a.counts == b.counts


def test_bool_masks_and_coco_rle_give_identical_results():
    # The hand-worked example of docs/perception.md checks the encoder used here.
    doc = np.array([[0, 1, 0], [0, 1, 1], [0, 0, 0]], bool)
    assert rle_counts(doc) == [3, 2, 2, 1, 1]
    assert rle_string([3, 2, 2, 1, 1]) == "322OO"
    cloud, masks = frame([wall_patch()])
    T = camera_pose()
    ref = agrimot.lift(cloud, masks, pose=T, roi=None)
    size = [HEIGHT, WIDTH]
    as_strings = [{"size": size, "counts": rle_string(rle_counts(m))} for m in masks]
    as_bytes = [{"size": size, "counts": rle_string(rle_counts(m)).encode()} for m in masks]
    as_lists = [{"size": size, "counts": rle_counts(m)} for m in masks]
    as_arrays = [{"size": np.array(size), "counts": np.array(rle_counts(m))} for m in masks]
    as_planes = [m for m in masks]
    as_uint8 = (masks * 255).astype(np.uint8)
    mixed = [as_strings[0], masks[1]]
    for form in (as_strings, as_bytes, as_lists, as_arrays, as_planes, as_uint8, mixed):
        same_result(agrimot.lift(cloud, form, pose=T, roi=None), ref)
    # A mask whose first pixel is set starts with an empty run.
    corner = np.zeros((HEIGHT, WIDTH), bool)
    corner[0, :5] = True
    assert rle_counts(corner)[0] == 0
    a = agrimot.lift(cloud, [corner], pose=T, roi=None)
    b = agrimot.lift(cloud, [{"size": size, "counts": rle_string(rle_counts(corner))}], pose=T,
                     roi=None)
    same_result(a, b)


def test_non_contiguous_and_other_dtype_inputs_give_the_same_result():
    cloud, masks = frame([wall_patch()])
    T = camera_pose()
    ref = agrimot.lift(cloud, masks, pose=T, roi=None)
    wide = np.zeros((HEIGHT, 2 * WIDTH, 3))
    wide[:, ::2] = cloud
    same_result(agrimot.lift(wide[:, ::2], masks, pose=T, roi=None), ref)
    same_result(agrimot.lift(np.asfortranarray(cloud), np.asfortranarray(masks), pose=T,
                             roi=None), ref)
    padded = np.zeros((2, HEIGHT, 2 * WIDTH), bool)
    padded[:, :, ::2] = masks
    same_result(agrimot.lift(cloud, padded[:, :, ::2], pose=T, roi=None), ref)
    same_result(agrimot.lift(cloud, masks, pose=T.tolist(), roi=None), ref)
    same_result(agrimot.lift(cloud, masks, pose=np.asfortranarray(T), roi=None), ref)
    # float32 clouds are read as float32: the centre to float precision.
    single = agrimot.lift(cloud.astype(np.float32), masks, pose=T, roi=None)
    np.testing.assert_allclose(single.means, ref.means, atol=2e-6)
    assert list(single.status) == list(ref.status)


def test_the_depth_image_path_equals_a_cloud_back_projected_in_numpy():
    cloud, masks = frame([wall_patch()])
    depth = cloud[..., 2].copy()
    depth[:3, :] = 0  # no return
    depth[5, 7] = np.nan
    cam = agrimot.PinholeCamera(WIDTH, HEIGHT, F, F, CX, CY)
    # Back-projection in numpy, the pixel centre (col + 0.5, row + 0.5) on the ray.
    valid = np.isfinite(depth) & (depth > 0)
    z = np.where(valid, depth, np.nan)
    ref_cloud = z[..., None] * rays()
    got = agrimot.depth_to_cloud(depth, cam)
    assert got.shape == (HEIGHT, WIDTH, 3) and got.dtype == np.float64
    np.testing.assert_allclose(got, ref_cloud, rtol=1e-15, atol=0)
    assert np.all(np.isnan(got[~valid]))
    T = camera_pose()
    ref = agrimot.lift(ref_cloud, masks, pose=T, roi=None)
    for camera in (cam, (F, F, CX, CY), {"fx": F, "fy": F, "cx": CX, "cy": CY},
                   {"fx": F, "fy": F, "cx": CX, "cy": CY, "width": WIDTH, "height": HEIGHT}):
        same_result(agrimot.lift(depth, masks, pose=T, camera=camera, roi=None), ref, atol=1e-12)
    # Millimetres in uint16, as depth cameras write them.
    mm = np.round(np.nan_to_num(depth) * 1000).astype(np.uint16)
    metres = mm / 1000.0
    np.testing.assert_allclose(agrimot.depth_to_cloud(mm, cam, depth_scale=0.001),
                               agrimot.depth_to_cloud(metres, cam), rtol=1e-15)


def test_pinhole_camera():
    cam = agrimot.PinholeCamera.l515_colour_960x540()
    assert (cam.width, cam.height, cam.fx, cam.fy, cam.cx, cam.cy) == (960, 540, 680, 680, 480, 270)
    quarter = cam.scaled(0.25)
    assert quarter == agrimot.PinholeCamera(240, 135, 170, 170, 120, 67.5)
    import pickle

    assert pickle.loads(pickle.dumps(quarter)) == quarter
    assert "240" in repr(quarter)
    for bad in ((0, 10, 1, 1, 0, 0), (10, 10, 0, 1, 0, 0), (10, 10, 1, 1, np.nan, 0)):
        with pytest.raises(agrimot.InvalidArgument):
            agrimot.PinholeCamera(*bad)
    with pytest.raises(agrimot.InvalidArgument):
        cam.scaled(0)


# --- lift: settings --------------------------------------------------------------------------


def test_presets_hold_the_documented_settings():
    paper = agrimot.lift_config("paper")
    rec = agrimot.lift_config()
    for c in (paper, rec):
        assert (c["radius_min"], c["radius_max"]) == (0.01, 0.05)
        np.testing.assert_array_equal(c["roi"], [[-0.2, -0.8, 0.4], [0.2, np.inf, np.inf]])
    assert paper["covariance"] == "fixed" and rec["covariance"] == "sensor"
    np.testing.assert_array_equal(paper["fixed_covariance"], 0.01 * np.eye(3))
    assert paper["fit"]["ransac"] is False and paper["fit"]["residual"] == "surface"
    assert rec["fit"]["ransac"] is True and rec["fit"]["residual"] == "range"
    assert (rec["fit"]["min_radius"], rec["fit"]["max_radius"]) == (0.01, 0.05)
    assert paper["max_fit_points"] == 0 and rec["max_fit_points"] == 1000
    assert paper["centroid_offset_factor"] == 0
    assert rec["centroid_offset_factor"] == pytest.approx(2 / 3)
    assert rec["noise"]["range_sigma_offset"] == 0.003875
    changed = agrimot.lift_config("paper", radius_max=0.08, fit={"max_iterations": 7},
                                  noise={"extrinsic_sigma": 0.01}, roi=None)
    assert changed["radius_max"] == 0.08 and changed["fit"]["max_iterations"] == 7
    assert changed["fit"]["residual"] == "surface"  # the rest of the preset's fit stays
    assert changed["noise"]["extrinsic_sigma"] == 0.01
    assert np.all(np.isinf(changed["roi"]))


def test_a_settings_dict_round_trips_through_lift():
    cloud, masks = frame([wall_patch()])
    T = camera_pose()
    same_result(agrimot.lift(cloud, masks, pose=T, **agrimot.lift_config("paper", roi=None)),
                agrimot.lift(cloud, masks, pose=T, preset="paper", roi=None))


def test_fixed_covariance_override_is_rotated_into_the_robot_frame():
    cloud, masks = frame()
    T = camera_pose()
    S = np.array([[4e-4, 1e-4, 0], [1e-4, 2e-4, 0], [0, 0, 9e-4]])
    r = agrimot.lift(cloud, masks, pose=T, covariance="fixed", fixed_covariance=S)
    R = T[:3, :3]
    np.testing.assert_allclose(r.covs[0], R @ S @ R.T, atol=1e-18)
    # A radius window that excludes the 3 cm sphere sends it to the centroid.
    small = agrimot.lift(cloud, masks, pose=T, preset="paper", radius_max=0.02)
    assert small.status[0] == "centroid"


def test_bad_settings_raise():
    cloud, masks = frame()
    T = camera_pose()
    for kwargs, error in (
        ({"preset": "fast"}, agrimot.InvalidArgument),
        ({"radius_min": -1.0}, agrimot.InvalidArgument),
        ({"radius_min": 0.06}, agrimot.InvalidArgument),
        ({"covariance": "diagonal"}, agrimot.InvalidArgument),
        ({"covariance": "fixed", "fixed_covariance": -np.eye(3)}, agrimot.InvalidArgument),
        ({"fixed_covariance": np.eye(2)}, agrimot.InvalidArgument),
        ({"centroid_offset_factor": np.nan}, agrimot.InvalidArgument),
        ({"roi": np.zeros((3, 2))}, agrimot.InvalidArgument),
        ({"roi": [[1, 1, 1], [0, 0, 0]]}, agrimot.InvalidArgument),
        ({"fit": {"ransac_confidence": 0.0}}, agrimot.InvalidArgument),
        ({"fit": {"residual": "normal"}}, agrimot.InvalidArgument),
        ({"max_fit_points": -1}, agrimot.InvalidArgument),
        ({"noise": {"range_sigma_slope": -1}}, agrimot.InvalidArgument),
        ({"radius_maximum": 0.05}, TypeError),
        ({"fit": {"ransack": True}}, TypeError),
        ({"fit": {"ransac": 1}}, TypeError),
        ({"fit": 3}, TypeError),
        ({"noise": {"sigma": 1}}, TypeError),
        ({"radius_min": "0.01"}, TypeError),
        ({"max_fit_points": 1.5}, TypeError),
        ({"covariance": 1}, TypeError),
    ):
        with pytest.raises(error):
            agrimot.lift(cloud, masks, pose=T, **kwargs)


# --- lift: bad input -----------------------------------------------------------------------------


def test_bad_shapes_dtypes_and_counts_raise():
    cloud, masks = frame()
    T = camera_pose()
    with pytest.raises(TypeError):
        agrimot.lift(cloud, masks.astype(float), pose=T)
    with pytest.raises(TypeError):
        agrimot.lift(cloud.astype(complex), masks, pose=T)
    with pytest.raises(TypeError):
        agrimot.lift(cloud, masks, labels=[1j], pose=T)
    with pytest.raises(TypeError):
        agrimot.lift(cloud, masks)  # no pose
    with pytest.raises(agrimot.InvalidArgument):
        agrimot.lift(cloud[..., 2], masks, pose=T)  # a depth image needs a camera
    with pytest.raises(agrimot.InvalidArgument):
        agrimot.lift(cloud[..., :2], masks, pose=T)
    with pytest.raises(agrimot.InvalidArgument):
        agrimot.lift(cloud, masks[0], pose=T)
    with pytest.raises(agrimot.InvalidArgument, match="mask frame"):
        agrimot.lift(cloud, masks[:, :, :-1], pose=T)
    with pytest.raises(agrimot.InvalidArgument):
        agrimot.lift(cloud, [masks[0][None]], pose=T)  # a list item of ndim 3
    for kwargs in ({"boxes": np.zeros((2, 4))}, {"boxes": np.zeros((1, 3))},
                   {"scores": np.ones(2)}, {"scores": np.ones((1, 1))},
                   {"labels": np.zeros(0, int)}, {"labels": [2**40]}, {"labels": [1.5]},
                   {"labels": [np.nan]},
                   {"scores": [np.nan]}, {"boxes": [[0, 0, np.inf, 1]]}):
        with pytest.raises(agrimot.InvalidArgument):
            agrimot.lift(cloud, masks, pose=T, **kwargs)


def test_bad_poses_raise():
    cloud, masks = frame()
    T = camera_pose()
    for bad in (T * 2, np.diag([1.0, 1, -1, 1]), T[:3], np.eye(5)):
        with pytest.raises(agrimot.InvalidArgument):
            agrimot.lift(cloud, masks, pose=bad)
    for value in (np.nan, np.inf):
        P = T.copy()
        P[0, 3] = value
        with pytest.raises(agrimot.InvalidArgument):
            agrimot.lift(cloud, masks, pose=P)
    P = T.copy()
    P[3, 0] = 0.5
    with pytest.raises(agrimot.InvalidArgument, match="last row"):
        agrimot.lift(cloud, masks, pose=P)
    with pytest.raises(TypeError):
        agrimot.lift(cloud, masks, pose=np.eye(4, dtype=complex))


def test_malformed_rle_raises_and_never_crashes():
    cloud, masks = frame()
    T = camera_pose()
    size = [HEIGHT, WIDTH]
    good = rle_string(rle_counts(masks[0]))
    for rle in ({"size": size, "counts": good + "~"},  # a character outside '0'..'o'
                {"size": size, "counts": good[:-1] + "x"},
                {"size": size, "counts": "0" * 3},  # does not cover the frame
                {"size": size, "counts": good + "5"},  # beyond the frame
                {"size": size, "counts": "o"}):  # cut off inside a number
        with pytest.raises(agrimot.ParseError):
            agrimot.lift(cloud, [rle], pose=T)
    for rle in ({"size": size}, {"counts": good}, {"size": [HEIGHT], "counts": good},
                {"size": [HEIGHT, -1], "counts": good}, {"size": "ab", "counts": good},
                {"size": size, "counts": [5, -3]}, {"size": size, "counts": [1, 2, 3]},
                {"size": [HEIGHT, WIDTH - 1], "counts": rle_counts(masks[0][:, 1:])},
                {"size": size, "counts": [[1, 2]]}):
        with pytest.raises(agrimot.InvalidArgument):
            agrimot.lift(cloud, [rle], pose=T)
    with pytest.raises(agrimot.InvalidArgument):
        agrimot.lift(cloud, [{"size": size, "counts": [1.5, 2.5]}], pose=T)
    with pytest.raises(TypeError):
        agrimot.lift(cloud, [{"size": size, "counts": ["a", "b"]}], pose=T)
    with pytest.raises(agrimot.InvalidArgument, match="limit"):
        agrimot.lift(cloud, [{"size": [2**20, 2**20], "counts": [2**40]}], pose=T)


def test_huge_sizes_raise_before_anything_is_allocated():
    cloud, masks = frame()
    T = camera_pose()
    huge_cloud = as_strided(np.zeros(3), shape=(2**20, 2**20, 3), strides=(0, 0, 8))
    with pytest.raises(agrimot.InvalidArgument, match="limit"):
        agrimot.lift(huge_cloud, np.zeros((0, 2**20, 2**20), bool), pose=T)
    many = as_strided(np.zeros(1, bool), shape=(2**20, HEIGHT, WIDTH), strides=(0, 0, 0))
    with pytest.raises(agrimot.InvalidArgument, match="limit"):
        agrimot.lift(cloud, many, pose=T)
    wide = as_strided(np.zeros(1, bool), shape=(1, 2**30, 2**30), strides=(0, 0, 0))
    with pytest.raises(agrimot.InvalidArgument, match="limit"):
        agrimot.lift(cloud, wide, pose=T)
    huge_depth = as_strided(np.zeros(1), shape=(2**28, 2**28), strides=(0, 0))
    with pytest.raises(agrimot.InvalidArgument, match="limit"):
        agrimot.depth_to_cloud(huge_depth, (1, 1, 0, 0))


def test_bad_cameras_and_depth_raise():
    cloud, masks = frame()
    depth = cloud[..., 2]
    T = camera_pose()
    for camera, error in (
        (agrimot.PinholeCamera(WIDTH + 1, HEIGHT, F, F, CX, CY), agrimot.InvalidArgument),
        ((F, F, CX), agrimot.InvalidArgument),
        ((0.0, F, CX, CY), agrimot.InvalidArgument),
        ({"fx": F, "fy": F, "cx": CX}, agrimot.InvalidArgument),
        ({"fx": F, "fy": F, "cx": CX, "cy": CY, "width": 3}, agrimot.InvalidArgument),
        (("a", F, CX, CY), TypeError),
        (42, TypeError),
    ):
        with pytest.raises(error):
            agrimot.lift(depth, masks, pose=T, camera=camera)
    with pytest.raises(agrimot.InvalidArgument):
        agrimot.depth_to_cloud(depth, (F, F, CX, CY), depth_scale=0)
    with pytest.raises(agrimot.InvalidArgument):
        agrimot.depth_to_cloud(cloud, (F, F, CX, CY))
    with pytest.raises(TypeError):
        agrimot.depth_to_cloud(depth.astype(complex), (F, F, CX, CY))


def test_lift_is_documented():
    for f in (agrimot.lift, agrimot.fit_sphere, agrimot.lift_config, agrimot.depth_to_cloud):
        assert "Parameters" in f.__doc__ and "Raises" in f.__doc__
    assert "Releases the GIL" in agrimot.lift.__doc__
    assert "Releases the GIL" in agrimot.fit_sphere.__doc__


# --- the long calls release the GIL ---------------------------------------------------------------


def main_thread_ticks_during(call):
    """How often the main thread runs in the middle 40 % of `call` run by another thread: never
    while `call` holds the GIL (it runs without yielding), often when it releases it."""
    import threading
    import time

    span = {}

    def work():
        span["start"] = time.perf_counter()
        call()
        span["end"] = time.perf_counter()

    ticks = []
    thread = threading.Thread(target=work)
    thread.start()
    while thread.is_alive():
        ticks.append(time.perf_counter())
    thread.join()
    d = span["end"] - span["start"]
    return sum(span["start"] + 0.3 * d < t < span["end"] - 0.3 * d for t in ticks)


def test_a_call_that_holds_the_gil_lets_no_other_thread_run():
    values = np.random.default_rng(8).random(300_000).tolist()
    assert main_thread_ticks_during(lambda: sorted(values)) == 0


def test_lift_fit_sphere_evaluate_mot_and_rendering_release_the_gil():
    rng = np.random.default_rng(9)
    points = rng.normal(size=(300_000, 3))
    assert main_thread_ticks_during(lambda: agrimot.fit_sphere(points)) > 0
    plant = agrimot.simulate_plant(heights=5)
    f = plant[40]
    masks = np.concatenate([f.masks] * 6)
    assert main_thread_ticks_during(lambda: agrimot.lift(f.cloud, masks, pose=f.pose)) > 0
    big = agrimot.simulate_plant(heights=5, camera=plant.camera.scaled(2))
    assert main_thread_ticks_during(lambda: big[40]) > 0
    frames, objects = 1000, 40
    gt = np.array([(t, i, 20.0 * i + 0.1 * t, 0, 15, 30) for t in range(1, frames + 1)
                   for i in range(objects)])
    tracker = gt + [0, 0, 3, 0, 0, 0]
    assert main_thread_ticks_during(lambda: agrimot.evaluate_mot(gt, tracker)) > 0
