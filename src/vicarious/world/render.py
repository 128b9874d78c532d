"""Drawing the world as an RGB array, and writing episodes as GIFs (the only drawing module)."""

from __future__ import annotations

import math
from collections.abc import Sequence
from pathlib import Path
from typing import TYPE_CHECKING

import imageio.v3 as iio
import numpy as np
import numpy.typing as npt
from PIL import Image, ImageDraw, ImageFont

from vicarious.errors import ConfigError
from vicarious.fileio import atomic_path
from vicarious.world import constants as C
from vicarious.world.sensors import IR_MOUNTS
from vicarious.world.types import Arm, Colour, Fingers, FoodType

if TYPE_CHECKING:
    from vicarious.world.bodies import Robot
    from vicarious.world.world import World

__all__ = ["COLOUR_RGB", "compose_panels", "render_world", "with_side_panel", "write_gif"]

#: How each object colour is drawn.
COLOUR_RGB: dict[Colour, tuple[int, int, int]] = {
    Colour.GREEN: (46, 160, 67),
    Colour.RED: (214, 39, 40),
    Colour.BLUE: (31, 119, 180),
    Colour.YELLOW: (230, 190, 30),
    Colour.WHITE: (250, 250, 250),
    Colour.ORANGE: (255, 127, 14),
    Colour.BLACK: (30, 30, 30),
}
_ROBOT_FILL = ((90, 90, 110), (150, 90, 40), (60, 120, 120), (120, 60, 120))
_BACKGROUND = (235, 235, 235)
_FLOOR = (252, 252, 248)
_WALL = (60, 60, 60)
_HOME = (255, 228, 181)
_MARGIN = 0.02


def render_world(
    world: World, *, scale: float = 500.0, show_ir: bool = False
) -> npt.NDArray[np.uint8]:
    """Draw ``world``: rooms, homes, objects in their colours, robots with heading and gripper.

    Args:
        world: The world to draw.
        scale: Pixels per metre.
        show_ir: Also draw each IR ray, darker the stronger its reading.

    Returns:
        An array of shape (height, width, 3), dtype uint8.
    """
    if not (math.isfinite(scale) and scale > 0):
        raise ConfigError(f"render: scale must be a positive number, got {scale}")
    ox, oy = world.arena.origin
    width_m = world.arena.width + 2 * _MARGIN
    height_m = world.arena.height + 2 * _MARGIN
    w_px, h_px = max(1, round(width_m * scale)), max(1, round(height_m * scale))

    def px(x: float, y: float) -> tuple[float, float]:
        return (x - ox + _MARGIN) * scale, h_px - (y - oy + _MARGIN) * scale

    def disc(x: float, y: float, r: float) -> list[float]:
        cx, cy = px(x, y)
        rp = r * scale
        return [cx - rp, cy - rp, cx + rp, cy + rp]

    image = Image.new("RGB", (w_px, h_px), _BACKGROUND)
    draw = ImageDraw.Draw(image)
    line = max(1, round(scale * 0.003))
    for room in world.arena.rooms:
        x0, y1 = px(room.x0, room.y0)
        x1, y0 = px(room.x1, room.y1)
        draw.rectangle([x0, y0, x1, y1], fill=_FLOOR, outline=_WALL, width=line)
        if room.home is not None:
            h = room.home
            hx0, hy1 = px(h.cx - h.semi_x, h.cy - h.semi_y)
            hx1, hy0 = px(h.cx + h.semi_x, h.cy + h.semi_y)
            draw.ellipse([hx0, hy0, hx1, hy1], fill=_HOME, outline=(200, 160, 100))
    for o in world.objects:
        if o.collected:
            continue
        fill = COLOUR_RGB[o.colour]
        box = disc(o.x, o.y, o.radius)
        if o.food_type is FoodType.PUSHABLE:
            draw.rectangle(box, fill=fill, outline=_WALL)
        else:
            draw.ellipse(box, fill=fill, outline=_WALL)
        if o.food_type is FoodType.POISONOUS:
            draw.line([box[0], box[1], box[2], box[3]], fill=_WALL, width=line)
            draw.line([box[0], box[3], box[2], box[1]], fill=_WALL, width=line)
    for i, r in enumerate(world.robots):
        if show_ir:
            for (mount, direction), reading in zip(IR_MOUNTS, r.ir, strict=True):
                sx = r.x + C.ROBOT_RADIUS * math.cos(r.theta + mount)
                sy = r.y + C.ROBOT_RADIUS * math.sin(r.theta + mount)
                ex = sx + C.IR_RANGE * math.cos(r.theta + direction)
                ey = sy + C.IR_RANGE * math.sin(r.theta + direction)
                shade = round(220 - 200 * reading / C.IR_MAX)
                draw.line([px(sx, sy), px(ex, ey)], fill=(255, shade, shade), width=1)
        fill = _ROBOT_FILL[i % len(_ROBOT_FILL)]
        draw.ellipse(disc(r.x, r.y, C.ROBOT_RADIUS), fill=fill, outline=_WALL, width=line)
        c, s = math.cos(r.theta), math.sin(r.theta)
        nose = (r.x + C.ROBOT_RADIUS * 0.9 * c, r.y + C.ROBOT_RADIUS * 0.9 * s)
        draw.line([px(r.x, r.y), px(*nose)], fill=(255, 255, 255), width=2 * line)
        _draw_claws(draw, px, r, (c, s), line)
    return np.asarray(image, dtype=np.uint8)


def _draw_claws(
    draw: ImageDraw.ImageDraw,
    px: object,
    robot: Robot,
    heading: tuple[float, float],
    line: int,
) -> None:
    """The claw of ``robot``, whose heading is ``(cos, sin)``."""
    x, y, arm, fingers = robot.x, robot.y, robot.arm, robot.fingers
    c, s = heading
    # Two fingers either side of the grasp point; wide apart when open, grey when the arm is up.
    assert callable(px)
    half = C.CLAW_BOX_HALF_WIDTH + (0.006 if fingers is Fingers.OPEN else 0.0)
    colour = (120, 120, 120) if arm is Arm.UP else (20, 20, 20)
    for side in (-1.0, 1.0):
        bx = x + C.ROBOT_RADIUS * c - side * half * s
        by = y + C.ROBOT_RADIUS * s + side * half * c
        tx = bx + (C.CLAW_BOX_FAR - C.ROBOT_RADIUS) * c
        ty = by + (C.CLAW_BOX_FAR - C.ROBOT_RADIUS) * s
        draw.line([px(bx, by), px(tx, ty)], fill=colour, width=2 * line)


def write_gif(path: str | Path, frames: Sequence[npt.NDArray[np.uint8]], fps: float = 10.0) -> Path:
    """Write ``frames`` as a looping GIF; the file appears whole or not at all.

    Raises:
        ConfigError: if there are no frames or they differ in size.
    """
    if not frames:
        raise ConfigError(f"write_gif {path}: no frames to write")
    shapes = {f.shape for f in frames}
    if len(shapes) != 1:
        raise ConfigError(f"write_gif {path}: frames differ in size {sorted(shapes)}")
    target = Path(path)
    with atomic_path(target) as tmp:
        iio.imwrite(tmp, np.stack(frames), extension=".gif", duration=1000.0 / fps, loop=0)
    return target


def compose_panels(
    panels: Sequence[npt.NDArray[np.uint8]], captions: Sequence[str], *, height: int = 320
) -> npt.NDArray[np.uint8]:
    """Scale each picture to ``height`` pixels, caption it, and set them side by side."""
    if len(panels) != len(captions) or not panels:
        raise ConfigError("compose_panels: need one caption per panel, at least one panel")
    caption_h = 18
    tiles = []
    for panel, caption in zip(panels, captions, strict=True):
        image = Image.fromarray(panel)
        width = max(1, round(image.width * height / image.height))
        tile = Image.new("RGB", (width, height + caption_h), _BACKGROUND)
        tile.paste(image.resize((width, height), Image.Resampling.BILINEAR), (0, caption_h))
        ImageDraw.Draw(tile).text((4, 3), caption, fill=(20, 20, 20))
        tiles.append(tile)
    gap = 8
    sheet = Image.new(
        "RGB", (sum(t.width for t in tiles) + gap * (len(tiles) - 1), height + caption_h), "white"
    )
    x = 0
    for tile in tiles:
        sheet.paste(tile, (x, 0))
        x += tile.width + gap
    return np.asarray(sheet, dtype=np.uint8)


#: Text size and line height of the side panel, pixels (a FreeType font: the bitmap
#: default runs words together at this size).
_PANEL_TEXT = 13
_PANEL_LINE = 17


def _wrapped(line: str, font: ImageFont.FreeTypeFont | ImageFont.ImageFont, room: int) -> list[str]:
    """``line`` broken at spaces into pieces no wider than ``room`` pixels (indent kept)."""
    if font.getlength(line) <= room:
        return [line]
    indent = line[: len(line) - len(line.lstrip())] + "  "
    out: list[str] = []
    current = ""
    for word in line.split(" "):
        trial = f"{current} {word}" if current else word
        if current and font.getlength(trial) > room:
            out.append(current)
            current = indent + word
        else:
            current = trial
    return [*out, current]


def with_side_panel(
    frame: npt.NDArray[np.uint8], lines: Sequence[str], *, width: int = 300
) -> npt.NDArray[np.uint8]:
    """``frame`` with a white panel of text ``lines`` on its right (for annotated animations).

    Long lines wrap at spaces; what does not fit below is cut with "…".
    """
    image = Image.fromarray(frame)
    sheet = Image.new("RGB", (image.width + width, image.height), "white")
    sheet.paste(image, (0, 0))
    draw = ImageDraw.Draw(sheet)
    font = ImageFont.load_default(size=_PANEL_TEXT)
    room = width - 16
    y = 6
    for line in (piece for raw in lines for piece in _wrapped(raw, font, room)):
        if y > image.height - _PANEL_LINE - 4:
            draw.text((image.width + 8, y), "…", fill=(80, 80, 80), font=font)
            break
        draw.text((image.width + 8, y), line, fill=(20, 20, 20), font=font)
        y += _PANEL_LINE
    return np.asarray(sheet, dtype=np.uint8)
