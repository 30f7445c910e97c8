"""BehaviorTree.CPP v4 XML export and import, so Groot2 can open an evolved tree.

Export writes ``<root BTCPP_format="4" main_tree_to_execute="MainTree">`` with one
``<BehaviorTree ID="MainTree">`` and a ``<TreeNodesModel>`` that declares every leaf as an
``<Action>`` or a ``<Condition>`` (Groot2 needs the model to draw custom nodes). A leaf is its
own element, ``<door_open/>``, when its name is a valid XML element name and not a built-in
node; otherwise it is written ``<Action ID="..."/>`` or ``<Condition ID="..."/>``.

Node mapping (BT.CPP v4 semantics checked against its node documentation):

==================  ==========================================  ==================================
evobt               BT.CPP v4                                   why
==================  ==========================================  ==================================
``(-> ...)``        ``<ReactiveSequence>``                      every tick restarts at child 1
``(? ...)``         ``<ReactiveFallback>``                      every tick restarts at child 1
``(->* ...)``       ``<Sequence>``                              resumes at the RUNNING child,
                                                                restarts after a FAILURE (BT.CPP's
                                                                ``SequenceWithMemory`` would not)
``(?* ...)``        ``<Fallback>``                              resumes at the RUNNING child
``(par K ...)``     ``<Parallel success_count="K"               FAILURE once success is out of
                    failure_count="N-K+1">``                    reach
``(not x)``         ``<Inverter>``
``(force-success)`` ``<ForceSuccess>``
``(force-failure)`` ``<ForceFailure>``
``(repeat N x)``    ``<Repeat num_cycles="N">``
``(retry N x)``     ``<RetryUntilSuccessful num_attempts="N">``
leaf                ``<name/>`` / ``<Action ID>`` / ``<Condition ID>``
==================  ==========================================  ==================================

Known differences in execution (the structure round-trips exactly; run-time details differ):
BT.CPP's Parallel does not re-tick children that already finished while it is RUNNING (ours
re-ticks every child each tick), and BT.CPP halts RUNNING children as soon as a parent
finishes, where we halt them after the tick (same set of halted nodes, other moment).

Import accepts what export writes, plus the explicit ``<Action ID=..>``/``<Condition ID=..>``
forms, ``name`` and ``_``-prefixed attributes (ignored), and BT.CPP's defaults
(``success_count`` -1 = all children, ``failure_count`` 1). Errors are :class:`TreeError`
with line and column.
"""

from __future__ import annotations

import re
from dataclasses import dataclass, field
from xml.parsers import expat
from xml.sax.saxutils import quoteattr

from evobt.bt.errors import TreeError, UnknownLeafError, did_you_mean
from evobt.bt.nodes import (
    Fallback,
    FallbackMem,
    ForceFailure,
    ForceSuccess,
    Inverter,
    Leaf,
    Node,
    Parallel,
    Repeat,
    Retry,
    Sequence,
    SequenceMem,
    iter_preorder,
)
from evobt.bt.vocabulary import Vocabulary

_COMPOSITE_TAGS: dict[type[Node], str] = {
    Sequence: "ReactiveSequence",
    Fallback: "ReactiveFallback",
    SequenceMem: "Sequence",
    FallbackMem: "Fallback",
}
_DECORATOR_TAGS: dict[type[Node], str] = {
    Inverter: "Inverter",
    ForceSuccess: "ForceSuccess",
    ForceFailure: "ForceFailure",
}
_TAG_KIND: dict[str, type[Node]] = {
    **{v: k for k, v in _COMPOSITE_TAGS.items()},
    **{v: k for k, v in _DECORATOR_TAGS.items()},
    "Parallel": Parallel,
    "Repeat": Repeat,
    "RetryUntilSuccessful": Retry,
}
#: BT.CPP v4 built-ins that evobt has no kind for (importing them is an error)
_UNSUPPORTED = frozenset(
    (
        "SequenceWithMemory",
        "ParallelAll",
        "IfThenElse",
        "WhileDoElse",
        "Switch2",
        "Switch3",
        "Switch4",
        "Switch5",
        "Switch6",
        "Timeout",
        "Delay",
        "KeepRunningUntilFailure",
        "RunOnce",
        "Precondition",
        "SubTree",
        "Script",
        "ScriptCondition",
        "AlwaysSuccess",
        "AlwaysFailure",
        "SetBlackboard",
        "Sleep",
        "LoopInt",
        "LoopDouble",
        "LoopString",
        "LoopBool",
        "WasEntryUpdated",
        "SkipUnlessUpdated",
        "WaitValueUpdate",
        "EntryUpdated",
        "UnsetBlackboard",
        "TestNode",
        "BehaviorTree",
        "TreeNodesModel",
        "root",
    )
)
_XML_NAME = re.compile(r"[A-Za-z_][A-Za-z0-9_\-.]*\Z")


def _leaf_is_element(name: str) -> bool:
    return (
        bool(_XML_NAME.match(name))
        and name not in _TAG_KIND
        and name not in _UNSUPPORTED
        and name not in ("Action", "Condition")
        and not name.lower().startswith("xml")
    )


def to_xml(tree: Node, vocabulary: Vocabulary | None = None, tree_id: str = "MainTree") -> str:
    """BehaviorTree.CPP v4 XML for ``tree``. The vocabulary decides which leaves are
    Conditions; without one (or for names it lacks) leaves are Actions."""
    lines = [
        '<?xml version="1.0" encoding="UTF-8"?>',
        f'<root BTCPP_format="4" main_tree_to_execute={quoteattr(tree_id)}>',
        f"  <BehaviorTree ID={quoteattr(tree_id)}>",
    ]

    def leaf_type(name: str) -> str:
        return "Condition" if vocabulary is not None and vocabulary.is_condition(name) else "Action"

    def emit(node: Node, level: int) -> None:
        pad = "  " * level
        if isinstance(node, Leaf):
            if _leaf_is_element(node.name):
                lines.append(f"{pad}<{node.name}/>")
            else:
                lines.append(f"{pad}<{leaf_type(node.name)} ID={quoteattr(node.name)}/>")
            return
        kind = type(node)
        if kind in _COMPOSITE_TAGS:
            tag, attrs = _COMPOSITE_TAGS[kind], ""
        elif kind in _DECORATOR_TAGS:
            tag, attrs = _DECORATOR_TAGS[kind], ""
        elif isinstance(node, Parallel):
            n = len(node.children)
            tag = "Parallel"
            attrs = f' success_count="{node.threshold}" failure_count="{n - node.threshold + 1}"'
        elif isinstance(node, Repeat):
            tag, attrs = "Repeat", f' num_cycles="{node.n}"'
        elif isinstance(node, Retry):
            tag, attrs = "RetryUntilSuccessful", f' num_attempts="{node.n}"'
        else:
            raise TypeError(f"unknown node kind {kind.__name__}")
        lines.append(f"{pad}<{tag}{attrs}>")
        for c in node.children:
            emit(c, level + 1)
        lines.append(f"{pad}</{tag}>")

    emit(tree, 2)
    lines.append("  </BehaviorTree>")
    lines.append("  <TreeNodesModel>")
    names = dict.fromkeys(n.name for n in iter_preorder(tree) if isinstance(n, Leaf))
    for name in sorted(names):
        lines.append(f"    <{leaf_type(name)} ID={quoteattr(name)}/>")
    lines.append("  </TreeNodesModel>")
    lines.append("</root>")
    return "\n".join(lines) + "\n"


@dataclass
class _Element:
    tag: str
    attrs: dict[str, str]
    line: int
    column: int
    children: list[_Element] = field(default_factory=list)


def _parse_elements(text: str, source: str) -> _Element:
    parser = expat.ParserCreate()
    stack: list[_Element] = []
    root: list[_Element] = []

    def start(tag: str, attrs: dict[str, str]) -> None:
        el = _Element(tag, attrs, parser.CurrentLineNumber, parser.CurrentColumnNumber + 1)
        if stack:
            stack[-1].children.append(el)
        else:
            root.append(el)
        stack.append(el)

    def end(tag: str) -> None:
        stack.pop()

    def chars(data: str) -> None:
        if data.strip():
            raise TreeError(
                f"unexpected text {data.strip()[:30]!r}: BT.CPP XML holds only elements",
                source=source,
                line=parser.CurrentLineNumber,
                column=parser.CurrentColumnNumber + 1,
            )

    parser.StartElementHandler = start
    parser.EndElementHandler = end
    parser.CharacterDataHandler = chars
    try:
        parser.Parse(text, True)
    except expat.ExpatError as e:
        raise TreeError(
            f"malformed XML: {expat.ErrorString(e.code)}",
            source=source,
            line=e.lineno,
            column=e.offset + 1,
        ) from None
    except RecursionError:
        raise TreeError("XML nested too deeply", source=source) from None
    if not root:
        raise TreeError("no XML element found", source=source, line=1, column=1)
    return root[0]


def _find_tree(root: _Element, source: str) -> _Element:
    def err(msg: str, el: _Element) -> TreeError:
        return TreeError(msg, source=source, line=el.line, column=el.column)

    if root.tag != "root":
        raise err(f'expected <root BTCPP_format="4">, found <{root.tag}>', root)
    fmt = root.attrs.get("BTCPP_format")
    if fmt != "4":
        raise err(f'expected BTCPP_format="4" on <root>, found {fmt!r}', root)
    trees = [c for c in root.children if c.tag == "BehaviorTree"]
    if not trees:
        raise err("<root> has no <BehaviorTree ID=...> element", root)
    main = root.attrs.get("main_tree_to_execute")
    if main is None:
        if len(trees) > 1:
            raise err("several <BehaviorTree> elements and no main_tree_to_execute on <root>", root)
        bt_el = trees[0]
    else:
        found = [t for t in trees if t.attrs.get("ID") == main]
        if not found:
            ids = [t.attrs.get("ID", "?") for t in trees]
            raise err(f"main_tree_to_execute={main!r} names no <BehaviorTree>; found {ids}", root)
        bt_el = found[0]
    if len(bt_el.children) != 1:
        raise err(
            f"<BehaviorTree> must hold exactly one root node, found {len(bt_el.children)}", bt_el
        )
    return bt_el.children[0]


def _int_attr(el: _Element, key: str, source: str, default: int | None = None) -> int:
    raw = el.attrs.get(key)
    if raw is None:
        if default is None:
            raise TreeError(
                f"<{el.tag}> needs the attribute {key}",
                source=source,
                line=el.line,
                column=el.column,
            )
        return default
    try:
        return int(raw)
    except ValueError:
        raise TreeError(
            f"<{el.tag}> attribute {key}={raw!r} is not an integer",
            source=source,
            line=el.line,
            column=el.column,
        ) from None


def from_xml(text: str, vocabulary: Vocabulary | None = None, *, source: str = "<xml>") -> Node:
    """Parse BehaviorTree.CPP v4 XML (as written by :func:`to_xml`) into a tree."""
    top = _find_tree(_parse_elements(text, source), source)

    def err(msg: str, el: _Element) -> TreeError:
        return TreeError(msg, source=source, line=el.line, column=el.column)

    def check_attrs(el: _Element, allowed: tuple[str, ...]) -> None:
        for key in el.attrs:
            if key not in allowed and key != "name" and not key.startswith("_"):
                raise err(
                    f"<{el.tag}> has attribute {key!r}, which evobt cannot represent; allowed: "
                    + ", ".join(("name", *allowed)),
                    el,
                )

    def build(el: _Element) -> Node:
        tag = el.tag
        if tag in ("Action", "Condition") or tag not in _TAG_KIND:
            if tag in _UNSUPPORTED:
                raise err(
                    f"<{tag}> is not supported: evobt trees use only "
                    + ", ".join(f"<{t}>" for t in _TAG_KIND)
                    + ", <Action ID=..>, <Condition ID=..> and custom leaf elements",
                    el,
                )
            if tag in ("Action", "Condition"):
                if "ID" not in el.attrs:
                    raise err(f"<{tag}> needs an ID attribute naming the leaf", el)
                name = el.attrs["ID"]
                check_attrs(el, ("ID",))
            else:
                name = tag
                check_attrs(el, ())
            if el.children:
                raise err(f"leaf <{tag}> cannot have child elements", el)
            if vocabulary is not None and name not in vocabulary:
                raise UnknownLeafError(
                    f"unknown leaf {name!r}: {did_you_mean(name, vocabulary.names)}",
                    source=source,
                    line=el.line,
                    column=el.column,
                )
            try:
                return Leaf(name)
            except ValueError as e:
                raise err(str(e), el) from None
        kind = _TAG_KIND[tag]
        if not el.children:
            raise err(f"<{tag}> needs at least one child element", el)
        kids = tuple(build(c) for c in el.children)
        n = len(kids)
        try:
            if kind is Parallel:
                check_attrs(el, ("success_count", "failure_count"))
                succ = _int_attr(el, "success_count", source, -1)
                fail = _int_attr(el, "failure_count", source, 1)
                succ = n + succ + 1 if succ < 0 else succ
                fail = n + fail + 1 if fail < 0 else fail
                if fail != n - succ + 1:
                    raise err(
                        f"<Parallel success_count={succ} failure_count={fail}> with {n} children "
                        f"cannot be represented: evobt's (par K ...) fails exactly when success "
                        f"is out of reach, i.e. failure_count must be {n - succ + 1}",
                        el,
                    )
                return Parallel(succ, kids)
            if len(kids) != 1 and kind not in _COMPOSITE_TAGS:
                raise err(f"<{tag}> takes exactly one child element, found {n}", el)
            if kind is Repeat:
                check_attrs(el, ("num_cycles",))
                return Repeat(_int_attr(el, "num_cycles", source), kids[0])
            if kind is Retry:
                check_attrs(el, ("num_attempts",))
                return Retry(_int_attr(el, "num_attempts", source), kids[0])
            check_attrs(el, ())
            if kind in _COMPOSITE_TAGS:
                return kind(kids)  # type: ignore[call-arg]
            return kind(kids[0])  # type: ignore[call-arg]
        except ValueError as e:
            if isinstance(e, TreeError):
                raise
            raise err(f"<{tag}>: {e}", el) from None

    def checked(el: _Element, level: int) -> None:
        if level > 200:
            raise err("trees nested deeper than 200 levels are not supported", el)
        for c in el.children:
            checked(c, level + 1)

    checked(top, 1)
    return build(top)


def xml_vocabulary(text: str, *, source: str = "<xml>") -> Vocabulary:
    """The conditions and actions declared in the file's ``<TreeNodesModel>``."""
    root = _parse_elements(text, source)
    conds: list[str] = []
    acts: list[str] = []
    for model in (c for c in root.children if c.tag == "TreeNodesModel"):
        for el in model.children:
            name = el.attrs.get("ID")
            if name is None:
                continue
            if el.tag == "Condition":
                conds.append(name)
            elif el.tag == "Action":
                acts.append(name)
    return Vocabulary(conds, acts)
