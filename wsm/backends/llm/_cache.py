"""A cache of validated model replies, keyed by model and prompt digest."""

from __future__ import annotations

import hashlib
import json
import threading
from collections import OrderedDict
from collections.abc import Sequence
from typing import Any, Protocol, runtime_checkable

__all__ = ["MemoryCache", "ReplyCache", "cache_key"]


@runtime_checkable
class ReplyCache(Protocol):
    """Where replies are kept between checks. Implement both methods to plug in your own store
    (a file, Redis); they may be called from several threads."""

    def get(self, key: str) -> str | None:
        """The reply stored under ``key``, or ``None``."""
        ...

    def put(self, key: str, reply: str) -> None:
        """Store a reply (only replies that passed validation are stored)."""
        ...


class MemoryCache:
    """An in-memory, thread-safe LRU cache (the default)."""

    def __init__(self, max_entries: int = 256) -> None:
        self.max_entries = max_entries
        self._items: OrderedDict[str, str] = OrderedDict()
        self._lock = threading.Lock()

    def get(self, key: str) -> str | None:
        with self._lock:
            reply = self._items.get(key)
            if reply is not None:
                self._items.move_to_end(key)
            return reply

    def put(self, key: str, reply: str) -> None:
        with self._lock:
            self._items[key] = reply
            self._items.move_to_end(key)
            while len(self._items) > self.max_entries:
                self._items.popitem(last=False)

    def __len__(self) -> int:
        with self._lock:
            return len(self._items)


def cache_key(model: str, messages: Sequence[dict[str, Any]], schema: str) -> str:
    """``model:sha256`` of the prompt messages and the reply schema's name."""
    digest = hashlib.sha256(
        json.dumps([schema, list(messages)], sort_keys=True, ensure_ascii=False).encode()
    ).hexdigest()
    return f"{model}:{digest}"
