"""Letting Python-defined Drake systems die: a workaround for pydrake's reference cycles.

In pydrake 1.51 a ``LeafSystem`` subclass written in Python is never freed once it has been
added to a ``DiagramBuilder`` (drake issues #22515 and #23161): the builder, the diagram
and the system point at each other through pydrake's "ref cycle" peer sets, and the C++
side holds the Python object and every bound method given as a callback through
references that Python's garbage collector cannot see. Each episode Diagram (its station,
plant, scene graph, renderer, belief and planner) then stays in memory for good, about
25 MB per episode at 1 cm.

Two measures free it: the systems declare their callbacks with :func:`weak_callback`
(the C++ side then holds no strong reference to the system), and whoever is done with a
diagram calls :func:`release_diagram`, which empties the peer sets reachable from it so
that plain reference counting frees the diagram, its builder and its systems.
"""

from __future__ import annotations

import weakref

#: The attribute in which pydrake keeps an object's ref-cycle peers (pydrake internals).
_PEERS = "_pydrake_internal_ref_cycle_peers"


def weak_callback(method):
    """The bound ``method`` as a callback that holds its object weakly (for ``Declare*``)."""
    ref = weakref.WeakMethod(method)

    def call(*args):
        return ref()(*args)

    call.__name__ = getattr(method, "__name__", "callback")
    return call


def release_diagram(diagram) -> int:
    """Empties the ref-cycle peer sets reachable from ``diagram`` (the diagram, its builder,
    its systems and sub-diagrams, their ports); returns how many were emptied.

    Call it only when nothing will use the diagram again (no simulator, context or outer
    diagram still evaluates it): its Python systems may be freed right after.
    """
    seen, todo, emptied = set(), [diagram], 0
    while todo:
        obj = todo.pop()
        if id(obj) in seen:
            continue
        seen.add(id(obj))
        peers = getattr(obj, "__dict__", {}).get(_PEERS)
        if peers:
            todo.extend(p[0] if isinstance(p, tuple) else p for p in peers)
            peers.clear()
            emptied += 1
    return emptied
