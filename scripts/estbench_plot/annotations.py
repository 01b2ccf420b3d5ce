"""Point labels that do not sit on each other or on other points: each label tries positions
around its point and takes the first that stays inside the axes and overlaps no label placed
before and no other point; when none is free, the one that overlaps least. A label placed
away from its point gets a thin line to it."""

from matplotlib.transforms import Bbox

MARKER_RADIUS_PX = 6.0  # points drawn 6.5 pt wide, Pareto rings 11 pt (at 100 px per inch)
_ADJACENT = 4           # the first offsets sit next to the point and need no line

# (dx, dy) in points, horizontal and vertical alignment; nearest positions first
_OFFSETS = (
    ((5, 3), "left", "bottom"),
    ((5, -3), "left", "top"),
    ((-5, 3), "right", "bottom"),
    ((-5, -3), "right", "top"),
    ((0, 8), "center", "bottom"),
    ((0, -8), "center", "top"),
    ((9, 0), "left", "center"),
    ((-9, 0), "right", "center"),
    ((0, 18), "center", "bottom"),
    ((0, -18), "center", "top"),
    ((16, 12), "left", "bottom"),
    ((-16, 12), "right", "bottom"),
    ((16, -12), "left", "top"),
    ((-16, -12), "right", "top"),
)


def _overlap_area(box, other):
    width = min(box.x1, other.x1) - max(box.x0, other.x0)
    height = min(box.y1, other.y1) - max(box.y0, other.y0)
    return width * height if width > 0 and height > 0 else 0.0


def _penalty(box, axis_box, obstacles):
    """Overlap with earlier labels and other points plus ten times the area outside the axes
    (pixels²)."""
    outside = box.width * box.height - _overlap_area(box, axis_box)
    return sum(_overlap_area(box, other) for other in obstacles) + 10.0 * outside


def _marker_box(axis, x, y):
    px, py = axis.transData.transform((x, y))
    r = MARKER_RADIUS_PX * axis.figure.dpi / 100.0
    return Bbox.from_extents(px - r, py - r, px + r, py + r)


def place_labels(figure, axis, items, points=(), fontsize=7.5):
    """`items`: [(x, y, text, color)] in data coordinates; `points`: every (x, y) drawn in the
    axis, which labels should not cover. Call once the layout is final."""
    if not items:
        return
    # Limits autoscale lazily: reading them settles them; freezing them keeps the boxes measured
    # here where they are drawn (the layout is already fixed by subplots_adjust).
    axis.set_xlim(axis.get_xlim())
    axis.set_ylim(axis.get_ylim())
    renderer = figure.canvas.get_renderer()
    axis_box = axis.get_window_extent(renderer)
    markers = [((px, py), _marker_box(axis, px, py)) for px, py in points]
    placed = []
    for x, y, text, color in items:
        obstacles = placed + [box for (px, py), box in markers if (px, py) != (x, y)]
        best = None  # (penalty, offset index, label, box)
        for n, ((dx, dy), ha, va) in enumerate(_OFFSETS):
            label = axis.annotate(text, (x, y), xytext=(dx, dy), textcoords="offset points",
                                  ha=ha, va=va, fontsize=fontsize, color=color, zorder=4)
            box = label.get_window_extent(renderer)
            penalty = _penalty(box, axis_box, obstacles)
            if best is None or penalty < best[0]:
                if best is not None:
                    best[2].remove()
                best = (penalty, n, label, box)
            else:
                label.remove()
            if penalty == 0.0:
                break
        if best[1] >= _ADJACENT:
            best[2].remove()
            (dx, dy), ha, va = _OFFSETS[best[1]]
            axis.annotate(text, (x, y), xytext=(dx, dy), textcoords="offset points", ha=ha,
                          va=va, fontsize=fontsize, color=color, zorder=4,
                          arrowprops={"arrowstyle": "-", "color": color, "linewidth": 0.6,
                                      "shrinkA": 1, "shrinkB": 4})
        placed.append(best[3])
