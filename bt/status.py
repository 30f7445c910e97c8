"""The three statuses a behaviour-tree node returns when ticked."""

from __future__ import annotations

import enum


class Status(enum.Enum):
    """Result of ticking a node: SUCCESS, FAILURE or RUNNING (still under way)."""

    SUCCESS = "SUCCESS"
    FAILURE = "FAILURE"
    RUNNING = "RUNNING"

    def __repr__(self) -> str:
        return f"Status.{self.name}"


SUCCESS = Status.SUCCESS
FAILURE = Status.FAILURE
RUNNING = Status.RUNNING
