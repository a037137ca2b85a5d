"""The LLM reasoner backend (extra ``wsm[llm]``): Hypothesize and Revise over litellm.

Importing this package neither imports litellm nor touches the network; litellm is loaded on the
first model call. Use it through the verifier::

    verifier = wsm.Verifier(providers, reasoner="llm:openai/gpt-4o")
    verifier = wsm.Verifier(providers, reasoner=LLMReasoner("ollama_chat/llama3.1",
                                                            api_base="http://localhost:11434"))

See ``docs/llm.md`` for set-up, the cache and the fallbacks.
"""

from __future__ import annotations

from ._cache import MemoryCache, ReplyCache, cache_key
from ._client import ModelCall, ModelCallError
from ._config import AllowRequests, LLMConfig
from ._prompts import load_prompt
from ._reasoner import LLMReasoner
from ._replies import HYPOTHESIS_SCHEMA, REVISION_SCHEMA, load_schema

__all__ = [
    "HYPOTHESIS_SCHEMA",
    "REVISION_SCHEMA",
    "AllowRequests",
    "LLMConfig",
    "LLMReasoner",
    "MemoryCache",
    "ModelCall",
    "ModelCallError",
    "ReplyCache",
    "cache_key",
    "load_prompt",
    "load_schema",
]
