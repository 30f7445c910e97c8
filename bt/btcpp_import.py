"""Import of BehaviorTree.CPP v4 XML: what :func:`evobt.bt.btcpp_xml.to_xml` writes and real
BT.CPP files, or a one-line :class:`TreeError` naming the file, line, element and reason.

* ``<root BTCPP_format="4">`` (a missing ``BTCPP_format`` is read as 4, as BT.CPP does; other
  versions are refused). ``<include path="..."/>`` is read relative to the including file and
  refused when it leaves the folder of the file being loaded, or when there is no file.
* The tree to import: the ``tree_id`` argument, else ``main_tree_to_execute``, else the only
  ``<BehaviorTree>``, else the only one that no ``<SubTree>`` uses.
* ``<SubTree ID="..."/>`` is inlined (port remapping is refused: evobt leaves have no ports).
* Ports on leaves (``<MoveTo goal="{target}"/>``): :func:`read_xml` imports the leaf as its
  name and keeps its attributes beside the tree (:class:`XmlTree`, one entry per leaf in
  preorder), so that ``to_xml(tree, ports=..., model=...)`` writes them back; a
  ``{blackboard}`` port inside an inlined ``<SubTree>`` without ``_autoremap="true"`` is
  refused (inlined, it would read the parent's blackboard). :func:`from_xml`, which returns a
  bare tree, refuses ports instead of dropping them. The ``<TreeNodesModel>`` entries of the
  tree's leaves are kept too (:attr:`XmlTree.model`).
* Controls and decorators with an evobt kind (see the table in :mod:`evobt.bt.btcpp_xml`),
  ``<Sequence name="evobt:repeat N">`` of N equal children as ``(repeat N x)`` (likewise
  retry), custom leaves ``<door_open/>`` and ``<Action ID="..."/>`` / ``<Condition ID="..."/>``,
  names decoded (:func:`evobt.bt.btcpp_names.decode_name`).
* Refused with the reason: nodes whose BT.CPP semantics no evobt kind has (``Repeat``,
  ``SequenceWithMemory``, ``Timeout``, ...), pre/post-condition scripts (``_skipIf``,
  ``_onSuccess``...), a custom element named like a ``<BehaviorTree>`` (BT.CPP needs
  ``<SubTree ID=...>``).
* Bare ``&`` in attribute values (scripts; tinyxml2 accepts them) is read as ``&amp;``.
"""

from __future__ import annotations

import re
from dataclasses import dataclass, field
from pathlib import Path
from xml.parsers import expat
from xml.sax.saxutils import escape, quoteattr

from evobt.bt.btcpp_names import decode_name, encode_name
from evobt.bt.errors import TreeError, UnknownLeafError, did_you_mean
from evobt.bt.nodes import (
    MAX_TREE_NODES,
    AlwaysFailure,
    AlwaysSuccess,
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

#: most XML elements an export may write (Repeat/Retry are written as copies of their child)
MAX_EXPORT_NODES = 100_000
#: the ``name`` of the memory Sequence / Fallback that stands for (repeat N x) / (retry N x)
REPEAT_MARK, RETRY_MARK = "evobt:repeat", "evobt:retry"
MAX_NESTING = 200
#: elements nested deeper than this are refused while parsing (a tree deeper than MAX_NESTING
#: is refused later, at its element, with the tree's own reason)
MAX_XML_DEPTH = 2 * MAX_NESTING
#: files read for one import at most (each include nests the reading one level deeper)
MAX_FILES = 100

#: a leaf's attributes as written (``ID`` excluded), in document order
Attrs = tuple[tuple[str, str], ...]
#: (leaf name, its attributes) for one leaf
LeafPorts = tuple[str, Attrs]


@dataclass(frozen=True)
class XmlTree:
    """An imported tree with what BT.CPP files hold beside it: ``ports`` has one
    ``(name, attributes)`` entry per leaf in preorder (:func:`evobt.bt.nodes.iter_preorder`),
    ``model`` the ``<TreeNodesModel>`` element (XML text) of each leaf that has one, as
    ``(written ID, element)`` pairs (``dict(model)`` for lookups)."""

    tree: Node
    ports: tuple[LeafPorts, ...] = ()
    model: tuple[tuple[str, str], ...] = ()

    @property
    def has_ports(self) -> bool:
        """Whether any leaf carries attributes."""
        return any(attrs for _, attrs in self.ports)


_TAG_KIND: dict[str, type[Node]] = {
    "ReactiveSequence": Sequence,
    "ReactiveFallback": Fallback,
    "Sequence": SequenceMem,
    "Fallback": FallbackMem,
    "Parallel": Parallel,
    "Inverter": Inverter,
    "ForceSuccess": ForceSuccess,
    "ForceFailure": ForceFailure,
    "AlwaysSuccess": AlwaysSuccess,
    "AlwaysFailure": AlwaysFailure,
}
#: BT.CPP's counted decorators: (count attribute, evobt kind, the structure evobt exports)
_COUNTED: dict[str, tuple[str, type[Repeat] | type[Retry], str]] = {
    "Repeat": ("num_cycles", Repeat, "Sequence"),
    "RetryUntilSuccessful": ("num_attempts", Retry, "Fallback"),
}
#: BT.CPP built-ins without an evobt kind, and why
_UNSUPPORTED: dict[str, str] = {
    "SequenceWithMemory": "retries the failed child on the next tick; evobt's (->* ...), "
    "BT.CPP's <Sequence>, restarts after a FAILURE",
}
_NO_KIND = [
    "AsyncFallback",
    "AsyncSequence",
    "SequenceStar",
    "ParallelAll",
    "IfThenElse",
    "WhileDoElse",
    "TryCatch",
    "KeepRunningUntilFailure",
    "Timeout",
    "Delay",
    "RunOnce",
    "Script",
    "ScriptCondition",
    "SetBlackboard",
    "Sleep",
    "UnsetBlackboard",
    "Precondition",
    "Switch2",
    "Switch3",
    "Switch4",
    "Switch5",
    "Switch6",
    "LoopInt",
    "LoopBool",
    "LoopDouble",
    "LoopString",
    "WasEntryUpdated",
    "SkipUnlessUpdated",
    "WaitValueUpdate",
    "EntryUpdated",
    "TestNode",
    "Control",
    "Decorator",
    "BehaviorTree",
    "TreeNodesModel",
    "include",
    "root",
]
#: attributes that never change what a node does
_NEUTRAL = frozenset(("name", "_description", "_uid", "_fullpath"))
_SCRIPTS = frozenset(
    ("_skipIf", "_failureIf", "_successIf", "_while", "_onSuccess", "_onFailure", "_onHalted")
)


@dataclass
class _Element:
    tag: str
    attrs: dict[str, str]
    source: str
    line: int
    column: int
    children: list[_Element] = field(default_factory=list)
    text: str = ""

    def error(self, message: str) -> TreeError:
        """A TreeError at this element, its message starting with the element."""
        return TreeError(f"<{self.tag}>: {message}", source=self.source, line=self.line,
                         column=self.column)  # fmt: skip


_BARE_AMP = re.compile(r"&(?!(?:amp|lt|gt|quot|apos|#[0-9]+|#x[0-9A-Fa-f]+);)")


def _parse_elements(text: str, source: str) -> _Element:
    text = _BARE_AMP.sub("&amp;", text)
    parser = expat.ParserCreate()
    stack: list[_Element] = []
    root: list[_Element] = []

    def start(tag: str, attrs: dict[str, str]) -> None:
        el = _Element(tag, attrs, source, parser.CurrentLineNumber, parser.CurrentColumnNumber + 1)
        if len(stack) >= MAX_XML_DEPTH:
            raise el.error(f"XML nested deeper than {MAX_XML_DEPTH} elements is not supported")
        (stack[-1].children if stack else root).append(el)
        stack.append(el)

    def chars(data: str) -> None:
        if any(e.tag == "TreeNodesModel" for e in stack):  # port descriptions
            stack[-1].text += data
        elif data.strip():
            raise TreeError(
                f"unexpected text {data.strip()[:30]!r}: BT.CPP XML holds only elements",
                source=source,
                line=parser.CurrentLineNumber,
                column=parser.CurrentColumnNumber + 1,
            )

    parser.StartElementHandler = start
    parser.EndElementHandler = lambda tag: stack.pop()
    parser.CharacterDataHandler = chars
    try:
        parser.Parse(text, True)  # a document without an element is an error here too
    except expat.ExpatError as e:
        raise TreeError(
            f"malformed XML: {expat.ErrorString(e.code)}",
            source=source,
            line=e.lineno,
            column=e.offset + 1,
        ) from None
    return root[0]


def _serialize(el: _Element, pad: str) -> list[str]:
    """``el`` as XML lines (attributes in document order, text kept), indented by ``pad``."""
    attrs = "".join(f" {k}={quoteattr(v)}" for k, v in el.attrs.items())
    text = escape(el.text.strip())
    if not el.children:
        return [f"{pad}<{el.tag}{attrs}>{text}</{el.tag}>" if text else f"{pad}<{el.tag}{attrs}/>"]
    lines = [f"{pad}<{el.tag}{attrs}>{text}"]
    for c in el.children:
        lines += _serialize(c, pad + "  ")
    return [*lines, f"{pad}</{el.tag}>"]


@dataclass
class _Documents:
    """The ``<BehaviorTree>`` elements of a file and the files it includes, by ID."""

    trees: dict[str, _Element] = field(default_factory=dict)
    models: dict[str, _Element] = field(default_factory=dict)
    limit: Path | None = None
    seen: set[Path] = field(default_factory=set)

    def read(self, root: _Element, path: Path | None) -> None:
        if root.tag != "root":
            raise root.error('expected <root BTCPP_format="4"> as the top element')
        fmt = root.attrs.get("BTCPP_format", "4")
        if fmt != "4":
            raise root.error(f"BTCPP_format={fmt!r}: only version 4 files are supported")
        for el in root.children:
            if el.tag == "include":
                self.include(el, path)
            elif el.tag == "BehaviorTree":
                tree_id = el.attrs.get("ID", "")
                if tree_id in self.trees:
                    raise el.error(f"a second <BehaviorTree ID={tree_id!r}>")
                self.trees[tree_id] = el
            elif el.tag == "TreeNodesModel":
                for entry in el.children:
                    if entry.tag in ("Action", "Condition") and "ID" in entry.attrs:
                        self.models.setdefault(entry.attrs["ID"], entry)
            else:
                raise el.error("expected <BehaviorTree>, <include> or <TreeNodesModel> in <root>")

    def include(self, el: _Element, path: Path | None) -> None:
        if "ros_pkg" in el.attrs:
            raise el.error("ros_pkg includes are not supported; use a relative path")
        rel = el.attrs.get("path")
        if not rel:
            raise el.error("needs a path attribute")
        if path is None or self.limit is None:
            raise el.error(f"cannot include {rel!r} without a file: load the file by its path")
        target = (path.parent / rel).resolve()
        if not target.is_relative_to(self.limit):
            raise el.error(f"include {rel!r} leaves the folder {str(self.limit)!r}")
        if target in self.seen:
            raise el.error(f"include {rel!r} is included twice (or includes itself)")
        if len(self.seen) >= MAX_FILES:
            raise el.error(f"include {rel!r}: more than {MAX_FILES} files in one import")
        self.seen.add(target)
        try:
            text = target.read_text(encoding="utf-8")
        except OSError as e:
            raise el.error(f"cannot read include {rel!r}: {e.strerror or e}") from None
        self.read(_parse_elements(text, str(target)), target)


def _main_tree(docs: _Documents, root: _Element, tree_id: str | None) -> _Element:
    trees = docs.trees
    if not trees:
        raise root.error("has no <BehaviorTree ID=...> element")
    want = tree_id if tree_id is not None else root.attrs.get("main_tree_to_execute")
    if want is not None:
        if want not in trees:
            raise root.error(f"no <BehaviorTree ID={want!r}>; found {sorted(trees)}")
        return trees[want]
    if len(trees) == 1:
        return next(iter(trees.values()))
    used = {sub.attrs.get("ID") for t in trees.values() for sub in _walk(t) if sub.tag == "SubTree"}
    tops = [t for i, t in trees.items() if i not in used]
    if len(tops) == 1:
        return tops[0]
    raise root.error(
        f"several <BehaviorTree> ({sorted(trees)}) and no main_tree_to_execute: name the tree "
        "to import (tree_id=..., or evobt show --tree-id ID)"
    )


def _walk(el: _Element) -> list[_Element]:
    out, stack = [], [el]
    while stack:
        e = stack.pop()
        out.append(e)
        stack.extend(e.children)
    return out


#: what a build returns: the node and the (name, attributes) of its leaves in preorder
_Built = tuple[Node, tuple[LeafPorts, ...]]


class _Builder:
    """Builds evobt nodes from elements, inlining subtrees; keeps leaf ports if asked."""

    def __init__(
        self, docs: _Documents, vocabulary: Vocabulary | None, *, keep_ports: bool
    ) -> None:
        self.docs = docs
        self.vocabulary = vocabulary
        self.keep_ports = keep_ports
        self.inlining: list[str] = []
        #: per inlined subtree: whether it was included with _autoremap="true"
        self.autoremap: list[bool] = []
        self.nodes = 0  # built so far: a <SubTree> used twice per level doubles per level

    def tree(self, bt_el: _Element) -> _Built:
        if len(bt_el.children) != 1:
            raise bt_el.error(f"must hold exactly one root node, found {len(bt_el.children)}")
        return self.build(bt_el.children[0], 1)

    def build(self, el: _Element, level: int) -> _Built:
        if level > MAX_NESTING:
            raise el.error(f"trees nested deeper than {MAX_NESTING} levels are not supported")
        tag = el.tag
        self.check_scripts(el)
        if tag == "SubTree":
            return self.subtree(el, level)
        self.nodes += 1  # the nodes of the tree once inlined (a <SubTree> element is not one)
        if self.nodes > MAX_TREE_NODES:
            raise el.error(
                f"the tree has more than {MAX_TREE_NODES:,} nodes with its <SubTree>s inlined: "
                "not supported"
            )
        if tag in _TAG_KIND:
            return self.control(el, level)
        if tag in _COUNTED:
            return self.counted(el, level)
        if tag in _UNSUPPORTED:
            raise el.error(f"not supported: {_UNSUPPORTED[tag]}")
        if tag in _NO_KIND:
            raise el.error(
                "not supported: evobt has no node kind with its BT.CPP semantics (remove it, "
                "or replace it by a leaf of your own)"
            )
        if tag in ("Action", "Condition"):
            if "ID" not in el.attrs:
                raise el.error("needs an ID attribute naming the leaf")
            return self.leaf(el, el.attrs["ID"])
        return self.leaf(el, tag)

    def check_scripts(self, el: _Element) -> None:
        scripts = sorted(k for k in el.attrs if k in _SCRIPTS or k == "_post")
        if scripts:
            raise el.error(
                f"pre/post-condition scripts ({', '.join(scripts)}) are not supported: evobt "
                "nodes have no blackboard; remove them"
            )

    def leaf(self, el: _Element, written: str) -> _Built:
        attrs = tuple((k, v) for k, v in el.attrs.items() if k != "ID")  # BT.CPP ignores ID
        ports = [k for k, _ in attrs if k not in _NEUTRAL]
        if ports and not self.keep_ports:
            raise el.error(
                f"ports ({', '.join(ports)}) on leaf {decode_name(written)!r} are not kept by "
                "from_xml/load, which return a bare tree (evobt leaves are names, ports have no "
                "meaning for GP leaves): read it with evobt.bt.btcpp_xml.read_xml (or `evobt "
                "show FILE --format xml`), which keeps them for export, or remove the ports"
            )
        self.check_scope(el, written)
        if el.children:
            known = self.vocabulary is not None and decode_name(written) in (
                *self.vocabulary.conditions,
                *self.vocabulary.actions,
            )
            if el.tag in ("Action", "Condition") or known:
                raise el.error("a leaf cannot have child elements")
            parents = sorted({*_TAG_KIND, *_COUNTED} - {"AlwaysSuccess", "AlwaysFailure"})
            raise el.error(
                f"unknown node type <{el.tag}> with child elements: the nodes with children "
                f"evobt reads are {', '.join(parents)} (any other tag is a leaf, which has none)"
            )
        if written in self.docs.trees:
            raise el.error(
                f"names a <BehaviorTree>: write <SubTree ID={written!r}/> to use it (BT.CPP "
                "would not load it as a leaf)"
            )
        name = decode_name(written)
        if self.vocabulary is not None and name not in self.vocabulary:
            raise UnknownLeafError(
                f"unknown leaf {name!r}: {did_you_mean(name, self.vocabulary.names)}",
                source=el.source,
                line=el.line,
                column=el.column,
            )
        try:
            return Leaf(name), ((name, attrs),)
        except ValueError as e:
            raise el.error(str(e)) from None

    def check_scope(self, el: _Element, written: str) -> None:
        """Refuse a ``{key}`` port that inlining would move to another blackboard (``{@key}``,
        the root blackboard, stays where it is), given on the leaf or as its default in the
        ``<TreeNodesModel>`` (C++ defaults are not in the file: evobt cannot see them)."""
        if not self.autoremap:
            return
        model = self.docs.models.get(written)
        values = {
            port.attrs["name"]: (port.attrs["default"], " (its default in <TreeNodesModel>)")
            for port in (model.children if model is not None else [])
            if "name" in port.attrs and "default" in port.attrs
        }
        values.update((k, (v, "")) for k, v in el.attrs.items())
        for key, (value, origin) in values.items():
            pointer = value.strip(" ")  # as BT.CPP's TreeNode::isBlackboardPointer
            if len(pointer) < 3 or pointer[0] != "{" or pointer[-1] != "}":
                continue  # a literal value means the same on every blackboard
            entry = pointer[1:-1]
            if entry.startswith("@"):
                continue
            if not all(self.autoremap) or entry.startswith("_"):
                raise el.error(
                    f"port {key}={value!r}{origin} of leaf {decode_name(written)!r} in subtree "
                    f"{self.inlining[-1]!r}: the subtree has its own blackboard (no "
                    '_autoremap="true" on every <SubTree> above it, or a private _key), so '
                    'inlined it would read the parent\'s; use _autoremap="true" and a '
                    "public key"
                )

    def subtree(self, el: _Element, level: int) -> _Built:
        sub_id = el.attrs.get("ID")
        if sub_id is None:
            raise el.error("needs an ID attribute naming a <BehaviorTree>")
        remaps = [k for k in el.attrs if k not in ("ID", "_autoremap") and k not in _NEUTRAL]
        if remaps:
            raise el.error(
                f"port remapping ({', '.join(remaps)}) is not supported: the subtree is inlined; "
                'use _autoremap="true" with the same keys'
            )
        if sub_id not in self.docs.trees:
            raise el.error(
                f"no <BehaviorTree ID={sub_id!r}>; found {sorted(self.docs.trees)} (a tree "
                "registered in C++ is not in the file: <include> the file that defines it)"
            )
        if sub_id in self.inlining:
            raise el.error(f"subtree {sub_id!r} uses itself: {' -> '.join(self.inlining)}")
        auto = el.attrs.get("_autoremap", "false").strip().lower() in ("true", "1")
        self.inlining.append(sub_id)
        self.autoremap.append(auto)
        bt_el = self.docs.trees[sub_id]
        if len(bt_el.children) != 1:
            raise bt_el.error(f"must hold exactly one root node, found {len(bt_el.children)}")
        built = self.build(bt_el.children[0], level + 1)
        self.inlining.pop()
        self.autoremap.pop()
        return built

    def control(self, el: _Element, level: int) -> _Built:
        tag = el.tag
        kind = _TAG_KIND[tag]
        allowed = ("success_count", "failure_count") if kind is Parallel else ()
        for key in el.attrs:
            if key not in allowed and key not in _NEUTRAL:
                raise el.error(
                    f"attribute {key!r} is not supported; allowed: " + ", ".join(("name", *allowed))
                )
        if kind.childless:
            if el.children:
                raise el.error("takes no child elements")
            return kind.build((), ()), ()
        if kind.one_child and len(el.children) != 1:
            raise el.error(f"takes exactly one child element, found {len(el.children)}")
        if not el.children:
            raise el.error("needs at least one child element")
        built = [self.build(c, level + 1) for c in el.children]
        kids = tuple(node for node, _ in built)
        ports = tuple(p for _, leaf_ports in built for p in leaf_ports)
        try:
            if kind is Parallel:
                return Parallel(_parallel_threshold(el, len(kids)), kids), ports
            if kind.one_child:
                return kind.build((), kids), ports
            return _folded(el, kind, built)
        except ValueError as e:
            if isinstance(e, TreeError):
                raise
            raise el.error(str(e)) from None

    def counted(self, el: _Element, level: int) -> _Built:
        """``<Repeat num_cycles="1">`` / ``<RetryUntilSuccessful num_attempts="1">``: one run of
        the child, as ``(repeat 1 x)`` / ``(retry 1 x)``; other counts are refused."""
        key, kind, written = _COUNTED[el.tag]
        for attr in el.attrs:
            if attr != key and attr not in _NEUTRAL:
                raise el.error(f"attribute {attr!r} is not supported; allowed: name, {key}")
        raw = el.attrs.get(key)
        if raw is None:
            raise el.error(f"needs the {key} attribute (BT.CPP throws without it)")
        if raw.strip() != "1":
            raise el.error(
                f"{key}={raw!r} is not supported: BT.CPP's {el.tag} returns RUNNING between "
                "iterations that finish in the tick they start, evobt's loops within the tick; "
                f'only {key}="1" means the same. To loop within the tick write N copies of '
                f"the child in a <{written}> (what evobt exports for ({kind.keyword} N x))"
            )
        if len(el.children) != 1:
            raise el.error(f"takes exactly one child element, found {len(el.children)}")
        child, ports = self.build(el.children[0], level + 1)
        return kind(1, child), ports


def _folded(el: _Element, kind: type[Node], built: list[_Built]) -> _Built:
    """``(repeat N x)`` / ``(retry N x)`` for the memory Sequence / Fallback export writes
    (N equal children with equal ports)."""
    kids = tuple(node for node, _ in built)
    mark, _, count = el.attrs.get("name", "").partition(" ")
    counted = {(SequenceMem, REPEAT_MARK): Repeat, (FallbackMem, RETRY_MARK): Retry}
    target = counted.get((kind, mark))
    if target is not None and count == str(len(kids)) and len(set(built)) == 1:
        return target(len(kids), kids[0]), built[0][1]
    return kind.build((), kids), tuple(p for _, leaf_ports in built for p in leaf_ports)


def _int_attr(el: _Element, key: str, default: int) -> int:
    raw = el.attrs.get(key)
    if raw is None:
        return default
    try:
        return int(raw)
    except ValueError:
        raise el.error(f"attribute {key}={raw!r} is not an integer") from None


def _parallel_threshold(el: _Element, n: int) -> int:
    succ = _int_attr(el, "success_count", -1)
    fail = _int_attr(el, "failure_count", 1)
    succ = n + succ + 1 if succ < 0 else succ
    fail = n + fail + 1 if fail < 0 else fail
    if fail != n - succ + 1:
        raise el.error(
            f"success_count={succ} failure_count={fail} with {n} children cannot be "
            f"represented: evobt's (par K ...) fails exactly when success is out of reach, "
            f"i.e. failure_count must be {n - succ + 1}"
        )
    return succ


def _import(
    text: str,
    vocabulary: Vocabulary | None,
    source: str,
    path: str | Path | None,
    tree_id: str | None,
    keep_ports: bool,
) -> XmlTree:
    root = _parse_elements(text, source)
    file = Path(path).resolve() if path is not None else None
    docs = _Documents(limit=file.parent if file is not None else None)
    if file is not None:
        docs.seen.add(file)
    docs.read(root, file)
    builder = _Builder(docs, vocabulary, keep_ports=keep_ports)
    tree, ports = builder.tree(_main_tree(docs, root, tree_id))
    model = tuple(
        (ID, "\n".join(_serialize(docs.models[ID], "")))
        for ID in dict.fromkeys(_written_ids(tree))
        if ID in docs.models
    )
    return XmlTree(tree, ports, model)


def _written_ids(tree: Node) -> list[str]:
    return [encode_name(n.name) for n in iter_preorder(tree) if isinstance(n, Leaf)]


def read_xml(
    text: str,
    vocabulary: Vocabulary | None = None,
    *,
    source: str = "<xml>",
    path: str | Path | None = None,
    tree_id: str | None = None,
) -> XmlTree:
    """Like :func:`from_xml`, but leaves may carry ports: the tree with each leaf's attributes
    and ``<TreeNodesModel>`` entry kept beside it (:class:`XmlTree`), for
    ``to_xml(x.tree, ports=x.ports, model=x.model)``."""
    return _import(text, vocabulary, source, path, tree_id, keep_ports=True)


def from_xml(
    text: str,
    vocabulary: Vocabulary | None = None,
    *,
    source: str = "<xml>",
    path: str | Path | None = None,
    tree_id: str | None = None,
) -> Node:
    """Parse BehaviorTree.CPP v4 XML into a tree (see the module docstring). ``path`` is the
    file the text came from (needed for ``<include>``); ``tree_id`` names the
    ``<BehaviorTree>`` to import. Leaves with ports are refused (:func:`read_xml` keeps
    them)."""
    return _import(text, vocabulary, source, path, tree_id, keep_ports=False).tree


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
                conds.append(decode_name(name))
            elif el.tag == "Action":
                acts.append(decode_name(name))
    return Vocabulary(conds, acts)
