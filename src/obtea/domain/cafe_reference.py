"""The paper's reference café, for like-for-like comparisons (``cafe_reference.toml``).

The action schemas are data; the initial state is computed here the way the reference's
``get_start()`` builds it (REFERENCE §2), loop by loop, from the domain's objects. The
result is contradictory on purpose, as in the reference: ``On(Softdrink,Table1)`` and
``NotOn(Softdrink,Table1)`` both hold, and neither ``Low`` nor ``NotLow(ACTemperature)``.
"""

from __future__ import annotations

from .model import Domain

MAKABLE_PLACES = {"Coffee": "CoffeeTable", "Water": "WaterTable", "Dessert": "Bar"}
_PLACED = {"Softdrink": "Table1", "VacuumCup": "Table2"}


def reference_initial_state(domain: Domain) -> list[str]:
    """The reference's initial state over ``domain``'s items and places (1318 literals),
    plus the static ``MadeAt`` facts saying where Make puts what."""
    items = domain.objects_of_type("item")
    places = domain.objects_of_type("place")
    makable = domain.objects_of_type("makable")
    state = ["RobotNear(Bar)", "NotActive(AC)", "NotActive(HallLight)", "Active(TubeLight)",
             "NotClosed(Curtain)", "Holding(Nothing)"]
    state += [f"NotExists({x})" for x in makable]
    state += [f"NotIsClean({f})" for f in ("Table1", "Floor", "Chairs")]
    state += [f"On({item},{place})" for item, place in _PLACED.items()]
    state += [f"NotRobotNear({x})" for x in items + places if x != "Bar"]
    state += [f"NotHolding({o})" for o in items]
    state += [f"Exists({o})" for o in items if o not in makable]
    for item, place in _PLACED.items():
        state += [f"NotOn({item},{p})" for p in places if p != place]
    state += [f"On({o},Bar)" for o in items if o not in makable and o not in _PLACED]
    state += [f"NotOn({o},{p})" for o in items for p in places if p != "Bar"]
    state += [f"NotOn({x},{p})" for x in makable for p in places]
    state += [f"MadeAt({x},{p})" for x, p in MAKABLE_PLACES.items()]
    return list(dict.fromkeys(state))
