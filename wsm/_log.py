"""The interaction log ``L`` of Alg. 2: structured records, appended to a JSONL file as they happen.

Each record is one line of JSON, written and flushed before :meth:`InteractionLog.append` returns,
so a crash loses nothing already logged. A ``check`` record carries what its verdict was computed
from (the world snapshot, the facts the check acquired, the context and the frame), so
:func:`replay` can compute the verdict again and compare.
"""

from __future__ import annotations

import json
import threading
import time
from collections.abc import Iterable, Sequence
from pathlib import Path
from types import TracebackType
from typing import IO, TYPE_CHECKING, Any, Literal

from pydantic import BaseModel, ConfigDict, Field, ValidationError

from ._errors import InputError
from ._validation import first_error

if TYPE_CHECKING:
    from ._verifier import Verifier

__all__ = ["InteractionLog", "LogRecord", "ReplayResult", "read_log", "replay"]

RecordKind = Literal["plan", "step", "probe", "evidence", "update", "check", "decision", "outcome"]


class LogRecord(BaseModel):
    """One entry of the interaction log."""

    model_config = ConfigDict(frozen=True, extra="forbid")

    seq: int = Field(ge=0)
    time: float
    kind: RecordKind
    step: int | None = None
    """Index of the plan step it belongs to (none for plan-level records)."""
    text: str = ""
    """The record in words."""
    data: dict[str, Any] = Field(default_factory=dict)
    """The structured payload (JSON values)."""


class InteractionLog:
    """An append-only log of records, kept in memory and, with ``path``, in a JSONL file.

    Use it as a context manager (or call :meth:`close`) when it writes a file. Appending is
    thread-safe.
    """

    def __init__(self, path: str | Path | None = None, *, clock: Any = None) -> None:
        self.path = Path(path) if path is not None else None
        self._clock = clock or time.time
        self._lock = threading.Lock()
        self._records: list[LogRecord] = []
        self._file: IO[str] | None = None
        if self.path is not None:
            try:
                self._file = self.path.open("a", encoding="utf-8")
            except OSError as exc:
                raise InputError(f"cannot open log file {self.path}: {exc.strerror}") from None

    @property
    def records(self) -> tuple[LogRecord, ...]:
        """Every record appended so far, oldest first."""
        with self._lock:
            return tuple(self._records)

    def append(
        self, kind: RecordKind, text: str = "", *, step: int | None = None, **data: Any
    ) -> LogRecord:
        """Add a record; with a file, write it as one line and flush before returning."""
        with self._lock:
            record = LogRecord(
                seq=len(self._records),
                time=self._clock(),
                kind=kind,
                step=step,
                text=text,
                data=data,
            )
            self._records.append(record)
            if self._file is not None:
                self._file.write(record.model_dump_json() + "\n")
                self._file.flush()
        return record

    def close(self) -> None:
        """Close the file (the records stay readable in memory)."""
        with self._lock:
            if self._file is not None:
                self._file.close()
                self._file = None

    def __enter__(self) -> InteractionLog:
        return self

    def __exit__(
        self,
        exc_type: type[BaseException] | None,
        exc: BaseException | None,
        tb: TracebackType | None,
    ) -> None:
        self.close()


def read_log(path: str | Path) -> list[LogRecord]:
    """The records of a JSONL log file; a truncated last line (a crash mid-write) is skipped."""
    p = Path(path)
    try:
        lines = p.read_text(encoding="utf-8").splitlines()
    except (OSError, UnicodeDecodeError) as exc:
        raise InputError(f"cannot read log file {path}: {exc}") from None
    out: list[LogRecord] = []
    for number, line in enumerate(lines, 1):
        if not line.strip():
            continue
        try:
            raw = json.loads(line)
        except json.JSONDecodeError:
            if number == len(lines):
                break  # the write that a crash interrupted
            raise InputError(f"invalid log file {path}: line {number} is not JSON") from None
        try:
            out.append(LogRecord.model_validate(raw))
        except ValidationError as exc:
            raise InputError(
                f"invalid log file {path}: line {number}: {first_error(exc)}"
            ) from None
    return out


class ReplayResult(BaseModel):
    """A logged check computed again from its record."""

    model_config = ConfigDict(frozen=True, extra="forbid")

    seq: int
    logged: str
    """The logged decision: ``<repair kind> triggered=<bool>``."""
    replayed: str
    delta_logged: float
    delta_replayed: float

    @property
    def matches(self) -> bool:
        """The replayed decision and Δ equal the logged ones."""
        return self.logged == self.replayed and abs(self.delta_logged - self.delta_replayed) < 1e-9


def replay(records: Iterable[LogRecord], verifier: Verifier | None = None) -> list[ReplayResult]:
    """Compute every logged check again (offline reasoner by default) and compare its verdict."""
    from ._execution import assess
    from ._model import Fact, InteractionContext
    from ._verifier import Verifier
    from ._world import WorldState

    checker = verifier or Verifier([])
    out = []
    for record in records:
        if record.kind != "check":
            continue
        d = record.data
        world = WorldState.from_snapshot(d["world"])
        world.observe([Fact.model_validate(f) for f in d.get("acquired", [])])
        found = assess(
            d["instruction"],
            d["frame"],
            world,
            checker,
            InteractionContext.model_validate(d["context"]),
            exclude=frozenset(d.get("exclude", ())),
            decided_only=bool(d.get("decided_only", False)),
        )
        out.append(
            ReplayResult(
                seq=record.seq,
                logged=_decision(d["repair"], d["triggered"]),
                replayed=_decision(found.repair.kind.value, found.triggered),
                delta_logged=float(d["delta"]),
                delta_replayed=found.delta.total,
            )
        )
    return out


def _decision(kind: str, triggered: bool) -> str:
    return f"{kind} triggered={triggered}"


def render_records(records: Sequence[LogRecord]) -> str:
    """The log as readable lines (what ``wsm log show`` prints)."""
    lines = []
    for r in records:
        where = f"step {r.step + 1}" if r.step is not None else "plan"
        lines.append(f"{r.seq:>3} {r.kind:<9} {where:<8} {r.text}".rstrip())
    return "\n".join(lines) + ("\n" if lines else "")
