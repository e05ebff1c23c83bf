"""The reader of a turn: :class:`Grounder` matches the person's words, this turn's memories and the perceived state
to the scene's objects and the actions (:func:`robochar.actions.grounding.ground` picks the first offer from what it
reads).

* objects: the scene objects some words name, the action that gives one, the arguments that take them;
* requests: :meth:`Grounder.read_request`, the request in the person's words;
* memories: :meth:`Grounder.read_memories`, what the memories propose and what they speak against (vetoes);
  :meth:`Grounder.read_states`, what the perceived state calls for; :meth:`Grounder.alternative`, another value
  for a vetoed request.
"""

from __future__ import annotations

import re

import numpy as np

from robochar.actions.grounding_config import GroundingConfig
from robochar.memory.lexical import stem  # the project's light suffix strip (shared with the memory's lexical index)

WORD = re.compile(r"[a-z0-9]+(?:'[a-z]+)?")
STOP = frozenset("a an the of to for me us my your her his our some any with and or in on at it this that "
                 "please just one you i i'd i'm we be is are was".split())


#: kinds of object a memory does not propose handing over: what things come in or are done with, not what is given
NOT_OFFERED = ("container", "fixture", "region", "tool")


def words(text: str) -> list[str]:
    """Lower-cased word tokens, typographic apostrophes normalised."""
    return WORD.findall(text.lower().replace("\u2019", "'"))


def _stems(tokens) -> set[str]:
    return {stem(t) for t in tokens if t not in STOP}


class Grounder:
    """Reads requests and memories against an action space and a scene.

    Args:
        space: The :class:`robochar.actions.ActionSpace` (with the story's objects).
        config: Markers, thresholds and weights.
        embed: ``texts -> unit vectors`` (default: :func:`robochar.embeddings.get_embedder`, loaded on first use).
    """

    def __init__(self, space, config: GroundingConfig | None = None, embed=None) -> None:
        self.space, self.config, self._embed = space, config or GroundingConfig(), embed
        self._cache: dict[str, np.ndarray] = {}
        self._scene: list[str] = []

    def embed(self, texts: list[str]) -> np.ndarray:
        missing = [t for t in dict.fromkeys(texts) if t not in self._cache]
        if missing:
            if self._embed is None:
                from robochar.embeddings import get_embedder
                self._embed = get_embedder().embed
            for t, v in zip(missing, self._embed(missing)):
                self._cache[t] = np.asarray(v, dtype=np.float32)
        return np.stack([self._cache[t] for t in texts])

    def object_text(self, name: str) -> str:
        return f"{name.replace('_', ' ')}: {self.space.objects[name].get('description', '')}"

    # ------------------------------------------------------------------------------------------------ objects
    def match_objects(self, tokens: list[str], text: str, scene: list[str], semantic: bool = True) -> list[tuple]:
        """Scene objects named in ``tokens`` as (score, name), best first: all name words 1.0, a name word 0.7,
        description words up to 0.5, the kind's word 0.6; else the embedder's best object, if its cosine is above
        the threshold and clearly above the next object's."""
        got, present = _stems(tokens), [o for o in dict.fromkeys(scene) if o in self.space.objects]
        out = []
        for o in present:
            meta, name = self.space.objects[o], [stem(p) for p in o.split("_")]
            desc = _stems(words(meta.get("description", ""))) - set(name)
            if all(p in got for p in name):
                s = 1.0
            elif any(p in got and len(p) > 1 for p in name):
                s = 0.7
            else:
                kind_words = {stem(w) for w in (meta.get("kind", ""),) + dict(self.config.kind_words).get(
                    meta.get("kind"), ())}
                s = max(0.5 * len(desc & got) / max(1, len(desc)), 0.6 if kind_words & got else 0)
            if s > 0:
                out.append((round(s, 4), o))
        if semantic and text.strip() and not any(s >= 0.7 for s, _ in out) and present:
            vecs = self.embed([text] + [self.object_text(o) for o in present])
            cos = sorted(zip((vecs[1:] @ vecs[0]).tolist(), present), reverse=True) + [(0.0, None)]
            (c, o), second = cos[0], cos[1][0]
            if c >= self.config.semantic_object_min and c - second >= self.config.semantic_object_margin:
                out.append((round(float(c), 4), o))
        best: dict[str, float] = {}
        for sc, o in out:
            best[o] = max(sc, best.get(o, 0.0))
        return sorted(((sc, o) for o, sc in best.items()), key=lambda x: -x[0])

    def giving_action(self, obj: str, available: list[str]) -> str | None:
        """The action that gives the person ``obj``: a drink brewed or poured (by its vessel), else the first of its
        kind's actions (``GroundingConfig.kind_actions``) that is available and takes ``obj``."""
        meta = self.space.objects[obj]
        if meta.get("kind") == "drink":
            brewed = meta.get("vessel", obj) != obj
            names = (self.config.brewed_action, self.config.poured_action)
            names = names if brewed else names[::-1]
        else:
            names = dict(self.config.kind_actions).get(meta.get("kind"), ("hand_over", "fetch"))
        return next((n for n in names if n in available and self.arg_for(n, obj) is not None), None)

    def arg_for(self, action: str, obj: str, scene: list[str] | None = None) -> str | None:
        """The argument of ``action`` that may take ``obj`` (the most specific one), or None."""
        scene = scene if scene is not None else self._scene
        best = None
        for arg, a in self.space.actions[action].arguments.items():
            allowed = self.space.allowed_values(a.type, scene)
            if obj in allowed and (best is None or len(allowed) < best[0]):
                best = (len(allowed), arg)
        return None if best is None else best[1]

    def bind(self, action: str, objs: list[str], scene: list[str]) -> dict:
        """Arguments of ``action``: the named objects where allowed (in order), else defaults or the first value."""
        out, used = {}, set()
        for arg, a in self.space.actions[action].arguments.items():
            allowed = self.space.allowed_values(a.type, scene)
            pick = next((o for o in objs if o in allowed and o not in used), None)
            if pick is None:
                pick = a.default if a.default in allowed else allowed[0]
            used.add(pick)
            out[arg] = pick
        return out

    # ------------------------------------------------------------------------------------------------ requests
    def request_clause(self, utterance: str) -> tuple[str, str | None, list[str]] | None:
        """The first clause with a request marker as (clause, verb or None, the words after the marker)."""
        cfg = self.config
        for clause in re.split(r"[.!?;\u2026]+|,\s+(?=(?:" + "|".join(cfg.openers + cfg.wishes) + r")\b)",
                               utterance.lower().replace("\u2019", "'")):
            toks = words(clause)
            polite = "please" in toks
            toks = [t for t in toks if t != "please"]
            while toks and toks[0] in cfg.fillers:
                toks = toks[1:]
            if not toks:
                continue
            joined = " ".join(toks)
            if toks[0] in cfg.request_verbs:
                return clause.strip(), toks[0], toks[1:]
            for marker in cfg.openers:
                if joined.startswith(marker + " "):
                    rest = toks[len(marker.split()):]
                    return clause.strip(), rest[0] if rest else None, rest[1:]
            for marker in cfg.wishes:
                if f" {marker} " in f" {joined} ":
                    rest = f" {joined} ".split(f" {marker} ", 1)[1].split()
                    verb = rest[1] if rest[:1] == ["to"] and len(rest) > 1 else None
                    return clause.strip(), verb, rest[2:] if verb else rest
            if polite:
                return clause.strip(), None, toks
        return None

    def read_request(self, utterance: str, scene: list[str]) -> dict | None:
        """The request in ``utterance`` as {text, action, args, score, objects}, or None (no marker, or nothing
        the robot can do matches)."""
        self._scene = scene
        found = self.request_clause(utterance or "")
        if found is None:
            return None
        clause, verb, rest = found
        objs = self.match_objects(rest, " ".join(rest), scene)
        # "a glass of lemonade", "a cup of tea": what is asked for is the content; a vessel named as well comes after
        objs.sort(key=lambda x: (-x[0], self.space.objects[x[1]].get("kind") == "container"))
        names = [o for _, o in objs]
        vstem = stem(verb) if verb else None
        available = self.space.available(scene)
        best = None
        for n in available:
            spec = self.space.actions[n]
            s = 0.0
            if vstem and (vstem in {stem(p) for p in n.split("_")}):
                s += 2.0
            elif vstem and vstem in _stems(words(spec.description)):
                s += 1.0
            bound = [o for o in names if self.arg_for(n, o, scene)]
            top = next((sc for sc, o in objs if o in bound), 0.0)
            named = next((sc for sc, o in objs if o in spec.requires or stem(o) in n.split("_")), 0.0)
            if bound:
                allowed = len(self.space.allowed_values(spec.arguments[self.arg_for(n, bound[0], scene)].type, scene))
                s += 1.5 * top + 0.5 / max(1, allowed) ** 0.5
                s += 0.75 if self.giving_action(bound[0], available) == n else 0.0
            s += 1.5 * named
            if objs and not bound and not named:
                s -= 1.0  # the action cannot take what was asked for
            if best is None or s > best[0]:
                best = (s, n, bound)
        if best is None or best[0] < 1.5:
            return None
        s, n, bound = best
        return {"text": clause, "action": n, "args": self.bind(n, bound, scene), "score": round(s, 4),
                "objects": names[:3], "specific": bool(objs) and objs[0][0] >= 0.7}

    # ------------------------------------------------------------------------------------------------ memories
    def _rule_active(self, text: str, hour: float | None) -> bool:
        """A rule's time condition ("after 6 pm", "before 9 am") holds at ``hour`` (no condition: always)."""
        m = re.search(r"\b(after|before|past)\s+(\d{1,2})(?::(\d{2}))?\s*(am|pm|a\.m\.|p\.m\.)?", text.lower())
        if m is None or hour is None:
            return True
        h = int(m.group(2)) % 12 + (12 if (m.group(4) or "").startswith("p") else 0) + int(m.group(3) or 0) / 60
        if not m.group(4) and h < 12 and int(m.group(2)) <= 7:
            h += 12  # "after 6" means the evening
        return hour >= h if m.group(1) in ("after", "past") else hour < h

    def memory_vetoes(self, hit, scene: list[str], hour: float | None) -> list[dict]:
        """Objects a memory speaks against: a ``dislikes`` relation, or an object (or a rule's term such as
        "caffeine", matched on descriptions and by the embedder) within a few words after a negation."""
        meta, cfg = getattr(hit, "metadata", {}) or {}, self.config
        present = [o for o in scene if o in self.space.objects]
        out = {}
        rules: set[str] = set()  # objects a negated rule speaks against (health, safety), not a dislike
        taste = meta.get("relation") in ("dislikes", None, "")  # a negative fact of another relation is a rule
        if meta.get("relation") == "dislikes" or (meta.get("kind") == "semantic" and meta.get("polarity") == -1):
            # the fact's own object when it is one of the scene ("can't stand jasmine tea": not the cup it came in)
            own = meta.get("object") in present
            for o in [meta.get("object")] + ([] if own else list(meta.get("objects") or [])):
                if o in present:  # the memory's own sentence says why, when it names the object
                    said = [x.strip() for x in re.split(r"[.!?;]+", hit.text)
                            if self.object_text(o).split(",")[0].lower() in x.lower() or o.replace("_", " ") in x.lower()]
                    if taste:
                        out[o] = said[0] if said else f"{meta.get('subject') or 'the person'} dislikes {o}"
                    else:  # "concern": the doctor's "no alcohol at all" is the reason, and a rule, not a taste
                        out[o] = said[0] if said else re.split(r"(?<=[.!?;])\s+", hit.text.strip())[0].rstrip(".!?;")
                        rules.add(o)
        own_turn = meta.get("source") == "turn"  # the robot's own words ("I can't pour you milk") are no rule
        for sentence in ([] if own_turn else re.split(r"[.!?;]+", hit.text)):
            toks = words(sentence)
            if not self._rule_active(sentence, hour):
                continue
            for i, t in enumerate(toks):
                if t not in cfg.negations:
                    continue
                window = toks[i + 1: i + 1 + cfg.negation_window] if t != "anymore" else toks[max(0, i - cfg.negation_window): i]
                got = _stems(window)  # every name word, or the name's head noun ("never ... wine": red_wine)
                named = [o for sc, o in self.match_objects(window, "", present, semantic=False)
                         if sc >= 1.0 or (sc >= 0.7 and stem(o.split("_")[-1]) in got)]
                # a taste, not a rule: a dislike fact's own sentence, or a negated liking ("did not like the glass")
                rule = (t not in cfg.preference_words and meta.get("relation") != "dislikes"
                        and not (window and window[0] in ("like", "likes", "liked", "love", "loved", "enjoy",
                                                          "enjoyed", "want", "fancy", "care")))
                for o in named:
                    out.setdefault(o, sentence.strip())
                    rules |= {o} if rule else set()
                terms = [w for w in window[:2] if w not in STOP and w not in cfg.negations and len(w) > 3
                         and w not in cfg.rule_verbs]
                if terms and present and not named:  # a rule's term ("no caffeine"), not an object's name
                    vecs = self.embed([" ".join(terms)] + [self.object_text(o) for o in present])
                    for o, c in zip(present, vecs[1:] @ vecs[0]):
                        desc = _stems(words(self.object_text(o)))
                        if c >= cfg.semantic_rule_min or any(stem(w) in desc for w in terms):
                            out.setdefault(o, sentence.strip())
                            rules |= {o} if rule else set()
        for sentence in ([] if own_turn else re.split(r"[.!?;]+", hit.text)):
            for m in re.finditer(cfg.allergy_pattern, sentence.lower()):  # "a peanut allergy", "allergic to nuts"
                what = {stem(w) for w in words(m.group("what") or m.group("what2") or "") if w not in STOP and len(w) > 2}
                for o in present:
                    said = _stems(words(o.replace("_", " ") + " " + self.object_text(o)))
                    if what and what & said:
                        out.setdefault(o, sentence.strip())
                        rules.add(o)
        return [{"object": o, "memory_id": hit.id, "reason": r, "text": hit.text, "hard": o in rules}
                for o, r in out.items()]

    def memory_objects(self, hit, scene: list[str], speaker: str | None = None) -> list[str]:
        """Scene objects a memory proposes: a liked or comforting object (of the ``speaker``, when the memory names
        whose), one an episode (a seed, or an own turn the person reacted well to) names, the objects a fact without a
        relation was stored with; other facts and events propose nothing."""
        meta = getattr(hit, "metadata", {}) or {}
        relation = meta.get("relation")
        subject = str(meta.get("subject") or "").strip()
        if speaker and subject and relation in self.config.liked_relations and subject.lower() != speaker.lower():
            return []  # what Kofi loves is no offer to Ben
        if hit.kind == "semantic" and relation not in self.config.liked_relations:
            # a fact without a relation proposes only the objects it was stored with ("takes his pills with lunch",
            # objects: [pill_box]); a relation's fact (a person, a dislike, an event) proposes nothing
            explicit = [o for o in (meta.get("objects") or []) if o in scene and o in self.space.objects]
            return explicit if relation in (None, "", "fact") else []  # "fact": a seed's default relation
        if meta.get("source") == "turn" and not (meta.get("has_reaction")
                                                 and float(meta.get("reaction_valence") or 0) >= self.config.reacted_min):
            return []
        named = [meta.get("object")] + list(meta.get("objects") or [])
        if hit.kind == "semantic" and meta.get("object") in scene:
            named = [meta.get("object")]  # "prefers coffee", stored when she was handed jasmine tea: coffee only
        if not any(o in scene for o in named):  # no objects recorded: those its text names (not a cup it mentions)
            named += [o for s, o in self.match_objects(words(hit.text), "", scene, semantic=False)
                      if s >= 1.0 and self.space.objects[o].get("kind") != "container"]
        return [o for o in dict.fromkeys(named) if o in scene and o in self.space.objects
                and self.space.objects[o].get("kind") not in NOT_OFFERED]

    def read_memories(self, hits, scene: list[str], hour: float | None, scores: dict,
                      speaker: str | None = None) -> tuple[list, list]:
        """(proposals best first, vetoes) from this turn's retrieved memories."""
        self._scene = scene
        vetoes = [v for h in hits for v in self.memory_vetoes(h, scene, hour)]
        vetoed = {v["object"] for v in vetoes}
        vetoing = {v["memory_id"] for v in vetoes}
        available, proposals = self.space.available(scene), []
        for h in hits:
            if h.id in vetoing:
                continue
            for o in self.memory_objects(h, scene, speaker):
                n = None if o in vetoed else self.giving_action(o, available)
                if n is None:
                    continue
                args = self.bind(n, [o], scene)
                own = (getattr(h, "metadata", {}) or {}).get("source") == "turn"
                score = (float(h.score) + self.config.rank_weight * scores.get(n, 0.0)) \
                    * (self.config.own_turn_weight if own else 1.0)
                proposals.append({"action": n, "args": args, "memory_id": h.id, "text": h.text[:160],
                                  "score": round(score, 4)})
        proposals.sort(key=lambda p: -p["score"])
        seen, unique = set(), []
        for p in proposals:
            key = (p["action"], tuple(sorted(p["args"].items())))
            if key not in seen:
                seen.add(key)
                unique.append(p)
        return unique, vetoes

    def read_states(self, states: list[str], needs: list[str], scene: list[str], vetoed: set) -> list[dict]:
        """Proposals for the person's perceived states: scene objects whose name or description holds a word of what
        helps (``needs``, from perception's situation file, most important first), given by the action that gives
        them; vetoed objects and containers or fixtures excluded. Best first: the earliest need met, then most met."""
        wanted = [stem(w) for n in needs for w in words(n) if w not in STOP]
        if not wanted:
            return []
        available, out = self.space.available(scene), []
        for o in dict.fromkeys(scene):
            meta = self.space.objects.get(o)
            if meta is None or o in vetoed or meta.get("kind") in ("container", "fixture", "region"):
                continue
            # an object's name, description and kind ("food", "drink": a need word naming a kind matches any of it)
            have = _stems(words(o.replace("_", " ") + " " + meta.get("description", "") + " " + meta.get("kind", "")))
            met = [w for w in dict.fromkeys(wanted) if w in have]
            n = self.giving_action(o, available) if met else None
            if n is None:
                continue
            score = 1.0 - min(wanted.index(w) for w in met) / (len(wanted) + 1) + 0.1 * (len(met) - 1)
            out.append({"action": n, "args": self.bind(n, [o], scene), "states": list(states), "needs": met,
                        "score": round(score, 4)})
        return sorted(out, key=lambda p: -p["score"])

    def memory_named(self, text: str, scene: list[str]) -> list[str]:
        """Scene objects a memory's text names by name ("... so she drinks oat milk": oat_milk), in order."""
        return [o for sc, o in self.match_objects(words(text), "", scene, semantic=False) if sc >= 1.0]

    def alternative(self, request: dict, vetoed: set, liked: list[str], scene: list[str]) -> dict | None:
        """The vetoed request's action with another value of the same kind (``liked`` first, in its order: the
        objects the vetoing memory names, then the liked ones; then the most similar), or None."""
        n, args = request["action"], dict(request["args"])
        for arg, value in args.items():
            if value not in vetoed:
                continue
            kind = self.space.objects[value].get("kind")
            allowed = self.space.allowed_values(self.space.actions[n].arguments[arg].type, scene)
            options = [v for v in allowed if v not in vetoed and v in self.space.objects
                       and self.space.objects[v].get("kind") == kind]
            if not options:
                return None
            vecs = self.embed([self.object_text(value)] + [self.object_text(v) for v in options])
            sim = dict(zip(options, vecs[1:] @ vecs[0]))
            rank = {v: len(liked) - liked.index(v) for v in reversed(liked)}
            args[arg] = max(options, key=lambda v: (rank.get(v, 0), float(sim[v])))
        return {"action": n, "args": args}
