"""Point labels that do not sit on each other: each label tries a few offsets around its point
and takes the first whose box overlaps no label placed before and stays inside the axes."""

# (dx, dy) in points, horizontal and vertical alignment
_OFFSETS = (
    ((5, 3), "left", "bottom"),
    ((5, -3), "left", "top"),
    ((-5, 3), "right", "bottom"),
    ((-5, -3), "right", "top"),
    ((0, 8), "center", "bottom"),
    ((0, -8), "center", "top"),
    ((9, 0), "left", "center"),
    ((-9, 0), "right", "center"),
)


def _overlaps(box, boxes):
    return any(box.overlaps(other) for other in boxes)


def place_labels(figure, axis, items, fontsize=7.5):
    """`items`: [(x, y, text, color)] in data coordinates. Draws every label; where no offset
    is free, the first is used."""
    if not items:
        return
    # Limits autoscale lazily: reading them settles them; freezing them keeps the boxes measured
    # here where they are drawn (the layout is already fixed by subplots_adjust).
    axis.set_xlim(axis.get_xlim())
    axis.set_ylim(axis.get_ylim())
    renderer = figure.canvas.get_renderer()
    axis_box = axis.get_window_extent(renderer)
    placed = []
    for x, y, text, color in items:
        chosen = None
        for (dx, dy), ha, va in _OFFSETS:
            label = axis.annotate(text, (x, y), xytext=(dx, dy), textcoords="offset points",
                                  ha=ha, va=va, fontsize=fontsize, color=color, zorder=4)
            box = label.get_window_extent(renderer)
            inside = (box.x0 >= axis_box.x0 and box.x1 <= axis_box.x1 and
                      box.y0 >= axis_box.y0 and box.y1 <= axis_box.y1)
            if inside and not _overlaps(box, placed):
                chosen = (label, box)
                break
            label.remove()
        if chosen is None:
            (dx, dy), ha, va = _OFFSETS[0]
            label = axis.annotate(text, (x, y), xytext=(dx, dy), textcoords="offset points",
                                  ha=ha, va=va, fontsize=fontsize, color=color, zorder=4)
            chosen = (label, label.get_window_extent(renderer))
        placed.append(chosen[1])
