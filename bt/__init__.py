"""Behaviour trees: immutable node values, a fast runner, text and other formats.

``evobt.bt`` knows nothing of evolution or environments.
"""

from evobt.bt.errors import TreeError, UnknownLeafError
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
    depth,
    iter_preorder,
    leaf_names,
    replace_at,
    size,
    subtrees,
)
from evobt.bt.runner import ConditionRunningError, LeafResultError, Runner
from evobt.bt.status import FAILURE, RUNNING, SUCCESS, Status
from evobt.bt.text import parse, to_text
from evobt.bt.vocabulary import Vocabulary

__all__ = [
    "FAILURE",
    "RUNNING",
    "SUCCESS",
    "ConditionRunningError",
    "Fallback",
    "FallbackMem",
    "ForceFailure",
    "ForceSuccess",
    "Inverter",
    "Leaf",
    "LeafResultError",
    "Node",
    "Parallel",
    "Repeat",
    "Retry",
    "Runner",
    "Sequence",
    "SequenceMem",
    "Status",
    "TreeError",
    "UnknownLeafError",
    "Vocabulary",
    "depth",
    "iter_preorder",
    "leaf_names",
    "parse",
    "replace_at",
    "size",
    "subtrees",
    "to_text",
]
