"""Subcommands of the ``wsm`` command line, one module each.

Each module exposes ``register(sub)`` (adds its parser and sets ``func``) and a ``run``-style
function taking ``(args, out)`` and returning an exit code. ``wsm.cli`` only wires them together.
"""
