import random

import pytest
from evobt.bt import Fallback, Inverter, Leaf, Sequence, Status, Vocabulary, parse, size
from evobt.bt.draw import (
    ACTION,
    CONDITION,
    CONTROL,
    DECORATOR,
    NOT_TICKED,
    STATUS_FILL,
    UNKNOWN,
    StatusPainter,
    TreeDrawing,
    draw_tree,
    layout,
)
from evobt.evo.cli import main
from PIL import Image

VOCAB = Vocabulary(["c1", "c2", "c3", "door_open"], ["a1", "a2", "a3", "open_door"])


def big_tree(n_min: int = 60, seed: int = 4):
    rng = random.Random(seed)
    names = list(VOCAB.names)

    def grow(depth):
        if depth >= 4 or (depth > 1 and rng.random() < 0.3):
            return Leaf(rng.choice(names))
        kind = rng.choice([Sequence, Fallback, Sequence, Inverter])
        if kind is Inverter:
            return Inverter(grow(depth + 1))
        return kind(tuple(grow(depth + 1) for _ in range(rng.randint(2, 4))))

    while True:
        t = grow(0)
        if size(t) >= n_min:
            return t


def test_shapes_come_from_the_vocabulary_and_unknown_leaves_are_neutral():
    t = parse("(? door_open (-> (not c1) open_door) mystery)")
    shapes = [b.shape for b in layout(t, VOCAB)]
    assert shapes == [CONTROL, CONDITION, CONTROL, DECORATOR, CONDITION, ACTION, UNKNOWN]
    # without a vocabulary no leaf kind is guessed from its name
    assert {b.shape for b in layout(t) if b.label in ("door_open", "open_door", "c1")} == {UNKNOWN}


def test_labels_use_the_lecture_symbols():
    t = parse("(? (-> a b) (->* c d) (?* e f) (par 1 g h) (repeat 3 i) (retry 2 j))")
    labels = [b.label for b in layout(t)]
    assert labels[0] == "?"
    assert labels[1] == "→"
    assert "→*" in labels and "?*" in labels and "repeat 3" in labels and "retry 2" in labels


def test_layout_of_a_big_tree_has_no_overlaps_and_centres_parents():
    t = big_tree()
    assert size(t) >= 60
    boxes = layout(t, VOCAB)
    assert len(boxes) == size(t)
    by_row = {}
    for b in boxes:
        by_row.setdefault(b.cy, []).append(b)
    for row in by_row.values():
        row.sort(key=lambda b: b.cx)
        for left, right in zip(row, row[1:], strict=False):
            assert left.cx + left.w / 2 < right.cx - right.w / 2, (left.label, right.label)
    kids = {}
    for b in boxes[1:]:
        kids.setdefault(b.parent, []).append(b)
        assert b.cy > boxes[b.parent].cy
    for parent, ch in kids.items():
        mid = (ch[0].cx + ch[-1].cx) / 2
        assert boxes[parent].cx == pytest.approx(mid)
    assert min(b.cx - b.w / 2 for b in boxes) >= 0


def test_picture_grows_with_the_tree(tmp_path):
    small = draw_tree(parse("(-> a1 a2)"), tmp_path / "small.png", VOCAB)
    big = draw_tree(big_tree(), tmp_path / "big.png", VOCAB)
    ws, hs = Image.open(small).size
    wb, hb = Image.open(big).size
    assert wb > 4 * ws and hb > hs
    assert Image.open(big).format == "PNG"


def test_draw_tree_refuses_other_suffixes(tmp_path):
    with pytest.raises(ValueError, match="PNG"):
        draw_tree(parse("a"), tmp_path / "t.svg")


def test_status_painter_fills_ticked_nodes_by_status_and_others_grey():
    t = parse("(? door_open open_door)")
    d = TreeDrawing(t, VOCAB)
    painter = StatusPainter(d)
    img = painter.paint([(1, Status.FAILURE), (2, Status.SUCCESS), (0, Status.SUCCESS)])

    def inside(i):  # a point inside the shape, away from outline and label
        b = d.boxes[i]
        return round((b.cx - b.w / 2 + 8) * d.scale), round(b.cy * d.scale)

    assert img.getpixel(inside(0)) == STATUS_FILL[Status.SUCCESS]
    assert img.getpixel(inside(1)) == STATUS_FILL[Status.FAILURE]
    assert img.getpixel(inside(2)) == STATUS_FILL[Status.SUCCESS]
    grey = painter.paint([(0, Status.RUNNING)])
    assert grey.getpixel(inside(0)) == STATUS_FILL[Status.RUNNING]
    assert grey.getpixel(inside(1)) == NOT_TICKED
    assert grey.getpixel(inside(2)) == NOT_TICKED


def test_show_png_through_the_cli(tmp_path, capsys):
    out = tmp_path / "tree.png"
    assert main(["show", "(? (-> a b) c)", "--format", "png", "-o", str(out)]) == 0
    assert Image.open(out).size[0] > 50


def test_show_png_with_an_env_vocabulary(tmp_path):
    out = tmp_path / "fetch.png"
    tree = "(? object_at_goal (-> object_in_gripper move_to_goal))"
    assert main(["show", tree, "--format", "png", "-o", str(out), "--env", "fetch"]) == 0
    assert out.is_file()


@pytest.mark.parametrize(
    ("name", "wrapped"),
    [
        ("move_right", "move_right"),
        ("obstacle_in_cell_18", "obstacle_\nin_cell_18"),
        ("place_object_at_goal", "place_object_\nat_goal"),
        ("free_path_to_object_exists", "free_path_to_\nobject_exists"),
        ("averyveryverylongwordwithoutunderscores", "averyveryverylongwordwithoutunderscores"),
    ],
)
def test_long_leaf_names_wrap_after_underscores(name, wrapped):
    from evobt.bt.draw import wrap_name

    assert wrap_name(name, 18) == wrapped
    assert wrap_name(name, None) == name


def test_wrapping_makes_a_wide_tree_narrower():
    t = parse("(-> free_path_to_object_exists move_to_the_object_now grasp_the_object_now)")
    one_line = TreeDrawing(t, wrap=None)
    wrapped = TreeDrawing(t, wrap=18)
    assert wrapped.size[0] < 0.75 * one_line.size[0]
    assert wrapped.boxes[1].h > one_line.boxes[1].h
