"""What grounding offers the LLM and what it makes of the choice (:mod:`robochar.actions.grounding` reads the turn).

* :func:`combine`: the offered list, grounding's first offer scored above the ranker's best;
* :func:`annotate_offer`: the first offer shown with its arguments and why;
* :func:`follow`: after the LLM's choice, the proposed arguments used, a vetoed object replaced, and whether the
  choice followed the request, the memory and the perceived state.
"""

from __future__ import annotations

from robochar.actions.grounding import Grounding, GroundingConfig


def combine(scored: list[list], grounding: Grounding, candidates: int, fallback: str, config: GroundingConfig) -> list:
    """The offered list: grounding's first offer (scored above the ranker's best), then the ranker's own top
    ``candidates`` (none of them dropped for it), plus ``fallback`` (speak_only)."""
    scored = [list(s) for s in scored]
    top = scored[:candidates]
    first = grounding.first
    if first is not None and first.get("agreed") and config.agreed_offer == "only":
        # memory and perception propose the same thing (the tea she likes, and she looks tired): offered alone
        best = max((s[1] for s in scored), default=0.0)
        return [[first["action"], round(best + config.memory_margin, 4)]]
    if first is not None and first["source"] == "request" and config.request_offer in ("only", "or_decline"):
        best = max((s[1] for s in scored), default=0.0)
        decline = config.request_offer == "or_decline" and first["action"] != fallback
        return [[first["action"], round(best + config.request_margin, 4)]] + \
            ([next(s for s in scored if s[0] == fallback)] if decline else [])
    if grounding.first is not None:
        name = grounding.first["action"]
        margin = config.request_margin if grounding.first["source"] == "request" else config.memory_margin
        # a perceived state's proposal is offered first with the memory's margin
        best = max((s[1] for s in scored), default=0.0)
        top = [[name, round(best + margin, 4)]] + [s for s in top if s[0] != name]
    if fallback not in [s[0] for s in top]:
        top.append(next(s for s in scored if s[0] == fallback))
    return top


def call_text(action: str, args: dict) -> str:
    """``hand_over(object=student_id)``."""
    return f"{action}({', '.join(f'{k}={v}' for k, v in args.items())})"


def annotate_offer(lines: str, grounding: Grounding, space) -> str:
    """The offered actions' text with grounding's first offer shown with its arguments and why."""
    first = grounding.first
    if first is None:
        return lines
    head = f"- {first['action']}:"
    new = f"- {call_text(first['action'], first['args'])}: {space.actions[first['action']].description} [{first['why']}]"
    return "\n".join(new if line.startswith(head) else line for line in lines.split("\n"))


def advice_text(grounding: Grounding, space, limit: int = 4) -> str:
    """Grounding's reading as advice for an LLM that leads (``lead="llm"``): the request read, the memories'
    proposals and the perceived state's, ranked, and what memory speaks against, each with its reason."""
    lines = []
    if grounding.request is not None:
        req = grounding.request
        lines.append(f"- asked: {req['text']!r} -> {call_text(req['action'], req['args'])}"
                     + (f" (but you remember: {req['reason']})" if req.get("vetoed_by") else ""))
    ranked = list(grounding.proposals[:limit]) + list(grounding.perceived[:2])
    for p in ranked:
        why = p.get("text") or f"{' and '.join(p.get('states') or [])}: {', '.join(p.get('needs') or [])} helps"
        lines.append(f"- {call_text(p['action'], p['args'])}: {why}")
    for v in grounding.vetoes:
        lines.append(f"- do not give {v['object']}: {v['reason']}")
    if not lines:
        return ""
    return "\nAdvice from your memory and perception, most relevant first (you decide):\n" + "\n".join(lines)


def hard_vetoes(grounding: Grounding) -> dict:
    """The vetoes that are rules for the person's health or safety (``hard``: a memory's negated rule, "no
    caffeine after 6 pm"), not a dislike: object -> veto."""
    return {v["object"]: v for v in grounding.vetoes if v.get("hard", True)}


def follow(choice, grounding: Grounding, space, scene: list[str], keep_args: bool = False):
    """After the LLM's choice: the proposed arguments when it named the first offer with other ones, and whether
    it followed the request and the memory. Returns the (possibly updated) choice.

    With ``keep_args`` (an LLM that leads) the LLM's action and arguments stand unless they give what a memory's
    rule for the person's health or safety speaks against (:func:`hard_vetoes`); the repair is noted with why."""
    first = grounding.first

    def first_offer():
        try:
            return space.validate(first["action"], first["args"], scene)
        except ValueError:
            return None

    vetoed = hard_vetoes(grounding) if keep_args else {v["object"]: v for v in grounding.vetoes}
    served = [v for v in (choice.args or {}).values() if isinstance(v, str) and v in vetoed]
    if served and first is not None and not any(v in vetoed for v in first["args"].values()):
        # what the person's own rule or health speaks against is never given, whoever chose it
        if (fixed := first_offer()) is not None:
            grounding.notes.append(f"{call_text(choice.name, choice.args)} gives {served[0]}, which a memory speaks "
                                   f"against ({vetoed[served[0]]['memory_id']}): "
                                   f"{call_text(first['action'], first['args'])} instead")
            choice = fixed
    if not keep_args and first is not None and choice.name == first["action"] and choice.args != first["args"]:
        if (fixed := first_offer()) is not None:
            grounding.notes.append(f"used the proposed arguments {call_text(first['action'], first['args'])} "
                                   f"instead of {choice.args}")
            choice = fixed
    same = lambda d: d is not None and choice.name == d["action"] and choice.args == d["args"]  # noqa: E731
    if grounding.request is not None:
        req = grounding.request.get("alternative") if "vetoed_by" in grounding.request else grounding.request
        grounding.followed_request = same(req)
    if grounding.proposals:
        grounding.followed_memory = same(grounding.proposals[0])
    if grounding.perceived:
        grounding.followed_perception = same(grounding.perceived[0])
    return choice
