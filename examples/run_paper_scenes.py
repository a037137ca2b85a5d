"""Check every bundled scene's own instruction and compare with the scene's expectation.

Run with::

    PYTHONPATH=. python examples/run_paper_scenes.py

Exits with status 1 if any scene's verdict differs from its ``expect`` block.
"""

from __future__ import annotations

import wsm


def main() -> int:
    rows = []
    for path in wsm.bundled_scenes():
        scene = wsm.load_scene(path)
        instruction = scene.scene.instruction
        if not instruction:
            continue
        verdict = wsm.Verifier(scene.providers).check(instruction, scene.world, scene.context)
        got_type = verdict.primary_type.value if verdict.primary_type else "-"
        got_repair = verdict.repair.kind.value
        expect = scene.scene.expect
        if expect is None:
            wanted, ok = "(none)", True
        else:
            wanted = f"{expect.type or '-'} / {expect.repair}"
            ok = (expect.type or "-") == got_type and expect.repair == got_repair
        rows.append((path.stem, got_type, got_repair, wanted, ok))

    header = ("scene", "primary type", "repair", "expected", "")
    widths = [max(len(str(r[i])) for r in [header, *rows]) for i in range(4)]
    line = "  ".join(f"{{:{w}}}" for w in widths) + "  {}"
    print(line.format(*header).rstrip())
    print(line.format(*("-" * w for w in widths), "").rstrip())
    for name, got_type, got_repair, wanted, ok in rows:
        print(line.format(name, got_type, got_repair, wanted, "ok" if ok else "DIFFERS"))
    matched = sum(r[4] for r in rows)
    print(f"\n{matched}/{len(rows)} scenes match their expectation")
    return 0 if matched == len(rows) else 1


if __name__ == "__main__":
    raise SystemExit(main())
