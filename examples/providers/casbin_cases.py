"""The paper's cases 7–10 with their norms from casbin policy files (``examples/policies/``).

Each scene's static policy table is replaced by a :class:`wsm.backends.CasbinPolicy` reading the
model and the domain's policy file; people's identities and roles still come from the scene's
stakeholder records, never from what the instruction says. Needs ``pip install 'wsm[policy]'``.
"""

from __future__ import annotations

from pathlib import Path

import wsm
from wsm.backends import CasbinPolicy
from wsm.testing import StaticPolicy

POLICIES = Path(__file__).resolve().parent.parent / "policies"
CASES = [
    ("case07_do_not_disturb", "household"),
    ("case08_photos_of_strangers", "venue"),
    ("case09_family_tv", "household"),
    ("case10_medical_treatment", "ward"),
]


def main() -> None:
    for name, domain in CASES:
        scene = wsm.load_scene(name)
        people = next(p for p in scene.providers if isinstance(p, wsm.StakeholderProvider))
        policy = CasbinPolicy(
            POLICIES / "model.conf", POLICIES / f"{domain}.csv", domain=domain, stakeholders=people
        )
        providers = [p for p in scene.providers if not isinstance(p, StaticPolicy)] + [policy]
        with wsm.Verifier(providers) as verifier:
            verdict = verifier.check(scene.scene.instruction, scene.world, scene.context)
        print(f"{name} ({domain}): {verdict.repair.kind.value}")
        cited = [f.cite() for f in verdict.evidence if f.channel is wsm.Channel.POLICY]
        print(f"  policy evidence: {'; '.join(cited) or 'none'}")


if __name__ == "__main__":
    main()
