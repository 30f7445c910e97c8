"""BT.CPP XML import of ``<Parallel>`` counts: BT.CPP's negative counts and the refusals, word
for word. Pinned by mutation testing of bt/btcpp_import.py (issue 17, docs/testing.md)."""

from __future__ import annotations

import pytest
from evobt.bt import TreeError, to_text
from evobt.bt.btcpp_xml import from_xml


def parallel(success: int, failure: int) -> str:
    return (
        '<root BTCPP_format="4"><BehaviorTree ID="MainTree">'
        f'<Parallel success_count="{success}" failure_count="{failure}"><a/><b/><c/></Parallel>'
        "</BehaviorTree></root>"
    )


@pytest.mark.parametrize(
    ("success", "failure", "text"),
    [
        (1, -1, "(par 1 a b c)"),  # -1: all 3 children
        (-1, 1, "(par 3 a b c)"),
        (-2, 2, "(par 2 a b c)"),  # -2: all but one
        (-3, 3, "(par 1 a b c)"),
        (2, 2, "(par 2 a b c)"),
    ],
)
def test_btcpp_negative_parallel_counts_count_back_from_the_number_of_children(
    success, failure, text
):
    assert to_text(from_xml(parallel(success, failure))) == text


@pytest.mark.parametrize(
    ("success", "failure", "message"),
    [
        (0, 4, "Parallel threshold 0 must be between 1 and the number of children (3)"),
        (2, 0, "success_count=2 failure_count=0 with 3 children cannot be represented: evobt's "
         "(par K ...) fails exactly when success is out of reach, i.e. failure_count must be 2"),
        (1, -2, "success_count=1 failure_count=2 with 3 children cannot be represented: evobt's "
         "(par K ...) fails exactly when success is out of reach, i.e. failure_count must be 3"),
    ],
)  # fmt: skip
def test_parallel_counts_evobt_cannot_represent_are_refused_saying_why(success, failure, message):
    with pytest.raises(TreeError) as e:
        from_xml(parallel(success, failure))
    assert str(e.value) == f"<xml>:1:52: <Parallel>: {message}"
