"""Drawing the world and writing GIFs."""

from __future__ import annotations

import math

import imageio.v3 as iio
import numpy as np
import pytest

from vicarious.errors import ConfigError
from vicarious.world import (
    COLOUR_RGB,
    Action,
    Colour,
    FoodType,
    Kind,
    ObjectSpec,
    World,
    constants,
    write_gif,
)
from worlds import room_world

SCALE = 400.0
MARGIN = 0.02  # the renderer's border around the arena, metres
R = constants.ROBOT_RADIUS


def make(robot_xy=(0.1, 0.1), objects=(), ir=False) -> World:
    robots = ((*robot_xy, 0.0),) if robot_xy is not None else ()
    return room_world(robots, objects, width=0.5, height=0.4, ir=ir)


def pixel(image: np.ndarray, x: float, y: float) -> tuple[int, ...]:
    h = image.shape[0]
    col = int((x + MARGIN) * SCALE)
    row = int(h - (y + MARGIN) * SCALE)
    return tuple(int(v) for v in image[row, col])


def test_render_returns_an_rgb_uint8_image_of_the_arena_size():
    image = make().render(scale=SCALE)
    assert image.dtype == np.uint8
    assert image.ndim == 3
    assert image.shape[2] == 3
    assert image.shape[0] == round((0.4 + 2 * MARGIN) * SCALE)
    assert image.shape[1] == round((0.5 + 2 * MARGIN) * SCALE)


def test_objects_are_drawn_in_their_colour_where_they_are():
    objects = (
        ObjectSpec(Colour.RED, 0.3, 0.3),
        ObjectSpec(Colour.BLUE, 0.4, 0.1, Kind.FOOD, FoodType.PUSHABLE),
    )
    image = make(objects=objects).render(scale=SCALE)
    assert pixel(image, 0.3, 0.3) == COLOUR_RGB[Colour.RED]
    assert pixel(image, 0.4 + 0.005, 0.1 + 0.005) == COLOUR_RGB[Colour.BLUE]
    empty = make(objects=()).render(scale=SCALE)
    floor = pixel(empty, 0.3, 0.3)
    assert floor not in (COLOUR_RGB[Colour.RED], COLOUR_RGB[Colour.BLUE])
    assert pixel(empty, 0.4, 0.1) == floor


def test_robots_change_pixels_where_they_are():
    here = make(robot_xy=(0.1, 0.1)).render(scale=SCALE)
    there = make(robot_xy=(0.35, 0.25)).render(scale=SCALE)
    nobody = make(robot_xy=None).render(scale=SCALE)
    floor = pixel(nobody, 0.1, 0.1)
    # Sample a little behind the centre, off the heading line.
    assert pixel(here, 0.1 - R / 2, 0.1 + R / 3) != floor
    assert pixel(there, 0.1 - R / 2, 0.1 + R / 3) == floor
    assert pixel(there, 0.35 - R / 2, 0.25 + R / 3) != floor
    changed = np.any(here != nobody, axis=2)
    rows, cols = np.nonzero(changed)
    # Everything the robot changed lies within its body and claws.
    reach = (constants.CLAW_BOX_FAR + 0.01) * SCALE
    cx, cy = (0.1 + MARGIN) * SCALE, here.shape[0] - (0.1 + MARGIN) * SCALE
    assert np.all(np.hypot(cols - cx, rows - cy) <= reach)


def test_render_follows_the_world_as_it_steps():
    world = make(robot_xy=(0.1, 0.2))
    before = world.render(scale=SCALE)
    for _ in range(10):
        world.step([Action(0.1, 0.1)])
    after = world.render(scale=SCALE)
    floor = pixel(make(robot_xy=None).render(scale=SCALE), 0.1, 0.2)
    assert pixel(before, 0.1 - R / 2, 0.2 + R / 3) != floor
    assert pixel(after, 0.1 - R / 2, 0.2 + R / 3) == floor
    assert pixel(after, 0.2 - R / 2, 0.2 + R / 3) != floor


def test_a_held_object_is_drawn_at_the_grasp_point():
    g = constants.GRASP_DISTANCE
    world = make(robot_xy=(0.1, 0.2), objects=(ObjectSpec(Colour.YELLOW, 0.1 + g, 0.2),))
    for _ in range(round(constants.FINGER_TRAVEL_TIME / constants.DT)):
        world.step([Action(fingers=1.0)])
    world.step([Action(0.1, 0.1)])
    image = world.render(scale=SCALE)
    assert pixel(image, 0.11 + g, 0.2 + 0.006) == COLOUR_RGB[Colour.YELLOW]


def test_show_ir_draws_rays_around_the_robot_only():
    world = make(robot_xy=(0.5 - R - 0.01, 0.2), ir=True)
    plain = world.render(scale=SCALE)
    rays = world.render(scale=SCALE, show_ir=True)
    assert rays.shape == plain.shape
    changed = np.any(rays != plain, axis=2)
    assert changed.sum() > 20
    rows, cols = np.nonzero(changed)
    cx = (0.5 - R - 0.01 + MARGIN) * SCALE
    cy = rays.shape[0] - (0.2 + MARGIN) * SCALE
    reach = (R + constants.IR_RANGE) * SCALE + 3
    assert np.all(np.hypot(cols - cx, rows - cy) <= reach)


def test_show_ir_shades_strong_readings_darker():
    near = make(robot_xy=(0.5 - R - 0.002, 0.2), ir=True)
    assert near.robots[0].ir[2] > 900
    far = make(robot_xy=(0.25, 0.2), ir=True)
    assert far.robots[0].ir == (0.0,) * 8

    def darkest_ray_green(world: World) -> int:
        plain = world.render(scale=SCALE)
        rays = world.render(scale=SCALE, show_ir=True)
        changed = np.any(rays != plain, axis=2)
        return int(rays[changed][:, 1].min())

    assert darkest_ray_green(near) < darkest_ray_green(far)


@pytest.mark.parametrize("scale", [0.0, -5.0, math.nan])
def test_bad_scale(scale):
    with pytest.raises(ConfigError, match="scale"):
        make().render(scale=scale)


def test_write_gif_writes_a_readable_gif(tmp_path):
    world = make(robot_xy=(0.1, 0.2))
    frames = []
    for _ in range(4):
        frames.append(world.render(scale=100.0))
        world.step([Action(0.1, 0.1)])
    target = tmp_path / "sub" / "episode.gif"
    out = write_gif(target, frames, fps=5.0)
    assert out == target
    assert target.read_bytes()[:6] in (b"GIF87a", b"GIF89a")
    back = iio.imread(target, index=None)
    assert back.shape[0] == 4
    assert back.shape[1:3] == frames[0].shape[:2]
    # Frames come back in order and close to what was drawn (GIF palettes are lossy).
    for k, frame in enumerate(frames):
        diff = np.abs(back[k, ..., :3].astype(int) - frame.astype(int))
        assert diff.mean() < 5.0
    assert not np.array_equal(back[0], back[-1])
    assert sorted(p.name for p in target.parent.iterdir()) == ["episode.gif"]


def test_a_failed_write_leaves_no_partial_file(tmp_path, monkeypatch):
    frames = [make().render(scale=50.0)] * 2
    target = tmp_path / "episode.gif"

    def broken(uri, *args, **kwargs):
        with open(uri, "wb") as fh:
            fh.write(b"GIF89a half a file")
        raise OSError("disk full")

    monkeypatch.setattr(iio, "imwrite", broken)
    with pytest.raises(OSError, match="disk full"):
        write_gif(target, frames)
    assert list(tmp_path.iterdir()) == []


def test_a_failed_write_keeps_the_old_file(tmp_path, monkeypatch):
    frames = [make().render(scale=50.0)] * 2
    target = tmp_path / "episode.gif"
    write_gif(target, frames)
    old = target.read_bytes()

    def broken(uri, *args, **kwargs):
        with open(uri, "wb") as fh:
            fh.write(b"GIF89a")
        raise OSError("disk full")

    monkeypatch.setattr(iio, "imwrite", broken)
    with pytest.raises(OSError):
        write_gif(target, frames)
    assert target.read_bytes() == old
    assert [p.name for p in tmp_path.iterdir()] == ["episode.gif"]


def test_write_gif_rejects_bad_frames(tmp_path):
    with pytest.raises(ConfigError, match="no frames"):
        write_gif(tmp_path / "a.gif", [])
    frames = [make().render(scale=50.0), make().render(scale=60.0)]
    with pytest.raises(ConfigError, match="differ in size"):
        write_gif(tmp_path / "b.gif", frames)
    assert list(tmp_path.iterdir()) == []
